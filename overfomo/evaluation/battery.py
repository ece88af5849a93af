"""The battery the evaluation's vehicle flies a field with: sized so that the slowest flight of the field
(the ideal, or the law at nominal - q) has its survey, the way there and home and the guard's reserve,
and never smaller than a survey multicopter's. A field no such battery can fly is refused before any
flight, naming it: a sweep never fails in the middle on a battery return."""

from __future__ import annotations

import functools
import math
from pathlib import Path

from mission.errors import UserError
from sitl_bridge.autopilots.px4 import DEFAULT_BATTERY_MINUTES  # `overfomo sitl`'s, for both vehicles

MAX_BATTERY_MINUTES = 60.0  # beyond: no multicopter a crew flies a survey with
SURVEY_MARGIN = 1.25  # the predicted survey time's own error (corners, the law's slow frames)
OVERHEAD_S = 120.0  # take-off, climb, the way to the first waypoint and home, the landing
RESERVE = 0.3  # the companion's battery guard keeps 30 % by default


def slowest_speed(config) -> float:
    """The slowest any of a sweep's flights (overfomo.evaluation.specs.EvalConfig) may fly a field: the
    law's floor at the lowest nominal, or the ideal's speed."""
    slowest = min(config.speeds) - config.q
    return min(slowest, config.ideal_speed) if config.ideal else slowest


def battery_minutes_for(survey_s: float) -> float:
    """Minutes of battery for a survey of `survey_s` seconds (pure)."""
    needed = (SURVEY_MARGIN * survey_s + OVERHEAD_S) / 60.0 / (1.0 - RESERVE)
    return max(DEFAULT_BATTERY_MINUTES, float(math.ceil(needed)))


@functools.lru_cache(maxsize=64)  # a field's plan is made once a process, not once a flight
def field_battery_minutes(field_dir: Path, name: str, slowest_mps: float) -> float:
    """The battery for one field of the sweep, or a UserError naming it when none is big enough."""
    from mission.field import load_field_dir
    from mission.planning import plan_coverage

    field = load_field_dir(field_dir).field
    survey_s = plan_coverage(field, start=field.default_home).flight_time_s(slowest_mps)
    minutes = battery_minutes_for(survey_s)
    if minutes > MAX_BATTERY_MINUTES:
        raise UserError(
            f"field {name}: its survey at {slowest_mps:g} m/s takes about {survey_s / 60:.0f} min, which "
            f"with the way home and a {RESERVE:.0%} reserve needs a {minutes:.0f}-minute battery (more than "
            f"the {MAX_BATTERY_MINUTES:.0f} a survey multicopter has): split the field or fly it faster"
        )
    return minutes
