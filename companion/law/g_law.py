"""OverFOMO's G-law as pure functions (paper eq. 8-10, DESIGN.md "The G-law, exactly"): its parameters (the
key points, the cl expectation), G per frame, the smoothing and the speed update. The law objects that hold
the state are companion.law.speed_law; what a law file holds is companion.law.config.

Per frame the law reads the vegetation cover ratio `cr` and the model's confidence `cl` and returns
`G = w1(cl) g1(cr) + w2(cl) g2(cl)` in [-1, 1]; the commanded speed moves by `G q` and stays within
[nominal - q, nominal + q]:

- `g1(cr)`: piecewise linear through (cr0, +1), (cr1, 0), (cr2, -1): sparse vegetation -> faster.
- `g2(cl)`: piecewise linear through (cl_lo, -1), (cl_mid, 0), (cl_hi, +1): insecure detections -> slower.
- `w1(cl) = max(0, 1 - ((cl - c) / h)^2)`, `w2 = 1 - w1`: density matters at middling confidence, the
  confidence itself at its extremes. By default c and h put the parabola's zeros on cl_lo and cl_hi.

The key points are parameters. `KeyPoints.paper()` holds the paper's (cr 0 / .15 / .40, cl 1/3 / .75 / 1);
`ground_tools.calibration.key_points.calibrate_key_points` measures cl points for a given model. Nothing here does I/O.

The cr-conditioned G-law (kind "overfomo-cr-conditioned", speed_law.CrConditionedLaw): cl differs more between
frames of different content than blur moves it, so a fixed cl break-point is decided by the content. This
law reads cl against `cl_expected(cr)`, the cl the model shows at the nominal speed's blur on a frame of that
cover (`ClExpectation`: piecewise linear through a handful of knots (cr_k, cl_k), cr_k strictly increasing,
cl_k monotone, constant outside the knots; calibrated by `ground_tools.calibration.key_points.fit_cl_expectation`):

    cl_eff = cl - cl_expected(cr) + cl_mid          (cl_mid: the middle cl key point, g2's break-point)
    G      = w1(cl_eff) g1(cr) + w2(cl_eff) g2(cl_eff)

A frame whose cl is what its cover leads one to expect at the nominal speed has cl_eff = cl_mid, so g2 = 0
and it is steered like a frame at the break-point; a lower cl than expected gives a lower cl_eff (slower).
The cl key points of this kind are offsets of the band: cl_lo - cl_mid is the mean deviation seen at the
blur of nominal + q, cl_hi - cl_mid that at nominal - q.

Headroom (any G-law kind, `headroom_mps = h` in the law file's [law] table; default q, the paper's symmetric
band): the speed never rises above `nominal + h`, while it may still fall to `nominal - q`; the step per frame
stays `G q`. h may be scheduled on the nominal speed (`HeadroomSchedule`, piecewise linear through knots).
With h = 0 the law only ever slows down, over dense vegetation, and comes back to the nominal elsewhere: measured
on the WeedMap twins, speeding up over sparse frames blurs the weeds they still hold (README, "Results").

Smoothing (either G-law kind, `smoothing_frames = k` in the law file, 1 = off, the default): the G that
moves the speed is the mean of the last k frames' G (fewer right after a start or a reset):
`s_i = clip(s_{i-1} + q mean(G_{i-k+1} .. G_i), nominal - q, nominal + q)`. `G(cr, cl)` returns that mean
as the next `step(cr, cl)` would apply it, without changing the state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from mission.errors import UserError

MAX_SMOOTHING_FRAMES = 10  # a longer memory answers too late to the field under the camera


class LawConfigError(UserError, ValueError):
    """Key points, speeds or a law file that cannot be used (a UserError, and a ValueError for library use)."""


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _check_triple(name: str, points: Any) -> tuple[float, float, float]:
    try:
        values = tuple(float(p) for p in points)
    except (TypeError, ValueError):
        raise LawConfigError(f"{name} key points must be three numbers, got {points!r}") from None
    if len(values) != 3:
        raise LawConfigError(f"{name} key points must be three numbers, got {len(values)}")
    if not all(math.isfinite(v) for v in values):
        raise LawConfigError(f"{name} key points must be finite, got {values}")
    if not values[0] < values[1] < values[2]:
        raise LawConfigError(f"{name} key points must be strictly increasing, got {values}")
    return values  # type: ignore[return-value]


@dataclass(frozen=True, kw_only=True)
class KeyPoints:
    """Where g1, g2 and w1 bend. `w1_centre` / `w1_half_width` default to the middle and half-width of the cl
    range, so w1 vanishes at both cl ends (with the paper's points: 2/3 and 1/3, exactly DESIGN.md)."""

    cr_points: tuple[float, float, float] = (0.0, 0.15, 0.40)
    cl_points: tuple[float, float, float] = (1.0 / 3.0, 0.75, 1.0)
    w1_centre: float | None = None
    w1_half_width: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "cr_points", _check_triple("cr", self.cr_points))
        object.__setattr__(self, "cl_points", _check_triple("cl", self.cl_points))
        cl_lo, _, cl_hi = self.cl_points
        if self.w1_centre is None:
            object.__setattr__(self, "w1_centre", (cl_lo + cl_hi) / 2.0)
        if self.w1_half_width is None:
            object.__setattr__(self, "w1_half_width", (cl_hi - cl_lo) / 2.0)
        if not (_is_number(self.w1_centre) and math.isfinite(self.w1_centre)):
            raise LawConfigError(f"w1 centre must be a finite number, got {self.w1_centre!r}")
        if not (
            _is_number(self.w1_half_width) and math.isfinite(self.w1_half_width) and self.w1_half_width > 0
        ):
            raise LawConfigError(f"w1 half-width must be a positive number, got {self.w1_half_width!r}")
        object.__setattr__(self, "w1_centre", float(self.w1_centre))
        object.__setattr__(self, "w1_half_width", float(self.w1_half_width))

    @classmethod
    def paper(cls) -> KeyPoints:
        """The paper's appendix: cl cannot fall below 1/3 with three classes, 0.75 is adequate detection,
        cr above 0.40 is peak vegetation and below 0.15 sparse."""
        return cls()

    def as_dict(self) -> dict[str, Any]:
        return {
            "cr": list(self.cr_points),
            "cl": list(self.cl_points),
            "w1_centre": self.w1_centre,
            "w1_half_width": self.w1_half_width,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> KeyPoints:
        unknown = set(data) - {"cr", "cl", "w1_centre", "w1_half_width"}
        if unknown:
            raise LawConfigError(f"unknown key-point entries: {', '.join(sorted(unknown))}")
        paper = cls.paper()
        return cls(
            cr_points=data.get("cr", paper.cr_points),
            cl_points=data.get("cl", paper.cl_points),
            w1_centre=data.get("w1_centre"),
            w1_half_width=data.get("w1_half_width"),
        )


@dataclass(frozen=True, kw_only=True)
class ClExpectation:
    """The cl expected at the nominal speed's blur for a frame of cover cr: piecewise linear through the
    knots (cr_knots[k], cl_knots[k]), constant outside them. cr knots strictly increasing, cl knots monotone
    (all rising or all falling), at least two of each."""

    cr_knots: tuple[float, ...]
    cl_knots: tuple[float, ...]

    def __post_init__(self) -> None:
        crs, cls = _checked_knots("cl expectation", ("cr", self.cr_knots), ("cl", self.cl_knots))
        steps = [b - a for a, b in zip(cls, cls[1:], strict=False)]
        if not (all(d >= 0 for d in steps) or all(d <= 0 for d in steps)):
            raise LawConfigError(
                f"cl expectation cl knots must be monotone (all rising or all falling), got {cls}"
            )
        object.__setattr__(self, "cr_knots", crs)
        object.__setattr__(self, "cl_knots", cls)

    def expected(self, cr: float) -> float:
        return _piecewise_linear(cr, self.cr_knots, self.cl_knots)

    def as_dict(self) -> dict[str, Any]:
        return {"cr": list(self.cr_knots), "cl": list(self.cl_knots)}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ClExpectation:
        unknown = set(data) - {"cr", "cl"}
        if unknown:
            raise LawConfigError(f"unknown cl_expectation entries: {', '.join(sorted(unknown))}")
        if "cr" not in data or "cl" not in data:
            raise LawConfigError("cl_expectation needs both cr and cl knots")
        return cls(cr_knots=data["cr"], cl_knots=data["cl"])


@dataclass(frozen=True, kw_only=True)
class HeadroomSchedule:
    """The headroom scheduled on the nominal speed (gain scheduling): piecewise linear through the knots
    (nominal_knots[k], headroom_knots[k]), constant outside them; nominal knots strictly increasing, every
    headroom >= 0. A law file writes it as `headroom_mps = {nominal_mps = [...], headroom_mps = [...]}`."""

    nominal_knots: tuple[float, ...]
    headroom_knots: tuple[float, ...]

    def __post_init__(self) -> None:
        nominals, headrooms = _checked_knots(
            "headroom schedule", ("nominal_mps", self.nominal_knots), ("headroom_mps", self.headroom_knots)
        )
        if min(headrooms) < 0:
            raise LawConfigError(f"a headroom schedule needs headrooms >= 0, got {headrooms}")
        object.__setattr__(self, "nominal_knots", nominals)
        object.__setattr__(self, "headroom_knots", headrooms)

    def at(self, nominal: float) -> float:
        return _piecewise_linear(nominal, self.nominal_knots, self.headroom_knots)

    def as_dict(self) -> dict[str, Any]:
        return {"nominal_mps": list(self.nominal_knots), "headroom_mps": list(self.headroom_knots)}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> HeadroomSchedule:
        unknown = set(data) - {"nominal_mps", "headroom_mps"}
        if unknown or "nominal_mps" not in data or "headroom_mps" not in data:
            raise LawConfigError(
                "a headroom schedule is {nominal_mps = [...], headroom_mps = [...]}, "
                f"got entries {', '.join(sorted(data)) or 'none'}"
            )
        return cls(nominal_knots=data["nominal_mps"], headroom_knots=data["headroom_mps"])


def _checked_knots(
    what: str, xs: tuple[str, Any], ys: tuple[str, Any]
) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """The knots of a piecewise-linear table as floats: as many of each, at least two, finite, the first
    strictly increasing. `xs` and `ys` are (name, values); a LawConfigError names `what` and the table."""
    (x_name, x_values), (y_name, y_values) = xs, ys
    try:
        x_knots = tuple(float(v) for v in x_values)
        y_knots = tuple(float(v) for v in y_values)
    except (TypeError, ValueError):
        raise LawConfigError(
            f"{what} knots must be lists of numbers, got {x_values!r}, {y_values!r}"
        ) from None
    if len(x_knots) < 2 or len(x_knots) != len(y_knots):
        raise LawConfigError(
            f"{what} needs as many {x_name} as {y_name} knots, at least two, got {len(x_knots)} and {len(y_knots)}"
        )
    if not all(math.isfinite(v) for v in x_knots + y_knots):
        raise LawConfigError(f"{what} knots must be finite, got {x_name} {x_knots}, {y_name} {y_knots}")
    if not all(a < b for a, b in zip(x_knots, x_knots[1:], strict=False)):
        raise LawConfigError(f"{what} {x_name} knots must be strictly increasing, got {x_knots}")
    return x_knots, y_knots


# --- the pure pieces ------------------------------------------------------------------------------------


def band_top(nominal: float, q: float, headroom: float | None) -> float:
    """The highest speed a law may command: nominal + q, or nominal + headroom when it has one."""
    return nominal + (q if headroom is None else headroom)


def _piecewise_linear(x: float, xs: tuple[float, ...], ys: tuple[float, ...]) -> float:
    """Through the knots (xs[k], ys[k]), xs strictly increasing; constant outside them."""
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    for k in range(1, len(xs)):
        if x <= xs[k]:
            return ys[k - 1] + (ys[k] - ys[k - 1]) * (x - xs[k - 1]) / (xs[k] - xs[k - 1])
    raise AssertionError("unreachable: x lies within the knots")


def _three_point_ramp(x: float, points: tuple[float, float, float], start: float, end: float) -> float:
    """Piecewise linear through (p0, start), (p1, midway), (p2, end), constant outside [p0, p2]."""
    p0, p1, p2 = points
    middle = (start + end) / 2.0
    if x <= p0:
        return start
    if x >= p2:
        return end
    if x <= p1:
        return start + (middle - start) * (x - p0) / (p1 - p0)
    return middle + (end - middle) * (x - p1) / (p2 - p1)


def g1(cr: float, key_points: KeyPoints | None = None) -> float:
    """Vegetation term: +1 on bare ground, 0 at the middle cr point, -1 at peak vegetation."""
    return _three_point_ramp(cr, (key_points or _PAPER).cr_points, 1.0, -1.0)


def g2(cl: float, key_points: KeyPoints | None = None) -> float:
    """Confidence term: -1 at the lowest confidence, 0 where detections become adequate, +1 at full."""
    return _three_point_ramp(cl, (key_points or _PAPER).cl_points, -1.0, 1.0)


def w1(cl: float, key_points: KeyPoints | None = None) -> float:
    """Weight of the vegetation term: a parabola over the cl range, 1 at its centre, 0 at and beyond its ends."""
    kp = key_points or _PAPER
    return max(0.0, 1.0 - ((cl - kp.w1_centre) / kp.w1_half_width) ** 2)


def w2(cl: float, key_points: KeyPoints | None = None) -> float:
    return 1.0 - w1(cl, key_points)


def check_metric(name: str, value: Any) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise ValueError(
            f"{name} is {number}: the frame's metrics are unusable (treat as an inference failure)"
        )
    return number


def g_value(cr: float, cl: float, key_points: KeyPoints | None = None) -> float:
    """G = w1(cl) g1(cr) + w2(cl) g2(cl), in [-1, 1]. Values outside [0, 1] fall on the constant ends."""
    cr = check_metric("cr", cr)
    cl = check_metric("cl", cl)
    kp = key_points or _PAPER
    weight = w1(cl, kp)
    return weight * g1(cr, kp) + (1.0 - weight) * g2(cl, kp)


def conditioned_cl(cr: float, cl: float, key_points: KeyPoints, expectation: ClExpectation) -> float:
    """cl_eff = cl - cl_expected(cr) + cl_mid: the frame's confidence as if its content were average."""
    return cl - expectation.expected(cr) + key_points.cl_points[1]


def g_value_cr_conditioned(cr: float, cl: float, key_points: KeyPoints, expectation: ClExpectation) -> float:
    """G = w1(cl_eff) g1(cr) + w2(cl_eff) g2(cl_eff), cl_eff = `conditioned_cl` (module doc), in [-1, 1]."""
    cr = check_metric("cr", cr)
    cl = check_metric("cl", cl)
    return g_value(cr, conditioned_cl(cr, cl, key_points, expectation), key_points)


def check_smoothing_frames(frames: Any) -> int:
    if not (isinstance(frames, int) and not isinstance(frames, bool) and 1 <= frames <= MAX_SMOOTHING_FRAMES):
        raise LawConfigError(
            f"smoothing_frames must be a whole number from 1 (off) to {MAX_SMOOTHING_FRAMES}, got {frames!r}"
        )
    return frames


def smoothed_g(recent: tuple[float, ...] | list[float], value: float, frames: int) -> float:
    """The mean of this frame's G and up to `frames - 1` earlier ones (`recent`, oldest first)."""
    earlier = list(recent)[max(0, len(recent) - (frames - 1)) :] if frames > 1 else []
    return (sum(earlier) + value) / (len(earlier) + 1)


def check_speeds(nominal: float, q: float) -> tuple[float, float]:
    """The nominal speed must be positive and the adaptation range q in [0, nominal)."""
    if not (_is_number(nominal) and math.isfinite(nominal) and nominal > 0):
        raise LawConfigError(f"nominal speed must be a positive number of m/s, got {nominal!r}")
    if not (_is_number(q) and math.isfinite(q) and 0 <= q < nominal):
        raise LawConfigError(f"q must be in [0, nominal speed {nominal}) m/s, got {q!r}")
    return float(nominal), float(q)


def check_headroom(headroom: Any) -> float | HeadroomSchedule | None:
    """How far above the nominal the law may command (None: q, the paper's band): a number >= 0, or a
    HeadroomSchedule (a law file's table becomes one)."""
    if headroom is None or isinstance(headroom, HeadroomSchedule):
        return headroom
    if isinstance(headroom, dict):
        return HeadroomSchedule.from_dict(headroom)
    if not (_is_number(headroom) and math.isfinite(headroom) and headroom >= 0):
        raise LawConfigError(
            f"headroom must be a number of m/s >= 0 or a schedule on the nominal, got {headroom!r}"
        )
    return float(headroom)


def headroom_at(headroom: float | HeadroomSchedule | None, nominal: float) -> float | None:
    """The headroom a law flown at `nominal` gets."""
    return headroom.at(nominal) if isinstance(headroom, HeadroomSchedule) else headroom


def commanded_speed(prev: float, G: float, nominal: float, q: float, headroom: float | None = None) -> float:
    """Paper eq. 10: s_i = clip(s_{i-1} + G q, nominal - q, nominal + q); with a headroom h the top is
    nominal + h."""
    prev = check_metric("previous speed", prev)
    G = check_metric("G", G)
    return min(band_top(nominal, q, headroom), max(nominal - q, prev + G * q))


_PAPER = KeyPoints.paper()
