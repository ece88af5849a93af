"""The terminal display of a flight: a tqdm bar over the mission's items with the live numbers beside it
(speed, commanded speed, cr, cl, frames) and one line per event above it. Everything goes to stderr."""

from __future__ import annotations

import sys


def format_status(record: dict, *, frames: int, dropped: int = 0) -> str:
    """One frame's numbers, short enough for a status line."""

    def num(key: str, fmt: str) -> str:
        value = record.get(key)
        return "-" if value is None else format(value, fmt)

    parts = [
        f"{num('speed', '.1f')} m/s",
        f"cmd {num('speed_cmd', '.2f')}",
        f"cr {num('cr', '.2f')}",
        f"cl {num('cl', '.2f')}",
        f"G {num('G', '+.2f')}",
        f"{frames} frames" + (f" ({dropped} dropped)" if dropped else ""),
        str(record.get("mode") or "-"),
    ]
    if record.get("fallback"):
        parts.append("FALLBACK")
    return " | ".join(parts)


class FlightDisplay:
    """Mission progress bar + status postfix + event lines, via tqdm on stderr."""

    def __init__(self, *, stream=None, enabled: bool = True):
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.frames = 0
        self._bar = None

    def start(self, total: int) -> None:
        if not self.enabled:
            return
        from tqdm import tqdm

        self._bar = tqdm(
            total=total,
            desc="mission",
            unit="item",
            file=self.stream,
            dynamic_ncols=True,
            bar_format="{desc} {n_fmt}/{total_fmt} |{bar:20}| {elapsed}{postfix}",
        )

    def mission(self, current: int, total: int) -> None:
        if self._bar is not None:
            if total and self._bar.total != total:
                self._bar.total = total
            self._bar.n = min(current, self._bar.total or current)
            self._bar.refresh()

    def frame(self, record: dict, *, dropped: int = 0) -> None:
        self.frames += 1
        if self._bar is not None:
            self._bar.set_postfix_str(format_status(record, frames=self.frames, dropped=dropped))

    def event(self, kind: str, message: str) -> None:
        if not self.enabled:
            return
        line = f"[{kind}] {message}"
        if self._bar is not None:
            self._bar.write(line, file=self.stream)
        else:
            print(line, file=self.stream, flush=True)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None
