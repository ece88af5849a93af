"""The companion's guards for real vehicles, as pure decisions: no I/O, no clock of their own (times are
seconds of vehicle time), so each rule is tested directly. companion.flight.vehicle_watch feeds them telemetry and
acts.

- `MissionWatchdog`: AUTO.MISSION with no new item and no movement along the path for `stall_after_s`.
- `mission_rejection_text`: a STATUSTEXT saying the autopilot will not fly the mission (PX4's feasibility
  check: "Mission rejected: ...", "Geofence violation for waypoint N", "No valid mission available").
- `FailsafeMonitor`: HEARTBEAT.system_status MAV_STATE_CRITICAL / EMERGENCY or a failsafe STATUSTEXT; from
  then on the companion never fights the autopilot (no speed, no mode commands).
- `BatteryTrend` and `battery_verdict`: does the battery left, less the reserve, carry the rest of the path
  and the way home at the commanded speeds? Raise the speed floor so it does, or return now.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pymavlink.dialects.v20 import common as mavlink

from mission.errors import UserError

HOLD, RTL, CONTINUE, LAND = "hold", "rtl", "continue", "land"
STALL_ACTIONS = (HOLD, RTL, CONTINUE)  # --on-stall
END_ACTIONS = (RTL, LAND, HOLD)  # --on-end: a mission that ends without RTL / LAND, flown with --auto-start


@dataclass(frozen=True, kw_only=True)
class GuardConfig:
    on_stall: str = HOLD
    stall_after_s: float = 30.0  # AUTO.MISSION without progress this long is a stall
    min_progress_m: float = 1.0  # movement along the path smaller than this is no progress
    on_end: str = RTL
    battery_reserve_pct: float | None = 20.0  # None: no battery guard

    def __post_init__(self) -> None:
        if self.on_stall not in STALL_ACTIONS:
            raise UserError(f"--on-stall must be one of {', '.join(STALL_ACTIONS)}, got {self.on_stall!r}")
        if self.on_end not in END_ACTIONS:
            raise UserError(f"--on-end must be one of {', '.join(END_ACTIONS)}, got {self.on_end!r}")
        if not (math.isfinite(self.stall_after_s) and self.stall_after_s > 0):
            raise UserError(f"--stall-timeout must be positive, got {self.stall_after_s} s")
        reserve = self.battery_reserve_pct
        if reserve is not None and not (math.isfinite(reserve) and 0 <= reserve <= 100):
            raise UserError(f"--battery-reserve must be a percentage in 0..100, got {reserve}")


# --- the mission-progress watchdog ----------------------------------------------------------------------


class MissionWatchdog:
    """Feed it `observe(t, seq, along_m)` while the vehicle flies AUTO.MISSION (`pause()` when it does not):
    returns a reason, once, when neither the mission item nor the distance flown along the path moved for
    `stall_after_s`."""

    def __init__(self, stall_after_s: float, min_progress_m: float = 1.0):
        self.stall_after_s, self.min_progress_m = stall_after_s, min_progress_m
        self._since: float | None = None  # vehicle time of the last progress
        self._seq: int | None = None
        self._along: float | None = None
        self.fired = False

    def pause(self) -> None:
        """Out of AUTO.MISSION (the pilot, a pause): the clock starts again when the mission does."""
        self._since = None

    def observe(self, t: float, seq: int, along_m: float, mode_name: str = "AUTO.MISSION") -> str | None:
        if self.fired:
            return None
        if self._since is None or self._seq is None or self._along is None:
            self._since, self._seq, self._along = t, seq, along_m
            return None
        # Progress is a new item or a new farthest point along the path: GNSS noise around a hover is none.
        if seq != self._seq or along_m >= self._along + self.min_progress_m:
            self._since, self._seq, self._along = t, seq, along_m
            return None
        if t - self._since >= self.stall_after_s:
            self.fired = True
            return (
                f"no mission progress for {self.stall_after_s:g} s in {mode_name} "
                f"(item {seq}, {along_m:.0f} m along the path)"
            )
        return None


def along_path_m(remaining_m: float, total_m: float) -> float:
    """How far along the path the vehicle is, from what is left of it."""
    return max(0.0, total_m - remaining_m)


MISSION_REJECTIONS = (
    "no valid mission",
    "mission rejected",
    "geofence violation for waypoint",
    "mission invalid",
)


def mission_rejection_text(text: str) -> bool:
    """A STATUSTEXT saying the autopilot will not fly the stored mission (PX4's feasibility checker,
    navigator/MissionFeasibility; mission_base.cpp: "No valid mission available, loitering")."""
    lowered = text.lower()
    return any(words in lowered for words in MISSION_REJECTIONS)


# --- failsafes -----------------------------------------------------------------------------------------

CRITICAL_STATES = frozenset({mavlink.MAV_STATE_CRITICAL, mavlink.MAV_STATE_EMERGENCY})
# What PX4's commander says when a failsafe acts (failsafe.cpp, "Failsafe activated: ..."), and ArduPilot's
# "... Failsafe" lines; a "Failsafe warning" only warns and changes nothing.
FAILSAFE_WORDS = ("failsafe activated", "failsafe:", " failsafe")


def failsafe_text(text: str) -> bool:
    lowered = text.lower()
    if "failsafe warning" in lowered or "failsafe cleared" in lowered:
        return False
    return lowered.startswith("failsafe") or any(words in lowered for words in FAILSAFE_WORDS)


class FailsafeMonitor:
    """Whether the autopilot is (or was, this flight) in a failsafe. Once it was, it stays so: the companion
    does not know when the autopilot is done with it, and must not fight it."""

    def __init__(self) -> None:
        self.reason: str | None = None

    @property
    def active(self) -> bool:
        return self.reason is not None

    def observe_status(self, system_status: int) -> str | None:
        """HEARTBEAT.system_status; returns the reason when a failsafe starts."""
        if self.reason is None and system_status in CRITICAL_STATES:
            self.reason = f"the autopilot reports {mavlink.enums['MAV_STATE'][system_status].name}"
            return self.reason
        return None

    def observe_text(self, text: str) -> str | None:
        """A STATUSTEXT; returns the reason when it starts a failsafe."""
        if failsafe_text(text):
            if self.reason is None or self.reason.startswith("the autopilot reports"):
                self.reason = text.strip()  # the words say more than MAV_STATE does
                return self.reason
        return None


# --- the battery ---------------------------------------------------------------------------------------


class BatteryTrend:
    """The measured consumption rate (% per second) from (vehicle time, remaining %) samples in flight. A
    step down of more than `jump_pct` between two samples is a new estimate of the charge, not consumption:
    the trend starts again from it."""

    def __init__(self, min_window_s: float = 10.0, jump_pct: float = 3.0):
        self.min_window_s, self.jump_pct = min_window_s, jump_pct
        self._base: tuple[float, float] | None = None
        self._last: tuple[float, float] | None = None

    def observe(self, t: float, remaining_pct: float) -> None:
        if not math.isfinite(remaining_pct):
            return
        if self._last is not None and (
            t < self._last[0] or abs(self._last[1] - remaining_pct) > self.jump_pct
        ):
            self._base = None
        if self._base is None:
            self._base = (t, remaining_pct)
        self._last = (t, remaining_pct)

    @property
    def remaining_pct(self) -> float | None:
        return None if self._last is None else self._last[1]

    @property
    def rate_pct_per_s(self) -> float | None:
        """None until the samples span `min_window_s`."""
        if self._base is None or self._last is None or self._last[0] - self._base[0] < self.min_window_s:
            return None
        return max(0.0, (self._base[1] - self._last[1]) / (self._last[0] - self._base[0]))


@dataclass(frozen=True)
class BatteryVerdict:
    floor: float | None  # the lowest speed whose flight still keeps the reserve (None: no constraint)
    needed_pct: float | None  # what the rest of the path and the way home take at the slowest speed
    return_now: bool
    reason: str = ""


def battery_verdict(
    *,
    remaining_pct: float,
    reserve_pct: float,
    rate_pct_per_s: float | None,
    remaining_path_m: float,
    home_m: float,
    low: float,
    high: float,
    return_speed_mps: float,
) -> BatteryVerdict:
    """A multicopter draws about the same power at survey speeds, so the energy the rest takes is time times
    the measured rate: (path / v + home / return speed) * rate. Flying faster saves energy; below the reserve,
    or when even the top speed cannot keep it, the vehicle returns now."""
    available = remaining_pct - reserve_pct
    if available <= 0:
        return BatteryVerdict(
            floor=None,
            needed_pct=None,
            return_now=True,
            reason=f"battery {remaining_pct:.0f} % left, at or below the reserve of {reserve_pct:.0f} %",
        )
    if rate_pct_per_s is None or rate_pct_per_s <= 0:
        return BatteryVerdict(floor=None, needed_pct=None, return_now=False)
    home_pct = rate_pct_per_s * home_m / max(return_speed_mps, 0.1)
    needed_low = rate_pct_per_s * remaining_path_m / low + home_pct
    if needed_low <= available:
        return BatteryVerdict(floor=None, needed_pct=needed_low, return_now=False)
    path_budget = available - home_pct
    floor = rate_pct_per_s * remaining_path_m / path_budget if path_budget > 0 else math.inf
    if floor > high:
        needed_high = rate_pct_per_s * remaining_path_m / high + home_pct
        return BatteryVerdict(
            floor=None,
            needed_pct=needed_high,
            return_now=True,
            reason=f"battery {remaining_pct:.0f} % left: the rest of the path and the way home need "
            f"{needed_high:.0f} % even at {high:.1f} m/s, which would break the reserve of {reserve_pct:.0f} %",
        )
    return BatteryVerdict(floor=floor, needed_pct=needed_low, return_now=False)
