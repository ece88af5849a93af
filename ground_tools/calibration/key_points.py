"""Law calibration maths: the G-law's cl key points from cl measured against speed, and the cr-conditioned
law's cl expectation (DESIGN.md, "The key points assume a model whose confidence means something"). The
measuring itself is ground_tools.calibration.speed_sweep; the model's own calibration (temperature scaling, expected
calibration error) is ground_tools.calibration.probabilities.

Law calibration in one paragraph: the break-point of g2 (where G's confidence term changes sign) is the
mean cl the model shows at the blur of the nominal speed; g2 reaches -1 at the cl seen at the blur of
nominal + q and +1 at the cl seen at nominal - q. A model's cl spans only a few hundredths over that band,
so w1 (which hands the frame to the vegetation term g1) is narrowed around the break-point: far from it the
confidence decides (a frame as blurred as at nominal + q slows the drone, one as sharp as at nominal - q
speeds it up, whatever its vegetation); near it, at the speed the user asked for, the vegetation decides.

The cr-conditioned law (companion.law.speed_law, kind "overfomo-cr-conditioned") reads cl against the cl expected
for the frame's cover. `fit_cl_expectation` fits that expectation on the frames at the nominal speed's blur:
an isotonic (monotone, rising or falling, whichever fits better) regression of cl on cr, sampled at a
handful of cr quantiles and shifted so that the frames' mean deviation from it is exactly 0.
`calibrate_cr_conditioned` then measures each speed's mean deviation cl - cl_expected(cr) and places the cl
key points as above on the deviations, centred on the mean cl at the nominal speed: the content's share of
cl's spread no longer decides the break-point.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from companion.law.g_law import ClExpectation, KeyPoints, LawConfigError, check_speeds, g_value
from mission.errors import UserError
from mission.motion_blur import blur_length_px

DEFAULT_EXPECTATION_KNOTS = 5
MAX_EXPECTATION_KNOTS = 20


class CalibrationError(UserError, ValueError):
    """Measurements that cannot calibrate anything (a UserError, and a ValueError for library use)."""


# --- the law's key points -------------------------------------------------------------------------------


def _check_cl_by_speed(cl_by_speed: Mapping[float, float]) -> tuple[np.ndarray, np.ndarray]:
    if not cl_by_speed:
        raise CalibrationError("no cl measurements to calibrate the law with")
    try:
        pairs = sorted((float(s), float(c)) for s, c in cl_by_speed.items())
    except (TypeError, ValueError):
        raise CalibrationError("cl measurements must map speeds (m/s) to mean cl values") from None
    speeds = np.array([s for s, _ in pairs])
    cls = np.array([c for _, c in pairs])
    if not (np.all(np.isfinite(speeds)) and np.all(np.isfinite(cls))):
        raise CalibrationError(f"cl measurements contain NaN or infinite values: {dict(pairs)}")
    if np.any(cls < 0) or np.any(cls > 1):
        raise CalibrationError(f"cl values must lie in [0, 1], got {cls.tolist()}")
    return speeds, cls


def cl_at_speed(cl_by_speed: Mapping[float, float], speed: float) -> float:
    """Mean cl at a speed, linear between the measured speeds; no extrapolation."""
    speeds, cls = _check_cl_by_speed(cl_by_speed)
    tolerance = 1e-9
    if speed < speeds[0] - tolerance or speed > speeds[-1] + tolerance:
        raise CalibrationError(
            f"no cl measured near {speed:g} m/s: measurements span {speeds[0]:g} to {speeds[-1]:g} m/s; "
            "measure at nominal - q, nominal and nominal + q"
        )
    return float(np.interp(speed, speeds, cls))


def calibrate_key_points(
    cl_by_speed: Mapping[float, float],
    *,
    nominal: float,
    q: float,
    base: KeyPoints | None = None,
    cr_points: tuple[float, float, float] | None = None,
    w1_fraction: float = 0.5,
    min_step: float = 1e-4,
    blur_length: Callable[[float], float] = blur_length_px,
) -> KeyPoints:
    """cl key points from the model's mean cl measured at several speeds (their blur).

    cl_lo = cl at nominal + q (g2 = -1), cl_mid = cl at nominal (g2 = 0), cl_hi = cl at nominal - q (+1).
    The cr points are `cr_points`, else `base`'s (the paper's by default). w1 is centred on cl_mid with a
    half-width of `w1_fraction` times the nearer end's distance, so that it has vanished well before either
    end: a frame whose cl is nearer an end than that is steered by its confidence alone (see the module doc).
    """
    nominal, q = check_speeds(nominal, q)
    if q <= 0:
        raise CalibrationError("law calibration needs q > 0: the band nominal +/- q sets the cl end points")
    if not (math.isfinite(w1_fraction) and 0 < w1_fraction <= 1):
        raise CalibrationError(f"w1 fraction must be in (0, 1], got {w1_fraction!r}")
    base = base if base is not None else KeyPoints.paper()
    fast, mid, slow = (cl_at_speed(cl_by_speed, s) for s in (nominal + q, nominal, nominal - q))
    if not (mid - fast >= min_step and slow - mid >= min_step):
        blur = [float(blur_length(s)) for s in (nominal - q, nominal, nominal + q)]
        measured = (
            f"mean cl {slow:.4f} at {nominal - q:g} m/s (blur {blur[0]:g} px), {mid:.4f} at {nominal:g} m/s "
            f"({blur[1]:g} px), {fast:.4f} at {nominal + q:g} m/s ({blur[2]:g} px)"
        )
        if blur[0] >= blur[1] or blur[1] >= blur[2]:
            raise CalibrationError(
                f"the blur does not grow across {nominal - q:g}..{nominal + q:g} m/s ({measured}); "
                "choose a nominal speed and q whose band lies where blur grows with speed"
            )
        raise CalibrationError(
            f"the model's confidence does not fall with blur: {measured}; it must decrease with speed by at "
            f"least {min_step:g} per step. Calibrate the model (temperature scaling), train it longer, or widen q"
        )
    half_width = w1_fraction * min(mid - fast, slow - mid)
    try:
        return KeyPoints(
            cr_points=cr_points if cr_points is not None else base.cr_points,
            cl_points=(fast, mid, slow),
            w1_centre=mid,
            w1_half_width=half_width,
        )
    except LawConfigError as exc:
        raise CalibrationError(f"calibrated key points are unusable: {exc}") from None


def band_edge_g(
    key_points: KeyPoints, cl_by_speed: Mapping[float, float], *, nominal: float, q: float, cr: float = 0.25
) -> dict[str, float]:
    """G for a frame of cover `cr` showing the mean cl of nominal + q, nominal and nominal - q.
    A calibrated law must give G < 0 at nominal + q and G > 0 at nominal - q on a vegetated frame."""
    return {
        "fast": g_value(cr, cl_at_speed(cl_by_speed, nominal + q), key_points),
        "nominal": g_value(cr, cl_at_speed(cl_by_speed, nominal), key_points),
        "slow": g_value(cr, cl_at_speed(cl_by_speed, nominal - q), key_points),
    }


# --- the cr-conditioned law -----------------------------------------------------------------------------


def isotonic_fit(y: np.ndarray, weights: np.ndarray, *, increasing: bool = True) -> np.ndarray:
    """Weighted least-squares monotone fit of `y` (ordered by its abscissa): pool adjacent violators."""
    sign = 1.0 if increasing else -1.0
    values: list[float] = []
    masses: list[float] = []
    sizes: list[int] = []
    for value, mass in zip(
        sign * np.asarray(y, dtype=np.float64), np.asarray(weights, dtype=np.float64), strict=True
    ):
        values.append(float(value))
        masses.append(float(mass))
        sizes.append(1)
        while len(values) > 1 and values[-2] > values[-1]:
            v2, m2, n2 = values.pop(), masses.pop(), sizes.pop()
            v1, m1, n1 = values.pop(), masses.pop(), sizes.pop()
            values.append((v1 * m1 + v2 * m2) / (m1 + m2))
            masses.append(m1 + m2)
            sizes.append(n1 + n2)
    return sign * np.repeat(np.array(values), sizes)


def _expected(expectation: ClExpectation, cr: np.ndarray) -> np.ndarray:
    """`ClExpectation.expected` for many frames (np.interp is constant outside the knots, as it is)."""
    return np.interp(cr, expectation.cr_knots, expectation.cl_knots)


def fit_cl_expectation(cr: Any, cl: Any, *, knots: int = DEFAULT_EXPECTATION_KNOTS) -> ClExpectation:
    """cl_expected(cr) from frames' (cr, cl) at one blur: an isotonic regression of cl on cr (rising or
    falling, the one with the smaller squared error; rising on a tie), read at `knots` cr quantiles of the
    frames (fewer where quantiles coincide), then shifted so the frames' mean cl - cl_expected(cr) is 0."""
    cr = np.asarray(cr, dtype=np.float64).reshape(-1)
    cl = np.asarray(cl, dtype=np.float64).reshape(-1)
    if not (isinstance(knots, int) and 2 <= knots <= MAX_EXPECTATION_KNOTS):
        raise CalibrationError(f"the cl expectation needs 2 to {MAX_EXPECTATION_KNOTS} knots, got {knots!r}")
    if cr.shape != cl.shape or cr.size == 0:
        raise CalibrationError(f"need one cl per cr, got {cr.size} cr and {cl.size} cl values")
    if not (np.all(np.isfinite(cr)) and np.all(np.isfinite(cl))):
        raise CalibrationError("frame metrics contain NaN or infinite values")
    if np.any((cr < 0) | (cr > 1) | (cl < 0) | (cl > 1)):
        raise CalibrationError("cr and cl must lie in [0, 1]")
    unique_cr, inverse, counts = np.unique(cr, return_inverse=True, return_counts=True)
    if unique_cr.size < 2:
        raise CalibrationError(
            f"the cl expectation needs frames of at least two different coverage ratios, "
            f"all {cr.size} have cr {unique_cr[0]:.4f}; sample more frames or fields"
        )
    mean_cl = np.bincount(inverse, weights=cl) / counts
    fits = [isotonic_fit(mean_cl, counts, increasing=rising) for rising in (True, False)]
    errors = [float(np.sum(counts * (mean_cl - fit) ** 2)) for fit in fits]
    fitted = fits[0] if errors[0] <= errors[1] else fits[1]
    knot_cr = np.unique(np.quantile(cr, np.linspace(0.0, 1.0, knots)))
    if knot_cr.size < 2:
        knot_cr = unique_cr[[0, -1]]
    knot_cl = np.interp(knot_cr, unique_cr, fitted)
    shifted = ClExpectation(cr_knots=tuple(knot_cr), cl_knots=tuple(knot_cl))
    offset = float(np.mean(cl - _expected(shifted, cr)))
    return ClExpectation(cr_knots=tuple(knot_cr), cl_knots=tuple(knot_cl + offset))


@dataclass(frozen=True, kw_only=True)
class CrConditionedCalibration:
    """The cr-conditioned law's calibration: its key points and expectation, and per measured speed the
    mean and spread (std over frames) of cl - cl_expected(cr)."""

    key_points: KeyPoints
    expectation: ClExpectation
    speeds: tuple[float, ...]
    deviation_mean: tuple[float, ...]
    deviation_std: tuple[float, ...]
    reference_cl: float  # the mean cl at the nominal speed: cl_mid

    @property
    def cl_by_speed(self) -> dict[float, float]:
        """cl_eff of a frame showing each speed's mean deviation: what the key points were placed on."""
        return {s: self.reference_cl + d for s, d in zip(self.speeds, self.deviation_mean, strict=True)}


def calibrate_cr_conditioned(
    speeds: Sequence[float],
    cr: Any,
    cl: Any,
    *,
    nominal: float,
    q: float,
    knots: int = DEFAULT_EXPECTATION_KNOTS,
    cr_points: tuple[float, float, float] | None = None,
    w1_fraction: float = 0.5,
    min_step: float = 1e-4,
    blur_length: Callable[[float], float] = blur_length_px,
) -> CrConditionedCalibration:
    """Key points and cl expectation from frames' (cr, cl) per speed (arrays of shape (speeds, frames), as a
    SpeedSweep holds them): the expectation fitted at the nominal speed, the key points placed by
    `calibrate_key_points` on reference + mean deviation per speed, reference = the mean cl at the nominal."""
    speeds = tuple(float(s) for s in speeds)
    cr = np.asarray(cr, dtype=np.float64)
    cl = np.asarray(cl, dtype=np.float64)
    if cr.shape != cl.shape or cr.ndim != 2 or cr.shape[0] != len(speeds):
        raise CalibrationError(
            f"need (speeds, frames) arrays for {len(speeds)} speeds, got cr {cr.shape}, cl {cl.shape}"
        )
    nominal_index = [i for i, s in enumerate(speeds) if math.isclose(s, nominal, abs_tol=1e-9)]
    if not nominal_index:
        raise CalibrationError(
            f"no frames measured at the nominal speed {nominal:g} m/s (measured at "
            f"{', '.join(f'{s:g}' for s in speeds)})"
        )
    at_nominal = nominal_index[0]
    expectation = fit_cl_expectation(cr[at_nominal], cl[at_nominal], knots=knots)
    deviation = cl - _expected(expectation, cr)
    reference = float(cl[at_nominal].mean())
    means = tuple(float(v) for v in deviation.mean(axis=1))
    key_points = calibrate_key_points(
        {s: reference + d for s, d in zip(speeds, means, strict=True)},
        nominal=nominal,
        q=q,
        cr_points=cr_points,
        w1_fraction=w1_fraction,
        min_step=min_step,
        blur_length=blur_length,
    )
    return CrConditionedCalibration(
        key_points=key_points,
        expectation=expectation,
        speeds=speeds,
        deviation_mean=means,
        deviation_std=tuple(float(v) for v in deviation.std(axis=1)),
        reference_cl=reference,
    )
