import shutil

import numpy as np
import pytest

from companion.law.config import LawConfig
from companion.law.file import load_law, save_law_config
from ground_tools.calibration.key_points import band_edge_g
from ground_tools.calibration.law import (
    calibrate,
    calibration_record,
    rotated_crop,
    sample_fields,
    sample_frames,
)
from mission.camera import CameraModel
from mission.errors import UserError
from mission.synth import write_synthetic_field
from overfomo.cli import main


class GreennessSegmenter:
    """A stand-in model: vegetation probability from how green a pixel is, so blur smears edges into doubt."""

    temperature = 1.0

    def probabilities(self, rgb):
        rgb = rgb.astype(np.float32)
        green = np.clip((rgb[..., 1] - 0.5 * (rgb[..., 0] + rgb[..., 2])) / 40.0, 0.0, 1.0)
        return np.stack([1.0 - green, 0.7 * green, 0.3 * green], axis=-1)


@pytest.fixture(scope="module")
def field_dir(tmp_path_factory):
    return write_synthetic_field(tmp_path_factory.mktemp("calib") / "field", seed=5, size_m=(12.0, 16.0))


def test_sampled_frames_are_camera_sized_deterministic_and_on_the_mosaic(field_dir):
    ortho = field_dir / "orthomosaic.tif"
    frames = sample_frames(ortho, count=3, rng=np.random.default_rng(1))
    again = sample_frames(ortho, count=3, rng=np.random.default_rng(1))
    assert [f.shape for f in frames] == [(480, 640, 3)] * 3
    assert all(f.dtype == np.uint8 for f in frames)
    assert all(np.array_equal(a, b) for a, b in zip(frames, again, strict=True))
    assert all(np.mean(np.all(f == 0, axis=-1)) <= 0.05 for f in frames)
    assert not np.array_equal(frames[0], frames[1])


def test_rotated_crop_turns_the_heading_to_the_top():
    view = np.zeros((101, 101), dtype=np.uint8)
    view[50, 56:68] = 255  # a mark due east of the centre
    frame = rotated_crop(view, 90.0, 41, 41)  # flying east: east is up
    rows, cols = np.nonzero(frame)
    assert rows.size and rows.max() < 17 and rows.min() >= 1 and abs(cols.mean() - 20) < 1.5


def test_a_mosaic_smaller_than_a_frame_is_refused(tmp_path):
    ortho = write_synthetic_field(tmp_path / "small", seed=6, size_m=(6.0, 6.0)) / "orthomosaic.tif"
    with pytest.raises(UserError, match="needs"):
        sample_frames(ortho, count=1, rng=np.random.default_rng(0), camera=CameraModel())


def test_calibration_on_real_frames_gives_a_law_that_brakes_on_blur(field_dir, tmp_path):
    frames = sample_frames(field_dir / "orthomosaic.tif", count=3, rng=np.random.default_rng(2))
    sweep, key_points = calibrate(GreennessSegmenter(), frames, nominal=4.0, q=1.0)
    means = list(sweep.cl_by_speed.values())
    assert means == sorted(means, reverse=True)
    edges = band_edge_g(key_points, sweep.cl_by_speed, nominal=4.0, q=1.0, cr=0.25)
    assert edges["fast"] < 0 < edges["slow"]
    record = calibration_record(
        sweep,
        version="test",
        model="stand-in",
        fields=["f"],
        frames_per_field=3,
        seed=2,
        blur_model="paper",
        w1_fraction=0.5,
        temperature=1.0,
    )
    path = save_law_config(
        tmp_path / "law.toml", LawConfig(nominal=4.0, q=1.0, key_points=key_points, calibration=record)
    )
    law = load_law(path).law
    assert law.key_points == key_points and law.nominal == 4.0
    assert law.calibration["speeds_mps"] == [3.0, 3.5, 4.0, 4.5, 5.0]
    assert law.calibration["blur_px"] == [3.0, 4.0, 5.0, 6.0, 7.0]


def test_sampling_and_measuring_report_their_progress(field_dir):
    reports = []

    def record(task, done, total, note=""):
        reports.append((task, done, total))

    ortho = field_dir / "orthomosaic.tif"
    frames = sample_fields([ortho, ortho], count_per_field=2, rng=np.random.default_rng(4), progress=record)
    assert len(frames) == 4
    assert reports == [("sampling frames", done, 2) for done in range(3)]
    reports.clear()
    calibrate(GreennessSegmenter(), frames, nominal=4.0, q=1.0, progress=record)
    assert reports == [("measuring cl", done, 4) for done in range(5)]


def test_min_cr_calibrates_on_the_vegetated_frames_only(field_dir):
    frames = sample_frames(field_dir / "orthomosaic.tif", count=6, rng=np.random.default_rng(3))
    everything, _ = calibrate(GreennessSegmenter(), frames, nominal=4.0, q=1.0)
    sharp_cr = everything.cr[0]
    threshold = float(np.median(sharp_cr))
    vegetated, _ = calibrate(GreennessSegmenter(), frames, nominal=4.0, q=1.0, min_cr=threshold)
    keep = sharp_cr >= threshold
    assert 0 < vegetated.cl.shape[1] == keep.sum() < len(frames)
    assert np.array_equal(vegetated.cl, everything.cl[:, keep]) and np.array_equal(
        vegetated.cr, everything.cr[:, keep]
    )
    with pytest.raises(UserError, match="--min-cr"):
        calibrate(GreennessSegmenter(), frames, nominal=4.0, q=1.0, min_cr=float(sharp_cr.max()) + 0.01)


@pytest.mark.parametrize(
    "extra,match",
    [
        (["--model", "{tmp}/missing.onnx"], "does not exist"),
        (["--fields", "{tmp}/outline-only"], "has no orthomosaic.tif"),
        (["--fields", "{tmp}"], "no field.geojson"),
        (["--fields", "{tmp}/nowhere"], "does not exist"),
        (["--nominal", "-3"], "nominal speed"),
        (["--q", "4"], "q must be"),
        (["--q", "0"], "--q must be positive"),
        (["--frames-per-field", "0"], "at least 1"),
        (["--out", "{tmp}/no/law.toml"], "does not exist"),
        (["--w1-fraction", "2"], "w1-fraction"),
        (["--min-cr", "1.5"], "min-cr"),
        (["--cr-points", "0.3", "0.2", "0.4"], "strictly increasing"),
        (["--nominal", "fast"], "invalid float"),
        (["--knots", "1"], "--knots must be from 2"),
        (["--knots", "7"], "--knots is for --cr-conditioned"),
        (["--smoothing-frames", "0"], "smoothing_frames"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_writes_nothing(field_dir, tmp_path, capsys, extra, match):
    (tmp_path / "outline-only").mkdir()
    shutil.copy(field_dir / "field.geojson", tmp_path / "outline-only")
    args = {
        "--fields": [str(field_dir)],
        "--nominal": ["4"],
        "--q": ["1"],
        "--out": [str(tmp_path / "law.toml")],
    }
    key, *values = [v.replace("{tmp}", str(tmp_path)) for v in extra]
    args[key] = values
    argv = ["calibrate-law"] + [item for k, v in args.items() for item in (k, *v)]
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own errors
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert match in err and "\n" not in err and "Traceback" not in err
    assert not list(tmp_path.rglob("*.toml")) and not list(tmp_path.rglob(".*.tmp"))


def test_help_names_the_law_file(capsys):
    with pytest.raises(SystemExit):
        main(["calibrate-law", "--help"])
    assert "--law-config" in capsys.readouterr().out


def _greenness_onnx(path, *, gain=40.0, threshold=0.08):
    """A real one-layer ONNX model (a 1 x 1 convolution) whose crop and weed logits grow with greenness:
    it runs through companion.perception.segmenter.Segmenter like any exported model, and blur makes it doubt."""
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    from ground_tools.training.export import INPUT_MEAN, INPUT_STD, base_metadata, write_json_atomic

    mean, std = np.array(INPUT_MEAN), np.array(INPUT_STD)
    weights = np.zeros((3, 3, 1, 1), np.float32)
    bias = np.zeros(3, np.float32)
    # greenness = G - (R + B) / 2 on the 0..1 scale, written in the model's normalised inputs
    weights[1, :, 0, 0] = weights[2, :, 0, 0] = gain * np.array([-0.5 * std[0], std[1], -0.5 * std[2]])
    bias[1] = gain * (mean[1] - 0.5 * mean[0] - 0.5 * mean[2] - threshold)
    bias[2] = bias[1] - np.log(3.0)
    graph = helper.make_graph(
        [helper.make_node("Conv", ["image", "W", "B"], ["logits"])],
        "greenness",
        [helper.make_tensor_value_info("image", TensorProto.FLOAT, [1, 3, None, None])],
        [helper.make_tensor_value_info("logits", TensorProto.FLOAT, [1, 3, None, None])],
        [numpy_helper.from_array(weights, "W"), numpy_helper.from_array(bias, "B")],
    )
    onnx.save(helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)]), str(path))
    write_json_atomic(path.with_suffix(".json"), base_metadata("unet-tiny"))
    return path


def _calibrate_law(model, field, out, *extra):
    return main(
        [
            "calibrate-law",
            "--model",
            str(model),
            "--fields",
            str(field),
            "--nominal",
            "4",
            "--q",
            "1",
            "--out",
            str(out),
            "--frames-per-field",
            "2",
            "--seed",
            "3",
            *extra,
        ]
    )


def test_calibrate_law_end_to_end_with_a_real_onnx_model(field_dir, tmp_path, capsys):
    model = _greenness_onnx(tmp_path / "green.onnx")
    out = tmp_path / "law.toml"
    assert _calibrate_law(model, field_dir, out) == 0
    printed = capsys.readouterr().out
    assert "speed m/s" in printed and "cl key points" in printed and f"wrote {out}" in printed
    law = load_law(out).law
    assert (law.nominal, law.q) == (4.0, 1.0)
    lo, mid, hi = law.key_points.cl_points
    assert lo < mid < hi
    assert law.key_points.cr_points == (0.0, 0.15, 0.40)
    record = law.calibration
    assert (
        record["method"] == "measured"
        and record["model"] == str(model)
        and record["model_temperature"] == 1.0
    )
    assert record["fields"] == [f"synthetic-5 ({field_dir})"] and record["frames_per_field"] == 2
    assert record["cl_mean"][2] == pytest.approx(mid, abs=1e-6)
    assert law.G(0.25, lo) < 0 < law.G(0.25, hi)
    again = tmp_path / "again.toml"
    assert _calibrate_law(model, field_dir, again) == 0
    assert load_law(again).law.key_points == law.key_points  # same seed, same frames, same law


def test_a_corrupt_model_is_one_line_and_no_law_file(field_dir, tmp_path, capsys):
    model = _greenness_onnx(tmp_path / "green.onnx")
    model.write_bytes(b"not a model")
    out = tmp_path / "law.toml"
    out.write_text("# an older law file stays as it was\n")
    assert _calibrate_law(model, field_dir, out) == 2
    assert "cannot be loaded" in capsys.readouterr().err
    assert out.read_text() == "# an older law file stays as it was\n"


def test_calibrate_law_cr_conditioned_writes_the_conditioned_kind(field_dir, tmp_path, capsys):
    from companion.law.g_law import g1
    from companion.law.speed_law import CrConditionedLaw

    model = _greenness_onnx(tmp_path / "green.onnx")
    out = tmp_path / "law.toml"
    assert (
        _calibrate_law(
            model,
            field_dir,
            out,
            "--cr-conditioned",
            "--knots",
            "3",
            "--smoothing-frames",
            "2",
            "--frames-per-field",
            "4",
            "--min-cr",
            "0",
        )
        == 0
    )
    printed = capsys.readouterr().out
    assert "mean cl - expected" in printed and "cl expected at the nominal speed" in printed
    law = load_law(out).law
    assert isinstance(law, CrConditionedLaw) and law.smoothing_frames == 2
    assert 2 <= len(law.cl_expectation.cr_knots) <= 3
    lo, mid, hi = law.key_points.cl_points
    assert lo < mid < hi
    record = law.calibration
    assert record["method"] == "measured" and len(record["cl_deviation_mean"]) == 5
    assert record["cl_deviation_mean"][2] == pytest.approx(0.0, abs=1e-6)
    assert record["cl_mean"][2] == pytest.approx(mid, abs=1e-6)  # the break-point: the mean cl at the nominal
    # A frame exactly as confident as its cover leads one to expect sits at the break-point.
    cr = law.cl_expectation.cr_knots[0]
    assert law.key_points.w1_centre == mid
    assert law.frame_G(cr, law.cl_expectation.expected(cr)) == pytest.approx(g1(cr, law.key_points))
