"""`overfomo score`: segment a rebuilt orthomosaic and score it against its field."""

from __future__ import annotations

import argparse
from pathlib import Path

from mission.errors import UserError


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "score",
        help="segment a flight's mosaic; IoU, coverage, SSIM and figures against the field",
        description=(
            "Stitch the flight log (or read a mosaic GeoTIFF), segment it tile by tile with the onboard model, "
            "and score it against the field folder: IoU for crop and weed against labels.tif (pixels no frame "
            "covered count as background), coverage of the field, flight time, and the SSIM map and its "
            "histogram against orthomosaic.tif (Wang et al.'s parameters). A field without labels gets "
            "coverage and SSIM only. Writes OUT/score.json, OUT/mosaic.tif and OUT/figures/."
        ),
    )
    parser.add_argument("source", type=Path, metavar="LOG", help="a flight log folder, or a mosaic GeoTIFF")
    parser.add_argument("--field", type=Path, required=True, metavar="DIR", help="the field folder flown")
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        help="results folder (default: LOG/score for a log, MOSAIC's folder for a GeoTIFF)",
    )
    parser.add_argument(
        "--model", type=Path, default=None, help="segmentation model (default: the shipped one)"
    )
    parser.add_argument("--no-figures", action="store_true", help="write the JSON only")
    parser.add_argument("--no-ssim", action="store_true", help="skip the SSIM map (faster on large fields)")
    parser.add_argument(
        "--true-poses",
        action="store_true",
        help="a simulated flight's log only: stitch its frames at the true poses the simulator rendered "
        "them at, unregistered (`overfomo stitch --true-poses`): the map the flight gave, without the "
        "vehicle's position estimate between",
    )
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from ground_tools.report.document import fmt
    from ground_tools.scoring.score import ScoreRun, run_score
    from overfomo.progress import TqdmProgress

    if not args.source.exists():
        raise UserError(f"{args.source} does not exist")
    out = args.out or (args.source / "score" if args.source.is_dir() else args.source.parent)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out} exists and is not a folder")
    with TqdmProgress(unit="tile", leave=False) as progress:
        summary = run_score(
            ScoreRun(
                source=args.source,
                field_dir=args.field,
                out_dir=out,
                model=args.model,
                figures=not args.no_figures,
                ssim=not args.no_ssim,
                true_poses=args.true_poses,
            ),
            progress=progress,
        )
    iou = summary.get("iou") or {}
    flight = summary.get("flight") or {}
    print(
        f"field {summary['field']}: IoU crop {fmt(iou.get('crop'))}, weed {fmt(iou.get('weed'))}, "
        f"coverage {fmt(summary['coverage'])}, SSIM {fmt(summary.get('ssim_mean'))}, "
        f"flight time {fmt(flight.get('flight_time_s'), 1)} s"
    )
    for problem in summary["problems"]:
        print(f"note: {problem}")
    print(f"wrote {out / 'score.json'}")
    return 0
