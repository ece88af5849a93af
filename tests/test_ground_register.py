"""Frame registration: the solve on known poses, a simulated flight with GNSS error, a featureless frame, a
flight whose frames do not overlap, exact geotags, the matching's coarse-to-fine shortcut against matching
all features, and the CLI's bad input."""

import shutil
from dataclasses import replace

import numpy as np
import pytest
from cli_fixtures import run_cli
from ground_fixtures import degrade_geotags, write_flight

from companion.log.flight_log import read_flight_log
from ground_tools.frames import FramePose, frame_to_ground
from ground_tools.register.registration import (
    PairMatch,
    RegistrationConfig,
    candidate_pairs,
    detect_features,
    footprint,
    match_pair,
    placement_errors_px,
    pose_error_px,
    read_grey,
    register_frames,
    solve_poses,
)
from ground_tools.stitching.stitch import stitch_log
from mission.camera import CameraModel

CAMERA = CameraModel()
W, H = CAMERA.width_px, CAMERA.height_px


@pytest.fixture(scope="module")
def exact_log(field, tmp_path_factory):
    return write_flight(tmp_path_factory.mktemp("flight") / "log", field, speed=2.0, blur=False)


@pytest.fixture(scope="module")
def noisy_log(exact_log, tmp_path_factory):
    log = shutil.copytree(exact_log, tmp_path_factory.mktemp("noisy") / "log")
    return degrade_geotags(log, sigma_m=1.5, seed=3)


def _with_truth(placements) -> list[tuple[FramePose, FramePose]]:
    from ground_tools.register.registration import true_pose
    from mission.geodesy import WGS84, raster_crs_for, transformer

    first = placements[0][0]
    to_crs = transformer(WGS84, raster_crs_for(first["lat"], first["lon"]))
    return [(pose, true_pose(record, CAMERA, to_crs)) for record, pose in placements]


def _mean_offset(placements) -> np.ndarray:
    return np.mean([(p.east - t.east, p.north - t.north) for p, t in _with_truth(placements)], axis=0)


def _offset_removed_errors(placements) -> np.ndarray:
    """Errors after taking out the block's mean offset, which no registration can know without ground
    control: the mean of the GNSS errors over the flight."""
    pairs = _with_truth(placements)
    mean = _mean_offset(placements)
    return np.array(
        [pose_error_px(replace(p, east=p.east - mean[0], north=p.north - mean[1]), t, W, H) for p, t in pairs]
    )


def test_the_solve_recovers_known_poses_from_noisy_geotags_and_exact_matches():
    # A 4 x 6 grid of frames (lanes 2.67 m apart, frames 2 m apart), geotags off by 1.5 m: the solve
    # from exact pair matches brings every frame back to within a pixel of the others.
    rng = np.random.default_rng(0)
    truth = [
        FramePose(
            east=500_000.0 + 2.67 * lane,
            north=5_600_000.0 + 2.0 * k,
            yaw_deg=180.0 * (lane % 2),
            gsd_m=CAMERA.gsd_m,
        )
        for lane in range(4)
        for k in range(6)
    ]
    noisy = [
        replace(
            p,
            east=p.east + rng.normal(0, 1.5),
            north=p.north + rng.normal(0, 1.5),
            yaw_deg=p.yaw_deg + rng.normal(0, 0.5),
        )
        for p in truth
    ]
    config = RegistrationConfig(gnss_sigma_m=1.5, yaw_sigma_deg=0.5)  # the headings' accuracy, as drawn
    pairs = candidate_pairs(noisy, W, H, margin_m=config.margin_m())
    assert len(pairs) >= len(truth)  # linked along and across the lanes
    points = np.array([[100.0, 100.0], [540.0, 100.0], [540.0, 380.0], [100.0, 380.0]])
    matches = []
    for i, j in pairs:
        rel = np.linalg.inv(frame_to_ground(truth[j], W, H)) @ frame_to_ground(truth[i], W, H)
        matches.append(
            PairMatch(i=i, j=j, points_i=points, points_j=points @ rel[:2, :2].T + rel[:2, 2], inliers=50)
        )
    solved, _ = solve_poses(noisy, matches, W, H, config)
    before = [pose_error_px(p, t, W, H) for p, t in zip(noisy, truth, strict=True)]
    mean = np.mean([(p.east - t.east, p.north - t.north) for p, t in zip(solved, truth, strict=True)], axis=0)
    after = [
        pose_error_px(replace(p, east=p.east - mean[0], north=p.north - mean[1]), t, W, H)
        for p, t in zip(solved, truth, strict=True)
    ]
    assert np.median(before) > 50
    assert np.max(after) < 2.0  # the rest: the block's turn, which only the headings fix (0.5 deg each here)
    assert np.hypot(*mean) < 3 * 1.5 / np.sqrt(len(truth))  # what is left: the geotags' mean error


def test_registration_recovers_the_true_poses_of_a_flight_with_gnss_error(noisy_log):
    plain = stitch_log(noisy_log, register=False)
    result = stitch_log(noisy_log, gnss_sigma_m=1.5)
    reg = result.registration
    assert reg is not None and reg.skipped is None and reg.fallback == []
    assert reg.pairs_matched >= 0.8 * reg.pairs_tried
    before = placement_errors_px(plain.placements, CAMERA, plain.grid.crs)
    after = placement_errors_px(result.placements, CAMERA, result.grid.crs)
    assert np.median(before) > 50  # 1.5 m is about 100 px
    # What is left is the flight's mean GNSS error (it wanders with a 10 s time constant, so 45 s of flight
    # average it little), the same for every frame: no registration can see it without ground control.
    mean_error_px = np.hypot(*_mean_offset(plain.placements)) / CAMERA.gsd_m
    assert np.median(after) <= mean_error_px + 2.0 and np.ptp(after) <= 4.0
    relative = _offset_removed_errors(result.placements)
    assert np.median(relative) <= 2.0 and np.percentile(relative, 95) <= 4.0
    assert np.median(_offset_removed_errors(plain.placements)) > 50


def test_a_featureless_frame_falls_back_to_its_geotag(noisy_log, tmp_path):
    import cv2

    log = shutil.copytree(noisy_log, tmp_path / "log")
    flight = read_flight_log(log)
    bare = flight.frames[7]
    cv2.imwrite(str(flight.image_path(bare)), np.full((H, W, 3), (60, 90, 130), np.uint8))  # bare soil
    result = stitch_log(log, gnss_sigma_m=1.5)
    assert result.registration.fallback == [7]
    assert any("1 frame(s) with too few matches" in p for p in result.problems)
    geotag = stitch_log(log, register=False).placements[7][1]
    assert result.placements[7][1] == geotag
    others = _offset_removed_errors([p for k, p in enumerate(result.placements) if k != 7])
    assert np.median(others) <= 2.0


def test_frames_that_do_not_overlap_skip_registration_with_a_clear_message(field, tmp_path):
    t = field.transform
    poses = [(t.c + 6.0, t.f - 3.5, 0.0), (t.c + 6.0, t.f - 12.5, 0.0)]  # 9 m apart, footprints 6.67 m long
    log = write_flight(tmp_path / "log", field, blur=False, poses=poses)
    result = stitch_log(log, gnss_sigma_m=0.1)
    reg = result.registration
    assert reg.skipped is not None and "overlap" in reg.skipped and reg.pairs_tried == 0
    assert any("registration skipped" in p for p in result.problems)
    assert result.frames_used == 2
    assert [p for _, p in result.placements] == [p for _, p in stitch_log(log, register=False).placements]
    cli = run_cli("stitch", str(log), "--out", str(tmp_path / "m.tif"), "--gnss-sigma", "0.1")
    assert cli.returncode == 0, cli.stderr
    assert "registration skipped" in cli.stdout and "overlap" in cli.stdout


def test_exact_geotags_give_the_same_mosaic_within_a_pixel(exact_log):
    plain = stitch_log(exact_log, register=False)
    registered = stitch_log(exact_log)
    shifts = [
        pose_error_px(a, b, W, H)
        for (_, a), (_, b) in zip(registered.placements, plain.placements, strict=True)
    ]
    assert max(shifts) <= 1.0
    g, h = plain.grid, registered.grid
    assert abs(g.west - h.west) <= g.gsd_m and abs(g.north - h.north) <= g.gsd_m
    assert abs(g.width - h.width) <= 1 and abs(g.height - h.height) <= 1
    both = plain.canvas.covered[: min(g.height, h.height), : min(g.width, h.width)]
    assert both.mean() > 0.9


def test_candidate_pairs_link_the_lanes_and_skip_far_frames():
    lane = [FramePose(east=100.0, north=2.0 * k, yaw_deg=0.0, gsd_m=CAMERA.gsd_m) for k in range(5)]
    other = [replace(p, east=102.67, yaw_deg=180.0) for p in lane]
    far = [FramePose(east=500.0, north=0.0, yaw_deg=0.0, gsd_m=CAMERA.gsd_m)]
    poses = lane + other + far
    pairs = candidate_pairs(poses, W, H, margin_m=1.0)
    assert (0, 1) in pairs and (0, 5) in pairs  # along the lane and across it
    assert all(10 not in pair for pair in pairs)
    assert len(pairs) <= 2 * len(poses)  # a sparse graph, not all pairs
    assert np.ptp(footprint(lane[0], W, H, 1.0)[:, 0]) == pytest.approx(8.89 + 2.0, abs=0.01)


@pytest.mark.parametrize("sigma", ["0", "-1", "abc", "nan"])
def test_a_bad_gnss_sigma_is_one_line_and_overwrites_nothing(exact_log, tmp_path, sigma):
    out = tmp_path / "m.tif"
    out.write_bytes(b"the user's file")
    cli = run_cli("stitch", str(exact_log), "--out", str(out), f"--gnss-sigma={sigma}")
    assert cli.returncode == 2
    assert len(cli.stderr.strip().splitlines()) == 1 and "--gnss-sigma" in cli.stderr
    assert out.read_bytes() == b"the user's file"


def test_a_log_whose_frames_are_missing_from_disk_is_one_line_and_overwrites_nothing(exact_log, tmp_path):
    log = shutil.copytree(exact_log, tmp_path / "log")
    shutil.rmtree(log / "frames")
    out = tmp_path / "m.tif"
    out.write_bytes(b"the user's file")
    cli = run_cli("stitch", str(log), "--out", str(out))
    assert cli.returncode == 2
    assert len(cli.stderr.strip().splitlines()) == 1 and "Traceback" not in cli.stderr
    assert out.read_bytes() == b"the user's file"


def test_register_frames_without_images_keeps_every_geotag():
    poses = [FramePose(east=100.0, north=2.0 * k, yaw_deg=0.0, gsd_m=CAMERA.gsd_m) for k in range(3)]
    reg = register_frames(poses, lambda k: None, W, H, RegistrationConfig())
    assert reg.poses == poses and reg.fallback == [0, 1, 2] and reg.skipped is not None


def _grid_poses(east0: float, north0: float) -> list[FramePose]:
    return [
        FramePose(
            east=east0 + 2.67 * lane, north=north0 + 2.0 * k, yaw_deg=180.0 * (lane % 2), gsd_m=CAMERA.gsd_m
        )
        for lane in range(4)
        for k in range(6)
    ]


def test_candidate_pairs_do_not_depend_on_where_on_the_globe_the_flight_is():
    # The same flight at small coordinates and at UTM's (northings of millions, where float32 keeps only
    # half metres): the same pairs.
    rng = np.random.default_rng(1)
    jitter = rng.normal(0.0, 0.3, (24, 2))
    near_origin = [
        replace(p, east=p.east + de, north=p.north + dn)
        for p, (de, dn) in zip(_grid_poses(10.0, 20.0), jitter, strict=True)
    ]
    in_utm = [replace(p, east=p.east + 499_990.0, north=p.north + 5_599_980.0) for p in near_origin]
    margin = RegistrationConfig(gnss_sigma_m=1.5).margin_m()
    pairs = candidate_pairs(near_origin, W, H, margin_m=margin)
    assert len(pairs) >= 24
    assert candidate_pairs(in_utm, W, H, margin_m=margin) == pairs


def test_coarse_to_fine_matching_recovers_a_known_offset_as_well_as_matching_all_features(exact_log):
    # Each overlapping pair of the flight, frame j's geotag moved 1.5 m east: the match must find where
    # frame i's points truly lie in frame j (from the exact poses), whether the similarity came from the
    # quick first match of a few features (the default), from all features at once, or from the fallback
    # to all features when the first match finds too little.
    flight = read_flight_log(exact_log)
    placed = stitch_log(exact_log, register=False).placements
    truth = [pose for _, pose in placed]
    assert read_grey(flight.image_path(placed[0][0])).ndim == 2
    assert read_grey(exact_log / "frames" / "missing.png") is None and read_grey(None) is None
    default = RegistrationConfig(gnss_sigma_m=1.5)
    pairs = candidate_pairs(truth, W, H, margin_m=default.margin_m())
    features = [detect_features(read_grey(flight.image_path(record)), default) for record, _ in placed]

    def errors_px(config: RegistrationConfig) -> np.ndarray:
        worst = []
        for i, j in pairs:
            moved = replace(truth[j], east=truth[j].east + 1.5)
            match = match_pair(i, j, features[i], features[j], truth[i], moved, W, H, config)
            assert match is not None and match.inliers >= 3 * config.min_inliers, (i, j)
            rel = np.linalg.inv(frame_to_ground(truth[j], W, H)) @ frame_to_ground(truth[i], W, H)
            worst.append(np.abs(match.points_i @ rel[:2, :2].T + rel[:2, 2] - match.points_j).max())
        return np.array(worst)

    quick = errors_px(default)
    every = errors_px(replace(default, coarse_features=default.max_features))
    fallback = errors_px(replace(default, coarse_features=5))  # 5 features cannot give 15 inliers
    for errors in (quick, every, fallback):
        assert np.median(errors) <= 0.3 and errors.max() <= 1.0
    assert np.median(quick) <= np.median(every) + 0.05
