#!/usr/bin/env python
"""Fuzz the SITL bridge with hostile input, then fly a normal mission on it.

Starts `overfomo sitl` as a child process (MAVLink on udpin://127.0.0.1:PORT, camera on a free TCP port) and
sends its MAVLink port random bytes, truncated and bit-flipped frames and well-formed messages with hostile
values (NaN / inf / huge command and PARAM_SET values, MISSION_COUNT 65535, out-of-range sequence numbers,
junk parameter names), and its camera port garbage, bad acks and connection resets (`--only KIND`,
repeatable: just those kinds). Every `--probe-every` inputs it checks that the bridge still answers
(PARAM_REQUEST_READ -> PARAM_VALUE within 5 s). At the end
it lands and disarms whatever the fuzz left flying, clears the stored lists and flies a small mission with
pymavlink to touch-down. Prints (and with --json writes) the figures: inputs sent per kind, crashes, hangs,
the bridge's resident memory before and after (with `--rss-every N`: every N inputs, the curve), and whether
the flight succeeded.

    python scripts/fuzz_bridge.py --field FIELD_DIR --inputs 20000 --seed 1 --json fuzz.json
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import re
import socket
import struct
import subprocess
import sys
import threading
import time
from pathlib import Path

os.environ["MAVLINK20"] = "1"
from pymavlink import mavutil
from pymavlink.dialects.v20 import common as mavlink

HOSTILE_FLOATS = (math.nan, math.inf, -math.inf, 3.4e38, -3.4e38, 1e-45, 0.0, -1.0, 65535.0, 2.0**31)
COMMANDS = (
    mavlink.MAV_CMD_COMPONENT_ARM_DISARM,
    mavlink.MAV_CMD_NAV_TAKEOFF,
    mavlink.MAV_CMD_DO_SET_MODE,
    mavlink.MAV_CMD_MISSION_START,
    mavlink.MAV_CMD_DO_CHANGE_SPEED,
    mavlink.MAV_CMD_DO_REPOSITION,
    mavlink.MAV_CMD_DO_SET_HOME,
    mavlink.MAV_CMD_DO_SET_MISSION_CURRENT,
    mavlink.MAV_CMD_NAV_LAND,
    mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH,
    mavlink.MAV_CMD_SET_MESSAGE_INTERVAL,
    mavlink.MAV_CMD_REQUEST_MESSAGE,
    mavlink.MAV_CMD_GET_MESSAGE_INTERVAL,
    mavlink.MAV_CMD_DO_PAUSE_CONTINUE,
    mavlink.MAV_CMD_DO_FLIGHTTERMINATION,
    0,
    65535,
)
# Float parameters: a non-finite value must be refused. (An integer one's float is its bit pattern, PX4's
# bytewise encoding: NaN's bytes are a valid integer, which a fuzz has no business setting.)
KNOWN_PARAMS = (b"MPC_XY_CRUISE", b"MPC_XY_VEL_MAX", b"BAT1_CAPACITY", b"NAV_ACC_RAD", b"MPC_LAND_SPEED")


def rss_kb(pid: int) -> int:
    text = Path(f"/proc/{pid}/status").read_text()
    return int(re.search(r"VmRSS:\s+(\d+)", text).group(1))


def hostile(rng: random.Random) -> float:
    return rng.choice(HOSTILE_FLOATS) if rng.random() < 0.7 else rng.uniform(-1e9, 1e9)


def hostile_message(rng: random.Random):
    """A well-formed message with values no sane client sends."""
    kind = rng.randrange(9)
    if kind == 0:
        return mavlink.MAVLink_command_long_message(
            1, 1, rng.choice(COMMANDS), rng.randrange(256), *(hostile(rng) for _ in range(7))
        )
    if kind == 1:
        frame = rng.choice((0, 3, 5, 6, 11, 255))
        return mavlink.MAVLink_command_int_message(
            1,
            1,
            frame,
            rng.choice(COMMANDS),
            0,
            0,
            *(hostile(rng) for _ in range(4)),
            rng.randrange(-(2**31), 2**31),
            rng.randrange(-(2**31), 2**31),
            hostile(rng),
        )
    if kind == 2:
        return mavlink.MAVLink_mission_count_message(
            1, 1, rng.choice((65535, 10_001, 1, 3, rng.randrange(65536))), rng.choice((0, 1, 2, 255, 7))
        )
    if kind == 3:
        return mavlink.MAVLink_mission_item_int_message(
            1,
            1,
            rng.choice((0, 1, 65535, rng.randrange(65536))),
            rng.randrange(256),
            rng.randrange(65536),
            rng.randrange(256),
            rng.randrange(256),
            *(hostile(rng) for _ in range(4)),
            rng.randrange(-(2**31), 2**31),
            rng.randrange(-(2**31), 2**31),
            hostile(rng),
            rng.choice((0, 1, 2, 255)),
        )
    if kind == 4:
        return mavlink.MAVLink_mission_request_int_message(
            1, 1, rng.randrange(65536), rng.choice((0, 1, 2, 255))
        )
    if kind == 5:
        name = bytes(rng.randrange(256) for _ in range(rng.randrange(17)))
        if rng.random() < 0.3:
            return mavlink.MAVLink_param_set_message(
                1,
                1,
                rng.choice(KNOWN_PARAMS),
                rng.choice((math.nan, math.inf, -math.inf)),
                rng.randrange(256),
            )  # refused: values must be finite
        return mavlink.MAVLink_param_set_message(1, 1, name, hostile(rng), rng.randrange(256))
    if kind == 6:
        return mavlink.MAVLink_param_request_read_message(
            1, 1, b"\xff" * rng.randrange(17), rng.choice((-1, 32767, -32768, rng.randrange(-32768, 32768)))
        )
    if kind == 7:
        return mavlink.MAVLink_set_mode_message(1, rng.randrange(256), rng.randrange(2**32))
    return mavlink.MAVLink_mission_set_current_message(1, 1, rng.randrange(65536))


# --only's names -> the draws of Fuzzer.one they stand for (hostile messages are drawn twice as often)
INPUT_KINDS = {"random": (0,), "truncated": (1,), "bit-flipped": (2,), "hostile": (3, 4), "camera": (5,)}


class Fuzzer:
    def __init__(self, port: int, camera: tuple[str, int], rng: random.Random, only: tuple[str, ...] = ()):
        self.port, self.camera, self.rng = port, camera, rng
        self.draws = tuple(d for name in only for d in INPUT_KINDS[name])  # empty: every kind
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.mav = mavlink.MAVLink(None, srcSystem=rng.randrange(2, 250), srcComponent=190)
        self.counts: dict[str, int] = {}

    def _send(self, kind: str, data: bytes) -> None:
        self.counts[kind] = self.counts.get(kind, 0) + 1
        try:
            self.sock.sendto(data, ("127.0.0.1", self.port))
        except OSError:
            pass  # e.g. ECONNREFUSED from an earlier ICMP: not the bridge's problem

    def one(self) -> None:
        rng = self.rng
        kind = rng.choice(self.draws) if self.draws else rng.randrange(6)
        if kind == 0:
            self._send("random bytes", bytes(rng.randrange(256) for _ in range(rng.randrange(1, 300))))
        elif kind in (1, 2):
            frame = bytearray(hostile_message(rng).pack(self.mav))
            if kind == 1:
                self._send("truncated frame", bytes(frame[: rng.randrange(1, len(frame))]))
            else:
                for _ in range(rng.randrange(1, 4)):
                    frame[rng.randrange(len(frame))] ^= 1 << rng.randrange(8)
                self._send("bit-flipped frame", bytes(frame))
        elif kind in (3, 4):
            self._send("hostile message", hostile_message(rng).pack(self.mav))
        else:
            self.camera_input()

    def camera_input(self) -> None:
        rng = self.rng
        choice = rng.randrange(3)
        name = ("camera garbage", "camera bad ack", "camera reset")[choice]
        self.counts[name] = self.counts.get(name, 0) + 1
        try:
            with socket.create_connection(self.camera, timeout=2) as sock:
                if choice == 0:
                    sock.sendall(bytes(rng.randrange(256) for _ in range(rng.randrange(1, 2000))))
                elif choice == 1:
                    sock.sendall(
                        b"OFA1" + struct.pack("<I", rng.randrange(2**32)) + b"OFA1"[: rng.randrange(5)]
                    )
                else:
                    sock.setsockopt(
                        socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0)
                    )  # RST on close
        except OSError:
            pass


PROBE_TIMEOUT_S = 5.0  # no answer within this (PX4's mission protocol timeout) counts as a hang


def probe(gcs, timeout: float = PROBE_TIMEOUT_S) -> float | None:
    """The bridge still answers: a PARAM_REQUEST_READ gets its PARAM_VALUE. Returns the latency, s."""
    started = time.monotonic()
    while time.monotonic() < started + timeout:
        gcs.mav.param_request_read_send(1, 1, b"NAV_ACC_RAD", -1)
        msg = gcs.recv_match(type="PARAM_VALUE", blocking=True, timeout=0.3)
        if msg is not None and msg.param_id.rstrip("\x00") == "NAV_ACC_RAD":
            return time.monotonic() - started
    return None


def command(gcs, cmd: int, *params: float, timeout: float = 3.0) -> int | None:
    values = list(params) + [0.0] * (7 - len(params))
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        gcs.mav.command_long_send(1, 1, cmd, 0, *values)
        ack = gcs.recv_match(type="COMMAND_ACK", blocking=True, timeout=0.5)
        if ack is not None and ack.command == cmd:
            return ack.result
    return None


def warm_up(gcs) -> None:
    """Take off, hover (the camera renders and streams frames), land: the memory a flight needs is then in
    use before the 'before' figure is taken."""
    for _ in range(20):
        if command(gcs, mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1) == mavlink.MAV_RESULT_ACCEPTED:
            break
        time.sleep(0.2)
    command(gcs, mavlink.MAV_CMD_NAV_TAKEOFF, *([math.nan] * 7))
    time.sleep(3.0)
    command(gcs, mavlink.MAV_CMD_NAV_LAND)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        hb = gcs.recv_match(type="HEARTBEAT", blocking=True, timeout=1.0)
        if (
            hb is not None
            and hb.get_srcSystem() == 1
            and not hb.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED
        ):
            return


def normal_flight(gcs, home: tuple[float, float], timeout_s: float = 90.0) -> tuple[bool, str]:
    """Land and disarm what the fuzz left, clear the lists, restore the parameters a flight needs, then
    upload a small mission and fly it to touch-down."""
    for stream in (mavlink.MAVLINK_MSG_ID_HEARTBEAT, mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT):
        command(gcs, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, stream, 0)  # the fuzz may have turned them off
    command(gcs, mavlink.MAV_CMD_NAV_LAND)
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:  # down and disarmed (auto-disarm on land, or force on the ground)
        hb = gcs.recv_match(type="HEARTBEAT", blocking=True, timeout=1.0)
        if (
            hb is not None
            and hb.get_srcSystem() == 1
            and not hb.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED
        ):
            break
        pos = gcs.recv_match(type="GLOBAL_POSITION_INT", blocking=True, timeout=0.5)
        if pos is not None and pos.relative_alt < 100:
            command(gcs, mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0, 21196)
    else:
        return False, "the vehicle did not land and disarm"
    gcs.mav.mission_clear_all_send(1, 1, mavlink.MAV_MISSION_TYPE_ALL)
    command(gcs, mavlink.MAV_CMD_DO_SET_HOME, 1)
    lat, lon = home
    points = [(lat, lon), (lat + 6e-5, lon), (lat + 6e-5, lon + 4e-5)]
    items = [
        (mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, mavlink.MAV_CMD_NAV_WAYPOINT, la, lo, 10.0)
        for la, lo in points
    ]
    items.append((mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, mavlink.MAV_CMD_NAV_LAND, *points[-1], 0.0))
    gcs.mav.mission_count_send(1, 1, len(items), 0)
    accepted = False
    upload_deadline = time.monotonic() + 20
    while time.monotonic() < upload_deadline and not accepted:
        msg = gcs.recv_match(
            type=["MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK"], blocking=True, timeout=1.0
        )
        if msg is None:
            gcs.mav.mission_count_send(1, 1, len(items), 0)
        elif msg.get_type() == "MISSION_ACK":
            if (
                msg.type == mavlink.MAV_MISSION_ERROR
            ):  # busy with an upload the fuzz began: it times out in 5 s
                time.sleep(1.0)
                gcs.mav.mission_count_send(1, 1, len(items), 0)
                continue
            if msg.type != mavlink.MAV_MISSION_ACCEPTED:
                return False, f"upload refused ({msg.type})"
            accepted = True
        elif msg.seq < len(items):
            frame, cmd, la, lo, alt = items[msg.seq]
            gcs.mav.mission_item_int_send(
                1, 1, msg.seq, frame, cmd, 0, 1, 0, 0, 0, math.nan, int(la * 1e7), int(lo * 1e7), alt, 0
            )
    if not accepted:
        return False, "the upload did not finish"
    for _ in range(20):  # the GPS may still be 'lost' if the fuzz asked for nothing odd; arm when it can
        if command(gcs, mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1) == mavlink.MAV_RESULT_ACCEPTED:
            break
        time.sleep(0.2)
    else:
        return False, "arming refused"
    if command(gcs, mavlink.MAV_CMD_MISSION_START, 0, 0) != mavlink.MAV_RESULT_ACCEPTED:
        return False, "mission start refused"
    took_off, last = False, "nothing heard"
    while time.monotonic() < deadline:
        msg = gcs.recv_match(
            type=["GLOBAL_POSITION_INT", "HEARTBEAT", "STATUSTEXT"], blocking=True, timeout=1.0
        )
        if msg is None or msg.get_srcSystem() != 1:
            continue
        if msg.get_type() == "STATUSTEXT":
            last = msg.text
        if msg.get_type() == "GLOBAL_POSITION_INT" and msg.relative_alt > 5000:
            took_off = True
        if (
            msg.get_type() == "HEARTBEAT"
            and took_off
            and not msg.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED
        ):
            return True, "flew the mission and landed"
    return False, f"the flight did not finish in time (took off: {took_off}; last text: {last})"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--field", required=True, help="field folder for the bridge")
    parser.add_argument("--inputs", type=int, default=20000, help="hostile inputs to send (default 20000)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--probe-every", type=int, default=500, help="inputs between liveness probes")
    parser.add_argument("--speedup", default="10", help="the bridge's --speedup for the final flight")
    parser.add_argument("--json", help="write the figures here")
    parser.add_argument("--log", help="write the bridge's log (stderr) here")
    parser.add_argument(
        "--only",
        action="append",
        choices=sorted(INPUT_KINDS),
        default=[],
        help="send only this kind of input (repeatable; default: all kinds)",
    )
    parser.add_argument(
        "--rss-every",
        type=int,
        default=0,
        metavar="N",
        help="record the bridge's resident memory every N inputs (printed to stderr, and in --json)",
    )
    args = parser.parse_args(argv)
    if args.inputs < 1 or args.probe_every < 1 or args.rss_every < 0:
        parser.error("--inputs and --probe-every must be at least 1, --rss-every at least 0")
    rng = random.Random(args.seed)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    bridge = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "overfomo",
            "sitl",
            "--field",
            args.field,
            "--mavlink",
            f"udpin://127.0.0.1:{port}",
            "--camera",
            "tcp://127.0.0.1:0",
            "--speedup",
            args.speedup,
        ],
        stderr=subprocess.PIPE,
        text=True,
    )
    figures: dict = {"inputs": 0, "crashes": 0, "hangs": 0, "probes": 0, "slowest_probe_s": 0.0}
    try:
        ready = bridge.stderr.readline()
        match = re.search(r"camera on tcp://([\d.]+):(\d+)", ready)
        if match is None:
            raise SystemExit(f"the bridge did not start: {ready.strip()}")
        camera = (match.group(1), int(match.group(2)))
        log_lines: list[str] = []  # drain the bridge's stderr, or a full pipe would stall it
        drain = threading.Thread(target=lambda: log_lines.extend(bridge.stderr), daemon=True)
        drain.start()
        gcs = mavutil.mavlink_connection(
            f"udpout:127.0.0.1:{port}", source_system=255, source_component=190, dialect="common"
        )
        if probe(gcs, 10.0) is None:
            raise SystemExit("the bridge did not answer before the fuzz")
        warm_up(gcs)
        time.sleep(1.0)
        figures["rss_before_kb"] = rss_kb(bridge.pid)
        fuzzer = Fuzzer(port, camera, rng, tuple(args.only))
        if args.rss_every:
            figures["rss_curve"] = [[0, figures["rss_before_kb"]]]  # [inputs, RSS kB]
            print("inputs rss_kb", file=sys.stderr)
            print(f"0 {figures['rss_before_kb']}", file=sys.stderr)
        started = time.monotonic()
        for n in range(1, args.inputs + 1):
            fuzzer.one()
            if args.rss_every and n % args.rss_every == 0 and bridge.poll() is None:
                figures["rss_curve"].append([n, rss_kb(bridge.pid)])
                print(f"{n} {figures['rss_curve'][-1][1]}", file=sys.stderr, flush=True)
            if n % 50 == 0:
                gcs.recv_match(blocking=False)  # keep our socket's buffer from filling
                while gcs.recv_match(blocking=False) is not None:
                    pass
            if n % args.probe_every == 0 or n == args.inputs:
                if bridge.poll() is not None:
                    figures["crashes"] += 1
                    break
                latency = probe(gcs)
                figures["probes"] += 1
                if latency is None:
                    figures["hangs"] += 1
                else:
                    figures["slowest_probe_s"] = round(max(figures["slowest_probe_s"], latency), 2)
        figures["inputs"] = sum(fuzzer.counts.values())
        figures["by_kind"] = dict(sorted(fuzzer.counts.items()))
        figures["fuzz_s"] = round(time.monotonic() - started, 1)
        if bridge.poll() is None:
            time.sleep(1.0)
            figures["rss_after_kb"] = rss_kb(bridge.pid)
            ok, note = normal_flight(gcs, home_of(args.field))
            figures["flight_ok"], figures["flight"] = ok, note
            time.sleep(2.0)
            figures["rss_end_kb"] = rss_kb(bridge.pid)  # after the flight: transient buffers are gone
        else:
            figures["crashes"] = max(1, figures["crashes"])
            figures["flight_ok"], figures["flight"] = False, "the bridge had exited"
    finally:
        if bridge.poll() is None:
            bridge.terminate()
            try:
                bridge.wait(10)
            except subprocess.TimeoutExpired:
                bridge.kill()
        figures["bridge_exit"] = bridge.returncode
    if "log_lines" in locals():
        figures["bridge_log_lines"] = len(log_lines)
        figures["bridge_tracebacks"] = sum(line.startswith("Traceback") for line in log_lines)
        if args.log:
            Path(args.log).write_text("".join(log_lines))
    text = json.dumps(figures, indent=1)
    print(text)
    if args.json:
        Path(args.json).write_text(text + "\n")
    ok = figures["crashes"] == 0 and figures["hangs"] == 0 and figures.get("flight_ok")
    return 0 if ok else 1


def home_of(field: str) -> tuple[float, float]:
    """The bridge's default home: the first vertex of the field's outline."""
    outline = json.loads((Path(field) / "field.geojson").read_text())
    lon, lat = outline["features"][0]["geometry"]["coordinates"][0][0][:2]
    return float(lat), float(lon)


if __name__ == "__main__":
    sys.exit(main())
