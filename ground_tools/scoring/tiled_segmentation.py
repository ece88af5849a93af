"""Segmentation of a mosaic larger than the model's input, tile by tile."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from mission.progress import ProgressCallback, no_progress


class SegmenterLike(Protocol):
    """The one call scoring makes on a segmenter: companion.perception.segmenter.Segmenter satisfies it, and so do the
    analytic stand-ins the plumbing tests pass (tests/ground_fixtures.py GreennessSegmenter), which have no
    model file, backend or temperature; hence a structural protocol rather than the Segmenter class."""

    def probabilities(self, rgb: np.ndarray) -> np.ndarray: ...  # H x W x 3 uint8 -> H x W x 3 float32


def segment_tiled(
    rgb: np.ndarray,
    covered: np.ndarray,
    segmenter: SegmenterLike,
    *,
    tile_hw: tuple[int, int] = (480, 640),
    margin_px: int = 32,
    progress: ProgressCallback = no_progress,
) -> np.ndarray:
    """Class labels of a large image, tile by tile with overlapping margins so no tile edge decides a pixel.
    Only the covered bounding box is segmented; uncovered pixels are background. `progress` counts tiles."""
    labels = np.zeros(rgb.shape[:2], np.uint8)
    rows, cols = np.nonzero(covered.any(axis=1))[0], np.nonzero(covered.any(axis=0))[0]
    if rows.size == 0:
        return labels
    r0, r1, c0, c1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
    box = rgb[r0:r1, c0:c1].copy()
    box_cov = covered[r0:r1, c0:c1]
    fill = np.median(box[box_cov], axis=0).astype(np.uint8)  # neutral soil, not black, where no frame saw
    box[~box_cov] = fill
    th, tw = tile_hw
    step_h, step_w = th - 2 * margin_px, tw - 2 * margin_px
    if step_h <= 0 or step_w <= 0:
        raise ValueError(f"tile {tile_hw} is too small for a {margin_px} px margin")
    bh, bw = box.shape[:2]
    padded = np.pad(box, ((margin_px, th), (margin_px, tw), (0, 0)), mode="reflect")
    out = np.zeros((bh, bw), np.uint8)
    starts = [(y, x) for y in range(0, bh, step_h) for x in range(0, bw, step_w)]
    progress("segment", 0, len(starts))
    for done, (y, x) in enumerate(starts, start=1):
        tile = np.ascontiguousarray(padded[y : y + th, x : x + tw])
        probs = segmenter.probabilities(tile)
        cls = np.argmax(probs, axis=-1).astype(np.uint8)
        h, w = min(step_h, bh - y), min(step_w, bw - x)
        out[y : y + h, x : x + w] = cls[margin_px : margin_px + h, margin_px : margin_px + w]
        progress("segment", done, len(starts))
    labels[r0:r1, c0:c1] = out
    labels[~covered] = 0
    return labels
