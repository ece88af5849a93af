"""Per-frame IoU against blur (ground_tools.scoring.frame_scores, `overfomo frame-iou`): the truth under a frame at
its true pose is what the camera emulator saw, the binning maths, the blur each flight was rendered with,
and the refusals."""

import json
from dataclasses import replace

import numpy as np
import pytest
from cli_fixtures import run_cli
from ground_fixtures import copy_field, write_flight

from companion.log.flight_log import read_flight_log
from ground_tools.scoring.frame_scores import BlurSetting, FieldTruth, FrameScore, score_flight, survey_frames
from ground_tools.scoring.frame_summary import bin_by_blur, by_flight, csv_text
from mission.camera import CameraModel
from sitl_bridge.camera.emulator import CameraEmulator, frame_blur_px

# Painted orthomosaic colours (soil, crop, weed): a segmenter that reads them back knows the answer.
PALETTE = np.array([(120, 90, 60), (40, 200, 60), (230, 40, 40)], np.float32)


class PaletteSegmenter:
    """The class of the nearest palette colour: on a field painted in PALETTE, its errors are only what the
    camera's reduction and resampling did to the labels."""

    def probabilities(self, rgb):
        distance = np.linalg.norm(rgb[..., None, :].astype(np.float32) - PALETTE, axis=-1)
        return np.eye(3, dtype=np.float32)[np.argmin(distance, axis=-1)]


@pytest.fixture(scope="module")
def painted(field, tmp_path_factory):
    """A copy of the session's synthetic field whose orthomosaic is its labels painted in PALETTE."""
    import rasterio

    info = copy_field(field, tmp_path_factory.mktemp("painted") / "painted")
    with rasterio.open(info.folder / "labels.tif") as src:
        labels = src.read(1)
    with rasterio.open(info.folder / "orthomosaic.tif", "r+") as dst:
        rgb = PALETTE.astype(np.uint8)[np.clip(labels, 0, 2)]
        dst.write(np.moveaxis(rgb, -1, 0)[: dst.count])
    return info


def centre_poses(field):
    """(east, north, yaw) of four frames that lie on the field at different headings."""
    t = field.transform
    east, north = t.c + field.size_m[0] / 2, t.f - field.size_m[1] / 2
    return [
        (east, north, 0.0),
        (east + 1.0, north - 1.5, 37.0),
        (east - 0.5, north + 2.0, 180.0),
        (east, north, 90.0),
    ]


def with_true_pose(log, *, shift_m: float = 0.0):
    """Copy each frame's geotag into the true_* keys the companion logs from the bridge's camera header,
    `shift_m` metres north of where the frame was rendered."""
    path = log / "frames.jsonl"
    records = [json.loads(line) for line in path.read_text().splitlines()]
    for r in records:
        r.update(
            true_lat=r["lat"] + shift_m / 111_200.0,
            true_lon=r["lon"],
            true_alt=r["alt"],
            true_yaw=r["yaw"],
            true_speed=r["speed"],
        )
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    return log


def pooled(scores, name):
    inter = sum(getattr(s, f"inter_{name}") for s in scores)
    return inter / sum(getattr(s, f"union_{name}") for s in scores)


def test_the_truth_at_the_true_pose_is_what_the_camera_saw(painted, tmp_path):
    camera = CameraModel()
    truth = FieldTruth.from_field_dir(painted.folder, camera)
    # the labels lie on the grid the emulator renders from
    assert (
        truth.transform
        == CameraEmulator.from_file(painted.folder / "orthomosaic.tif", camera).mosaic.transform
    )
    meta = {"law": {"kind": "constant", "nominal_mps": 2.0}}
    log = with_true_pose(
        write_flight(tmp_path / "log", painted, blur=False, poses=centre_poses(painted), metadata=meta)
    )
    flight = read_flight_log(log)
    frames = survey_frames(flight, camera)
    assert len(frames) == 4
    scores = score_flight(
        flight, frames, truth, PaletteSegmenter(), flight_name="f", blur=BlurSetting(blur=False)
    )
    assert [s.blur_px for s in scores] == [0.0] * 4 and {s.nominal_mps for s in scores} == {2.0}
    assert min(s.true_cr for s in scores) > 0.02  # the frames see plants: the comparison means something
    crop, weed = pooled(scores, "crop"), pooled(scores, "weed")
    assert crop > 0.9 and weed > 0.7  # thin weeds lose pixels to the camera's reduction, not to the geometry

    def shifted(north_m: float, east_m: float) -> list[FrameScore]:
        moved = [
            (r, replace(p, lat=p.lat + north_m / 111_200.0, lon=p.lon + east_m / 70_600.0)) for r, p in frames
        ]
        return score_flight(
            flight, moved, truth, PaletteSegmenter(), flight_name="f", blur=BlurSetting(blur=False)
        )

    # aligned to the sub-pixel: half a camera pixel (0.7 cm) off in any direction scores lower ...
    for north_m, east_m in ((0.007, 0.0), (-0.007, 0.0), (0.0, 0.007), (0.0, -0.007)):
        off = shifted(north_m, east_m)
        assert pooled(off, "crop") < crop and pooled(off, "weed") < weed
    # ... and the truth 15 cm (about 11 camera pixels) away much lower
    far = shifted(0.15, 0.0)
    assert pooled(far, "crop") < crop - 0.2 and pooled(far, "weed") < weed - 0.3


def test_survey_frames_skip_take_off_and_frames_without_a_true_pose(painted, tmp_path):
    camera = CameraModel()
    log = write_flight(tmp_path / "log", painted, poses=centre_poses(painted))
    assert survey_frames(read_flight_log(log), camera) == []  # no true pose: not a simulated flight
    with_true_pose(log)
    path = log / "frames.jsonl"
    records = [json.loads(line) for line in path.read_text().splitlines()]
    records[0]["t"] = -1.0  # before mission_start
    records[1]["true_alt"] = 3.0  # climbing: far below the survey altitude
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    kept = survey_frames(read_flight_log(log), camera)
    assert [r["seq"] for r, _ in kept] == [2, 3]
    assert [r["seq"] for r, _ in survey_frames(read_flight_log(log), camera, every=2)] == [2]


def test_a_frames_blur_is_the_bridges(painted, tmp_path):
    camera = CameraModel()
    truth = FieldTruth.from_field_dir(painted.folder, camera)
    log = with_true_pose(write_flight(tmp_path / "log", painted, speed=4.0, poses=centre_poses(painted)[:2]))
    flight = read_flight_log(log)
    frames = survey_frames(flight, camera)
    cases = {
        BlurSetting(): frame_blur_px(camera, 4.0, 10.0),  # the paper's law: 5 px
        BlurSetting(exposure_s=0.004): frame_blur_px(camera, 4.0, 10.0, 0.004),
        BlurSetting(blur=False): 0.0,
    }
    for setting, expected in cases.items():
        scores = score_flight(flight, frames, truth, PaletteSegmenter(), flight_name="f", blur=setting)
        assert [s.blur_px for s in scores] == pytest.approx([expected] * 2)
    assert cases[BlurSetting()] == 5.0


def test_a_logged_blur_is_the_frames_whatever_the_setting(painted, tmp_path):
    # The companion logs the bridge's camera header's blur_px: that is the blur the frame was rendered with.
    camera = CameraModel()
    truth = FieldTruth.from_field_dir(painted.folder, camera)
    log = with_true_pose(write_flight(tmp_path / "log", painted, speed=4.0, poses=centre_poses(painted)[:2]))
    path = log / "frames.jsonl"
    records = [json.loads(line) for line in path.read_text().splitlines()]
    for record, blur in zip(records, (2.5, 0.0), strict=True):
        record["blur_px"] = blur
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    flight = read_flight_log(log)
    scores = score_flight(
        flight, survey_frames(flight, camera), truth, PaletteSegmenter(), flight_name="f", blur=BlurSetting()
    )
    assert [s.blur_px for s in scores] == [2.5, 0.0]


def test_the_blur_setting_comes_from_the_bridges_command_line(tmp_path):
    from overfomo.commands.frame_iou import bridge_blur

    log = tmp_path / "stc-pa-2" / "log"
    log.mkdir(parents=True)
    assert bridge_blur(log).blur  # no sitl.log: the bridge's default
    line = "/x/python -m overfomo sitl --field F --lockstep --mavlink udpout://127.0.0.1:1 --exit-on-landed"
    sitl_log = log.parent / "sitl.log"
    sitl_log.write_text(line + " --no-blur\nsitl ready\n")
    assert not bridge_blur(log).blur
    sitl_log.write_text(line + " --exposure 0.004\n")
    setting = bridge_blur(log)
    assert setting.blur and setting.exposure_s == 0.004 and setting.source == str(sitl_log)


def score(blur, cr, crop=(8, 10), weed=(1, 4), flight="a"):
    return FrameScore(
        field="f",
        flight=flight,
        nominal_mps=3.0,
        seq=0,
        speed_mps=3.0,
        blur_px=blur,
        true_cr=cr,
        inter_crop=crop[0],
        union_crop=crop[1],
        inter_weed=weed[0],
        union_weed=weed[1],
    )


def test_binning_pools_intersections_and_unions_of_vegetated_frames():
    scores = [
        score(0.0, 0.5, weed=(0, 0)),  # no weed in truth or prediction: no weed IoU
        score(0.0, 0.5, crop=(6, 10), weed=(9, 10)),
        score(1.0, 0.3),
        score(3.0, 0.2, weed=(1, 2)),
        score(3.5, 0.2, weed=(0, 98)),
        score(3.0, 0.05, crop=(0, 100)),  # bare: left out
        score(20.0, 0.4, flight="b"),
    ]
    bins = bin_by_blur(scores, min_cr=0.1)
    assert [b.label for b in bins] == ["0", "(0, 1]", "(2, 4]", "> 12"]
    assert [b.frames for b in bins] == [2, 1, 2, 1]
    no_blur, _, blurred, _ = bins
    assert no_blur.mean_iou_crop == pytest.approx(0.7) and no_blur.pooled_iou_crop == pytest.approx(14 / 20)
    assert no_blur.mean_iou_weed == pytest.approx(0.9) and no_blur.frames_with_weed == 1
    assert no_blur.pooled_iou_weed == pytest.approx(0.9)
    # per-frame weed IoU 0.5 and 0.0 average to 0.25; pooled, the big miss dominates: 1 / 100
    assert blurred.mean_iou_weed == pytest.approx(0.25) and blurred.pooled_iou_weed == pytest.approx(0.01)
    assert blurred.mean_blur_px == pytest.approx(3.25)
    assert [b.frames for b in bin_by_blur(scores, min_cr=0.0)] == [2, 1, 3, 1]
    assert [(f.label, f.frames) for f in by_flight(scores, min_cr=0.1)] == [("f a", 5), ("f b", 1)]
    with pytest.raises(ValueError, match="increase"):
        bin_by_blur(scores, edges=(0.0, 2.0, 2.0))
    rows = csv_text(scores).splitlines()
    assert len(rows) == 1 + len(scores)
    assert rows[0].startswith(
        "field,flight,nominal_mps,seq,speed_mps,blur_px,true_cr,iou_crop,iou_weed,inter_crop"
    )
    assert rows[1].split(",")[8] == ""  # no weed IoU: an empty cell


@pytest.fixture(scope="module")
def evaluation(painted, tmp_path_factory):
    """An `overfomo evaluate`-shaped folder: OUT/fields/FIELD and two flights, one flown without blur."""
    import shutil

    out = tmp_path_factory.mktemp("evaluation")
    shutil.copytree(painted.folder, out / "fields" / "painted")
    for name, speed, blur in (("ideal-2", 2.0, False), ("stc-pa-4", 4.0, True)):
        flight = out / "flights" / "painted" / name
        meta = {"law": {"kind": "constant", "nominal_mps": speed}}
        with_true_pose(
            write_flight(
                flight / "log", painted, speed=speed, blur=blur, poses=centre_poses(painted), metadata=meta
            )
        )
        flags = "" if blur else " --no-blur"
        (flight / "sitl.log").write_text(
            f"python -m overfomo sitl --field {out}/fields/painted --lockstep{flags}\n"
        )
    return out


def test_frame_iou_scores_an_evaluation_folder(evaluation, tmp_path):
    pytest.importorskip("onnx")
    from ground_tools.training.export import write_excess_green_model

    model = write_excess_green_model(tmp_path / "exg.onnx")
    out = tmp_path / "results"
    result = run_cli(
        "frame-iou",
        str(evaluation),
        "--model",
        str(model),
        "--every",
        "2",
        "--min-cr",
        "0",
        "--out",
        str(out),
    )
    assert result.returncode == 0, result.stderr
    rows = (out / "frame_iou.csv").read_text().splitlines()
    assert len(rows) == 1 + 2 * 2  # two flights, every second of four frames
    by_name = {}
    for row in rows[1:]:
        cells = row.split(",")
        by_name.setdefault(cells[1], []).append(float(cells[5]))
    assert by_name == {"ideal-2": [0.0, 0.0], "stc-pa-4": [5.0, 5.0]}
    table = (out / "frame_iou.md").read_text()
    assert "| 0 | 2 |" in table and "| (4, 6] | 2 |" in table
    assert "rendered without blur" in table
    assert (out / "frame_iou.png").stat().st_size > 10_000
    assert "(4, 6]" in result.stdout


def test_frame_iou_refuses_bad_input_and_writes_nothing(evaluation, painted, tmp_path):
    log = evaluation / "flights" / "painted" / "stc-pa-4" / "log"
    empty = tmp_path / "empty-log"
    empty.mkdir()
    (empty / "frames.jsonl").write_text("")
    no_labels = copy_field(painted, tmp_path / "no-labels", labels=False).folder
    out = tmp_path / "out"
    cases = [
        ([str(tmp_path / "missing"), "--out", str(out)], "does not exist"),
        ([str(log), "--field", str(painted.folder), "--every", "0", "--out", str(out)], "--every"),
        ([str(log), "--out", str(out)], "--field"),
        ([str(empty), "--field", str(painted.folder), "--out", str(out)], "no survey frames"),
        ([str(log), "--field", str(no_labels), "--out", str(out)], "no labels.tif"),
        ([str(evaluation), "--min-cr", "2"], "--min-cr"),
    ]
    before = sorted(p.name for p in evaluation.iterdir())
    for args, message in cases:
        result = run_cli("frame-iou", *args)
        assert result.returncode == 2, (args, result.stderr)
        assert message in result.stderr and "Traceback" not in result.stderr
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert not out.exists()
    assert sorted(p.name for p in evaluation.iterdir()) == before
