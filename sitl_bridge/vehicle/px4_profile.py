"""PX4 behaviour profiles: where PX4 v1.14, v1.15 and main (2026-03) differ in what a companion can see.

Everything else the bridge does is the same for all three (end of mission, DO_CHANGE_SPEED, the mission
protocol, feasibility, battery and failsafes, braking: see docs/sitl_bridge.md, "PX4 profiles").
"""

from __future__ import annotations

from dataclasses import dataclass

from mission.errors import UserError


@dataclass(frozen=True, kw_only=True)
class Px4Profile:
    name: str  # as given to `--px4`
    version: tuple[int, int, int]  # what AUTOPILOT_VERSION reports
    # v1.15 (navigator/mission.cpp, "mission resume" rework): resuming a mission replays the last
    # DO_CHANGE_SPEED item before the current one. v1.14 resumes at MPC_XY_CRUISE.
    resume_replays_speed: bool
    # MISSION_CURRENT's mission_state / mission_mode extensions are filled in from v1.16 (main) on;
    # v1.14 / v1.15 leave them 0 (MISSION_STATE_UNKNOWN).
    mission_current_has_state: bool


PROFILES: dict[str, Px4Profile] = {
    "1.14": Px4Profile(
        name="1.14", version=(1, 14, 0), resume_replays_speed=False, mission_current_has_state=False
    ),
    "1.15": Px4Profile(
        name="1.15", version=(1, 15, 0), resume_replays_speed=True, mission_current_has_state=False
    ),
    "main": Px4Profile(
        name="main", version=(1, 16, 0), resume_replays_speed=True, mission_current_has_state=True
    ),
}
DEFAULT_PROFILE = PROFILES["main"]


def parse_px4_version(text: str) -> Px4Profile:
    """'1.14' | '1.15' | 'main' -> its profile (a one-line UserError otherwise)."""
    profile = PROFILES.get(text.strip().lower())
    if profile is None:
        raise UserError(f"--px4 must be one of {', '.join(PROFILES)}, got {text!r}")
    return profile
