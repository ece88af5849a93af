"""`overfomo demo`: the whole product on one synthetic field, with no arguments."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from mission.errors import UserError
from overfomo.commands._args import parse_size

DESCRIPTION = """\
Generate the default synthetic field (seed 1, 30 x 40 m), plan a Spanning-Tree-Coverage survey, fly it twice
in the built-in simulator (lockstep) at 3 m/s - STC-PA at constant speed and OverFOMO adapting its speed with
the shipped model and the companion's default law (the paper's key points: the law calibrated for the shipped
model reacts to what a frame shows more than to its blur, see README) - then stitch each flight's frames into an orthomosaic, segment it,
score it against the field's ground truth, write a report with figures and print a comparison.

Everything goes under --out (default ./overfomo-demo); a second run reuses what is there.
"""


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "demo",
        help="plan, fly (STC-PA and OverFOMO), stitch and score a synthetic field",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--out", type=Path, default=Path("overfomo-demo"), help="output folder (default ./overfomo-demo)"
    )
    p.add_argument("--seed", type=int, default=1, help="synthetic field seed (default 1)")
    p.add_argument(
        "--size",
        default="30x40",
        metavar="WxH",
        help="field size in metres (default 30x40: about 155 frames a flight; 40x60 has twice as many)",
    )
    p.add_argument("--speed", type=float, default=3.0, metavar="M/S", help="nominal speed (default 3)")
    p.add_argument(
        "--jobs",
        type=int,
        default=None,
        help="flights in parallel (default 2; 1 on a machine with 2 cores or fewer, where two "
        "companions' inference would overrun the 0.9 s frame budget)",
    )
    p.add_argument("--model", type=Path, default=None, help="segmentation model (default: the shipped one)")
    p.add_argument(
        "--fresh",
        action="store_true",
        help="fly again: forget the flights of an earlier run (the field is kept)",
    )
    p.set_defaults(handler=run)


def comparison_lines(rows: list[dict]) -> list[str]:
    from ground_tools.report.document import fmt, markdown_table

    header = ["method", "IoU crop", "IoU weed", "flight time (s)", "coverage", "mean SSIM"]
    table = [
        [
            r["method"],
            fmt(r["iou_crop"]),
            fmt(r["iou_weed"]),
            fmt(r["flight_time_s"], 0),
            fmt(r["coverage"]),
            fmt(r["ssim_mean"]),
        ]
        for r in rows
    ]
    lines = markdown_table(header, table).splitlines()
    by = {r["method"]: r for r in rows if r["status"] == "ok"}
    if "stc-pa" in by and "overfomo" in by:
        a, b = by["overfomo"], by["stc-pa"]
        if isinstance(a["flight_time_s"], int | float) and isinstance(b["flight_time_s"], int | float):
            change = (a["flight_time_s"] - b["flight_time_s"]) / b["flight_time_s"]
            lines.append(
                f"OverFOMO flew {abs(change):.0%} {'less' if change < 0 else 'more'} time than STC-PA; "
                f"IoU weed {fmt(a['iou_weed'])} vs {fmt(b['iou_weed'])}, "
                f"crop {fmt(a['iou_crop'])} vs {fmt(b['iou_crop'])}."
            )
    return lines


def run(args: argparse.Namespace) -> int:
    from overfomo.evaluation.processes import StageError
    from overfomo.evaluation.runner import run_evaluation
    from overfomo.evaluation.specs import default_jobs, demo_config
    from overfomo.progress import TqdmProgress

    if args.seed < 0:
        raise UserError(f"--seed must be non-negative, got {args.seed}")
    if args.seed >= 1000:
        raise UserError("seeds >= 1000 are the model's training fields; pick a seed below 1000")
    if args.model is not None and not args.model.is_file():
        raise UserError(f"model {args.model} does not exist")
    if args.out.exists() and not args.out.is_dir():
        raise UserError(f"--out {args.out} exists and is not a folder")
    if args.fresh and (args.out / "flights").is_dir():
        import shutil

        shutil.rmtree(args.out / "flights")
    start = time.monotonic()
    config = demo_config(
        args.out,
        seed=args.seed,
        size_m=parse_size(args.size, "--size", unit="metres", example="30x40"),
        speed=args.speed,
        jobs=args.jobs or default_jobs(),
        model=args.model,
    )
    try:
        with TqdmProgress(unit="flight") as progress:
            outcome = run_evaluation(config, progress=progress)
    except StageError as exc:
        print(f"overfomo demo: {exc}", file=sys.stderr)
        return 1
    for line in comparison_lines(outcome.rows):
        print(line)
    print(f"report: {outcome.report} (and report.html); took {time.monotonic() - start:.0f} s")
    if outcome.failed:
        print(
            f"failed: {', '.join(outcome.failed)}; see the flight folders under {args.out / 'flights'} "
            "(failed.json, fly.log, sitl.log). Rerun `overfomo demo` to retry."
        )
        return 1
    return 0
