"""The mosaic grid and the canvas the frames are composited onto.

Where frames overlap, every mosaic pixel takes the frame whose centre is nearest on the ground (a Voronoi
partition of the frame centres, clipped to each frame's footprint), the usual choice for nadir surveys
because a frame's centre is its least distorted part. Memory is bounded by the canvas: frames stream in one
at a time, and the canvas keeps an RGB buffer and a per-pixel distance to the nearest frame centre so far.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from pyproj import CRS

from ground_tools.frames import FramePose, footprint_corners, frame_to_ground
from mission.errors import UserError

MAX_CANVAS_PIXELS = 600_000_000  # 24 km^2 at 2 cm: beyond this a geotag is almost surely wrong


@dataclass(frozen=True, kw_only=True)
class MosaicGrid:
    """A north-up raster grid: upper-left corner (west, north), square pixels of gsd_m metres."""

    crs: CRS
    west: float
    north: float
    gsd_m: float
    width: int
    height: int

    @property
    def transform(self):
        from rasterio.transform import Affine

        return Affine(self.gsd_m, 0.0, self.west, 0.0, -self.gsd_m, self.north)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(west, south, east, north) in metres."""
        return (
            self.west,
            self.north - self.height * self.gsd_m,
            self.west + self.width * self.gsd_m,
            self.north,
        )

    def ground_to_pixel(self) -> np.ndarray:
        """3 x 3 affine taking (east, north, 1) to pixel centre coordinates (x, y, 1), OpenCV's convention."""
        g = self.gsd_m
        return np.array(
            [[1 / g, 0.0, -self.west / g - 0.5], [0.0, -1 / g, self.north / g - 0.5], [0, 0, 1.0]]
        )

    @classmethod
    def covering(
        cls, west: float, south: float, east: float, north: float, *, gsd_m: float, crs: CRS
    ) -> MosaicGrid:
        """The smallest grid snapped to multiples of gsd_m (so mosaics of one field share pixel edges)."""
        if not (gsd_m > 0 and east > west and north > south):
            raise ValueError(f"empty extent ({west}, {south}, {east}, {north}) or bad GSD {gsd_m}")
        x0 = math.floor(west / gsd_m) * gsd_m
        y0 = math.ceil(north / gsd_m) * gsd_m
        width = int(math.ceil((east - x0) / gsd_m - 1e-9))
        height = int(math.ceil((y0 - south) / gsd_m - 1e-9))
        if width * height > MAX_CANVAS_PIXELS:
            raise UserError(
                f"the frames span {east - west:.0f} m x {north - south:.0f} m ({width} x {height} px at "
                f"{gsd_m * 100:.2f} cm): too large for one mosaic; is a frame's geotag wrong?"
            )
        return cls(crs=crs, west=x0, north=y0, gsd_m=gsd_m, width=width, height=height)


class MosaicCanvas:
    """The mosaic being built: RGB plus the ground distance from each pixel to its frame's centre."""

    def __init__(self, grid: MosaicGrid, *, black_is_nodata: bool = True):
        self.grid = grid
        self.black_is_nodata = black_is_nodata
        self.rgb = np.zeros((grid.height, grid.width, 3), dtype=np.uint8)
        self.best_distance_sq = np.full((grid.height, grid.width), np.inf, dtype=np.float32)
        self._ground_to_pixel = grid.ground_to_pixel()

    @property
    def covered(self) -> np.ndarray:
        return np.isfinite(self.best_distance_sq)

    @staticmethod
    @functools.lru_cache(maxsize=4)
    def _centre_distance_sq_px(width: int, height: int) -> np.ndarray:
        """Squared distance (pixels^2) from each pixel of a frame to its centre."""
        u = np.arange(width, dtype=np.float32) - np.float32((width - 1) / 2.0)
        v = np.arange(height, dtype=np.float32) - np.float32((height - 1) / 2.0)
        return u[None, :] ** 2 + v[:, None] ** 2

    def trimmed(self) -> MosaicCanvas:
        """This canvas cut to the bounding box of its covered pixels (whole pixels, so the grid stays snapped)."""
        covered = self.covered
        rows, cols = np.nonzero(covered.any(axis=1))[0], np.nonzero(covered.any(axis=0))[0]
        if rows.size == 0:
            return self
        r0, r1, c0, c1 = int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1
        g = self.grid
        grid = MosaicGrid(
            crs=g.crs,
            west=g.west + c0 * g.gsd_m,
            north=g.north - r0 * g.gsd_m,
            gsd_m=g.gsd_m,
            width=c1 - c0,
            height=r1 - r0,
        )
        out = MosaicCanvas.__new__(MosaicCanvas)
        out.grid, out.black_is_nodata = grid, self.black_is_nodata
        out._ground_to_pixel = grid.ground_to_pixel()  # noqa: SLF001 (a canvas of this class, built without buffers)
        out.rgb = np.ascontiguousarray(self.rgb[r0:r1, c0:c1])
        out.best_distance_sq = np.ascontiguousarray(self.best_distance_sq[r0:r1, c0:c1])
        return out

    def add(self, image: np.ndarray, pose: FramePose) -> int:
        """Blend one frame in; returns how many mosaic pixels it now owns."""
        import cv2

        height, width = image.shape[:2]
        to_canvas = self._ground_to_pixel @ frame_to_ground(pose, width, height)
        corners = np.array(
            [[-0.5, -0.5, 1], [width - 0.5, -0.5, 1], [width - 0.5, height - 0.5, 1], [-0.5, height - 0.5, 1]]
        ).T
        xy = (to_canvas @ corners)[:2]
        x0 = max(0, int(math.floor(xy[0].min())))
        y0 = max(0, int(math.floor(xy[1].min())))
        x1 = min(self.grid.width, int(math.ceil(xy[0].max())) + 1)
        y1 = min(self.grid.height, int(math.ceil(xy[1].max())) + 1)
        if x1 <= x0 or y1 <= y0:
            return 0
        to_window = np.array([[1, 0, -x0], [0, 1, -y0], [0, 0, 1.0]]) @ to_canvas
        size = (x1 - x0, y1 - y0)
        # Cubic: the mosaic has the frames' GSD, so this is a sub-pixel shift and turn, which cubic keeps sharp.
        warped = cv2.warpAffine(
            image, to_window[:2], size, flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REPLICATE
        )
        # Each window pixel's squared ground distance to the frame centre, inf outside the footprint: the
        # frame's distance map warped by nearest neighbour, which clips exactly at the footprint's edges.
        distance = cv2.warpAffine(
            self._centre_distance_sq_px(width, height),
            to_window[:2],
            size,
            flags=cv2.INTER_NEAREST,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=np.inf,
        )
        distance *= np.float32(pose.gsd_m**2)
        best = self.best_distance_sq[y0:y1, x0:x1]
        take = distance < best
        if self.black_is_nodata:  # the camera emulator's "outside the orthomosaic"
            take &= (warped[..., 0] | warped[..., 1] | warped[..., 2]) != 0
        np.copyto(best, distance, where=take)
        np.copyto(self.rgb[y0:y1, x0:x1], warped, where=take[..., None])
        return int(np.count_nonzero(take))


def plan_grid(poses: Iterable[tuple[FramePose, int, int]], *, gsd_m: float, crs: CRS) -> MosaicGrid:
    """The grid that covers every frame's footprint."""
    corners = [footprint_corners(pose, w, h) for pose, w, h in poses]
    if not corners:
        raise UserError("no frame has a usable geotag; nothing to stitch")
    allc = np.concatenate(corners)
    return MosaicGrid.covering(
        allc[:, 0].min(), allc[:, 1].min(), allc[:, 0].max(), allc[:, 1].max(), gsd_m=gsd_m, crs=crs
    )
