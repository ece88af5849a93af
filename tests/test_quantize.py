"""The int8 OpenVINO route: `overfomo train --quantize` writes NAME.int8.xml/.bin beside NAME.onnx, the
`openvino-int8` backend runs it (by default, once it exists), it agrees with the fp32 model (checked before
writing: the decoder and head stay fp32 where whole-network int8 moves too many labels, and nothing is written
where that fails too), and broken int8 files are one-line errors."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from inference_tolerance import metrics_tolerance

ov = pytest.importorskip("openvino")
pytest.importorskip("nncf")
torch = pytest.importorskip("torch")

from companion.perception.architectures import build_model  # noqa: E402
from companion.perception.segmenter import Segmenter, frame_metrics  # noqa: E402
from ground_tools.training.export import base_metadata, export_model_files  # noqa: E402
from ground_tools.training.quantize import (  # noqa: E402
    FP32_SCOPES,
    calibration_inputs,
    label_agreement,
    network_labels,
    quantize_model,
    quantize_network,
)
from mission.errors import UserError  # noqa: E402
from mission.synth import synthesize  # noqa: E402
from overfomo.cli import main  # noqa: E402

ENCODER_ONLY = ("decoder", "segmentation_head")  # what the fallback keeps in fp32
# The random tiny model's logits are close to ties, so its int8 labels agree with fp32 on only 97-98 % of the
# pixels (a trained model: 99.5 % and more). Tests about other things than the check accept any agreement.
ANY_AGREEMENT = 0.0


@pytest.fixture(scope="module")
def frames():
    image, _, _ = synthesize(1990, 256, 320, 0.0139)
    return [image[y : y + 96, x : x + 128] for y in (0, 96) for x in (0, 128)]


@pytest.fixture(scope="module")
def exported_tiny_model(tmp_path_factory):
    torch.manual_seed(0)
    model = build_model("unet-tiny").eval()
    out = tmp_path_factory.mktemp("exported") / "tiny.onnx"
    return export_model_files(model, out, base_metadata("unet-tiny"), with_state_dict=False)


@pytest.fixture()
def tiny_model(exported_tiny_model, tmp_path):
    """A fresh copy per test: quantizing writes beside the model and edits its NAME.json."""
    for kind in ("onnx", "json"):
        shutil.copy(exported_tiny_model[kind], tmp_path)
    return tmp_path / "tiny.onnx"


def test_quantized_model_runs_in_openvino_and_agrees_with_fp32(tiny_model, frames):
    result = quantize_model(
        Segmenter.load(tiny_model, "onnxruntime"), frames, blur_px=(1.0, 5.0), min_agreement=0.95
    )
    assert result.path == tiny_model.with_name("tiny.int8.xml") and result.path.with_suffix(".bin").is_file()
    assert result.inputs == len(frames) * 2
    # good enough as a whole, so nothing is kept in fp32
    assert result.fp32_scope == () and 0.95 <= result.label_agreement < 1.0
    entry = json.loads(tiny_model.with_suffix(".json").read_text())["int8"]
    assert entry["file"] == "tiny.int8.xml" and entry["frames"] == len(frames)
    assert entry["fp32_scope"] == [] and entry["rejected"] == [] and entry["min_label_agreement"] == 0.95
    assert entry["label_agreement"] == pytest.approx(result.label_agreement, abs=1e-5)
    reference = Segmenter.load(tiny_model, "onnxruntime")
    int8 = Segmenter.load(tiny_model, backend="openvino-int8")
    assert int8.backend == "openvino-int8"
    assert Segmenter.load(tiny_model).backend == "openvino-int8"  # the default, now that it exists
    for frame in frames:
        expected, got = reference.probabilities(frame), int8.probabilities(frame)
        assert got.shape == expected.shape and got.dtype == np.float32
        assert np.abs(got - expected).max() < 0.1  # int8 moves probabilities a little, not the picture
        assert abs(frame_metrics(got)[1] - frame_metrics(expected)[1]) < 0.03
        logits_fp32, logits_int8 = reference.logits(frame), int8.logits(frame)
        assert np.corrcoef(logits_fp32.ravel(), logits_int8.ravel())[0, 1] > 0.98
        # the metrics fused into the int8 graph are those of its own probability map
        assert int8.metrics(frame) == pytest.approx(frame_metrics(got), abs=metrics_tolerance(int8))
    # a different frame size compiles its own static graph and still gives the right shape
    assert int8.probabilities(frames[0][:64, :96]).shape == (64, 96, 3)


def test_label_agreement_is_the_share_of_pixels_with_the_reference_label():
    reference = [np.array([[0, 1], [2, 2]], np.uint8), np.array([[1, 1]], np.uint8)]
    labels = [np.array([[0, 2], [2, 2]], np.uint8), np.array([[1, 0]], np.uint8)]
    assert label_agreement(reference, labels) == pytest.approx(4 / 6)
    assert label_agreement(reference, reference) == 1.0


def test_where_whole_network_int8_moves_labels_the_decoder_and_head_stay_fp32(tiny_model, frames):
    segmenter = Segmenter.load(tiny_model, "onnxruntime")
    inputs = calibration_inputs(segmenter, frames, (1.0, 5.0))
    network = ov.convert_model(str(tiny_model))
    reference = network_labels(network, inputs)
    whole, encoder_only = (
        label_agreement(reference, network_labels(quantize_network(network, inputs, scope), inputs))
        for scope in FP32_SCOPES
    )
    assert FP32_SCOPES == ((), ENCODER_ONLY)
    assert whole < encoder_only < 1.0  # the premise: the fp32 decoder keeps more labels, not all
    # a bar between the two: the whole-network int8 falls below it, the encoder-only int8 clears it
    bar = (whole + encoder_only) / 2
    result = quantize_model(segmenter, frames, blur_px=(1.0, 5.0), min_agreement=bar)
    assert result.fp32_scope == ENCODER_ONLY and result.label_agreement == pytest.approx(encoder_only)
    entry = json.loads(tiny_model.with_suffix(".json").read_text())["int8"]
    assert entry["fp32_scope"] == list(ENCODER_ONLY) and entry["min_label_agreement"] == bar
    assert entry["label_agreement"] == pytest.approx(encoder_only, abs=1e-5)
    assert entry["rejected"] == [{"fp32_scope": [], "label_agreement": pytest.approx(whole, abs=1e-5)}]
    # what was written is the encoder-only model: int8 in the encoder, no quantizer in the decoder or head
    quantizers = [
        op.get_friendly_name()
        for op in ov.Core().read_model(str(result.path)).get_ops()
        if op.get_type_name() == "FakeQuantize"
    ]
    assert any("encoder" in name for name in quantizers)
    assert not any(module in name for name in quantizers for module in ENCODER_ONLY)
    int8 = Segmenter.load(tiny_model, backend="openvino-int8")
    agree = np.mean([(int8.logits(f).argmax(0) == segmenter.logits(f).argmax(0)).mean() for f in frames])
    assert agree >= bar - 0.01  # the file flies with about the agreement that was measured


def test_int8_that_moves_labels_either_way_is_refused_and_writes_nothing(tiny_model, frames, tmp_path):
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    with pytest.raises(UserError, match="moves too many labels") as caught:
        # every label, which the tiny model's near-ties never give at int8
        quantize_model(Segmenter.load(tiny_model, "onnxruntime"), frames, blur_px=(1.0,), min_agreement=1.0)
    message = str(caught.value)
    assert "\n" not in message and "no int8 model written" in message
    assert "(whole network int8)" in message and "(decoder and segmentation_head in fp32)" in message
    # no int8 files, and NAME.json as it was
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before
    with pytest.raises(UserError, match="no int8 version"):
        Segmenter.load(tiny_model, backend="openvino-int8")


def test_int8_backend_without_an_int8_model_says_how_to_make_one(tiny_model):
    with pytest.raises(UserError, match="--quantize"):
        Segmenter.load(tiny_model, backend="openvino-int8")


def test_int8_backend_with_a_missing_bin_file_is_a_user_error(tiny_model, frames, caplog):
    quantize_model(
        Segmenter.load(tiny_model, "onnxruntime"), frames[:1], blur_px=(1.0,), min_agreement=ANY_AGREEMENT
    )
    tiny_model.with_name("tiny.int8.bin").unlink()
    with pytest.raises(UserError, match=r"int8 model tiny\.int8\.bin that tiny\.json names is missing"):
        Segmenter.load(tiny_model, backend="openvino-int8")
    caplog.set_level("WARNING", logger="companion")
    assert Segmenter.load(tiny_model).backend == "openvino"  # by default: the next fastest, with a warning
    assert "tiny.int8.bin that tiny.json names is missing" in caplog.text


def test_a_truncated_int8_bin_is_a_one_line_error(tiny_model, frames, field, capsys):
    quantize_model(
        Segmenter.load(tiny_model, "onnxruntime"), frames[:1], blur_px=(1.0,), min_agreement=ANY_AGREEMENT
    )
    weights = tiny_model.with_name("tiny.int8.bin")
    weights.write_bytes(weights.read_bytes()[: weights.stat().st_size // 2])
    for backend in ("openvino-int8", None):  # no fallback by default: the files are there, but broken
        with pytest.raises(UserError, match="corrupt or truncated") as caught:
            Segmenter.load(tiny_model, backend=backend)
        assert "\n" not in str(caught.value) and "tiny.int8.xml" in str(caught.value)
    assert main(["fly", "--field", str(field.folder), "--model", str(tiny_model), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("overfomo fly: error: model ") and "truncated" in err[-1]


def test_quantize_cli_bad_input_exits_2_and_writes_nothing(tiny_model, tmp_path, capsys):
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["train", "--quantize", str(tiny_model)]) == 2
    assert "held-out fields" in capsys.readouterr().err
    assert main(["train", "--quantize", str(tmp_path / "none.onnx"), "--synthetic", "1990"]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == before
