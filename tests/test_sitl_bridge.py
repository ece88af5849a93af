"""The bridge on real sockets with a pymavlink ground station: flights, the camera stream, a lossy link,
lockstep, signing, garbage on the wire, and the command line."""

from __future__ import annotations

import math
import os
import random
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from sitl_fixtures import ORIGIN, CameraClient, Gcs, LossyUdpRelay, free_port, waypoint, write_field

from sitl_bridge.bridge import Bridge, BridgeConfig
from sitl_bridge.clock import ClockMode

os.environ["MAVLINK20"] = "1"
from pymavlink.dialects.v20 import common as mavlink

HEADER_KEYS = {
    "seq",
    "t",
    "lat",
    "lon",
    "alt",
    "yaw",
    "speed",
    "roll",
    "pitch",
    "width",
    "height",
    "encoding",
}


@pytest.fixture(scope="module")
def field_dir(tmp_path_factory) -> Path:
    return write_field(tmp_path_factory.mktemp("sitl") / "field", size_m=(14.0, 18.0))


def start_bridge(field_dir: Path, port: int, **overrides) -> Bridge:
    config = BridgeConfig(
        field_dir=field_dir,
        home=ORIGIN,
        mavlink_url=f"udpout://127.0.0.1:{port}",
        camera_url="tcp://127.0.0.1:0",
        clock=overrides.pop("clock", ClockMode.SPEEDUP),
        speedup=overrides.pop("speedup", 20.0),
        **overrides,
    )
    return Bridge(config).start()


def small_mission(bridge: Bridge, *, land: bool = True) -> list[dict]:
    frame = bridge.vehicle.frame
    points = [(0.0, 0.0), (-6.0, 0.0), (-6.0, 2.67), (0.0, 2.67)]
    items = [waypoint(frame.ned_to_wgs84(n, e), i) for i, (n, e) in enumerate(points)]
    items.insert(
        1,
        {
            "seq": 1,
            "frame": mavlink.MAV_FRAME_MISSION,
            "command": mavlink.MAV_CMD_DO_CHANGE_SPEED,
            "param1": mavlink.SPEED_TYPE_GROUNDSPEED,
            "param2": 3.0,
            "param3": -1,
            "x": 0,
            "y": 0,
            "z": 0,
        },
    )
    if land:
        items.append(
            {
                "seq": 0,
                "frame": mavlink.MAV_FRAME_MISSION,
                "command": mavlink.MAV_CMD_NAV_LAND,
                "x": 0,
                "y": 0,
                "z": 0,
            }
        )
    for seq, item in enumerate(items):
        item["seq"] = seq
    return items


def wait_for(condition, timeout: float, what: str) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.02)


@pytest.mark.slow
def test_gcs_flies_a_mission_frames_stream_while_airborne_and_it_exits_on_landing(field_dir):
    port = free_port()
    bridge = start_bridge(field_dir, port, exit_on_landed=True)
    gcs = Gcs(port)
    camera = CameraClient(bridge.camera_url, keep_images=False)
    try:
        heartbeat = gcs.wait_heartbeat()
        assert (heartbeat.autopilot, heartbeat.type) == (
            mavlink.MAV_AUTOPILOT_PX4,
            mavlink.MAV_TYPE_QUADROTOR,
        )
        assert heartbeat.get_srcSystem() == 1 and heartbeat.get_srcComponent() == 1
        gcs.mav.command_long_send(1, 1, mavlink.MAV_CMD_REQUEST_MESSAGE, 0, 148, 0, 0, 0, 0, 0, 0)
        version = gcs.wait("AUTOPILOT_VERSION", 3)
        assert version.capabilities & mavlink.MAV_PROTOCOL_CAPABILITY_MISSION_INT
        assert gcs.upload(small_mission(bridge)) == 0
        wait_for(lambda: bridge.vehicle.has_fix, 5, "a GPS fix")
        assert gcs.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1).result == 0
        assert gcs.command(mavlink.MAV_CMD_MISSION_START, 0, 0).result == 0
        reached, captured = set(), []
        deadline = time.monotonic() + 20
        while not bridge.finished and time.monotonic() < deadline:
            msg = gcs.wait(["MISSION_ITEM_REACHED", "CAMERA_IMAGE_CAPTURED"], 0.2)
            if msg is not None and msg.get_type() == "MISSION_ITEM_REACHED":
                reached.add(msg.seq)
            elif msg is not None:
                captured.append(msg.image_index)
        assert bridge.finished and bridge.exit_code == 0
        assert reached == set(range(6))
        takeoff, landing = bridge.vehicle.commander.flights[-1]
        time.sleep(0.2)
    finally:
        camera.close()
        gcs.close()
        bridge.stop()
    headers = camera.headers
    assert len(headers) >= 5 and HEADER_KEYS <= set(headers[0])
    assert [h["seq"] for h in headers] == list(range(len(headers)))
    assert all(h["alt"] >= 0.5 for h in headers)  # frames only while airborne
    assert all(takeoff <= h["t"] <= landing for h in headers)
    assert all(abs(h["t"] - round(h["t"])) < 1e-6 for h in headers)  # one per whole simulated second
    assert max(h["speed"] for h in headers) <= 3.0 + 1e-6  # the mission's DO_CHANGE_SPEED
    assert all(h["blur_px"] == pytest.approx(max(1.0, 2 * h["speed"] - 3), abs=1e-3) for h in headers)
    assert bridge.frames_taken == len(headers)
    assert captured == [h["seq"] for h in headers][: len(captured)] and len(captured) >= len(headers) - 1


def test_500_item_mission_survives_a_link_dropping_20_percent_each_way(field_dir):
    gcs_port = free_port()
    relay = LossyUdpRelay(gcs_port, loss=0.2)
    bridge = start_bridge(field_dir, relay.port, speedup=1.0, clock=ClockMode.REALTIME, mission_retry_s=0.006)
    gcs = Gcs(gcs_port)
    try:
        gcs.wait_heartbeat()
        frame = bridge.vehicle.frame
        rng = random.Random(5)
        items = []
        for seq in range(500):
            lat, lon = frame.ned_to_wgs84(rng.uniform(-8, 8), rng.uniform(-6, 6))
            items.append(
                waypoint(
                    (lat, lon),
                    seq,
                    alt=round(rng.uniform(5, 15), 2),
                    param1=float(seq % 3),
                    param2=rng.choice([0.0, 1.5, 2.0]),
                )
            )
        result = None
        for _ in range(3):  # an upload the vehicle had to cancel is retried, as a GCS does
            result = gcs.upload(items, timeout=60)
            if result == 0:
                break
        assert result == 0
        downloaded = gcs.download(timeout=60, retry_s=0.006)
    finally:
        gcs.close()
        bridge.stop()
        relay.close()
    assert relay.dropped > 200  # the link really was lossy
    assert len(downloaded) == 500
    for sent, got in zip(items, downloaded, strict=True):
        assert (got.seq, got.frame, got.command) == (sent["seq"], sent["frame"], sent["command"])
        assert (got.x, got.y) == (sent["x"], sent["y"])
        assert got.z == pytest.approx(sent["z"], abs=1e-4)
        assert (got.param1, got.param2) == (sent["param1"], sent["param2"])
        assert math.isnan(got.param4)


def test_garbage_truncated_and_mutated_frames_and_bad_mission_items_leave_it_answering(field_dir):
    port = free_port()
    bridge = start_bridge(field_dir, port, speedup=5.0)
    gcs = Gcs(port)
    try:
        gcs.wait_heartbeat()
        sock, address = gcs.conn.port, next(iter(gcs.conn.clients))
        rng = random.Random(11)
        sender = mavlink.MAVLink(None, srcSystem=255, srcComponent=190)
        valid = [
            mavlink.MAVLink_command_long_message(1, 1, 400, 0, 1, 0, 0, 0, 0, 0, 0).pack(sender),
            mavlink.MAVLink_mission_count_message(1, 1, 3, 0).pack(sender),
            mavlink.MAVLink_param_set_message(1, 1, b"MPC_XY_VEL_MAX", 7.5, 9).pack(sender),
            mavlink.MAVLink_command_long_message(1, 1, 176, 0, 1, 4, 4, 0, 0, 0, 0).pack(sender),
        ]
        for _ in range(300):
            choice = rng.random()
            if choice < 0.3:
                data = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 300)))
            elif choice < 0.5:
                packet = rng.choice(valid)
                data = packet[: rng.randrange(1, len(packet))]
            elif choice < 0.8:
                packet = bytearray(rng.choice(valid))
                for _ in range(rng.randrange(1, 4)):
                    packet[rng.randrange(len(packet))] ^= 1 << rng.randrange(8)
                data = bytes(packet)
            else:
                data = b"\xfd" * rng.randrange(1, 40) + rng.choice(valid)[:10]
            sock.sendto(data, address)
        # Out-of-sequence, duplicate and absurd mission items, commands with NaN / inf / huge values.
        gcs.mav.mission_count_send(1, 1, 4, 0)
        for seq in (2, 0, 0, 3, 9999):
            gcs.mav.mission_item_int_send(
                1,
                1,
                seq,
                mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                mavlink.MAV_CMD_NAV_WAYPOINT,
                0,
                1,
                math.nan,
                math.inf,
                -math.inf,
                1e38,
                2**31 - 1,
                -(2**31),
                math.nan,
                0,
            )
        gcs.mav.mission_item_int_send(1, 1, 0, 99, 65535, 1, 1, 0, 0, 0, 0, 0, 0, 0, 200)
        for command, params in (
            (mavlink.MAV_CMD_DO_SET_MODE, (math.nan,) * 7),
            (mavlink.MAV_CMD_DO_CHANGE_SPEED, (1, math.inf, -1, 0, 0, 0, 0)),
            (mavlink.MAV_CMD_NAV_TAKEOFF, (0, 0, 0, 0, math.nan, math.nan, 1e30)),
            (mavlink.MAV_CMD_REQUEST_MESSAGE, (1e12, 0, 0, 0, 0, 0, 0)),
            (mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, (33, -5, 0, 0, 0, 0, 0)),
            (65000, (0,) * 7),
        ):  # the last: no such command
            gcs.mav.command_long_send(1, 1, command, 0, *params)
        gcs.mav.mission_request_int_send(1, 1, 40000, 0)
        gcs.mav.param_request_read_send(1, 1, b"NO_SUCH_PARAM", -1)
        gcs.mav.param_request_read_send(1, 1, b"", 30000)
        time.sleep(0.3)
        # Still alive and answering: a heartbeat, a parameter read and a command.
        assert gcs.wait_heartbeat(5) is not None
        gcs.mav.param_request_read_send(1, 1, b"NAV_ACC_RAD", -1)
        value = gcs.wait("PARAM_VALUE", 3, lambda m: m.param_id == "NAV_ACC_RAD")
        assert value is not None and value.param_value == pytest.approx(2.0)
        assert gcs.command(mavlink.MAV_CMD_REQUEST_MESSAGE, 242).result == 0
        assert gcs.upload(small_mission(bridge)) == 0
        assert len(bridge.protocol.missions.mission) == 6
        assert bridge.protocol.links[0].rejected_count > 0
        # In the air: targets no vehicle can reach are refused and the state stays finite.
        wait_for(lambda: bridge.vehicle.has_fix, 5, "a GPS fix")
        assert gcs.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1).result == 0
        takeoff = (mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, math.nan, math.nan, math.nan)
        assert gcs.command(*takeoff, 1e30).result == mavlink.MAV_RESULT_DENIED
        assert gcs.command(*takeoff, math.nan).result == mavlink.MAV_RESULT_ACCEPTED
        wait_for(lambda: bridge.vehicle.state.alt > 1.0, 10, "the take-off")
        for params in (
            (-1, 0, 0, 0, 1e30, -1e30, 1e30),
            (-1, 0, 0, 0, 91.0, 0.0, 110.0),
            (-1, 0, 0, 0, ORIGIN[0], ORIGIN[1], math.inf),
        ):
            assert gcs.command(mavlink.MAV_CMD_DO_REPOSITION, *params).result == mavlink.MAV_RESULT_DENIED
        gcs.mav.command_int_send(
            1, 1, 6, mavlink.MAV_CMD_DO_REPOSITION, 0, 0, -1, 0, 0, 0, 2**31 - 1, 2**31 - 1, 1e30
        )
        gcs.command(mavlink.MAV_CMD_DO_CHANGE_SPEED, 1, math.nan, -1)
        gcs.command(mavlink.MAV_CMD_DO_SET_HOME, 0, 0, 0, 0, math.inf, math.nan, 1e30)
        time.sleep(0.3)
        state = bridge.vehicle.state
        assert all(math.isfinite(v) for v in (state.north, state.east, state.alt, state.vel_north, state.yaw))
        # A camera client that sends something other than acks is disconnected; the stream goes on.
        host, camera_port = bridge.camera_url[len("tcp://") :].rsplit(":", 1)
        with socket.create_connection((host, int(camera_port)), timeout=5) as rogue:
            rogue.sendall(b"GET / HTTP/1.1\r\n\r\n")
            rogue.settimeout(5)
            try:
                while rogue.recv(1 << 20):
                    pass  # frames it was sent before the bridge read its garbage
            except ConnectionResetError:
                pass
        good = CameraClient(bridge.camera_url)
        wait_for(lambda: len(good.headers) >= 1, 5, "a frame for a well-behaved client")
        good.close()
        assert gcs.wait_heartbeat(3) is not None
        assert bridge.running
    finally:
        gcs.close()
        bridge.stop()


def test_parameters_list_read_and_set_on_a_second_gcs_link(field_dir):
    port, gcs_port = free_port(), free_port()
    bridge = start_bridge(field_dir, port, speedup=5.0, gcs_url=f"udpout://127.0.0.1:{gcs_port}")
    companion, gcs = Gcs(port, source_system=245), Gcs(gcs_port)
    try:
        companion.wait_heartbeat()
        gcs.wait_heartbeat()  # both links carry the telemetry
        assert len(bridge.mavlink_addresses) == 2
        gcs.mav.param_request_list_send(1, 1)
        names = set()
        while True:
            msg = gcs.wait("PARAM_VALUE", 1.0)
            if msg is None:
                break
            names.add(msg.param_id)
            if len(names) == msg.param_count:
                break
        assert {"MPC_XY_CRUISE", "MPC_XY_VEL_MAX", "MPC_ACC_HOR", "MIS_TAKEOFF_ALT", "NAV_ACC_RAD"} <= names
        gcs.mav.param_set_send(1, 1, b"MPC_XY_VEL_MAX", 7.0, mavlink.MAV_PARAM_TYPE_REAL32)
        echo = gcs.wait("PARAM_VALUE", 3, lambda m: m.param_id == "MPC_XY_VEL_MAX")
        assert echo.param_value == pytest.approx(7.0) and bridge.params["MPC_XY_VEL_MAX"] == 7.0
        assert gcs.command(mavlink.MAV_CMD_DO_CHANGE_SPEED, 1, 9.0, -1).result == 0
        assert bridge.vehicle.navigator.cruise_speed == 7.0  # clamped to the new limit
        assert (
            companion.wait("PARAM_VALUE", 1.0, lambda m: m.param_id == "MPC_XY_VEL_MAX") is not None
        )  # echo
        assert companion.wait("COMMAND_ACK", 0.3) is None  # the reply went only where the request came from
        # Message intervals, set-current and clear.
        gpi = mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT
        assert gcs.command(mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, gpi, 50_000).result == 0
        gcs.mav.command_long_send(1, 1, mavlink.MAV_CMD_GET_MESSAGE_INTERVAL, 0, gpi, 0, 0, 0, 0, 0, 0)
        assert gcs.wait("MESSAGE_INTERVAL", 2, lambda m: m.message_id == gpi).interval_us == 50_000
        for hostile in (
            3.4e38,
            math.inf,
            2**31,
        ):  # beyond MESSAGE_INTERVAL's int32: refused, the old one kept
            assert gcs.command(mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, gpi, hostile).result == (
                mavlink.MAV_RESULT_DENIED
            )
        gcs.mav.command_long_send(1, 1, mavlink.MAV_CMD_GET_MESSAGE_INTERVAL, 0, gpi, 0, 0, 0, 0, 0, 0)
        assert gcs.wait("MESSAGE_INTERVAL", 2, lambda m: m.message_id == gpi).interval_us == 50_000
        assert (
            gcs.command(mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, 9999, 50_000).result
            == mavlink.MAV_RESULT_UNSUPPORTED
        )
        assert gcs.upload(small_mission(bridge)) == 0
        gcs.mav.mission_set_current_send(1, 1, 3)
        assert gcs.wait("MISSION_CURRENT", 2, lambda m: m.seq == 3 and m.total == 6) is not None
        gcs.mav.mission_clear_all_send(1, 1, 0)
        assert gcs.wait("MISSION_ACK", 2).type == 0
        assert gcs.wait("MISSION_CURRENT", 2, lambda m: m.total == 0) is not None
    finally:
        companion.close()
        gcs.close()
        bridge.stop()


def test_with_a_signing_key_unsigned_and_wrongly_signed_messages_change_nothing(field_dir, tmp_path):
    key_file = tmp_path / "key"
    key_file.write_text("correct horse battery staple\n")
    port = free_port()
    bridge = start_bridge(field_dir, port, speedup=5.0, signing_key_file=key_file)
    import hashlib

    unsigned, wrong, right = Gcs(port), None, None
    try:
        heartbeat = unsigned.wait_heartbeat()
        assert heartbeat.get_header().incompat_flags & mavlink.MAVLINK_IFLAG_SIGNED  # we sign
        wait_for(lambda: bridge.vehicle.has_fix, 5, "a GPS fix")
        for _ in range(3):
            unsigned.mav.command_long_send(1, 1, mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0)
        assert unsigned.wait("COMMAND_ACK", 0.6) is None
        unsigned.close()
        wrong = Gcs(port, signing_key=hashlib.sha256(b"wrong").digest())
        assert wrong.wait("HEARTBEAT", 1.2) is None  # it cannot verify ours either
        assert wrong.conn.clients  # but it heard the bridge, so it can answer
        for _ in range(3):
            wrong.mav.command_long_send(1, 1, mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0)
        assert wrong.wait("COMMAND_ACK", 0.6) is None
        assert not bridge.vehicle.commander.armed
        wrong.close()
        right = Gcs(port, signing_key=hashlib.sha256(b"correct horse battery staple").digest())
        right.wait_heartbeat()
        assert right.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1).result == 0
        assert bridge.vehicle.commander.armed
    finally:
        for gcs in (wrong, right):
            if gcs is not None:
                gcs.close()
        bridge.stop()


def fly_and_time(
    field_dir: Path, clock: ClockMode, *, camera_ack_delay: float = 0.0, blur: bool = True
) -> tuple[float, list[dict]]:
    """Fly the small mission; returns (simulated lift-off to touch-down, frame headers received)."""
    port = free_port()
    bridge = start_bridge(
        field_dir,
        port,
        clock=clock,
        speedup=25.0 if clock == ClockMode.SPEEDUP else None,
        exit_on_landed=True,
        blur=blur,
    )
    gcs = Gcs(port)
    camera = CameraClient(bridge.camera_url, ack_delay_s=camera_ack_delay)
    try:
        gcs.wait_heartbeat()
        assert gcs.upload(small_mission(bridge)) == 0
        wait_for(lambda: bridge.vehicle.has_fix, 5, "a GPS fix")
        assert gcs.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1).result == 0
        assert gcs.command(mavlink.MAV_CMD_DO_SET_MODE, 1, 4, 4).result == 0  # as MAVSDK starts a mission
        wait_for(lambda: bridge.finished, 30, "the landing")
        takeoff, landing = bridge.vehicle.commander.flights[-1]
    finally:
        camera.close()
        gcs.close()
        bridge.stop()
    return landing - takeoff, camera.headers


@pytest.mark.slow
def test_simulated_flight_time_does_not_depend_on_the_clock_mode(field_dir):
    fast, fast_frames = fly_and_time(field_dir, ClockMode.SPEEDUP)
    locked, locked_frames = fly_and_time(field_dir, ClockMode.LOCKSTEP, camera_ack_delay=0.01, blur=False)
    assert fast == pytest.approx(locked, abs=1e-6)
    # Frames fall on whole seconds since boot, and lift-off happened at a different one in each run.
    assert abs(len(fast_frames) - len(locked_frames)) <= 1 and len(locked_frames) > 5
    # (L(v) = max(1, 2v - 3) px: at least 1 px with blur; PX4's braking keeps the short legs under 2 m/s)
    assert all(h["blur_px"] == 0 for h in locked_frames) and min(h["blur_px"] for h in fast_frames) >= 1


def test_lockstep_stops_simulated_time_until_the_frame_is_acked_while_heartbeats_go_on(field_dir):
    port = free_port()
    bridge = start_bridge(field_dir, port, clock=ClockMode.LOCKSTEP, speedup=None)
    gcs = Gcs(port)
    try:
        gcs.wait_heartbeat()
        wait_for(lambda: bridge.vehicle.has_fix, 5, "a GPS fix")
        assert gcs.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1).result == 0
        assert (
            gcs.command(mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, math.nan, math.nan, math.nan, math.nan).result
            == 0
        )
        wait_for(lambda: bridge.vehicle.state.alt > 1.0, 5, "the take-off")  # no client: no waiting
        camera = CameraClient(bridge.camera_url, ack=False)
        wait_for(lambda: camera.headers, 5, "a frame")
        held_at = bridge.vehicle.t
        beats = 0  # the link stays alive in wall time: two more heartbeats come (bounded) while time stands
        deadline = time.monotonic() + 30
        while beats < 2 and time.monotonic() < deadline:
            beats += gcs.wait("HEARTBEAT", deadline - time.monotonic()) is not None
        assert beats == 2
        assert bridge.vehicle.t == held_at == pytest.approx(camera.headers[0]["t"], abs=1e-6)
        assert len(camera.headers) == 1
        from mission.frame_stream import encode_ack

        camera.sock.sendall(encode_ack(camera.headers[0]["seq"]))
        wait_for(lambda: len(camera.headers) >= 2, 5, "the next frame")
        assert bridge.vehicle.t == pytest.approx(held_at + 1.0)
        camera.close()
        wait_for(lambda: bridge.vehicle.t > held_at + 5, 5, "time to run on without a client")
    finally:
        gcs.close()
        bridge.stop()


@pytest.mark.slow
def test_cli_flies_with_exit_on_landed_and_prints_the_ready_line(field_dir):
    port = free_port()
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "overfomo",
            "sitl",
            "--field",
            str(field_dir),
            "--home",
            f"{ORIGIN[0]},{ORIGIN[1]}",
            "--mavlink",
            f"udpout://127.0.0.1:{port}",
            "--camera",
            "tcp://127.0.0.1:0",
            "--speedup",
            "25",
            "--exit-on-landed",
            "--max-sim-time",
            "600",
        ],
        stderr=subprocess.PIPE,
        text=True,
    )
    gcs = Gcs(port)
    try:
        line = process.stderr.readline()
        assert (
            line.startswith("sitl ready: mavlink -> udpout://127.0.0.1:")
            and "camera on tcp://127.0.0.1:" in line
        )
        gcs.wait_heartbeat()
        time.sleep(0.2)
        assert gcs.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1).result == 0
        assert (
            gcs.command(mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, math.nan, math.nan, math.nan, math.nan).result
            == 0
        )
        assert gcs.wait("EXTENDED_SYS_STATE", 10, lambda m: m.landed_state == 2) is not None
        assert gcs.command(mavlink.MAV_CMD_NAV_LAND, 0).result == 0
        assert process.wait(timeout=30) == 0
    finally:
        gcs.close()
        if process.poll() is None:
            process.kill()
            process.wait()
        process.stderr.close()


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda d: None, "no orthomosaic"),
        (lambda d: (d / "orthomosaic.tif").write_bytes(b"GIF89a garbage"), "cannot read the orthomosaic"),
    ],
)
def test_cli_rejects_a_field_without_a_usable_orthomosaic(tmp_path, capsys, make, message):
    from overfomo.cli import main

    folder = write_field(tmp_path / "f", size_m=(4.0, 4.0))
    (folder / "orthomosaic.tif").unlink()
    make(folder)
    assert main(["sitl", "--field", str(folder), "--camera", "tcp://127.0.0.1:0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0] and "Traceback" not in err[0]


@pytest.mark.parametrize(
    "args, message",
    [
        (["--home", "91,0"], "latitude"),
        (["--speedup", "-3"], "--speedup"),
        (["--wind", "fast"], "--wind"),
        (["--mavlink", "tcp://x"], "udpout://"),
        (["--param", "NO_SUCH=1"], "unknown parameter"),
        (["--signing-key", "/nonexistent/key"], "signing key"),
    ],
)
def test_cli_bad_options_are_one_line_errors(field_dir, capsys, args, message):
    from overfomo.cli import main

    assert main(["sitl", "--field", str(field_dir), "--camera", "tcp://127.0.0.1:0", *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err


def test_home_defaults_to_the_first_vertex_of_the_outline_and_the_outline_is_required(field_dir, tmp_path):
    import json

    from mission.errors import UserError

    bridge = Bridge(BridgeConfig(field_dir=field_dir, camera_url="tcp://127.0.0.1:0"))
    ring = json.loads((field_dir / "field.geojson").read_text())["features"][0]["geometry"]["coordinates"][0]
    assert (bridge.vehicle.config.home_lat, bridge.vehicle.config.home_lon) == pytest.approx(
        (ring[0][1], ring[0][0])
    )
    folder = write_field(tmp_path / "no-outline", size_m=(4.0, 4.0))
    (folder / "field.geojson").unlink()
    with pytest.raises(UserError, match="field.geojson"):
        Bridge(BridgeConfig(field_dir=folder, home=ORIGIN, camera_url="tcp://127.0.0.1:0"))


@pytest.mark.slow
def test_lockstep_clients_hear_each_change_after_the_clock_of_its_instant(field_dir):
    """In lockstep a client hears nothing between two sync instants, and at each one SYSTEM_TIME comes first:
    every change it hears (an item reached, a new mission item, a new mode) follows a time stamp of the
    instant that reports it, and precedes that instant's GLOBAL_POSITION_INT. The companion stamps events
    with the latest vehicle time it heard; before, the items reached went out mid-interval and the mode and
    progress before the instant's first stamp, so a change was stamped at the instant before or at its
    own, as the host's threads happened to run (the Ray run's flight time of 19.999 s against 18.999 s)."""
    port = free_port()
    bridge = start_bridge(field_dir, port, clock=ClockMode.LOCKSTEP, speedup=50.0, exit_on_landed=True)
    gcs = Gcs(port)
    camera = CameraClient(bridge.camera_url, keep_images=False)
    heard: list = []
    try:
        gcs.wait_heartbeat()
        assert gcs.upload(small_mission(bridge)) == 0
        wait_for(lambda: bridge.vehicle.has_fix, 10, "a GPS fix")
        assert gcs.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1).result == 0
        assert gcs.command(mavlink.MAV_CMD_MISSION_START, 0, 0).result == 0
        deadline = time.monotonic() + 120
        while not bridge.finished and time.monotonic() < deadline:
            msg = gcs.wait(
                [
                    "SYSTEM_TIME",
                    "GLOBAL_POSITION_INT",
                    "MISSION_ITEM_REACHED",
                    "MISSION_CURRENT",
                    "HEARTBEAT",
                ],
                0.2,
            )
            if msg is not None and msg.get_srcSystem() == 1:
                heard.append(msg)
        assert bridge.finished
    finally:
        camera.close()
        gcs.close()
        bridge.stop()
    clock = None  # the latest vehicle time heard, as the companion keeps it
    last = {"reached": None, "seq": None, "mode": None}
    changes = []  # [what changed, the clock when heard, the next stamp heard]; PX4's repeats are no change
    for msg in heard:
        kind = msg.get_type()
        if kind in ("SYSTEM_TIME", "GLOBAL_POSITION_INT"):
            clock = msg.time_boot_ms
            for change in changes:
                if change[2] is None:
                    change[2] = clock  # the first position or time stamp after the change
            continue
        if kind == "MISSION_ITEM_REACHED" and msg.seq != last["reached"]:
            last["reached"] = msg.seq
            changes.append([f"reached {msg.seq}", clock, None])
        elif kind == "MISSION_CURRENT" and msg.seq != last["seq"]:
            last["seq"] = msg.seq
            changes.append([f"current {msg.seq}", clock, None])
        elif kind == "HEARTBEAT" and msg.custom_mode != last["mode"]:
            last["mode"] = msg.custom_mode
            changes.append([f"mode {msg.custom_mode}", clock, None])
    in_flight = [c for c in changes if c[1] is not None and c[2] is not None]
    assert len([c for c in in_flight if c[0].startswith("reached")]) >= 4, changes
    late = [c for c in in_flight if c[1] != c[2]]  # heard while the client's clock read another instant
    assert late == [], late
