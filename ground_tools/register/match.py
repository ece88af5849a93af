"""Frame registration's features and matches: ORB features per frame, and a pair's matches verified
coarse to fine by a RANSAC similarity (ground_tools/register/registration.py ties the steps together)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ground_tools.frames import FramePose, frame_to_ground
from ground_tools.register.config import RegistrationConfig

_POPCOUNT = np.array([bin(byte).count("1") for byte in range(256)], dtype=np.uint8)  # set bits of a byte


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
