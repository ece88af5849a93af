"""Ground control points (ground_tools/stitching/gcp.py, `overfomo gcp`, `overfomo stitch --gcp`): OpenDroneMap's
gcp_list.txt read and written; the solve pulled onto surveyed points; a simulated flight with GNSS error
registered with GCPs made from its truth lands on the ground, where registration alone keeps the flight's
mean GNSS error; bad input."""

import shutil

import numpy as np
import pytest
from cli_fixtures import run_cli
from ground_fixtures import degrade_geotags, write_flight

from ground_tools.frames import FramePose, frame_to_ground
from ground_tools.register.registration import (
    GroundAnchor,
    RegistrationConfig,
    placement_errors_px,
    solve_poses,
)
from ground_tools.stitching.gcp import (
    GcpList,
    GcpObservation,
    file_crs,
    format_gcp_list,
    gcps_from_truth,
    marker_points,
    observations_from_truth,
    parse_gcp_list,
    read_gcp_list,
)
from ground_tools.stitching.stitch import stitch_log
from mission.camera import CameraModel
from mission.errors import UserError

CAMERA = CameraModel()
W, H = CAMERA.width_px, CAMERA.height_px


@pytest.fixture(scope="module")
def noisy_log(field, tmp_path_factory):
    log = write_flight(tmp_path_factory.mktemp("flight") / "log", field, speed=2.0, blur=False)
    return degrade_geotags(log, sigma_m=1.5, seed=3)


# --- the file -------------------------------------------------------------------------------------------


def test_gcp_list_is_read_as_opendronemap_writes_it():
    text = (
        "WGS84 UTM 32N\n"
        "# a comment\n"
        "524571.20 5606934.77 101.5 312.4 188.0 000123.png gcp1\n"
        "524580.00\t5606940.00\t0\t10\t20\tframes/000124.png\n"
    )
    gcps = parse_gcp_list(text)
    assert file_crs(gcps.crs).to_epsg() == 32632
    first, second = gcps.observations
    assert (first.name, first.image, first.x_px, first.y_px, first.geo_z) == (
        "gcp1",
        "000123.png",
        312.4,
        188.0,
        101.5,
    )
    assert second.image == "000124.png" and second.name  # the folder dropped, a name made up
    assert file_crs("EPSG:32733").to_epsg() == 32733 and file_crs("WGS84 UTM 33S").to_epsg() == 32733
    assert file_crs("+proj=utm +zone=32 +datum=WGS84 +units=m +no_defs").to_epsg() in (32632, None)
    again = parse_gcp_list(format_gcp_list(gcps))
    assert [o.image for o in again.observations] == ["000123.png", "000124.png"]
    assert again.observations[0].geo_x == pytest.approx(524571.2) and again.observations[0].x_px == 312.4


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "empty"),
        ("not a crs\n1 2 3 4 5 a.png\n", "names no coordinate system"),
        ("EPSG:32632\n", "holds no observations"),
        ("EPSG:32632\n1 2 3 4 a.png\n", "line 2: expected geo_x"),
        ("EPSG:32632\n1 2 x 4 5 a.png\n", "line 2: the first five fields must be numbers"),
        ("EPSG:32632\n1 2 3 nan 5 a.png\n", "finite"),
        ("WGS84 UTM 61N\n1 2 3 4 5 a.png\n", "UTM zone 61"),
    ],
)
def test_a_bad_gcp_list_is_a_user_error(text, message):
    with pytest.raises(UserError, match=message):
        parse_gcp_list(text)


def test_a_missing_gcp_file_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match="does not exist"):
        read_gcp_list(tmp_path / "nope.txt")


# --- pure: markers and the solve ------------------------------------------------------------------------


def test_markers_are_laid_inside_the_survey_and_found_where_the_frame_shows_them():
    centres = np.array([(0.0, 0.0), (10.0, 0.0), (10.0, 20.0), (0.0, 20.0)])
    markers = marker_points(centres, 5)
    assert markers.tolist() == [[2.0, 4.0], [8.0, 16.0], [2.0, 16.0], [8.0, 4.0], [5.0, 10.0]]
    pose = FramePose(east=2.5, north=4.5, yaw_deg=30.0, gsd_m=CAMERA.gsd_m)
    far = FramePose(east=50.0, north=50.0, yaw_deg=0.0, gsd_m=CAMERA.gsd_m)
    seen = observations_from_truth([("a.png", pose), ("far.png", far)], markers[:1], W, H, click_sigma_px=0.0)
    assert [(index, image) for index, image, _, _ in seen] == [(0, "a.png")]
    _, _, x, y = seen[0]
    east, north, _ = frame_to_ground(pose, W, H) @ np.array([x, y, 1.0])
    assert (east, north) == pytest.approx((2.0, 4.0), abs=1e-9)


def test_ground_control_points_remove_the_offset_the_geotags_share():
    # Three frames in a row whose geotags are all 1.2 m east of the truth, tied by exact pair matches: the
    # matches cannot see the common offset; two GCPs seen in the end frames remove it.
    truth = [
        FramePose(east=500_000.0, north=5_600_000.0 + 2.0 * k, yaw_deg=0.0, gsd_m=CAMERA.gsd_m)
        for k in range(3)
    ]
    geotags = [FramePose(east=p.east + 1.2, north=p.north, yaw_deg=0.0, gsd_m=p.gsd_m) for p in truth]
    config = RegistrationConfig(gnss_sigma_m=1.5)
    alone, _ = solve_poses(geotags, [], W, H, config)
    assert alone[0].east - truth[0].east == pytest.approx(1.2, abs=1e-6)  # nothing to move it
    anchors = []
    for k in (0, 2):
        pixel = np.array([200.0, 150.0, 1.0])
        east, north, _ = frame_to_ground(truth[k], W, H) @ pixel
        anchors.append(GroundAnchor(k, 200.0, 150.0, east, north))
    solved, _ = solve_poses(geotags, [], W, H, config, anchors)
    for anchor in anchors:  # each marker's pixel onto its surveyed point; its frame within a centimetre
        k = anchor.frame
        east, north, _ = frame_to_ground(solved[k], W, H) @ np.array([anchor.x_px, anchor.y_px, 1.0])
        assert (east, north) == pytest.approx((anchor.east, anchor.north), abs=0.002)
        assert solved[k].east == pytest.approx(truth[k].east, abs=0.01)
        assert solved[k].north == pytest.approx(truth[k].north, abs=0.01)
    assert solved[1].east - truth[1].east == pytest.approx(1.2, abs=1e-6)  # no match, no GCP: its geotag


# --- a simulated flight -----------------------------------------------------------------------------------


def test_a_noisy_flight_registered_with_gcps_from_its_truth_lands_on_the_ground(noisy_log):
    registered = stitch_log(noisy_log, gnss_sigma_m=1.5)
    gcps = gcps_from_truth(noisy_log, markers=5, frames_per_marker=4, seed=1)
    assert len({o.name for o in gcps.observations}) == 5 and len(gcps.observations) == 20
    tied = stitch_log(noisy_log, gnss_sigma_m=1.5, gcps=gcps)
    assert tied.registration.anchors == 20 and "ground control point" in tied.registration.summary()
    before = placement_errors_px(registered.placements, CAMERA, registered.grid.crs)
    after = placement_errors_px(tied.placements, CAMERA, tied.grid.crs)
    # registration alone keeps the flight's mean GNSS error (tens of pixels); the GCPs take it out
    assert np.median(before) > 20
    assert np.median(after) <= 2.0 and np.percentile(after, 95) <= 4.0


def test_a_heading_bias_like_px4s_ekf_is_taken_out_by_the_gcps(field, tmp_path):
    # PX4 SITL's EKF heading was 3.7 deg off its truth for a whole survey: the matches cannot see a bias
    # all frames share, so the heading prior must leave it to the ground control points
    log = write_flight(tmp_path / "log", field, speed=2.0, blur=False)
    biased = degrade_geotags(log, sigma_m=0.3, seed=5, heading_bias_deg=3.7)
    gcps = gcps_from_truth(biased, markers=5, frames_per_marker=4, seed=1)
    tied = stitch_log(biased, gnss_sigma_m=0.9, gcps=gcps)
    after = placement_errors_px(tied.placements, CAMERA, tied.grid.crs)
    assert np.median(after) <= 2.0 and np.percentile(after, 95) <= 4.0, np.median(after)


def test_gcp_command_and_stitch_with_it(noisy_log, tmp_path):
    gcp_file = tmp_path / "gcp_list.txt"
    made = run_cli(
        "gcp", str(noisy_log), "--out", str(gcp_file), "--markers", "4", "--frames-per-marker", "3"
    )
    assert made.returncode == 0, made.stderr
    assert "4 marker(s), 12 observations" in made.stdout
    gcps = read_gcp_list(gcp_file)
    assert file_crs(gcps.crs).to_epsg() is not None and len(gcps.observations) == 12
    again = run_cli("gcp", str(noisy_log), "--out", str(gcp_file))
    assert again.returncode == 2 and "exists" in again.stderr and read_gcp_list(gcp_file) == gcps
    out = tmp_path / "m.tif"
    stitched = run_cli("stitch", str(noisy_log), "--out", str(out), "--gcp", str(gcp_file))
    assert stitched.returncode == 0, stitched.stderr
    assert out.is_file() and "12 ground control point observation(s)" in stitched.stdout


def _one_line_error(cli, *words):
    assert cli.returncode == 2, cli.stderr
    lines = cli.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in cli.stderr, cli.stderr
    for word in words:
        assert word in lines[0], lines[0]


def test_bad_gcp_input_is_one_line_and_overwrites_nothing(noisy_log, field, tmp_path):
    out = tmp_path / "m.tif"
    out.write_bytes(b"the user's file")
    elsewhere = tmp_path / "elsewhere.txt"
    elsewhere.write_text(
        format_gcp_list(
            GcpList(
                crs="EPSG:32632",
                observations=(
                    GcpObservation(name="g", image="999999.png", x_px=1, y_px=1, geo_x=5e5, geo_y=5.6e6),
                ),
            )
        )
    )
    bad = tmp_path / "bad.txt"
    bad.write_text("EPSG:32632\n1 2 3\n")
    _one_line_error(run_cli("stitch", str(noisy_log), "--out", str(out), "--gcp", str(bad)), "line 2")
    _one_line_error(
        run_cli("stitch", str(noisy_log), "--out", str(out), "--gcp", str(tmp_path / "no.txt")),
        "does not exist",
    )
    _one_line_error(
        run_cli("stitch", str(noisy_log), "--out", str(out), "--gcp", str(elsewhere)), "999999.png"
    )
    _one_line_error(
        run_cli("stitch", str(noisy_log), "--out", str(out), "--gcp", str(elsewhere), "--no-register"),
        "--no-register",
    )
    assert out.read_bytes() == b"the user's file"
    real = shutil.copytree(noisy_log, tmp_path / "real")  # a real flight's log: no true poses
    lines = (real / "frames.jsonl").read_text().splitlines()
    stripped = [line.replace('"true_lat"', '"was_lat"').replace('"true_lon"', '"was_lon"') for line in lines]
    (real / "frames.jsonl").write_text("\n".join(stripped) + "\n")
    _one_line_error(run_cli("gcp", str(real), "--out", str(tmp_path / "g.txt")), "true poses")
    _one_line_error(
        run_cli("gcp", str(noisy_log), "--out", str(tmp_path / "g.txt"), "--markers", "0"), "--markers"
    )
    _one_line_error(
        run_cli("gcp", str(noisy_log), "--out", str(tmp_path / "g.txt"), "--click-noise", "-1"),
        "--click-noise",
    )
    assert not (tmp_path / "g.txt").exists()


def test_a_simulated_flight_stitched_at_its_true_poses_lands_exactly_and_a_real_one_is_refused(
    noisy_log, field, tmp_path
):
    at_truth = stitch_log(noisy_log, true_poses=True)
    assert at_truth.registration is None  # the truth needs no correction
    assert np.max(placement_errors_px(at_truth.placements, CAMERA, at_truth.grid.crs)) < 1e-6
    assert (
        np.median(
            placement_errors_px(stitch_log(noisy_log, register=False).placements, CAMERA, at_truth.grid.crs)
        )
        > 20
    )
    with pytest.raises(UserError, match="the true poses need no correction"):
        stitch_log(noisy_log, true_poses=True, gcps=gcps_from_truth(noisy_log, markers=3, seed=1))
    real = write_flight(tmp_path / "log", field, speed=2.0, blur=False)  # no true_lat: as a real flight's
    with pytest.raises(UserError, match="only a simulated flight's log has them"):
        stitch_log(real, true_poses=True)
