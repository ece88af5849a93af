"""What a law file holds (`LawConfig`): the law's kind, the nominal speed and q, the key points, the cl
expectation of the cr-conditioned kind, the smoothing, and how the points were obtained. Reading and writing
the TOML file, and choosing which law flies, is companion.law.file; the laws are companion.law.speed_law.
Nothing here does I/O.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from companion.law.g_law import (
    ClExpectation,
    HeadroomSchedule,
    KeyPoints,
    LawConfigError,
    check_headroom,
    check_smoothing_frames,
    check_speeds,
)

LAW_FORMAT_VERSION = 1
CR_CONDITIONED_KIND = "overfomo-cr-conditioned"
G_LAW_KINDS = ("overfomo", CR_CONDITIONED_KIND)  # what `--law overfomo` flies, as the law file says
LAW_KINDS = (*G_LAW_KINDS, "constant", "oracle")  # oracle: evaluation flights only


@dataclass(frozen=True, kw_only=True)
class LawConfig:
    """What a law file holds. `calibration` records how the key points were obtained (method, model, fields,
    speeds, blur lengths, measured cl) and is kept verbatim. `cl_expectation` belongs to the cr-conditioned
    kind only (and it needs one); `smoothing_frames` to the G-law kinds (1 = off); `headroom` (headroom_mps)
    caps the speed at nominal + headroom, None: q, the paper's symmetric band; a HeadroomSchedule
    schedules it on the nominal the law flies at (companion.law.g_law)."""

    kind: str = "overfomo"
    nominal: float = 3.0
    q: float = 1.0
    key_points: KeyPoints | None = field(default_factory=KeyPoints.paper)
    calibration: dict[str, Any] = field(default_factory=lambda: {"method": "paper"})
    smoothing_frames: int = 1
    cl_expectation: ClExpectation | None = None
    headroom: float | HeadroomSchedule | None = None

    def __post_init__(self) -> None:
        if self.kind not in LAW_KINDS:
            raise LawConfigError(f"unknown law kind {self.kind!r}; choose one of {', '.join(LAW_KINDS)}")
        check_speeds(self.nominal, self.q)
        check_smoothing_frames(self.smoothing_frames)
        object.__setattr__(self, "headroom", check_headroom(self.headroom))
        if self.headroom is not None and self.kind == "constant":
            raise LawConfigError("headroom_mps is for the G-law kinds and the oracle, not constant")
        if self.smoothing_frames != 1 and self.kind not in G_LAW_KINDS:
            raise LawConfigError(
                f"smoothing_frames is for the G-law kinds ({', '.join(G_LAW_KINDS)}), not {self.kind}"
            )
        if self.kind == CR_CONDITIONED_KIND and self.cl_expectation is None:
            raise LawConfigError(
                f"a {CR_CONDITIONED_KIND} law needs a [cl_expectation] table (cr and cl knots)"
            )
        if self.kind != CR_CONDITIONED_KIND and self.cl_expectation is not None:
            raise LawConfigError(f"[cl_expectation] is only for kind {CR_CONDITIONED_KIND}, not {self.kind}")
        if self.kind != "constant" and self.key_points is None:
            object.__setattr__(self, "key_points", KeyPoints.paper())

    def as_dict(self) -> dict[str, Any]:
        law: dict[str, Any] = {"kind": self.kind, "nominal_mps": self.nominal, "q_mps": self.q}
        if self.smoothing_frames != 1:
            law["smoothing_frames"] = self.smoothing_frames
        if isinstance(self.headroom, HeadroomSchedule):
            law["headroom_mps"] = self.headroom.as_dict()
        elif self.headroom is not None:
            law["headroom_mps"] = self.headroom
        data: dict[str, Any] = {"format_version": LAW_FORMAT_VERSION, "law": law}
        if self.key_points is not None:
            data["key_points"] = self.key_points.as_dict()
        if self.cl_expectation is not None:
            data["cl_expectation"] = self.cl_expectation.as_dict()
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
            raise LawConfigError(
                f"{source} has format_version {version!r}; this OverFOMO reads {LAW_FORMAT_VERSION}"
            )
        unknown = set(law) - {"kind", "nominal_mps", "q_mps", "smoothing_frames", "headroom_mps"}
        if unknown:  # a misspelt option would otherwise fly silently without its effect
            raise LawConfigError(f"{source}: unknown [law] entries: {', '.join(sorted(unknown))}")
        kind = law.get("kind", "overfomo")
        try:
            nominal = law["nominal_mps"]
            q = law.get("q_mps", 0.0 if kind == "constant" else 1.0)
        except KeyError:
            raise LawConfigError(f"{source}: [law] needs nominal_mps") from None
        tables = {}
        for name in ("key_points", "cl_expectation"):
            table = data.get(name)
            if table is not None and not isinstance(table, dict):
                raise LawConfigError(f"{source}: {name} must be a table")
            tables[name] = table
        calibration = data.get("calibration", {})
        if not isinstance(calibration, dict):
            raise LawConfigError(f"{source}: calibration must be a table")
        try:
            key_points = (
                KeyPoints.from_dict(tables["key_points"]) if tables["key_points"] is not None else None
            )
            expectation = (
                ClExpectation.from_dict(tables["cl_expectation"])
                if tables["cl_expectation"] is not None
                else None
            )
            return cls(
                kind=kind,
                nominal=nominal,
                q=q,
                key_points=key_points,
                calibration=calibration,
                smoothing_frames=law.get("smoothing_frames", 1),
                cl_expectation=expectation,
                headroom=law.get("headroom_mps"),
            )
        except LawConfigError as exc:
            raise LawConfigError(f"{source}: {exc}") from None


def _toml_safe(value: Any) -> Any:
    """TOML has no null: drop None entries; tuples become lists."""
    if isinstance(value, dict):
        return {str(k): _toml_safe(v) for k, v in value.items() if v is not None}
    if isinstance(value, list | tuple):
        return [_toml_safe(v) for v in value if v is not None]
    if isinstance(value, Path):
        return str(value)
    return value
