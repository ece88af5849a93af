"""companion.perception: cr/cl on hand-built probability maps, the Segmenter's backends and its errors."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from companion.perception import Segmenter, frame_metrics, pad_to_multiple, softmax_hwc
from mission.errors import UserError


def _probs(classes: np.ndarray, top: np.ndarray) -> np.ndarray:
    """A probability map whose argmax is `classes` with top probability `top` (the rest split evenly)."""
    rest = (1.0 - top) / 2.0
    probs = np.repeat(rest[..., None], 3, axis=2).astype(np.float32)
    np.put_along_axis(probs, classes[..., None], top[..., None].astype(np.float32), axis=2)
    return probs


def test_frame_metrics_counts_crop_and_weed_pixels():
    classes = np.zeros((4, 5), dtype=int)
    classes[0, :2] = 1  # two crop pixels
    classes[3, 4] = 2  # one weed pixel
    top = np.full((4, 5), 0.9)
    top[0, 0], top[0, 1], top[3, 4] = 0.6, 0.8, 0.7
    cr, cl = frame_metrics(_probs(classes, top))
    assert cr == pytest.approx(3 / 20)
    assert cl == pytest.approx((0.6 + 0.8 + 0.7) / 3)  # background pixels (0.9) do not count


def test_frame_metrics_without_vegetation_uses_every_pixel():
    top = np.linspace(0.4, 1.0, 12).reshape(3, 4)
    cr, cl = frame_metrics(_probs(np.zeros((3, 4), dtype=int), top))
    assert cr == 0.0
    assert cl == pytest.approx(top.mean())


def test_frame_metrics_all_vegetation():
    classes = np.array([[1, 2], [2, 1]])
    cr, cl = frame_metrics(_probs(classes, np.full((2, 2), 0.5)))
    assert (cr, cl) == (pytest.approx(1.0), pytest.approx(0.5))


@pytest.mark.parametrize("bad", [np.zeros((4, 4)), np.zeros((4, 4, 2)), np.zeros((0, 4, 3)), np.zeros((2, 2, 3), int)])
def test_frame_metrics_rejects_bad_maps(bad):
    with pytest.raises(UserError):
        frame_metrics(bad)


def test_softmax_applies_the_temperature():
    logits = np.array([[[2.0]], [[0.0]], [[-1.0]]])
    sharp, soft = softmax_hwc(logits, 1.0)[0, 0], softmax_hwc(logits, 3.0)[0, 0]
    assert sharp.sum() == pytest.approx(1.0) and soft.sum() == pytest.approx(1.0)
    assert soft.max() < sharp.max()
    assert soft[0] == pytest.approx(np.exp(2 / 3) / (np.exp(2 / 3) + 1 + np.exp(-1 / 3)), rel=1e-6)


def test_pad_to_multiple_reflects_and_reports_the_size():
    image = np.arange(5 * 7 * 3, dtype=np.uint8).reshape(5, 7, 3)
    padded, size = pad_to_multiple(image, 8)
    assert padded.shape == (8, 8, 3) and size == (5, 7)
    assert np.array_equal(padded[:5, :7], image)


# --- the Segmenter on a tiny randomly initialised model ----------------------------------------------------


@pytest.fixture(scope="session")
def tiny_model(tmp_path_factory) -> Path:
    torch = pytest.importorskip("torch")
    from ground_tools.training.export import base_metadata, export_model_files
    from ground_tools.training.model import build_model

    torch.manual_seed(0)
    model = build_model("unet-tiny")
    path = tmp_path_factory.mktemp("tiny-model") / "tiny.onnx"
    metadata = base_metadata("unet-tiny")
    metadata["temperature"] = 1.5
    export_model_files(model, path, metadata)
    return path


@pytest.fixture(scope="module")
def frame() -> np.ndarray:
    return np.random.default_rng(3).integers(0, 256, size=(48, 64, 3), dtype=np.uint8)


def test_onnxruntime_and_torch_agree(tiny_model, frame):
    ort_probs = Segmenter.load(tiny_model).probabilities(frame)
    torch_probs = Segmenter.load(tiny_model, backend="torch").probabilities(frame)
    assert ort_probs.shape == (48, 64, 3) and ort_probs.dtype == np.float32
    assert np.allclose(ort_probs.sum(axis=2), 1.0, atol=1e-5)
    assert np.abs(ort_probs - torch_probs).max() <= 1e-4


def test_temperature_from_the_metadata_is_applied(tiny_model, frame):
    segmenter = Segmenter.load(tiny_model)
    assert segmenter.temperature == 1.5
    expected = softmax_hwc(segmenter.logits(frame), 1.5)
    assert np.allclose(segmenter.probabilities(frame), expected, atol=1e-6)
    assert not np.allclose(segmenter.probabilities(frame, temperature=1.0), expected, atol=1e-4)


def test_sizes_off_the_stride_are_padded_and_cropped_back(tiny_model):
    segmenter = Segmenter.load(tiny_model)
    odd = np.random.default_rng(4).integers(0, 256, size=(45, 61, 3), dtype=np.uint8)
    probs = segmenter.probabilities(odd)
    assert probs.shape == (45, 61, 3)
    cr, cl = segmenter.metrics(odd)
    assert 0.0 <= cr <= 1.0 and 1 / 3 <= cl <= 1.0


@pytest.mark.parametrize(
    ("bad", "message"),
    [
        (np.zeros((48, 64), dtype=np.uint8), "H x W x 3"),
        (np.zeros((48, 64, 4), dtype=np.uint8), "H x W x 3"),
        (np.zeros((48, 64, 3), dtype=np.float32), "uint8"),
        (np.zeros((4, 4, 3), dtype=np.uint8), "too small"),
        ([[0, 0, 0]], "numpy array"),
    ],
)
def test_bad_frames_are_user_errors(tiny_model, bad, message):
    with pytest.raises(UserError, match=message):
        Segmenter.load(tiny_model).probabilities(bad)


def test_missing_model_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match="does not exist"):
        Segmenter.load(tmp_path / "nothing.onnx")


def test_unknown_backend_is_a_user_error(tiny_model):
    with pytest.raises(UserError, match="onnxruntime, openvino, openvino-int8, torch"):
        Segmenter.load(tiny_model, backend="tensorrt")


def test_corrupt_model_files_are_user_errors(tiny_model, tmp_path):
    corrupt = tmp_path / "corrupt.onnx"
    corrupt.write_bytes(b"not an onnx model at all")
    shutil.copy(tiny_model.with_suffix(".json"), corrupt.with_suffix(".json"))
    corrupt.with_suffix(".pt").write_bytes(b"garbage")
    with pytest.raises(UserError, match="corrupt"):
        Segmenter.load(corrupt)
    with pytest.raises(UserError, match="corrupt"):
        Segmenter.load(corrupt, backend="torch")


def test_missing_or_bad_metadata_is_a_user_error(tiny_model, tmp_path):
    model = tmp_path / "m.onnx"
    shutil.copy(tiny_model, model)
    with pytest.raises(UserError, match="metadata .* is missing"):
        Segmenter.load(model)
    model.with_suffix(".json").write_text("{not json")
    with pytest.raises(UserError, match="not valid JSON"):
        Segmenter.load(model)
    model.with_suffix(".json").write_text(json.dumps({"architecture": "unet-tiny"}))
    with pytest.raises(UserError, match="incomplete"):
        Segmenter.load(model)


def test_metrics_at_the_onboard_resolution(tiny_model, tmp_path, frame):
    import cv2

    model = tmp_path / "half.onnx"
    shutil.copy(tiny_model, model)
    metadata = json.loads(tiny_model.with_suffix(".json").read_text())
    metadata["onboard"] = {"metrics_scale": 0.5}
    model.with_suffix(".json").write_text(json.dumps(metadata))
    half, full = Segmenter.load(model), Segmenter.load(tiny_model)
    small = cv2.resize(frame, (32, 24), interpolation=cv2.INTER_AREA)
    assert half.metrics(frame) == pytest.approx(frame_metrics(full.probabilities(small)))
    assert full.metrics(frame) == pytest.approx(frame_metrics(full.probabilities(frame)))
    assert half.probabilities(frame).shape == (48, 64, 3)  # probabilities stay at full resolution


def test_the_shipped_default_model_segments_a_synthetic_frame():
    from mission.synth import synthesize

    segmenter = Segmenter.default()
    metadata = segmenter.info.raw
    assert metadata["architecture"] == "unet-efficientnet-b1"
    assert segmenter.temperature != 1.0 and "temperature_fit" in metadata  # calibrated before shipping
    image, labels, _ = synthesize(1900, 640, 480, 0.0139)  # a held-out seed, camera GSD
    probs = segmenter.probabilities(image)
    pred = probs.argmax(axis=2)
    crop_iou = np.logical_and(pred == 1, labels == 1).sum() / np.logical_or(pred == 1, labels == 1).sum()
    assert crop_iou > 0.6
    cr, cl = segmenter.metrics(image)
    assert abs(cr - (labels > 0).mean()) < 0.1 and 0.5 < cl <= 1.0
