"""The paper's augmentation recipe (random crops, rotation, resize, flips, brightness) plus vertical motion
blur, so that the model has seen the blurred camera frames it meets onboard.

The rasters come at the camera's GSD (`ground_tools.training.data`); a crop is warped bicubically like the
camera emulator's frame (any heading, the altitude within +-10 %), then blurred along the frame's vertical
axis by the lengths of flights from 2 to 7 m/s (the paper's L(v) = max(1, 2 v - 3): 1 to 11 px).

Pure functions of numpy arrays and a numpy Generator: no I/O, deterministic per seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mission.motion_blur import motion_blur


@dataclass(frozen=True, kw_only=True)
class AugmentConfig:
    crop_px: int = 256
    rotate: bool = True
    # Resize range (output px per source px): the camera flies at one altitude, give or take 10 %.
    scale_range: tuple[float, float] = (0.9, 1.1)
    flip: bool = True
    brightness_range: tuple[float, float] = (0.75, 1.25)
    contrast_range: tuple[float, float] = (0.85, 1.15)
    blur_probability: float = 0.8
    blur_range_px: tuple[float, float] = (1.0, 11.0)  # 2 to 7 m/s
    # Weeds are a few per cent of the pixels: centre this share of the crops on a weed pixel.
    weed_focus_probability: float = 0.1


def crop_window_radius(crop_px: int, scale: float, rotate: bool) -> float:
    """Half the source extent a rotated, scaled crop can reach from its centre."""
    half = crop_px / (2.0 * scale)
    return half * math.sqrt(2.0) if rotate else half


def warp_crop(
    image: np.ndarray,
    labels: np.ndarray,
    *,
    center_xy: tuple[float, float],
    angle_deg: float,
    scale: float,
    crop_px: int,
) -> tuple[np.ndarray, np.ndarray]:
    """Sample a crop_px square centred on center_xy, rotated by angle_deg and resized by scale. `labels` is
    H x W class indices (nearest neighbour) or H x W x C class fractions (interpolated linearly: a pixel
    between two others gets the share of each class between theirs)."""
    import cv2

    matrix = cv2.getRotationMatrix2D(center_xy, angle_deg, scale)
    matrix[0, 2] += crop_px / 2.0 - center_xy[0]
    matrix[1, 2] += crop_px / 2.0 - center_xy[1]
    size = (crop_px, crop_px)
    # bicubic, as the camera emulator renders a frame (sitl_bridge.camera.emulator.render_frame)
    crop = cv2.warpAffine(image, matrix, size, flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REFLECT_101)
    label_flags = cv2.INTER_LINEAR if labels.ndim == 3 else cv2.INTER_NEAREST
    crop_labels = cv2.warpAffine(labels, matrix, size, flags=label_flags, borderMode=cv2.BORDER_REFLECT_101)
    return crop, crop_labels


def photometric(image: np.ndarray, rng: np.random.Generator, config: AugmentConfig) -> np.ndarray:
    """Brightness and contrast change on a uint8 RGB image."""
    brightness = rng.uniform(*config.brightness_range)
    contrast = rng.uniform(*config.contrast_range)
    pixels = image.astype(np.float32)
    mean = pixels.mean()
    pixels = (pixels - mean) * contrast + mean * brightness
    return np.clip(pixels, 0, 255).astype(np.uint8)


def flip(image: np.ndarray, labels: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    if rng.random() < 0.5:
        image, labels = image[:, ::-1], labels[:, ::-1]
    if rng.random() < 0.5:
        image, labels = image[::-1], labels[::-1]
    return np.ascontiguousarray(image), np.ascontiguousarray(labels)


def sample_crop(
    image: np.ndarray,
    labels: np.ndarray,
    rng: np.random.Generator,
    config: AugmentConfig,
    *,
    focus_points: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """One augmented training sample from a raster (reflected at its edges); focus_points (N x 2 row, col)
    are candidate centres for the weed-focused share of the crops. `labels` is the H x W class map, or the
    H x W x C class fractions (uint8, x 255) for soft targets: the crop's target comes the same way."""
    height, width = labels.shape[:2]
    scale = math.exp(rng.uniform(math.log(config.scale_range[0]), math.log(config.scale_range[1])))
    angle = rng.uniform(0.0, 360.0) if config.rotate else 0.0
    radius = crop_window_radius(config.crop_px, scale, config.rotate)
    # Centre the window inside the raster where it fits (reflect padding covers small rasters).
    cx = rng.uniform(min(radius, width / 2), max(width - radius, width / 2))
    cy = rng.uniform(min(radius, height / 2), max(height - radius, height / 2))
    if focus_points is not None and len(focus_points) and rng.random() < config.weed_focus_probability:
        row, col = focus_points[rng.integers(len(focus_points))]
        jitter = config.crop_px / (4.0 * scale)
        cx = float(
            np.clip(
                col + rng.uniform(-jitter, jitter), min(radius, width / 2), max(width - radius, width / 2)
            )
        )
        cy = float(
            np.clip(
                row + rng.uniform(-jitter, jitter), min(radius, height / 2), max(height - radius, height / 2)
            )
        )
    crop, crop_labels = warp_crop(
        image, labels, center_xy=(cx, cy), angle_deg=angle, scale=scale, crop_px=config.crop_px
    )
    if config.flip:
        crop, crop_labels = flip(crop, crop_labels, rng)
    crop = photometric(crop, rng, config)
    if rng.random() < config.blur_probability:
        crop = motion_blur(crop, rng.uniform(*config.blur_range_px))
    return crop, crop_labels
