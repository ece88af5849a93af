"""Calibration maths: the model's probabilities (temperature scaling, expected calibration error) and the
law's cl key points (DESIGN.md, "The key points assume a model whose confidence means something").

Pure numpy; torch tensors are accepted wherever arrays are (they are converted). Logits and probabilities
carry their classes on axis 1: (N, C) or (N, C, H, W); `class_axis` says otherwise (e.g. -1 for H x W x C).

Law calibration in one paragraph: the break-point of g2 (where G's confidence term changes sign) is the
mean cl the model shows at the blur of the nominal speed; g2 reaches -1 at the cl seen at the blur of
nominal + q and +1 at the cl seen at nominal - q. A model's cl spans only a few hundredths over that band,
so w1 (which hands the frame to the vegetation term g1) is narrowed around the break-point: far from it the
confidence decides (a frame as blurred as at nominal + q slows the drone, one as sharp as at nominal - q
speeds it up, whatever its vegetation); near it, at the speed the user asked for, the vegetation decides.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from companion.speed_law import KeyPoints, LawConfigError, check_speeds, g_value
from mission.errors import UserError
from mission.motion_blur import blur_length_px, motion_blur

log = logging.getLogger(__name__)

DEFAULT_MAX_PIXELS = 200_000
TEMPERATURE_BOUNDS = (0.05, 20.0)


class CalibrationError(UserError, ValueError):
    """Measurements that cannot calibrate anything (a UserError, and a ValueError for library use)."""


# --- probabilities --------------------------------------------------------------------------------------


def _as_numpy(array: Any) -> np.ndarray:
    if hasattr(array, "detach"):  # a torch tensor, without importing torch
        array = array.detach().cpu().numpy()
    return np.asarray(array)


def softmax(logits: Any, axis: int = 1) -> np.ndarray:
    z = _as_numpy(logits).astype(np.float64)
    z = z - z.max(axis=axis, keepdims=True)
    np.exp(z, out=z)
    z /= z.sum(axis=axis, keepdims=True)
    return z


def apply_temperature(logits: Any, temperature: float, *, class_axis: int = 1) -> np.ndarray:
    """Softmax of logits / T, float32, same layout as the logits."""
    if not (math.isfinite(temperature) and temperature > 0):
        raise CalibrationError(f"temperature must be a positive number, got {temperature!r}")
    return softmax(_as_numpy(logits).astype(np.float64) / temperature, axis=class_axis).astype(np.float32)


def _pixels(
    scores: Any, labels: Any, *, class_axis: int, max_pixels: int | None, seed: int, ignore_index: int | None
) -> tuple[np.ndarray, np.ndarray]:
    """Scores as (M, C) rows with their labels, ignored labels dropped, subsampled deterministically."""
    scores = _as_numpy(scores)
    labels = _as_numpy(labels)
    if scores.ndim < 2:
        raise CalibrationError(f"scores need a class axis, got shape {scores.shape}")
    moved = np.moveaxis(scores, class_axis, -1)
    classes = moved.shape[-1]
    if moved.shape[:-1] != labels.shape:
        raise CalibrationError(
            f"labels of shape {labels.shape} do not match scores of shape {scores.shape} (classes on axis {class_axis})"
        )
    rows = moved.reshape(-1, classes)
    flat_labels = labels.reshape(-1).astype(np.int64)
    keep = np.ones(flat_labels.shape, dtype=bool) if ignore_index is None else flat_labels != ignore_index
    index = np.flatnonzero(keep)
    if index.size == 0:
        raise CalibrationError("no labelled pixels to calibrate on")
    if np.any((flat_labels[index] < 0) | (flat_labels[index] >= classes)):
        raise CalibrationError(f"labels must be class indices in [0, {classes - 1}]")
    if max_pixels is not None and index.size > max_pixels:
        index = np.sort(np.random.default_rng(seed).choice(index, size=max_pixels, replace=False))
    return rows[index].astype(np.float64), flat_labels[index]


def sample_pixels(
    scores: Any, labels: Any, count: int, *, class_axis: int = 0, seed: int = 0, ignore_index: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Up to `count` (scores row, label) pairs of one frame, deterministically: collect these per frame and
    concatenate, instead of stacking whole frames, to fit a temperature on many frames in little memory.
    Defaults to one frame's C x H x W logits (`Segmenter.logits`) with its H x W labels."""
    return _pixels(scores, labels, class_axis=class_axis, max_pixels=count, seed=seed, ignore_index=ignore_index)


def negative_log_likelihood(rows: np.ndarray, labels: np.ndarray, temperature: float) -> float:
    """Mean NLL of (M, C) logits at temperature T."""
    z = rows / temperature
    z_max = z.max(axis=1, keepdims=True)
    log_norm = np.log(np.exp(z - z_max).sum(axis=1)) + z_max[:, 0]
    return float(np.mean(log_norm - z[np.arange(len(labels)), labels]))


def golden_section_minimum(func: Callable[[float], float], lo: float, hi: float, *, tol: float = 1e-5) -> float:
    """Minimum of a unimodal function on [lo, hi]; deterministic, about log(range / tol) / 0.48 evaluations."""
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    a, b = lo, hi
    c, d = b - ratio * (b - a), a + ratio * (b - a)
    fc, fd = func(c), func(d)
    while b - a > tol:
        if fc <= fd:
            b, d, fd = d, c, fc
            c = b - ratio * (b - a)
            fc = func(c)
        else:
            a, c, fc = c, d, fd
            d = a + ratio * (b - a)
            fd = func(d)
    return (a + b) / 2.0


def fit_temperature(
    logits: Any,
    labels: Any,
    *,
    class_axis: int = 1,
    bounds: tuple[float, float] = TEMPERATURE_BOUNDS,
    max_pixels: int | None = DEFAULT_MAX_PIXELS,
    seed: int = 0,
    ignore_index: int | None = None,
) -> float:
    """The temperature T minimising the NLL of softmax(logits / T): a golden-section search on log T.
    NLL is convex in 1 / T, so it is unimodal in log T and the search finds the global minimum in bounds."""
    rows, flat_labels = _pixels(logits, labels, class_axis=class_axis, max_pixels=max_pixels, seed=seed,
                                ignore_index=ignore_index)
    if not np.all(np.isfinite(rows)):
        raise CalibrationError("logits contain NaN or infinite values")
    log_t = golden_section_minimum(
        lambda t: negative_log_likelihood(rows, flat_labels, math.exp(t)),
        math.log(bounds[0]), math.log(bounds[1]), tol=1e-4,
    )
    temperature = math.exp(log_t)
    if min(abs(log_t - math.log(bounds[0])), abs(log_t - math.log(bounds[1]))) < 1e-3:
        log.warning("fitted temperature %.3g lies at the edge of its search range %s", temperature, bounds)
    return temperature


@dataclass(frozen=True, kw_only=True)
class ReliabilityBins:
    """Per confidence bin: count, mean confidence, accuracy (NaN where empty)."""

    edges: np.ndarray
    counts: np.ndarray
    confidence: np.ndarray
    accuracy: np.ndarray

    @property
    def ece(self) -> float:
        total = self.counts.sum()
        used = self.counts > 0
        return float(np.sum(self.counts[used] / total * np.abs(self.accuracy[used] - self.confidence[used])))


def reliability_bins(
    probs: Any,
    labels: Any,
    *,
    bins: int = 15,
    class_axis: int = 1,
    max_pixels: int | None = None,
    seed: int = 0,
    ignore_index: int | None = None,
) -> ReliabilityBins:
    if bins < 1:
        raise CalibrationError(f"need at least one bin, got {bins}")
    rows, flat_labels = _pixels(probs, labels, class_axis=class_axis, max_pixels=max_pixels, seed=seed,
                                ignore_index=ignore_index)
    confidence = rows.max(axis=1)
    correct = (rows.argmax(axis=1) == flat_labels).astype(np.float64)
    edges = np.linspace(0.0, 1.0, bins + 1)
    # Bins are (lo, hi], the first one [0, hi]: a confidence of exactly 1 falls in the last bin.
    which = np.clip(np.searchsorted(edges, confidence, side="left") - 1, 0, bins - 1)
    counts = np.bincount(which, minlength=bins).astype(np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_conf = np.bincount(which, weights=confidence, minlength=bins) / counts
        accuracy = np.bincount(which, weights=correct, minlength=bins) / counts
    return ReliabilityBins(edges=edges, counts=counts, confidence=mean_conf, accuracy=accuracy)


def expected_calibration_error(
    probs: Any,
    labels: Any,
    bins: int = 15,
    *,
    class_axis: int = 1,
    max_pixels: int | None = None,
    seed: int = 0,
    ignore_index: int | None = None,
) -> float:
    """Top-label ECE: sum over equal-width confidence bins of (share of pixels) x |accuracy - confidence|."""
    return reliability_bins(probs, labels, bins=bins, class_axis=class_axis, max_pixels=max_pixels, seed=seed,
                            ignore_index=ignore_index).ece


# --- the law's key points -------------------------------------------------------------------------------


def _check_cl_by_speed(cl_by_speed: Mapping[float, float]) -> tuple[np.ndarray, np.ndarray]:
    if not cl_by_speed:
        raise CalibrationError("no cl measurements to calibrate the law with")
    try:
        pairs = sorted((float(s), float(c)) for s, c in cl_by_speed.items())
    except (TypeError, ValueError):
        raise CalibrationError("cl measurements must map speeds (m/s) to mean cl values") from None
    speeds = np.array([s for s, _ in pairs])
    cls = np.array([c for _, c in pairs])
    if not (np.all(np.isfinite(speeds)) and np.all(np.isfinite(cls))):
        raise CalibrationError(f"cl measurements contain NaN or infinite values: {dict(pairs)}")
    if np.any(cls < 0) or np.any(cls > 1):
        raise CalibrationError(f"cl values must lie in [0, 1], got {cls.tolist()}")
    return speeds, cls


def cl_at_speed(cl_by_speed: Mapping[float, float], speed: float) -> float:
    """Mean cl at a speed, linear between the measured speeds; no extrapolation."""
    speeds, cls = _check_cl_by_speed(cl_by_speed)
    tolerance = 1e-9
    if speed < speeds[0] - tolerance or speed > speeds[-1] + tolerance:
        raise CalibrationError(
            f"no cl measured near {speed:g} m/s: measurements span {speeds[0]:g} to {speeds[-1]:g} m/s; "
            "measure at nominal - q, nominal and nominal + q"
        )
    return float(np.interp(speed, speeds, cls))


def calibrate_key_points(
    cl_by_speed: Mapping[float, float],
    *,
    nominal: float,
    q: float,
    base: KeyPoints | None = None,
    cr_points: tuple[float, float, float] | None = None,
    w1_fraction: float = 0.5,
    min_step: float = 1e-4,
    blur_length: Callable[[float], float] = blur_length_px,
) -> KeyPoints:
    """cl key points from the model's mean cl measured at several speeds (their blur).

    cl_lo = cl at nominal + q (g2 = -1), cl_mid = cl at nominal (g2 = 0), cl_hi = cl at nominal - q (+1).
    The cr points are `cr_points`, else `base`'s (the paper's by default). w1 is centred on cl_mid with a
    half-width of `w1_fraction` times the nearer end's distance, so that it has vanished well before either
    end: a frame whose cl is nearer an end than that is steered by its confidence alone (see the module doc).
    """
    nominal, q = check_speeds(nominal, q)
    if q <= 0:
        raise CalibrationError("law calibration needs q > 0: the band nominal +/- q sets the cl end points")
    if not (math.isfinite(w1_fraction) and 0 < w1_fraction <= 1):
        raise CalibrationError(f"w1 fraction must be in (0, 1], got {w1_fraction!r}")
    base = base if base is not None else KeyPoints.paper()
    fast, mid, slow = (cl_at_speed(cl_by_speed, s) for s in (nominal + q, nominal, nominal - q))
    if not (mid - fast >= min_step and slow - mid >= min_step):
        blur = [float(blur_length(s)) for s in (nominal - q, nominal, nominal + q)]
        measured = (
            f"mean cl {slow:.4f} at {nominal - q:g} m/s (blur {blur[0]:g} px), {mid:.4f} at {nominal:g} m/s "
            f"({blur[1]:g} px), {fast:.4f} at {nominal + q:g} m/s ({blur[2]:g} px)"
        )
        if blur[0] >= blur[1] or blur[1] >= blur[2]:
            raise CalibrationError(
                f"the blur does not grow across {nominal - q:g}..{nominal + q:g} m/s ({measured}); "
                "choose a nominal speed and q whose band lies where blur grows with speed"
            )
        raise CalibrationError(
            f"the model's confidence does not fall with blur: {measured}; it must decrease with speed by at "
            f"least {min_step:g} per step. Calibrate the model (temperature scaling), train it longer, or widen q"
        )
    half_width = w1_fraction * min(mid - fast, slow - mid)
    try:
        return KeyPoints(
            cr_points=cr_points if cr_points is not None else base.cr_points,
            cl_points=(fast, mid, slow),
            w1_centre=mid,
            w1_half_width=half_width,
        )
    except LawConfigError as exc:
        raise CalibrationError(f"calibrated key points are unusable: {exc}") from None


def band_edge_g(
    key_points: KeyPoints, cl_by_speed: Mapping[float, float], *, nominal: float, q: float, cr: float = 0.25
) -> dict[str, float]:
    """G for a frame of cover `cr` showing the mean cl of nominal + q, nominal and nominal - q.
    A calibrated law must give G < 0 at nominal + q and G > 0 at nominal - q on a vegetated frame."""
    return {
        "fast": g_value(cr, cl_at_speed(cl_by_speed, nominal + q), key_points),
        "nominal": g_value(cr, cl_at_speed(cl_by_speed, nominal), key_points),
        "slow": g_value(cr, cl_at_speed(cl_by_speed, nominal - q), key_points),
    }


# --- measuring cl against speed -------------------------------------------------------------------------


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
        return SpeedSweep(speeds=self.speeds, blur_px=self.blur_px, cr=self.cr[:, keep], cl=self.cl[:, keep],
                          extra=dict(self.extra))

    def table(self) -> list[dict[str, float]]:
        return [
            {"speed_mps": s, "blur_px": b, "cl_mean": float(cl.mean()), "cl_std": float(cl.std()),
             "cr_mean": float(cr.mean())}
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
    progress: Callable[[Iterable], Iterable] | None = None,
) -> SpeedSweep:
    """Blur each frame as at each speed, segment it, and record its (cr, cl).

    Without `metrics`, a segmenter's own `.metrics(rgb)` gives (cr, cl) exactly as the companion computes
    them in flight (companion.perception.Segmenter may run it at a reduced resolution); else
    `metrics(segmenter.probabilities(rgb))` (default `companion.perception.frame_metrics`).
    `progress` wraps the frame iterator (e.g. tqdm)."""
    if metrics is None and callable(getattr(segmenter, "metrics", None)):
        measure = segmenter.metrics
    else:
        if metrics is None:
            from companion.perception import frame_metrics as metrics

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
    iterator = frames if progress is None else progress(frames)
    for frame in iterator:
        for index, length in enumerate(lengths):
            cr, cl = measure(blur(frame, length))
            cr_rows[index].append(float(cr))
            cl_rows[index].append(float(cl))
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
    return sweep_speeds(segmenter, list(frames), speeds, blur=blur, blur_length=blur_length,
                        metrics=metrics).cl_by_speed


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
    sweep = sweep_speeds(segmenter, list(frames), lengths, blur=blur, blur_length=lambda length: length,
                         metrics=metrics)
    return sweep.cl_by_speed


def calibration_speeds(nominal: float, q: float, *, steps: int = 2) -> tuple[float, ...]:
    """Speeds from nominal - q to nominal + q: `steps` intervals on each side of the nominal."""
    nominal, q = check_speeds(nominal, q)
    if q == 0:
        return (nominal,)
    return tuple(round(nominal + q * k / steps, 9) for k in range(-steps, steps + 1))
