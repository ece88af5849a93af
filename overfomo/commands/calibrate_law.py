"""`overfomo calibrate-law`: measure a model's confidence against motion blur on held-out fields and write
the G-law's cl key points to a law file (DESIGN.md, "The key points assume a model whose confidence means
something").

Frames are 480 x 640 camera views at random positions and headings over each field's orthomosaic,
resampled to the camera's GSD; each is blurred as at speeds from nominal - q to nominal + q and segmented.
"""

from __future__ import annotations

import argparse
import logging
import math
import sys
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from mission.camera import CameraModel
from mission.errors import UserError

log = logging.getLogger(__name__)

ORTHOMOSAIC = "orthomosaic.tif"
MAX_NODATA_SHARE = 0.05  # a frame with more black (no-data) pixels than this is off the mosaic
POSE_TRIES_PER_FRAME = 50
# Near-bare frames have few plant pixels and a low, noisy cl; calibrated on them too, the break-point sat below
# a vegetated frame's cl and the law sped up over the vegetation (seen with the first shipped model).
DEFAULT_MIN_CR = 0.1


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "calibrate-law",
        help="fit the G-law's cl key points to a model's confidence under motion blur",
        description=(
            "Sample 480 x 640 camera frames at random poses over each field's orthomosaic, blur them as at "
            "speeds from nominal - q to nominal + q, measure the model's mean confidence cl at each speed, "
            "and write a law file: g2's break-point at the cl seen at the nominal speed, its ends at the cl "
            "seen at nominal + q (-1, slower) and nominal - q (+1, faster); the paper's cr points are kept. "
            "Use fields the model never saw in training. Fly with `overfomo fly --law-config OUT`."
        ),
    )
    parser.add_argument("--model", type=Path, default=None, metavar="ONNX",
                        help="the segmentation model (NAME.onnx with NAME.json beside it); default: the shipped model")
    parser.add_argument("--fields", type=Path, nargs="+", required=True, metavar="DIR",
                        help="held-out field folders, each with an orthomosaic.tif")
    parser.add_argument("--nominal", type=float, required=True, metavar="M/S", help="nominal survey speed, m/s")
    parser.add_argument("--q", type=float, default=1.0, metavar="M/S", help="speed adaptation range q, m/s (default 1)")
    parser.add_argument("--out", type=Path, required=True, metavar="TOML", help="the law file to write (TOML)")
    parser.add_argument("--frames-per-field", type=int, default=10, metavar="N", help="frames sampled per field (default 10)")
    parser.add_argument("--seed", type=int, default=0, metavar="N", help="seed of the frame poses (default 0)")
    parser.add_argument("--steps", type=int, default=2, metavar="N",
                        help="speeds measured on each side of the nominal (default 2: s-q, s-q/2, s, s+q/2, s+q)")
    parser.add_argument("--exposure-ms", type=float, default=None, metavar="MS",
                        help="use the physical blur L = v t_exp / GSD instead of the paper's L = 2 v - 3 px")
    parser.add_argument("--cr-points", type=float, nargs=3, default=None, metavar=("BARE", "MID", "PEAK"),
                        help="g1's cr key points (default: the paper's 0 0.15 0.40)")
    parser.add_argument("--w1-fraction", type=float, default=0.5, metavar="F",
                        help="w1's half-width as a share of the distance from the break-point to the nearer "
                             "cl end (default 0.5)")
    parser.add_argument("--min-cr", type=float, default=DEFAULT_MIN_CR, metavar="CR",
                        help="calibrate on the frames with at least this coverage ratio (sharp view), where the "
                             f"confidence term decides (default {DEFAULT_MIN_CR:g}; 0 uses every frame)")
    parser.set_defaults(handler=run)


# --- frames ----------------------------------------------------------------------------------------------


def _check_north_up(src, path: Path) -> float:
    transform = src.transform
    if abs(transform.b) > 1e-12 or abs(transform.d) > 1e-12:
        raise UserError(f"{path} is rotated; orthomosaics must be north-up")
    gsd_x, gsd_y = abs(transform.a), abs(transform.e)
    if gsd_x <= 0 or not math.isclose(gsd_x, gsd_y, rel_tol=1e-3):
        raise UserError(f"{path} needs square pixels, has {gsd_x:g} x {gsd_y:g}")
    if src.count < 3 or src.dtypes[0] != "uint8":
        raise UserError(f"{path} must be an RGB uint8 GeoTIFF, has {src.count} band(s) of {src.dtypes[0]}")
    return gsd_x


def rotated_crop(view: np.ndarray, yaw_deg: float, height: int, width: int) -> np.ndarray:
    """The centre `height` x `width` of `view` turned by `yaw_deg` (heading clockwise from north): the
    image's top points along the heading, so blur along the image's vertical is blur along the flight."""
    import cv2

    centre = ((view.shape[1] - 1) / 2.0, (view.shape[0] - 1) / 2.0)
    matrix = cv2.getRotationMatrix2D(centre, yaw_deg, 1.0)  # positive = counter-clockwise image turn
    matrix[0, 2] += (width - view.shape[1]) / 2.0
    matrix[1, 2] += (height - view.shape[0]) / 2.0
    return cv2.warpAffine(view, matrix, (width, height), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)


def sample_frames(orthomosaic: Path, *, count: int, rng: np.random.Generator,
                  camera: CameraModel | None = None) -> list[np.ndarray]:
    """`count` camera frames (H x W x 3 uint8) at random centres and headings, at the camera's GSD."""
    import rasterio
    from rasterio.enums import Resampling
    from rasterio.windows import Window

    camera = camera or CameraModel()
    try:
        src = rasterio.open(orthomosaic)
    except rasterio.errors.RasterioIOError as exc:
        raise UserError(f"cannot read {orthomosaic}: {exc}") from None
    with src:
        raster_gsd = _check_north_up(src, orthomosaic)
        side_cam = int(math.ceil(math.hypot(camera.width_px, camera.height_px))) + 2  # any heading fits
        side_src = int(math.ceil(side_cam * camera.gsd_m / raster_gsd))
        if side_src > src.width or side_src > src.height:
            raise UserError(
                f"{orthomosaic} is {src.width * raster_gsd:.1f} x {src.height * raster_gsd:.1f} m; a camera frame "
                f"at any heading needs {side_src * raster_gsd:.1f} m a side"
            )
        frames: list[np.ndarray] = []
        for _ in range(count * POSE_TRIES_PER_FRAME):
            col = int(rng.integers(0, src.width - side_src + 1))
            row = int(rng.integers(0, src.height - side_src + 1))
            yaw = float(rng.uniform(0.0, 360.0))
            view = src.read((1, 2, 3), window=Window(col, row, side_src, side_src), out_shape=(3, side_cam, side_cam),
                            resampling=Resampling.bilinear)
            frame = rotated_crop(np.ascontiguousarray(np.moveaxis(view, 0, -1)), yaw, camera.height_px,
                                 camera.width_px)
            if np.mean(np.all(frame == 0, axis=-1)) <= MAX_NODATA_SHARE:
                frames.append(frame)
                if len(frames) == count:
                    return frames
    raise UserError(f"{orthomosaic}: found only {len(frames)} of {count} frames on the mosaic (the rest is no-data)")


# --- the command ------------------------------------------------------------------------------------------


def _check_args(args: argparse.Namespace) -> list:
    from companion.speed_law import KeyPoints, check_speeds

    check_speeds(args.nominal, args.q)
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


def calibrate(segmenter: Any, frames: list[np.ndarray], *, nominal: float, q: float, steps: int = 2,
              blur_length=None, cr_points=None, w1_fraction: float = 0.5, min_cr: float = 0.0, metrics=None,
              progress=None):
    """Measure and fit: returns (sweep, key points), the sweep over the frames with cr >= `min_cr` only.
    The command's core, without files."""
    from ground_tools.calibration import calibrate_key_points, calibration_speeds, sweep_speeds
    from mission.motion_blur import blur_length_px

    sweep = sweep_speeds(segmenter, frames, calibration_speeds(nominal, q, steps=steps),
                         blur_length=blur_length or blur_length_px, metrics=metrics, progress=progress)
    sweep = sweep.frames_with_cr(min_cr)  # a CalibrationError is a UserError: one line, exit 2
    key_points = calibrate_key_points(sweep.cl_by_speed, nominal=nominal, q=q,
                                      cr_points=tuple(cr_points) if cr_points else None, w1_fraction=w1_fraction,
                                      blur_length=blur_length or blur_length_px)
    return sweep, key_points


def calibration_record(sweep, *, model: str, fields: list[str], frames_per_field: int, seed: int,
                       blur_model: str, w1_fraction: float, temperature: float | None, min_cr: float = 0.0,
                       frames_sampled: int | None = None) -> dict[str, Any]:
    from overfomo import __version__

    table = sweep.table()
    return {
        "method": "measured",
        "created_utc": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "overfomo_version": __version__,
        "model": model,
        "model_temperature": temperature,
        "fields": fields,
        "frames_per_field": frames_per_field,
        "min_cr": min_cr,
        "frames_used": int(sweep.cl.shape[1]),
        "frames_sampled": int(sweep.cl.shape[1]) if frames_sampled is None else frames_sampled,
        "seed": seed,
        "blur_model": blur_model,
        "w1_fraction": w1_fraction,
        "speeds_mps": [row["speed_mps"] for row in table],
        "blur_px": [row["blur_px"] for row in table],
        "cl_mean": [round(row["cl_mean"], 6) for row in table],
        "cl_std": [round(row["cl_std"], 6) for row in table],
        "cr_mean": [round(row["cr_mean"], 6) for row in table],
        "frames_where_cl_falls": round(sweep.frames_where_cl_falls, 4),
    }


def format_report(sweep, key_points, *, nominal: float, q: float) -> str:
    from ground_tools.calibration import band_edge_g

    lines = ["speed m/s  blur px  mean cl  cl std  mean cr"]
    for row in sweep.table():
        lines.append(f"{row['speed_mps']:9.2f}  {row['blur_px']:7.2f}  {row['cl_mean']:7.4f}  {row['cl_std']:6.4f}"
                     f"  {row['cr_mean']:7.4f}")
    lines.append(f"frames measured: {sweep.cl.shape[1]}; whose cl falls at every faster speed: "
                 f"{sweep.frames_where_cl_falls:.0%}")
    lo, mid, hi = key_points.cl_points
    lines.append(f"cl key points: {lo:.4f} (-1, at {nominal + q:g} m/s)  {mid:.4f} (0, at {nominal:g} m/s)  "
                 f"{hi:.4f} (+1, at {nominal - q:g} m/s)")
    lines.append(f"w1: centre {key_points.w1_centre:.4f}, half-width {key_points.w1_half_width:.4f}; "
                 f"cr key points {' '.join(f'{v:g}' for v in key_points.cr_points)}")
    edges = band_edge_g(key_points, sweep.cl_by_speed, nominal=nominal, q=q, cr=0.25)
    lines.append(f"G at cr 0.25: {edges['fast']:+.3f} at {nominal + q:g} m/s, {edges['nominal']:+.3f} at "
                 f"{nominal:g} m/s, {edges['slow']:+.3f} at {nominal - q:g} m/s")
    return "\n".join(lines)


def _temperature_of(segmenter: Any) -> float | None:
    temperature = getattr(segmenter, "temperature", None)
    return None if temperature is None else float(temperature)


def run(args: argparse.Namespace) -> int:
    fields = _check_args(args)
    from tqdm import tqdm

    from companion.app import load_segmenter
    from companion.speed_law import LawConfig, save_law_config
    from mission.motion_blur import blur_length_px

    camera = CameraModel()
    rng = np.random.default_rng(args.seed)
    frames: list[np.ndarray] = []
    for folder in tqdm(fields, desc="sampling frames", unit="field", file=sys.stderr, leave=False):
        frames.extend(sample_frames(folder.orthomosaic, count=args.frames_per_field, rng=rng, camera=camera))
    segmenter = load_segmenter(args.model)
    if args.exposure_ms is None:
        blur_length, blur_model = blur_length_px, "paper: L = max(1, 2 v - 3) px"
    else:
        exposure_s = args.exposure_ms / 1000.0

        def blur_length(speed: float) -> float:
            return blur_length_px(speed, exposure_s=exposure_s, gsd_m=camera.gsd_m)

        blur_model = f"physical: L = v t_exp / GSD, t_exp {args.exposure_ms:g} ms, GSD {camera.gsd_m:.5f} m"
    sweep, key_points = calibrate(
        segmenter, frames, nominal=args.nominal, q=args.q, steps=args.steps, blur_length=blur_length,
        cr_points=args.cr_points, w1_fraction=args.w1_fraction, min_cr=args.min_cr,
        progress=lambda it: tqdm(it, total=len(frames), desc="measuring cl", unit="frame", file=sys.stderr),
    )
    record = calibration_record(
        sweep, model=str(args.model) if args.model is not None else "default", fields=[f"{f.field.name} ({f.path})" for f in fields],
        frames_per_field=args.frames_per_field, seed=args.seed, blur_model=blur_model,
        w1_fraction=args.w1_fraction, temperature=_temperature_of(segmenter), min_cr=args.min_cr,
        frames_sampled=len(frames),
    )
    config = LawConfig(kind="overfomo", nominal=args.nominal, q=args.q, key_points=key_points, calibration=record)
    save_law_config(args.out, config)
    print(format_report(sweep, key_points, nominal=args.nominal, q=args.q))
    print(f"wrote {args.out}")
    return 0
