"""`overfomo evaluate`: the paper's evaluation protocol, resumable."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mission.errors import UserError
from overfomo.commands._args import parse_size

DESCRIPTION = """\
Run the paper's evaluation (section 4): for every field, nominal speed and method, plan the coverage path,
fly it in the SITL bridge in lockstep (several flights in parallel, each on its own ports), stitch the frames,
segment the mosaic and score it (IoU crop and weed, flight time, coverage, SSIM); with --ideal also STC-PA at
2 m/s without blur per field. Results: OUT/results.csv, OUT/results.json, OUT/figures/ and OUT/report.md.

Resumable: a flight whose OUT/flights/FIELD/METHOD-SPEED/score/score.json exists is not flown again, so
rerunning the same command after an interruption or a failed flight does only what is missing.

Fields: field folders, or synth:SEED[:WIDTHxHEIGHT] for a synthetic field generated into OUT/fields/ (use
seeds 1..99: training uses seeds >= 1000). Methods: stc-pa (constant speed), overfomo-paper (the paper's
key points), overfomo-calibrated (key points from `overfomo calibrate-law` for the model, per nominal speed,
on --calibration-fields, or the --law-calibrated file), overfomo (the companion's default law).
"""


def register(subparsers) -> None:
    from ground_tools.evaluate import METHODS

    p = subparsers.add_parser("evaluate", help="the paper's evaluation: fields x speeds x methods, resumable",
                              description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fields", nargs="+", required=True, metavar="FIELD",
                   help="field folders or synth:SEED[:WxH] (e.g. synth:2 synth:3 synth:4)")
    p.add_argument("--speeds", nargs="+", type=float, default=[3.0, 4.0, 5.0, 6.0], metavar="M/S",
                   help="nominal speeds (default 3 4 5 6)")
    p.add_argument("--q", type=float, default=1.0, metavar="M/S", help="adaptation range q (default 1)")
    p.add_argument("--methods", nargs="+", default=["stc-pa", "overfomo-paper", "overfomo-calibrated"],
                   choices=list(METHODS), metavar="METHOD",
                   help=f"methods to fly (default stc-pa overfomo-paper overfomo-calibrated; any of {', '.join(METHODS)})")
    p.add_argument("--ideal", action="store_true", help="also fly the ideal: STC-PA at 2 m/s without blur")
    p.add_argument("--ideal-speed", type=float, default=2.0, metavar="M/S", help="the ideal's speed (default 2)")
    p.add_argument("--out", type=Path, required=True, help="output folder (reused to resume)")
    p.add_argument("--jobs", type=int, default=None,
                   help="flights in parallel (default 2; 1 on a machine with 2 cores or fewer, where two "
                        "companions' inference would overrun the 0.9 s frame budget)")
    p.add_argument("--model", type=Path, default=None, help="segmentation model (default: the shipped one)")
    p.add_argument("--law-calibrated", type=Path, default=None, metavar="TOML",
                   help="fly overfomo-calibrated with this law file at every speed instead of calibrating")
    p.add_argument("--calibration-fields", nargs="+", default=["synth:97:20x20", "synth:98:20x20"],
                   metavar="FIELD", help="held-out fields for calibrate-law (default synth:97:20x20 synth:98:20x20)")
    p.add_argument("--synth-size", default="30x40", metavar="WxH",
                   help="size of synth:SEED fields in metres (default 30x40)")
    p.add_argument("--flight-timeout", type=float, default=1800.0, metavar="S",
                   help="give up on one flight after this many wall-clock seconds (default 1800)")
    p.add_argument("--flight-figures", action="store_true", help="also write each flight's own figures")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from ground_tools.evaluate import EvalConfig, default_jobs, run_evaluation, summary_table
    from ground_tools.report import markdown_table

    config = EvalConfig(out=args.out, fields=args.fields, speeds=args.speeds, q=args.q, methods=args.methods,
                        ideal=args.ideal, ideal_speed=args.ideal_speed, jobs=args.jobs or default_jobs(), model=args.model,
                        law_calibrated=args.law_calibrated, calibration_fields=args.calibration_fields,
                        synth_size_m=parse_size(args.synth_size, "--synth-size", unit="metres", example="30x40"), flight_timeout_s=args.flight_timeout,
                        flight_figures=args.flight_figures, progress=True)
    if args.model is not None and not args.model.is_file():
        raise UserError(f"model {args.model} does not exist")
    from ground_tools.pipeline import StageError

    try:
        outcome = run_evaluation(config)
    except StageError as exc:
        print(f"overfomo evaluate: {exc}", file=sys.stderr)
        return 1
    header, rows = summary_table(outcome.rows)
    print(markdown_table(header, rows))
    print(f"{len(outcome.ran)} flight(s) done now, {len(outcome.skipped)} already done, "
          f"{len(outcome.failed)} failed; report: {outcome.report}")
    if outcome.failed:
        print(f"failed: {', '.join(outcome.failed)}; each flight folder's failed.json, fly.log and sitl.log say "
              "why. Rerun the same command to retry them (finished flights are kept).")
        return 1
    return 0
