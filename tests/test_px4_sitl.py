"""Real PX4 in the loop: `overfomo sitl --autopilot px4-sih` starts PX4 SITL (SIH, airframe 10040) over a
field, with the camera at PX4's simulated true pose, and the companion flies it as it flies the built-in
vehicle. PX4 comes from $OVERFOMO_PX4_SITL (.ci/run unpacks it); without it the flights skip, saying how
to get it, and under CI=true they fail. The bad-input checks need no PX4: a folder without one, a px4 that exits at start or never
gets ready (stand-ins), ports already taken.
"""

from __future__ import annotations

import os
import signal
import socket
import stat
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from ci_mode import IN_CI, missing
from cli_fixtures import one_line_error, run_cli

from mission.synth import write_synthetic_field

PX4_SITL = os.environ.get("OVERFOMO_PX4_SITL")
NO_PX4 = (
    "no PX4 SITL: set OVERFOMO_PX4_SITL to a PX4 build folder (bin/px4, etc/), e.g. PX4-Autopilot's "
    "build/px4_sitl_default after `make px4_sitl_default` (README, 'Fly real PX4 SITL'); .ci/run unpacks one"
)
# Without PX4 these skip, but under CI=true (where .ci/run unpacks PX4) they run and fail in require_px4
NEEDS_PX4 = pytest.mark.skipif(not PX4_SITL and not IN_CI, reason=NO_PX4)


def require_px4() -> str:
    if not PX4_SITL:
        missing(NO_PX4)
    return PX4_SITL


SPEED_FACTOR = 4  # PX4_SIM_SPEED_FACTOR: 3.7 x faster, the same speeds (the PX4 build's README)
NOMINAL = 3.0
# The flights' PX4 instance: off PX4's default 0, so a PX4 SITL or evaluation already on the machine keeps its
# ports (an evaluation takes the lowest free instances)
INSTANCE = 6


def px4_processes(workdir: Path) -> list[int]:
    """PIDs of px4 processes whose working folder is `workdir`."""
    pids = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            if Path(os.readlink(proc / "cwd")) == workdir.resolve() and "px4" in (proc / "comm").read_text():
                pids.append(int(proc.name))
        except OSError:
            continue
    return pids


def fake_px4(folder: Path, script: str) -> Path:
    """A folder shaped like a PX4 SITL build whose bin/px4 runs `script` (sh)."""
    (folder / "bin").mkdir(parents=True)
    (folder / "etc" / "init.d-posix").mkdir(parents=True)
    (folder / "etc" / "init.d-posix" / "rcS").write_text("# a stand-in\n")
    binary = folder / "bin" / "px4"
    binary.write_text(f"#!/bin/sh\n{script}\n")
    binary.chmod(binary.stat().st_mode | stat.S_IXUSR)
    return folder


@pytest.fixture(scope="module")
def px4_field(tmp_path_factory) -> Path:
    return write_synthetic_field(tmp_path_factory.mktemp("px4") / "field", seed=15, size_m=(12.0, 16.0))


def sitl_px4(field: Path, *extra: str, px4_sitl: str | Path | None = None, workdir: Path, timeout=120):
    return run_cli(
        "sitl",
        "--field",
        str(field),
        "--autopilot",
        "px4-sih",
        "--px4-sitl",
        str(px4_sitl or PX4_SITL),
        "--px4-workdir",
        str(workdir),
        *(extra if "--instance" in extra else ("--instance", str(INSTANCE), *extra)),
        timeout=timeout,
    )


# --- bad input: a one-line error, exit 2, nothing left running -------------------------------------------


def test_a_folder_without_px4_is_a_one_line_error(px4_field, tmp_path):
    done = sitl_px4(px4_field, px4_sitl=tmp_path, workdir=tmp_path / "run")
    one_line_error(done, "no executable bin/px4 there")


def test_a_px4_that_exits_at_start_is_a_one_line_error(px4_field, tmp_path):
    folder = fake_px4(
        tmp_path / "px4", "echo 'ERROR [px4] Startup script returned with return value: 1'; exit 3"
    )
    done = sitl_px4(px4_field, px4_sitl=folder, workdir=tmp_path / "run")
    one_line_error(done, "PX4 SITL exited at start (exit 3)")
    assert "Startup script returned" in done.stderr  # what PX4 said, so the user need not open the log


def test_a_px4_not_ready_in_time_is_a_one_line_error_and_is_stopped(px4_field, tmp_path):
    folder = fake_px4(tmp_path / "px4", "echo booting; exec sleep 600")
    workdir = tmp_path / "run"
    done = sitl_px4(px4_field, "--ready-timeout", "2", px4_sitl=folder, workdir=workdir)
    one_line_error(done, "PX4 SITL was not ready within 2 s")
    assert px4_processes(workdir) == []  # the stand-in's sleep was px4's process: stopped


def test_ports_already_taken_are_a_one_line_error(px4_field, tmp_path):
    folder = fake_px4(tmp_path / "px4", "exit 0")
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 19410 + 7))  # instance 7's truth link
        done = sitl_px4(px4_field, "--instance", "7", px4_sitl=folder, workdir=tmp_path / "run")
    one_line_error(done, "UDP port 19417 is already taken")
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as camera:  # the camera's, before PX4 starts
        camera.bind(("127.0.0.1", 0))
        port = camera.getsockname()[1]
        done = sitl_px4(
            px4_field, "--camera", f"tcp://127.0.0.1:{port}", px4_sitl=folder, workdir=tmp_path / "run2"
        )
    one_line_error(done, f"TCP port {port} is already taken")


def test_flags_px4_has_no_use_for_are_refused(px4_field, tmp_path):
    folder = fake_px4(tmp_path / "px4", "exit 0")
    for flags, message in (
        (["--lockstep"], "--lockstep does not apply to --autopilot px4-sih"),
        (["--ardupilot-sitl", "x"], "--ardupilot-sitl is for --autopilot ardupilot-sitl"),
        (["--wind", "4"], "--wind does not apply"),
        (["--gcs", "udpout://127.0.0.1:14999"], "always sends to udpout://127.0.0.1:14550"),
    ):
        one_line_error(sitl_px4(px4_field, *flags, px4_sitl=folder, workdir=tmp_path / "run"), message)
    one_line_error(
        run_cli("sitl", "--field", str(px4_field), "--px4-workdir", "w"), "is for a real autopilot"
    )


# --- PX4 itself ------------------------------------------------------------------------------------------


def start_sitl(field: Path, workdir: Path, *extra: str) -> tuple[subprocess.Popen, str]:
    """`overfomo sitl --autopilot px4-sih` in the background; (process, its ready line)."""
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "overfomo",
            "sitl",
            "--field",
            str(field),
            "--autopilot",
            "px4-sih",
            "--px4-sitl",
            require_px4(),
            "--px4-workdir",
            str(workdir),
            "--instance",
            str(INSTANCE),
            *extra,
        ],
        stderr=subprocess.PIPE,
        text=True,
    )
    line = proc.stderr.readline()
    assert line.startswith(f"sitl ready: mavlink -> udpout://127.0.0.1:{14540 + INSTANCE}"), (
        line + proc.stderr.read()
    )
    return proc, line


def fly_on_px4(model: Path, log: Path, *args: str) -> subprocess.CompletedProcess:
    """`overfomo fly` on PX4 instance INSTANCE, auto-started at NOMINAL; `args` say what to fly (--field F,
    --mission-from-vehicle) and anything more."""
    return run_cli(
        "fly",
        *args,
        "--connect",
        f"udpin://0.0.0.0:{14540 + INSTANCE}",
        "--auto-start",
        "--model",
        str(model),
        "--nominal",
        str(NOMINAL),
        "--log",
        str(log),
        "--no-progress",
        timeout=600,
    )


def stop_sitl(proc: subprocess.Popen) -> None:
    """End an `overfomo sitl` still running (and with it PX4)."""
    if proc.poll() is None:
        proc.terminate()
        proc.wait(30)


@NEEDS_PX4
@pytest.mark.slow
@pytest.mark.parametrize("ending", ["SIGTERM", "parent killed"])
def test_no_px4_outlives_sitl(px4_field, tmp_path, ending):
    workdir = tmp_path / "run"
    if ending == "SIGTERM":
        proc, _ = start_sitl(px4_field, workdir)
        assert px4_processes(workdir)
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(30) == 0
    else:  # `overfomo sitl` killed with SIGKILL: it cannot stop PX4; the kernel's parent-death signal does
        proc, _ = start_sitl(px4_field, workdir)
        assert px4_processes(workdir)
        proc.kill()
        proc.wait(10)
    deadline = time.monotonic() + 20
    while px4_processes(workdir) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert px4_processes(workdir) == []


@pytest.fixture(scope="module")
def px4_flight(px4_field, tmp_path_factory, model):
    """The companion flies the synthetic field on PX4 SITL at PX4_SIM_SPEED_FACTOR 4, serving its live view,
    which a watcher polls through the flight (/state, and each new frame's image)."""
    import json
    import threading
    import urllib.request

    folder = tmp_path_factory.mktemp("px4-flight")
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        live_port = probe.getsockname()[1]
    seen: list[dict] = []
    images: dict[int, int] = {}  # frame seq -> HTTP status of its image
    landed = threading.Event()

    def watch() -> None:  # a crew's browser, reduced to its requests
        while not landed.wait(0.5):
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{live_port}/state", timeout=5) as answer:
                    state = json.loads(answer.read())
                seen.append(state)
                for frame in state["frames"][-1:]:
                    if frame["image"] and frame["seq"] not in images:
                        url = f"http://127.0.0.1:{live_port}/frame/{frame['seq']}"
                        with urllib.request.urlopen(url, timeout=5) as image:
                            images[frame["seq"]] = image.status
            except OSError:
                continue  # not serving yet, or already stopped

    proc, ready = start_sitl(px4_field, folder / "px4", "--speedup", str(SPEED_FACTOR), "--exit-on-landed")
    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    try:
        done = fly_on_px4(
            model, folder / "log", "--field", str(px4_field), "--live-view", f"127.0.0.1:{live_port}"
        )
        sitl_code = proc.wait(120)
    finally:
        landed.set()
        watcher.join(10)
        stop_sitl(proc)
    from companion.log.flight_log import read_flight_log

    return {
        "fly": done,
        "sitl": sitl_code,
        "log": read_flight_log(folder / "log"),
        "folder": folder,
        "ready": ready,
        "live_states": seen,
        "live_images": images,
    }


@NEEDS_PX4
@pytest.mark.slow
def test_the_companion_flies_px4_sitl_to_the_end_and_px4_lands(px4_flight):
    done, log = px4_flight["fly"], px4_flight["log"]
    assert done.returncode == 0, done.stderr[-3000:]
    assert "mission complete" in done.stdout and "without the camera" not in done.stdout, done.stdout
    assert px4_flight["sitl"] == 0  # --exit-on-landed: PX4 landed and disarmed
    kinds = [e["kind"] for e in log.events]
    assert "mission_finished" in kinds and "uploaded" in kinds
    assert {f["header"]["source"] if "header" in f else "px4-sih" for f in log.frames} == {"px4-sih"}


@NEEDS_PX4
@pytest.mark.slow
def test_px4_frames_come_one_a_simulated_second_segmented_at_px4s_true_pose(px4_flight):
    frames = px4_flight["log"].frames
    assert len(frames) > 20
    times = [f["t"] for f in frames]
    steps = {round(b - a, 6) for a, b in zip(times, times[1:], strict=False)}
    assert steps <= {1.0, 2.0}, steps  # one a simulated second (a frame rendered late skips an instant)
    assert sum(b - a == 1.0 for a, b in zip(times, times[1:], strict=False)) >= 0.9 * (len(times) - 1)
    assert all(f["cr"] is not None and f["cl"] is not None for f in frames)
    # the geotag (PX4's estimate, interpolated at the frame's time) against the true pose the frame was cut at
    from mission.geodesy import LocalFrame

    frame = LocalFrame(frames[0]["true_lat"], frames[0]["true_lon"])
    errors = []
    for f in frames:
        e1, n1 = frame.to_local(f["lat"], f["lon"])
        e2, n2 = frame.to_local(f["true_lat"], f["true_lon"])
        errors.append(((e1 - e2) ** 2 + (n1 - n2) ** 2) ** 0.5)
    # PX4 SIH's GNSS is noisy and the EKF filters it: decimetres, as on a real vehicle without RTK
    assert float(np.median(errors)) < 0.5 and max(errors) < 1.5, (
        f"geotag error median {np.median(errors):.2f} m, worst {max(errors):.2f} m"
    )


@NEEDS_PX4
@pytest.mark.slow
def test_the_live_view_follows_the_flight_on_px4(px4_flight):
    states, images = px4_flight["live_states"], px4_flight["live_images"]
    frames = [len(state["frames"]) for state in states]
    assert len(states) >= 5 and frames == sorted(frames) and frames[-1] >= 10, frames
    assert len(images) >= 5 and set(images.values()) == {200}
    kinds = {event["kind"] for state in states for event in state["events"]}
    assert {"mission_start", "survey"} <= kinds, kinds


@NEEDS_PX4
@pytest.mark.slow
def test_every_speed_commanded_on_px4_is_the_law_on_the_logged_metrics(px4_flight):
    from sitl_fixtures import assert_every_speed_is_the_law

    assert assert_every_speed_is_the_law(px4_flight["log"], NOMINAL) >= 10


# --- the evaluation on PX4 -------------------------------------------------------------------------------


def test_evaluate_on_px4_refuses_what_cannot_apply_before_any_flight(tmp_path):
    from mission.errors import UserError
    from overfomo.evaluation.specs import EvalConfig, RaySettings

    folder = fake_px4(tmp_path / "px4", "exit 0")
    for settings, message in (
        ({"autopilot": "px4-sih", "px4_sitl": tmp_path}, "no executable bin/px4 there"),
        ({"autopilot": "builtin", "speedup": 2.0}, "--speedup are for a real autopilot"),
        ({"autopilot": "px4-sih", "px4_sitl": folder, "speedup": 0.0}, "--speedup must be in (0, 10]"),
        ({"autopilot": "px4-sih", "px4_sitl": folder, "gps_noise_m": 1.0}, "PX4 SIH simulates its own GNSS"),
        ({"autopilot": "px4-sih", "px4_sitl": folder, "ray": RaySettings()}, "--ray flies the built-in"),
        ({"autopilot": "px4-sih", "px4_sitl": folder, "jobs": 11}, "at most 10 PX4 SIH instances"),
        ({"autopilot": "px4-sih", "px4_sitl": folder, "true_poses": True, "gcp_markers": 5}, "--gcps and"),
    ):
        with pytest.raises(UserError) as refused:
            EvalConfig(out=tmp_path / "eval", **settings).check()
        assert message in str(refused.value)
    done = run_cli(
        "evaluate", "--autopilot", "px4-sih", "--px4-sitl", str(tmp_path), "--out", str(tmp_path / "e")
    )
    one_line_error(done, "no executable bin/px4 there")
    assert not (tmp_path / "e").exists()


def test_an_evaluation_folder_is_resumed_only_with_the_setup_it_was_flown_with(tmp_path):
    import json

    from mission.errors import UserError
    from overfomo.evaluation.paths import EvalPaths
    from overfomo.evaluation.runner import check_setup
    from overfomo.evaluation.specs import EvalConfig

    paths = EvalPaths(tmp_path / "eval")
    (paths.out / "flights" / "field" / "stc-pa-3" / "log").mkdir(parents=True)  # flown before setup.json
    px4 = EvalConfig(out=paths.out, autopilot="px4-sih", px4_sitl=fake_px4(tmp_path / "px4", "exit 0"))
    px4.speedup, px4.true_poses = 4.0, True
    with pytest.raises(
        UserError, match="holds flights on the built-in vehicle; this run would have them on px4"
    ):
        check_setup(px4, paths)
    check_setup(EvalConfig(out=paths.out), paths)
    assert json.loads(paths.setup.read_text()) == {
        "autopilot": "builtin",
        "speedup": 1.0,
        "true_poses": False,
    }
    other = EvalPaths(tmp_path / "other")
    other.out.mkdir()
    check_setup(px4, other)
    with pytest.raises(
        UserError, match="speed factor 4, scored at their true poses; this run would have them on the"
    ):
        check_setup(EvalConfig(out=other.out), other)


def test_flights_side_by_side_take_px4_instances_nothing_else_holds():
    from overfomo.evaluation.processes import InstancePool, StageError

    pool = InstancePool(3, usable=lambda instance: instance != 0)  # instance 0's ports: another PX4's
    with pool.take() as first, pool.take() as second:
        assert (first, second) == (1, 2)
        with pytest.raises(StageError, match="no SITL instance free"), pool.take():
            pass
    with pool.take() as again:
        assert again == 1


@NEEDS_PX4
@pytest.mark.slow
def test_evaluate_flies_px4_side_by_side_and_scores_it_like_the_builtin_vehicle(px4_field, tmp_path, model):
    """`overfomo evaluate --autopilot px4-sih`: two flights at once on two PX4 instances, scored at the
    true poses SIH rendered the frames at (PX4's EKF geotags are decimetres and degrees off, which costs
    the mosaic more than the flight does; docs/ground_tools.md), with IoU near the built-in vehicle's over
    the same field."""
    import json

    common = [
        "evaluate",
        "--fields",
        str(px4_field),
        "--speeds",
        str(NOMINAL),
        "--methods",
        "stc-pa",
        "overfomo",
        "--model",
        str(model),
    ]
    px4 = run_cli(
        *common,
        "--autopilot",
        "px4-sih",
        "--px4-sitl",
        require_px4(),
        "--speedup",
        str(SPEED_FACTOR),
        "--jobs",
        "2",
        "--true-poses",
        "--out",
        str(tmp_path / "px4"),
        timeout=900,
    )
    assert px4.returncode == 0, px4.stdout[-2000:] + px4.stderr[-2000:]
    builtin = run_cli(*common, "--jobs", "1", "--out", str(tmp_path / "builtin"), timeout=900)
    assert builtin.returncode == 0, builtin.stdout[-2000:] + builtin.stderr[-2000:]
    flights = sorted((tmp_path / "px4" / "flights").glob("*/*"))
    instances = {(f / "sitl.log").read_text().split("--instance ")[1].split()[0] for f in flights}
    assert len(flights) == 2 and len(instances) == 2  # both held an instance at once
    rows = {
        (vehicle, row["method"]): row
        for vehicle in ("px4", "builtin")
        for row in json.loads((tmp_path / vehicle / "results.json").read_text())["flights"]
    }
    for method in ("stc-pa", "overfomo"):
        on_px4, on_builtin = rows["px4", method], rows["builtin", method]
        assert on_px4["status"] == "ok" and on_px4["frames"] > 20
        for cls in ("iou_crop", "iou_weed"):
            assert on_px4[cls] == pytest.approx(on_builtin[cls], abs=0.1), (method, cls, on_px4, on_builtin)


def mavproxy_upload_then_fly(field: Path, workdir: Path, waypoints: Path, model: Path, log: Path):
    """PX4 SITL booted afresh, MAVProxy on its ground-station link uploading `waypoints` (`wp load`), then
    `overfomo fly --mission-from-vehicle`: (fly's result, sitl's exit code, MAVProxy's items sent)."""
    from mavproxy_fixtures import MavProxy

    proc, _ = start_sitl(field, workdir / "px4", "--speedup", str(SPEED_FACTOR), "--exit-on-landed")
    (workdir / "mavproxy").mkdir(parents=True)
    mavproxy = MavProxy(f"udpout:127.0.0.1:{18570 + INSTANCE}", workdir / "mavproxy")  # PX4's GCS link
    try:
        mavproxy.wait_for(r"Detected vehicle", 60)
        mavproxy.send(f"wp load {waypoints}")
        sent = int(mavproxy.wait_for(r"Sent all (\d+) waypoints", 60).group(1))
        mavproxy.wait_for(r"MISSION_ACK: TYPE_MISSION: ACCEPTED", 60)  # PX4 ACKs, then checks
        done = fly_on_px4(model, log, "--mission-from-vehicle")
        if done.returncode == 0:
            proc.wait(120)
    finally:
        mavproxy.close()
        stop_sitl(proc)
    return done, proc.returncode, sent


@pytest.fixture(scope="module")
def px4_waypoints(px4_field, tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("waypoints")
    files = {}
    for name, extra in (("with-home", []), ("px4", ["--no-home-row"])):
        files[name] = folder / f"survey-{name}.waypoints"
        done = run_cli(
            "plan", str(px4_field), "--out", str(files[name]), "--nominal-speed", str(NOMINAL), *extra
        )
        assert done.returncode == 0, done.stderr
    return files


@NEEDS_PX4
@pytest.mark.slow
def test_px4_rejects_mavproxys_home_row_and_the_companion_says_so_before_arming(
    px4_field, px4_waypoints, tmp_path, model
):
    """MAVProxy's `wp load` of a QGC WPL file sends its home row as item 0: PX4 rejects the mission ('takeoff
    not first waypoint item', in its px4.log), and the companion refuses it before arming."""
    done, _, _ = mavproxy_upload_then_fly(
        px4_field, tmp_path, px4_waypoints["with-home"], model, tmp_path / "log"
    )
    assert "Mission rejected: takeoff not first waypoint item" in (tmp_path / "px4" / "px4.log").read_text()
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert "take-off at item 1, after a QGC WPL home row" in done.stderr.strip().splitlines()[-1], done.stderr
    assert "arming" not in done.stdout and not (tmp_path / "log").exists()


@NEEDS_PX4
@pytest.mark.slow
def test_mavproxy_owns_the_mission_on_px4_and_the_companion_flies_it(
    px4_field, px4_waypoints, tmp_path, model
):
    """The file from `overfomo plan --no-home-row` PX4 takes from MAVProxy, and the companion flies it with
    --mission-from-vehicle, uploading nothing."""
    from companion.log.flight_log import read_flight_log

    done, sitl_code, sent = mavproxy_upload_then_fly(
        px4_field, tmp_path, px4_waypoints["px4"], model, tmp_path / "log"
    )
    assert done.returncode == 0 and "mission complete" in done.stdout, done.stdout[-2000:] + done.stderr
    assert sitl_code == 0  # landed and disarmed
    log = read_flight_log(tmp_path / "log")
    kinds = [e["kind"] for e in log.events]
    assert "uploaded" not in kinds and "mission_finished" in kinds
    assert log.metadata["mission"]["from_vehicle"] is True and log.metadata["mission"]["first_item"] == 0
    assert len(log.metadata["mission"]["items"]) == sent
    assert any(f.get("adapting") and f["sent"] for f in log.frames)  # it adapted the speed


def px4_acks(gcs, key: bytes | None, *, within_s: float = 4.0) -> bool:
    """Whether PX4 (instance INSTANCE) acknowledges a COMMAND_LONG that a ground station sends signed with
    `key`, or unsigned (None). One socket for every probe: PX4 answers the first address it heard on a link.
    The frames are packed apart from `gcs`, which reads without checking signatures, so an answer counts
    whatever key the probe used."""
    from pymavlink.dialects.v20 import common as mavlink2

    from mission.signing_key import signing_timestamp

    packer = mavlink2.MAVLink(None, srcSystem=250, srcComponent=mavlink2.MAV_COMP_ID_MISSIONPLANNER)
    if key is not None:
        packer.signing.secret_key, packer.signing.sign_outgoing = key, True
        packer.signing.link_id, packer.signing.timestamp = 1, signing_timestamp(time.time())
    command = packer.command_long_encode(
        INSTANCE + 1,
        1,
        mavlink2.MAV_CMD_REQUEST_MESSAGE,
        0,
        mavlink2.MAVLINK_MSG_ID_AUTOPILOT_VERSION,
        0,
        0,
        0,
        0,
        0,
        0,
    )
    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        gcs.write(command.pack(packer))
        ack = gcs.recv_match(type="COMMAND_ACK", blocking=True, timeout=0.5)
        if ack is not None and ack.command == mavlink2.MAV_CMD_REQUEST_MESSAGE:
            return True
    return False


@NEEDS_PX4
@pytest.mark.slow
def test_the_companion_flies_px4_signed_and_px4_answers_no_unsigned_command(px4_field, tmp_path, model):
    """`sitl --signing-key` installs the key in PX4 before it boots; PX4 then answers only signed commands,
    and the companion, signing through its router, flies the survey on it."""
    from companion.log.flight_log import read_flight_log
    from mission.signing_key import load_signing_key

    key_file = tmp_path / "key.txt"
    key_file.write_text("ab" * 32 + "\n")
    key = load_signing_key(key_file)
    proc, _ = start_sitl(
        px4_field,
        tmp_path / "px4",
        "--speedup",
        str(SPEED_FACTOR),
        "--exit-on-landed",
        "--signing-key",
        str(key_file),
    )
    os.environ.setdefault("MAVLINK20", "1")  # signing is MAVLink 2's
    from pymavlink import mavutil

    gcs = mavutil.mavlink_connection(
        f"udpout:127.0.0.1:{18570 + INSTANCE}", dialect="common"
    )  # PX4's GCS link
    try:
        unsigned, wrong, signed = (
            px4_acks(gcs, None),
            px4_acks(gcs, bytes(32 * [7])),
            px4_acks(gcs, key),
        )
        gcs.close()
        done = fly_on_px4(model, tmp_path / "log", "--field", str(px4_field), "--signing-key", str(key_file))
        sitl_code = proc.wait(120)
    finally:
        stop_sitl(proc)
    assert (unsigned, wrong, signed) == (False, False, True)
    assert done.returncode == 0 and "mission complete" in done.stdout, done.stdout[-2000:] + done.stderr
    assert sitl_code == 0
    log = read_flight_log(tmp_path / "log")
    assert any(f["sent"] and f["ack_ms"] is not None for f in log.frames)  # signed speed commands, acked
