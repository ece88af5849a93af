"""The ground station owns the mission: a real MAVProxy process uploads our `.waypoints` (from `overfomo
plan`) to the SITL bridge through its --gcs link (`wp load`), then the companion flies it with
--mission-from-vehicle in lockstep, planning and uploading nothing, while MAVProxy watches the flight (mode,
mission progress, speed). MAVProxy's `wp load` sends a file's first row as item 0: a QGC WPL home row there
makes PX4 reject the mission (its take-off is no longer first), so for PX4 the file is written without it
(`overfomo plan --no-home-row`); with it, the bridge rejects the mission as PX4 does and the companion
refuses before arming, saying why. A vehicle that holds no mission: a one-line error, exit 2, no log.
"""

from __future__ import annotations

import asyncio
import re
import threading
import time
from pathlib import Path

import pytest
from cli_fixtures import run_cli
from mavproxy_fixtures import MavProxy
from sitl_fixtures import lockstep_sitl

from companion.flight.app import EXIT_OK, fly
from companion.log.flight_log import read_flight_log

NOMINAL = 3.0


@pytest.fixture(scope="module")
def waypoints(workdir, field_dir) -> Path:
    out = workdir / "survey.waypoints"
    done = run_cli("plan", str(field_dir), "--out", str(out), "--nominal-speed", str(NOMINAL))
    assert done.returncode == 0, done.stderr
    return out


@pytest.fixture(scope="module")
def px4_waypoints(workdir, field_dir) -> Path:
    """The survey as MAVProxy must upload it to PX4: without the home row, the take-off as item 0."""
    out = workdir / "survey-px4.waypoints"
    done = run_cli(
        "plan", str(field_dir), "--out", str(out), "--nominal-speed", str(NOMINAL), "--no-home-row"
    )
    assert done.returncode == 0, done.stderr
    return out


def ground_speeds(lines: list[str]) -> list[float]:
    """The groundspeed of each VFR_HUD that MAVProxy's `status VFR_HUD` printed."""
    return [float(m.group(1)) for line in lines if (m := re.search(r"groundspeed\s*:\s*([-0-9.]+)", line))]


def tlog_view(tlog: Path) -> tuple[list[str], list[tuple[str, float]]]:
    """What MAVProxy received, from its telemetry log: the vehicle's modes in order (as MAVProxy names them,
    through pymavlink) and each VFR_HUD's (mode, groundspeed). MAVProxy's "Mode X" lines come at most every
    2 s of wall time (mavproxy_link.py), so a short mode on a fast host never gets one: the log has them all."""
    from pymavlink import mavutil

    log = mavutil.mavlink_connection(str(tlog))
    modes: list[str] = []
    speeds: list[tuple[str, float]] = []
    while (msg := log.recv_match(type=["HEARTBEAT", "VFR_HUD"])) is not None:
        if msg.get_type() == "HEARTBEAT" and msg.get_srcSystem() == 1:
            if not modes or modes[-1] != log.flightmode:
                modes.append(log.flightmode)
        elif msg.get_type() == "VFR_HUD" and modes:
            speeds.append((modes[-1], float(msg.groundspeed)))
    return modes, speeds


ASK_EVERY_SIM_S = 10  # a crew's `status VFR_HUD`, once every this many simulated seconds


@pytest.fixture(scope="module")
def gcs_flight(workdir, field_dir, model, px4_waypoints):
    """MAVProxy uploads the survey (without the home row, as PX4 needs it), the companion flies it with
    --mission-from-vehicle, MAVProxy watches."""
    with lockstep_sitl(field_dir, gcs=True) as sitl:
        proxy_dir = workdir / "mavproxy"
        proxy_dir.mkdir()
        mavproxy = MavProxy(f"udpin:127.0.0.1:{sitl.gcs_port}", proxy_dir)
        watching = threading.Event()
        asked = []
        missions = sitl.bridge.protocol.missions
        try:
            mavproxy.wait_for(r"Detected vehicle 1:1", 60)
            mavproxy.send(f"wp load {px4_waypoints}")
            sent = int(mavproxy.wait_for(r"Sent all (\d+) waypoints", 30).group(1))
            mavproxy.wait_for(r"MISSION_ACK: TYPE_MISSION: ACCEPTED", 10)
            commits_before = len(missions.events)
            mission_on_vehicle = list(missions.mission)

            def ask_speed() -> None:  # on the flight's clock, not this host's: the count is the flight's
                last = None
                while not watching.wait(0.005):
                    tick = int(sitl.bridge.vehicle.t // ASK_EVERY_SIM_S)
                    if tick != last:
                        last = tick
                        mavproxy.send("status VFR_HUD")
                        asked.append(tick)

            asker = threading.Thread(target=ask_speed, daemon=True)
            asker.start()
            config = sitl.fly_config(
                mission_from_vehicle=True, model=model, log_dir=workdir / "flight", nominal=NOMINAL
            )
            result = asyncio.run(asyncio.wait_for(fly(config), 240))
            watching.set()
            asker.join(5)
            deadline = time.monotonic() + 30  # every question answered (bounded: MAVProxy may be slow)
            while len(ground_speeds(mavproxy.lines)) < len(asked) and time.monotonic() < deadline:
                time.sleep(0.1)
            return {
                "result": result,
                "log": read_flight_log(workdir / "flight"),
                "sent": sent,
                "commits": len(missions.events) - commits_before,
                "mission_before": mission_on_vehicle,
                "mission_after": list(missions.mission),
                "mavproxy": list(mavproxy.lines),
                "asked": len(asked),
                "tlog": proxy_dir / "mav.tlog",
            }
        finally:
            watching.set()
            mavproxy.close()  # before the telemetry log is read: it is complete once MAVProxy has ended
            (proxy_dir / "output.txt").write_text("\n".join(mavproxy.lines) + "\n")  # a post-mortem


def fly_the_vehicles_mission(sitl, model: Path, log_dir: Path, *extra: str):
    """`overfomo fly --mission-from-vehicle` against the lockstep bridge `sitl`, as a user runs it."""
    return run_cli(
        "fly",
        "--mission-from-vehicle",
        *extra,
        "--connect",
        sitl.connect_url,
        "--camera",
        sitl.camera_url,
        "--model",
        str(model),
        "--log",
        str(log_dir),
        "--no-progress",
        timeout=120,
    )


# --- the home row, recognised (pure) ------------------------------------------------------------------------


def wpl_rows_as_uploaded(path: Path) -> list:
    """A .waypoints file's rows as MAVProxy's `wp load` sends them: row 0 (home) as item 0, then the rest."""
    from mission.formats import read_mission
    from mission.items import MissionItem

    mission = read_mission(path)
    lat, lon, alt = mission.home
    from pymavlink.dialects.v20 import common as mavlink

    home_row = MissionItem(
        seq=0,
        frame=mavlink.MAV_FRAME_GLOBAL,
        command=mavlink.MAV_CMD_NAV_WAYPOINT,
        current=1,
        x=lat,
        y=lon,
        z=alt,
    )
    return [home_row] + [MissionItem(**{**vars(item), "seq": item.seq + 1}) for item in mission.items]


def test_the_home_row_is_recognised_and_only_it(waypoints):
    from dataclasses import replace

    from pymavlink.dialects.v20 import common as mavlink

    from companion.link.mission_transfer import is_wpl_home_row
    from mission.formats import read_mission

    uploaded = wpl_rows_as_uploaded(waypoints)
    assert is_wpl_home_row(uploaded)
    ours = list(read_mission(waypoints).items)  # what `overfomo fly --mission` uploads: no home row
    assert not is_wpl_home_row(ours)
    relative_first = [replace(uploaded[0], frame=mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT)] + uploaded[1:]
    assert not is_wpl_home_row(relative_first)
    all_absolute = [replace(item, frame=mavlink.MAV_FRAME_GLOBAL) for item in uploaded]
    assert not is_wpl_home_row(all_absolute)  # a mission flown in absolute altitudes throughout
    assert not is_wpl_home_row(uploaded[:1])
    # PX4 SITL handed MAVProxy's upload back with the _INT frames: the home row as MAV_FRAME_GLOBAL_INT (5),
    # the waypoints as MAV_FRAME_GLOBAL_RELATIVE_ALT_INT (6), commands as MAV_FRAME_MISSION (2)
    int_frames = {
        mavlink.MAV_FRAME_GLOBAL: mavlink.MAV_FRAME_GLOBAL_INT,
        mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT: mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
    }
    as_px4_returns = [replace(item, frame=int_frames.get(item.frame, item.frame)) for item in uploaded]
    assert as_px4_returns[0].frame == mavlink.MAV_FRAME_GLOBAL_INT and is_wpl_home_row(as_px4_returns)
    assert not is_wpl_home_row([replace(item, frame=mavlink.MAV_FRAME_GLOBAL_INT) for item in uploaded])


def test_the_home_row_never_makes_a_far_mission_look_local(waypoints):
    from dataclasses import replace

    from companion.flight.preflight import mission_from_vehicle
    from companion.link.mission_transfer import to_mavsdk_item
    from mission.errors import UserError

    uploaded = wpl_rows_as_uploaded(waypoints)
    home = (uploaded[0].x, uploaded[0].y, 0.0)
    # here, but PX4 will not fly a take-off after the home row: refused before arming, saying what to do
    with pytest.raises(UserError, match="take-off at item 1, after a QGC WPL home row") as refused:
        mission_from_vehicle([to_mavsdk_item(i) for i in uploaded], home, max_home_distance_m=1000.0)
    assert "takeoff not first waypoint item" in str(refused.value) and "--no-home-row" in str(refused.value)
    without = [replace(item, seq=item.seq - 1) for item in uploaded[1:]]  # `overfomo plan --no-home-row`
    plan = mission_from_vehicle([to_mavsdk_item(i) for i in without], home, max_home_distance_m=1000.0)
    assert plan.first_item == 0 and len(plan.items) == len(without)
    assert plan.items[3].x == pytest.approx(without[3].x, abs=1e-7)
    # the survey 5 km north, its home row at the vehicle's home: still a mission for another place
    far = [uploaded[0]] + [replace(i, x=i.x + 0.045) if i.x else i for i in uploaded[1:]]
    with pytest.raises(UserError, match="another place"):
        mission_from_vehicle([to_mavsdk_item(i) for i in far], home, max_home_distance_m=1000.0)


# --- with MAVProxy ----------------------------------------------------------------------------------------


@pytest.mark.slow
def test_mavproxy_uploads_the_px4_waypoints_file_take_off_first(gcs_flight, px4_waypoints):
    rows = [ln for ln in px4_waypoints.read_text().splitlines()[1:] if ln.strip()]
    assert gcs_flight["sent"] == len(rows)  # every row, the first as item 0
    first = gcs_flight["mission_before"][0]
    from pymavlink.dialects.v20 import common as mavlink

    assert first.command == mavlink.MAV_CMD_NAV_TAKEOFF


@pytest.mark.slow
def test_a_home_row_uploaded_by_mavproxy_is_rejected_as_px4_does_and_the_companion_says_why(
    workdir, field_dir, model, waypoints, tmp_path
):
    """MAVProxy's `wp load` of a QGC WPL file sends its home row as item 0; PX4 SITL then rejected the
    mission ('takeoff not first waypoint item') and would not enter AUTO.MISSION. The bridge does as PX4
    does, and the companion refuses before arming, saying what to upload instead."""
    log_dir = tmp_path / "log"
    with lockstep_sitl(field_dir, gcs=True) as sitl:
        proxy_dir = tmp_path / "mavproxy"
        proxy_dir.mkdir()
        mavproxy = MavProxy(f"udpin:127.0.0.1:{sitl.gcs_port}", proxy_dir)
        try:
            mavproxy.wait_for(r"Detected vehicle 1:1", 60)
            mavproxy.send(f"wp load {waypoints}")
            mavproxy.wait_for(r"MISSION_ACK: TYPE_MISSION: ACCEPTED", 30)  # PX4 ACKs, then checks
            mavproxy.wait_for(r"Mission rejected: takeoff not first waypoint item", 10)
            done = fly_the_vehicles_mission(sitl, model, log_dir, "--auto-start")
        finally:
            mavproxy.close()
        assert not sitl.bridge.vehicle.commander.armed
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert "take-off at item 1, after a QGC WPL home row" in lines[-1], done.stderr
    assert "--no-home-row" in lines[-1] and "Traceback" not in done.stderr
    assert not log_dir.exists()


@pytest.mark.slow
def test_the_companion_flies_the_vehicles_mission_and_uploads_nothing(gcs_flight):
    result, log = gcs_flight["result"], gcs_flight["log"]
    assert result.exit_code == EXIT_OK, result.outcome
    assert log.problems == []
    kinds = [e["kind"] for e in log.events]
    assert "upload" not in kinds and "uploaded" not in kinds
    assert gcs_flight["commits"] == 0  # no mission reached the vehicle during the flight
    assert gcs_flight["mission_after"] == gcs_flight["mission_before"]
    start = next(e for e in log.events if e["kind"] == "mission_from_vehicle")
    assert start["first_item"] == 0 and "home row" not in start["message"]
    assert log.metadata["mission"]["wpl_home_row"] is False
    assert len(log.metadata["mission"]["items"]) == gcs_flight["sent"]
    assert "mission_finished" in kinds
    # adapting the speed is all it did: commands sent, and the survey began after the take-off, not at item 0
    assert result.commands > 0
    survey = next(e for e in log.events if e["kind"] == "survey")
    assert "item 0 " not in survey["message"] and "item 1 " not in survey["message"]
    speeds = [f["speed_cmd"] for f in log.frames if f.get("adapting") and f.get("speed_cmd") is not None]
    assert len(speeds) >= 5 and all(NOMINAL - 1.0 - 1e-6 <= s <= NOMINAL + 1.0 + 1e-6 for s in speeds)


@pytest.mark.slow
def test_mavproxy_watches_mode_mission_progress_and_speed(gcs_flight):
    lines = gcs_flight["mavproxy"]
    text = "\n".join(lines)
    modes, tlog_speeds = tlog_view(gcs_flight["tlog"])
    assert "TAKEOFF" in modes and "MISSION" in modes and "RTL" in modes, modes
    assert modes.index("TAKEOFF") < modes.index("MISSION") < modes.index("RTL"), modes
    reached = [int(n) for n in re.findall(r"^(?:\S+> )*waypoint (\d+)", text, flags=re.M)]
    assert reached and reached == sorted(reached) and max(reached) >= gcs_flight["sent"] - 2, (
        reached
    )  # on to the end
    answers = ground_speeds(lines)  # a crew's questions, each answered
    assert gcs_flight["asked"] >= 3 and len(answers) == gcs_flight["asked"], (gcs_flight["asked"], answers)
    surveying = [speed for mode, speed in tlog_speeds if mode == "MISSION"]
    flying = [s for s in surveying if s > 0.5]
    assert flying and max(flying) <= NOMINAL + 1.0 + 0.5  # the commanded speeds, as the vehicle flew them


@pytest.mark.slow
def test_a_vehicle_without_a_mission_is_a_one_line_error(workdir, field_dir, model, tmp_path):
    log_dir = tmp_path / "log"
    with lockstep_sitl(field_dir) as sitl:
        done = fly_the_vehicles_mission(sitl, model, log_dir)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert "holds no mission" in lines[-1] and "Traceback" not in done.stderr, done.stderr
    assert not log_dir.exists()
