"""Real ArduPilot in the loop: `overfomo sitl --autopilot ardupilot-sitl` starts ArduCopter SITL (V4.6, its
built-in multicopter physics) over a field, routes its SERIAL0 to UDP 14540 + i and rides the camera on its
SIM_STATE, and the companion flies it as it flies PX4: the mission with home at item 0, ArduPilot's streams
asked for, GUIDED + arm + MISSION_START, ArduPilot's mode names. ArduCopter comes from
$OVERFOMO_ARDUPILOT_SITL (.ci/run unpacks it); without it the flights skip, saying how to get it, and under
CI=true they fail. The bad-input checks need no ArduPilot: stand-ins and ports already taken.
"""

from __future__ import annotations

import json
import os
import re
import socket
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest
from ci_mode import IN_CI, missing
from cli_fixtures import one_line_error, run_cli

from mission.synth import write_synthetic_field

ARDUPILOT_SITL = os.environ.get("OVERFOMO_ARDUPILOT_SITL")
NO_ARDUPILOT = (
    "no ArduCopter SITL: set OVERFOMO_ARDUPILOT_SITL to a folder with arducopter and copter.parm (ArduPilot's "
    "`./waf configure --board sitl && ./waf copter`; README, 'Fly ArduPilot SITL'); .ci/run unpacks one"
)
NEEDS_ARDUPILOT = pytest.mark.skipif(not ARDUPILOT_SITL and not IN_CI, reason=NO_ARDUPILOT)

SPEEDUP = 4  # ArduCopter's --speedup: 4x faster, the same flight
NOMINAL = 3.0
# Each flight its own instance (ports 5760 + 10 i, its link to 14540 + i), off the defaults and off the PX4
# tests' instance 6, so that no flight waits on the ports of the one before it
INSTANCE = 7
ANY_CAMERA_PORT = "tcp://127.0.0.1:0"  # a free one, named in the ready line: the PX4 tests hold the default


def require_ardupilot() -> str:
    if not ARDUPILOT_SITL:
        missing(NO_ARDUPILOT)
    return ARDUPILOT_SITL


def arducopter_processes(workdir: Path) -> list[int]:
    pids = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            if Path(os.readlink(proc / "cwd")) == workdir.resolve():
                pids.append(int(proc.name))
        except OSError:
            continue
    return pids


def fake_arducopter(folder: Path, script: str) -> Path:
    """A folder shaped like an ArduCopter SITL build whose arducopter runs `script` (sh)."""
    folder.mkdir(parents=True)
    (folder / "copter.parm").write_text("FRAME_CLASS 1\n")
    binary = folder / "arducopter"
    binary.write_text(f"#!/bin/sh\n{script}\n")
    binary.chmod(binary.stat().st_mode | stat.S_IXUSR)
    return folder


@pytest.fixture(scope="module")
def ardupilot_field(tmp_path_factory) -> Path:
    return write_synthetic_field(tmp_path_factory.mktemp("ardupilot") / "field", seed=15, size_m=(12.0, 16.0))


def sitl_ardupilot(field: Path, *extra: str, sitl_dir: str | Path, workdir: Path, timeout=120):
    return run_cli(
        "sitl",
        "--field",
        str(field),
        "--autopilot",
        "ardupilot-sitl",
        "--ardupilot-sitl",
        str(sitl_dir),
        "--autopilot-workdir",
        str(workdir),
        *(extra if "--instance" in extra else ("--instance", str(INSTANCE), *extra)),
        *(() if "--camera" in extra else ("--camera", ANY_CAMERA_PORT)),
        timeout=timeout,
    )


# --- bad input: a one-line error, exit 2, nothing left running -------------------------------------------


def test_a_folder_without_arducopter_is_a_one_line_error(ardupilot_field, tmp_path):
    done = sitl_ardupilot(ardupilot_field, sitl_dir=tmp_path, workdir=tmp_path / "run")
    one_line_error(done, "no executable arducopter there")
    done = run_cli(
        "sitl",
        "--field",
        str(ardupilot_field),
        "--autopilot",
        "ardupilot-sitl",
        unset=("OVERFOMO_ARDUPILOT_SITL",),
    )
    one_line_error(done, "no ArduCopter SITL: pass --ardupilot-sitl DIR")


def test_an_arducopter_that_exits_at_start_is_a_one_line_error(ardupilot_field, tmp_path):
    folder = fake_arducopter(tmp_path / "ap", "echo 'bind failed on port 5760'; exit 3")
    done = sitl_ardupilot(ardupilot_field, sitl_dir=folder, workdir=tmp_path / "run")
    one_line_error(done, "ArduCopter SITL exited at start (exit 3)")
    assert "bind failed" in done.stderr  # what it said, so the user need not open the log


def test_an_arducopter_not_ready_in_time_is_a_one_line_error_and_is_stopped(ardupilot_field, tmp_path):
    folder = fake_arducopter(tmp_path / "ap", "echo 'Starting sketch'; exec sleep 600")
    workdir = tmp_path / "run"
    done = sitl_ardupilot(ardupilot_field, "--ready-timeout", "2", sitl_dir=folder, workdir=workdir)
    one_line_error(done, "ArduCopter SITL was not ready within 2 s")
    assert arducopter_processes(workdir) == []  # the stand-in's sleep was arducopter's process: stopped


def test_port_5760_taken_is_a_one_line_error(ardupilot_field, tmp_path):
    folder = fake_arducopter(tmp_path / "ap", "exit 0")
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as taken:
        try:
            taken.bind(("127.0.0.1", 5760))  # instance 0's SERIAL0, where ArduPilot users' tools connect
        except OSError:
            pass  # something else holds it: taken all the same
        done = sitl_ardupilot(ardupilot_field, "--instance", "0", sitl_dir=folder, workdir=tmp_path / "run")
    one_line_error(done, "TCP port 5760 is already taken")


def test_flags_arducopter_has_no_use_for_are_refused(ardupilot_field, tmp_path):
    folder = fake_arducopter(tmp_path / "ap", "exit 0")
    for flags, message in (
        (["--lockstep"], "--lockstep does not apply to --autopilot ardupilot-sitl"),
        (["--px4-sitl", "x"], "--px4-sitl is for --autopilot px4-sih"),
        (["--signing-key", "0" * 64], "does not set up signing on ArduCopter"),
        (["--gcs", "udpout://127.0.0.1:14999"], "always sends to udpout://127.0.0.1:14550"),
    ):
        one_line_error(
            sitl_ardupilot(ardupilot_field, *flags, sitl_dir=folder, workdir=tmp_path / "w"), message
        )


# --- ArduCopter itself ------------------------------------------------------------------------------------


def sitl_command(
    field: Path, workdir: Path, instance: int, *extra: str, speedup: float = SPEEDUP
) -> list[str]:
    """`overfomo sitl --autopilot ardupilot-sitl` over `field` on a free camera port."""
    return [
        sys.executable,
        "-m",
        "overfomo",
        "sitl",
        "--field",
        str(field),
        "--autopilot",
        "ardupilot-sitl",
        "--ardupilot-sitl",
        require_ardupilot(),
        "--autopilot-workdir",
        str(workdir),
        "--instance",
        str(instance),
        "--speedup",
        f"{speedup:g}",
        "--camera",
        ANY_CAMERA_PORT,
        *extra,
    ]


def start_arducopter_sitl(
    field: Path, workdir: Path, instance: int, *extra: str
) -> tuple[subprocess.Popen, str]:
    """`sitl_command` at --speedup 4 in the background, ready; (the process, the camera URL of its ready
    line)."""
    proc = subprocess.Popen(sitl_command(field, workdir, instance, *extra), stderr=subprocess.PIPE, text=True)
    ready = proc.stderr.readline()
    if not ready.startswith(f"sitl ready: mavlink -> udpout://127.0.0.1:{14540 + instance}"):
        proc.kill()
        pytest.fail(ready + proc.stderr.read())
    assert ready.rstrip().endswith(f"fly with --connect udpin://0.0.0.0:{14540 + instance}"), ready
    return proc, re.search(r"camera on (tcp://\S+)", ready).group(1)


def fly_on_arducopter(
    field: Path,
    folder: Path,
    model: Path,
    instance: int,
    *sitl_args: str,
    mission_from=None,
    mission: Path | None = None,
) -> dict:
    """`overfomo sitl --autopilot ardupilot-sitl` at --speedup 4 with `sitl_args`, and the companion flying
    the field on it with nothing but its --connect and --auto-start; (fly, sitl's exit code, the log). With
    `mission_from(instance)` (a ground station uploading it) the companion flies the vehicle's mission."""
    proc, camera = start_arducopter_sitl(
        field, folder / "ardupilot", instance, "--exit-on-landed", *sitl_args
    )
    try:
        if mission_from is not None:
            mission_from(instance)
        done = run_cli(
            "fly",
            *(
                ("--mission-from-vehicle",)
                if mission_from is not None
                else ("--mission", str(mission))
                if mission is not None
                else ("--field", str(field))
            ),
            "--connect",
            f"udpin://0.0.0.0:{14540 + instance}",
            "--camera",
            camera,
            "--auto-start",
            "--model",
            str(model),
            "--nominal",
            str(NOMINAL),
            "--log",
            str(folder / "log"),
            "--no-progress",
            timeout=600,
        )
        sitl_code = proc.wait(120)
    finally:
        if proc.poll() is None:
            proc.terminate()
            proc.wait(30)
    from companion.log.flight_log import read_flight_log

    return {"fly": done, "sitl": sitl_code, "log": read_flight_log(folder / "log"), "folder": folder}


@pytest.fixture(scope="module")
def ardupilot_flight(ardupilot_field, tmp_path_factory, model):
    """The ordinary flight over the synthetic field, then its log scored."""
    folder = tmp_path_factory.mktemp("ardupilot-flight")
    flight = fly_on_arducopter(ardupilot_field, folder, model, INSTANCE)
    flight["score"] = run_cli(
        "score",
        str(folder / "log"),
        "--field",
        str(ardupilot_field),
        "--true-poses",
        "--no-figures",
        "--out",
        str(folder / "score"),
        timeout=600,
    )
    return flight


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_the_companion_flies_every_survey_waypoint_on_arducopter_and_it_lands(ardupilot_flight):
    done, log = ardupilot_flight["fly"], ardupilot_flight["log"]
    assert done.returncode == 0, done.stderr[-3000:]
    assert "mission complete" in done.stdout, done.stdout
    assert ardupilot_flight["sitl"] == 0  # --exit-on-landed: ArduCopter landed and disarmed
    items = log.metadata["mission"]["items"]
    assert log.metadata["mission"]["home_item"] is True and items[0]["frame"] == 0  # home at item 0
    survey = [i for i, item in enumerate(items) if item["command"] == 16 and i > 0]  # NAV_WAYPOINT
    reached = {
        int(m.group(1))
        for e in log.events
        if (m := re.search(r"Reached command #(\d+)", e.get("message", "")))
    }
    assert set(survey) <= reached, (survey, reached)  # none lost to item 0
    assert any("Disarming motors" in e.get("message", "") for e in log.events)


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_arducopter_frames_are_segmented_at_its_true_pose_and_named_in_its_modes(ardupilot_flight):
    frames = ardupilot_flight["log"].frames
    assert len(frames) > 20
    assert all(f["cr"] is not None and f["cl"] is not None for f in frames)
    assert all(f["true_lat"] is not None for f in frames)  # SIM_STATE reached the camera
    assert {f["mode"] for f in frames if f.get("adapting")} == {"AUTO"}  # ArduPilot's name, not MAVSDK's
    modes = [e["message"] for e in ardupilot_flight["log"].events if e["kind"] == "mode"]
    assert "AUTO: adapting the speed" in modes, modes


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_every_speed_commanded_on_arducopter_is_the_law(ardupilot_flight):
    from sitl_fixtures import assert_every_speed_is_the_law

    assert assert_every_speed_is_the_law(ardupilot_flight["log"], NOMINAL) >= 10


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_an_arducopter_log_stitches_and_scores(ardupilot_flight):
    score = ardupilot_flight["score"]
    assert score.returncode == 0, score.stderr[-2000:]
    result = json.loads((ardupilot_flight["folder"] / "score" / "score.json").read_text())
    assert result["iou"]["crop"] > 0.5 and result["iou"]["weed"] > 0.1, result["iou"]


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_no_arducopter_outlives_sitl(ardupilot_field, tmp_path):
    workdir = tmp_path / "run"
    proc, _ = start_arducopter_sitl(ardupilot_field, workdir, INSTANCE + 1)
    assert arducopter_processes(workdir)
    proc.kill()  # SIGKILL: it cannot stop ArduCopter; the kernel's parent-death signal does
    proc.wait(10)
    deadline = time.monotonic() + 20
    while arducopter_processes(workdir) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert arducopter_processes(workdir) == []


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_arducopters_battery_failsafe_returns_it_and_the_companion_commands_nothing(
    ardupilot_field, tmp_path, model
):
    """ArduCopter's own low-battery failsafe (BATT_FS_LOW_ACT 2: RTL) set to act some 20 s after take-off:
    the companion says beforehand that it acts first, and once it does, sends nothing more."""
    capacity = 2250  # mAh: a 5-minute battery at ArduCopter SITL's 27 A
    flight = fly_on_arducopter(
        ardupilot_field,
        tmp_path,
        model,
        INSTANCE + 2,
        "--battery-minutes",
        "5",
        "--param",
        "BATT_FS_LOW_ACT=2",
        "--param",
        f"BATT_LOW_MAH={capacity - 150}",
    )
    done, log = flight["fly"], flight["log"]
    assert done.returncode == 3, done.stdout[-3000:]
    events = log.events
    note = next(e for e in events if e["kind"] == "battery_failsafe")["message"]
    assert "failsafe (RTL) acts at 93 % left" in note and "before the companion's guard" in note, note
    start = next(i for i, e in enumerate(events) if e["kind"] == "failsafe")
    assert "battery" in events[start]["message"].lower() or "CRITICAL" in events[start]["message"], events[
        start
    ]
    assert not {"speed_sent", "rtl", "hold", "land"} & {e["kind"] for e in events[start:]}
    later = [f for f in log.frames if f["t"] >= events[start]["t"] + 1.0]
    assert later and not any(f.get("sent") for f in later)
    assert "RTL" in {f["mode"] for f in later}  # ArduPilot's own return, in its own word
    assert flight["sitl"] == 0  # it landed and disarmed


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_mavproxy_owns_the_mission_on_arducopter_home_row_and_all_and_the_companion_flies_it(
    ardupilot_field, tmp_path, model
):
    """The ordinary .waypoints file (home at row 0, ArduPilot's own convention), uploaded by MAVProxy's `wp
    load` on ArduCopter's SERIAL2: the companion flies it with --mission-from-vehicle from item 1, uploading
    nothing, and every survey waypoint is reached."""
    from mavproxy_fixtures import MavProxy

    waypoints = tmp_path / "survey.waypoints"
    planned = run_cli("plan", str(ardupilot_field), "--out", str(waypoints), "--nominal-speed", str(NOMINAL))
    assert planned.returncode == 0, planned.stderr
    (tmp_path / "mavproxy").mkdir()
    sent: list[int] = []
    proxies = []

    def upload(instance: int) -> None:
        mavproxy = MavProxy(f"tcp:127.0.0.1:{5763 + 10 * instance}", tmp_path / "mavproxy")  # SERIAL2
        proxies.append(mavproxy)
        mavproxy.wait_for(r"Detected vehicle", 60)
        mavproxy.send(f"wp load {waypoints}")
        sent.append(int(mavproxy.wait_for(r"Sent all (\d+) waypoints", 60).group(1)))
        mavproxy.wait_for(r"Flight plan received", 60)

    try:
        flight = fly_on_arducopter(ardupilot_field, tmp_path, model, 5, mission_from=upload)
    finally:
        for mavproxy in proxies:
            mavproxy.close()
    done, log = flight["fly"], flight["log"]
    assert done.returncode == 0 and "mission complete" in done.stdout, done.stdout[-2000:] + done.stderr
    assert flight["sitl"] == 0
    mission = log.metadata["mission"]
    assert mission["from_vehicle"] is True and mission["first_item"] == 1 and len(mission["items"]) == sent[0]
    assert "uploaded" not in [e["kind"] for e in log.events]
    survey = [i for i, item in enumerate(mission["items"]) if item["command"] == 16 and i > 0]
    reached = {
        int(m.group(1))
        for e in log.events
        if (m := re.search(r"Reached command #(\d+)", e.get("message", "")))
    }
    assert survey and set(survey) <= reached, (survey, reached)
    assert any(f.get("adapting") and f["sent"] for f in log.frames)


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_a_mission_ending_in_auto_on_arducopter_gets_the_end_action(ardupilot_field, tmp_path, model):
    """The survey less its final RTL: ArduCopter hovers in AUTO after the last item; the companion sees the
    mission finished and sends the end action (--on-end rtl), and ArduCopter lands."""
    from dataclasses import replace

    from pymavlink.dialects.v20 import common as mavlink
    from sitl_fixtures import planned_survey

    from mission.formats import write_mission

    survey = planned_survey(ardupilot_field, nominal=NOMINAL)
    assert survey.items[-1].command == mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH
    no_return = write_mission(replace(survey, items=survey.items[:-1]), tmp_path / "no-return.plan")
    flight = fly_on_arducopter(ardupilot_field, tmp_path, model, 4, mission=no_return)
    done, log = flight["fly"], flight["log"]
    assert (done.returncode, flight["sitl"]) == (0, 0), done.stdout[-2000:]
    kinds = [e["kind"] for e in log.events]
    finished = kinds.index("mission_finished")
    modes = [e["mode"] for e in log.events[:finished] if e["kind"] == "mode"]
    assert modes[-1] == "AUTO"  # ArduCopter stays in AUTO after the last item
    rtl = kinds.index("rtl")
    assert rtl > finished and log.events[rtl]["message"] == "return to launch: mission finished"
    assert "RTL" in [e["mode"] for e in log.events[rtl:] if e["kind"] == "mode"]


@NEEDS_ARDUPILOT
@pytest.mark.slow
def test_a_stop_while_arducopter_gets_ready_ends_sitl_at_once(ardupilot_field, tmp_path):
    """SIGTERM (as Ctrl-C) in the 40 simulated seconds before ArduCopter is ready: `sitl` ends within
    seconds, exit 0, and ArduCopter with it."""
    import signal

    workdir = tmp_path / "run"
    proc = subprocess.Popen(
        sitl_command(ardupilot_field, workdir, 3, speedup=1), stderr=subprocess.PIPE, text=True
    )
    deadline = time.monotonic() + 30
    while (
        not (workdir / "arducopter.log").exists() or "SERIAL1" not in (workdir / "arducopter.log").read_text()
    ):
        assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
        time.sleep(0.1)
    stopped_at = time.monotonic()
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(15) == 0, proc.stderr.read()
    assert time.monotonic() - stopped_at < 10 and "sitl ready" not in proc.stderr.read()
    deadline = time.monotonic() + 10
    while arducopter_processes(workdir) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert arducopter_processes(workdir) == []
