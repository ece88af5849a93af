"""Frame-by-frame scores of simulated flights: each survey frame's segmentation against the ground truth
under it, and those scores binned by the frame's motion-blur length (issue #12: IoU against blur).

The truth under a frame is the field's labels seen as the camera emulator (sitl_bridge.camera.emulator) sees the
orthomosaic: reduced to the camera's GSD with the project's one label rule (mission.resample: the class
covering most of a camera pixel; label 255, outside a twin's outline, is background), then sampled at the
frame's TRUE pose (the bridge's camera header that the companion logs as `true_lat`, `true_lon`,
`true_alt`, `true_yaw`) through the emulator's footprint (mission.footprint.frame_to_raster), nearest pixel;
off the raster is background. A frame's blur length is the bridge's: the `blur_px` of its camera header, as
the companion logs it; in older logs `frame_blur_px` at the frame's true speed and altitude, 0 for a flight
the bridge rendered without blur (the evaluation's ideal flight, read from sitl.log's command line).

Per frame the records keep the intersections and unions of crop and weed, so that the aggregation
(ground_tools.scoring.frame_summary) can pool them (sum of intersections / sum of unions): per-frame weed IoU is noisy on frames with few weed pixels.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ground_tools.frames import mission_frames
from ground_tools.scoring.metrics import BACKGROUND, CROP, WEED, confusion_matrix
from ground_tools.scoring.tiled_segmentation import SegmenterLike
from ground_tools.stitching.stitch import ALTITUDE_TOLERANCE
from mission.camera import CameraModel
from mission.errors import UserError
from mission.footprint import frame_to_raster
from mission.progress import ProgressCallback, no_progress
from mission.resample import NUM_LABEL_CLASSES, reduced_transform, resolve_labels
from sitl_bridge.camera.emulator import PREREDUCE_BELOW, frame_blur_px, frame_gsd_m

logger = logging.getLogger(__name__)


# --- the ground truth under a frame -------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class TruePose:
    """Where the simulator's camera really was for a frame: WGS84 degrees, metres above home, heading in
    degrees clockwise from true north, ground speed."""

    lat: float
    lon: float
    alt: float
    yaw_deg: float
    speed_mps: float


def true_pose_of(record: dict) -> TruePose | None:
    """A frame record's true pose, or None when the log has none (a real flight) or it is not finite."""
    try:
        values = [
            float(record[key])
            for key in ("true_lat", "true_lon", "true_alt", "true_yaw")
            if record.get(key) is not None
        ]
        speed = float(record.get("true_speed", record.get("speed")) or 0.0)
    except (TypeError, ValueError):
        return None
    if len(values) != 4 or not all(math.isfinite(v) for v in (*values, speed)):
        return None
    lat, lon, alt, yaw = values
    return TruePose(lat=lat, lon=lon, alt=alt, yaw_deg=yaw, speed_mps=speed)


class FieldTruth:
    """A field's labels reduced to the camera's GSD as the camera emulator reduces the orthomosaic, ready to
    be rendered under frames."""

    def __init__(self, labels: np.ndarray, transform, crs, camera: CameraModel, *, name: str = ""):
        from pyproj import CRS

        from mission.geodesy import WGS84, transformer

        raster_gsd = float(math.hypot(transform.a, transform.d))
        labels = np.where(labels < NUM_LABEL_CLASSES, labels, BACKGROUND).astype(np.uint8)
        if raster_gsd < PREREDUCE_BELOW * camera.gsd_m:  # the emulator's pre-reduction (load_mosaic)
            reduced = resolve_labels(labels, raster_gsd / camera.gsd_m)
            transform = reduced_transform(transform, labels.shape, reduced.shape)
            labels = reduced
        self.labels = labels
        self.transform = transform
        self.camera = camera
        self.name = name
        self._to_raster = transformer(WGS84, CRS.from_user_input(crs))

    @classmethod
    def from_field_dir(cls, folder: str | Path, camera: CameraModel) -> FieldTruth:
        """The labels of a field folder. FieldError when it has none."""
        from mission.ground_truth import read_field_labels

        field_labels = read_field_labels(folder)
        name = Path(folder).resolve().name  # as an evaluation names it: OUT/fields/FIELD
        return cls(field_labels.labels, field_labels.transform, field_labels.crs, camera, name=name)

    def render(self, pose: TruePose) -> np.ndarray:
        """The camera's H x W labels at `pose` (nearest label pixel, background off the raster)."""
        import cv2

        cam = self.camera
        matrix = frame_to_raster(
            self.transform,
            self._to_raster,
            cam,
            lat=pose.lat,
            lon=pose.lon,
            yaw_deg=pose.yaw_deg,
            alt=pose.alt,
        )
        return cv2.warpAffine(
            self.labels,
            matrix,
            (cam.width_px, cam.height_px),
            flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=BACKGROUND,
        )


# --- one frame's scores -----------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class BlurSetting:
    """How the bridge blurred a flight's frames (`overfomo sitl --no-blur`, `--exposure`), and where that was
    read from."""

    blur: bool = True
    exposure_s: float | None = None
    source: str = "the bridge's default"


def _logged_blur_px(record: dict) -> float | None:
    """The blur the bridge's camera header gave the frame, as the companion logs it (`blur_px`); None in
    logs from before it was logged."""
    value = record.get("blur_px")
    return float(value) if isinstance(value, int | float) and math.isfinite(value) else None


def frame_blur_length(pose: TruePose, camera: CameraModel, setting: BlurSetting) -> float:
    """The blur length the bridge rendered a frame with, in px: 0 for a flight flown without blur."""
    if not setting.blur:
        return 0.0
    return frame_blur_px(camera, pose.speed_mps, pose.alt, setting.exposure_s)


@dataclass(frozen=True, kw_only=True)
class FrameScore:
    """One frame's segmentation against its truth. IoU is None for a class absent from both."""

    field: str
    flight: str
    nominal_mps: float | None
    seq: int
    speed_mps: float
    blur_px: float
    true_cr: float
    inter_crop: int
    union_crop: int
    inter_weed: int
    union_weed: int

    @property
    def iou_crop(self) -> float | None:
        return self.inter_crop / self.union_crop if self.union_crop else None

    @property
    def iou_weed(self) -> float | None:
        return self.inter_weed / self.union_weed if self.union_weed else None


def overlap_counts(predicted: np.ndarray, truth: np.ndarray) -> dict[str, int]:
    """Intersection and union pixel counts of crop and weed between two H x W label maps."""
    matrix = confusion_matrix(predicted, truth)  # [true, predicted]
    counts = {}
    for name, cls in (("crop", CROP), ("weed", WEED)):
        inter = int(matrix[cls, cls])
        counts[f"inter_{name}"] = inter
        counts[f"union_{name}"] = int(matrix[cls, :].sum() + matrix[:, cls].sum()) - inter
    return counts


def vegetation_share(labels: np.ndarray) -> float:
    """The true cr: the share of a label map's pixels that are crop or weed."""
    return float(np.count_nonzero(labels != BACKGROUND)) / max(1, labels.size)


def survey_frames(flight, camera: CameraModel, *, every: int = 1) -> list[tuple[dict, TruePose]]:
    """The survey frames of a flight log that a frame score needs (an image and a true pose), as the stitcher
    keeps them (between mission_start and mission_finished, within its altitude tolerance), every
    `every`-th one."""
    kept = []
    for record in mission_frames(flight):
        pose = true_pose_of(record)
        if pose is None or not record.get("image"):
            continue
        if abs(frame_gsd_m(camera, pose.alt) / camera.gsd_m - 1.0) > ALTITUDE_TOLERANCE:
            continue
        kept.append((record, pose))
    return kept[::every]


def nominal_speed(metadata: dict) -> float | None:
    """The flight's nominal speed (m/s) from its flight.json law, or None."""
    law = metadata.get("law")
    value = law.get("nominal_mps") if isinstance(law, dict) else None
    return float(value) if isinstance(value, int | float) and math.isfinite(value) else None


def score_flight(
    flight,
    frames: Sequence[tuple[dict, TruePose]],
    truth: FieldTruth,
    segmenter: SegmenterLike,
    *,
    flight_name: str,
    blur: BlurSetting,
    progress: ProgressCallback = no_progress,
) -> list[FrameScore]:
    """Segment each frame (from `survey_frames`) and score it against the truth at its true pose."""
    camera = truth.camera
    nominal = nominal_speed(flight.metadata)
    task = f"{truth.name} {flight_name}"
    scores = []
    progress(task, 0, len(frames))
    for done, (record, pose) in enumerate(frames, start=1):
        image = flight.load_image(record)
        if image is None:
            logger.warning(
                "%s: frame %s has no readable image; left it out", flight.folder, record.get("seq")
            )
            progress(task, done, len(frames))
            continue
        if image.shape[:2] != (camera.height_px, camera.width_px):
            raise UserError(
                f"{flight.image_path(record)} is {image.shape[1]} x {image.shape[0]} px but the log's camera "
                f"is {camera.width_px} x {camera.height_px} px"
            )
        expected = truth.render(pose)
        predicted = np.argmax(segmenter.probabilities(image), axis=-1).astype(np.uint8)
        scores.append(
            FrameScore(
                field=truth.name,
                flight=flight_name,
                nominal_mps=nominal,
                seq=int(record.get("seq", -1)),
                speed_mps=pose.speed_mps,
                blur_px=logged_blur
                if (logged_blur := _logged_blur_px(record)) is not None
                else frame_blur_length(pose, camera, blur),
                true_cr=vegetation_share(expected),
                **overlap_counts(predicted, expected),
            )
        )
        progress(task, done, len(frames))
    return scores
