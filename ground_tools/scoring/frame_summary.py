"""Frame-by-frame scores (ground_tools.scoring.frame_scores) pooled and written: per flight and per
motion-blur bin, over the vegetated frames (the mean of per-frame IoU and the pooled IoU, sum of
intersections / sum of unions), and the outputs of `overfomo frame-iou`: frame_iou.csv (one row per frame),
frame_iou.md (the tables) and frame_iou.png (IoU against blur). The aggregation is pure.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from ground_tools.report.document import fmt, markdown_table
from ground_tools.scoring.frame_scores import FrameScore

CSV_FILE = "frame_iou.csv"
TABLE_FILE = "frame_iou.md"
FIGURE_FILE = "frame_iou.png"
DEFAULT_MIN_CR = 0.1  # a vegetated frame: at least a tenth of its ground is crop or weed
# Bins 0 (flown without blur), (0, 1] (a kernel of at most 1 px: sharp too, e.g. the paper's law below 2 m/s),
# (1, 2], (2, 4], ..., above 12 px.
DEFAULT_BLUR_EDGES_PX = (0.0, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0)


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
