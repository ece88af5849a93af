"""Calibration of the model's probabilities: temperature scaling and the expected calibration error, with
its reliability bins.

Pure numpy; torch tensors are accepted wherever arrays are (they are converted). Logits and probabilities
carry their classes on axis 1: (N, C) or (N, C, H, W); `class_axis` says otherwise (e.g. -1 for H x W x C).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ground_tools.calibration.key_points import CalibrationError

log = logging.getLogger(__name__)

DEFAULT_MAX_PIXELS = 200_000
TEMPERATURE_BOUNDS = (0.05, 20.0)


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
    scores: Any,
    labels: Any,
    count: int,
    *,
    class_axis: int = 0,
    seed: int = 0,
    ignore_index: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Up to `count` (scores row, label) pairs of one frame, deterministically: collect these per frame and
    concatenate, instead of stacking whole frames, to fit a temperature on many frames in little memory.
    Defaults to one frame's C x H x W logits (`Segmenter.logits`) with its H x W labels."""
    return _pixels(
        scores, labels, class_axis=class_axis, max_pixels=count, seed=seed, ignore_index=ignore_index
    )


def negative_log_likelihood(rows: np.ndarray, labels: np.ndarray, temperature: float) -> float:
    """Mean NLL of (M, C) logits at temperature T."""
    z = rows / temperature
    z_max = z.max(axis=1, keepdims=True)
    log_norm = np.log(np.exp(z - z_max).sum(axis=1)) + z_max[:, 0]
    return float(np.mean(log_norm - z[np.arange(len(labels)), labels]))


def golden_section_minimum(
    func: Callable[[float], float], lo: float, hi: float, *, tol: float = 1e-5
) -> float:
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
    rows, flat_labels = _pixels(
        logits, labels, class_axis=class_axis, max_pixels=max_pixels, seed=seed, ignore_index=ignore_index
    )
    if not np.all(np.isfinite(rows)):
        raise CalibrationError("logits contain NaN or infinite values")
    log_t = golden_section_minimum(
        lambda t: negative_log_likelihood(rows, flat_labels, math.exp(t)),
        math.log(bounds[0]),
        math.log(bounds[1]),
        tol=1e-4,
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
    rows, flat_labels = _pixels(
        probs, labels, class_axis=class_axis, max_pixels=max_pixels, seed=seed, ignore_index=ignore_index
    )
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
    return reliability_bins(
        probs,
        labels,
        bins=bins,
        class_axis=class_axis,
        max_pixels=max_pixels,
        seed=seed,
        ignore_index=ignore_index,
    ).ece
