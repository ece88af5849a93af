"""The evaluation's summary: the table per speed and method, the plain comparison with STC-PA, the paired
differences over the fields with bootstrap intervals, the paper's figures and report.md / report.html (drawn
by ground_tools.report.evaluation_figures and ground_tools.report.document). `report_from_results` redraws all of it from
OUT/results.json without flying."""

from __future__ import annotations

import json
import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ground_tools.report.document import fmt
from mission.errors import UserError
from overfomo.evaluation.paths import EvalPaths
from overfomo.evaluation.specs import METHODS, EvalConfig, FlightSpec
from overfomo.evaluation.stages import FlightResult, comparison_speed

log = logging.getLogger(__name__)

BASELINE = "stc-pa"
PAIRED_METRICS = (
    ("iou_crop", "IoU crop", 3),
    ("iou_weed", "IoU weed", 3),
    ("flight_time_s", "flight time (s)", 1),
)
BOOTSTRAP_RESAMPLES = 10_000
BOOTSTRAP_SEED = 12  # fixed: the same results give the same intervals
ZERO_TOLERANCE = 1e-9  # an interval that ends this close to 0 contains it (float rounding of equal scores)
NOISE_RULE = (
    "A difference is 'inside the noise' when its 95 % bootstrap interval over the fields contains 0. "
    "Lockstep flights are reproducible, so the same flight repeated differs by exactly 0; the noise "
    "that remains is the field-to-field spread of the difference (each field is its own seeded "
    "synthetic world), and the interval measures it. With fewer than 3 fields the interval says "
    "nothing, and every difference is reported as inside the noise."
)


def summary_table(rows: list[dict]) -> tuple[list[str], list[list[str]]]:
    """Per nominal speed and method: mean (std) over fields of IoU crop, IoU weed and flight time."""

    def stat(values: list[float], digits: int) -> str:
        values = [v for v in values if isinstance(v, int | float) and math.isfinite(v)]
        if not values:
            return "-"
        mean = sum(values) / len(values)
        if len(values) == 1:
            return fmt(mean, digits)
        std = math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))
        return f"{fmt(mean, digits)} ± {fmt(std, digits)}"

    groups: dict[tuple, list[dict]] = {}
    for row in rows:
        groups.setdefault(
            (row["speed"], not row["ideal"], row["method"] if not row["ideal"] else "ideal"), []
        ).append(row)
    header = ["nominal speed (m/s)", "method", "IoU crop", "IoU weed", "flight time (s)", "fields"]
    table = []
    order = {m: i for i, m in enumerate(METHODS)}
    for (speed, _, method), group in sorted(
        groups.items(), key=lambda kv: (kv[0][0], kv[0][1], order.get(kv[0][2], -1))
    ):
        ok = [r for r in group if r["status"] == "ok"]
        name = "ideal (STC-PA, no blur)" if method == "ideal" else method
        table.append(
            [
                f"{speed:g}",
                name,
                stat([r["iou_crop"] for r in ok], 3),
                stat([r["iou_weed"] for r in ok], 3),
                stat([r["flight_time_s"] for r in ok], 0),
                f"{len(ok)}/{len(group)}",
            ]
        )
    return header, table


def comparison_notes(rows: list[dict]) -> list[str]:
    """Plain statements of where each OverFOMO variant beats STC-PA and where it does not (mean over
    fields)."""

    def mean(method: str, speed: float, key: str) -> float | None:
        values = [
            r[key]
            for r in rows
            if r["method"] == method
            and r["speed"] == speed
            and not r["ideal"]
            and isinstance(r[key], int | float)
        ]
        return sum(values) / len(values) if values else None

    notes = []
    speeds = sorted({r["speed"] for r in rows if not r["ideal"]})
    for method in [m for m in METHODS if m != "stc-pa" and any(r["method"] == m for r in rows)]:
        for speed in speeds:
            parts = []
            for key, what in (("iou_crop", "IoU crop"), ("iou_weed", "IoU weed")):
                a, b = mean(method, speed, key), mean("stc-pa", speed, key)
                if a is not None and b is not None:
                    verdict = "equal" if abs(a - b) < 0.0005 else "better" if a > b else "worse"
                    parts.append(f"{what} {a:.3f} vs {b:.3f} ({verdict})")
            ta, tb = mean(method, speed, "flight_time_s"), mean("stc-pa", speed, "flight_time_s")
            if ta is not None and tb is not None:
                parts.append(f"flight time {ta:.0f} s vs {tb:.0f} s ({(ta - tb) / tb:+.0%})")
            if parts:
                notes.append(f"{method} vs stc-pa at {speed:g} m/s: " + "; ".join(parts) + ".")
    return notes


def bootstrap_mean_interval(
    values, *, level: float = 0.95, resamples: int = BOOTSTRAP_RESAMPLES, seed: int = BOOTSTRAP_SEED
) -> tuple[float, float, float]:
    """(mean, low, high): the mean and its percentile bootstrap interval at `level`, resampling the values
    with replacement from a seeded generator (deterministic). One value: its interval is the value itself."""
    data = np.asarray(values, dtype=float)
    if data.ndim != 1 or data.size == 0 or not np.all(np.isfinite(data)):
        raise ValueError("bootstrap_mean_interval needs a non-empty list of finite numbers")
    if not 0 < level < 1:
        raise ValueError(f"level must be in (0, 1), got {level}")
    mean = float(data.mean())
    if data.size == 1:
        return mean, mean, mean
    rng = np.random.default_rng(seed)
    means = data[rng.integers(0, data.size, size=(resamples, data.size))].mean(axis=1)
    tail = (1 - level) / 2 * 100
    low, high = np.percentile(means, [tail, 100 - tail])
    return mean, float(low), float(high)


@dataclass(frozen=True, kw_only=True)
class PairedDifference:
    """A method minus STC-PA in one metric at one nominal speed, paired by field."""

    method: str
    speed: float
    metric: str
    fields: int
    mean: float
    low: float
    high: float

    @property
    def inside_noise(self) -> bool:
        """True when the interval contains 0 (or there are too few fields for one): see NOISE_RULE."""
        return self.fields < 3 or self.low <= ZERO_TOLERANCE and self.high >= -ZERO_TOLERANCE


def paired_differences(rows: list[dict], *, baseline: str = BASELINE) -> list[PairedDifference]:
    """Every other method minus `baseline`, per nominal speed and metric, over the fields both scored."""

    def scored(row: dict, key: str) -> bool:
        value = row.get(key)
        return (
            row.get("status", "ok") == "ok"
            and not row.get("ideal")
            and isinstance(value, int | float)
            and math.isfinite(value)
        )

    out = []
    methods = [m for m in METHODS if m != baseline and any(r["method"] == m for r in rows)]
    for speed in sorted({float(r["speed"]) for r in rows if not r.get("ideal")}):
        at_speed = [r for r in rows if float(r["speed"]) == speed]
        for method in methods:
            for key, _, _ in PAIRED_METRICS:
                base = {
                    r["field"]: float(r[key]) for r in at_speed if r["method"] == baseline and scored(r, key)
                }
                mine = {
                    r["field"]: float(r[key]) for r in at_speed if r["method"] == method and scored(r, key)
                }
                common = sorted(base.keys() & mine.keys())
                if not common:
                    continue
                mean, low, high = bootstrap_mean_interval([mine[f] - base[f] for f in common])
                out.append(
                    PairedDifference(
                        method=method,
                        speed=speed,
                        metric=key,
                        fields=len(common),
                        mean=mean,
                        low=low,
                        high=high,
                    )
                )
    return out


def paired_table(differences: list[PairedDifference]) -> tuple[list[str], list[list[str]]]:
    """One row per method and speed: each metric's mean difference [95 % interval] and where it lies."""
    header = ["nominal speed (m/s)", "method minus stc-pa", "fields"]
    header += [f"Δ {what}" for _, what, _ in PAIRED_METRICS]
    groups: dict[tuple[float, str], dict[str, PairedDifference]] = {}
    for d in differences:
        groups.setdefault((d.speed, d.method), {})[d.metric] = d
    order = {m: i for i, m in enumerate(METHODS)}
    table = []
    for (speed, method), by_metric in sorted(groups.items(), key=lambda kv: (kv[0][0], order[kv[0][1]])):
        cells = []
        for key, _, digits in PAIRED_METRICS:
            d = by_metric.get(key)
            cells.append(
                "-"
                if d is None
                else f"{d.mean:+.{digits}f} [{d.low:+.{digits}f}, {d.high:+.{digits}f}] "
                f"({'inside' if d.inside_noise else 'outside'} the noise)"
            )
        fields = max(d.fields for d in by_metric.values())
        table.append([f"{speed:g}", method, str(fields), *cells])
    return header, table


def write_evaluation_report(
    config: EvalConfig, paths: EvalPaths, fields: dict[str, Path], results: list[FlightResult]
) -> Path:
    from ground_tools.report.document import ReportSection, write_report
    from ground_tools.report.evaluation_figures import (
        plot_flight_time,
        plot_iou_vs_speed,
        plot_pareto,
        plot_paths,
        plot_ssim_comparison,
        plot_ssim_histograms,
    )

    rows = [result.row() for result in results]
    ok_rows = [r for r in rows if r["status"] == "ok"]
    figures = []
    if ok_rows:
        figures += [
            plot_iou_vs_speed(rows, paths.figures / "iou_vs_speed.png"),
            plot_pareto(rows, paths.figures / "pareto.png"),
        ]
    if len(config.speeds) > 1:
        figures.append(plot_flight_time(rows, paths.figures / "flight_time.png"))
    histograms = flight_ssim_histograms(paths, results)
    if histograms:
        figures.append(plot_ssim_histograms(histograms, paths.figures / "ssim_histograms.png"))
    comparison = _comparison_views(config, paths, fields, results)
    if comparison:
        field_name, speed, views = comparison
        if any(v.ssim_map is not None for v in views):
            title = f"SSIM against the orthomosaic: {field_name}, {speed:g} m/s"
            figures.append(plot_ssim_comparison(views, paths.figures / "ssim_comparison.png", title=title))
        figures.append(
            plot_paths(
                views,
                paths.figures / "paths.png",
                title=f"paths coloured by commanded speed: {field_name}, {speed:g} m/s",
            )
        )
    header, table = summary_table(rows)
    failed = [r for r in rows if r["status"] != "ok"]
    intro = [
        f"Fields: {', '.join(sorted({r['field'] for r in rows}))}. Nominal speeds: "
        f"{', '.join(f'{s:g}' for s in config.speeds)} m/s, q = {config.q:g} m/s. Methods: "
        + "; ".join(METHODS[m].description for m in config.methods)
        + "."
    ]
    if config.ideal:
        intro.append(f"Ideal: STC-PA at {config.ideal_speed:g} m/s without motion blur.")
    if config.gps_noise_m > 0:
        intro.append(
            f"Geotags with simulated GNSS noise of {config.gps_noise_m:g} m (registered by the stitcher)."
        )
    if config.gcp_markers:
        intro.append(
            f"Each mosaic tied to the ground by {config.gcp_markers} ground control points marked from the "
            "flight's true poses."
        )
    intro.append(
        "IoU is over the field outline with pixels no frame covered counted as background; flight "
        "time is the mission's (start to finish) in simulated seconds. Mean ± std over fields."
    )
    paired_header, paired_rows = paired_table(paired_differences(rows))
    paired = ReportSection(
        heading="Paired differences against STC-PA",
        paragraphs=[
            "Each method minus STC-PA on the same field at the same nominal speed: the mean over the "
            f"fields and its 95 % bootstrap interval ({BOOTSTRAP_RESAMPLES} resamples of the fields, "
            f"seed {BOOTSTRAP_SEED}). Positive IoU is better; negative flight time is shorter.",
            NOISE_RULE,
        ]
        if paired_rows
        else ["No field was scored for STC-PA and another method at one speed: nothing to pair."],
        table=(paired_header, paired_rows) if paired_rows else None,
    )
    sections = [
        ReportSection(heading="Results", paragraphs=intro, table=(header, table)),
        paired,
        ReportSection(heading="OverFOMO against STC-PA", paragraphs=comparison_notes(rows) or ["-"]),
        ReportSection(heading="Figures", figures=figures),
    ]
    notes = [
        f"{result.spec.label}: {problem}"
        for result in results
        for problem in result.problems
        if "survey altitude" not in problem and "survey started" not in problem
    ]
    if notes:
        sections.append(ReportSection(heading="Notes from the flights", paragraphs=notes))
    if config.flight_figures:
        per_flight = [paths.score(result.spec) / "figures" / "maps.png" for result in results]
        sections.append(
            ReportSection(
                heading="Each flight: mosaic, segmentation, ground truth",
                figures=[p for p in per_flight if p.is_file()],
            )
        )
    if failed:
        sections.append(
            ReportSection(
                heading="Failed flights",
                paragraphs=[f"{r['field']} {r['method']} {r['speed']:g} m/s: {r['error']}" for r in failed],
            )
        )
    md, _ = write_report(paths.out, config.title, sections)
    return md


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


def report_from_results(out: Path) -> Path:
    """Redraw the report and its figures from OUT/results.json (and the flights' score.json), flying nothing."""
    paths = EvalPaths(out)
    try:
        rows = json.loads(paths.results_json.read_text())["flights"]
        results = [_result_of_row(row) for row in rows]
    except FileNotFoundError:
        raise UserError(
            f"{paths.results_json} does not exist: run `overfomo evaluate --out {out}` first"
        ) from None
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise UserError(f"{paths.results_json} is not an evaluation's results file ({exc})") from None
    if not results:
        raise UserError(f"{paths.results_json} lists no flights")
    flown = [r.spec for r in results if not r.spec.ideal]
    ideal = [r.spec for r in results if r.spec.ideal]
    config = EvalConfig(
        out=out,
        fields=sorted({r.spec.field for r in results}),
        speeds=sorted({s.speed for s in flown}) or [ideal[0].speed],
        q=results[0].spec.q,
        methods=[m for m in METHODS if any(s.method == m for s in flown)],
        ideal=bool(ideal),
        ideal_speed=ideal[0].speed if ideal else 2.0,
    )
    fields = {name: paths.field(name) for name in config.fields if paths.field(name).is_dir()}
    return write_evaluation_report(config, paths, fields, results)


def _result_of_row(row: dict) -> FlightResult:
    spec = FlightSpec(
        field=str(row["field"]),
        method=str(row["method"]),
        speed=float(row["speed"]),
        q=float(row["q"]),
        ideal=bool(row["ideal"]),
    )
    if spec.method not in METHODS:
        raise ValueError(f"unknown method {spec.method!r}")
    if row.get("status") != "ok":
        return FlightResult(spec=spec, error=str(row.get("error") or "failed"))
    numbers = {
        key: row.get(key)
        for key in (
            "iou_crop",
            "iou_weed",
            "flight_time_s",
            "coverage",
            "ssim_mean",
            "mean_speed_mps",
            "mean_speed_cmd_mps",
            "speed_excess_mps",
        )
    }
    return FlightResult(spec=spec, frames=row.get("frames"), **numbers)


def _comparison_views(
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
