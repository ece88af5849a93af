"""ArduPilot's rules as pure logic, and the router on real sockets: what the companion does differently on
ArduPilot (told from its HEARTBEAT: its mode names, home at item 0, how it hands a mission back), and what
`overfomo sitl --autopilot ardupilot-sitl` needs (MAVLink frames cut from its TCP stream, its readiness, its
SIM_STATE pose). The flights themselves are in test_ardupilot_sitl.py."""

from __future__ import annotations

import asyncio
import math
import os
import socket

import pytest

os.environ.setdefault("MAVLINK20", "1")
from pymavlink.dialects.v20 import ardupilotmega, common

from companion.law.control import MISSION_MODE, SpeedCommander
from companion.link.autopilot import ARDUPILOT, PX4, ardupilot_mode_name, autopilot_of, with_home_item
from companion.link.mission_transfer import mission_differences, to_mavsdk_item
from mission.items import MissionItem
from sitl_bridge.autopilots.ardupilot import Readiness
from sitl_bridge.autopilots.router import MavlinkRouter, split_frames

HOME = (50.6144, 6.9896, 100.0)


def heartbeat(autopilot: int, custom_mode: int = 0) -> dict:
    return {"autopilot": autopilot, "type": common.MAV_TYPE_QUADROTOR, "custom_mode": custom_mode}


def test_the_autopilot_and_its_own_mode_names_come_from_its_heartbeat():
    assert autopilot_of(heartbeat(common.MAV_AUTOPILOT_ARDUPILOTMEGA)) == ARDUPILOT
    assert autopilot_of(heartbeat(common.MAV_AUTOPILOT_PX4)) == PX4
    assert autopilot_of(heartbeat(common.MAV_AUTOPILOT_INVALID)) is None  # a ground station's
    assert ardupilot_mode_name(heartbeat(common.MAV_AUTOPILOT_ARDUPILOTMEGA, 3)) == "AUTO"
    assert ardupilot_mode_name(heartbeat(common.MAV_AUTOPILOT_ARDUPILOTMEGA, 6)) == "RTL"
    assert ardupilot_mode_name(heartbeat(common.MAV_AUTOPILOT_ARDUPILOTMEGA, 4)) == "GUIDED"


def test_the_log_names_a_mode_in_the_autopilots_words():
    ardupilot, px4 = SpeedCommander(), SpeedCommander()
    assert ardupilot.observe_mode(MISSION_MODE, "AUTO") == "AUTO: adapting the speed"
    assert (
        ardupilot.observe_mode("HOLD", "LOITER")
        == "mode LOITER: pilot took over or mission paused; adaptation paused"
    )
    assert px4.observe_mode(MISSION_MODE) == "AUTO.MISSION: adapting the speed"


def survey() -> list[MissionItem]:
    rel = common.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
    return [
        MissionItem(
            seq=0,
            frame=rel,
            command=common.MAV_CMD_NAV_TAKEOFF,
            x=HOME[0],
            y=HOME[1],
            z=10.0,
            param4=math.nan,
        ),
        MissionItem(
            seq=1, frame=common.MAV_FRAME_GLOBAL, command=common.MAV_CMD_DO_CHANGE_SPEED, param1=1, param2=3
        ),
        MissionItem(
            seq=2,
            frame=rel,
            command=common.MAV_CMD_NAV_WAYPOINT,
            x=HOME[0] + 1e-4,
            y=HOME[1],
            z=10.0,
            param4=math.nan,
        ),
        MissionItem(seq=3, frame=rel, command=common.MAV_CMD_NAV_RETURN_TO_LAUNCH),
    ]


def test_on_ardupilot_the_survey_starts_at_item_1_after_home():
    items = with_home_item(survey(), HOME)
    assert [item.seq for item in items] == [0, 1, 2, 3, 4]
    assert (items[0].command, items[0].frame) == (common.MAV_CMD_NAV_WAYPOINT, common.MAV_FRAME_GLOBAL)
    assert (items[0].x, items[0].y, items[0].z) == HOME
    assert [item.command for item in items[1:]] == [item.command for item in survey()]


def as_ardupilot_stores_it(item: MissionItem, home=None) -> MissionItem:
    """What ArduCopter 4.6 SITL handed back for each item (measured): its own home at item 0, the float
    spelling of each frame, MAV_FRAME_MISSION for a command without a place, 0 for NaN."""
    from dataclasses import replace

    if item.seq == 0 and home is not None:
        return replace(item, x=home[0] + 1e-7, z=home[2] + 0.09)
    spelling = {common.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT: common.MAV_FRAME_GLOBAL_RELATIVE_ALT}
    frame = common.MAV_FRAME_MISSION if item.x == 0 and item.y == 0 else spelling.get(item.frame, item.frame)
    return replace(item, frame=frame, param4=0.0 if math.isnan(item.param4) else item.param4)


def test_the_mission_ardupilot_hands_back_is_the_one_sent():
    sent_items = with_home_item(survey(), HOME)
    sent = [to_mavsdk_item(item) for item in sent_items]
    got = [to_mavsdk_item(as_ardupilot_stores_it(item, HOME)) for item in sent_items]
    assert mission_differences(sent, got, ardupilot=True) == []
    problems = mission_differences(sent, got)  # by PX4's rules these are differences
    assert any("frame" in p for p in problems) and any("param4" in p for p in problems)
    from dataclasses import replace

    moved = [
        *got[:3],
        to_mavsdk_item(replace(as_ardupilot_stores_it(sent_items[3]), x=HOME[0] + 2e-4)),
        got[4],
    ]
    assert "item 3: x" in mission_differences(sent, moved, ardupilot=True)[0]  # a real change still counts
    other_frame = [*got[:3], to_mavsdk_item(replace(sent_items[3], frame=common.MAV_FRAME_GLOBAL)), got[4]]
    assert "item 3: frame" in mission_differences(sent, other_frame, ardupilot=True)[0]


def test_a_mission_downloaded_from_ardupilot_starts_after_its_home_and_keeps_its_takeoff():
    from companion.flight.preflight import mission_from_vehicle
    from mission.errors import UserError

    raw = [to_mavsdk_item(item) for item in with_home_item(survey(), HOME)]
    mission = mission_from_vehicle(raw, HOME, max_home_distance_m=1000.0, autopilot=ARDUPILOT)
    assert mission.first_item == 1 and not mission.description["wpl_home_row"]
    with pytest.raises(
        UserError, match="PX4 does not fly"
    ):  # the same mission on PX4: take-off after a position
        mission_from_vehicle(raw, HOME, max_home_distance_m=1000.0, autopilot=PX4)


def test_arducopter_is_ready_only_with_prearm_gps_home_and_the_ekfs_position():
    mav = ardupilotmega.MAVLink(None)
    readiness = Readiness()
    messages = [
        mav.sys_status_encode(0, 0, common.MAV_SYS_STATUS_PREARM_CHECK, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0),
        mav.gps_raw_int_encode(0, common.GPS_FIX_TYPE_3D_FIX, 0, 0, 0, 0, 0, 0, 0, 10),
        mav.home_position_encode(0, 0, 0, 0, 0, 0, [1, 0, 0, 0], 0, 0, 0),
    ]
    for msg in messages:
        readiness.observe(msg)
    assert not readiness.ready and readiness.missing() == "an EKF position"
    readiness.observe(mav.ekf_status_report_encode(ardupilotmega.EKF_ATTITUDE, 0, 0, 0, 0, 0))
    assert not readiness.ready
    readiness.observe(mav.ekf_status_report_encode(ardupilotmega.EKF_POS_HORIZ_ABS, 0, 0, 0, 0, 0))
    assert readiness.ready


def test_the_camera_takes_sim_state_at_the_system_time_just_before_it():
    from mission.camera import CameraModel
    from sitl_bridge.autopilots.camera import TruePoseCamera

    camera = TruePoseCamera(None, None, camera=CameraModel(), home_amsl=HOME[2], source="ardupilot-sitl")
    mav = common.MAVLink(None)
    state = mav.sim_state_encode(
        1,
        0,
        0,
        0,
        0.01,
        -0.02,
        1.5,
        0,
        0,
        -9.8,
        0,
        0,
        0,
        0,
        0,
        HOME[2] + 10.0,
        0,
        0,
        2.0,
        1.0,
        -0.5,
        lat_int=int(HOME[0] * 1e7),
        lon_int=int(HOME[1] * 1e7),
    )
    camera.on_message(state)  # no clock yet: not a sample
    assert camera.latest is None
    camera.on_message(mav.system_time_encode(0, 12_340))
    camera.on_message(state)
    sample = camera.latest
    assert sample.t == pytest.approx(12.34) and sample.alt == pytest.approx(10.0)
    assert (sample.lat, sample.lon) == pytest.approx(HOME[:2]) and sample.yaw == pytest.approx(1.5)
    assert (sample.vn, sample.ve, sample.vd) == pytest.approx((2.0, 1.0, -0.5))


def frame_bytes(signed: bool = False, v1: bool = False) -> bytes:
    mav = common.MAVLink(None, srcSystem=1, srcComponent=1)
    if signed:
        mav.signing.secret_key = bytes(32)
        mav.signing.link_id, mav.signing.sign_outgoing, mav.signing.timestamp = 0, True, 1
    msg = mav.heartbeat_encode(2, 3, 0, 0, 0)
    if v1:
        mav.WIRE_PROTOCOL_VERSION = "1.0"
        return msg.pack(mav, force_mavlink1=True)
    return msg.pack(mav)


def test_frames_are_cut_from_a_byte_stream_whatever_their_version_and_signature():
    v2, signed, v1 = frame_bytes(), frame_bytes(signed=True), frame_bytes(v1=True)
    assert len(signed) == len(v2) + 13 and v1[0] == 0xFE
    buffer = bytearray(b"\x00\x11" + v2 + signed + v1 + v2[:5])
    assert split_frames(buffer) == [v2, signed, v1]  # the noise dropped
    assert bytes(buffer) == v2[:5]  # a partial frame waits for the rest
    buffer.extend(v2[5:])
    assert split_frames(buffer) == [v2] and not buffer


def test_the_router_gives_each_udp_client_every_frame_and_the_autopilot_what_clients_send():
    async def scenario():
        frames = [frame_bytes(), frame_bytes(signed=True), frame_bytes()]
        received_by_autopilot = asyncio.Queue()

        async def autopilot(reader, writer):
            blob = b"".join(frames)
            for cut in (7, 30, len(blob)):  # torn across TCP reads
                writer.write(blob[:cut])
                blob = blob[cut:]
                await writer.drain()
                await asyncio.sleep(0.05)
            received_by_autopilot.put_nowait(await reader.read(1024))

        server = await asyncio.start_server(autopilot, "127.0.0.1", 0)
        port = server.sockets[0].getsockname()[1]
        client = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        client.bind(("127.0.0.1", 0))
        client.setblocking(False)
        router = MavlinkRouter([client.getsockname()[1]])
        await router.start(*await asyncio.open_connection("127.0.0.1", port))
        loop = asyncio.get_running_loop()
        datagrams = []
        for _ in frames:
            data, router_address = await asyncio.wait_for(loop.sock_recvfrom(client, 2048), 5)
            datagrams.append(data)
        await loop.sock_sendto(client, b"from the companion", router_address)
        to_autopilot = await asyncio.wait_for(received_by_autopilot.get(), 5)
        await router.close()
        client.close()
        server.close()
        return datagrams, frames, to_autopilot

    datagrams, frames, to_autopilot = asyncio.run(scenario())
    assert datagrams == frames  # one whole frame a datagram, byte for byte
    assert to_autopilot == b"from the companion"


def test_the_companion_says_which_battery_failsafe_acts_first():
    from companion.link.autopilot import battery_failsafe_note

    params = {"BATT_FS_LOW_ACT": 2.0, "BATT_LOW_MAH": 2250.0, "BATT_CAPACITY": 11250.0, "BATT_LOW_VOLT": 10.5}
    note = battery_failsafe_note(params, 30.0)
    assert note.startswith(
        "ArduPilot's low-battery failsafe (RTL) acts at 20 % left (BATT_LOW_MAH 2250 of 11250 mAh)"
    )
    assert "or 10.5 V" in note and "after the companion's guard" in note
    assert "before the companion's guard" in battery_failsafe_note(params, 20.0)
    alone = battery_failsafe_note({**params, "BATT_FS_LOW_ACT": 0.0}, 30.0)
    assert "takes no action" in alone and "returns at 30 %, alone" in alone
    assert "unknown" in battery_failsafe_note({}, None)


def test_on_ardupilot_the_mode_and_its_name_come_from_the_same_heartbeat():
    from companion.link.vehicle_state import VehicleState

    state = VehicleState()
    state.on_heartbeat(heartbeat(common.MAV_AUTOPILOT_ARDUPILOTMEGA, 4))
    assert (state.mode, state.mode_name) == ("OFFBOARD", "GUIDED")
    state.on_mode(type("FlightMode", (), {"name": "MISSION"})())  # MAVSDK's, on its own path: not used
    assert (state.mode, state.mode_name) == ("OFFBOARD", "GUIDED")
    state.on_heartbeat(heartbeat(common.MAV_AUTOPILOT_ARDUPILOTMEGA, 3))
    assert (state.mode, state.mode_name) == (MISSION_MODE, "AUTO")
    state.on_heartbeat(heartbeat(common.MAV_AUTOPILOT_ARDUPILOTMEGA, 7))  # CIRCLE: no MAVSDK name
    assert (state.mode, state.mode_name) == ("CIRCLE", "CIRCLE")
    px4 = VehicleState()
    px4.on_heartbeat(heartbeat(common.MAV_AUTOPILOT_PX4, 0))
    px4.on_mode(type("FlightMode", (), {"name": "MISSION"})())
    assert (px4.mode, px4.mode_name) == (MISSION_MODE, MISSION_MODE)


def test_a_stalled_mission_is_named_in_the_autopilots_words():
    from companion.flight.guards import MissionWatchdog

    watchdog = MissionWatchdog(stall_after_s=10.0)
    assert watchdog.observe(0.0, 4, 20.0, "AUTO") is None
    assert (
        watchdog.observe(10.0, 4, 20.0, "AUTO")
        == "no mission progress for 10 s in AUTO (item 4, 20 m along the path)"
    )
