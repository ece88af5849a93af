"""The law file's I/O, and the one place that decides which law flies.

A law file is TOML (companion/laws/paper.toml is one): `[law]` kind, nominal_mps, q_mps and optionally
smoothing_frames and headroom_mps; `[key_points]`; for kind "overfomo-cr-conditioned" also
`[cl_expectation]` (cr and cl knots); `[calibration]`, how the points were obtained (companion.law.config.LawConfig). `load_law` applies
the command line's precedence and warns when measured key points fly at another speed than they were
measured for.
"""

from __future__ import annotations

import logging
import tomllib
from dataclasses import dataclass
from pathlib import Path

from companion.law.config import CR_CONDITIONED_KIND, G_LAW_KINDS, LawConfig
from companion.law.g_law import LawConfigError
from companion.law.speed_law import ConstantLaw, OracleLaw, OverFomoLaw, law_from_config
from mission.files import write_text_atomic

log = logging.getLogger(__name__)

DEFAULT_NOMINAL_MPS = 3.0
DEFAULT_Q_MPS = 1.0
# Law files shipped with the companion, by name: `--law-config paper` flies the paper's key points whatever
# law the model ships with.
LAW_PRESETS = {"paper": Path(__file__).resolve().parents[1] / "laws" / "paper.toml"}


def law_path(path: str | Path) -> Path:
    """A law file's path, or a preset's name (LAW_PRESETS) where no file of that name exists."""
    path = Path(path)
    if not path.exists() and str(path) in LAW_PRESETS:
        return LAW_PRESETS[str(path)]
    return path


def load_law_config(path: str | Path) -> LawConfig:
    path = law_path(path)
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
    '# OverFOMO speed law (DESIGN.md, "The G-law, exactly"). Load with `overfomo fly --law-config FILE`.\n'
    "# g1 through (cr0, +1) (cr1, 0) (cr2, -1); g2 through (cl0, -1) (cl1, 0) (cl2, +1);\n"
    "# w1 = max(0, 1 - ((cl - w1_centre) / w1_half_width)^2); G = w1 g1 + (1 - w1) g2.\n"
)
_CR_CONDITIONED_HEADER = (
    "# overfomo-cr-conditioned: cl is read as cl_eff = cl - cl_expected(cr) + cl1, cl_expected piecewise linear\n"
    "# through the [cl_expectation] knots; G = w1(cl_eff) g1(cr) + (1 - w1(cl_eff)) g2(cl_eff).\n"
)
_SMOOTHING_HEADER = "# smoothing_frames = k: the speed moves by q times the mean G of the last k frames.\n"
_HEADROOM_HEADER = (
    "# headroom_mps = h: the speed stays at or below nominal + h (0: the law only slows down);\n"
    "# as {nominal_mps = [...], headroom_mps = [...]}, h is piecewise linear in the nominal speed flown.\n"
)


def law_to_toml(config: LawConfig) -> str:
    import tomli_w

    header = _HEADER + (_CR_CONDITIONED_HEADER if config.kind == CR_CONDITIONED_KIND else "")
    header += _SMOOTHING_HEADER if config.smoothing_frames != 1 else ""
    header += _HEADROOM_HEADER if config.headroom is not None else ""
    return header + tomli_w.dumps(config.as_dict())


def save_law_config(path: str | Path, config: LawConfig) -> Path:
    """Write atomically: a temporary name beside the target, then a rename, so no half-written law file."""
    path = Path(path)
    text = law_to_toml(config)
    if not path.parent.is_dir():
        raise LawConfigError(f"cannot write {path}: folder {path.parent} does not exist")
    try:
        write_text_atomic(path, text)
    except OSError as exc:
        raise LawConfigError(f"cannot write {path}: {exc.strerror}") from None
    return path


def _warn_if_recalibration_needed(config: LawConfig, nominal: float | None, q: float | None, path) -> None:
    """Measured cl points belong to the blur band of the nominal and q they were measured for."""
    if config.calibration.get("method") != "measured":
        return
    if (nominal is not None and nominal != config.nominal) or (q is not None and q != config.q):
        log.warning(
            "%s was calibrated for %g +/- %g m/s, flown at %g +/- %g m/s: rerun `overfomo calibrate-law` "
            "for this speed",
            path,
            config.nominal,
            config.q,
            config.nominal if nominal is None else nominal,
            config.q if q is None else q,
        )


@dataclass(frozen=True)
class LoadedLaw:
    law: OverFomoLaw | ConstantLaw  # OracleLaw and CrConditionedLaw are OverFomoLaws
    source: str  # which file or preset, in words: for the terminal and the flight log


def load_law(
    path: str | Path | None = None,
    *,
    kind: str | None = None,
    nominal: float | None = None,
    q: float | None = None,
    calibrated: str | Path | None = None,
) -> LoadedLaw:
    """The law that flies. Which file: `path` (--law-config) if given; else, for the G-law, `calibrated`
    (NAME-law.toml beside the model) when that file exists; else none, and the paper's key points. Which
    speeds: `nominal` / `q` given here, else the file's, else 3 and 1 m/s. `kind`: "overfomo" (the G-law:
    the file's G-law kind, plain or "overfomo-cr-conditioned") or "constant" (--law), or "oracle"
    (evaluation only: the cr key points of `path` or the paper's, never the model's calibrated file); None
    flies the file's kind."""
    if kind not in (None, "overfomo", "constant", "oracle"):
        raise ValueError(f"unknown law kind {kind!r}; choose overfomo, constant or oracle")
    law_file = law_path(path) if path is not None else None
    source = str(law_file) if law_file is not None else None
    if (
        law_file is None
        and kind not in ("constant", "oracle")
        and calibrated is not None
        and Path(calibrated).is_file()
    ):
        law_file, source = Path(calibrated), f"the model's law ({calibrated})"
    config = load_law_config(law_file) if law_file is not None else None
    kind = kind or (config.kind if config is not None else "overfomo")
    nominal = nominal if nominal is not None else (config.nominal if config else DEFAULT_NOMINAL_MPS)
    if kind == "constant":
        return LoadedLaw(ConstantLaw(nominal=nominal), f"constant {nominal} m/s (STC-PA)")
    q = q if q is not None else (config.q if config else DEFAULT_Q_MPS)
    if kind == "oracle":
        key_points = config.key_points if config is not None else None
        headroom = config.headroom if config is not None else None
        return LoadedLaw(
            OracleLaw(nominal=nominal, q=q, key_points=key_points, headroom=headroom),
            f"oracle: ground-truth cr, {source or 'paper'} cr key points (evaluation only)",
        )
    if config is None:
        return LoadedLaw(OverFomoLaw(nominal=nominal, q=q), "paper preset key points")
    if config.kind not in G_LAW_KINDS:
        raise LawConfigError(
            f"{law_file} describes a {config.kind} law; use --law {config.kind} or another file"
        )
    _warn_if_recalibration_needed(config, nominal, q, law_file)
    return LoadedLaw(law_from_config(config, nominal=nominal, q=q), source)
