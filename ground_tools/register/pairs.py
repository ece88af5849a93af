"""Frame registration's candidate pairs: which frames are worth matching, from their geotags
(ground_tools/register/registration.py ties the steps together)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ground_tools.frames import FramePose, frame_to_ground

# -- candidate pairs -------------------------------------------------------------------------------------


def footprint(pose: FramePose, width: int, height: int, grow_m: float = 0.0) -> np.ndarray:
    """A frame's footprint corners on the ground (4 x 2), its sides pushed out by `grow_m` metres."""
    g = pose.gsd_m
    gx, gy = grow_m / g, grow_m / g
    corners = np.array(
        [
            [-0.5 - gx, -0.5 - gy, 1],
            [width - 0.5 + gx, -0.5 - gy, 1],
            [width - 0.5 + gx, height - 0.5 + gy, 1],
            [-0.5 - gx, height - 0.5 + gy, 1],
        ]
    )
    return (frame_to_ground(pose, width, height) @ corners.T).T[:, :2]


def candidate_pairs(
    poses: Sequence[FramePose], width: int, height: int, *, margin_m: float
) -> list[tuple[int, int]]:
    """Pairs (i < j) worth matching. Candidates are frames whose footprints, grown by `margin_m`, overlap;
    of those each frame keeps the one it overlaps most (by geotag) in each of four directions (ahead,
    behind, left, right of its heading), so a slow flight does not spend its matching on its near-identical
    next frames while the lanes beside it go unlinked. All pairs' overlaps at once (shapely's vectorised
    GEOS): one polygon intersection per pair in Python cost more than the matching on a slow flight."""
    import shapely
    from scipy.spatial import cKDTree

    if len(poses) < 2:
        return []
    centres = np.array([(p.east, p.north) for p in poses])
    reach = math.hypot(width, height) * max(p.gsd_m for p in poses) + 2.0 * margin_m
    near = cKDTree(centres).query_pairs(reach, output_type="ndarray")
    if len(near) == 0:
        return []
    # Footprints about the flight's middle: UTM northings of millions keep their centimetres in float64.
    origin = centres.mean(axis=0)
    plain = shapely.polygons(np.stack([footprint(p, width, height) for p in poses]) - origin)
    grown = shapely.polygons(np.stack([footprint(p, width, height, margin_m) for p in poses]) - origin)
    first, second = near[:, 0], near[:, 1]
    touching = shapely.intersects(grown[first], grown[second])
    first, second = first[touching], second[touching]
    if len(first) == 0:
        return []
    # Only footprints whose circumcircles meet can share ground: the costly intersections for those alone.
    radius = 0.5 * math.hypot(width, height) * np.array([p.gsd_m for p in poses])
    close = np.hypot(*(centres[second] - centres[first]).T) < radius[first] + radius[second]
    shared = np.zeros(len(first))
    shared[close] = shapely.area(shapely.intersection(plain[first[close]], plain[second[close]]))
    # Each pair seen from both of its frames: `frame` picks, among its candidates `other`, one per sector.
    frame, other = np.concatenate([first, second]), np.concatenate([second, first])
    shared = np.concatenate([shared, shared])
    de, dn = (centres[other] - centres[frame]).T
    psi = np.radians([p.yaw_deg for p in poses])[frame]
    ahead = de * np.sin(psi) + dn * np.cos(psi)
    right = de * np.cos(psi) - dn * np.sin(psi)
    sector = np.where(np.abs(ahead) >= np.abs(right), np.where(ahead >= 0, 0, 1), np.where(right >= 0, 2, 3))
    frame_area = width * height * np.array([p.gsd_m for p in poses]) ** 2
    score = shared / frame_area[frame] - 1e-3 * np.hypot(de, dn)
    group = 4 * frame + sector
    order = np.lexsort((-score, group))  # by group, best score first
    best = order[np.r_[True, group[order][1:] != group[order][:-1]]]
    chosen = np.stack([np.minimum(frame[best], other[best]), np.maximum(frame[best], other[best])], axis=1)
    return sorted({(int(i), int(j)) for i, j in chosen})
