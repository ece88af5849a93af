"""The ground footprint of a camera frame: which raster pixel each frame pixel sees.

The camera is a gimbal-stabilised nadir camera: the image centre is the point below the vehicle, image
'up' is the vehicle's heading and image 'right' is to its right, so the long side lies across the track.
The ground sampling distance follows the height (2 H tan(HFOV / 2) / width). One affine map from frame
pixels to raster pixels covers the frame (a 9 m footprint has no measurable projection curvature); it
includes the projection's grid convergence and scale at the pose, so 'north' is true north.

The camera emulator (sitl_bridge.camera.emulator) renders frames with this map and the oracle's ground truth
(mission.ground_truth) samples labels with it, so both see the same ground.
"""

from __future__ import annotations

import math

import numpy as np
from pyproj import Geod, Transformer

from mission.camera import CameraModel

_GEOD = Geod(ellps="WGS84")

Vector = tuple[float, float]


def ground_axes(lat: float, lon: float, to_raster: Transformer) -> tuple[Vector, Vector, Vector]:
    """The point (lat, lon) in raster CRS coordinates and the raster-CRS vectors of one true metre east and
    one true metre north there (grid convergence and scale included). `to_raster` is an always_xy
    transformer from WGS84 to the raster's CRS."""
    lon_e, lat_e, _ = _GEOD.fwd(lon, lat, 90.0, 1.0)
    lon_n, lat_n, _ = _GEOD.fwd(lon, lat, 0.0, 1.0)
    xs, ys = to_raster.transform([lon, lon_e, lon_n], [lat, lat_e, lat_n])
    centre = (xs[0], ys[0])
    return centre, (xs[1] - xs[0], ys[1] - ys[0]), (xs[2] - xs[0], ys[2] - ys[0])


def footprint_gsd_m(camera: CameraModel, alt: float) -> float:
    """The ground metres of one frame pixel at `alt` metres above the ground."""
    return 2.0 * alt * math.tan(math.radians(camera.hfov_deg) / 2.0) / camera.width_px


def frame_to_raster(
    transform,
    to_raster: Transformer,
    camera: CameraModel,
    *,
    lat: float,
    lon: float,
    yaw_deg: float,
    alt: float,
) -> np.ndarray:
    """The 2 x 3 affine map from frame pixel indices (x right, y down) to the pixel indices of a raster
    with affine `transform` (rasterio convention: pixel centres at whole indices after this map), for a
    frame taken at (lat, lon), `alt` metres up, heading `yaw_deg` clockwise from true north."""
    centre, east, north = ground_axes(lat, lon, to_raster)
    gsd = footprint_gsd_m(camera, alt)
    yaw = math.radians(yaw_deg)
    # True east/north metres of one frame pixel to the right and one pixel down (= backwards).
    right_en = (math.cos(yaw) * gsd, -math.sin(yaw) * gsd)
    down_en = (-math.sin(yaw) * gsd, -math.cos(yaw) * gsd)

    def to_crs(en):
        return (en[0] * east[0] + en[1] * north[0], en[0] * east[1] + en[1] * north[1])

    right, down = to_crs(right_en), to_crs(down_en)
    # Frame pixel (x, y) has its centre (x + 0.5, y + 0.5) pixels from the frame's top-left corner.
    ox = centre[0] - (camera.width_px / 2.0 - 0.5) * right[0] - (camera.height_px / 2.0 - 0.5) * down[0]
    oy = centre[1] - (camera.width_px / 2.0 - 0.5) * right[1] - (camera.height_px / 2.0 - 0.5) * down[1]
    crs_from_frame = np.array([[right[0], down[0], ox], [right[1], down[1], oy], [0.0, 0.0, 1.0]])
    inv = ~transform  # CRS -> pixel corner coordinates
    pixel_from_crs = np.array([[inv.a, inv.b, inv.c - 0.5], [inv.d, inv.e, inv.f - 0.5], [0.0, 0.0, 1.0]])
    return (pixel_from_crs @ crs_from_frame)[:2]
