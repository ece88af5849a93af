"""What the camera footprint sweeps along a path, and whether a path stays inside its field.

A nadir frame covers `footprint_width` across the track and `footprint_length` along it, centred under the
vehicle and turned with its heading. Along a straight leg, from one waypoint to the next, that footprint sweeps
a rectangle: the leg, lengthened by half a footprint length at each end, as wide as the footprint.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Polygon


def leg_rectangles(path: np.ndarray, *, width_m: float, length_m: float) -> list[Polygon]:
    pts = np.asarray(path, dtype=float).reshape(-1, 2)
    if len(pts) == 1:
        x, y = pts[0]
        return [shapely.box(x - width_m / 2, y - length_m / 2, x + width_m / 2, y + length_m / 2)]
    a, b = pts[:-1], pts[1:]
    d = b - a
    length = np.hypot(d[:, 0], d[:, 1])
    keep = length > 1e-9
    a, d, length = a[keep], d[keep], length[keep]
    t = d / length[:, None]  # along the leg
    n = np.column_stack([-t[:, 1], t[:, 0]])  # to its left
    start = a - t * (length_m / 2)
    end = a + d + t * (length_m / 2)
    half = n * (width_m / 2)
    corners = np.stack([start - half, end - half, end + half, start + half], axis=1)
    return list(shapely.polygons(corners))


def footprint_sweep(path: np.ndarray, *, width_m: float, length_m: float):
    """The ground the footprint sweeps along the path (local metres), one geometry."""
    return shapely.union_all(leg_rectangles(path, width_m=width_m, length_m=length_m))


def swept_fraction(field_local: Polygon, path: np.ndarray, *, width_m: float, length_m: float) -> float:
    """The fraction of the field's area (holes excluded) inside the footprint sweep of the path."""
    if field_local.area <= 0:
        return 0.0
    sweep = footprint_sweep(path, width_m=width_m, length_m=length_m)
    return float(field_local.intersection(sweep).area / field_local.area)


def legs_outside(field_local: Polygon, path: np.ndarray, *, tolerance_m: float = 1e-3) -> list[int]:
    """Indices of the legs that leave the field or cross a hole."""
    pts = np.asarray(path, dtype=float).reshape(-1, 2)
    if len(pts) < 2:
        return []
    inside = field_local.buffer(tolerance_m)
    legs = shapely.linestrings(np.stack([pts[:-1], pts[1:]], axis=1))
    return np.nonzero(~shapely.covered_by(legs, inside))[0].tolist()
