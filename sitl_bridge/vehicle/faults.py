"""Injected faults (`overfomo sitl --fault ...`), as a pure schedule over simulated time.

    rc-loss@T          an RC link is present from boot and lost at T s (PX4's RC-loss failsafe follows)
    battery@T:PCT      at T s the battery drops to PCT % remaining (PX4's battery failsafe follows)
    gps-loss@T:S       no GPS from T to T + S s (dead reckoning, then PX4's position-loss failsafe)

T is simulated seconds since the bridge started.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mission.errors import UserError

RC_LOSS, BATTERY, GPS_LOSS = "rc-loss", "battery", "gps-loss"
FAULT_SYNTAX = "rc-loss@T, battery@T:PCT or gps-loss@T:SECONDS"


@dataclass(frozen=True)
class Fault:
    kind: str  # RC_LOSS | BATTERY | GPS_LOSS
    at_s: float
    value: float = 0.0  # BATTERY: percent remaining; GPS_LOSS: seconds without GPS


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        return math.nan
    return value


def parse_fault(text: str) -> Fault:
    """One `--fault` spec; a one-line UserError if it is not one."""
    kind, _, timing = text.strip().partition("@")
    at, _, rest = timing.partition(":")
    kind = kind.lower()
    at_s = _number(at)
    bad = UserError(f"--fault must look like {FAULT_SYNTAX} (T in simulated seconds), got {text!r}")
    if not (math.isfinite(at_s) and at_s >= 0):
        raise bad
    if kind == RC_LOSS:
        if rest:
            raise bad
        return Fault(RC_LOSS, at_s)
    value = _number(rest)
    if kind == BATTERY and math.isfinite(value) and 0 <= value <= 100:
        return Fault(BATTERY, at_s, value)
    if kind == GPS_LOSS and math.isfinite(value) and value > 0:
        return Fault(GPS_LOSS, at_s, value)
    raise bad


class FaultSchedule:
    """What the faults mean at a simulated time: RC present, GPS present, battery drops due."""

    def __init__(self, faults: tuple[Fault, ...] = ()):
        self.faults = tuple(sorted(faults, key=lambda f: f.at_s))
        self._battery_done: set[int] = set()

    @property
    def has_rc(self) -> bool:
        """An RC link exists only to be lost: without an rc-loss fault the vehicle has none (COM_RC_IN_MODE 4)."""
        return any(f.kind == RC_LOSS for f in self.faults)

    def rc_present(self, t: float) -> bool | None:
        """True / False while an RC link exists; None when there is none."""
        if not self.has_rc:
            return None
        return all(t < f.at_s for f in self.faults if f.kind == RC_LOSS)

    def gps_present(self, t: float) -> bool:
        return not any(f.at_s <= t < f.at_s + f.value for f in self.faults if f.kind == GPS_LOSS)

    def battery_drops(self, t: float) -> list[float]:
        """Battery faults due at `t` (each once): the remaining fractions to drop to."""
        due = []
        for index, fault in enumerate(self.faults):
            if fault.kind == BATTERY and fault.at_s <= t and index not in self._battery_done:
                self._battery_done.add(index)
                due.append(fault.value / 100.0)
        return due
