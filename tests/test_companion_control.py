import math

import pytest

from companion.law.control import (
    SafetyLimits,
    SpeedCommander,
    SpeedPlanner,
    budget_verdict,
    remaining_path_m,
)
from companion.law.speed_law import ConstantLaw, OverFomoLaw
from mission.errors import UserError

BARE = (0.02, 0.9)  # sparse, confident: the paper's law speeds up
LUSH = (0.38, 0.8)  # lush, confident: slows down


def planner(nominal=3.0, q=1.0, **limits):
    return SpeedPlanner(OverFomoLaw(nominal, q), SafetyLimits(nominal=nominal, q=q, **limits))


def test_targets_stay_in_the_envelope_and_follow_the_law():
    p = planner()
    p.start(0.0)
    speeds = [p.on_frame(float(i), *BARE).target for i in range(1, 6)]
    assert speeds == sorted(speeds) and speeds[-1] == 4.0
    speeds = [p.on_frame(float(i), *LUSH).target for i in range(6, 14)]
    assert speeds == sorted(speeds, reverse=True) and speeds[-1] == 2.0
    assert all(2.0 <= s <= 4.0 for s in speeds)


def test_vehicle_limits_narrow_the_envelope():
    p = planner(vehicle_max_mps=3.5)
    p.start(0.0)
    assert max(p.on_frame(float(i), *BARE).target for i in range(10)) == 3.5
    with pytest.raises(UserError, match="below the nominal"):
        SafetyLimits(nominal=3.0, q=1.0, vehicle_max_mps=2.5)


def test_a_law_with_headroom_reaches_it_and_the_vehicle_limit_still_wins():
    law = OverFomoLaw(3.0, 1.0, headroom=2.0)
    p = SpeedPlanner(law, SafetyLimits(nominal=3.0, q=1.0, headroom=law.headroom))
    p.start(0.0)
    assert max(p.on_frame(float(i), *BARE).target for i in range(1, 6)) == 5.0
    capped = SpeedPlanner(law, SafetyLimits(nominal=3.0, q=1.0, headroom=2.0, vehicle_max_mps=4.5))
    capped.start(0.0)
    assert max(capped.on_frame(float(i), *BARE).target for i in range(1, 6)) == 4.5
    with pytest.raises(UserError, match="headroom must be"):
        SafetyLimits(nominal=3.0, q=1.0, headroom=-1.0)


def test_failure_and_overrun_fall_back_to_nominal_and_restart_the_law():
    p = planner()
    p.start(0.0)
    for i in range(3):
        p.on_frame(float(i), *BARE)
    assert p.target > 3.0
    decision = p.on_frame(4.0, None, None, failure="RuntimeError: boom")
    assert decision.target == 3.0 and decision.fallback == "RuntimeError: boom" and decision.G is None
    p.on_frame(5.0, *BARE)
    decision = p.on_frame(6.0, *BARE, late_s=1.4)
    assert decision.target == 3.0 and "overran" in decision.fallback
    assert p.on_frame(7.0, float("nan"), 0.9).fallback
    # after a fallback the law starts again from nominal
    first = p.on_frame(8.0, *BARE)
    assert first.fallback is None and first.target == pytest.approx(3.0 + first.G)


def test_frames_that_stop_bring_nominal_within_two_seconds_once():
    p = planner()
    p.start(0.0)
    p.on_frame(1.0, *BARE)
    p.on_frame(2.0, *BARE)
    assert p.tick(3.0) is None
    reason = p.tick(3.6)
    assert reason and p.target == 3.0
    assert p.tick(4.0) is None  # said once
    p.on_frame(5.0, *LUSH)
    assert not p.stale


def test_frames_acted_on_late_keep_the_watchdog_quiet_while_they_keep_coming():
    # PX4 does not wait: each frame's metrics come `late_s` of vehicle time after its capture (0.36 s at
    # speed factor 2 with 180 ms of inference). Counted from the capture, the next frame looked 1.36 s away.
    p = planner()
    p.start(0.0)
    for k in range(1, 6):
        decision = p.on_frame(float(k), *LUSH, late_s=0.36)
        assert decision.fallback is None
        assert p.tick(k + 1.35) is None  # the next frame's capture + 0.35: not stopped
    assert p.tick(5.36 + 1.31) is not None  # frames that really stop still bring nominal


def test_floor_raises_targets():
    p = planner()
    p.start(0.0)
    p.set_floor(3.6)
    assert p.on_frame(1.0, *LUSH).target == 3.6
    assert p.on_frame(2.0, None, None, failure="x").target == 3.6


def test_constant_law_never_moves():
    p = SpeedPlanner(ConstantLaw(4.0), SafetyLimits(nominal=4.0, q=0.0))
    p.start(0.0)
    assert {p.on_frame(float(i), *BARE).target for i in range(5)} == {4.0}


def test_budget_verdict():
    fine = budget_verdict(remaining_m=100, elapsed_s=0, max_flight_time_s=100, low=2, high=4, margin=1.0)
    assert fine.floor is None and not fine.return_now
    tight = budget_verdict(remaining_m=300, elapsed_s=0, max_flight_time_s=100, low=2, high=4, margin=1.0)
    assert tight.floor == pytest.approx(3.0) and not tight.return_now
    hopeless = budget_verdict(remaining_m=500, elapsed_s=0, max_flight_time_s=100, low=2, high=4, margin=1.0)
    assert hopeless.return_now
    late = budget_verdict(remaining_m=10, elapsed_s=120, max_flight_time_s=100, low=2, high=4, margin=1.0)
    assert late.return_now
    done = budget_verdict(remaining_m=0, elapsed_s=120, max_flight_time_s=100, low=2, high=4, margin=1.0)
    assert not done.return_now


def test_remaining_path():
    wps = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)]
    assert remaining_path_m((5.0, 0.0), wps, 1) == pytest.approx(15.0)
    assert remaining_path_m((5.0, 0.0), wps, 1, home=(0.0, 0.0)) == pytest.approx(15.0 + math.hypot(10, 10))
    assert remaining_path_m((10.0, 10.0), wps, 3) == 0.0


def test_commander_sends_only_in_mission_and_on_real_changes():
    c = SpeedCommander(min_step_mps=0.05)
    c.observe_mode("TAKEOFF")
    assert c.speed_to_send(3.0) is None
    assert "adapting" in c.observe_mode("MISSION")
    assert c.speed_to_send(3.0) == 3.0  # the first one always goes out
    c.acknowledged(3.0)
    assert c.speed_to_send(3.03) is None
    assert c.speed_to_send(3.2) == 3.2
    c.refused()
    assert c.speed_to_send(3.0) == 3.0  # unknown -> send
    c.acknowledged(3.0)


def test_commander_resends_after_mode_change_and_reconnect():
    c = SpeedCommander()
    c.observe_mode("MISSION")
    c.acknowledged(3.4)
    assert "pilot took over" in c.observe_mode("POSCTL")
    assert c.speed_to_send(3.4) is None
    assert "again" in c.observe_mode("MISSION")
    assert c.speed_to_send(3.4) == 3.4
    c.acknowledged(3.4)
    c.observe_link_restored()
    assert c.speed_to_send(3.4) == 3.4
    assert c.observe_mode("MISSION") is None


def test_commander_stops_on_rtl_and_mission_end():
    c = SpeedCommander()
    c.observe_mode("MISSION")
    assert "stopped" in c.observe_mode("RETURN_TO_LAUNCH")
    assert c.speed_to_send(3.0) is None
    c.observe_mode("MISSION")
    assert c.observe_mission_finished()
    assert c.speed_to_send(2.0) is None
    assert c.observe_mission_finished() is None


def test_resume_after_a_pause_restarts_the_watchdog_but_keeps_the_law():
    p = planner()
    p.start(0.0)
    speed = p.on_frame(1.0, *BARE).target
    p.resume(10.0)  # the pilot held for 9 s: no frames were expected meanwhile
    assert p.tick(10.5) is None and p.target == speed
    assert p.on_frame(11.0, *BARE).target > speed
