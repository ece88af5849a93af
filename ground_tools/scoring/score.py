"""`score`: stitch a flight log (or take a mosaic GeoTIFF), score it against its field, write score.json
and the figures. The scoring itself is ground_tools.scoring.mosaic_score; its grid and the field's rasters
ground_tools.scoring.grid; the segmentation ground_tools.scoring.tiled_segmentation.
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass
from pathlib import Path

from companion.perception.segmenter import DEFAULT_MODEL, load_segmenter
from ground_tools.frames import mission_frames
from ground_tools.scoring.grid import check_overlap, field_bounds_in, load_field_rasters
from ground_tools.scoring.mosaic_score import (
    DISPLAY_MAPS_FILE,
    display_maps,
    flight_summary,
    score_mosaic,
    write_display_maps,
)
from ground_tools.scoring.tiled_segmentation import SegmenterLike
from ground_tools.stitching.gcp import GcpList
from ground_tools.stitching.geotiff import Mosaic
from mission.errors import UserError
from mission.files import write_json_atomic
from mission.progress import ProgressCallback, no_progress

RESULT_FILE = "score.json"


def scoring_backend() -> str:
    """Scores are compared across flights and hosts, so the model runs in fp32 (bf16 or int8 would move IoU
    by host): OpenVINO at fp32 where it is installed (about twice onnxruntime's speed, the same labels to
    float rounding), else onnxruntime. Flying takes the fastest backend instead (docs/model.md)."""
    return "openvino-fp32" if importlib.util.find_spec("openvino") is not None else "onnxruntime"


def check_model_exists(model: Path | None) -> None:
    """A UserError now, rather than after the stitching, when the model file is missing."""
    path = Path(model) if model is not None else DEFAULT_MODEL
    if not path.is_file():
        which = "the shipped model" if model is None else "model"
        raise UserError(
            f"{which} {path} does not exist; pass --model NAME.onnx (written by `overfomo train`), "
            "or score a field without labels for coverage and SSIM only"
        )


@dataclass(kw_only=True)
class ScoreRun:
    """One `score` invocation's inputs (a flight log folder or a mosaic GeoTIFF) and where results go."""

    source: Path
    field_dir: Path
    out_dir: Path
    model: Path | None = None
    figures: bool = True
    ssim: bool = True
    display_maps: bool = False  # also write DISPLAY_MAPS_FILE (the evaluation's report draws from it)
    title: str = ""
    gcps: GcpList | None = None  # ground control points for stitching a log (ground_tools/stitching/gcp.py)
    true_poses: bool = False  # a simulated flight's frames at their true poses (stitch_log)


def run_score(
    run: ScoreRun, *, segmenter: SegmenterLike | None = None, progress: ProgressCallback = no_progress
) -> dict:
    """Stitch (when given a log), score and write `score.json` (+ figures) into run.out_dir.

    Everything is checked before anything is written; the JSON goes last, so its presence means done."""
    from companion.log.flight_log import FRAMES_FILE, read_flight_log
    from ground_tools.stitching.geotiff import read_mosaic, write_mosaic
    from ground_tools.stitching.stitch import stitch_log

    field_rasters = load_field_rasters(run.field_dir)
    needs_model = segmenter is None and bool(field_rasters.labels_path or field_rasters.labels_png)
    if needs_model:
        check_model_exists(run.model)  # before the stitching, so a missing model fails fast
    problems: list[str] = []
    flight = None
    frames_used = None
    source = Path(run.source)
    if source.is_dir():
        if not (source / FRAMES_FILE).exists():
            raise UserError(f"{source} is neither a flight log (no {FRAMES_FILE}) nor a mosaic GeoTIFF")
        flight = read_flight_log(source)
        stitched = stitch_log(source, gcps=run.gcps, true_poses=run.true_poses, progress=progress)
        problems += stitched.problems
        frames_used = stitched.frames_used
        mosaic = Mosaic(rgb=stitched.canvas.rgb, covered=stitched.canvas.covered, grid=stitched.grid, tags={})
        mosaic_path = run.out_dir / "mosaic.tif"
    elif source.is_file():
        mosaic = read_mosaic(source)
        mosaic_path = source
        log_folder = mosaic.tags.get("flight_log")
        if log_folder and (Path(log_folder) / FRAMES_FILE).exists():
            flight = read_flight_log(log_folder)
    else:
        raise UserError(f"{source} does not exist")
    check_overlap(mosaic, field_bounds_in(field_rasters, mosaic.grid.crs), field_rasters)
    if needs_model:
        segmenter = load_segmenter(run.model, scoring_backend())
    result = score_mosaic(mosaic, field_rasters, segmenter, with_ssim=run.ssim, progress=progress)
    problems += result.problems
    summary = dict(result.summary)
    summary["source"] = str(source)
    if flight is not None:  # where the frames were placed: the vehicle's geotags, or the simulator's truth
        summary["frames_placed_at"] = "true poses" if run.true_poses else "geotags"
    if segmenter is not None:
        summary["segmentation_backend"] = getattr(segmenter, "backend", type(segmenter).__name__)
    summary["mosaic"] = str(mosaic_path)
    if flight is not None:
        summary["flight"] = flight_summary(flight)
        summary["frames_used"] = frames_used
        excess = summary["flight"]["speed_excess_mps"]
        if excess is not None and excess > 0.3:
            problems.append(
                f"the vehicle flew faster than commanded: median excess {excess:.2f} m/s over the "
                "survey (a mission speed item overriding the companion's commands?)"
            )
    summary["problems"] = problems
    run.out_dir.mkdir(parents=True, exist_ok=True)
    if source.is_dir():
        write_mosaic(
            mosaic_path,
            mosaic.rgb,
            mosaic.covered,
            mosaic.grid,
            tags={"flight_log": source.resolve(), "frames_used": frames_used},
        )
    if run.display_maps:
        write_display_maps(run.out_dir / DISPLAY_MAPS_FILE, display_maps(result))
    if run.figures:
        from ground_tools.report.figures import save_flight_figures

        figures = save_flight_figures(
            result,
            mission_frames(flight) if flight else None,
            run.out_dir / "figures",
            title=run.title or field_rasters.name,
        )
        summary["figures"] = {k: str(v) for k, v in figures.items()}
    write_json_atomic(run.out_dir / RESULT_FILE, summary)
    return summary
