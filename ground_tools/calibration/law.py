"""Calibrating the G-law for a model (what `overfomo calibrate-law` does, without its arguments and output):
sample camera frames over held-out orthomosaics, measure the model's confidence under the blur of speeds
around the nominal, fit the cl key points, and describe the calibration for the law file.

Frames are 480 x 640 camera views at random positions and headings over each field's orthomosaic,
resampled to the camera's GSD; each is blurred as at speeds from nominal - q to nominal + q and segmented.
`calibrate` fits the plain G-law's key points, `calibrate_cr_conditioned` those of the cr-conditioned law
and its cl expectation. The maths is in ground_tools.calibration.key_points.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from ground_tools.calibration.key_points import (
    DEFAULT_EXPECTATION_KNOTS,
    CrConditionedCalibration,
    calibrate_key_points,
)
from ground_tools.calibration.key_points import calibrate_cr_conditioned as fit_cr_conditioned
from ground_tools.calibration.speed_sweep import calibration_speeds, sweep_speeds
from mission.camera import CameraModel
from mission.errors import UserError
from mission.motion_blur import blur_length_px
from mission.progress import ProgressCallback, no_progress

MAX_NODATA_SHARE = 0.05  # a frame with more black (no-data) pixels than this is off the mosaic
POSE_TRIES_PER_FRAME = 50
# Near-bare frames have few plant pixels and a low, noisy cl; calibrated on them too, the break-point sat
# below a vegetated frame's cl and the law sped up over the vegetation (seen with the first shipped model).
DEFAULT_MIN_CR = 0.1
PAPER_BLUR_MODEL = "paper: L = max(1, 2 v - 3) px"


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
    return cv2.warpAffine(
        view,
        matrix,
        (width, height),
        flags=cv2.INTER_CUBIC,  # as the camera emulator
        borderMode=cv2.BORDER_CONSTANT,
    )


def sample_frames(
    orthomosaic: Path, *, count: int, rng: np.random.Generator, camera: CameraModel | None = None
) -> list[np.ndarray]:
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
                f"{orthomosaic} is {src.width * raster_gsd:.1f} x {src.height * raster_gsd:.1f} m; a camera "
                f"frame at any heading needs {side_src * raster_gsd:.1f} m a side"
            )
        frames: list[np.ndarray] = []
        for _ in range(count * POSE_TRIES_PER_FRAME):
            col = int(rng.integers(0, src.width - side_src + 1))
            row = int(rng.integers(0, src.height - side_src + 1))
            yaw = float(rng.uniform(0.0, 360.0))
            view = src.read(
                (1, 2, 3),
                window=Window(col, row, side_src, side_src),
                out_shape=(3, side_cam, side_cam),
                resampling=Resampling.average,
            )  # area average: the camera's reduction
            frame = rotated_crop(
                np.ascontiguousarray(np.moveaxis(view, 0, -1)), yaw, camera.height_px, camera.width_px
            )
            if np.mean(np.all(frame == 0, axis=-1)) <= MAX_NODATA_SHARE:
                frames.append(frame)
                if len(frames) == count:
                    return frames
    raise UserError(
        f"{orthomosaic}: found only {len(frames)} of {count} frames on the mosaic (the rest is no-data)"
    )


def sample_fields(
    orthomosaics: Sequence[Path],
    *,
    count_per_field: int,
    rng: np.random.Generator,
    camera: CameraModel | None = None,
    progress: ProgressCallback = no_progress,
) -> list[np.ndarray]:
    """`sample_frames` over each orthomosaic in turn, from one random stream; progress counts fields."""
    frames: list[np.ndarray] = []
    progress("sampling frames", 0, len(orthomosaics))
    for done, orthomosaic in enumerate(orthomosaics, start=1):
        frames.extend(sample_frames(orthomosaic, count=count_per_field, rng=rng, camera=camera))
        progress("sampling frames", done, len(orthomosaics))
    return frames


def blur_length_model(exposure_ms: float | None, camera: CameraModel) -> tuple[Callable[[float], float], str]:
    """The blur length per speed and its description: the paper's L = 2 v - 3 px, or the physical
    L = v t_exp / GSD when an exposure time is given."""
    if exposure_ms is None:
        return blur_length_px, PAPER_BLUR_MODEL
    exposure_s = exposure_ms / 1000.0

    def blur_length(speed: float) -> float:
        return blur_length_px(speed, exposure_s=exposure_s, gsd_m=camera.gsd_m)

    return blur_length, f"physical: L = v t_exp / GSD, t_exp {exposure_ms:g} ms, GSD {camera.gsd_m:.5f} m"


def _measure_and_fit(
    segmenter: Any,
    frames: list[np.ndarray],
    fit: Callable[..., Any],
    *,
    nominal: float,
    q: float,
    steps: int,
    blur_length,
    cr_points,
    w1_fraction: float,
    min_cr: float,
    metrics,
    progress: ProgressCallback,
):
    """What the two calibrations share: the sweep over the frames with cr >= `min_cr`, and
    `fit(sweep, nominal=, q=, cr_points=, w1_fraction=, blur_length=)` of it. Returns (sweep, fitted)."""
    blur_length = blur_length or blur_length_px
    sweep = sweep_speeds(
        segmenter,
        frames,
        calibration_speeds(nominal, q, steps=steps),
        blur_length=blur_length,
        metrics=metrics,
        progress=progress,
    ).frames_with_cr(min_cr)  # a CalibrationError is a UserError: one line, exit 2
    fitted = fit(
        sweep,
        nominal=nominal,
        q=q,
        cr_points=tuple(cr_points) if cr_points else None,
        w1_fraction=w1_fraction,
        blur_length=blur_length,
    )
    return sweep, fitted


def calibrate(
    segmenter: Any,
    frames: list[np.ndarray],
    *,
    nominal: float,
    q: float,
    steps: int = 2,
    blur_length=None,
    cr_points=None,
    w1_fraction: float = 0.5,
    min_cr: float = 0.0,
    metrics=None,
    progress: ProgressCallback = no_progress,
):
    """Measure and fit: returns (sweep, key points), the sweep over the frames with cr >= `min_cr` only."""

    def fit(sweep, **options):
        return calibrate_key_points(sweep.cl_by_speed, **options)

    return _measure_and_fit(
        segmenter,
        frames,
        fit,
        nominal=nominal,
        q=q,
        steps=steps,
        blur_length=blur_length,
        cr_points=cr_points,
        w1_fraction=w1_fraction,
        min_cr=min_cr,
        metrics=metrics,
        progress=progress,
    )


def calibrate_cr_conditioned(
    segmenter: Any,
    frames: list[np.ndarray],
    *,
    nominal: float,
    q: float,
    steps: int = 2,
    blur_length=None,
    cr_points=None,
    w1_fraction: float = 0.5,
    min_cr: float = 0.0,
    knots: int = DEFAULT_EXPECTATION_KNOTS,
    metrics=None,
    progress: ProgressCallback = no_progress,
) -> tuple[Any, CrConditionedCalibration]:
    """Measure as `calibrate`, fit the cr-conditioned law: returns (sweep, CrConditionedCalibration)."""

    def fit(sweep, **options):
        return fit_cr_conditioned(sweep.speeds, sweep.cr, sweep.cl, knots=knots, **options)

    return _measure_and_fit(
        segmenter,
        frames,
        fit,
        nominal=nominal,
        q=q,
        steps=steps,
        blur_length=blur_length,
        cr_points=cr_points,
        w1_fraction=w1_fraction,
        min_cr=min_cr,
        metrics=metrics,
        progress=progress,
    )


def calibration_record(
    sweep,
    *,
    version: str,
    model: str,
    fields: list[str],
    frames_per_field: int,
    seed: int,
    blur_model: str,
    w1_fraction: float,
    temperature: float | None,
    min_cr: float = 0.0,
    frames_sampled: int | None = None,
    conditioned: CrConditionedCalibration | None = None,
) -> dict[str, Any]:
    """The law file's [calibration] table: how the key points were measured (`version`: the software's);
    with `conditioned`, also how the cl expectation was fitted and each speed's deviation from it."""
    table = sweep.table()
    extra: dict[str, Any] = {}
    if conditioned is not None:
        extra = {
            "cl_expectation_fit": f"isotonic cl on cr at the nominal speed, {len(conditioned.expectation.cr_knots)} "
            "knots at cr quantiles, mean deviation 0",
            "cl_deviation_mean": [round(v, 6) for v in conditioned.deviation_mean],
            "cl_deviation_std": [round(v, 6) for v in conditioned.deviation_std],
        }
    return {
        "method": "measured",
        "created_utc": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "overfomo_version": version,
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
    } | extra


def model_temperature(segmenter: Any) -> float | None:
    temperature = getattr(segmenter, "temperature", None)
    return None if temperature is None else float(temperature)
