"""Scoring: tiled segmentation, the scoring grid, partial results and refusals, the `score` command."""

import json

import numpy as np
import pytest
from cli_fixtures import run_cli
from ground_fixtures import GreennessSegmenter, copy_field, lawnmower_poses, synthetic_field, write_flight

from ground_tools.scoring.grid import load_field_rasters
from ground_tools.scoring.mosaic_score import score_mosaic
from ground_tools.scoring.score import ScoreRun, run_score
from ground_tools.scoring.tiled_segmentation import segment_tiled
from ground_tools.stitching.geotiff import read_mosaic, write_mosaic
from ground_tools.stitching.stitch import stitch_log
from mission.camera import CameraModel
from mission.errors import UserError


@pytest.fixture(scope="module")
def flight(field, tmp_path_factory):
    return write_flight(tmp_path_factory.mktemp("flight") / "log", field, speed=3.0)


class ColourCodeSegmenter:
    """Reads the class out of the red channel (class * 100): shows exactly what tiling hands back."""

    def __init__(self):
        self.shapes = []

    def probabilities(self, rgb):
        self.shapes.append(rgb.shape)
        cls = np.clip(np.rint(rgb[..., 0] / 100.0), 0, 2).astype(int)
        return np.eye(3, dtype=np.float32)[cls]


def test_tiled_segmentation_returns_every_pixel_from_full_frame_tiles():
    rng = np.random.default_rng(0)
    classes = rng.integers(0, 3, (1000, 1500)).astype(np.uint8)
    rgb = np.zeros((1000, 1500, 3), np.uint8)
    rgb[..., 0] = classes * 100
    covered = np.ones((1000, 1500), bool)
    covered[:, :100] = False  # a strip no frame saw: background whatever it holds
    segmenter = ColourCodeSegmenter()
    labels = segment_tiled(rgb, covered, segmenter, tile_hw=(480, 640), margin_px=32)
    assert set(segmenter.shapes) == {(480, 640, 3)}  # the model always sees camera-sized tiles
    assert (labels[:, 100:] == classes[:, 100:]).all()
    assert (labels[:, :100] == 0).all()


def test_a_partial_flight_counts_the_unseen_field_as_background(field, tmp_path):
    camera = CameraModel()
    poses = [p for p in lawnmower_poses(field, camera, speed=2.0) if p[0] < field.transform.c + 5.0]
    log = write_flight(tmp_path / "log", field, speed=2.0, blur=False, poses=poses)
    stitched = stitch_log(log)
    mosaic = read_mosaic(
        write_mosaic(tmp_path / "m.tif", stitched.canvas.rgb, stitched.canvas.covered, stitched.grid)
    )
    full = score_mosaic(mosaic, load_field_rasters(field.folder), GreennessSegmenter())
    assert 0.4 < full.summary["coverage"] < 0.85  # the grid grew to hold the whole field
    assert full.region.sum() == pytest.approx(12.0 * 16.0 / CameraModel().gsd_m ** 2, rel=0.02)
    assert full.summary["iou"]["weed"] == 0.0  # the stand-in model never says weed; truth has weeds
    covered_only = full.summary["iou"]["crop"]
    assert 0.1 < covered_only < 0.8


def test_a_field_without_labels_gets_ssim_and_coverage_only(field, flight, tmp_path):
    unlabelled = copy_field(field, tmp_path / "unlabelled", labels=False)
    out = tmp_path / "score"
    cli = run_cli("score", str(flight), "--field", str(unlabelled.folder), "--out", str(out))
    assert cli.returncode == 0, cli.stderr
    result = json.loads((out / "score.json").read_text())
    assert result["iou"] is None and result["partial"] is True
    assert 0.85 < result["ssim_mean"] < 0.99 and result["coverage"] > 0.95
    assert any("no labels" in p for p in result["problems"])
    assert "no labels" in cli.stdout
    assert (out / "mosaic.tif").exists() and (out / "figures" / "ssim.png").exists()


def test_a_mosaic_of_another_field_is_refused_and_nothing_is_written(flight, tmp_path):
    elsewhere = synthetic_field(tmp_path / "elsewhere", seed=2, size_m=(12.0, 16.0), origin=(50.70, 7.10))
    stitched = stitch_log(flight)
    mosaic_path = write_mosaic(
        tmp_path / "m.tif", stitched.canvas.rgb, stitched.canvas.covered, stitched.grid
    )
    with pytest.raises(UserError, match="another field"):
        score_mosaic(read_mosaic(mosaic_path), load_field_rasters(elsewhere.folder), GreennessSegmenter())
    out = tmp_path / "score"
    (elsewhere.folder / "labels.tif").unlink()  # so the command needs no model to get to the check
    cli = run_cli("score", str(mosaic_path), "--field", str(elsewhere.folder), "--out", str(out))
    assert cli.returncode == 2 and "another field" in cli.stderr
    assert len(cli.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_scoring_a_log_writes_the_result_mosaic_and_figures(field, flight, tmp_path):
    summary = run_score(
        ScoreRun(source=flight, field_dir=field.folder, out_dir=tmp_path / "score"),
        segmenter=GreennessSegmenter(),
    )
    result = json.loads((tmp_path / "score" / "score.json").read_text())
    assert result["iou"]["crop"] == pytest.approx(summary["iou"]["crop"]) and result["iou"]["crop"] > 0.5
    assert result["flight"]["flight_time_s"] == pytest.approx(
        len(lawnmower_poses(field, CameraModel(), speed=3.0))
    )
    assert result["flight"]["flight_time_from"] == "events"
    for name in ("maps", "ssim", "path"):
        assert (tmp_path / "score" / "figures" / f"{name}.png").stat().st_size > 1000
    assert read_mosaic(tmp_path / "score" / "mosaic.tif").tags["flight_log"] == str(flight.resolve())


def test_weedmap_colour_labels_are_accepted(field, flight, tmp_path):
    import cv2
    import rasterio

    png_field = copy_field(field, tmp_path / "png", labels=False)
    with rasterio.open(field.folder / "labels.tif") as src:
        labels = src.read(1)
    colours = np.array([[0, 0, 0], [0, 255, 0], [255, 0, 0]], np.uint8)[labels]
    cv2.imwrite(str(png_field.folder / "labels.png"), colours[:, :, ::-1])
    stitched = stitch_log(flight)
    mosaic = read_mosaic(
        write_mosaic(tmp_path / "m.tif", stitched.canvas.rgb, stitched.canvas.covered, stitched.grid)
    )
    a = score_mosaic(mosaic, load_field_rasters(png_field.folder), GreennessSegmenter())
    b = score_mosaic(mosaic, load_field_rasters(field.folder), GreennessSegmenter())
    assert a.summary["iou"]["crop"] == pytest.approx(b.summary["iou"]["crop"])


def test_score_refuses_a_missing_source(field, tmp_path):
    cli = run_cli("score", str(tmp_path / "nothing"), "--field", str(field.folder))
    assert cli.returncode == 2 and "does not exist" in cli.stderr


def test_flight_summary_times_the_survey_and_checks_the_vehicle_obeyed_the_commands(tmp_path):
    from companion.log.flight_log import FlightLog
    from ground_tools.scoring.mosaic_score import flight_summary

    def frames(measured, commanded):
        return [
            {"seq": i, "t": 100.0 + i, "alt": 10.0, "yaw": 90.0, "speed": measured, "speed_cmd": commanded}
            for i in range(12)
        ]

    events = [{"t": 101.5, "kind": "mission_start"}, {"t": 109.5, "kind": "mission_finished"}]
    followed = flight_summary(FlightLog(folder=tmp_path, metadata={}, frames=frames(2.0, 2.0), events=events))
    assert followed["flight_time_s"] == pytest.approx(8.0) and followed["flight_time_from"] == "events"
    assert followed["survey_frames"] == 8 and followed["speed_excess_mps"] == pytest.approx(0.0)
    slower = flight_summary(FlightLog(folder=tmp_path, metadata={}, frames=frames(1.0, 2.0), events=events))
    assert slower["speed_excess_mps"] == pytest.approx(0.0)  # turns and acceleration: allowed
    ignored = flight_summary(FlightLog(folder=tmp_path, metadata={}, frames=frames(3.0, 2.0), events=events))
    assert ignored["speed_excess_mps"] == pytest.approx(1.0)
    no_events = flight_summary(FlightLog(folder=tmp_path, metadata={}, frames=frames(2.0, 2.0), events=[]))
    assert no_events["flight_time_s"] == pytest.approx(11.0) and no_events["flight_time_from"] == "frames"
