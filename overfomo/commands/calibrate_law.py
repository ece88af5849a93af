"""`overfomo calibrate-law`: measure a model's confidence against motion blur on held-out fields and write
the G-law's cl key points to a law file (DESIGN.md, "The key points assume a model whose confidence means
something"). Arguments and output only: the work is ground_tools.calibration.law's.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from ground_tools.calibration.key_points import DEFAULT_EXPECTATION_KNOTS, MAX_EXPECTATION_KNOTS
from ground_tools.calibration.law import DEFAULT_MIN_CR
from mission.errors import UserError

ORTHOMOSAIC = "orthomosaic.tif"


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "calibrate-law",
        help="fit the G-law's cl key points to a model's confidence under motion blur",
        description=(
            "Sample 480 x 640 camera frames at random poses over each field's orthomosaic, blur them as at "
            "speeds from nominal - q to nominal + q, measure the model's mean confidence cl at each speed, "
            "and write a law file: g2's break-point at the cl seen at the nominal speed, its ends at the cl "
            "seen at nominal + q (-1, slower) and nominal - q (+1, faster); the paper's cr points are kept. "
            "Use fields the model never saw in training. Fly with `overfomo fly --law-config OUT`. With "
            "--cr-conditioned it writes the cr-conditioned law instead: the cl expected at the nominal speed "
            "as a function of cr (an isotonic fit, --knots knots) and key points on cl's deviation from it."
        ),
    )
    parser.add_argument(
        "--model",
        type=Path,
        default=None,
        metavar="ONNX",
        help="the segmentation model (NAME.onnx with NAME.json beside it); default: the shipped model",
    )
    parser.add_argument(
        "--fields",
        type=Path,
        nargs="+",
        required=True,
        metavar="DIR",
        help="held-out field folders, each with an orthomosaic.tif",
    )
    parser.add_argument(
        "--nominal", type=float, required=True, metavar="M/S", help="nominal survey speed, m/s"
    )
    parser.add_argument(
        "--q", type=float, default=1.0, metavar="M/S", help="speed adaptation range q, m/s (default 1)"
    )
    parser.add_argument(
        "--out", type=Path, required=True, metavar="TOML", help="the law file to write (TOML)"
    )
    parser.add_argument(
        "--frames-per-field", type=int, default=10, metavar="N", help="frames sampled per field (default 10)"
    )
    parser.add_argument(
        "--seed", type=int, default=0, metavar="N", help="seed of the frame poses (default 0)"
    )
    parser.add_argument(
        "--steps",
        type=int,
        default=2,
        metavar="N",
        help="speeds measured on each side of the nominal (default 2: s-q, s-q/2, s, s+q/2, s+q)",
    )
    parser.add_argument(
        "--exposure-ms",
        type=float,
        default=None,
        metavar="MS",
        help="use the physical blur L = v t_exp / GSD instead of the paper's L = 2 v - 3 px",
    )
    parser.add_argument(
        "--cr-points",
        type=float,
        nargs=3,
        default=None,
        metavar=("BARE", "MID", "PEAK"),
        help="g1's cr key points (default: the paper's 0 0.15 0.40)",
    )
    parser.add_argument(
        "--w1-fraction",
        type=float,
        default=0.5,
        metavar="F",
        help="w1's half-width as a share of the distance from the break-point to the nearer "
        "cl end (default 0.5)",
    )
    parser.add_argument(
        "--min-cr",
        type=float,
        default=DEFAULT_MIN_CR,
        metavar="CR",
        help="calibrate on the frames with at least this coverage ratio (sharp view), where the "
        f"confidence term decides (default {DEFAULT_MIN_CR:g}; 0 uses every frame)",
    )
    parser.add_argument(
        "--cr-conditioned",
        action="store_true",
        help="write kind overfomo-cr-conditioned: cl read against the cl expected for the frame's "
        "cover (fitted here), not against fixed key points",
    )
    parser.add_argument(
        "--knots",
        type=int,
        default=DEFAULT_EXPECTATION_KNOTS,
        metavar="N",
        help=f"--cr-conditioned: knots of the cl expectation (default {DEFAULT_EXPECTATION_KNOTS})",
    )
    parser.add_argument(
        "--smoothing-frames",
        type=int,
        default=1,
        metavar="K",
        help="write smoothing_frames = K: the speed moves by the mean G of the last K frames "
        "(default 1: off)",
    )
    parser.set_defaults(handler=run)


# --- the command ------------------------------------------------------------------------------------------


def _check_args(args: argparse.Namespace) -> list:
    from companion.law.g_law import KeyPoints, check_smoothing_frames, check_speeds

    check_speeds(args.nominal, args.q)
    check_smoothing_frames(args.smoothing_frames)
    if not 2 <= args.knots <= MAX_EXPECTATION_KNOTS:
        raise UserError(f"--knots must be from 2 to {MAX_EXPECTATION_KNOTS}, got {args.knots}")
    if args.knots != DEFAULT_EXPECTATION_KNOTS and not args.cr_conditioned:
        raise UserError("--knots is for --cr-conditioned")
    if args.cr_points is not None:
        KeyPoints(cr_points=tuple(args.cr_points))  # refuses points that do not increase, before measuring
    if args.q <= 0:
        raise UserError("--q must be positive: the band nominal +/- q sets the cl end points")
    if args.frames_per_field < 1:
        raise UserError(f"--frames-per-field must be at least 1, got {args.frames_per_field}")
    if args.steps < 1:
        raise UserError(f"--steps must be at least 1, got {args.steps}")
    if args.exposure_ms is not None and not (math.isfinite(args.exposure_ms) and args.exposure_ms > 0):
        raise UserError(f"--exposure-ms must be positive, got {args.exposure_ms}")
    if not (math.isfinite(args.min_cr) and 0 <= args.min_cr < 1):
        raise UserError(f"--min-cr must be in [0, 1), got {args.min_cr}")
    if not (math.isfinite(args.w1_fraction) and 0 < args.w1_fraction <= 1):
        raise UserError(f"--w1-fraction must be in (0, 1], got {args.w1_fraction}")
    if args.model is not None and not args.model.is_file():
        raise UserError(f"model {args.model} does not exist")
    if args.out.is_dir():
        raise UserError(f"--out {args.out} is a folder; name the law file to write")
    if not args.out.parent.is_dir():
        raise UserError(f"cannot write {args.out}: folder {args.out.parent} does not exist")
    from mission.field import load_field_dir

    fields = []
    for folder in args.fields:
        if not folder.is_dir():
            raise UserError(f"field folder {folder} does not exist")
        loaded = load_field_dir(folder)
        if loaded.orthomosaic is None:
            raise UserError(f"field {folder} has no {ORTHOMOSAIC}")
        fields.append(loaded)
    return fields


def format_report(sweep, key_points, *, nominal: float, q: float, conditioned=None) -> str:
    from ground_tools.calibration.key_points import band_edge_g

    if conditioned is None:
        lines = ["speed m/s  blur px  mean cl  cl std  mean cr"]
        for row in sweep.table():
            lines.append(
                f"{row['speed_mps']:9.2f}  {row['blur_px']:7.2f}  {row['cl_mean']:7.4f}  "
                f"{row['cl_std']:6.4f}  {row['cr_mean']:7.4f}"
            )
    else:
        lines = ["speed m/s  blur px  mean cl  cl std  mean cr  mean cl - expected  its std"]
        for row, mean, std in zip(
            sweep.table(), conditioned.deviation_mean, conditioned.deviation_std, strict=True
        ):
            lines.append(
                f"{row['speed_mps']:9.2f}  {row['blur_px']:7.2f}  {row['cl_mean']:7.4f}  "
                f"{row['cl_std']:6.4f}  {row['cr_mean']:7.4f}  {mean:+18.4f}  {std:7.4f}"
            )
        expectation = conditioned.expectation
        lines.append(
            "cl expected at the nominal speed: "
            + "  ".join(
                f"cr {c:.3f} -> {v:.4f}"
                for c, v in zip(expectation.cr_knots, expectation.cl_knots, strict=True)
            )
        )
    lines.append(
        f"frames measured: {sweep.cl.shape[1]}; whose cl falls at every faster speed: "
        f"{sweep.frames_where_cl_falls:.0%}"
    )
    lo, mid, hi = key_points.cl_points
    lines.append(
        f"cl key points: {lo:.4f} (-1, at {nominal + q:g} m/s)  {mid:.4f} (0, at {nominal:g} m/s)  "
        f"{hi:.4f} (+1, at {nominal - q:g} m/s)"
    )
    lines.append(
        f"w1: centre {key_points.w1_centre:.4f}, half-width {key_points.w1_half_width:.4f}; "
        f"cr key points {' '.join(f'{v:g}' for v in key_points.cr_points)}"
    )
    # For the conditioned law a frame of cr 0.25 showing each speed's mean deviation has cl_eff = these cl.
    cl_by_speed = sweep.cl_by_speed if conditioned is None else conditioned.cl_by_speed
    edges = band_edge_g(key_points, cl_by_speed, nominal=nominal, q=q, cr=0.25)
    lines.append(
        f"G at cr 0.25: {edges['fast']:+.3f} at {nominal + q:g} m/s, {edges['nominal']:+.3f} at "
        f"{nominal:g} m/s, {edges['slow']:+.3f} at {nominal - q:g} m/s"
    )
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    fields = _check_args(args)
    from companion.law.config import CR_CONDITIONED_KIND, LawConfig
    from companion.law.file import save_law_config
    from companion.perception.segmenter import load_segmenter
    from ground_tools.calibration.law import (
        blur_length_model,
        calibrate,
        calibrate_cr_conditioned,
        calibration_record,
        model_temperature,
        sample_fields,
    )
    from mission.camera import CameraModel
    from overfomo import __version__
    from overfomo.progress import TqdmProgress

    camera = CameraModel()
    with TqdmProgress(unit="field", leave=False) as progress:
        frames = sample_fields(
            [f.orthomosaic for f in fields],
            count_per_field=args.frames_per_field,
            rng=np.random.default_rng(args.seed),
            camera=camera,
            progress=progress,
        )
    segmenter = load_segmenter(args.model)
    blur_length, blur_model = blur_length_model(args.exposure_ms, camera)
    options = dict(
        nominal=args.nominal,
        q=args.q,
        steps=args.steps,
        blur_length=blur_length,
        cr_points=args.cr_points,
        w1_fraction=args.w1_fraction,
        min_cr=args.min_cr,
    )
    conditioned = None
    with TqdmProgress(unit="frame") as progress:
        if args.cr_conditioned:
            sweep, conditioned = calibrate_cr_conditioned(
                segmenter, frames, knots=args.knots, progress=progress, **options
            )
            key_points = conditioned.key_points
        else:
            sweep, key_points = calibrate(segmenter, frames, progress=progress, **options)
    record = calibration_record(
        sweep,
        version=__version__,
        model=str(args.model) if args.model is not None else "default",
        fields=[f"{f.field.name} ({f.path})" for f in fields],
        frames_per_field=args.frames_per_field,
        seed=args.seed,
        blur_model=blur_model,
        w1_fraction=args.w1_fraction,
        temperature=model_temperature(segmenter),
        min_cr=args.min_cr,
        frames_sampled=len(frames),
        conditioned=conditioned,
    )
    config = LawConfig(
        kind=CR_CONDITIONED_KIND if conditioned is not None else "overfomo",
        nominal=args.nominal,
        q=args.q,
        key_points=key_points,
        calibration=record,
        smoothing_frames=args.smoothing_frames,
        cl_expectation=conditioned.expectation if conditioned is not None else None,
    )
    save_law_config(args.out, config)
    print(format_report(sweep, key_points, nominal=args.nominal, q=args.q, conditioned=conditioned))
    print(f"wrote {args.out}")
    return 0
