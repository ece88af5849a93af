"""The PX4 behaviours the bridge imitates, per profile (`overfomo sitl --px4 1.14 | 1.15 | main`), without
sockets. Each test names the PX4 source (PX4/PX4-Autopilot, under src/) whose behaviour it checks."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from sitl_bridge.dialect import mavlink
from sitl_bridge.protocol.mission import MissionTransfer
from sitl_bridge.protocol.telemetry import Telemetry
from sitl_bridge.vehicle.dynamics import (
    Environment,
    Limits,
    PhysicalState,
    Setpoint,
    max_speed_from_distance,
    step,
)
from sitl_bridge.vehicle.events import ItemReached, ModeChanged, Text
from sitl_bridge.vehicle.faults import Fault, FaultSchedule, parse_fault
from sitl_bridge.vehicle.flight_mode import FlightMode
from sitl_bridge.vehicle.mission_item import MissionItem
from sitl_bridge.vehicle.params import ParamStore
from sitl_bridge.vehicle.px4_profile import PROFILES, parse_px4_version
from sitl_bridge.vehicle.sim_vehicle import SimVehicle, VehicleConfig

HOME = (50.6146, 9.0)
GROUND, AIR = mavlink.SPEED_TYPE_GROUNDSPEED, mavlink.SPEED_TYPE_AIRSPEED
ACCEPTED = mavlink.MAV_RESULT_ACCEPTED


def make_vehicle(profile: str = "main", faults: tuple[Fault, ...] = (), **params) -> SimVehicle:
    return SimVehicle(
        VehicleConfig(home_lat=HOME[0], home_lon=HOME[1], px4=PROFILES[profile], faults=faults),
        ParamStore(overrides=params),
    )


def at(
    vehicle: SimVehicle,
    seq: int,
    north: float,
    east: float,
    *,
    command=mavlink.MAV_CMD_NAV_WAYPOINT,
    alt: float = 10.0,
    **params,
) -> MissionItem:
    lat, lon = vehicle.frame.ned_to_wgs84(north, east)
    return MissionItem(
        seq=seq,
        frame=mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
        command=command,
        x=int(round(lat * 1e7)),
        y=int(round(lon * 1e7)),
        z=alt,
        **({"param4": math.nan} | params),
    )


def plain(seq: int, command: int, **params) -> MissionItem:
    return MissionItem(seq=seq, frame=mavlink.MAV_FRAME_MISSION, command=command, **params)


def fly_until(vehicle: SimVehicle, condition, limit_s: float = 300.0) -> list:
    events = []
    while not condition(vehicle):
        assert vehicle.t < limit_s, "condition not met in time"
        vehicle.advance()
        events.extend(vehicle.take_events())
    return events


def start(vehicle: SimVehicle, items: list[MissionItem]) -> list:
    vehicle.navigator.set_mission(items)
    events = vehicle.take_events()
    vehicle.run_until(1.5)
    assert vehicle.commander.arm(vehicle.state, has_fix=True) == ACCEPTED
    assert vehicle.commander.mission_start(vehicle.state) == ACCEPTED
    return events


def texts(events) -> list[str]:
    return [e.text for e in events if isinstance(e, Text)]


# -- profiles and faults: parsing ------------------------------------------------------------------------
def test_profiles_parse_and_an_unknown_version_is_a_one_line_error():
    assert parse_px4_version("1.14").version == (1, 14, 0) and parse_px4_version("MAIN").name == "main"
    with pytest.raises(Exception, match="--px4 must be one of 1.14, 1.15, main"):
        parse_px4_version("1.13")


@pytest.mark.parametrize(
    "spec, fault",
    [
        ("rc-loss@30", Fault("rc-loss", 30.0)),
        ("battery@12.5:20", Fault("battery", 12.5, 20.0)),
        ("gps-loss@40:8", Fault("gps-loss", 40.0, 8.0)),
    ],
)
def test_fault_specs(spec, fault):
    assert parse_fault(spec) == fault


@pytest.mark.parametrize(
    "spec",
    [
        "rc-loss",
        "rc-loss@-1",
        "rc-loss@3:4",
        "battery@10",
        "battery@10:101",
        "gps-loss@5:0",
        "gps-loss@x:3",
        "wind@3",
        "",
    ],
)
def test_bad_fault_specs_are_refused(spec):
    with pytest.raises(Exception, match="--fault must look like"):
        parse_fault(spec)


def test_fault_schedule():
    schedule = FaultSchedule(
        (Fault("rc-loss", 10.0), Fault("gps-loss", 5.0, 2.0), Fault("battery", 3.0, 40.0))
    )
    assert schedule.rc_present(9.9) is True and schedule.rc_present(10.0) is False
    assert FaultSchedule().rc_present(1.0) is None  # no RC link at all (COM_RC_IN_MODE 4)
    assert schedule.gps_present(4.9) and not schedule.gps_present(6.9) and schedule.gps_present(7.0)
    assert schedule.battery_drops(2.0) == [] and schedule.battery_drops(3.0) == [0.4]
    assert schedule.battery_drops(4.0) == []  # once


# -- end of mission ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("profile", list(PROFILES))
def test_after_the_last_item_px4_stays_in_mission_loitering(profile):
    # navigator/mission_base.cpp: the mission finishes, the mode stays AUTO.MISSION, the vehicle loiters.
    vehicle = make_vehicle(profile)
    start(vehicle, [at(vehicle, 0, 0, 0), at(vehicle, 1, 15.0, 0.0)])
    events = fly_until(vehicle, lambda v: v.navigator.mission_state == mavlink.MISSION_STATE_COMPLETE)
    assert "Mission finished, loitering" in texts(events)
    assert not [e for e in events if isinstance(e, ModeChanged) and e.mode != FlightMode.MISSION]
    vehicle.run_until(vehicle.t + 20)
    assert vehicle.navigator.mode == FlightMode.MISSION and vehicle.commander.armed
    assert vehicle.state.north == pytest.approx(15.0, abs=2.0) and vehicle.state.alt == pytest.approx(
        10, abs=0.5
    )
    assert vehicle.state.ground_speed < 0.05


# -- resume -------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("profile, resumed_speed", [("1.14", 5.0), ("1.15", 3.0), ("main", 3.0)])
def test_resume_replays_the_last_speed_item_from_1_15_on(profile, resumed_speed):
    # navigator/mission.cpp: v1.15's resume replays the last DO_CHANGE_SPEED item; v1.14 resumes at
    # MPC_XY_CRUISE (5 m/s).
    vehicle = make_vehicle(profile)
    start(
        vehicle,
        [
            plain(0, mavlink.MAV_CMD_DO_CHANGE_SPEED, param1=GROUND, param2=3.0),
            at(vehicle, 1, 0, 0),
            at(vehicle, 2, 60.0, 0.0),
        ],
    )
    fly_until(vehicle, lambda v: v.navigator.current_seq == 2 and v.state.north > 5)
    assert vehicle.navigator.cruise_speed == 3.0
    vehicle.commander.set_mode(FlightMode.LOITER, vehicle.state)
    assert vehicle.navigator.cruise_speed == 5.0  # a mode change resets it
    vehicle.commander.set_mode(FlightMode.MISSION, vehicle.state)
    assert vehicle.navigator.cruise_speed == resumed_speed


# -- DO_CHANGE_SPEED ------------------------------------------------------------------------------------------
def speed_vehicle() -> SimVehicle:
    vehicle = make_vehicle()
    start(vehicle, [at(vehicle, 0, 0, 0)] + [at(vehicle, i, 20.0 * i, 0.0) for i in range(1, 5)])
    fly_until(vehicle, lambda v: v.navigator.current_seq == 2)
    return vehicle


@pytest.mark.parametrize(
    "speed_type", [AIR, mavlink.SPEED_TYPE_CLIMB_SPEED, mavlink.SPEED_TYPE_DESCENT_SPEED]
)
def test_change_speed_types_other_than_ground_apply_from_the_next_waypoint(speed_type):
    # navigator/navigator_main.cpp (VEHICLE_CMD_DO_CHANGE_SPEED): only a positive ground speed applies at
    # once; other types set the cruise speed the next position setpoint carries.
    vehicle = speed_vehicle()
    assert vehicle.navigator.change_speed(speed_type, 2.0) == ACCEPTED
    assert vehicle.navigator.cruise_speed == 5.0
    fly_until(vehicle, lambda v: v.navigator.current_seq == 3)
    assert vehicle.navigator.cruise_speed == 2.0


def test_change_speed_values_reset_and_nan():
    # navigator_main.cpp: -1 resets to MPC_XY_CRUISE at once, 0 / other negative values and NaN (param2 not
    # > 0) reset at the next waypoint; NaN is ACCEPTED.
    vehicle = speed_vehicle()
    navigator = vehicle.navigator
    assert navigator.change_speed(GROUND, 3.0) == ACCEPTED and navigator.cruise_speed == 3.0  # at once
    assert navigator.change_speed(GROUND, -1.0) == ACCEPTED and navigator.cruise_speed == 5.0  # at once
    navigator.change_speed(GROUND, 3.0)
    for value in (0.0, -2.0, math.nan):
        assert navigator.change_speed(GROUND, value) == ACCEPTED
        assert navigator.cruise_speed == 3.0  # unchanged until the next waypoint
    seq = navigator.current_seq
    fly_until(vehicle, lambda v: v.navigator.current_seq == seq + 1)
    assert navigator.cruise_speed == 5.0


# -- mission protocol ------------------------------------------------------------------------------------------
def wire(msg, sender=(255, 190)):
    out = mavlink.MAVLink(None, srcSystem=sender[0], srcComponent=sender[1])
    return mavlink.MAVLink(None).parse_buffer(msg.pack(out))[0]


def test_a_second_gcs_during_an_upload_gets_mav_mission_error():
    # modules/mavlink/mavlink_mission.cpp handle_mission_count: busy -> MAV_MISSION_ERROR.
    transfer = MissionTransfer()
    transfer.handle(wire(mavlink.MAVLink_mission_count_message(1, 1, 2, 0)), 0.0)
    replies = transfer.handle(wire(mavlink.MAVLink_mission_count_message(1, 1, 5, 0), (254, 190)), 0.1)
    assert [(r.name, r.fields["type"]) for r in replies] == [("MISSION_ACK", mavlink.MAV_MISSION_ERROR)]


@pytest.mark.parametrize(
    "frame, command, result",
    [
        (
            mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
            mavlink.MAV_CMD_NAV_LOITER_TURNS,
            mavlink.MAV_MISSION_UNSUPPORTED,
        ),
        (mavlink.MAV_FRAME_MISSION, mavlink.MAV_CMD_DO_SET_SERVO, mavlink.MAV_MISSION_UNSUPPORTED),
        (mavlink.MAV_FRAME_LOCAL_NED, mavlink.MAV_CMD_NAV_WAYPOINT, mavlink.MAV_MISSION_UNSUPPORTED_FRAME),
    ],
)
def test_an_upload_holding_an_unsupported_command_is_rejected(frame, command, result):
    # mavlink_mission.cpp parse_mavlink_mission_item: "Unsupported command" -> MAV_MISSION_UNSUPPORTED, and
    # the whole upload is dropped (the old mission stays).
    transfer = MissionTransfer()
    transfer.handle(wire(mavlink.MAVLink_mission_count_message(1, 1, 2, 0)), 0.0)
    ok = mavlink.MAVLink_mission_item_int_message(
        1,
        1,
        0,
        mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
        mavlink.MAV_CMD_NAV_WAYPOINT,
        0,
        1,
        0,
        0,
        0,
        0,
        506146000,
        90000000,
        10,
        0,
    )
    transfer.handle(wire(ok), 0.0)
    bad = mavlink.MAVLink_mission_item_int_message(
        1, 1, 1, frame, command, 0, 1, 0, 0, 0, 0, 506146000, 90000000, 10, 0
    )
    replies = transfer.handle(wire(bad), 0.0)
    assert [(r.name, r.fields["type"]) for r in replies] == [("MISSION_ACK", result)]
    assert transfer.mission == [] and not transfer.uploading


@pytest.mark.parametrize("profile, has_state", [("1.14", False), ("1.15", False), ("main", True)])
def test_mission_current_has_mission_state_only_on_main(profile, has_state):
    # modules/mavlink/streams/MISSION_CURRENT.hpp: mission_state / mission_mode filled in from v1.16 (main).
    vehicle = make_vehicle(profile)
    start(vehicle, [at(vehicle, 0, 0, 0), at(vehicle, 1, 10.0, 0.0)])
    vehicle.run_until(3.0)
    telemetry = Telemetry(vehicle, vehicle.params)
    msg = telemetry.mission_current()
    assert (msg.seq, msg.total) == (0, 2)
    assert (msg.mission_state, msg.mission_mode) == (
        (mavlink.MISSION_STATE_ACTIVE, 1) if has_state else (0, 0)
    )
    version = telemetry.autopilot_version().flight_sw_version
    assert (version >> 24, (version >> 16) & 0xFF) == PROFILES[profile].version[:2]


# -- RTL and TAKEOFF items ------------------------------------------------------------------------------------
def test_an_rtl_item_switches_to_auto_rtl():
    # navigator/mission_block.cpp: NAV_RETURN_TO_LAUNCH is handed to the commander, which switches to AUTO.RTL.
    vehicle = make_vehicle()
    start(
        vehicle,
        [at(vehicle, 0, 0, 0), at(vehicle, 1, 20.0, 0.0), plain(2, mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH)],
    )
    events = fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.RTL)
    assert ItemReached(2) in events and vehicle.navigator.mission_state == mavlink.MISSION_STATE_COMPLETE
    fly_until(vehicle, lambda v: not v.commander.armed)
    assert math.hypot(vehicle.state.north, vehicle.state.east) < 1.0


def test_a_takeoff_item_flown_in_the_air_goes_to_its_position():
    # navigator/mission_base.cpp: in the air a TAKEOFF item is flown as a waypoint to its lat/lon/alt.
    vehicle = make_vehicle()
    vehicle.run_until(1.5)
    vehicle.commander.arm(vehicle.state, has_fix=True)
    vehicle.commander.takeoff(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.LOITER, limit_s=30)
    vehicle.navigator.set_mission(
        [at(vehicle, 0, 12.0, 6.0, command=mavlink.MAV_CMD_NAV_TAKEOFF, alt=8.0), at(vehicle, 1, 30.0, 6.0)]
    )
    vehicle.commander.mission_start(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.current_seq == 1)
    # Reached within the acceptance radius of its position, at its altitude (not a vertical climb in place).
    assert (
        math.hypot(vehicle.state.north - 12.0, vehicle.state.east - 6.0)
        <= vehicle.params["NAV_ACC_RAD"] + 0.1
    )
    assert vehicle.state.alt == pytest.approx(8.0, abs=vehicle.params["NAV_MC_ALT_RAD"])


# -- feasibility ----------------------------------------------------------------------------------------------
def survey(vehicle: SimVehicle, *, land: bool) -> list[MissionItem]:
    items = [at(vehicle, 0, 0, 0, command=mavlink.MAV_CMD_NAV_TAKEOFF), at(vehicle, 1, 15.0, 0.0)]
    items.append(
        plain(2, mavlink.MAV_CMD_NAV_LAND) if land else plain(2, mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH)
    )
    return items


@pytest.mark.parametrize(
    "requirement, land, rejected",
    [
        (0, False, False),
        (2, False, True),
        (2, True, False),
        (3, False, True),
        (4, True, False),
        (5, False, True),
    ],
)
def test_mis_tko_land_req(requirement, land, rejected):
    # navigator/MissionFeasibility/FeasibilityChecker.cpp checkTakeoffLandAvailable (an RTL is no landing).
    vehicle = make_vehicle(MIS_TKO_LAND_REQ=requirement)
    events = start(vehicle, survey(vehicle, land=land))
    rejections = [t for t in texts(events) if t.startswith("Mission rejected")]
    assert bool(rejections) == rejected
    assert vehicle.navigator.mode == FlightMode.MISSION  # the mission was stored and the mode accepted


@pytest.mark.parametrize("first", [mavlink.MAV_CMD_NAV_WAYPOINT, mavlink.MAV_CMD_DO_CHANGE_SPEED])
def test_a_take_off_after_a_waypoint_is_rejected(first):
    # FeasibilityChecker::checkTakeoff. PX4 SITL (main, 2026-05-16) rejected MAVProxy's `wp load` of a QGC
    # WPL file, whose home row went up as item 0 before the take-off, and would not fly it; a DO item
    # before the take-off has no position and is no such waypoint.
    vehicle = make_vehicle()
    before = at(vehicle, 0, 0, 0, command=first) if first == mavlink.MAV_CMD_NAV_WAYPOINT else plain(0, first)
    items = [before] + [replace(item, seq=item.seq + 1) for item in survey(vehicle, land=False)]
    rejections = [t for t in texts(start(vehicle, items)) if t.startswith("Mission rejected")]
    expected = (
        ["Mission rejected: takeoff not first waypoint item"] if first == mavlink.MAV_CMD_NAV_WAYPOINT else []
    )
    assert rejections == expected


def test_a_rejected_mission_is_accepted_then_not_flown():
    # The upload is ACKed ACCEPTED (mavlink_mission.cpp), the checker rejects it, and MissionBase::update_mission
    # says "No valid mission available, refusing takeoff" on the ground ("..., loitering" in the air).
    vehicle = make_vehicle(MIS_TKO_LAND_REQ=2)
    events = start(vehicle, survey(vehicle, land=False))
    assert "Mission rejected: Landing waypoint/pattern required." in texts(events)
    events = fly_until(vehicle, lambda v: v.t > 10)
    assert "No valid mission available, refusing takeoff" in texts(events)
    assert vehicle.state.alt == 0.0 and vehicle.navigator.mode == FlightMode.MISSION
    assert vehicle.navigator.mission_state == mavlink.MISSION_STATE_NO_MISSION
    # In the air: it hovers in AUTO.MISSION.
    vehicle.commander.takeoff(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.LOITER, limit_s=40)
    vehicle.commander.set_mode(FlightMode.MISSION, vehicle.state)
    events = fly_until(vehicle, lambda v: v.t > 50)
    assert "No valid mission available, loitering" in texts(events)
    assert (
        vehicle.state.ground_speed < 0.05
        and vehicle.state.alt > 2.0
        and vehicle.state.north == pytest.approx(0, abs=0.5)
    )


def fence_items(vehicle: SimVehicle, corners) -> list[MissionItem]:
    return [
        at(vehicle, i, n, e, command=mavlink.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION, param1=len(corners))
        for i, (n, e) in enumerate(corners)
    ]


def test_a_mission_outside_the_geofence_is_rejected():
    # FeasibilityChecker.cpp checkGeofence: "Geofence violation for waypoint N".
    vehicle = make_vehicle()
    vehicle.navigator.set_fence(fence_items(vehicle, [(-5, -5), (10, -5), (10, 5), (-5, 5)]))
    vehicle.navigator.set_mission([at(vehicle, 0, 0, 0), at(vehicle, 1, 15.0, 0.0)])
    assert "Geofence violation for waypoint 2" in texts(vehicle.take_events())
    assert not vehicle.navigator.mission_mode.valid


# -- battery and failsafes -----------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "action, percent, modes",
    [
        (0, 6.0, []),
        (0, 4.0, []),
        (1, 6.0, [FlightMode.LOITER, FlightMode.RTL]),
        (2, 6.0, []),
        (2, 4.0, [FlightMode.LAND]),
        (3, 4.0, [FlightMode.LAND]),
    ],
)
def test_battery_per_com_low_bat_act(action, percent, modes):
    # commander/failsafe/failsafe.cpp: COM_LOW_BAT_ACT 0 (default) only warns; 1 / 3 return at BAT_CRIT_THR
    # after the COM_FAIL_ACT_T hold; 2 / 3 land at BAT_EMERGEN_THR; MAV_STATE_CRITICAL while it acts.
    vehicle = make_vehicle(faults=(Fault("battery", 8.0, percent),), COM_LOW_BAT_ACT=action)
    start(vehicle, [at(vehicle, 0, 0, 0), at(vehicle, 1, 200.0, 0.0)])
    vehicle.take_events()  # the switch to AUTO.MISSION
    events = fly_until(vehicle, lambda v: v.t > 14)
    level = "Critical" if percent > 5 else "Emergency"
    assert any(t.startswith(f"{level} battery level") for t in texts(events))
    assert [e.mode for e in events if isinstance(e, ModeChanged)] == modes
    assert vehicle.commander.in_failsafe == bool(modes)
    hold = next((e for e in events if isinstance(e, Text) and "holding, returning in 5 s" in e.text), None)
    assert (hold is not None) == (FlightMode.RTL in modes)


def test_rc_loss_holds_for_com_fail_act_t_then_returns_and_heartbeat_is_critical():
    # commander/failsafe/failsafe.cpp: RC loss (NAV_RCL_ACT 2 = Return) if RC was present at arming; Hold for
    # COM_FAIL_ACT_T (5 s) first; vehicle_status.failsafe -> MAV_STATE_CRITICAL.
    vehicle = make_vehicle(faults=(Fault("rc-loss", 15.0),))
    start(vehicle, [at(vehicle, 0, 0, 0), at(vehicle, 1, 200.0, 0.0)])
    fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.LOITER)
    lost_at = vehicle.t
    assert 15.0 + vehicle.params["COM_RC_LOSS_T"] <= lost_at < 15.6
    telemetry = Telemetry(vehicle, vehicle.params)
    assert telemetry.heartbeat().system_status == mavlink.MAV_STATE_CRITICAL
    fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.RTL)
    assert vehicle.t - lost_at == pytest.approx(5.0, abs=0.05)
    fly_until(vehicle, lambda v: not v.commander.armed, limit_s=400)
    assert telemetry.heartbeat().system_status == mavlink.MAV_STATE_STANDBY


def test_rc_loss_without_rc_at_arming_does_nothing():
    vehicle = make_vehicle(faults=(Fault("rc-loss", 1.0),))  # lost before arming at 1.5 s
    start(vehicle, [at(vehicle, 0, 0, 0), at(vehicle, 1, 100.0, 0.0)])
    fly_until(vehicle, lambda v: v.t > 25)
    assert vehicle.navigator.mode == FlightMode.MISSION and not vehicle.commander.in_failsafe


def test_a_geofence_breach_holds():
    # navigator/geofence.cpp + failsafe.cpp: GF_ACTION 2 (default) = Hold, at once.
    vehicle = make_vehicle()
    vehicle.navigator.set_fence(fence_items(vehicle, [(-5, -5), (20, -5), (20, 5), (-5, 5)]))
    vehicle.run_until(1.5)
    vehicle.commander.arm(vehicle.state, has_fix=True)
    vehicle.commander.takeoff(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.LOITER, limit_s=30)
    vehicle.commander.reposition(vehicle.state, *vehicle.frame.ned_to_wgs84(40.0, 0.0), math.nan, 5.0)
    vehicle.take_events()
    events = fly_until(vehicle, lambda v: v.commander.in_failsafe)
    assert "Geofence breached" in texts(events) and vehicle.commander.in_failsafe
    assert vehicle.state.north == pytest.approx(20.0, abs=0.5)
    # it brakes (overshooting to about 25 m at 5 m/s) and comes back to the breach point: 10 s without the
    # airframe's drag, 15 s with SIH_KDV 0.95, the velocity loop's integral taking the drag compensation back
    vehicle.run_until(vehicle.t + 20)
    assert vehicle.state.north == pytest.approx(20.0, abs=0.5) and vehicle.state.ground_speed < 0.05


@pytest.mark.parametrize("seconds, lands", [(3.0, False), (8.0, True)])
def test_gps_loss_dead_reckons_then_lands(seconds, lands):
    # EKF2_NOAID_TOUT (5 s) of dead reckoning; then no global position: failsafe.cpp falls back to a descent.
    vehicle = make_vehicle(faults=(Fault("gps-loss", 15.0, seconds),))
    start(vehicle, [at(vehicle, 0, 0, 0), at(vehicle, 1, 200.0, 0.0)])
    fly_until(vehicle, lambda v: v.t > 15.1)
    assert not vehicle.has_fix
    fly_until(vehicle, lambda v: v.t > 24)
    assert (vehicle.navigator.mode == FlightMode.LAND) == lands
    assert vehicle.has_fix


# -- motion -----------------------------------------------------------------------------------------------------
def test_braking_follows_px4s_jerk_limited_curve():
    # lib/mathlib/math/TrajMath.hpp computeMaxSpeedFromDistance (lib/motion_planning PositionSmoothing):
    # MPC_ACC_HOR 3, MPC_JERK_AUTO 4: from 5 m/s to a stop braking starts 11.7 m out (0.5 a margin: 8.3 m).
    assert max_speed_from_distance(4.0, 3.0, 280.0 / 24.0, 0.0) == pytest.approx(5.0)
    state = PhysicalState(motors_on=True, alt=10.0, vel_north_cmd=5.0)
    sp = Setpoint(target_north=60.0, target_east=0.0, target_alt=10.0, cruise_speed=5.0)
    braking_at = None
    while state.speed > 0.01 and state.t < 30:
        state = step(state, sp, Limits(), Environment(), 0.02)
        if braking_at is None and state.speed < 4.99:
            braking_at = 60.0 - state.north
    # The setpoint turns down at 11.7 m; the jerk-limited ramp makes the speed follow within half a metre.
    assert 11.0 <= braking_at <= 11.7
    assert state.north == pytest.approx(60.0, abs=0.05)  # and it stops at the target
