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
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from ground_tools.frames import FramePose
from ground_tools.register.config import DEFAULT_GNSS_SIGMA_M, RegistrationConfig
from ground_tools.register.match import (
    Features,
    PairMatch,
    detect_features,
    guided_matches,
    match_pair,
    orb_detector,
    read_grey,
)
from ground_tools.register.pairs import candidate_pairs, footprint
from ground_tools.register.solve import GroundAnchor, apply_correction, solve_poses
from mission.progress import ProgressCallback, no_progress

# The registration's public names, wherever each step lives: callers import them from here.
__all__ = [
    "DEFAULT_GNSS_SIGMA_M",
    "Features",
    "GroundAnchor",
    "PairMatch",
    "Registration",
    "RegistrationConfig",
    "apply_correction",
    "candidate_pairs",
    "detect_features",
    "footprint",
    "guided_matches",
    "match_pair",
    "orb_detector",
    "placement_errors_px",
    "pose_error_px",
    "read_grey",
    "register_frames",
    "solve_poses",
    "true_pose",
]

log = logging.getLogger(__name__)


@dataclass(kw_only=True)
class Registration:
    poses: list[FramePose]
    fallback: list[int]  # frames no verified pair reached: left at their geotags
    pairs_tried: int = 0
    pairs_matched: int = 0
    anchors: int = 0  # ground control point observations in the solve
    skipped: str | None = None  # why registration did not run at all
    seconds: dict[str, float] = field(default_factory=dict)

    def summary(self) -> str:
        if self.skipped:
            return f"registration skipped: {self.skipped}"
        return (
            f"registered {len(self.poses) - len(self.fallback)} of {len(self.poses)} frames "
            f"({self.pairs_matched} of {self.pairs_tried} candidate pairs matched); "
            f"{len(self.fallback)} frame(s) with too few matches kept their geotags"
            + (
                f"; tied to the ground by {self.anchors} ground control point observation(s)"
                if self.anchors
                else ""
            )
        )


# -- the whole registration ------------------------------------------------------------------------------


def register_frames(
    poses: Sequence[FramePose],
    load: Callable[[int], np.ndarray | None],
    width: int,
    height: int,
    config: RegistrationConfig,
    *,
    anchors: Sequence[GroundAnchor] = (),
    progress: ProgressCallback = no_progress,
) -> Registration:
    """Register frames given their geotag poses and a loader of their images (None: unreadable), and the
    ground control points seen in them (`anchors`, ground_tools/stitching/gcp.py), which tie the block to the ground."""

    poses = list(poses)
    margin = config.margin_m()
    t0 = time.perf_counter()
    pairs = candidate_pairs(poses, width, height, margin_m=margin)
    if not pairs and not anchors:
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
    linked = {k for m in matches for k in (m.i, m.j)} | {a.frame for a in anchors}
    fallback = [k for k in range(len(poses)) if k not in linked]
    if not matches and not anchors:
        return Registration(
            poses=poses,
            fallback=fallback,
            pairs_tried=len(pairs),
            skipped=f"none of the {len(pairs)} overlapping pairs matched (featureless or blurred "
            f"frames?); placed every frame at its geotag",
        )
    progress("solving", 0, 1)
    solved, _ = solve_poses(poses, matches, width, height, config, anchors)
    progress("solving", 1, 1)
    t3 = time.perf_counter()
    return Registration(
        poses=solved,
        fallback=fallback,
        pairs_tried=len(pairs),
        pairs_matched=len(matches),
        anchors=len(anchors),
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
