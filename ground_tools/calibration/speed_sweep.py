"""Measuring cl against speed: each frame blurred as at each speed (or blur length), segmented, and its
(cr, cl) recorded; the input of the law's calibration (ground_tools.calibration.key_points)."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence, Sized
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from companion.law.g_law import check_speeds
from ground_tools.calibration.key_points import CalibrationError
from mission.motion_blur import blur_length_px, motion_blur
from mission.progress import ProgressCallback, no_progress


@dataclass(frozen=True, kw_only=True)
class SpeedSweep:
    """Per speed: the blur length and every frame's (cr, cl)."""

    speeds: tuple[float, ...]
    blur_px: tuple[float, ...]
    cr: np.ndarray  # (speeds, frames)
    cl: np.ndarray  # (speeds, frames)
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def cl_by_speed(self) -> dict[float, float]:
        return {s: float(v) for s, v in zip(self.speeds, self.cl.mean(axis=1), strict=True)}

    @property
    def frames_where_cl_falls(self) -> float:
        """Share of frames whose cl is lower at every faster speed (the property the law relies on)."""
        if len(self.speeds) < 2:
            return 1.0
        return float(np.mean(np.all(np.diff(self.cl, axis=0) < 0, axis=0)))

    def frames_with_cr(self, min_cr: float) -> SpeedSweep:
        """The frames whose sharpest view (the first speed's) has at least `min_cr` vegetation: the frames
        where the law's confidence term decides, without the near-bare ones whose few plant pixels drag the
        mean cl down."""
        keep = self.cr[0] >= min_cr
        if not keep.any():
            raise CalibrationError(
                f"no frame has a coverage ratio of at least {min_cr:g} (the highest is {self.cr[0].max():.3f}); "
                "lower --min-cr or use more vegetated fields"
            )
        return SpeedSweep(
            speeds=self.speeds,
            blur_px=self.blur_px,
            cr=self.cr[:, keep],
            cl=self.cl[:, keep],
            extra=dict(self.extra),
        )

    def table(self) -> list[dict[str, float]]:
        return [
            {
                "speed_mps": s,
                "blur_px": b,
                "cl_mean": float(cl.mean()),
                "cl_std": float(cl.std()),
                "cr_mean": float(cr.mean()),
            }
            for s, b, cl, cr in zip(self.speeds, self.blur_px, self.cl, self.cr, strict=True)
        ]


def sweep_speeds(
    segmenter: Any,
    frames: Iterable[np.ndarray],
    speeds: Sequence[float],
    *,
    blur: Callable[[np.ndarray, float], np.ndarray] = motion_blur,
    blur_length: Callable[[float], float] = blur_length_px,
    metrics: Callable[[np.ndarray], tuple[float, float]] | None = None,
    progress: ProgressCallback = no_progress,
) -> SpeedSweep:
    """Blur each frame as at each speed, segment it, and record its (cr, cl).

    Without `metrics`, a segmenter's own `.metrics(rgb)` gives (cr, cl) exactly as the companion computes
    them in flight (companion.perception.segmenter.Segmenter may run it at a reduced resolution); else
    `metrics(segmenter.probabilities(rgb))` (default `companion.perception.segmenter.frame_metrics`).
    `progress` hears of each frame measured (task "measuring cl")."""
    if metrics is None and callable(getattr(segmenter, "metrics", None)):
        measure = segmenter.metrics
    else:
        if metrics is None:
            from companion.perception.segmenter import frame_metrics as metrics

        def measure(rgb: np.ndarray) -> tuple[float, float]:
            return metrics(segmenter.probabilities(rgb))

    speed_list = tuple(float(s) for s in speeds)
    if not speed_list:
        raise CalibrationError("no speeds to measure at")
    if any(not (math.isfinite(s) and s > 0) for s in speed_list):
        raise CalibrationError(f"speeds must be positive numbers of m/s, got {list(speed_list)}")
    lengths = tuple(float(blur_length(s)) for s in speed_list)
    cr_rows: list[list[float]] = [[] for _ in speed_list]
    cl_rows: list[list[float]] = [[] for _ in speed_list]
    total = len(frames) if isinstance(frames, Sized) else None
    progress("measuring cl", 0, total)
    for done, frame in enumerate(frames, start=1):
        for index, length in enumerate(lengths):
            cr, cl = measure(blur(frame, length))
            cr_rows[index].append(float(cr))
            cl_rows[index].append(float(cl))
        progress("measuring cl", done, total)
    if not cl_rows[0]:
        raise CalibrationError("no frames to measure cl on")
    return SpeedSweep(speeds=speed_list, blur_px=lengths, cr=np.array(cr_rows), cl=np.array(cl_rows))


def measure_cl_by_speed(
    segmenter: Any,
    frames: Iterable[np.ndarray],
    speeds: Sequence[float],
    blur: Callable[[np.ndarray, float], np.ndarray] = motion_blur,
    *,
    blur_length: Callable[[float], float] = blur_length_px,
    metrics: Callable[[np.ndarray], tuple[float, float]] | None = None,
) -> dict[float, float]:
    """Mean frame cl at each speed's blur: the input of `calibrate_key_points`."""
    return sweep_speeds(
        segmenter, list(frames), speeds, blur=blur, blur_length=blur_length, metrics=metrics
    ).cl_by_speed


def measure_cl_by_blur(
    segmenter: Any,
    frames: Iterable[np.ndarray],
    lengths_px: Sequence[float],
    blur: Callable[[np.ndarray, float], np.ndarray] = motion_blur,
    *,
    metrics: Callable[[np.ndarray], tuple[float, float]] | None = None,
) -> dict[float, float]:
    """Mean frame cl at each blur length (px), e.g. DESIGN.md's table over 1, 3, ..., 11 px."""
    lengths = [float(length) for length in lengths_px]
    if any(not (math.isfinite(length) and length >= 1) for length in lengths):
        raise CalibrationError(f"blur lengths must be at least 1 px, got {lengths}")
    # Speeds here are just labels: the identity blur-length function makes each "speed" its own length.
    sweep = sweep_speeds(
        segmenter, list(frames), lengths, blur=blur, blur_length=lambda length: length, metrics=metrics
    )
    return sweep.cl_by_speed


def calibration_speeds(nominal: float, q: float, *, steps: int = 2) -> tuple[float, ...]:
    """Speeds from nominal - q to nominal + q: `steps` intervals on each side of the nominal."""
    nominal, q = check_speeds(nominal, q)
    if q == 0:
        return (nominal,)
    return tuple(round(nominal + q * k / steps, 9) for k in range(-steps, steps + 1))
