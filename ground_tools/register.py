"""Frame registration: correct the geotags of nadir frames by matching them to each other.

The shape of OpenSfM / COLMAP, shrunk to nadir frames over a flat field at constant altitude, where a 2D
similarity per frame is the whole model: features per frame (ORB) -> candidate pairs from the geotags
(footprints that overlap when grown by a margin for the GNSS error; the best-overlapping neighbour in each of
four directions, so the graph links both along and across the lanes without all pairs) -> matches with
geometric verification, coarse to fine (ratio test from a few of one frame's features, a RANSAC similarity,
`cv2.estimateAffinePartial2D`, then every feature matched where that similarity puts it and fitted again)
-> one sparse least-squares solve over every frame's correction, in which each verified pair pulls four
points of its overlap together and each geotag is a prior weighted by its accuracy.

A frame's correction is a similarity about its geotag centre, linear in its four numbers (solve_poses), so
the solve is one sparse linear system (scipy.sparse), reweighted a few times against outlying pairs. A frame
no verified pair reaches keeps its geotag.
Only features are kept between the passes (about 16 kB a frame), never images; features are detected once
per frame, on its grey image reduced 2x.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from ground_tools.frames import FramePose, frame_to_ground
from mission.progress import ProgressCallback, no_progress

log = logging.getLogger(__name__)

DEFAULT_GNSS_SIGMA_M = 2.0  # a GNSS receiver without RTK: 1 to 3 m
_POPCOUNT = np.array([bin(byte).count("1") for byte in range(256)], dtype=np.uint8)  # set bits of a byte


@dataclass(frozen=True, kw_only=True)
class RegistrationConfig:
    gnss_sigma_m: float = DEFAULT_GNSS_SIGMA_M  # the geotags' horizontal accuracy (1 sigma, per axis)
    yaw_sigma_deg: float = 1.0  # the heading's accuracy (EKF); it sets the block's rotation: GNSS barely can
    scale_sigma: float = 0.02  # the altitude's relative accuracy (barometer: 20 cm at 10 m)
    match_sigma_px: float = 1.0  # a verified match's accuracy
    max_features: int = 500
    coarse_features: int = 150  # a pair's similarity is first sought for this many of frame i's features
    guided_candidates: int = 4  # then each feature is matched among this many neighbours where it lands
    guided_max_hamming: int = 64  # of 256 bits; unrelated ORB descriptors differ in about 128
    feature_scale: float = 0.5  # detect on frames reduced by this factor: 4x fewer pixels, sub-pixel enough
    ratio: float = 0.8  # Lowe's ratio test
    ransac_px: float = 3.0
    min_inliers: int = 15  # fewer verified matches than this: the pair is not used
    max_turn_deg: float = 10.0  # a pair whose match turns one frame this much against its geotag is wrong
    max_scale_change: float = 0.1
    huber_px: float = 3.0  # beyond this a pair's residual counts linearly (a pair that slipped through)

    def margin_m(self) -> float:
        """How far two geotags may be off against each other (3 sigma of the difference of two errors)."""
        return 3.0 * math.sqrt(2.0) * self.gnss_sigma_m


@dataclass(frozen=True)
class Features:
    points: np.ndarray  # N x 2 float32, full-resolution pixel centres (x = column, y = row), strongest first
    descriptors: np.ndarray | None  # N x 32 uint8 (ORB)


@dataclass(frozen=True)
class PairMatch:
    """A verified pair: points in frame i and where the same ground lies in frame j (pixels)."""

    i: int
    j: int
    points_i: np.ndarray  # K x 2
    points_j: np.ndarray  # K x 2
    inliers: int


@dataclass(kw_only=True)
class Registration:
    poses: list[FramePose]
    fallback: list[int]  # frames no verified pair reached: left at their geotags
    pairs_tried: int = 0
    pairs_matched: int = 0
    skipped: str | None = None  # why registration did not run at all
    seconds: dict[str, float] = field(default_factory=dict)

    def summary(self) -> str:
        if self.skipped:
            return f"registration skipped: {self.skipped}"
        return (
            f"registered {len(self.poses) - len(self.fallback)} of {len(self.poses)} frames "
            f"({self.pairs_matched} of {self.pairs_tried} candidate pairs matched); "
            f"{len(self.fallback)} frame(s) with too few matches kept their geotags"
        )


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


# -- features and matches --------------------------------------------------------------------------------


def orb_detector(config: RegistrationConfig):
    """ORB at one scale: the frames share one altitude, and the pyramid's coarser levels both cost time and
    place their keypoints less exactly (0.7 px median pose error with 8 levels, 0.3 px with one)."""
    import cv2

    return cv2.ORB_create(config.max_features, nlevels=1, edgeThreshold=15, patchSize=15, fastThreshold=10)


def read_grey(path: Path | None) -> np.ndarray | None:
    """A frame as the grey image its features need (decoded straight to grey: no RGB copy, no conversion),
    or None when its file is missing or unreadable."""
    import cv2

    if path is None or not path.is_file():
        return None
    return cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)


def detect_features(image: np.ndarray, config: RegistrationConfig, detector=None) -> Features:
    """ORB keypoints and descriptors of a grey or RGB frame, away from its black (no data) border, the
    strongest first (the quick first match of a pair takes the strongest few)."""
    import cv2

    gray = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY) if image.ndim == 3 else image
    scale = config.feature_scale
    if scale != 1.0:
        gray = cv2.resize(gray, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    mask = cv2.erode((gray > 0).astype(np.uint8) * 255, np.ones((5, 5), np.uint8))
    detector = detector or orb_detector(config)
    keypoints, descriptors = detector.detectAndCompute(gray, mask)
    strongest = np.argsort([-k.response for k in keypoints], kind="stable")
    # A reduced pixel centre (u, v) is the full-resolution point ((u + 0.5) / scale - 0.5, ...).
    points = np.array([k.pt for k in keypoints], dtype=np.float32).reshape(-1, 2)[strongest]
    points = (points + 0.5) / np.float32(scale) - 0.5
    return Features(points=points, descriptors=None if descriptors is None else descriptors[strongest])


def _relative(pose_i: FramePose, pose_j: FramePose, width: int, height: int) -> np.ndarray:
    """3 x 3: frame i pixels -> frame j pixels, by the geotags."""
    return np.linalg.inv(frame_to_ground(pose_j, width, height)) @ frame_to_ground(pose_i, width, height)


def _ratio_matches(
    fi: Features, fj: Features, use_i: np.ndarray, use_j: np.ndarray, ratio: float
) -> tuple[np.ndarray, np.ndarray]:
    """Lowe's ratio test between the features `use_i` of frame i and `use_j` of frame j: matched points.
    cv2.batchDistance gives the two nearest as arrays (knnMatch's DMatch objects cost as much again)."""
    import cv2

    distance, nearest = cv2.batchDistance(
        fi.descriptors[use_i], fj.descriptors[use_j], cv2.CV_32S, normType=cv2.NORM_HAMMING, K=2
    )
    good = np.flatnonzero(distance[:, 0] < ratio * distance[:, 1])
    return fi.points[use_i[good]], fj.points[use_j[nearest[good, 0]]]


def _strongest_in_overlap(points: np.ndarray, to_other: np.ndarray, width: int, height: int, count: int):
    """Indices of the `count` strongest features (points come strongest first) that the geotags put inside
    the other frame: the few worth a first match."""
    landed = points @ to_other[:2, :2].T + to_other[:2, 2]
    inside = np.all((landed >= -0.5) & (landed <= np.array([width, height]) - 0.5), axis=1)
    return np.flatnonzero(inside)[:count]


def _verified_similarity(
    a: np.ndarray, b: np.ndarray, predicted: np.ndarray, near_px: float, config: RegistrationConfig
) -> tuple[np.ndarray, np.ndarray] | None:
    """The RANSAC similarity taking matched points a (frame i) to b (frame j) and its inlier points in i, or
    None when too few agree or it contradicts the geotags (`predicted`, i -> j) by more than they allow."""
    import cv2

    # Keep matches the geotags allow: where the geotags put a's point in frame j, within the margin.
    expected = a @ predicted[:2, :2].T + predicted[:2, 2]
    near = np.linalg.norm(expected - b, axis=1) <= near_px
    a, b = a[near], b[near]
    if len(a) < config.min_inliers:
        return None
    affine, inliers = cv2.estimateAffinePartial2D(
        a,
        b,
        method=cv2.RANSAC,
        ransacReprojThreshold=config.ransac_px,
        maxIters=1000,
        confidence=0.995,
        refineIters=10,
    )
    if affine is None or int(inliers.sum()) < config.min_inliers:
        return None
    # The match's turn and scale against the geotags' (headings and altitudes are good to a few degrees / %).
    turn = math.degrees(math.atan2(affine[1, 0], affine[0, 0]) - math.atan2(predicted[1, 0], predicted[0, 0]))
    turn = (turn + 180.0) % 360.0 - 180.0
    scale = math.hypot(affine[0, 0], affine[1, 0]) / math.hypot(predicted[0, 0], predicted[1, 0])
    if abs(turn) > config.max_turn_deg or abs(scale - 1.0) > config.max_scale_change:
        return None
    return affine, a[inliers.ravel() > 0]


def guided_matches(
    fi: Features, fj: Features, affine: np.ndarray, config: RegistrationConfig
) -> tuple[np.ndarray, np.ndarray]:
    """Every feature of i matched to the most similar feature of j within `ransac_px` of where `affine`
    puts it (Hamming distance at most `guided_max_hamming`, each feature of j used once): the geometry
    found, the descriptors only have to tell a few neighbours apart, so no all-pairs matching is needed."""
    from scipy.spatial import cKDTree

    projected = fi.points @ affine[:, :2].T + affine[:, 2]
    distance, nearest = cKDTree(fj.points).query(
        projected, k=config.guided_candidates, distance_upper_bound=config.ransac_px
    )
    rows, slots = np.nonzero(np.isfinite(distance.reshape(len(projected), -1)))
    cols = nearest.reshape(len(projected), -1)[rows, slots]
    hamming = _POPCOUNT[fi.descriptors[rows] ^ fj.descriptors[cols]].sum(axis=1, dtype=np.int32)
    keep = hamming <= config.guided_max_hamming
    rows, cols, hamming = rows[keep], cols[keep], hamming[keep]
    best = _best_of_each(rows, hamming)  # each feature of i: its most similar candidate
    rows, cols, hamming = rows[best], cols[best], hamming[best]
    best = _best_of_each(cols, hamming)  # and each feature of j taken by one feature of i only
    return fi.points[rows[best]], fj.points[cols[best]]


def _best_of_each(owner: np.ndarray, cost: np.ndarray) -> np.ndarray:
    """Indices of the lowest-cost entry of each distinct owner."""
    order = np.lexsort((cost, owner))
    return order[np.r_[True, owner[order][1:] != owner[order][:-1]]] if len(order) else order


def match_pair(
    i: int,
    j: int,
    fi: Features,
    fj: Features,
    pose_i: FramePose,
    pose_j: FramePose,
    width: int,
    height: int,
    config: RegistrationConfig,
) -> PairMatch | None:
    """Match two frames and verify the matches with a RANSAC similarity; None when too few agree or the
    similarity contradicts the geotags by more than their error allows.

    Coarse to fine: the `coarse_features` strongest features of i that the geotags put inside frame j,
    ratio-tested against all of j's, find the similarity (all of i's when those give too little: a small
    overlap), then guided matching of all features and a second RANSAC fit it. Brute-force matching costs
    the product of the two counts, so the first step costs 150 / 500 (the defaults) of matching all; the fit uses more
    matches than the ratio test keeps. (The strongest few of both frames would be cheaper still, but the
    ranking by ORB's response differs between frames: a fifth of the pairs found too few common ones.)"""
    if (
        fi.descriptors is None
        or fj.descriptors is None
        or min(len(fi.points), len(fj.points)) < config.min_inliers
    ):
        return None
    predicted = _relative(pose_i, pose_j, width, height)
    near_px = config.margin_m() / pose_j.gsd_m + 2 * config.ransac_px
    every_i, every_j = np.arange(len(fi.points)), np.arange(len(fj.points))
    coarse_i = _strongest_in_overlap(fi.points, predicted, width, height, config.coarse_features)
    attempts = [use for use in (coarse_i, every_i) if len(use) >= config.min_inliers]
    if len(coarse_i) == len(every_i):
        attempts = attempts[:1]  # the coarse set is all of them: no second attempt
    found = None
    for use_i in attempts:
        a, b = _ratio_matches(fi, fj, use_i, every_j, config.ratio)
        if len(a) >= config.min_inliers:
            found = _verified_similarity(a, b, predicted, near_px, config)
        if found is not None:
            break
    if found is None:
        return None
    a, b = guided_matches(fi, fj, found[0], config)
    fitted = _verified_similarity(a, b, predicted, near_px, config)
    affine, kept = fitted if fitted is not None else found
    # Four points spanning the inliers carry the whole similarity into the solve.
    lo, hi = kept.min(axis=0), kept.max(axis=0)
    points_i = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
    points_j = points_i @ affine[:, :2].T + affine[:, 2]
    return PairMatch(i=i, j=j, points_i=points_i, points_j=points_j, inliers=len(kept))


# -- the global solve ------------------------------------------------------------------------------------


def solve_poses(
    poses: Sequence[FramePose],
    matches: Sequence[PairMatch],
    width: int,
    height: int,
    config: RegistrationConfig,
) -> tuple[list[FramePose], np.ndarray]:
    """All frames' poses at once: each match's points pulled together on the ground, each geotag a prior.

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

    idx_i = np.concatenate([np.full(len(m.points_i), m.i) for m in matches])
    idx_j = np.concatenate([np.full(len(m.points_j), m.j) for m in matches])
    arm_i = np.concatenate([ground(m.i, m.points_i) for m in matches]) - centres[idx_i]
    arm_j = np.concatenate([ground(m.j, m.points_j) for m in matches]) - centres[idx_j]
    # residual = (c_i + arm_i + t_i + alpha_i arm_i + beta_i J arm_i) - (the same for j), J a quarter turn.
    points = len(idx_i)
    rows, cols, vals = [], [], []
    for sign, idx, arm in ((1.0, idx_i, arm_i), (-1.0, idx_j, arm_j)):
        turned = np.stack([-arm[:, 1], arm[:, 0]], axis=1)
        for axis in range(2):
            r = 2 * np.arange(points) + axis
            for k, value in ((axis, np.ones(points)), (2, arm[:, axis]), (3, turned[:, axis])):
                rows.append(r)
                cols.append(4 * idx + k)
                vals.append(sign * value)
    pair_a = coo_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(2 * points, 4 * n)
    ).tocsr()
    pair_b = -((centres[idx_i] + arm_i) - (centres[idx_j] + arm_j)).ravel()
    match_sigma_m = config.match_sigma_px * gsd
    prior_w = np.tile(
        [
            1.0 / config.gnss_sigma_m**2,
            1.0 / config.gnss_sigma_m**2,
            1.0 / config.scale_sigma**2,
            1.0 / math.radians(config.yaw_sigma_deg) ** 2,
        ],
        n,
    )
    weights = np.full(2 * points, 1.0 / match_sigma_m**2)
    huber_m = config.huber_px * gsd
    x = np.zeros(4 * n)
    for _ in range(6):
        weighted = pair_a.multiply(weights[:, None]).tocsr()
        normal = (pair_a.T @ weighted).tocsc()
        normal.setdiag(normal.diagonal() + prior_w)
        x_new = spsolve(normal, weighted.T @ pair_b)
        residual = np.abs(pair_a @ x_new - pair_b).reshape(-1, 2).max(axis=1)
        huber = np.minimum(1.0, huber_m / np.maximum(residual, 1e-12)).repeat(2)
        weights = huber / match_sigma_m**2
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


# -- the whole registration ------------------------------------------------------------------------------


def register_frames(
    poses: Sequence[FramePose],
    load: Callable[[int], np.ndarray | None],
    width: int,
    height: int,
    config: RegistrationConfig,
    *,
    progress: ProgressCallback = no_progress,
) -> Registration:
    """Register frames given their geotag poses and a loader of their images (None: unreadable)."""

    poses = list(poses)
    margin = config.margin_m()
    t0 = time.perf_counter()
    pairs = candidate_pairs(poses, width, height, margin_m=margin)
    if not pairs:
        reason = (
            f"no two of the {len(poses)} frames overlap (by geotag, with a {margin:.1f} m margin for the "
            f"GNSS error); placed every frame at its geotag"
        )
        return Registration(poses=poses, fallback=list(range(len(poses))), skipped=reason)
    needed = sorted({k for pair in pairs for k in pair})
    detector = orb_detector(config)
    features: dict[int, Features] = {}
    progress("features", 0, len(needed))
    for done, index in enumerate(needed, start=1):
        image = load(index)
        if image is not None:
            features[index] = detect_features(image, config, detector)
        progress("features", done, len(needed))
    t1 = time.perf_counter()
    matches: list[PairMatch] = []
    progress("matching", 0, len(pairs))
    for done, (i, j) in enumerate(pairs, start=1):
        if i in features and j in features:
            match = match_pair(i, j, features[i], features[j], poses[i], poses[j], width, height, config)
            if match is not None:
                matches.append(match)
        progress("matching", done, len(pairs))
    t2 = time.perf_counter()
    linked = {k for m in matches for k in (m.i, m.j)}
    fallback = [k for k in range(len(poses)) if k not in linked]
    if not matches:
        return Registration(
            poses=poses,
            fallback=fallback,
            pairs_tried=len(pairs),
            skipped=f"none of the {len(pairs)} overlapping pairs matched (featureless or blurred "
            f"frames?); placed every frame at its geotag",
        )
    progress("solving", 0, 1)
    solved, _ = solve_poses(poses, matches, width, height, config)
    progress("solving", 1, 1)
    t3 = time.perf_counter()
    return Registration(
        poses=solved,
        fallback=fallback,
        pairs_tried=len(pairs),
        pairs_matched=len(matches),
        seconds={"features": t1 - t0, "matching": t2 - t1, "solving": t3 - t2},
    )


# -- against the truth -----------------------------------------------------------------------------------


def pose_error_px(estimated: FramePose, truth: FramePose, width: int, height: int) -> float:
    """How far a frame lies from where it should, in its pixels: the RMS over its four corners."""
    a = footprint(estimated, width, height)
    b = footprint(truth, width, height)
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))) / truth.gsd_m)


def true_pose(record: dict, camera, to_crs) -> FramePose | None:
    """A frame's true pose from the simulator's `true_lat`, `true_lon`, `true_alt`, `true_yaw` keys (the
    bridge's camera header, logged by the companion), or None when the log has none."""
    from ground_tools.frames import pose_of

    if record.get("true_lat") is None or record.get("true_lon") is None:
        return None
    return pose_of(
        {
            "lat": record["true_lat"],
            "lon": record["true_lon"],
            "alt": record.get("true_alt"),
            "yaw": record.get("true_yaw", record.get("yaw")),
        },
        camera,
        to_crs,
    )


def placement_errors_px(placements: Sequence[tuple[dict, FramePose]], camera, crs) -> np.ndarray:
    """Each placed frame's error against its true pose, in pixels (frames without a true pose left out)."""
    from mission.geodesy import WGS84, transformer

    to_crs = transformer(WGS84, crs)
    errors = []
    for record, pose in placements:
        truth = true_pose(record, camera, to_crs)
        if truth is not None:
            errors.append(pose_error_px(pose, truth, camera.width_px, camera.height_px))
    return np.array(errors)
