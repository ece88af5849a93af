"""The guards for real vehicles (companion.flight.guards), their pure decisions one by one; what the telemetry
messages mean for them (companion.link.vehicle_state); how they end a flight (companion.flight.outcome); the flags' bad
input. The flights with the matching faults are in test_companion_guards_e2e.py."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
from cli_fixtures import run_cli
from pymavlink.dialects.v20 import common as mavlink

from companion.flight.guards import (
    BatteryTrend,
    FailsafeMonitor,
    GuardConfig,
    MissionWatchdog,
    battery_verdict,
    failsafe_text,
    mission_rejection_text,
)
from companion.flight.outcome import (
    EXIT_ABORTED,
    EXIT_OK,
    FINISH,
    FLY_ON,
    RETURN,
    FlightOutcome,
    OutcomeRules,
    VehicleView,
)
from companion.law.control import SpeedCommander
from companion.link.vehicle_state import VehicleState
from mission.errors import UserError

# --- configuration --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"on_stall": "land"}, "--on-stall must be one of hold, rtl, continue"),
        ({"on_end": "continue"}, "--on-end must be one of rtl, land, hold"),
        ({"battery_reserve_pct": -1.0}, "--battery-reserve must be a percentage in 0..100"),
        ({"battery_reserve_pct": 100.5}, "--battery-reserve must be a percentage in 0..100"),
        ({"battery_reserve_pct": math.nan}, "--battery-reserve must be a percentage in 0..100"),
        ({"stall_after_s": 0.0}, "--stall-timeout must be positive"),
    ],
)
def test_bad_guard_settings_are_user_errors(kwargs, words):
    with pytest.raises(UserError, match=words.replace(".", r"\.")):
        GuardConfig(**kwargs)


def test_the_reserve_bounds_themselves_are_accepted():
    assert GuardConfig(battery_reserve_pct=0.0).battery_reserve_pct == 0.0
    assert GuardConfig(battery_reserve_pct=100.0).battery_reserve_pct == 100.0


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["--on-stall", "loiter"], "--on-stall must be one of hold, rtl, continue, got 'loiter'"),
        (["--battery-reserve", "120"], "--battery-reserve must be a percentage in 0..100, got 120.0"),
        (["--battery-reserve", "-5"], "--battery-reserve must be a percentage in 0..100, got -5.0"),
    ],
)
def test_bad_flags_are_one_line_and_exit_2_before_anything_opens(tmp_path, args, words):
    log = tmp_path / "log"
    result = run_cli("fly", "--field", str(tmp_path / "no-field"), "--log", str(log), "--no-progress", *args)
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [f"overfomo fly: error: {words}"]
    assert "Traceback" not in result.stderr
    assert not log.exists()


# --- the mission-progress watchdog ----------------------------------------------------------------------


def test_watchdog_fires_once_after_the_stall_time_without_progress():
    dog = MissionWatchdog(stall_after_s=10.0, min_progress_m=1.0)
    assert dog.observe(100.0, 3, 40.0) is None
    assert dog.observe(105.0, 3, 40.3) is None  # 0.3 m: GNSS noise, no progress
    assert dog.observe(109.9, 3, 40.0) is None
    reason = dog.observe(110.0, 3, 40.2)
    assert reason is not None and "no mission progress for 10 s" in reason and "item 3" in reason
    assert dog.observe(120.0, 3, 40.2) is None  # once


def test_watchdog_counts_a_new_item_or_movement_along_the_path_as_progress():
    dog = MissionWatchdog(stall_after_s=10.0, min_progress_m=1.0)
    dog.observe(0.0, 3, 40.0)
    assert dog.observe(8.0, 3, 41.5) is None  # moved 1.5 m along
    assert dog.observe(17.0, 4, 41.5) is None  # a new item
    assert dog.observe(26.0, 4, 41.5) is None  # 9 s since the item
    assert dog.observe(27.0, 4, 41.5) is not None


def test_watchdog_noise_back_and_forth_is_no_progress():
    """Jitter around a hover never beats the farthest point reached by min_progress."""
    dog = MissionWatchdog(stall_after_s=10.0, min_progress_m=1.0)
    dog.observe(0.0, 2, 20.0)
    for t, along in ((2.0, 19.2), (4.0, 20.8), (6.0, 19.5), (8.0, 20.9)):
        assert dog.observe(t, 2, along) is None
    assert dog.observe(10.0, 2, 20.5) is not None


def test_watchdog_pause_restarts_its_clock():
    dog = MissionWatchdog(stall_after_s=10.0)
    dog.observe(0.0, 2, 20.0)
    dog.pause()  # the pilot took over for a while
    assert dog.observe(50.0, 2, 20.0) is None
    assert dog.observe(59.0, 2, 20.0) is None
    assert dog.observe(60.0, 2, 20.0) is not None


@pytest.mark.parametrize(
    "text",
    [
        "No valid mission available, loitering",
        "Mission rejected: Landing waypoint/pattern required.",
        "Mission rejected: Takeoff waypoint required.",
        "Geofence violation for waypoint 4",
    ],
)
def test_px4_feasibility_rejections_are_recognised(text):
    assert mission_rejection_text(text)


@pytest.mark.parametrize(
    "text", ["Mission finished, loitering", "Armed by external command", "Takeoff detected"]
)
def test_ordinary_mission_texts_are_no_rejection(text):
    assert not mission_rejection_text(text)


# --- failsafes ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "is_failsafe"),
    [
        ("Failsafe activated: RC loss, holding, returning in 5 s", True),
        ("Failsafe activated: no global position, landing", True),
        ("Radio Failsafe", True),  # ArduPilot
        ("Failsafe warning: RC loss", False),  # warns, changes nothing
        ("Failsafe cleared: RC loss resolved", False),
        ("Low battery level: 14 % remaining", False),
    ],
)
def test_failsafe_texts(text, is_failsafe):
    assert failsafe_text(text) is is_failsafe


def test_failsafe_monitor_from_the_heartbeat_then_the_words_and_it_stays():
    monitor = FailsafeMonitor()
    assert monitor.observe_status(mavlink.MAV_STATE_ACTIVE) is None and not monitor.active
    assert monitor.observe_status(mavlink.MAV_STATE_CRITICAL) == "the autopilot reports MAV_STATE_CRITICAL"
    assert monitor.observe_status(mavlink.MAV_STATE_CRITICAL) is None  # once
    # the STATUSTEXT says more: it replaces the state's name, once
    assert (
        monitor.observe_text("Failsafe activated: RC loss, returning")
        == "Failsafe activated: RC loss, returning"
    )
    assert monitor.observe_text("Failsafe activated: critical battery, returning") is None
    assert monitor.observe_status(mavlink.MAV_STATE_ACTIVE) is None
    assert monitor.active  # the companion cannot know when the autopilot is done with it


# --- the battery ----------------------------------------------------------------------------------------


def test_battery_trend_measures_the_rate_once_the_window_is_long_enough():
    trend = BatteryTrend(min_window_s=10.0)
    trend.observe(0.0, 90.0)
    trend.observe(5.0, 89.5)
    assert trend.rate_pct_per_s is None
    trend.observe(20.0, 88.0)
    assert trend.rate_pct_per_s == pytest.approx(0.1)
    assert trend.remaining_pct == 88.0


def test_battery_trend_starts_again_after_a_jump_of_the_estimate():
    trend = BatteryTrend(min_window_s=10.0, jump_pct=3.0)
    trend.observe(0.0, 90.0)
    trend.observe(20.0, 88.0)
    trend.observe(21.0, 30.0)  # the estimate dropped (a sagging pack, a new estimate): not consumption
    assert trend.rate_pct_per_s is None
    trend.observe(31.0, 29.0)
    assert trend.rate_pct_per_s == pytest.approx(0.1)


BATTERY = dict(low=2.0, high=4.0, return_speed_mps=3.0, reserve_pct=20.0)


def test_battery_enough_at_the_lowest_speed_sets_no_floor():
    # 0.1 %/s: 300 m at 2 m/s = 150 s = 15 %, home 60 m / 3 m/s = 2 %; 60 - 20 = 40 % available
    verdict = battery_verdict(
        remaining_pct=60.0, rate_pct_per_s=0.1, remaining_path_m=300.0, home_m=60.0, **BATTERY
    )
    assert verdict.floor is None and not verdict.return_now
    assert verdict.needed_pct == pytest.approx(17.0)


def test_battery_short_raises_the_floor_to_the_speed_that_keeps_the_reserve():
    # 36 - 20 = 16 % available, 2 % of it home: 14 % for 300 m at 0.1 %/s -> 140 s -> 2.14 m/s
    verdict = battery_verdict(
        remaining_pct=36.0, rate_pct_per_s=0.1, remaining_path_m=300.0, home_m=60.0, **BATTERY
    )
    assert not verdict.return_now
    assert verdict.floor == pytest.approx(300.0 / 140.0)
    remaining_at_floor = 36.0 - 0.1 * (300.0 / verdict.floor + 60.0 / 3.0)
    assert remaining_at_floor == pytest.approx(20.0)


def test_battery_that_even_the_top_speed_cannot_stretch_returns_now():
    # 28 - 20 = 8 %: 300 m at 4 m/s = 7.5 %, + 2 % home
    verdict = battery_verdict(
        remaining_pct=28.0, rate_pct_per_s=0.1, remaining_path_m=300.0, home_m=60.0, **BATTERY
    )
    assert verdict.return_now and verdict.floor is None
    assert "even at 4.0 m/s" in verdict.reason and "reserve of 20 %" in verdict.reason


def test_battery_at_the_reserve_returns_now_even_before_a_rate_is_known():
    verdict = battery_verdict(
        remaining_pct=20.0, rate_pct_per_s=None, remaining_path_m=10.0, home_m=5.0, **BATTERY
    )
    assert verdict.return_now and "at or below the reserve of 20 %" in verdict.reason
    unknown = battery_verdict(
        remaining_pct=50.0, rate_pct_per_s=None, remaining_path_m=1e6, home_m=5.0, **BATTERY
    )
    assert unknown == replace(unknown, floor=None, return_now=False)


# --- what the telemetry says ----------------------------------------------------------------------------


def test_vehicle_state_reads_the_autopilots_heartbeat_and_battery_only():
    state = VehicleState()
    state.on_heartbeat({"autopilot": mavlink.MAV_AUTOPILOT_PX4, "system_status": mavlink.MAV_STATE_CRITICAL})
    assert state.system_status == mavlink.MAV_STATE_CRITICAL
    # a ground station's or a camera's heartbeat (MAV_AUTOPILOT_INVALID) says nothing about the autopilot
    state.on_heartbeat(
        {"autopilot": mavlink.MAV_AUTOPILOT_INVALID, "system_status": mavlink.MAV_STATE_ACTIVE}
    )
    assert state.system_status == mavlink.MAV_STATE_CRITICAL
    state.on_battery_status({"battery_remaining": 57})
    state.on_battery_status({"battery_remaining": -1})  # unknown: keeps the last value
    assert state.battery_pct == 57.0
    state.on_status_text("No valid mission available, loitering")
    assert state.status_texts == ["No valid mission available, loitering"]


def test_a_halted_commander_sends_nothing_more():
    commander = SpeedCommander()
    commander.observe_mode("MISSION")
    assert commander.speed_to_send(3.5) == 3.5
    assert commander.halt("autopilot failsafe")
    assert not commander.halt("mission stalled")  # the first reason stays
    assert commander.speed_to_send(2.5) is None and not commander.adapting
    commander.observe_mode("LOITER")
    commander.observe_mode("MISSION")
    assert commander.speed_to_send(2.5) is None


# --- how the guards end a flight ------------------------------------------------------------------------

FLYING = VehicleView(
    connected=True,
    in_air=True,
    armed=True,
    mode="MISSION",
    reboot_pending=False,
    mission_started=True,
    mission_finished=False,
)


def test_end_of_a_mission_without_return_in_auto_mission_sends_the_end_action():
    """PX4 stays in AUTO.MISSION after the last item (mission_base.cpp): without an RTL / LAND item the
    companion must bring the vehicle back, not wait for a landing that never comes."""
    machine = FlightOutcome(OutcomeRules(auto_start=True, end_timeout_s=60.0))
    verdict = machine.step(replace(FLYING, mission_finished=True, mission_returns=False), 0.0)
    assert verdict.action == RETURN and verdict.reason == "mission finished"
    returning = replace(FLYING, mission_finished=True, mission_returns=False, mode="RETURN_TO_LAUNCH")
    assert machine.step(returning, 10.0).action == FLY_ON
    landed = machine.step(replace(returning, in_air=False, armed=False), 40.0)
    assert (landed.action, landed.outcome, landed.exit_code) == (FINISH, "mission complete", EXIT_OK)


def test_a_mission_that_returns_by_itself_is_left_to_the_autopilot():
    machine = FlightOutcome(OutcomeRules(auto_start=True))
    assert machine.step(replace(FLYING, mission_finished=True, mission_returns=True), 0.0).action == FLY_ON


def test_no_end_action_while_the_autopilot_is_in_a_failsafe():
    machine = FlightOutcome(OutcomeRules(auto_start=True))
    view = replace(FLYING, mission_finished=True, mission_returns=False, mode="HOLD", failsafe="RC loss")
    assert machine.step(view, 0.0).action == FLY_ON


def test_a_hold_ends_the_companions_flight():
    stalled = FlightOutcome(OutcomeRules(auto_start=True)).step(
        replace(FLYING, mode="HOLD", hold_reason="mission stalled: no progress"), 0.0
    )
    assert (stalled.action, stalled.exit_code) == (FINISH, EXIT_ABORTED)
    assert stalled.outcome == "mission stalled: no progress: the vehicle holds, the pilot has it"
    held_at_end = FlightOutcome(OutcomeRules(auto_start=True)).step(
        replace(FLYING, mode="HOLD", mission_finished=True, hold_reason="mission finished (--on-end hold)"),
        0.0,
    )
    assert (held_at_end.action, held_at_end.exit_code) == (FINISH, EXIT_OK)


def test_a_failsafe_return_says_why_it_ended():
    machine = FlightOutcome(OutcomeRules(auto_start=True))
    view = replace(FLYING, mode="RETURN_TO_LAUNCH", in_air=False, failsafe="Failsafe activated: RC loss")
    verdict = machine.step(view, 0.0)
    assert verdict.exit_code == EXIT_ABORTED
    assert verdict.outcome == (
        "the vehicle returned and landed before the mission's end (autopilot failsafe: Failsafe activated: RC loss)"
    )
