"""How ArduCopter answers DO_CHANGE_SPEED in AUTO (issue #25): at once, or from the next waypoint?

    OVERFOMO_ARDUPILOT_SITL=DIR .venv/bin/python benchmarks/bench_ardupilot_speed.py [--speedup 4]

DIR holds ArduCopter SITL's `arducopter` and `copter.parm` (ArduPilot's `./waf copter` build). For each
nominal speed (WPNAV_SPEED) it flies a mission of two 60 m legs out and back (item 0 home, 1 a NAV_TAKEOFF
to 10 m, 2-4 the legs' ends) and, 20 m into the first leg, sends DO_CHANGE_SPEED (ground speed) to the
nominal plus each of --changes (default -1 and +1 m/s, one flight each). It prints the ground speed
(GLOBAL_POSITION_INT) just before the command, 3 and 6 s after it, at the
leg's end, on the next leg, and how long after the command the speed first came within 0.3 m/s of the
new one. ArduCopter runs in a temporary folder and is stopped at the end; times are simulated seconds.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil

HOME = (50.6144, 6.9896, 100.0)
LEG_M = 60.0
COMMAND_AT_M = 20.0
COPTER_GUIDED = 4  # ArduCopter's custom mode


def offset(north_m: float) -> tuple[float, float]:
    return HOME[0] + north_m / 111_320.0, HOME[1]


def start_copter(sitl_dir: Path, workdir: Path, speedup: float) -> subprocess.Popen:
    lat, lon, alt = HOME
    return subprocess.Popen(
        [
            str(sitl_dir / "arducopter"),
            "-S",
            "--model",
            "quad",
            "--speedup",
            f"{speedup:g}",
            "--slave",
            "0",
            "--defaults",
            str(sitl_dir / "copter.parm"),
            "--sim-address=127.0.0.1",
            "-I",
            "0",
            "--home",
            f"{lat},{lon},{alt},0",
        ],
        cwd=workdir,
        stdout=open(workdir / "sitl.log", "w"),
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )


def connect(deadline_s: float = 60.0):
    end = time.monotonic() + deadline_s
    while time.monotonic() < end:
        try:
            link = mavutil.mavlink_connection("tcp:127.0.0.1:5760", source_system=250, dialect="common")
            if link.wait_heartbeat(timeout=10):
                return link
        except OSError:
            time.sleep(0.5)
    raise SystemExit("bench_ardupilot_speed: ArduCopter SITL did not answer on tcp 5760")


def command(link, cmd: int, *params: float, timeout_s: float = 5.0) -> int:
    p = [*params, 0, 0, 0, 0, 0, 0, 0][:7]
    link.mav.command_long_send(link.target_system, link.target_component, cmd, 0, *p)
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        ack = link.recv_match(type="COMMAND_ACK", blocking=True, timeout=0.5)
        if ack is not None and ack.command == cmd:
            return ack.result
    return -1


def stream(link, message_id: int, hz: float) -> None:
    command(link, mavutil.mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, message_id, 1e6 / hz)


def upload(link, items: list[tuple[int, int, list[float], float, float, float]]) -> None:
    link.mav.mission_count_send(link.target_system, link.target_component, len(items), 0)
    sent = set()
    while len(sent) < len(items):
        req = link.recv_match(
            type=["MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK"], blocking=True, timeout=5
        )
        if req is None:
            raise SystemExit("bench_ardupilot_speed: mission upload stalled")
        if req.get_type() == "MISSION_ACK":
            if req.type != mavutil.mavlink.MAV_MISSION_ACCEPTED:
                raise SystemExit(f"bench_ardupilot_speed: mission upload refused ({req.type})")
            break
        frame, cmd, params, lat, lon, alt = items[req.seq]
        link.mav.mission_item_int_send(
            link.target_system,
            link.target_component,
            req.seq,
            frame,
            cmd,
            0,
            1,
            *params,
            int(lat * 1e7),
            int(lon * 1e7),
            alt,
            0,
        )
        sent.add(req.seq)
    ack = link.recv_match(type="MISSION_ACK", blocking=True, timeout=5)
    if ack is not None and ack.type != 0:
        raise SystemExit(f"bench_ardupilot_speed: mission rejected ({ack.type})")
    link.mav.mission_request_list_send(link.target_system, link.target_component, 0)
    count = link.recv_match(type="MISSION_COUNT", blocking=True, timeout=5)
    if count is None or count.count != len(items):
        raise SystemExit(
            f"bench_ardupilot_speed: the vehicle holds {count and count.count} items, not {len(items)}"
        )


def fly_one(link, nominal: float, change: float) -> dict:
    rel = mavutil.mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
    lat0, lon0 = offset(0.0)
    lat1, lon1 = offset(LEG_M)
    items = [
        (mavutil.mavlink.MAV_FRAME_GLOBAL_INT, mavutil.mavlink.MAV_CMD_NAV_WAYPOINT, [0, 0, 0, 0], *HOME),
        (rel, mavutil.mavlink.MAV_CMD_NAV_TAKEOFF, [0, 0, 0, 0], lat0, lon0, 10.0),
        (rel, mavutil.mavlink.MAV_CMD_NAV_WAYPOINT, [0, 0, 0, 0], lat0, lon0, 10.0),
        (rel, mavutil.mavlink.MAV_CMD_NAV_WAYPOINT, [0, 0, 0, 0], lat1, lon1, 10.0),
        (rel, mavutil.mavlink.MAV_CMD_NAV_WAYPOINT, [0, 0, 0, 0], lat0, lon0, 10.0),
    ]
    for attempt in range(20):  # ArduCopter refuses uploads (NO_SPACE) while it is still starting
        try:
            upload(link, items)
            break
        except SystemExit:
            if attempt == 19:
                raise
            time.sleep(2.0)
    link.mav.param_set_send(
        link.target_system,
        link.target_component,
        b"WPNAV_SPEED",
        nominal * 100,
        mavutil.mavlink.MAV_PARAM_TYPE_REAL32,
    )
    link.set_mode(COPTER_GUIDED)
    end = time.monotonic() + 120
    while command(link, mavutil.mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1) != 0:  # pre-arm checks: GPS, EKF
        if time.monotonic() > end:
            raise SystemExit("bench_ardupilot_speed: ArduCopter would not arm")
        time.sleep(1.0)
    result = command(link, mavutil.mavlink.MAV_CMD_MISSION_START, 0, 0)
    if result != 0:
        texts = [m.text for m in iter(lambda: link.recv_match(type="STATUSTEXT", blocking=False), None)]
        raise SystemExit(f"bench_ardupilot_speed: MISSION_START refused ({result}); it said {texts[-5:]}")
    samples, sent_t, current = [], None, 0  # (t, north, ground speed, current item)
    end = time.monotonic() + 600
    while time.monotonic() < end:
        msg = link.recv_match(type=["GLOBAL_POSITION_INT", "MISSION_CURRENT"], blocking=True, timeout=2)
        if msg is None:
            continue
        if msg.get_type() == "MISSION_CURRENT":
            current = msg.seq
            continue
        if msg.get_type() == "GLOBAL_POSITION_INT":
            t = msg.time_boot_ms / 1000.0
            north = (msg.lat / 1e7 - HOME[0]) * 111_320.0
            speed = math.hypot(msg.vx, msg.vy) / 100.0
            samples.append((t, north, speed, current))
            if sent_t is None and current == 3 and north >= COMMAND_AT_M:
                sent_t = t
                ack = command(link, mavutil.mavlink.MAV_CMD_DO_CHANGE_SPEED, 1, nominal + change, -1)
                print(
                    f"  {nominal:g} m/s: DO_CHANGE_SPEED {nominal + change:g} m/s at {north:.1f} m, ack {ack}"
                )
            if current == 4 and north < 25.0:  # well into the next leg
                break
    new = nominal + change

    def speed_at(t: float) -> float:
        return min(samples, key=lambda s: abs(s[0] - t))[2]

    leg = [s for s in samples if s[3] == 3 and sent_t is not None and s[0] >= sent_t]
    next_leg = [s for s in samples if s[3] == 4 and 15.0 < s[1] < LEG_M - 15.0]
    within = next((s[0] - sent_t for s in leg + next_leg if abs(s[2] - new) <= 0.3), None)
    return {
        "nominal": nominal,
        "commanded": new,
        "before": speed_at(sent_t - 0.2),
        "after_3s": speed_at(sent_t + 3),
        "after_6s": speed_at(sent_t + 6),
        "leg_end": max(s[2] for s in leg[-10:]) if leg else math.nan,
        "next_leg": sum(s[2] for s in next_leg) / len(next_leg) if next_leg else math.nan,
        "within": within,
        "reached_in_leg": any(abs(s[2] - new) <= 0.3 for s in leg),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--speedup", type=float, default=4.0)
    parser.add_argument("--speeds", type=float, nargs="+", default=[3.0, 6.0])
    parser.add_argument(
        "--changes", type=float, nargs="+", default=[-1.0, 1.0], help="m/s added to the nominal"
    )
    args = parser.parse_args(argv)
    folder = os.environ.get("OVERFOMO_ARDUPILOT_SITL")
    if not folder or not (Path(folder) / "arducopter").is_file():
        raise SystemExit("bench_ardupilot_speed: set OVERFOMO_ARDUPILOT_SITL to a folder with arducopter")
    rows = []
    for nominal, change in ((n, c) for n in args.speeds for c in args.changes):
        workdir = Path(tempfile.mkdtemp(prefix="overfomo-copter-"))
        proc = start_copter(Path(folder), workdir, args.speedup)
        try:
            link = connect()
            for message in ("GLOBAL_POSITION_INT", "MISSION_CURRENT", "HEARTBEAT"):
                stream(link, getattr(mavutil.mavlink, f"MAVLINK_MSG_ID_{message}"), 10)
            rows.append(fly_one(link, nominal, change))
        finally:
            proc.terminate()
            proc.wait(20)
            shutil.rmtree(workdir, ignore_errors=True)
    print(
        "\n| nominal (WPNAV_SPEED) | commanded | before | +3 s | +6 s | leg end | next leg (mean) | within 0.3 m/s after |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        within = (
            f"{r['within']:.1f} s" + ("" if r["reached_in_leg"] else " (next leg)")
            if r["within"] is not None
            else "never"
        )
        print(
            f"| {r['nominal']:g} m/s | {r['commanded']:g} m/s | {r['before']:.2f} | {r['after_3s']:.2f} | "
            f"{r['after_6s']:.2f} | {r['leg_end']:.2f} | {r['next_leg']:.2f} | {within} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
