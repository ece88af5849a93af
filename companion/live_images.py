"""The live view's pictures of a frame: the frame as the page shows it, and the model's class map laid over it.

Both are small JPEGs (at most PAGE_IMAGE_WIDTH_PX wide): the page has a side panel and a mosaic for them, and
the log's full-size PNGs would cost the flight's CPU a copy per page. Pure functions of arrays (cv2 for the
resizing and the encoding), used by `fly --live-view` in the flight log's thread and by the server for a
frame whose small copy it does not hold (`overfomo watch`, older frames).
"""

from __future__ import annotations

import numpy as np

from mission.labels import LABEL_COLOURS

PAGE_IMAGE_WIDTH_PX = 320
PAGE_IMAGE_QUALITY = 80  # JPEG
OVERLAY_OPACITY = 0.6  # of the class colour over a crop or weed pixel
BACKGROUND_DIM = 0.55  # what is left of a background pixel's brightness, so that the plants stand out
_CLASS_COLOURS = LABEL_COLOURS.astype(np.float32)  # WeedMap's: green crop, red weed


def _page_size(image: np.ndarray) -> tuple[int, int]:
    """(width, height) of the page's copy of an image."""
    height, width = image.shape[:2]
    if width <= PAGE_IMAGE_WIDTH_PX:
        return width, height
    return PAGE_IMAGE_WIDTH_PX, max(1, round(height * PAGE_IMAGE_WIDTH_PX / width))


def _jpeg(rgb: np.ndarray) -> bytes | None:
    import cv2

    bgr = rgb[:, :, ::-1] if rgb.ndim == 3 else rgb
    ok, data = cv2.imencode(".jpg", np.ascontiguousarray(bgr), [cv2.IMWRITE_JPEG_QUALITY, PAGE_IMAGE_QUALITY])
    return data.tobytes() if ok else None


def _small(image: np.ndarray) -> np.ndarray:
    import cv2

    size = _page_size(image)
    if size == (image.shape[1], image.shape[0]):
        return image
    return cv2.resize(image, size, interpolation=cv2.INTER_AREA)


def page_image(image: np.ndarray) -> bytes | None:
    """A frame (RGB, or grey) as the page shows it: small, JPEG."""
    return _jpeg(_small(image))


def overlay(image: np.ndarray, classes: np.ndarray) -> np.ndarray:
    """The frame (RGB, any size) with the class map (uint8 0 background, 1 crop, 2 weed, any size: it is
    stretched over the frame by nearest neighbour) laid over it, at the page's size: crop green, weed red,
    background dimmed."""
    import cv2

    small = _small(image if image.ndim == 3 else np.repeat(image[:, :, None], 3, axis=2))
    height, width = small.shape[:2]
    labels = cv2.resize(
        np.clip(classes, 0, 2).astype(np.uint8), (width, height), interpolation=cv2.INTER_NEAREST
    )
    out = small.astype(np.float32)
    plants = labels > 0
    out[~plants] *= BACKGROUND_DIM
    out[plants] = (1 - OVERLAY_OPACITY) * out[plants] + OVERLAY_OPACITY * _CLASS_COLOURS[labels[plants]]
    return np.clip(out + 0.5, 0, 255).astype(np.uint8)


def overlay_image(image: np.ndarray, classes: np.ndarray) -> bytes | None:
    """`overlay` as the page shows it: JPEG."""
    return _jpeg(overlay(image, classes))
