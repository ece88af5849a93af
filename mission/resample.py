"""A raster as the camera sees it: one reduction for the images and one rule for the labels, shared by the
camera emulator (sitl_bridge), training and held-out scoring (ground_tools).

Orthomosaics are finer (1 cm) than the camera's ground sampling distance (1.39 cm at 10 m). The camera
emulator first reduces the orthomosaic to about the frame's GSD by area averaging, then warps it into the
frame (bicubic). Training samples go through the same reduction, so the model learns the pixels it meets
in flight.

Labels follow the rule "a camera pixel shows the class that covers most of its footprint": per class, the
area fraction inside each reduced pixel (area averaging of the one-hot masks), then the class with the
largest fraction (ties go to the lower class index, background first). A grass blade a third of a camera
pixel wide is therefore soil in the camera's labels: no annotator could mark it in that frame, and no model
can find it. rasterio's `Resampling.mode` applies the same plurality rule when the scorer resamples a 1 cm
label raster onto a mosaic's grid.
"""

from __future__ import annotations

import math

import numpy as np

NUM_LABEL_CLASSES = 3  # 0 background, 1 crop, 2 weed


def reduced_size(width: int, height: int, factor: float) -> tuple[int, int]:
    """(width, height) of a raster scaled by `factor` (< 1 reduces), at least 1 x 1."""
    if not (math.isfinite(factor) and factor > 0):
        raise ValueError(f"scale factor must be a positive number, got {factor!r}")
    return max(1, int(round(width * factor))), max(1, int(round(height * factor)))


def reduced_transform(transform, full_hw: tuple[int, int], reduced_hw: tuple[int, int]):
    """The affine transform of a raster reduced from `full_hw` to `reduced_hw` pixels over the same ground."""
    from affine import Affine

    return transform @ Affine.scale(full_hw[1] / reduced_hw[1], full_hw[0] / reduced_hw[0])


def reduce_image(image: np.ndarray, factor: float) -> np.ndarray:
    """`image` (H x W or H x W x C uint8) scaled by `factor` with area averaging, as the camera emulator
    pre-reduces an orthomosaic."""
    import cv2

    size = reduced_size(image.shape[1], image.shape[0], factor)
    if size == (image.shape[1], image.shape[0]):
        return image
    return cv2.resize(image, size, interpolation=cv2.INTER_AREA)


def label_fractions(labels: np.ndarray, factor: float, classes: int = NUM_LABEL_CLASSES) -> np.ndarray:
    """Per reduced pixel, the area fraction of each class: H' x W' x classes float32 (sums to 1)."""
    import cv2

    size = reduced_size(labels.shape[1], labels.shape[0], factor)
    out = np.empty((size[1], size[0], classes), np.float32)
    for cls in range(classes):
        mask = (labels == cls).astype(np.float32)
        out[..., cls] = (
            cv2.resize(mask, size, interpolation=cv2.INTER_AREA) if size != mask.shape[::-1] else mask
        )
    return out


def majority_class(fractions: np.ndarray) -> np.ndarray:
    """Per pixel, the class with the largest area fraction (ties to the lower class index), uint8."""
    return np.argmax(fractions, axis=-1).astype(np.uint8)


def fraction_bytes(fractions: np.ndarray) -> np.ndarray:
    """Area fractions in [0, 1] stored as uint8 (fraction x 255), a quarter of the float32 bytes."""
    return np.round(fractions * 255).astype(np.uint8)


def resolve_labels(labels: np.ndarray, factor: float, classes: int = NUM_LABEL_CLASSES) -> np.ndarray:
    """The labels a camera pixel `1 / factor` times coarser can show: the class covering most of it."""
    if factor >= 1.0:
        return labels
    return majority_class(label_fractions(labels, factor, classes))


def camera_view(
    image: np.ndarray, labels: np.ndarray, *, raster_gsd_m: float, camera_gsd_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """An orthomosaic and its labels reduced to the camera's GSD (unchanged when already as coarse)."""
    reduced, resolved, _ = camera_view_with_fractions(
        image, labels, raster_gsd_m=raster_gsd_m, camera_gsd_m=camera_gsd_m
    )
    return reduced, resolved


def camera_view_with_fractions(
    image: np.ndarray, labels: np.ndarray, *, raster_gsd_m: float, camera_gsd_m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """`camera_view`, and beside its labels the class area fractions they were resolved from, as H x W x
    classes uint8 (fraction x 255; what soft training targets are made of). None where nothing was reduced:
    then each pixel is wholly its label's class."""
    if image.shape[:2] != labels.shape[:2]:
        raise ValueError(f"image {image.shape[:2]} and labels {labels.shape[:2]} are not one grid")
    if raster_gsd_m >= camera_gsd_m:
        return image, labels, None
    factor = raster_gsd_m / camera_gsd_m
    fractions = label_fractions(labels, factor)
    return reduce_image(image, factor), majority_class(fractions), fraction_bytes(fractions)
