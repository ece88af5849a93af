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
# class id -> WeedMap's colour (green crop, red weed), as an OpenCV lookup table over the three channels
_COLOUR_TABLE = np.zeros((1, 256, 3), np.uint8)
_COLOUR_TABLE[0, : len(LABEL_COLOURS)] = LABEL_COLOURS.astype(np.uint8)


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


def _rgb(image: np.ndarray) -> np.ndarray:
    import cv2

    return image if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2RGB)


def _tint(small: np.ndarray, classes: np.ndarray) -> np.ndarray:
    """The class map laid over a frame already at the page's size (see `overlay`)."""
    import cv2

    height, width = small.shape[:2]
    labels = cv2.resize(
        np.minimum(classes, 2).astype(np.uint8), (width, height), interpolation=cv2.INTER_NEAREST
    )
    colours = cv2.LUT(cv2.merge([labels, labels, labels]), _COLOUR_TABLE)
    tinted = cv2.addWeighted(small, 1 - OVERLAY_OPACITY, colours, OVERLAY_OPACITY, 0.0)
    out = cv2.convertScaleAbs(small, alpha=BACKGROUND_DIM)
    cv2.copyTo(tinted, labels, out)  # the plants tinted where the class is not background
    return out


def overlay(image: np.ndarray, classes: np.ndarray) -> np.ndarray:
    """The frame (RGB, or grey; any size) with the class map (uint8 0 background, 1 crop, 2 weed, any size:
    it is stretched over the frame by nearest neighbour) laid over it, at the page's size: crop green, weed
    red, background dimmed. uint8 arithmetic in OpenCV throughout: it runs in the flight log's thread."""
    return _tint(_rgb(_small(image)), classes)


def overlay_image(image: np.ndarray, classes: np.ndarray) -> bytes | None:
    """`overlay` as the page shows it: JPEG."""
    return _jpeg(overlay(image, classes))


def page_pictures(image: np.ndarray, classes: np.ndarray | None) -> tuple[bytes | None, bytes | None]:
    """A frame (RGB, or grey) as the page shows it, small, and `overlay_image` of it (None without a class
    map): JPEGs, the frame shrunk once for both."""
    small = _small(image)
    return _jpeg(small), (_jpeg(_tint(_rgb(small), classes)) if classes is not None else None)
