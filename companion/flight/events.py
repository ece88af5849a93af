"""A flight's events (mode changes, fallbacks, failsafes, errors): kept for the result, logged, shown on the
progress display and appended to the flight log, all from one call."""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any

log = logging.getLogger(__name__)

WARNING_EVENTS = frozenset(
    {
        "fallback",
        "speed_refused",
        "error",
        "inference_error",
        "autopilot_restarted",
        "link_lost",
        "camera_lost",
        "vehicle_rebooted",
        "rtl",
        "budget_rtl",
        "start_failed",
        "rtl_refused",
        "resume_failed",
        "log_error",
        "camera_ended",
        "camera_gone",
        "stall",  # companion.flight.guards
        "failsafe",
        "battery_rtl",
        "command_withheld",
        "hold_refused",
        "land_refused",
    }
)


class FlightEvents:
    """Call it with (kind, message, **extra). `clock` gives the vehicle time to stamp events with; the
    writer (companion.log.flight_log.FlightLogWriter) is attached once the log exists."""

    def __init__(self, *, clock: Callable[[], float | None] = lambda: None, progress=None):
        self.clock = clock
        self.progress = progress
        self.writer = None
        self.records: list[dict] = []

    def __call__(self, kind: str, message: str, **extra: Any) -> None:
        t = self.clock()
        self.records.append({"t": t, "kind": kind, "message": message, **extra})
        if self.progress is None:
            log.log(logging.WARNING if kind in WARNING_EVENTS else logging.INFO, "%s", message)
        else:
            self.progress.event(kind, message)
        if self.writer is not None:
            try:
                self.writer.event(kind, message, t=t, **extra)
            except OSError as exc:  # a full disk must not take the flight down
                log.warning("could not log event: %s", exc)
