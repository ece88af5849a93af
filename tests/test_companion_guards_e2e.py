"""End-to-end: the companion's guards (companion.flight.guards) against the real SITL bridge in lockstep, one flight
per fault, each ending in the documented action with the flight log saying so:

- stall: PX4's feasibility check rejects the mission (MIS_TKO_LAND_REQ 2: a landing item required, the
  survey ends in RTL): "Mission rejected", AUTO.MISSION only hovers; the companion holds (--on-stall hold);
- stall by the watchdog: a 120 s hold at a waypoint, no progress for --stall-timeout 8 s; --on-stall rtl;
- end of mission in AUTO.MISSION: a mission without RTL / LAND, PX4 loiters after its last item; the
  companion sends RTL (--on-end rtl) and the flight completes;
- battery: at 25 % left (battery@T:25) with a 30 % reserve the companion returns to launch;
- RC loss: PX4's failsafe (hold, then RTL, HEARTBEAT MAV_STATE_CRITICAL); the companion stops adapting and
  sends nothing more.

Small field, the tiny excess-green model (conftest.py's field_dir and model), lockstep: each flight takes
seconds of flying (the start-up, loading the model and connecting, takes the most).
"""

from __future__ import annotations

import asyncio
from pathlib import Path

import pytest
from sitl_fixtures import lockstep_sitl, planned_survey

from companion.flight.app import EXIT_ABORTED, EXIT_OK, fly
from companion.flight.guards import GuardConfig
from companion.log.flight_log import read_flight_log

pytestmark = pytest.mark.slow  # every test here flies

NOMINAL = 3.0


def fly_against_bridge(
    workdir: Path,
    field_dir: Path,
    model: Path,
    name: str,
    *,
    px4: str = "main",
    faults: tuple[str, ...] = (),
    params: dict[str, float] | None = None,
    guards: GuardConfig | None = None,
    mission: Path | None = None,
    timeout_s: float = 150.0,
):
    """One flight of the real companion against the real bridge (lockstep, in a thread of this process)."""
    log_dir = workdir / name
    with lockstep_sitl(field_dir, px4=px4, faults=faults, params=params) as sitl:
        config = sitl.fly_config(
            field=None if mission is not None else field_dir,
            mission=mission,
            model=model,
            log_dir=log_dir,
            nominal=NOMINAL,
            end_timeout_s=60.0,
            guards=guards or GuardConfig(),
        )
        result = asyncio.run(asyncio.wait_for(fly(config), timeout_s))
    log = read_flight_log(log_dir)
    assert log.problems == [], log.problems  # readable, whole
    return result, log


def kinds(log) -> list[str]:
    return [e["kind"] for e in log.events]


def first(log, kind: str) -> dict:
    return next(e for e in log.events if e["kind"] == kind)


def kinds_after(log, kind: str) -> list[str]:
    """The kinds of the events logged after the first `kind` (the log is in the order things happened)."""
    found = kinds(log)
    return found[found.index(kind) + 1 :]


def vehicle_said(log, words: str) -> bool:
    return any(e["kind"] == "vehicle" and words in e["message"] for e in log.events)


def test_a_mission_the_autopilot_rejects_is_a_stall_and_the_companion_holds(workdir, field_dir, model):
    result, log = fly_against_bridge(
        workdir, field_dir, model, "rejected", px4="1.14", params={"MIS_TKO_LAND_REQ": 2}
    )
    assert vehicle_said(log, "Mission rejected: Landing waypoint")  # STATUSTEXT: 50 characters
    stall = first(log, "stall")
    assert stall["action"] == "hold"
    assert "the autopilot rejected the mission: Mission rejected" in stall["message"]
    assert first(log, "hold")["message"].startswith("hold: mission stalled")
    assert result.exit_code == EXIT_ABORTED
    assert result.outcome.endswith("the vehicle holds, the pilot has it")
    assert "speed_sent" not in kinds_after(log, "stall")


@pytest.fixture(scope="module")
def mission_without_return(workdir, field_dir) -> Path:
    """The survey less its final RTL item."""
    from dataclasses import replace

    from pymavlink.dialects.v20 import common as mavlink

    from mission.formats import write_mission

    mission = planned_survey(field_dir, nominal=NOMINAL)
    assert mission.items[-1].command == mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH
    return write_mission(replace(mission, items=mission.items[:-1]), workdir / "no-return.plan")


def test_a_mission_ending_in_auto_mission_gets_the_end_action(
    workdir, field_dir, model, mission_without_return
):
    result, log = fly_against_bridge(
        workdir, field_dir, model, "end-in-mission", px4="1.15", mission=mission_without_return
    )
    assert vehicle_said(log, "Mission finished, loitering")
    kinds_in_order = kinds(log)
    finished = kinds_in_order.index("mission_finished")
    modes = [e["mode"] for e in log.events[:finished] if e["kind"] == "mode"]
    assert modes[-1] == "MISSION"  # PX4 stays in AUTO.MISSION after the last item
    assert kinds_in_order.index("rtl") > finished
    assert first(log, "rtl")["message"] == "return to launch: mission finished"
    assert (result.exit_code, result.outcome) == (EXIT_OK, "mission complete"), result.outcome
    assert "stall" not in kinds(log)


@pytest.fixture(scope="module")
def mission_with_a_long_hold(workdir, field_dir) -> Path:
    """The survey with a 120 s hold at its second waypoint: in AUTO.MISSION, and no progress."""
    from dataclasses import replace

    from pymavlink.dialects.v20 import common as mavlink

    from mission.formats import write_mission

    mission = planned_survey(field_dir, nominal=NOMINAL)
    waypoints = [i for i, item in enumerate(mission.items) if item.command == mavlink.MAV_CMD_NAV_WAYPOINT]
    items = list(mission.items)
    items[waypoints[1]] = replace(items[waypoints[1]], param1=120.0)
    return write_mission(replace(mission, items=items), workdir / "long-hold.plan")


def test_no_progress_for_the_stall_timeout_is_a_stall_and_rtl(
    workdir, field_dir, model, mission_with_a_long_hold
):
    result, log = fly_against_bridge(
        workdir,
        field_dir,
        model,
        "no-progress",
        mission=mission_with_a_long_hold,
        guards=GuardConfig(on_stall="rtl", stall_after_s=8.0),
    )
    stall = first(log, "stall")
    assert stall["action"] == "rtl"
    assert stall["reason"].startswith("no mission progress for 8 s in AUTO.MISSION")
    assert first(log, "rtl")["message"] == f"return to launch: mission stalled: {stall['reason']}"
    assert "speed_sent" not in kinds_after(log, "stall")
    assert result.exit_code == EXIT_ABORTED
    assert result.outcome == (
        f"the vehicle returned and landed before the mission's end (mission stalled: {stall['reason']})"
    )


def test_battery_below_the_reserve_returns_to_launch(workdir, field_dir, model):
    result, log = fly_against_bridge(
        workdir,
        field_dir,
        model,
        "battery",
        faults=("battery@12:25",),
        guards=GuardConfig(battery_reserve_pct=30.0),
    )
    battery = first(log, "battery_rtl")
    # the first BATTERY_STATUS after the drop: 25 %, or a percent less as the battery drains on
    assert 24.0 <= battery["battery_pct"] <= 25.0
    assert (
        f"battery {battery['battery_pct']:.0f} % left, at or below the reserve of 30 %" in battery["message"]
    )
    assert first(log, "rtl")["message"] == "return to launch: battery reserve 30 %"
    assert result.exit_code == EXIT_ABORTED
    assert result.outcome == "the vehicle returned and landed before the mission's end (battery reserve 30 %)"
    assert "speed_sent" not in kinds_after(log, "battery_rtl")


def test_rc_loss_failsafe_stops_the_adaptation_and_the_companion_commands_nothing(workdir, field_dir, model):
    result, log = fly_against_bridge(workdir, field_dir, model, "rc-loss", faults=("rc-loss@12",))
    failsafe = first(log, "failsafe")
    assert "no more speed or mode commands" in failsafe["message"]
    assert vehicle_said(log, "Failsafe activated: RC loss")
    # Events carry the vehicle time of the latest position heard; in lockstep the frame at the next whole
    # second can be in flight while the failsafe's words arrive: from the frame after it on, nothing is sent.
    later_frames = [f for f in log.frames if f["t"] >= failsafe["t"] + 1.0]
    assert later_frames, "the flight ended at the failsafe: nothing shows the companion kept quiet"
    assert not any(f.get("sent") for f in later_frames)
    assert not any(f.get("adapting") for f in later_frames)
    assert not {"speed_sent", "rtl", "hold", "land"} & set(kinds_after(log, "failsafe"))
    after = kinds(log).index("failsafe")
    modes = [e["mode"] for e in log.events[after:] if e["kind"] == "mode"]
    assert "RETURN_TO_LAUNCH" in modes  # the autopilot's own action, after its hold
    assert result.exit_code == EXIT_ABORTED
    assert result.outcome.startswith(
        "the vehicle returned and landed before the mission's end (autopilot failsafe:"
    )


@pytest.mark.parametrize("px4", ["1.14", "1.15", "main"])
def test_an_ordinary_survey_completes_on_every_px4_profile(workdir, field_dir, model, px4):
    """The companion's ordinary flight (the planned survey ending in RTL, no fault) on each PX4 behaviour
    profile: adapts from the first waypoint, commands speeds, and ends with the vehicle landed, no guard
    firing."""
    result, log = fly_against_bridge(workdir, field_dir, model, f"ordinary-{px4}", px4=px4)
    assert (result.exit_code, result.outcome) == (EXIT_OK, "mission complete"), result.outcome
    found = kinds(log)
    assert "survey" in found and "mission_finished" in found and "speed_sent" in found
    assert not {"stall", "failsafe", "battery", "command_withheld"} & set(found), found
    assert any(f["adapting"] for f in log.frames)
