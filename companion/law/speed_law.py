"""The speed laws behind one interface (`SpeedLaw`): OverFOMO's G-law with its state (`OverFomoLaw`), the
cr-conditioned G-law (`CrConditionedLaw`), the constant speed of STC-PA (`ConstantLaw`) and the
evaluation-only oracle (`OracleLaw`). The law itself, G per frame and the speed update, is companion.law.g_law;
what a law file holds is companion.law.config; reading it and choosing which law flies, companion.law.file.
Nothing here does I/O.
"""

from __future__ import annotations

from collections import deque
from typing import Any, Protocol

from companion.law.config import CR_CONDITIONED_KIND, LawConfig
from companion.law.g_law import (
    ClExpectation,
    HeadroomSchedule,
    KeyPoints,
    LawConfigError,
    band_top,
    check_headroom,
    check_metric,
    check_smoothing_frames,
    check_speeds,
    commanded_speed,
    g1,
    g_value,
    g_value_cr_conditioned,
    headroom_at,
    smoothed_g,
)


class SpeedLaw(Protocol):
    """What the companion needs from a law (OverFomoLaw, ConstantLaw): G per frame, the next commanded
    speed, a fresh start, and a description for the flight log."""

    kind: str
    nominal: float
    q: float
    headroom: float | None  # the most above the nominal (None: q)

    @property
    def current(self) -> float: ...

    def G(self, cr: float, cl: float) -> float: ...

    def step(self, cr: float, cl: float) -> float: ...

    def reset(self) -> None: ...

    def as_dict(self) -> dict[str, Any]: ...


class OverFomoLaw:
    """The G-law with its state: the commanded speed starts at the nominal and moves by G q per frame
    (`smoothing_frames` > 1: by the mean G of the last k frames, module doc)."""

    kind = "overfomo"

    def __init__(
        self,
        nominal: float = 3.0,
        q: float = 1.0,
        key_points: KeyPoints | None = None,
        *,
        calibration: dict[str, Any] | None = None,
        smoothing_frames: int = 1,
        headroom: float | HeadroomSchedule | None = None,
    ):
        self.nominal, self.q = check_speeds(nominal, q)
        self.key_points = key_points if key_points is not None else KeyPoints.paper()
        self.calibration = dict(calibration) if calibration else {"method": "paper"}
        self.smoothing_frames = check_smoothing_frames(smoothing_frames)
        self.headroom = headroom_at(check_headroom(headroom), self.nominal)  # a schedule: at this nominal
        self._recent: deque[float] = deque(maxlen=max(1, self.smoothing_frames - 1))
        self._current = self.nominal
        self.last_G: float | None = None

    @property
    def current(self) -> float:
        return self._current

    @property
    def bounds(self) -> tuple[float, float]:
        return self.nominal - self.q, band_top(self.nominal, self.q, self.headroom)

    def frame_G(self, cr: float, cl: float) -> float:
        """This frame's own G, before any smoothing."""
        return g_value(cr, cl, self.key_points)

    def G(self, cr: float, cl: float) -> float:
        """The G the next `step(cr, cl)` applies; the state is left as it is."""
        value = self.frame_G(cr, cl)
        if self.smoothing_frames == 1:
            return value
        return smoothed_g(tuple(self._recent), value, self.smoothing_frames)

    def step(self, cr: float, cl: float) -> float:
        """Take one frame's metrics and return the next commanded speed. A ValueError (NaN metrics) leaves
        the state untouched."""
        raw = self.frame_G(cr, cl)
        value = (
            raw if self.smoothing_frames == 1 else smoothed_g(tuple(self._recent), raw, self.smoothing_frames)
        )
        self._current = commanded_speed(self._current, value, self.nominal, self.q, self.headroom)
        if self.smoothing_frames > 1:
            self._recent.append(raw)
        self.last_G = value
        return self._current

    def reset(self) -> None:
        self._current = self.nominal
        self._recent.clear()
        self.last_G = None

    def config(self) -> LawConfig:
        return LawConfig(
            kind=self.kind,
            nominal=self.nominal,
            q=self.q,
            key_points=self.key_points,
            calibration=self.calibration,
            smoothing_frames=self.smoothing_frames,
            headroom=self.headroom,
        )

    def as_dict(self) -> dict[str, Any]:
        """For the flight log's metadata."""
        return self.config().as_dict()

    def __repr__(self) -> str:
        return f"OverFomoLaw(nominal={self.nominal}, q={self.q}, key_points={self.key_points})"


class CrConditionedLaw(OverFomoLaw):
    """The G-law reading cl against the cl expected for the frame's cover (module doc, kind
    "overfomo-cr-conditioned"); the key points' cl band is the band of deviations, centred on cl_mid."""

    kind = "overfomo-cr-conditioned"

    def __init__(
        self,
        nominal: float,
        q: float,
        key_points: KeyPoints,
        cl_expectation: ClExpectation,
        *,
        calibration: dict[str, Any] | None = None,
        smoothing_frames: int = 1,
        headroom: float | HeadroomSchedule | None = None,
    ):
        if not isinstance(cl_expectation, ClExpectation):
            raise LawConfigError("the cr-conditioned law needs a cl expectation (its [cl_expectation] knots)")
        super().__init__(
            nominal,
            q,
            key_points,
            calibration=calibration,
            smoothing_frames=smoothing_frames,
            headroom=headroom,
        )
        self.cl_expectation = cl_expectation

    def frame_G(self, cr: float, cl: float) -> float:
        return g_value_cr_conditioned(cr, cl, self.key_points, self.cl_expectation)

    def config(self) -> LawConfig:
        return LawConfig(
            kind=self.kind,
            nominal=self.nominal,
            q=self.q,
            key_points=self.key_points,
            calibration=self.calibration,
            smoothing_frames=self.smoothing_frames,
            cl_expectation=self.cl_expectation,
            headroom=self.headroom,
        )

    def __repr__(self) -> str:
        return (
            f"CrConditionedLaw(nominal={self.nominal}, q={self.q}, key_points={self.key_points}, "
            f"cl_expectation={self.cl_expectation})"
        )


class ConstantLaw:
    """STC-PA: the same interface, always the nominal speed (G = 0)."""

    kind = "constant"
    headroom = None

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
        check_metric("cr", cr)
        check_metric("cl", cl)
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


class OracleLaw(OverFomoLaw):
    """Evaluation only: the G-law's vegetation term alone, G = g1(cr), fed the ground-truth cr under each
    frame (the companion's pipeline substitutes it from the simulated field's labels, mission.ground_truth;
    `overfomo fly` offers it only with --oracle-field). cl is ignored. With the speed update of eq. 10
    unchanged, it shows what a cr-driven law could gain with perfect cr, this model and this vehicle."""

    kind = "oracle"

    def __init__(
        self,
        nominal: float = 3.0,
        q: float = 1.0,
        key_points: KeyPoints | None = None,
        *,
        headroom: float | HeadroomSchedule | None = None,
    ):
        super().__init__(
            nominal,
            q,
            key_points,
            calibration={"method": "oracle: ground-truth cr, cl ignored"},
            headroom=headroom,
        )

    def frame_G(self, cr: float, cl: float) -> float:
        return g1(check_metric("cr", cr), self.key_points)

    def __repr__(self) -> str:
        return f"OracleLaw(nominal={self.nominal}, q={self.q}, cr points={self.key_points.cr_points})"


def law_from_config(
    config: LawConfig, *, nominal: float | None = None, q: float | None = None
) -> OverFomoLaw:
    """The G-law a config describes (either G-law kind), at these speeds or the config's."""
    nominal = config.nominal if nominal is None else nominal
    q = config.q if q is None else q
    if config.kind == CR_CONDITIONED_KIND:
        return CrConditionedLaw(
            nominal,
            q,
            config.key_points,
            config.cl_expectation,
            calibration=config.calibration,
            smoothing_frames=config.smoothing_frames,
            headroom=config.headroom,
        )
    if config.kind == "overfomo":
        return OverFomoLaw(
            nominal,
            q,
            config.key_points,
            calibration=config.calibration,
            smoothing_frames=config.smoothing_frames,
            headroom=config.headroom,
        )
    raise LawConfigError(f"a {config.kind} law is not a G-law")
