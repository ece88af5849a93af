"""The simulated multicopter without sockets: dynamics step, commander, navigator and its modes, mission
flight, determinism. The behaviours follow PX4's navigator (src/modules/navigator: mission.cpp, rtl.cpp,
takeoff.cpp) and commander (src/modules/commander: arming, auto-disarm, battery failsafe)."""

from __future__ import annotations

import math

import pytest

from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.dynamics import Environment, Limits, PhysicalState, Setpoint, corner_speed, step
from sitl_bridge.vehicle.events import Disarmed, ItemReached, Landed, Text
from sitl_bridge.vehicle.flight_mode import FlightMode
from sitl_bridge.vehicle.mission_item import MissionItem
from sitl_bridge.vehicle.params import ParamStore
from sitl_bridge.vehicle.sim_vehicle import SimVehicle, VehicleConfig

HOME = (50.6146, 9.0)
GROUND = mavlink.SPEED_TYPE_GROUNDSPEED
ACCEPTED, DENIED = mavlink.MAV_RESULT_ACCEPTED, mavlink.MAV_RESULT_DENIED


def make_vehicle(**overrides) -> SimVehicle:
    """A vehicle that flies PX4's trajectory exactly (SIH_KDV 0): these tests are of the trajectory, the
    navigator and the commander; the airframe's drag against the velocity loop, the default, has its own
    (test_with_drag_*)."""
    params = ParamStore(overrides={"SIH_KDV": 0.0} | (overrides.pop("params", None) or {}))
    return SimVehicle(VehicleConfig(home_lat=HOME[0], home_lon=HOME[1], **overrides), params)


def item_at(
    vehicle: SimVehicle,
    seq: int,
    north: float,
    east: float,
    *,
    command: int = mavlink.MAV_CMD_NAV_WAYPOINT,
    alt: float = 10.0,
    **params,
) -> MissionItem:
    lat, lon = vehicle.frame.ned_to_wgs84(north, east)
    fields = {"param4": math.nan} | params
    return MissionItem(
        seq=seq,
        frame=mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
        command=command,
        x=int(round(lat * 1e7)),
        y=int(round(lon * 1e7)),
        z=alt,
        **fields,
    )


def lawnmower(
    vehicle: SimVehicle, *, length: float = 30.0, lanes: int = 3, spacing: float = 2.67, speed: float = 4.0
) -> list[MissionItem]:
    items = [
        MissionItem(
            seq=0,
            frame=mavlink.MAV_FRAME_MISSION,
            command=mavlink.MAV_CMD_DO_CHANGE_SPEED,
            param1=mavlink.SPEED_TYPE_GROUNDSPEED,
            param2=speed,
            param3=-1,
        )
    ]
    for lane in range(lanes):
        ends = (0.0, length) if lane % 2 == 0 else (length, 0.0)
        for north in ends:
            items.append(item_at(vehicle, len(items), north, lane * spacing))
    items.append(
        MissionItem(
            seq=len(items), frame=mavlink.MAV_FRAME_MISSION, command=mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH
        )
    )
    return items


def fly_until(vehicle: SimVehicle, condition, limit_s: float = 300.0) -> list:
    events = []
    while not condition(vehicle):
        assert vehicle.t < limit_s, "the flight did not finish in time"
        vehicle.advance()
        events.extend(vehicle.take_events())
    return events


def straight_leg_vehicle(speed: float, **params) -> SimVehicle:
    vehicle = make_vehicle(params=params)
    vehicle.navigator.set_mission([item_at(vehicle, 0, 0, 0), item_at(vehicle, 1, 500.0, 0.0)])
    vehicle.run_until(1.5)
    assert vehicle.commander.arm(vehicle.state, has_fix=vehicle.has_fix) == ACCEPTED
    assert vehicle.commander.mission_start(vehicle.state) == ACCEPTED
    assert vehicle.navigator.change_speed(GROUND, speed) == ACCEPTED
    fly_until(vehicle, lambda v: v.navigator.current_seq == 1 and v.state.north > 20.0)
    fly_until(vehicle, lambda v: abs(v.state.ground_speed - speed) < 1e-6, limit_s=vehicle.t + 10)
    return vehicle


def test_speed_settles_on_a_new_target_within_3_s_without_exceeding_the_limit():
    vehicle = straight_leg_vehicle(3.0)
    assert vehicle.navigator.mode == FlightMode.MISSION
    assert vehicle.navigator.change_speed(GROUND, 5.0) == ACCEPTED
    start, speeds = vehicle.t, []
    while vehicle.t < start + 6.0:
        vehicle.advance()
        speeds.append((vehicle.t - start, vehicle.state.ground_speed))
    limit = vehicle.params["MPC_XY_VEL_MAX"]
    assert max(s for _, s in speeds) <= min(limit, 5.0) + 1e-9
    settled = [t for t, s in speeds if abs(s - 5.0) > 0.1]
    assert settled and max(settled) <= 3.0, f"still off by > 0.1 m/s at t = {max(settled):.2f} s"
    # The change took time: the acceleration is bounded (3 m/s^2) and so is the jerk.
    assert speeds[int(0.2 / vehicle.config.step_s)][1] < 3.2


def test_commanded_speed_is_clamped_to_mpc_xy_vel_max():
    vehicle = straight_leg_vehicle(3.0, MPC_XY_VEL_MAX=4.0)
    vehicle.navigator.change_speed(GROUND, 9.0)
    peak = 0.0
    for _ in range(400):
        vehicle.advance()
        peak = max(peak, vehicle.state.ground_speed)
    assert peak == pytest.approx(4.0, abs=1e-6)


def test_corner_speed_falls_with_the_turn_angle():
    speeds = [
        corner_speed(math.radians(a), acc_hor=3.0, acceptance_radius=2.0, cruise=8.0)
        for a in (0, 30, 60, 90, 135, 180)
    ]
    assert speeds[0] == 8.0 and speeds[-1] == 0.0
    assert all(a > b for a, b in zip(speeds, speeds[1:], strict=False))
    assert speeds[3] == pytest.approx(math.sqrt(3.0 * 2.0))  # 90 deg: arc radius = acceptance radius


def test_step_is_pure_and_limits_acceleration_and_jerk():
    state = PhysicalState(motors_on=True, alt=10.0)
    sp = Setpoint(target_north=100.0, target_east=0.0, target_alt=10.0, cruise_speed=5.0)
    limits, env = Limits(), Environment()
    previous = state
    accel_prev = 0.0
    for _ in range(200):
        nxt = step(previous, sp, limits, env, 0.02)
        accel = (nxt.speed - previous.speed) / 0.02
        assert accel <= limits.acc_hor + 1e-6
        assert abs(accel - accel_prev) / 0.02 <= limits.jerk * 1.5 + 1e-6, "jerk limit"
        previous, accel_prev = nxt, accel
    assert step(state, sp, limits, env, 0.02) == step(state, sp, limits, env, 0.02)
    assert state.speed == 0.0  # the input was not changed


def test_lawnmower_mission_flies_every_waypoint_returns_and_disarms():
    vehicle = make_vehicle()
    items = lawnmower(vehicle)
    navigator, commander = vehicle.navigator, vehicle.commander
    navigator.set_mission(items)
    assert commander.arm(vehicle.state, has_fix=False) == DENIED  # no position fix at boot
    vehicle.run_until(1.5)
    assert commander.arm(vehicle.state, has_fix=vehicle.has_fix) == ACCEPTED
    assert commander.mission_start(vehicle.state) == ACCEPTED
    closest = {item.seq: math.inf for item in items if item.command == mavlink.MAV_CMD_NAV_WAYPOINT}
    events = []
    max_speed = 0.0
    while commander.armed or vehicle.t < 5:
        assert vehicle.t < 200
        vehicle.advance()
        events.extend(vehicle.take_events())
        if navigator.mode == FlightMode.MISSION:  # the RTL item switches to AUTO.RTL, at MPC_XY_CRUISE
            max_speed = max(max_speed, vehicle.state.ground_speed)
        if vehicle.state.alt > 5 and navigator.mode == FlightMode.MISSION:
            assert commander.disarm(vehicle.state) == DENIED or not commander.armed
        for seq in closest:
            n, e, _ = navigator.mission_mode.item_position(items[seq], vehicle.state)
            closest[seq] = min(closest[seq], math.hypot(n - vehicle.state.north, e - vehicle.state.east))
    reached = [e.seq for e in events if isinstance(e, ItemReached)]
    assert reached == list(range(len(items)))
    assert all(d <= vehicle.params["NAV_ACC_RAD"] for d in closest.values()), closest
    assert max_speed <= 4.0 + 1e-6
    assert any(isinstance(e, Landed) for e in events)
    assert any(isinstance(e, Disarmed) for e in events)
    assert math.hypot(vehicle.state.north, vehicle.state.east) < 1.0  # landed at home
    assert navigator.mission_state == mavlink.MISSION_STATE_COMPLETE


def test_same_seed_same_flight_different_seed_different_noise():
    def flight(seed: int) -> tuple[float, float, float]:
        vehicle = make_vehicle(seed=seed, wind_speed=5.0, wind_from_deg=270.0, gps_noise_m=1.0)
        vehicle.navigator.set_mission(lawnmower(vehicle, lanes=2))
        vehicle.run_until(1.5)
        vehicle.commander.arm(vehicle.state, has_fix=True)
        vehicle.commander.mission_start(vehicle.state)
        fly_until(vehicle, lambda v: not v.commander.armed)
        return vehicle.t, vehicle.reported_ned()[0], vehicle.state.battery_used_mah

    first, again, other = flight(7), flight(7), flight(8)
    assert first == again
    assert first[1] != other[1]


def test_wind_tilts_the_vehicle_into_it():
    vehicle = make_vehicle(wind_speed=6.0, wind_from_deg=0.0, gust_sigma=0.0)  # wind from the north
    vehicle.run_until(1.5)
    vehicle.commander.arm(vehicle.state, has_fix=True)
    vehicle.commander.takeoff(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.LOITER and v.t > 20, limit_s=60)
    # Hovering against a wind from the north (yaw 0): nose down into it, i.e. pitch forward (negative).
    assert math.degrees(vehicle.state.pitch) < -2.0
    assert abs(vehicle.state.ground_speed) < 0.2


def test_speed_resets_on_mode_change_and_mission_items_replay_on_resume():
    vehicle = make_vehicle()
    navigator, commander = vehicle.navigator, vehicle.commander
    navigator.set_mission(lawnmower(vehicle, speed=3.5))
    vehicle.run_until(1.5)
    commander.arm(vehicle.state, has_fix=True)
    commander.mission_start(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.current_seq >= 2)
    assert navigator.cruise_speed == 3.5  # the mission's DO_CHANGE_SPEED
    navigator.change_speed(GROUND, 6.0)
    assert navigator.cruise_speed == 6.0
    # The mode it is already in (a DO_SET_MODE resent after a lost ack): nothing is re-entered.
    assert commander.set_mode(FlightMode.MISSION, vehicle.state) == ACCEPTED
    assert navigator.cruise_speed == 6.0 and navigator.mode == FlightMode.MISSION
    commander.set_mode(FlightMode.LOITER, vehicle.state)
    assert navigator.cruise_speed == vehicle.params["MPC_XY_CRUISE"]  # reset, as PX4 does
    commander.set_mode(FlightMode.MISSION, vehicle.state)
    assert navigator.cruise_speed == 3.5  # resumed: the last speed item before the current one again


def test_takeoff_hold_land_and_rtl_commands():
    vehicle = make_vehicle()
    commander = vehicle.commander
    vehicle.run_until(1.5)
    assert commander.takeoff(vehicle.state) == DENIED  # not armed
    commander.arm(vehicle.state, has_fix=True)
    assert commander.takeoff(vehicle.state) == ACCEPTED
    fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.LOITER, limit_s=30)
    assert vehicle.state.alt == pytest.approx(vehicle.params["MIS_TAKEOFF_ALT"], abs=0.5)
    # A take-off resent because its ack was lost: accepted, and the vehicle stays in the mode it is in.
    assert commander.takeoff(vehicle.state) == ACCEPTED
    assert vehicle.navigator.mode == FlightMode.LOITER
    assert commander.reposition(vehicle.state, *vehicle.frame.ned_to_wgs84(15.0, 0.0), 110.0, 3.0) == ACCEPTED
    fly_until(vehicle, lambda v: v.t > 30, limit_s=40)
    assert vehicle.state.north == pytest.approx(15.0, abs=0.3)
    assert vehicle.state.alt == pytest.approx(10.0, abs=0.3)
    assert commander.return_to_launch(vehicle.state) == ACCEPTED
    events = fly_until(vehicle, lambda v: not v.commander.armed, limit_s=120)
    assert any(isinstance(e, Landed) for e in events)
    assert math.hypot(vehicle.state.north, vehicle.state.east) < 1.0


def mission_item(seq: int, command: int, **params) -> MissionItem:
    """A mission item without a position (DO_ items, NAV_DELAY, NAV_LAND / RTL where the vehicle is)."""
    return MissionItem(seq=seq, frame=mavlink.MAV_FRAME_MISSION, command=command, **params)


def test_do_jump_repeats_nav_delay_holds_and_the_mission_completes_loitering():
    # PX4 mission.cpp: a DO_JUMP is reached every pass, jumps param2 times, then the mission goes on.
    vehicle = make_vehicle()
    navigator, commander = vehicle.navigator, vehicle.commander
    items = [
        item_at(vehicle, 0, 0.0, 0.0),
        item_at(vehicle, 1, 10.0, 0.0),
        mission_item(2, mavlink.MAV_CMD_DO_JUMP, param1=0, param2=1),
        mission_item(3, mavlink.MAV_CMD_NAV_DELAY, param1=2.0),
    ]
    navigator.set_mission(items)
    vehicle.run_until(1.5)
    commander.arm(vehicle.state, has_fix=True)
    commander.mission_start(vehicle.state)
    events = fly_until(vehicle, lambda v: v.navigator.mission_state == mavlink.MISSION_STATE_COMPLETE)
    assert [e.seq for e in events if isinstance(e, ItemReached)] == [0, 1, 2, 0, 1, 2, 3]
    assert navigator.mode == FlightMode.MISSION and commander.armed  # PX4 loiters in AUTO.MISSION at the end
    # The delay waited where it began (it once flew back to the hold point of the mission's start).
    assert vehicle.state.north == pytest.approx(10.0, abs=navigator.params["NAV_ACC_RAD"])
    assert vehicle.state.alt == pytest.approx(10.0, abs=0.5)


def test_leaving_a_mission_pauses_it_and_a_landing_mission_completes_at_touchdown():
    vehicle = make_vehicle()
    navigator, commander = vehicle.navigator, vehicle.commander
    items = [
        item_at(vehicle, 0, 0.0, 0.0),
        item_at(vehicle, 1, 20.0, 0.0),
        mission_item(2, mavlink.MAV_CMD_NAV_LAND),
    ]
    navigator.set_mission(items)
    assert navigator.mission_state == mavlink.MISSION_STATE_NOT_STARTED
    vehicle.run_until(1.5)
    commander.arm(vehicle.state, has_fix=True)
    commander.mission_start(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.current_seq == 1)
    assert navigator.mission_state == mavlink.MISSION_STATE_ACTIVE
    assert commander.set_mode(FlightMode.LOITER, vehicle.state) == ACCEPTED
    assert navigator.mission_state == mavlink.MISSION_STATE_PAUSED
    assert commander.set_mode(FlightMode.MISSION, vehicle.state) == ACCEPTED
    assert navigator.mission_state == mavlink.MISSION_STATE_ACTIVE
    fly_until(vehicle, lambda v: v.navigator.current_seq == 2)
    fly_until(vehicle, lambda v: v.commander.landed_state(v.state) == mavlink.MAV_LANDED_STATE_LANDING)
    events = fly_until(vehicle, lambda v: not v.commander.armed)  # PX4 disarms COM_DISARM_LAND s after
    landed_at = next(i for i, e in enumerate(events) if isinstance(e, Landed))
    assert ItemReached(2) in events[landed_at:]
    assert isinstance(events[-2], Disarmed) and events[-2].reason == "auto disarm on land"
    assert navigator.mission_state == mavlink.MISSION_STATE_COMPLETE
    assert vehicle.state.north == pytest.approx(20.0, abs=navigator.params["NAV_ACC_RAD"])
    ((takeoff, landing),) = commander.flights
    assert 0 < takeoff < landing


def test_critical_battery_returns_to_launch_and_refuses_to_arm_again():
    # PX4 commander: with COM_LOW_BAT_ACT 1, below BAT_CRIT_THR the failsafe returns to launch (after the
    # COM_FAIL_ACT_T hold); arming stays refused.
    vehicle = make_vehicle(params={"BAT1_CAPACITY": 300.0, "COM_LOW_BAT_ACT": 1})  # about a minute of hover
    commander = vehicle.commander
    vehicle.run_until(1.5)
    commander.arm(vehicle.state, has_fix=True)
    commander.takeoff(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.LOITER, limit_s=30)
    commander.reposition(vehicle.state, *vehicle.frame.ned_to_wgs84(30.0, 0.0), math.nan, 5.0)
    events = fly_until(vehicle, lambda v: v.navigator.mode == FlightMode.RTL, limit_s=120)
    texts = [(e.severity, e.text.split(":")[0]) for e in events if isinstance(e, Text)]
    low = texts.index((mavlink.MAV_SEVERITY_WARNING, "Low battery level"))
    assert texts.index((mavlink.MAV_SEVERITY_CRITICAL, "Critical battery level")) > low
    assert vehicle.battery_fraction < vehicle.params["BAT_CRIT_THR"]
    fly_until(vehicle, lambda v: not v.commander.armed, limit_s=300)
    assert math.hypot(vehicle.state.north, vehicle.state.east) < 1.0
    assert commander.arm(vehicle.state, has_fix=True) == DENIED
    assert commander.arm(vehicle.state, has_fix=True, force=True) == ACCEPTED


def test_a_nan_speed_type_item_is_ground_speed_and_manual_modes_are_not_the_navigators():
    vehicle = make_vehicle()
    navigator, commander = vehicle.navigator, vehicle.commander
    navigator.set_mission(
        [
            mission_item(0, mavlink.MAV_CMD_DO_CHANGE_SPEED, param1=math.nan, param2=3.0),
            item_at(vehicle, 1, 5.0, 0.0),
        ]
    )
    vehicle.run_until(1.5)
    commander.arm(vehicle.state, has_fix=True)
    commander.mission_start(vehicle.state)
    fly_until(vehicle, lambda v: v.navigator.current_seq == 1)
    assert navigator.cruise_speed == 3.0
    with pytest.raises(ValueError, match="no MANUAL mode"):
        commander.set_mode(FlightMode.MANUAL, vehicle.state)  # the protocol refuses these before asking


def test_a_battery_sized_in_minutes_lasts_them_in_hover():
    """`overfomo sitl --battery-minutes M`: a hover of one simulated minute uses 1/M of the battery."""
    from sitl_bridge.vehicle.dynamics import battery_capacity_mah

    minutes = 25.0
    state = PhysicalState(motors_on=True, alt=10.0)
    hover = Setpoint(target_north=0.0, target_east=0.0, target_alt=10.0, cruise_speed=5.0)
    for _ in range(3000):  # 60 s in 20 ms steps
        state = step(state, hover, Limits(), Environment(), 0.02)
    used = state.battery_used_mah / battery_capacity_mah(minutes)
    assert used == pytest.approx(1.0 / minutes, rel=0.02)


def test_with_drag_the_velocity_loop_lags_the_trajectory_then_takes_the_lag_back():
    """SIH_KDV > 0: PX4's velocity loop (P 1.8, I 0.4) against linear drag. On a long straight leg the flown
    speed falls behind the commanded 3 m/s while it accelerates, then the integral brings it back; without
    drag the vehicle flies its trajectory exactly (the default)."""
    sp = Setpoint(target_north=500.0, target_east=0.0, target_alt=10.0, cruise_speed=3.0)
    flown = {}
    for drag in (0.0, 0.85):
        state, limits = PhysicalState(motors_on=True, alt=10.0), Limits(drag_per_s=drag)
        speeds = []
        for _ in range(1500):  # 30 s
            state = step(state, sp, limits, Environment(), 0.02)
            speeds.append(state.speed)
        flown[drag] = speeds
    exact, lagging = flown[0.0], flown[0.85]
    assert exact[250] == pytest.approx(3.0)  # 5 s in: at the commanded speed
    assert lagging[250] < 2.8  # behind it while the integral builds
    assert max(lagging) < 3.0 + 0.05 and lagging[-1] == pytest.approx(
        3.0, abs=0.05
    )  # then back, no overshoot
