"""Frame registration's global solve: every frame's correction at once, one sparse least-squares problem
(ground_tools/register/registration.py ties the steps together)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ground_tools.frames import FramePose, frame_to_ground
from ground_tools.register.config import RegistrationConfig
from ground_tools.register.match import PairMatch

# -- the global solve ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class GroundAnchor:
    """A ground control point seen in a frame: the frame's pixel (x = column, y = row) lies at a surveyed
    ground point (east, north in the poses' CRS)."""

    frame: int
    x_px: float
    y_px: float
    east: float
    north: float


def solve_poses(
    poses: Sequence[FramePose],
    matches: Sequence[PairMatch],
    width: int,
    height: int,
    config: RegistrationConfig,
    anchors: Sequence[GroundAnchor] = (),
) -> tuple[list[FramePose], np.ndarray]:
    """All frames' poses at once: each match's points pulled together on the ground, each geotag a prior,
    each ground control point's pixel pulled onto its surveyed point (to `config.gcp_sigma_m`).

    A frame's correction about its centre c is x -> c + t + [[1 + alpha, -beta], [beta, 1 + alpha]] (x - c):
    a similarity, and linear in (t_east, t_north, alpha, beta), so the whole problem is one sparse linear
    least-squares problem (solved exactly through its normal equations; no iterations of an approximate
    inner solver). Its priors: t from the GNSS accuracy, alpha from the altitude's, beta from the heading's
    (beta = (1 + alpha) sin(turn)). Outlying pairs are turned down by iteratively reweighted least squares
    with Huber weights. Returns the poses and the corrections (n x 4)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.linalg import spsolve

    n = len(poses)
    centres = np.array([(p.east, p.north) for p in poses])
    gsd = float(np.median([p.gsd_m for p in poses]))
    to_ground = [frame_to_ground(p, width, height) for p in poses]

    def ground(index: int, pts: np.ndarray) -> np.ndarray:
        m = to_ground[index]
        return pts @ m[:2, :2].T + m[:2, 2]

    rows, cols, vals, targets = [], [], [], []
    offset = 0  # residual pairs (x, y) so far

    def add_points(terms, target: np.ndarray) -> None:
        """Residual pairs sum(sign * (t + alpha arm + beta J arm) of the frames `idx`) - target."""
        nonlocal offset
        count = len(target)
        for sign, idx, arm in terms:
            turned = np.stack([-arm[:, 1], arm[:, 0]], axis=1)
            for axis in range(2):
                r = 2 * (offset + np.arange(count)) + axis
                for k, value in ((axis, np.ones(count)), (2, arm[:, axis]), (3, turned[:, axis])):
                    rows.append(r)
                    cols.append(4 * idx + k)
                    vals.append(sign * value)
        targets.append(target.ravel())
        offset += count

    sigmas = []
    if matches:
        idx_i = np.concatenate([np.full(len(m.points_i), m.i) for m in matches])
        idx_j = np.concatenate([np.full(len(m.points_j), m.j) for m in matches])
        arm_i = np.concatenate([ground(m.i, m.points_i) for m in matches]) - centres[idx_i]
        arm_j = np.concatenate([ground(m.j, m.points_j) for m in matches]) - centres[idx_j]
        # residual = (c_i + arm_i + t_i + alpha_i arm_i + beta_i J arm_i) - (the same for j), J a quarter turn.
        add_points(
            ((1.0, idx_i, arm_i), (-1.0, idx_j, arm_j)),
            -((centres[idx_i] + arm_i) - (centres[idx_j] + arm_j)),
        )
        sigmas.append(np.full(len(idx_i), config.match_sigma_px * gsd))
    if anchors:
        idx_g = np.array([a.frame for a in anchors])
        pixels = np.array([(a.x_px, a.y_px) for a in anchors])
        arm_g = (
            np.concatenate([ground(k, p[None]) for k, p in zip(idx_g, pixels, strict=True)]) - centres[idx_g]
        )
        surveyed = np.array([(a.east, a.north) for a in anchors])
        # residual = (c_k + arm + t_k + alpha_k arm + beta_k J arm) - the surveyed point
        add_points(((1.0, idx_g, arm_g),), surveyed - (centres[idx_g] + arm_g))
        sigmas.append(np.full(len(anchors), config.gcp_sigma_m))
    points = offset
    if points == 0:  # nothing ties any frame: the priors alone keep every geotag
        return list(poses), np.zeros((n, 4))
    pair_a = coo_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(2 * points, 4 * n)
    ).tocsr()
    pair_b = np.concatenate(targets)
    point_sigma_m = np.concatenate(sigmas).repeat(2)
    prior_w = np.tile(
        [
            1.0 / config.gnss_sigma_m**2,
            1.0 / config.gnss_sigma_m**2,
            1.0 / config.scale_sigma**2,
            1.0 / math.radians(config.yaw_sigma_deg) ** 2,
        ],
        n,
    )
    weights = 1.0 / point_sigma_m**2
    huber_m = config.huber_px * gsd
    x = np.zeros(4 * n)
    for _ in range(6):
        weighted = pair_a.multiply(weights[:, None]).tocsr()
        normal = (pair_a.T @ weighted).tocsc()
        normal.setdiag(normal.diagonal() + prior_w)
        x_new = spsolve(normal, weighted.T @ pair_b)
        residual = np.abs(pair_a @ x_new - pair_b).reshape(-1, 2).max(axis=1)
        huber = np.minimum(1.0, huber_m / np.maximum(residual, 1e-12)).repeat(2)
        weights = huber / point_sigma_m**2
        converged = np.max(np.abs(x_new - x)) < 1e-4 * gsd
        x = x_new
        if converged:
            break
    corrections = x.reshape(n, 4)
    return [apply_correction(p, c) for p, c in zip(poses, corrections, strict=True)], corrections


def apply_correction(pose: FramePose, correction: np.ndarray) -> FramePose:
    """The pose moved by a correction (t_east, t_north, alpha, beta) about its centre. A counter-clockwise
    turn on the grid lowers the heading (clockwise from north) by as much: the CRS's axes are a similarity."""
    t_east, t_north, alpha, beta = (float(v) for v in correction)
    return replace(
        pose,
        east=pose.east + t_east,
        north=pose.north + t_north,
        yaw_deg=pose.yaw_deg - math.degrees(math.atan2(beta, 1.0 + alpha)),
        gsd_m=pose.gsd_m * math.hypot(1.0 + alpha, beta),
    )
