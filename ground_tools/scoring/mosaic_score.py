"""Score a mosaic against its field: IoU per class, coverage, SSIM, and the flight's summary.

IoU is taken over the pixels of the scoring grid (ground_tools.scoring.grid) inside the field outline where
the labels are known. A field without labels still gets coverage and SSIM (a partial result).
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pyproj import CRS

from ground_tools.frames import camera_of_log, mission_frames, mission_window
from ground_tools.report.figures import display_background, display_step
from ground_tools.scoring.grid import (
    FieldRasters,
    check_overlap,
    field_bounds_in,
    labels_from_png,
    rasterize_outline,
    resample_onto,
    scoring_grid,
)
from ground_tools.scoring.metrics import (
    CROP,
    WEED,
    coverage_fraction,
    iou_per_class,
    ssim_histogram,
    ssim_map,
)
from ground_tools.scoring.tiled_segmentation import SegmenterLike, segment_tiled
from ground_tools.stitching.geotiff import Mosaic
from ground_tools.stitching.mosaic import MosaicGrid
from mission.errors import FieldError
from mission.files import atomic_path
from mission.progress import ProgressCallback, no_progress


@dataclass(kw_only=True)
class ScoreResult:
    """Everything `score` reports; arrays stay in memory for the figures, the JSON has the numbers."""

    summary: dict
    grid: MosaicGrid
    covered: np.ndarray
    region: np.ndarray
    predicted: np.ndarray | None = None
    truth: np.ndarray | None = None
    reference_rgb: np.ndarray | None = None
    mosaic_rgb: np.ndarray | None = None
    ssim_map: np.ndarray | None = None
    problems: list[str] = field(default_factory=list)


DISPLAY_MAPS_FILE = "display_maps.npz"


@dataclass(kw_only=True)
class DisplayMaps:
    """What a scored flight's map figures draw, at display resolution (ground_tools.report.figures.display_step):
    small enough to keep next to score.json, so that the evaluation's report draws a flight's SSIM map and
    path without scoring its mosaic again."""

    grid: MosaicGrid  # the scoring grid (the figures' extent and the path's coordinates)
    background: np.ndarray  # uint8 RGB: the reference (or the mosaic), grey outside the field
    ssim_map: np.ndarray | None  # float32, NaN where not scored


def display_maps(result: ScoreResult) -> DisplayMaps:
    ssim = None
    if result.ssim_map is not None:
        step = display_step(result.ssim_map.shape)
        ssim = np.ascontiguousarray(result.ssim_map[::step, ::step])
    return DisplayMaps(grid=result.grid, background=display_background(result), ssim_map=ssim)


def write_display_maps(path: Path, maps: DisplayMaps) -> Path:
    """An .npz (compressed; float32 SSIM kept exact, so the figures drawn from it are the same)."""
    g = maps.grid
    arrays = {
        "background": maps.background,
        "crs_wkt": np.array(g.crs.to_wkt()),
        "origin_gsd": np.array([g.west, g.north, g.gsd_m], np.float64),
        "size_px": np.array([g.width, g.height], np.int64),
    }
    if maps.ssim_map is not None:
        arrays["ssim_map"] = maps.ssim_map
    with atomic_path(path) as staged, open(staged, "wb") as fh:
        np.savez_compressed(fh, **arrays)
    return path


def read_display_maps(path: Path) -> DisplayMaps:
    """The maps `write_display_maps` wrote; OSError / ValueError / KeyError when the file is not one."""
    try:
        return _read_display_maps(path)
    except zipfile.BadZipFile as exc:  # a truncated or damaged file
        raise ValueError(f"{path} is damaged ({exc})") from None


def _read_display_maps(path: Path) -> DisplayMaps:
    with np.load(path, allow_pickle=False) as data:
        west, north, gsd_m = (float(v) for v in data["origin_gsd"])
        width, height = (int(v) for v in data["size_px"])
        grid = MosaicGrid(
            crs=CRS.from_wkt(str(data["crs_wkt"])),
            west=west,
            north=north,
            gsd_m=gsd_m,
            width=width,
            height=height,
        )
        return DisplayMaps(
            grid=grid,
            background=data["background"],
            ssim_map=data["ssim_map"] if "ssim_map" in data.files else None,
        )


def flight_summary(flight) -> dict:
    """Flight time and speeds from a flight log (companion.log.flight_log.FlightLog). Flight time is the
    survey's, mission start to finish; without those events, the span of the frames' times."""
    window = mission_window(flight)
    frames = mission_frames(flight)
    times = [float(f["t"]) for f in flight.frames if isinstance(f.get("t"), int | float)]
    speeds = [float(f["speed"]) for f in frames if isinstance(f.get("speed"), int | float)]
    cmds = [float(f["speed_cmd"]) for f in frames if isinstance(f.get("speed_cmd"), int | float)]
    if window is not None:
        flight_time, source = window[1] - window[0], "events"
    elif len(times) >= 2:
        flight_time, source = max(times) - min(times), "frames"
    else:
        flight_time, source = None, None
    law = flight.metadata.get("law")
    # Did the vehicle obey the commands? It may fly slower than commanded (turns, acceleration) but never
    # faster: the median excess of a frame's speed over the command sent after the frame before, at the
    # survey altitude. A mission DO_CHANGE_SPEED item overriding the companion's command shows up here.
    survey_alt = camera_of_log(flight.metadata).altitude_m
    excess = [
        max(0.0, float(b["speed"]) - float(a["speed_cmd"]))
        for a, b in zip(frames, frames[1:], strict=False)
        if isinstance(a.get("speed_cmd"), int | float)
        and isinstance(b.get("speed"), int | float)
        and isinstance(b.get("alt"), int | float)
        and abs(b["alt"] - survey_alt) < 0.1 * survey_alt
    ]
    return {
        "speed_excess_mps": float(np.median(excess)) if excess else None,
        "flight_time_s": flight_time,
        "flight_time_from": source,
        "frames": len(flight.frames),
        "survey_frames": len(frames),
        "mean_speed_mps": float(np.mean(speeds)) if speeds else None,
        "mean_speed_cmd_mps": float(np.mean(cmds)) if cmds else None,
        "min_speed_cmd_mps": float(np.min(cmds)) if cmds else None,
        "max_speed_cmd_mps": float(np.max(cmds)) if cmds else None,
        "law": law if isinstance(law, dict | str) else None,
    }


def score_mosaic(
    mosaic: Mosaic,
    field_rasters: FieldRasters,
    segmenter: SegmenterLike | None,
    *,
    with_ssim: bool = True,
    progress: ProgressCallback = no_progress,
) -> ScoreResult:
    """Score one mosaic. Without labels (or without a segmenter) the result is partial: coverage and SSIM."""
    problems: list[str] = []
    bounds = field_bounds_in(field_rasters, mosaic.grid.crs)
    check_overlap(mosaic, bounds, field_rasters)
    sg = scoring_grid(mosaic.grid, bounds)
    grid = sg.grid
    top, left = sg.mosaic_offset
    rgb = np.zeros((grid.height, grid.width, 3), np.uint8)
    covered = np.zeros((grid.height, grid.width), bool)
    rgb[top : top + mosaic.grid.height, left : left + mosaic.grid.width] = mosaic.rgb
    covered[top : top + mosaic.grid.height, left : left + mosaic.grid.width] = mosaic.covered

    truth = known = None
    if field_rasters.labels_path is not None:
        labels, known = resample_onto(field_rasters.labels_path, grid, bands=[1], categorical=True)
        truth = labels[..., 0]
        known &= truth <= WEED
    elif field_rasters.labels_png is not None:
        truth, known = labels_from_png(field_rasters, grid)
    else:
        problems.append(
            f"field {field_rasters.folder} has no labels.tif: IoU not computed (coverage and SSIM only)"
        )
    reference = ref_known = None
    if field_rasters.ortho_path is not None:
        reference, ref_known = resample_onto(
            field_rasters.ortho_path, grid, bands=[1, 2, 3], categorical=False
        )
    else:
        problems.append(f"field {field_rasters.folder} has no orthomosaic.tif: SSIM not computed")

    data_known = known if known is not None else ref_known
    region = data_known.copy()
    if field_rasters.outline_wgs84 is not None:
        region &= rasterize_outline(field_rasters.outline_wgs84, grid)
    if not region.any():
        raise FieldError(f"field {field_rasters.folder}: its outline and rasters do not overlap")

    summary: dict = {
        "field": field_rasters.name,
        "field_folder": str(field_rasters.folder),
        "gsd_m": grid.gsd_m,
        "grid_px": [grid.width, grid.height],
        "coverage": coverage_fraction(covered, region),
    }
    predicted = None
    if truth is not None and segmenter is None:
        problems.append("no segmentation model given: IoU not computed")
    if truth is not None and segmenter is not None:
        predicted = segment_tiled(rgb, covered, segmenter, progress=progress)
        iou = iou_per_class(predicted, truth, covered=covered, valid=region)
        summary["iou"] = {"crop": iou[CROP], "weed": iou[WEED]}
        summary["truth_fraction"] = {
            "crop": float(np.count_nonzero((truth == CROP) & region)) / int(np.count_nonzero(region)),
            "weed": float(np.count_nonzero((truth == WEED) & region)) / int(np.count_nonzero(region)),
        }
    else:
        summary["iou"] = None
    ssim_full = None
    if reference is not None and with_ssim:
        mask = covered & ref_known & region
        if mask.any():
            ssim = ssim_map(reference, rgb, mask=mask)
            summary["ssim_mean"] = ssim.mean
            summary["ssim_histogram"] = ssim_histogram(ssim)
            ssim_full = ssim.map
        else:
            summary["ssim_mean"] = None
            problems.append("no covered pixel lies where the field's orthomosaic has data: SSIM not computed")
    else:
        summary["ssim_mean"] = None
    summary["partial"] = summary["iou"] is None or summary["ssim_mean"] is None
    return ScoreResult(
        summary=summary,
        grid=grid,
        covered=covered,
        region=region,
        predicted=predicted,
        truth=truth,
        reference_rgb=reference,
        mosaic_rgb=rgb,
        ssim_map=ssim_full,
        problems=problems,
    )
