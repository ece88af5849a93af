"""The evaluation's report: report.md / report.html with the summary, the paired differences
(overfomo.evaluation.comparison) and the paper's figures (drawn by ground_tools.report.evaluation_figures
from overfomo.evaluation.report_figures; written by ground_tools.report.document). `report_from_results`
redraws all of it from OUT/results.json without flying.
"""

from __future__ import annotations

import json
from pathlib import Path

from mission.errors import UserError
from overfomo.evaluation.comparison import (
    BOOTSTRAP_RESAMPLES,
    BOOTSTRAP_SEED,
    NOISE_RULE,
    comparison_notes,
    paired_differences,
    paired_table,
    summary_table,
)
from overfomo.evaluation.paths import EvalPaths
from overfomo.evaluation.report_figures import comparison_views, flight_ssim_histograms
from overfomo.evaluation.specs import METHODS, EvalConfig, FlightSpec
from overfomo.evaluation.stages import FlightResult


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
    comparison = comparison_views(config, paths, fields, results)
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
