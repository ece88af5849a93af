"""Temperature scaling of an exported model, fitted on held-out frames at several motion-blur lengths, so
that its confidence tracks its accuracy at the blur it meets in flight (DESIGN.md, "The key points assume a
model whose confidence means something"). The fitted temperature goes into NAME.json, where the onboard
Segmenter applies it.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ground_tools.training.data import LabelledRaster
from mission.errors import UserError
from mission.motion_blur import motion_blur

logger = logging.getLogger(__name__)

FIT_BLUR_PX = (1.0, 3.0, 5.0, 7.0, 9.0, 11.0)
FRAME_HW = (480, 640)  # the default camera's frame


@dataclass(frozen=True, kw_only=True)
class TemperatureFit:
    temperature: float
    ece_before: float
    ece_after: float
    nll_before: float
    nll_after: float
    frames: int
    blur_px: tuple[float, ...]
    pixels: int


def cut_frames(
    rasters: Iterable[LabelledRaster],
    *,
    frame_hw: tuple[int, int] = FRAME_HW,
    max_frames: int = 24,
    min_cover: float = 0.0,
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Non-overlapping camera-sized (image, labels) frames from rasters, spread evenly, at most max_frames;
    frames whose vegetation cover is below min_cover are skipped."""
    height, width = frame_hw
    frames = []
    for raster in rasters:
        rows, cols = raster.labels.shape
        for y in range(0, rows - height + 1, height):
            for x in range(0, cols - width + 1, width):
                labels = raster.labels[y : y + height, x : x + width]
                if (labels > 0).mean() >= min_cover:
                    frames.append((raster.image[y : y + height, x : x + width], labels))
    if not frames:
        raise UserError(f"no {width} x {height} px frame fits in the given rasters; use larger fields")
    if len(frames) > max_frames:
        frames = [frames[i] for i in np.linspace(0, len(frames) - 1, max_frames).round().astype(int)]
    return frames


def sample_logits(
    segmenter,
    frames: Sequence[tuple[np.ndarray, np.ndarray]],
    blur_px: Sequence[float],
    *,
    pixels_per_frame: int = 4000,
    seed: int = 0,
) -> tuple[np.ndarray, np.ndarray]:
    """(N x 3 logits, N labels) at random pixels of every frame blurred by every length."""
    rng = np.random.default_rng(seed)
    logit_rows, label_rows = [], []
    for image, labels in frames:
        for length in blur_px:
            logits = segmenter.logits(motion_blur(image, length))  # 3 x H x W, before the temperature
            flat = rng.choice(labels.size, size=min(pixels_per_frame, labels.size), replace=False)
            logit_rows.append(logits.reshape(3, -1)[:, flat].T)
            label_rows.append(labels.reshape(-1)[flat])
    return np.concatenate(logit_rows), np.concatenate(label_rows).astype(np.int64)


def fit_model_temperature(
    segmenter,
    frames: Sequence[tuple[np.ndarray, np.ndarray]],
    *,
    blur_px: Sequence[float] = FIT_BLUR_PX,
    seed: int = 0,
) -> TemperatureFit:
    from ground_tools.calibration.probabilities import (
        expected_calibration_error,
        fit_temperature,
        negative_log_likelihood,
        softmax,
    )

    logits, labels = sample_logits(segmenter, frames, blur_px, seed=seed)
    temperature = fit_temperature(logits, labels, class_axis=1, max_pixels=None)
    before, after = softmax(logits, axis=1), softmax(logits / temperature, axis=1)
    return TemperatureFit(
        temperature=float(temperature),
        ece_before=expected_calibration_error(before, labels, class_axis=1),
        ece_after=expected_calibration_error(after, labels, class_axis=1),
        nll_before=negative_log_likelihood(logits, labels, 1.0),
        nll_after=negative_log_likelihood(logits, labels, temperature),
        frames=len(frames),
        blur_px=tuple(float(b) for b in blur_px),
        pixels=int(labels.size),
    )


def store_temperature(model_path: Path, fit: TemperatureFit, *, source: str) -> None:
    """Write the fitted temperature and its record into the model's NAME.json (atomically)."""
    from ground_tools.training.export import update_metadata

    update_metadata(
        model_path,
        {
            "temperature": fit.temperature,
            "temperature_fit": {
                "source": source,
                "frames": fit.frames,
                "blur_px": list(fit.blur_px),
                "pixels": fit.pixels,
                "ece_before": round(fit.ece_before, 5),
                "ece_after": round(fit.ece_after, 5),
                "nll_before": round(fit.nll_before, 5),
                "nll_after": round(fit.nll_after, 5),
            },
        },
    )
