"""Simulated time against wall time: real time, a speed-up factor, or lockstep with the camera client.

The simulation advances in fixed steps of simulated time, so a mission's simulated duration does not
depend on the mode; the mode only decides how many steps are due at a wall-clock instant. In lockstep the
simulation also stops after each camera frame until the client acknowledges it (the caller asks
`SimClock.pause` / `resume`); between frames it runs at up to `speedup` (default 50) times real time.
If the host cannot keep up, simulated time falls behind instead of bursting to catch up.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass


class ClockMode(enum.Enum):
    REALTIME = "realtime"
    SPEEDUP = "speedup"
    LOCKSTEP = "lockstep"


DEFAULT_LOCKSTEP_SPEEDUP = 50.0
MAX_CATCH_UP_WALL_S = 0.25  # never run more than this much wall time's worth of steps in one go


@dataclass
class SimClock:
    mode: ClockMode = ClockMode.REALTIME
    speedup: float = 1.0
    _wall_anchor: float | None = None
    _sim_anchor: float = 0.0
    paused: bool = False

    def __post_init__(self) -> None:
        if self.mode == ClockMode.REALTIME:
            self.speedup = 1.0
        if not self.speedup > 0:
            raise ValueError(f"speed-up must be positive, got {self.speedup}")

    @property
    def rate(self) -> float:
        return self.speedup

    def start(self, wall_now: float, sim_now: float = 0.0) -> None:
        self._wall_anchor, self._sim_anchor = wall_now, sim_now

    def due(self, wall_now: float, sim_now: float) -> float:
        """The simulated time the simulation should have reached by `wall_now` (never before `sim_now`)."""
        if self._wall_anchor is None:
            self.start(wall_now, sim_now)
        if self.paused:
            return sim_now
        target = self._sim_anchor + (wall_now - self._wall_anchor) * self.rate
        limit = sim_now + MAX_CATCH_UP_WALL_S * self.rate
        if target > limit:  # fell behind: let simulated time slip rather than burst
            self.start(wall_now - MAX_CATCH_UP_WALL_S, sim_now)
            target = limit
        return max(sim_now, target)

    def pause(self) -> None:
        self.paused = True

    def resume(self, wall_now: float, sim_now: float) -> None:
        self.paused = False
        self.start(wall_now, sim_now)
