"""companion.perception.segmenter: cr/cl on hand-built probability maps, the Segmenter's backends, the automatic choice
among them (with its fallbacks when OpenVINO or the int8 files are missing), and its errors."""

from __future__ import annotations

import importlib.util
import json
import shutil
import subprocess
import sys

import numpy as np
import pytest
from inference_tolerance import metrics_tolerance

from companion.perception.segmenter import (
    Segmenter,
    frame_metrics,
    load_segmenter,
    metrics_from_signed_top,
    pad_to_multiple,
    softmax_hwc,
)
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


@pytest.mark.parametrize(
    "bad", [np.zeros((4, 4)), np.zeros((4, 4, 2)), np.zeros((0, 4, 3)), np.zeros((2, 2, 3), int)]
)
def test_frame_metrics_rejects_bad_maps(bad):
    with pytest.raises(UserError):
        frame_metrics(bad)


@pytest.mark.parametrize("seed", range(4))
def test_metrics_from_a_signed_top_map_are_frame_metrics(seed):
    rng = np.random.default_rng(seed)
    classes = rng.integers(0, 3, size=(6, 7)) * (rng.random((6, 7)) < 0.4 + 0.2 * seed)
    probs = _probs(classes, rng.uniform(0.4, 1.0, size=(6, 7)))
    signed = np.where(probs.argmax(axis=2) != 0, probs.max(axis=2), -probs.max(axis=2))
    assert metrics_from_signed_top(signed) == pytest.approx(frame_metrics(probs), abs=1e-12)


def test_metrics_from_a_signed_top_map_without_vegetation():
    signed = -np.linspace(0.4, 1.0, 12).reshape(3, 4)
    assert metrics_from_signed_top(signed) == (0.0, pytest.approx(0.7))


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


@pytest.fixture(scope="module")
def frame() -> np.ndarray:
    return np.random.default_rng(3).integers(0, 256, size=(48, 64, 3), dtype=np.uint8)


def test_onnxruntime_and_torch_agree(tiny_model, frame):
    ort_probs = Segmenter.load(tiny_model, backend="onnxruntime").probabilities(frame)
    torch_probs = Segmenter.load(tiny_model, backend="torch").probabilities(frame)
    assert ort_probs.shape == (48, 64, 3) and ort_probs.dtype == np.float32
    assert np.allclose(ort_probs.sum(axis=2), 1.0, atol=1e-5)
    # NAME.pt holds the weights in fp16 (the ONNX graph was exported from the fp32 model): they agree to
    # fp16's rounding, and the classes to 99.9 % of the pixels
    assert np.abs(ort_probs - torch_probs).max() <= 2e-2
    assert (ort_probs.argmax(axis=2) == torch_probs.argmax(axis=2)).mean() >= 0.999


def test_temperature_from_the_metadata_is_applied(tiny_model, frame):
    segmenter = Segmenter.load(tiny_model, backend="onnxruntime")
    assert segmenter.temperature == 1.5
    expected = softmax_hwc(segmenter.logits(frame), 1.5)
    assert np.allclose(segmenter.probabilities(frame), expected, atol=1e-6)
    assert not np.allclose(segmenter.probabilities(frame, temperature=1.0), expected, atol=1e-4)


@pytest.mark.parametrize("backend", ["onnxruntime", "openvino"])
def test_sizes_off_the_stride_are_padded_and_cropped_back(tiny_model, backend):
    if backend == "openvino":
        pytest.importorskip("openvino")
    segmenter = Segmenter.load(tiny_model, backend=backend)
    odd = np.random.default_rng(4).integers(0, 256, size=(45, 61, 3), dtype=np.uint8)
    probs = segmenter.probabilities(odd)
    assert probs.shape == (45, 61, 3)
    cr, cl = segmenter.metrics(odd)
    # the fused metrics crop the padding too
    assert (cr, cl) == pytest.approx(frame_metrics(probs), abs=metrics_tolerance(segmenter))
    assert 0.0 <= cr <= 1.0 and 1 / 3 <= cl <= 1.0
    # The class map the companion logs: the argmax, cropped as cr was, and cr is its share of plants exactly.
    analysis = segmenter.analyse(odd)
    assert analysis.classes.shape == (45, 61) and analysis.classes.dtype == np.uint8
    assert float((analysis.classes > 0).mean()) == analysis.cr == cr
    assert (analysis.classes == probs.argmax(axis=2)).mean() > 0.99  # fp rounding may flip a near tie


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
    with pytest.raises(UserError, match="onnxruntime, openvino, openvino-fp32, openvino-int8, torch"):
        Segmenter.load(tiny_model, backend="tensorrt")


def test_corrupt_model_files_are_user_errors(tiny_model, tmp_path):
    corrupt = tmp_path / "corrupt.onnx"
    corrupt.write_bytes(b"not an onnx model at all")
    shutil.copy(tiny_model.with_suffix(".json"), corrupt.with_suffix(".json"))
    corrupt.with_suffix(".pt").write_bytes(b"garbage")
    for backend in (
        None,
        "onnxruntime",
        "torch",
    ):  # the default too: a corrupt file is no reason to fall back
        with pytest.raises(UserError, match="corrupt"):
            Segmenter.load(corrupt, backend=backend)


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
    half, full = Segmenter.load(model, "onnxruntime"), Segmenter.load(tiny_model, "onnxruntime")
    small = cv2.resize(frame, (32, 24), interpolation=cv2.INTER_AREA)
    assert half.metrics(frame) == pytest.approx(frame_metrics(full.probabilities(small)))
    assert full.metrics(frame) == pytest.approx(frame_metrics(full.probabilities(frame)))
    assert half.probabilities(frame).shape == (48, 64, 3)  # probabilities stay at full resolution
    # the class map is the one the metrics were counted on: at the onboard resolution
    assert half.analyse(frame).classes.shape == (24, 32)
    assert np.array_equal(half.analyse(frame).classes, full.probabilities(small).argmax(axis=2))


def test_the_shipped_default_model_segments_a_synthetic_frame():
    from companion.perception.architectures import ARCHITECTURES
    from mission.synth import synthesize

    segmenter = Segmenter.default()
    metadata = segmenter.info.raw
    assert metadata["architecture"] in ARCHITECTURES
    assert segmenter.temperature != 1.0 and "temperature_fit" in metadata  # calibrated before shipping
    image, labels, _ = synthesize(1900, 640, 480, 0.0139)  # a held-out seed, camera GSD
    probs = segmenter.probabilities(image)
    pred = probs.argmax(axis=2)
    crop_iou = np.logical_and(pred == 1, labels == 1).sum() / np.logical_or(pred == 1, labels == 1).sum()
    assert crop_iou > 0.6
    cr, cl = segmenter.metrics(image)
    assert abs(cr - (labels > 0).mean()) < 0.1 and 0.5 < cl <= 1.0


# --- the automatic choice of backend -----------------------------------------------------------------------


def _model_copy(tiny_model, folder, *, int8_file: str | None = None):
    """The tiny model's NAME.onnx + NAME.json in `folder`; `int8_file`: an int8 version its NAME.json names."""
    model = folder / "net.onnx"
    shutil.copy(tiny_model, model)
    metadata = json.loads(tiny_model.with_suffix(".json").read_text())
    if int8_file is not None:
        metadata["int8"] = {"file": int8_file}
    model.with_suffix(".json").write_text(json.dumps(metadata))
    return model


def test_without_int8_files_the_default_is_openvino_with_a_warning(tiny_model, tmp_path, frame, caplog):
    pytest.importorskip("openvino")
    never_quantized = _model_copy(tiny_model, tmp_path)
    caplog.set_level("INFO", logger="companion")
    assert Segmenter.load(never_quantized).backend == "openvino"
    warnings = [r.getMessage() for r in caplog.records if r.levelname == "WARNING"]
    assert len(warnings) == 1 and "openvino-int8" in warnings[0] and "no int8 version" in warnings[0]
    assert any("runs on openvino (the fastest installed" in r.getMessage() for r in caplog.records)

    caplog.clear()
    (tmp_path / "copied").mkdir()
    # NAME.json names an int8 model that was not copied along
    files_gone = _model_copy(tiny_model, tmp_path / "copied", int8_file="net.int8.xml")
    segmenter = Segmenter.load(files_gone)
    assert segmenter.backend == "openvino"
    assert any(
        "net.int8.xml and net.int8.bin" in r.getMessage() and "missing" in r.getMessage()
        for r in caplog.records
        if r.levelname == "WARNING"
    )
    reference = Segmenter.load(files_gone, backend="onnxruntime")
    assert segmenter.metrics(frame) == pytest.approx(
        reference.metrics(frame), abs=metrics_tolerance(segmenter, reference)
    )


def test_without_openvino_the_default_is_onnxruntime_with_warnings(tiny_model, monkeypatch, caplog):
    # A host without the openvino extra: `import openvino` fails as it would there.
    monkeypatch.setitem(sys.modules, "openvino", None)
    caplog.set_level("WARNING", logger="companion")
    segmenter = Segmenter.load(tiny_model)
    assert segmenter.backend == "onnxruntime"
    warnings = [r.getMessage() for r in caplog.records]
    assert [w.split(":")[0] for w in warnings] == ["not using openvino-int8", "not using openvino"]
    assert all("pip install -e '.[openvino]'" in w for w in warnings)
    # asked for by name, the missing package is an error that says how to install it
    with pytest.raises(UserError, match=r"needs the openvino package: pip install"):
        Segmenter.load(tiny_model, backend="openvino")


def test_a_named_int8_file_that_is_missing_is_an_error_when_asked_for(tiny_model, tmp_path):
    model = _model_copy(tiny_model, tmp_path, int8_file="net.int8.xml")
    with pytest.raises(
        UserError,
        match=r"the int8 model net\.int8\.xml and net\.int8\.bin that net\.json names is "
        r"missing",
    ) as caught:
        Segmenter.load(model, backend="openvino-int8")
    assert "\n" not in str(caught.value)


def test_the_backend_chosen_is_named_in_the_flight_log(tiny_model, tmp_path):
    from companion.log.flight_log import FlightLogWriter, read_flight_log
    from companion.log.metadata import _describe_segmenter

    segmenter = load_segmenter(tiny_model)
    with FlightLogWriter(tmp_path / "log", {"model": _describe_segmenter(segmenter, tiny_model)}):
        pass
    described = read_flight_log(tmp_path / "log").metadata["model"]
    assert described["backend"] == segmenter.backend
    assert described["backend"] == ("openvino" if importlib.util.find_spec("openvino") else "onnxruntime")
    assert described["path"] == str(tiny_model) and described["temperature"] == 1.5


def test_load_segmenter_takes_the_default_model_and_warms_up(tiny_model):
    from companion.perception.segmenter import DEFAULT_MODEL

    assert load_segmenter(None, "onnxruntime").path == DEFAULT_MODEL
    pytest.importorskip("openvino")
    assert load_segmenter(tiny_model, "openvino").runner.compiled_shapes == []
    warmed = load_segmenter(tiny_model, "openvino", warm_up_hw=(48, 64))
    assert warmed.runner.compiled_shapes == [(1, 48, 64, 3)]  # the first frame's graph is ready


def test_fly_rejects_an_unknown_backend_in_one_line():
    run = [sys.executable, "-m", "overfomo", "fly", "--field", "F", "--backend", "tensorrt"]
    result = subprocess.run(run, capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert "invalid choice: 'tensorrt'" in result.stderr and "openvino-int8" in result.stderr


@pytest.mark.parametrize("backend", ["openvino", "openvino-fp32", "onnxruntime"])
def test_one_segmenter_serves_two_threads_at_once(tiny_model, backend):
    # The evaluation scores two flights at once from one segmenter (--jobs 2); an OpenVINO infer request
    # used by two threads raises "Infer Request is busy".
    if backend.startswith("openvino"):
        pytest.importorskip("openvino")
    from concurrent.futures import ThreadPoolExecutor

    frame = np.random.default_rng(4).integers(0, 256, size=(240, 320, 3), dtype=np.uint8)
    segmenter = Segmenter.load(tiny_model, backend=backend)
    expected = segmenter.logits(frame)
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda _: segmenter.logits(frame), range(64)))
    assert all(np.array_equal(r, expected) for r in results)


def test_the_fp32_backend_matches_onnxruntime(tiny_model, frame):
    pytest.importorskip("openvino")
    fp32 = Segmenter.load(tiny_model, backend="openvino-fp32")
    assert fp32.backend == "openvino-fp32" and fp32.runner.precision == "f32"
    reference = Segmenter.load(tiny_model, backend="onnxruntime").logits(frame)
    assert np.abs(fp32.logits(frame) - reference).max() < 1e-4
