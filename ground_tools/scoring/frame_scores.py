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

Per frame the records keep the intersections and unions of crop and weed, so that the aggregation can pool
them (sum of intersections / sum of unions): per-frame weed IoU is noisy on frames with few weed pixels.
"""

from __future__ import annotations

import csv
import io
import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from ground_tools.frames import mission_frames
from ground_tools.report.document import fmt, markdown_table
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

CSV_FILE = "frame_iou.csv"
TABLE_FILE = "frame_iou.md"
FIGURE_FILE = "frame_iou.png"
DEFAULT_MIN_CR = 0.1  # a vegetated frame: at least a tenth of its ground is crop or weed
# Bins 0 (flown without blur), (0, 1] (a kernel of at most 1 px: sharp too, e.g. the paper's law below 2 m/s),
# (1, 2], (2, 4], ..., above 12 px.
DEFAULT_BLUR_EDGES_PX = (0.0, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0)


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


# --- aggregation (pure) -----------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class IouSummary:
    """Frames pooled: how many, their mean per-frame IoU (over frames where the class has one) and the
    pooled IoU (sum of intersections / sum of unions), per class."""

    label: str
    frames: int
    mean_blur_px: float | None
    mean_iou_crop: float | None
    mean_iou_weed: float | None
    pooled_iou_crop: float | None
    pooled_iou_weed: float | None
    frames_with_weed: int  # frames with a weed IoU (weed in the truth or the prediction)


def _mean(values: list[float]) -> float | None:
    return float(np.mean(values)) if values else None


def summarise(label: str, scores: Sequence[FrameScore]) -> IouSummary:
    def pooled(inter: int, union: int) -> float | None:
        return inter / union if union else None

    weed = [s.iou_weed for s in scores if s.iou_weed is not None]
    return IouSummary(
        label=label,
        frames=len(scores),
        mean_blur_px=_mean([s.blur_px for s in scores]),
        mean_iou_crop=_mean([s.iou_crop for s in scores if s.iou_crop is not None]),
        mean_iou_weed=_mean(weed),
        pooled_iou_crop=pooled(sum(s.inter_crop for s in scores), sum(s.union_crop for s in scores)),
        pooled_iou_weed=pooled(sum(s.inter_weed for s in scores), sum(s.union_weed for s in scores)),
        frames_with_weed=len(weed),
    )


def blur_bin_label(blur_px: float, edges: Sequence[float]) -> tuple[int, str]:
    """(index, label) of the blur bin holding `blur_px`: the first edge exactly (no blur), then (lo, hi]
    between edges, then above the last."""
    if blur_px <= edges[0]:
        return 0, f"{edges[0]:g}"
    for index, (low, high) in enumerate(zip(edges[:-1], edges[1:], strict=True), start=1):
        if blur_px <= high:
            return index, f"({low:g}, {high:g}]"
    return len(edges), f"> {edges[-1]:g}"


def vegetated(scores: Sequence[FrameScore], min_cr: float) -> list[FrameScore]:
    return [s for s in scores if s.true_cr >= min_cr]


def bin_by_blur(
    scores: Sequence[FrameScore],
    *,
    min_cr: float = DEFAULT_MIN_CR,
    edges: Sequence[float] = DEFAULT_BLUR_EDGES_PX,
) -> list[IouSummary]:
    """The vegetated frames (true cr >= min_cr) grouped by blur length, in blur order; empty bins left out."""
    if not edges or any(b <= a for a, b in zip(edges[:-1], edges[1:], strict=False)):
        raise ValueError(f"blur bin edges must increase, got {list(edges)}")
    groups: dict[tuple[int, str], list[FrameScore]] = {}
    for score in vegetated(scores, min_cr):
        groups.setdefault(blur_bin_label(score.blur_px, edges), []).append(score)
    return [summarise(key[1], groups[key]) for key in sorted(groups)]


def by_flight(scores: Sequence[FrameScore], *, min_cr: float = DEFAULT_MIN_CR) -> list[IouSummary]:
    """The vegetated frames grouped by field and flight, in the order met."""
    groups: dict[str, list[FrameScore]] = {}
    for score in vegetated(scores, min_cr):
        groups.setdefault(f"{score.field} {score.flight}", []).append(score)
    return [summarise(label, group) for label, group in groups.items()]


# --- outputs ----------------------------------------------------------------------------------------------

CSV_COLUMNS = (
    *(f.name for f in fields(FrameScore) if not f.name.startswith(("inter_", "union_"))),
    "iou_crop",
    "iou_weed",
    "inter_crop",
    "union_crop",
    "inter_weed",
    "union_weed",
)


def csv_text(scores: Sequence[FrameScore]) -> str:
    """One row per frame."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=CSV_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for score in scores:
        row = asdict(score) | {"iou_crop": score.iou_crop, "iou_weed": score.iou_weed}
        writer.writerow({k: "" if row[k] is None else _csv_value(row[k]) for k in CSV_COLUMNS})
    return out.getvalue()


def _csv_value(value):
    return round(value, 6) if isinstance(value, float) else value


def _summary_rows(summaries: Sequence[IouSummary]) -> list[list[str]]:
    return [
        [
            s.label,
            str(s.frames),
            fmt(s.mean_blur_px, 2),
            fmt(s.mean_iou_crop),
            fmt(s.mean_iou_weed),
            fmt(s.pooled_iou_crop),
            fmt(s.pooled_iou_weed),
            str(s.frames_with_weed),
        ]
        for s in summaries
    ]


def markdown_report(
    scores: Sequence[FrameScore],
    *,
    min_cr: float,
    every: int,
    sources: Sequence[str],
    blur_notes: Sequence[str],
) -> str:
    header = [
        "frames",
        "mean blur (px)",
        "mean IoU crop",
        "mean IoU weed",
        "pooled IoU crop",
        "pooled IoU weed",
    ]
    header.append("frames with weed IoU")
    kept = vegetated(scores, min_cr)
    lines = [
        "# Per-frame IoU against motion blur",
        "",
        f"{len(scores)} survey frames scored ({'all' if every == 1 else f'one in {every}'}), "
        f"{len(kept)} of them vegetated "
        f"(true cr >= {min_cr:g}); the tables hold the vegetated ones. Mean IoU averages the frames' own "
        "IoU (frames where the class is absent from truth and prediction have none); pooled IoU is the sum of "
        "the intersections over the sum of the unions, the steadier number for weed.",
        "",
        "Sources: " + ", ".join(sources) + ".",
        "",
        *(f"- {note}" for note in blur_notes),
        "",
        "## By blur length (px)",
        "",
        markdown_table(["blur (px)", *header], _summary_rows(bin_by_blur(scores, min_cr=min_cr))),
        "",
        "## By flight",
        "",
        markdown_table(["flight", *header], _summary_rows(by_flight(scores, min_cr=min_cr))),
        "",
    ]
    return "\n".join(lines)


def draw_figure(scores: Sequence[FrameScore], *, min_cr: float):
    """IoU crop and weed against blur length: the vegetated frames as faint points, the pooled IoU per blur
    bin as a line (at the bin's mean blur)."""
    from ground_tools.report.figures import legend_if_any, pyplot

    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    kept = vegetated(scores, min_cr)
    bins = bin_by_blur(scores, min_cr=min_cr)
    classes: tuple[tuple[str, str, Callable[[FrameScore], float | None]], ...] = (
        ("crop", "tab:green", lambda s: s.iou_crop),
        ("weed", "tab:red", lambda s: s.iou_weed),
    )
    for ax, (name, colour, iou) in zip(axes, classes, strict=True):
        points = [(s.blur_px, iou(s)) for s in kept if iou(s) is not None]
        if points:
            ax.scatter(*zip(*points, strict=True), s=8, alpha=0.25, color=colour, label="frame")
        line = [(b.mean_blur_px, getattr(b, f"pooled_iou_{name}")) for b in bins]
        line = [(x, y) for x, y in line if y is not None]
        if line:
            ax.plot(*zip(*line, strict=True), "o-", color="black", label="pooled per blur bin")
        ax.set_title(f"IoU {name}")
        ax.set_xlabel("motion blur (px)")
        ax.set_ylim(0.0, 1.0)
        ax.grid(alpha=0.3)
        legend_if_any(ax)
    axes[0].set_ylabel(f"IoU (frames with true cr >= {min_cr:g})")
    fig.tight_layout()
    return fig


def write_outputs(
    out_dir: Path, scores: Sequence[FrameScore], *, min_cr: float, every: int, sources, blur_notes
) -> list[Path]:
    """frame_iou.csv, frame_iou.md and frame_iou.png in `out_dir`, each written whole or not at all."""
    from ground_tools.report.figures import save_figure
    from mission.files import write_text_atomic

    report = markdown_report(scores, min_cr=min_cr, every=every, sources=sources, blur_notes=blur_notes)
    figure = draw_figure(scores, min_cr=min_cr)
    paths = [
        write_text_atomic(out_dir / CSV_FILE, csv_text(scores)),
        write_text_atomic(out_dir / TABLE_FILE, report),
    ]
    paths.append(save_figure(figure, out_dir / FIGURE_FILE))
    return paths
