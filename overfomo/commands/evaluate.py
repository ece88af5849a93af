"""`overfomo evaluate`: the paper's evaluation protocol, resumable."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from mission.errors import UserError
from overfomo.commands._args import parse_size
from sitl_bridge.autopilots import AUTOPILOTS

DESCRIPTION = """\
Run the paper's evaluation (section 4): for every field, nominal speed and method, plan the coverage path,
fly it in the SITL bridge in lockstep or, with --autopilot px4-sih, on real PX4 SITL (several flights in
parallel, each on its own ports), stitch the frames, segment the mosaic and score it (IoU crop and weed,
flight time, coverage, SSIM); with --ideal also STC-PA at 2 m/s without blur per field. Results:
OUT/results.csv, OUT/results.json, OUT/figures/ and OUT/report.md.

Resumable: a flight whose OUT/flights/FIELD/METHOD-SPEED/score/score.json exists is not flown again, so
rerunning the same command after an interruption or a failed flight does only what is missing.

The report pairs every method with STC-PA field by field at each nominal speed: the mean difference in IoU
crop, IoU weed and flight time with its 95 % bootstrap interval over the fields, marked inside the noise when
the interval contains 0. `--report-only OUT` redraws the report and figures from OUT/results.json, flying
nothing. `--gps-noise M` gives every simulated vehicle GNSS error of M metres (seeded per field); the
stitcher then registers the frames, its sigma taken from the accuracy the vehicle states in the log.

Fields: field folders, synth:SEED[:WIDTHxHEIGHT] for a synthetic field generated into OUT/fields/ (use
seeds 1..99: training uses seeds >= 1000), or weedmap:NNN for the twin of WeedMap RedEdge field NNN (its
shipped outline filled with a synthetic field, fixed seed). Default: the five twins weedmap:000 .. 004,
the paper's protocol (5 fields x speeds x methods, plus the ideal with --ideal). Methods: stc-pa (constant speed), overfomo-paper (the paper's
key points), overfomo-calibrated (key points from `overfomo calibrate-law` for the model, per nominal speed,
on --calibration-fields, or the --law-calibrated file), overfomo (the companion's default law), oracle
(evaluation only: the G-law's cr term on the ground-truth cr under each frame, read from the field's labels;
an upper reference for any cr-driven law with this model and vehicle, reported beside the others).
"""


EVALUATION_TITLES = {"px4-sih": " on PX4 SITL (SIH)", "ardupilot-sitl": " on ArduCopter SITL"}


def register(subparsers) -> None:
    from overfomo.evaluation.specs import METHODS

    p = subparsers.add_parser(
        "evaluate",
        help="the paper's evaluation: fields x speeds x methods, resumable",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--fields",
        nargs="+",
        default=None,
        metavar="FIELD",
        help="field folders, synth:SEED[:WxH] (e.g. synth:2 synth:3) or weedmap:NNN (default: the "
        "twins of the paper's five WeedMap RedEdge fields, weedmap:000 .. weedmap:004)",
    )
    p.add_argument(
        "--speeds",
        nargs="+",
        type=float,
        default=[3.0, 4.0, 5.0, 6.0],
        metavar="M/S",
        help="nominal speeds (default 3 4 5 6)",
    )
    p.add_argument("--q", type=float, default=1.0, metavar="M/S", help="adaptation range q (default 1)")
    p.add_argument(
        "--methods",
        nargs="+",
        default=["stc-pa", "overfomo-paper", "overfomo-calibrated"],
        choices=list(METHODS),
        metavar="METHOD",
        help=f"methods to fly (default stc-pa overfomo-paper overfomo-calibrated; any of {', '.join(METHODS)})",
    )
    p.add_argument("--ideal", action="store_true", help="also fly the ideal: STC-PA at 2 m/s without blur")
    p.add_argument(
        "--ideal-speed", type=float, default=2.0, metavar="M/S", help="the ideal's speed (default 2)"
    )
    p.add_argument("--out", type=Path, default=None, help="output folder (reused to resume)")
    p.add_argument(
        "--report-only",
        type=Path,
        default=None,
        metavar="OUT",
        help="fly nothing: redraw OUT/report.md, report.html and figures/ from OUT/results.json",
    )
    p.add_argument(
        "--gps-noise",
        default="0",
        metavar="METRES",
        help="standard deviation of every simulated vehicle's GNSS error, as `overfomo sitl "
        "--gps-noise` (default 0: exact geotags, as the paper's AirSim)",
    )
    p.add_argument(
        "--gcps",
        type=int,
        default=0,
        metavar="MARKERS",
        help="lay this many ground control points over each simulated flight, marked from its true poses "
        "(`overfomo gcp`), and stitch with them: with --gps-noise they remove the flight's common GNSS "
        "error, as a crew's surveyed markers do (default 0: none)",
    )
    p.add_argument(
        "--jobs",
        type=int,
        default=None,
        help="flights in parallel (default 2; 1 on a machine with 2 cores or fewer, where two "
        "companions' inference would overrun the 0.9 s frame budget)",
    )
    p.add_argument(
        "--autopilot",
        choices=AUTOPILOTS,
        default="builtin",
        help="the vehicle every flight flies: 'builtin' (the bridge's, in lockstep; the default), "
        "'px4-sih' (real PX4 SITL with SIH, `overfomo sitl --autopilot px4-sih`: PX4's own flight control, "
        "in its own time) or 'ardupilot-sitl' (real ArduCopter SITL); on a real autopilot the flights go "
        "side by side on instances 0, 1, ...",
    )
    p.add_argument(
        "--px4-sitl",
        type=Path,
        default=None,
        metavar="DIR",
        help="with --autopilot px4-sih: the PX4 SITL folder (bin/px4 and etc/; default $OVERFOMO_PX4_SITL)",
    )
    p.add_argument(
        "--ardupilot-sitl",
        type=Path,
        default=None,
        metavar="DIR",
        help="with --autopilot ardupilot-sitl: the ArduCopter SITL folder (arducopter and copter.parm; "
        "default $OVERFOMO_ARDUPILOT_SITL)",
    )
    p.add_argument(
        "--speedup",
        type=float,
        default=1.0,
        metavar="X",
        help="with a real autopilot: its speed-up (PX4_SIM_SPEED_FACTOR, ArduCopter's --speedup; default 1, "
        "real time). Neither waits for the companion: at X its frame budget is 1/X s of wall time, so keep "
        "X x the inference time well under a second",
    )
    p.add_argument(
        "--true-poses",
        action="store_true",
        help="score each flight with its frames at the true poses the simulator rendered them at (the "
        "paper's exact geotags), not the vehicle's estimate: for a real autopilot, whose EKF is "
        "decimetres and degrees off; the built-in vehicle's geotags are the truth already",
    )
    p.add_argument("--model", type=Path, default=None, help="segmentation model (default: the shipped one)")
    p.add_argument(
        "--law-calibrated",
        type=Path,
        default=None,
        metavar="TOML",
        help="fly overfomo-calibrated with this law file at every speed instead of calibrating",
    )
    p.add_argument(
        "--calibration-fields",
        nargs="+",
        default=["synth:97:20x20", "synth:98:20x20"],
        metavar="FIELD",
        help="held-out fields for calibrate-law (default synth:97:20x20 synth:98:20x20)",
    )
    p.add_argument(
        "--synth-size",
        default="30x40",
        metavar="WxH",
        help="size of synth:SEED fields in metres (default 30x40)",
    )
    p.add_argument(
        "--flight-timeout",
        type=float,
        default=1800.0,
        metavar="S",
        help="give up on one flight after this many wall-clock seconds (default 1800)",
    )
    p.add_argument("--flight-figures", action="store_true", help="also write each flight's own figures")
    p.add_argument(
        "--ray",
        nargs="?",
        const="",
        default=None,
        metavar="HEAD:PORT",
        help="run each flight as a Ray task (pip install 'overfomo[cluster]'): alone, on a local Ray "
        "instance; with the address of a running cluster's head (`ray start --head`), there. "
        "On a cluster, OUT and the model must lie at the same path on every machine "
        "(docs/ground_tools.md)",
    )
    p.add_argument(
        "--ray-cpus-per-flight",
        type=float,
        default=1.0,
        metavar="N",
        help="CPUs Ray reserves for each flight (default 1)",
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from ground_tools.report.document import markdown_table
    from overfomo.evaluation.comparison import summary_table
    from overfomo.evaluation.processes import StageError
    from overfomo.evaluation.runner import run_evaluation
    from overfomo.evaluation.specs import DEFAULT_FIELDS, EvalConfig, default_jobs
    from overfomo.progress import TqdmProgress

    if args.report_only is not None:
        from overfomo.evaluation.report import report_from_results

        if args.out is not None:
            raise UserError(
                "give either --out OUT (to fly) or --report-only OUT (to redraw the report), not both"
            )
        print(f"report: {report_from_results(args.report_only)}")
        return 0
    if args.out is None:
        raise UserError("give --out OUT (the evaluation's folder), or --report-only OUT to redraw a report")
    config = EvalConfig(
        out=args.out,
        gps_noise_m=parse_gps_noise(args.gps_noise),
        gcp_markers=args.gcps,
        fields=args.fields or list(DEFAULT_FIELDS),
        speeds=args.speeds,
        q=args.q,
        methods=args.methods,
        ideal=args.ideal,
        ideal_speed=args.ideal_speed,
        jobs=args.jobs or default_jobs(),
        model=args.model,
        law_calibrated=args.law_calibrated,
        calibration_fields=args.calibration_fields,
        synth_size_m=parse_size(args.synth_size, "--synth-size", unit="metres", example="30x40"),
        flight_timeout_s=args.flight_timeout,
        flight_figures=args.flight_figures,
        ray=ray_settings(args),
        autopilot=args.autopilot,
        title="OverFOMO evaluation" + EVALUATION_TITLES.get(args.autopilot, ""),
        px4_sitl=args.px4_sitl,
        ardupilot_sitl=args.ardupilot_sitl,
        speedup=args.speedup,
        true_poses=args.true_poses,
    )
    if args.model is not None and not args.model.is_file():
        raise UserError(f"model {args.model} does not exist")
    try:
        with TqdmProgress(unit="flight") as progress:
            outcome = run_evaluation(config, progress=progress)
    except StageError as exc:
        print(f"overfomo evaluate: {exc}", file=sys.stderr)
        return 1
    header, rows = summary_table(outcome.rows)
    print(markdown_table(header, rows))
    print(
        f"{len(outcome.ran)} flight(s) done now, {len(outcome.skipped)} already done, "
        f"{len(outcome.failed)} failed; report: {outcome.report}"
    )
    if outcome.failed:
        print(
            f"failed: {', '.join(outcome.failed)}; each flight folder's failed.json, fly.log and sitl.log say "
            "why. Rerun the same command to retry them (finished flights are kept)."
        )
        return 1
    return 0


def ray_settings(args: argparse.Namespace):
    """--ray [ADDRESS]: None without it; a local instance when given alone."""
    from overfomo.evaluation.specs import RaySettings

    if args.ray is None:
        return None
    return RaySettings(address=args.ray or None, cpus_per_flight=args.ray_cpus_per_flight)


def parse_gps_noise(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value >= 0):
        raise UserError(f"--gps-noise must be a non-negative number of metres, got {text!r}")
    return value
