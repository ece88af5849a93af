"""The companion's decisions, free of I/O and clocks: what speed to fly and when to tell the autopilot.

Three small parts, each fed by the app with plain values (times are seconds of vehicle time):

- `SpeedPlanner` turns each frame's (cr, cl) into a target speed through the law, and owns the safety
  rules: targets stay within the law's band ([nominal - q, nominal + q], or up to nominal + headroom) and
  the vehicle's limits; a failed or overrun
  inference, or frames that stop for `stale_after_s`, bring the target back to the nominal speed; a
  flight-time budget can raise the speed floor.
- `SpeedCommander` decides when a DO_CHANGE_SPEED goes out: only while the vehicle flies AUTO.MISSION,
  only when the target moved by more than `min_step`, and again after every mode change, mission resume or
  reconnection (autopilots reset the cruise speed then); never after the mission has ended, and never
  after a guard (companion.flight.guards) stopped the adaptation.
- `budget_verdict` / `remaining_path_m`: will the rest of the path fit in the flight-time budget?
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from companion.law.g_law import band_top
from companion.law.speed_law import SpeedLaw
from mission.errors import UserError

MISSION_MODE = "MISSION"
RETURN_MODES = frozenset({"RETURN_TO_LAUNCH", "LAND"})


@dataclass(frozen=True, kw_only=True)
class SafetyLimits:
    """The envelope every commanded speed stays in, and how fast the companion gives up on bad input."""

    nominal: float
    q: float
    headroom: float | None = None  # the law's reach above the nominal (None: q; companion.law.g_law)
    vehicle_min_mps: float = 0.5  # an autopilot treats a tiny or zero cruise speed as "hover" or "default"
    vehicle_max_mps: float | None = None
    stale_after_s: float = 1.3  # frames (1 Hz) missing this long -> nominal (the promise: within 2 s)
    inference_budget_s: float = 0.9  # metrics later than this after the capture are an overrun (1 frame/s)
    min_step_mps: float = 0.05  # smaller changes are not worth a command
    max_flight_time_s: float | None = None
    budget_margin: float = 1.1  # turns and accelerations: the path takes longer than length / speed

    def __post_init__(self) -> None:
        if not (math.isfinite(self.nominal) and self.nominal > 0):
            raise UserError(f"nominal speed must be positive, got {self.nominal} m/s")
        if not (math.isfinite(self.q) and 0 <= self.q < self.nominal):
            raise UserError(f"q must be in [0, nominal speed {self.nominal}) m/s, got {self.q}")
        if self.headroom is not None and not (math.isfinite(self.headroom) and self.headroom >= 0):
            raise UserError(f"headroom must be >= 0 m/s, got {self.headroom}")
        if self.vehicle_max_mps is not None and self.vehicle_max_mps < self.nominal:
            raise UserError(
                f"the vehicle's top speed {self.vehicle_max_mps} m/s is below the nominal speed {self.nominal} m/s"
            )
        if self.max_flight_time_s is not None and not self.max_flight_time_s > 0:
            raise UserError(f"--max-flight-time must be positive, got {self.max_flight_time_s} s")

    @property
    def low(self) -> float:
        return max(self.nominal - self.q, self.vehicle_min_mps)

    @property
    def high(self) -> float:
        top = band_top(self.nominal, self.q, self.headroom)
        return top if self.vehicle_max_mps is None else min(top, self.vehicle_max_mps)


def clamp(value: float, low: float, high: float) -> float:
    return min(high, max(low, value))


# --- flight-time budget -------------------------------------------------------------------------------


@dataclass(frozen=True)
class BudgetVerdict:
    floor: float | None  # the lowest speed that still ends the mission in time (None: no constraint)
    required_mps: float  # average speed the rest of the path needs
    return_now: bool  # even the top speed cannot make it: return to launch


def budget_verdict(
    *, remaining_m: float, elapsed_s: float, max_flight_time_s: float, low: float, high: float, margin: float
) -> BudgetVerdict:
    """Raise the speed floor so that the rest of the path fits in the budget, or say it cannot."""
    time_left = max_flight_time_s - elapsed_s
    if remaining_m <= 0:
        return BudgetVerdict(floor=None, required_mps=0.0, return_now=False)
    if time_left <= 0:
        return BudgetVerdict(floor=high, required_mps=math.inf, return_now=True)
    required = margin * remaining_m / time_left
    if required > high:
        return BudgetVerdict(floor=high, required_mps=required, return_now=True)
    return BudgetVerdict(floor=required if required > low else None, required_mps=required, return_now=False)


def remaining_path_m(
    position: tuple[float, float],
    waypoints: list[tuple[float, float]],
    next_index: int,
    home: tuple[float, float] | None = None,
) -> float:
    """Length of the path still to fly, in a local metric frame: from here to the next waypoint, along the
    rest of them, and back home (the vehicle must come back within the budget too)."""
    next_index = max(0, min(next_index, len(waypoints)))
    legs = [position, *waypoints[next_index:]]
    if home is not None:
        legs.append(home)
    return sum(math.dist(a, b) for a, b in zip(legs, legs[1:], strict=False))


# --- the target speed ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class FrameDecision:
    target: float  # m/s, within the safety envelope
    G: float | None
    law_speed: float | None  # what the law alone asked for
    fallback: str | None  # why the target is the nominal speed instead of the law's, if it is


class SpeedPlanner:
    """The law plus the safety rules. Feed it every frame's outcome and a clock tick now and then."""

    def __init__(self, law: SpeedLaw, limits: SafetyLimits):
        self.law = law
        self.limits = limits
        self.floor: float | None = None
        self.target = self.clamped(limits.nominal)
        self.last_good_t: float | None = None
        self.stale = False

    def clamped(self, speed: float) -> float:
        low = self.limits.low if self.floor is None else max(self.limits.low, self.floor)
        return clamp(speed, min(low, self.limits.high), self.limits.high)

    def start(self, t: float) -> None:
        """Adaptation begins (the mission starts or resumes): from the nominal speed, with a fresh clock."""
        self.law.reset()
        self.last_good_t = t
        self.stale = False
        self.target = self.clamped(self.limits.nominal)

    def resume(self, t: float) -> None:
        """Adaptation resumes after a pause (the pilot held, the mode changed): the law keeps its memory, the
        frame watchdog starts counting again."""
        self.last_good_t = t
        self.stale = False

    def on_frame(
        self,
        t: float,
        cr: float | None,
        cl: float | None,
        *,
        failure: str | None = None,
        late_s: float | None = None,
    ) -> FrameDecision:
        """One frame's outcome: metrics, or the reason inference gave none. `late_s`: how much vehicle time
        passed from the capture to the metrics; beyond the inference budget they are too old to act on."""
        budget = self.limits.inference_budget_s
        if failure is None and late_s is not None and late_s > budget:
            failure = f"inference overran: {late_s * 1000:.0f} ms > {budget * 1000:.0f} ms after the capture"
        if failure is None and (cr is None or cl is None or not (math.isfinite(cr) and math.isfinite(cl))):
            failure = f"inference gave unusable metrics (cr={cr}, cl={cl})"
        if failure is not None:
            return self._fall_back(failure)
        try:
            G = float(self.law.G(cr, cl))
            law_speed = float(self.law.step(cr, cl))
        except ValueError as exc:
            return self._fall_back(f"the law refused the metrics: {exc}")
        # The watchdog counts from when the frame was acted on, not captured: on a vehicle that does not wait
        # (PX4, a real one) the next frame's metrics come a whole inference after its capture, and counted
        # from the capture a 1 Hz stream looked stopped whenever inference took more than 0.3 s of vehicle
        # time (PX4 SITL at speed factor 2, 180 ms a frame: a fallback every second, the law reset each time)
        self.last_good_t = t + (late_s if late_s is not None and late_s > 0 else 0.0)
        self.stale = False
        self.target = self.clamped(law_speed)
        return FrameDecision(target=self.target, G=G, law_speed=law_speed, fallback=None)

    def _fall_back(self, reason: str) -> FrameDecision:
        # The law's memory starts over from nominal: the next good frame adapts from there. Already at
        # nominal, the frame watchdog has nothing more to say until a good frame comes.
        self.stale = True
        self.law.reset()
        self.target = self.clamped(self.limits.nominal)
        return FrameDecision(target=self.target, G=None, law_speed=None, fallback=reason)

    def tick(self, now: float) -> str | None:
        """Call regularly; returns a reason (once) when frames have stopped and the target fell back."""
        if self.last_good_t is None or self.stale:
            return None
        if now - self.last_good_t >= self.limits.stale_after_s:
            self.stale = True
            self._fall_back("frames stopped")
            return f"no usable frame for {now - self.last_good_t:.1f} s: back to the nominal speed"
        return None

    def set_floor(self, floor: float | None) -> None:
        self.floor = floor
        self.target = self.clamped(self.target)


# --- when to command ------------------------------------------------------------------------------------


@dataclass
class SpeedCommander:
    """Decides when a DO_CHANGE_SPEED goes out. Tell it the vehicle's mode and what the autopilot acked."""

    min_step_mps: float = 0.05
    mode: str | None = None
    mission_finished: bool = False
    acked_speed: float | None = None  # the cruise speed the autopilot confirmed, None when unknown
    entered_mission: bool = False
    halted: str | None = None  # why a guard stopped the adaptation for good (a stall, a failsafe)
    events: list[str] = field(default_factory=list)

    @property
    def adapting(self) -> bool:
        return self.mode == MISSION_MODE and not self.mission_finished and self.halted is None

    def halt(self, reason: str) -> bool:
        """Stop adapting for the rest of the flight; False if it had already stopped for another reason."""
        if self.halted is not None:
            return False
        self.halted = reason
        return True

    def observe_mode(self, mode: str, name: str | None = None) -> str | None:
        """A new flight mode (MAVSDK's, and `name`, the autopilot's own where it differs: ArduPilot's AUTO):
        returns what it means for adaptation (for the log, in the autopilot's words), or None if no change."""
        previous, self.mode = self.mode, mode
        shown = name or ("AUTO.MISSION" if mode == MISSION_MODE else mode)
        if mode == previous:
            return None
        # Any mode change resets the autopilot's cruise speed: what it acked before no longer holds.
        self.acked_speed = None
        if self.mission_finished:
            return f"mode {shown} after the mission's end"
        if mode == MISSION_MODE:
            first, self.entered_mission = not self.entered_mission, True
            return f"{shown}: adapting the speed" if first else f"{shown} again: re-sending the speed"
        if previous == MISSION_MODE:
            if mode in RETURN_MODES:
                return f"mode {shown}: adaptation stopped"
            return f"mode {shown}: pilot took over or mission paused; adaptation paused"
        return f"mode {shown}"

    def observe_mission_finished(self) -> str | None:
        if self.mission_finished:
            return None
        self.mission_finished = True
        return "mission finished: adaptation stopped"

    def observe_link_restored(self) -> None:
        # The autopilot may have rebooted or missed commands: whatever it acked is unknown now.
        self.acked_speed = None

    def speed_to_send(self, target: float) -> float | None:
        if not self.adapting:
            return None
        target = round(target, 2)
        if self.acked_speed is None or abs(target - self.acked_speed) > self.min_step_mps:
            return target
        return None

    def acknowledged(self, speed: float) -> None:
        self.acked_speed = speed

    def refused(self) -> None:
        self.acked_speed = None
