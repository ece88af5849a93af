"""Stitching: frame geometry, a simulated flight rebuilt into its orthomosaic, damaged logs, the CLI."""

import json
from pathlib import Path

import numpy as np
import pytest
from cli_fixtures import run_cli
from ground_fixtures import write_flight

from companion.log.flight_log import FlightLogWriter
from ground_tools.frames import FramePose, footprint_corners, frame_to_ground
from ground_tools.scoring.grid import load_field_rasters
from ground_tools.scoring.mosaic_score import score_mosaic
from ground_tools.stitching.geotiff import read_mosaic, write_mosaic
from ground_tools.stitching.mosaic import MosaicGrid
from ground_tools.stitching.stitch import stitch_log
from mission.camera import CameraModel
from mission.errors import UserError
from mission.geodesy import WGS84, transformer

CAMERA = CameraModel()


@pytest.fixture(scope="module")
def sharp_log(field, tmp_path_factory):
    return write_flight(tmp_path_factory.mktemp("flight") / "log", field, speed=2.0, blur=False)


def test_frame_geometry_top_is_ahead_and_columns_run_right():
    pose = FramePose(east=100.0, north=200.0, yaw_deg=0.0, gsd_m=CAMERA.gsd_m)
    to_ground = frame_to_ground(pose, 640, 480)
    east, north, _ = to_ground @ np.array([0.0, 0.0, 1.0])  # top-left pixel, heading north
    assert east < 100 and north > 200
    corners = footprint_corners(pose, 640, 480)
    assert np.ptp(corners[:, 0]) == pytest.approx(8.89, abs=0.01)  # long side across the track
    assert np.ptp(corners[:, 1]) == pytest.approx(6.67, abs=0.01)
    east_pose = FramePose(east=100.0, north=200.0, yaw_deg=90.0, gsd_m=CAMERA.gsd_m)
    east, north, _ = frame_to_ground(east_pose, 640, 480) @ np.array([319.5, 0.0, 1.0])  # top middle
    assert east == pytest.approx(100 + 3.33, abs=0.01) and north == pytest.approx(200.0, abs=1e-6)


def test_grid_snaps_to_multiples_of_the_gsd():
    from pyproj import CRS

    grid = MosaicGrid.covering(10.004, 20.0, 11.0, 21.003, gsd_m=0.01, crs=CRS.from_epsg(32632))
    assert grid.west == pytest.approx(10.0) and grid.north == pytest.approx(21.01)
    assert grid.width == 100 and grid.height == 101
    assert grid.bounds[2] >= 11.0 and grid.bounds[1] <= 20.0


def _score_log(log, field, tmp_path, *, register=True):
    result = stitch_log(log, register=register)
    assert result.problems == [] and result.frames_used == result.frames_total
    path = write_mosaic(tmp_path / "mosaic.tif", result.canvas.rgb, result.canvas.covered, result.grid)
    return score_mosaic(read_mosaic(path), load_field_rasters(field.folder), None)


def test_a_flight_through_the_bridge_camera_without_blur_rebuilds_the_orthomosaic(field, sharp_log, tmp_path):
    # Frames from the bridge's own camera emulator: the mosaic rebuilt from them must match the orthomosaic
    # resampled straight onto the mosaic grid. The geotags are exact, so they are used as they are
    # (test_ground_register.py: registering them moves no frame by more than a pixel).
    scored = _score_log(sharp_log, field, tmp_path, register=False)
    assert scored.summary["coverage"] > 0.99
    assert scored.summary["ssim_mean"] >= 0.99
    assert scored.summary["iou"] is None  # no model given: a partial result, said so
    assert any("IoU not computed" in p for p in scored.problems)


def test_motion_blur_lowers_the_ssim(field, tmp_path):
    blurred = write_flight(tmp_path / "log", field, speed=5.0, blur=True)
    assert _score_log(blurred, field, tmp_path).summary["ssim_mean"] < 0.95


def test_frames_at_any_heading_land_where_they_were_taken(field, tmp_path):
    # Three frames turned every which way over one spot (grid convergence is -1.5 deg here, in UTM 32N
    # west of its central meridian): where they overlap, each must equal the field.
    t = field.transform
    centre = (t.c + 6.0, t.f - 8.0)
    log = write_flight(
        tmp_path / "log", field, blur=False, poses=[(*centre, yaw) for yaw in (37.0, 200.0, 300.0)]
    )
    result = stitch_log(log)
    path = write_mosaic(tmp_path / "m.tif", result.canvas.rgb, result.canvas.covered, result.grid)
    scored = score_mosaic(read_mosaic(path), load_field_rasters(field.folder), None)
    assert scored.summary["ssim_mean"] > 0.98


def test_mosaic_geotiff_round_trip_keeps_grid_and_mask(sharp_log, tmp_path):
    result = stitch_log(sharp_log)
    covered = result.canvas.covered.copy()
    covered[:10] = False
    path = write_mosaic(tmp_path / "m.tif", result.canvas.rgb, covered, result.grid, tags={"flight_log": "x"})
    mosaic = read_mosaic(path)
    assert (mosaic.covered == covered).all()
    assert (mosaic.rgb[covered] == result.canvas.rgb[covered]).all()
    assert mosaic.grid.west == pytest.approx(result.grid.west) and mosaic.grid.gsd_m == pytest.approx(
        CAMERA.gsd_m
    )
    assert mosaic.grid.crs.to_epsg() == 32632
    assert mosaic.tags["flight_log"] == "x"
    assert [p.name for p in tmp_path.iterdir()] == ["m.tif"]  # no temporary file left behind


def _copy_log(src: Path, dst: Path) -> Path:
    import shutil

    shutil.copytree(src, dst)
    return dst


def test_missing_frames_and_a_truncated_last_line_are_read_around(sharp_log, tmp_path):
    log = _copy_log(sharp_log, tmp_path / "log")
    (log / "frames" / "000003.png").unlink()
    with open(log / "frames.jsonl", "a") as fh:
        fh.write('{"seq": 999, "t": 99.0, "lat": 50.61')  # a crash mid-write
    result = stitch_log(log)
    assert result.frames_total == 45  # the truncated record is not a frame
    assert result.frames_used == 44  # and one image is lost
    text = " ".join(result.problems)
    assert "truncated" in text and "missing" in text
    out = tmp_path / "m.tif"
    cli = run_cli("stitch", str(log), "--out", str(out))
    assert cli.returncode == 0, cli.stderr
    assert out.exists() and "of 45 frames" in cli.stdout
    assert "truncated" in cli.stderr  # the warnings reach the user


def test_low_frames_are_left_out(field, tmp_path):
    from sitl_bridge.camera.emulator import CameraEmulator, CameraPose

    emulator = CameraEmulator.from_file(field.folder / "orthomosaic.tif", CAMERA)
    lon, lat = transformer(field.crs, WGS84).transform(field.transform.c + 6, field.transform.f - 8)
    with FlightLogWriter(tmp_path / "log", {"camera": CAMERA.as_dict()}) as writer:
        for seq, alt in enumerate((2.0, 10.0, 30.0)):  # climbing, surveying, returning high
            pose = CameraPose(lat=lat, lon=lon, alt=alt, yaw_deg=0.0)
            writer.write_frame(
                {"seq": seq, "t": float(seq), "lat": lat, "lon": lon, "alt": alt, "yaw": 0.0},
                emulator.render(pose, blur=False),
            )
    result = stitch_log(tmp_path / "log")
    assert result.frames_used == 1 and "survey altitude" in " ".join(result.problems)
    assert abs(result.grid.width - 640) <= 20  # the grid holds the survey frame only (turned 1.5 deg)


@pytest.mark.parametrize("damage", ["no_frames", "no_geotags", "not_a_log"])
def test_unusable_logs_fail_with_one_line_and_write_nothing(damage, field, tmp_path):
    log = tmp_path / "log"
    if damage == "not_a_log":
        log.mkdir()
    else:
        with FlightLogWriter(log, {}) as writer:
            if damage == "no_geotags":
                writer.write_frame({"seq": 0, "t": 0.0}, np.zeros((480, 640, 3), np.uint8))
    with pytest.raises(UserError):
        stitch_log(log)
    out = tmp_path / "m.tif"
    cli = run_cli("stitch", str(log), "--out", str(out))
    assert cli.returncode == 2
    assert len(cli.stderr.strip().splitlines()) == 1 and "Traceback" not in cli.stderr
    assert not out.exists()


def test_frames_jsonl_written_by_the_fixture_matches_the_contract(sharp_log):
    first = json.loads((sharp_log / "frames.jsonl").read_text().splitlines()[0])
    for key in ("seq", "t", "lat", "lon", "alt", "yaw", "speed", "speed_cmd", "image"):
        assert key in first
