"""The speed laws: OverFOMO's G-law (paper eq. 8-10, DESIGN.md "The G-law, exactly") and the constant speed
of STC-PA behind the same interface.

Per frame the law reads the vegetation cover ratio `cr` and the model's confidence `cl` and returns
`G = w1(cl) g1(cr) + w2(cl) g2(cl)` in [-1, 1]; the commanded speed moves by `G q` and stays within
[nominal - q, nominal + q]:

- `g1(cr)`: piecewise linear through (cr0, +1), (cr1, 0), (cr2, -1): sparse vegetation -> faster.
- `g2(cl)`: piecewise linear through (cl_lo, -1), (cl_mid, 0), (cl_hi, +1): insecure detections -> slower.
- `w1(cl) = max(0, 1 - ((cl - c) / h)^2)`, `w2 = 1 - w1`: density matters at middling confidence, the
  confidence itself at its extremes. By default c and h put the parabola's zeros on cl_lo and cl_hi.

The key points are parameters. `KeyPoints.paper()` holds the paper's (cr 0 / .15 / .40, cl 1/3 / .75 / 1);
`ground_tools.calibration.calibrate_key_points` measures cl points for a given model. A law's TOML file
(`save_law_config` / `load_law_config` / `OverFomoLaw.from_toml`) records the key points, the nominal speed,
q and how the points were obtained.
"""

from __future__ import annotations

import logging
import math
import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from mission.errors import UserError

LAW_FORMAT_VERSION = 1

log = logging.getLogger(__name__)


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
        if not (_is_number(self.w1_half_width) and math.isfinite(self.w1_half_width) and self.w1_half_width > 0):
            raise LawConfigError(f"w1 half-width must be a positive number, got {self.w1_half_width!r}")
        object.__setattr__(self, "w1_centre", float(self.w1_centre))
        object.__setattr__(self, "w1_half_width", float(self.w1_half_width))

    @classmethod
    def paper(cls) -> KeyPoints:
        """The paper's appendix: cl cannot fall below 1/3 with three classes, 0.75 is adequate detection,
        cr above 0.40 is peak vegetation and below 0.15 sparse."""
        return cls()

    @classmethod
    def preset(cls, name: str) -> KeyPoints:
        try:
            return PRESETS[name]()
        except KeyError:
            raise LawConfigError(f"unknown key-point preset {name!r}; choose one of {', '.join(PRESETS)}") from None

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


PRESETS = {"paper": KeyPoints.paper}


# --- the pure pieces ------------------------------------------------------------------------------------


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


def _check_metric(name: str, value: Any) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise ValueError(f"{name} is {number}: the frame's metrics are unusable (treat as an inference failure)")
    return number


def g_value(cr: float, cl: float, key_points: KeyPoints | None = None) -> float:
    """G = w1(cl) g1(cr) + w2(cl) g2(cl), in [-1, 1]. Values outside [0, 1] fall on the constant ends."""
    cr = _check_metric("cr", cr)
    cl = _check_metric("cl", cl)
    kp = key_points or _PAPER
    weight = w1(cl, kp)
    return weight * g1(cr, kp) + (1.0 - weight) * g2(cl, kp)


def check_speeds(nominal: float, q: float) -> tuple[float, float]:
    """The nominal speed must be positive and the adaptation range q in [0, nominal)."""
    if not (_is_number(nominal) and math.isfinite(nominal) and nominal > 0):
        raise LawConfigError(f"nominal speed must be a positive number of m/s, got {nominal!r}")
    if not (_is_number(q) and math.isfinite(q) and 0 <= q < nominal):
        raise LawConfigError(f"q must be in [0, nominal speed {nominal}) m/s, got {q!r}")
    return float(nominal), float(q)


def commanded_speed(prev: float, G: float, nominal: float, q: float) -> float:
    """Paper eq. 10: s_i = clip(s_{i-1} + G q, nominal - q, nominal + q)."""
    prev = _check_metric("previous speed", prev)
    G = _check_metric("G", G)
    return min(nominal + q, max(nominal - q, prev + G * q))


# --- the laws ---------------------------------------------------------------------------------------------


class SpeedLaw(Protocol):
    """What the companion needs from a law: G per frame, the next commanded speed, and a description."""

    nominal: float
    q: float

    @property
    def current(self) -> float: ...

    def G(self, cr: float, cl: float) -> float: ...

    def step(self, cr: float, cl: float) -> float: ...

    def reset(self) -> None: ...

    def as_dict(self) -> dict[str, Any]: ...


class OverFomoLaw:
    """The G-law with its state: the commanded speed starts at the nominal and moves by G q per frame."""

    kind = "overfomo"

    def __init__(
        self,
        nominal: float = 3.0,
        q: float = 1.0,
        key_points: KeyPoints | None = None,
        *,
        calibration: dict[str, Any] | None = None,
    ):
        self.nominal, self.q = check_speeds(nominal, q)
        self.key_points = key_points if key_points is not None else KeyPoints.paper()
        self.calibration = dict(calibration) if calibration else {"method": "paper"}
        self._current = self.nominal
        self.last_G: float | None = None

    @classmethod
    def from_toml(cls, path: str | Path, *, nominal: float | None = None, q: float | None = None) -> OverFomoLaw:
        """Load a law file; `nominal` / `q` given here override the file's."""
        config = load_law_config(path)
        if config.kind != cls.kind:
            raise LawConfigError(f"{path} describes a {config.kind!r} law, not an OverFOMO G-law")
        _warn_if_recalibration_needed(config, nominal, q, path)
        return cls(
            nominal=config.nominal if nominal is None else nominal,
            q=config.q if q is None else q,
            key_points=config.key_points,
            calibration=config.calibration,
        )

    @property
    def current(self) -> float:
        return self._current

    @property
    def bounds(self) -> tuple[float, float]:
        return self.nominal - self.q, self.nominal + self.q

    def G(self, cr: float, cl: float) -> float:
        return g_value(cr, cl, self.key_points)

    def step(self, cr: float, cl: float) -> float:
        """Take one frame's metrics and return the next commanded speed. A ValueError (NaN metrics) leaves
        the state untouched."""
        value = self.G(cr, cl)
        self._current = commanded_speed(self._current, value, self.nominal, self.q)
        self.last_G = value
        return self._current

    def reset(self) -> None:
        self._current = self.nominal
        self.last_G = None

    def config(self) -> LawConfig:
        return LawConfig(kind=self.kind, nominal=self.nominal, q=self.q, key_points=self.key_points,
                         calibration=self.calibration)

    def as_dict(self) -> dict[str, Any]:
        """For the flight log's metadata."""
        return self.config().as_dict()

    def __repr__(self) -> str:
        return f"OverFomoLaw(nominal={self.nominal}, q={self.q}, key_points={self.key_points})"


class ConstantLaw:
    """STC-PA: the same interface, always the nominal speed (G = 0)."""

    kind = "constant"

    def __init__(self, nominal: float = 3.0, q: float = 0.0):
        self.nominal, self.q = check_speeds(nominal, q)
        self.last_G: float | None = None

    @property
    def current(self) -> float:
        return self.nominal

    @property
    def bounds(self) -> tuple[float, float]:
        return self.nominal, self.nominal

    def G(self, cr: float, cl: float) -> float:
        _check_metric("cr", cr)
        _check_metric("cl", cl)
        return 0.0

    def step(self, cr: float, cl: float) -> float:
        self.last_G = self.G(cr, cl)
        return self.nominal

    def reset(self) -> None:
        self.last_G = None

    def config(self) -> LawConfig:
        return LawConfig(kind=self.kind, nominal=self.nominal, q=self.q, key_points=None, calibration={})

    def as_dict(self) -> dict[str, Any]:
        return self.config().as_dict()

    def __repr__(self) -> str:
        return f"ConstantLaw(nominal={self.nominal})"


# --- law files --------------------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class LawConfig:
    """What a law file holds. `calibration` records how the key points were obtained (method, model, fields,
    speeds, blur lengths, measured cl) and is kept verbatim."""

    kind: str = "overfomo"
    nominal: float = 3.0
    q: float = 1.0
    key_points: KeyPoints | None = field(default_factory=KeyPoints.paper)
    calibration: dict[str, Any] = field(default_factory=lambda: {"method": "paper"})

    def __post_init__(self) -> None:
        if self.kind not in LAW_KINDS:
            raise LawConfigError(f"unknown law kind {self.kind!r}; choose one of {', '.join(LAW_KINDS)}")
        check_speeds(self.nominal, self.q)
        if self.kind == "overfomo" and self.key_points is None:
            object.__setattr__(self, "key_points", KeyPoints.paper())

    def as_dict(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "format_version": LAW_FORMAT_VERSION,
            "law": {"kind": self.kind, "nominal_mps": self.nominal, "q_mps": self.q},
        }
        if self.key_points is not None:
            data["key_points"] = self.key_points.as_dict()
        if self.calibration:
            data["calibration"] = _toml_safe(self.calibration)
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any], *, source: str = "law file") -> LawConfig:
        law = data.get("law")
        if not isinstance(law, dict):
            raise LawConfigError(f"{source} has no [law] table (kind, nominal_mps, q_mps)")
        version = data.get("format_version", LAW_FORMAT_VERSION)
        if version != LAW_FORMAT_VERSION:
            raise LawConfigError(f"{source} has format_version {version!r}; this OverFOMO reads {LAW_FORMAT_VERSION}")
        kind = law.get("kind", "overfomo")
        try:
            nominal = law["nominal_mps"]
            q = law.get("q_mps", 0.0 if kind == "constant" else 1.0)
        except KeyError:
            raise LawConfigError(f"{source}: [law] needs nominal_mps") from None
        key_points_data = data.get("key_points")
        if key_points_data is not None and not isinstance(key_points_data, dict):
            raise LawConfigError(f"{source}: key_points must be a table")
        try:
            key_points = KeyPoints.from_dict(key_points_data) if key_points_data is not None else None
        except LawConfigError as exc:
            raise LawConfigError(f"{source}: {exc}") from None
        calibration = data.get("calibration", {})
        if not isinstance(calibration, dict):
            raise LawConfigError(f"{source}: calibration must be a table")
        return cls(kind=kind, nominal=nominal, q=q, key_points=key_points, calibration=calibration)

    def build(self) -> OverFomoLaw | ConstantLaw:
        if self.kind == "constant":
            return ConstantLaw(nominal=self.nominal, q=self.q)
        return OverFomoLaw(nominal=self.nominal, q=self.q, key_points=self.key_points, calibration=self.calibration)


LAW_KINDS = ("overfomo", "constant")


def _toml_safe(value: Any) -> Any:
    """TOML has no null: drop None entries; tuples become lists."""
    if isinstance(value, dict):
        return {str(k): _toml_safe(v) for k, v in value.items() if v is not None}
    if isinstance(value, list | tuple):
        return [_toml_safe(v) for v in value if v is not None]
    if isinstance(value, Path):
        return str(value)
    return value


def load_law_config(path: str | Path) -> LawConfig:
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except FileNotFoundError:
        raise LawConfigError(f"law file {path} does not exist") from None
    except IsADirectoryError:
        raise LawConfigError(f"law file {path} is a folder, not a TOML file") from None
    except tomllib.TOMLDecodeError as exc:
        raise LawConfigError(f"law file {path} is not valid TOML: {exc}") from None
    except OSError as exc:
        raise LawConfigError(f"cannot read law file {path}: {exc.strerror}") from None
    return LawConfig.from_dict(data, source=str(path))


_HEADER = (
    "# OverFOMO speed law (DESIGN.md, \"The G-law, exactly\"). Load with `overfomo fly --law-config FILE`.\n"
    "# g1 through (cr0, +1) (cr1, 0) (cr2, -1); g2 through (cl0, -1) (cl1, 0) (cl2, +1);\n"
    "# w1 = max(0, 1 - ((cl - w1_centre) / w1_half_width)^2); G = w1 g1 + (1 - w1) g2.\n"
)


def law_to_toml(config: LawConfig) -> str:
    import tomli_w

    return _HEADER + tomli_w.dumps(config.as_dict())


def save_law_config(path: str | Path, config: LawConfig) -> Path:
    """Write atomically: a temporary name beside the target, then a rename, so no half-written law file."""
    path = Path(path)
    text = law_to_toml(config)
    if not path.parent.is_dir():
        raise LawConfigError(f"cannot write {path}: folder {path.parent} does not exist")
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise LawConfigError(f"cannot write {path}: {exc.strerror}") from None
    return path


def _warn_if_recalibration_needed(config: LawConfig, nominal: float | None, q: float | None, path) -> None:
    """Measured cl points belong to the blur band of the nominal and q they were measured for."""
    if config.calibration.get("method") != "measured":
        return
    if (nominal is not None and nominal != config.nominal) or (q is not None and q != config.q):
        log.warning("%s was calibrated for %g +/- %g m/s, flown at %g +/- %g m/s: rerun `overfomo calibrate-law` "
                    "for this speed", path, config.nominal, config.q,
                    config.nominal if nominal is None else nominal, config.q if q is None else q)


def load_law(path: str | Path, *, nominal: float | None = None, q: float | None = None) -> OverFomoLaw | ConstantLaw:
    """Any law file (G-law or constant), with optional overrides of its speeds."""
    config = load_law_config(path)
    _warn_if_recalibration_needed(config, nominal, q, path)
    if nominal is not None or q is not None:
        config = LawConfig(kind=config.kind, nominal=config.nominal if nominal is None else nominal,
                           q=config.q if q is None else q, key_points=config.key_points,
                           calibration=config.calibration)
    return config.build()


_PAPER = KeyPoints.paper()
