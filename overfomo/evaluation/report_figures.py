"""What the evaluation report's figures show, read from the run folder: each scored flight's SSIM
histogram, and every method's SSIM map and path for one field at the comparison speed (the maps the
scoring stage kept, or the mosaic scored again for a flight scored before they were kept).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

from overfomo.evaluation.paths import EvalPaths
from overfomo.evaluation.specs import EvalConfig, FlightSpec
from overfomo.evaluation.stages import FlightResult, comparison_speed

log = logging.getLogger(__name__)


def flight_ssim_histograms(paths: EvalPaths, results: list[FlightResult]) -> list[tuple[str, float, dict]]:
    """(method or "ideal", nominal speed, SSIM histogram) of every scored flight whose score.json has one."""
    out = []
    for result in results:
        if not result.ok or not paths.result(result.spec).is_file():
            continue
        try:
            hist = json.loads(paths.result(result.spec).read_text()).get("ssim_histogram")
        except (OSError, ValueError):
            continue
        if isinstance(hist, dict) and hist.get("edges") and hist.get("fraction"):
            out.append(("ideal" if result.spec.ideal else result.spec.method, result.spec.speed, hist))
    return out


def comparison_views(
    config: EvalConfig, paths: EvalPaths, fields: dict[str, Path], results: list[FlightResult]
):
    """The SSIM maps and paths of every method for one field at the paper's comparison speed, drawn from the
    maps the scoring stage kept; a flight scored before they were kept has its mosaic scored again."""
    from companion.log.flight_log import read_flight_log
    from ground_tools.frames import mission_frames
    from ground_tools.report.evaluation_figures import FlightView
    from ground_tools.scoring.mosaic_score import DISPLAY_MAPS_FILE

    candidates = [r.spec for r in results if r.ok and not r.spec.ideal]
    if not candidates:
        return None
    speed = comparison_speed([s.speed for s in candidates], config.ssim_speed)
    field_name = next(s.field for s in candidates if s.speed == speed)
    shown = [s for s in candidates if s.field == field_name and s.speed == speed]
    missing = [s.label for s in shown if not (paths.score(s) / DISPLAY_MAPS_FILE).is_file()]
    if missing:
        log.info(
            "no %s for %s (scored by an older version): scoring the mosaic again for the comparison figures",
            DISPLAY_MAPS_FILE,
            ", ".join(missing),
        )
    views = []
    for spec in shown:
        drawn = _flight_maps(spec, paths, fields, kept=spec.label not in missing)
        if drawn is None:
            continue
        maps, summary = drawn
        frames = mission_frames(read_flight_log(paths.log(spec))) if paths.log(spec).is_dir() else []
        views.append(
            FlightView(
                label=f"{spec.method} (mean SSIM {summary.get('ssim_mean') or 0:.3f})",
                grid=maps.grid,
                ssim_map=maps.ssim_map,
                ssim_histogram=summary.get("ssim_histogram"),
                frames=frames,
                background=maps.background,
            )
        )
    return (field_name, speed, views) if views else None


def _flight_maps(spec: FlightSpec, paths: EvalPaths, fields: dict[str, Path], *, kept: bool):
    """(DisplayMaps, score summary) of a scored flight: the ones its scoring kept, else its mosaic scored
    again (segmenting nothing); None when neither is possible (no mosaic, or no field folder here)."""
    from ground_tools.scoring.grid import load_field_rasters
    from ground_tools.scoring.mosaic_score import (
        DISPLAY_MAPS_FILE,
        display_maps,
        read_display_maps,
        score_mosaic,
    )
    from ground_tools.stitching.geotiff import read_mosaic

    if kept:
        try:
            return read_display_maps(paths.score(spec) / DISPLAY_MAPS_FILE), json.loads(
                paths.result(spec).read_text()
            )
        except (OSError, ValueError, KeyError) as exc:
            log.warning(
                "%s: unreadable %s (%s): scoring the mosaic again", spec.label, DISPLAY_MAPS_FILE, exc
            )
    mosaic_path = paths.score(spec) / "mosaic.tif"
    if not mosaic_path.is_file() or spec.field not in fields:  # e.g. a report redrawn without the fields
        return None
    scored = score_mosaic(read_mosaic(mosaic_path), load_field_rasters(fields[spec.field]), None)
    return display_maps(scored), scored.summary
