"""What an evaluation runs: the methods, the field and flight specs, and the checked configuration."""

from __future__ import annotations

import logging
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

from companion.law.file import LAW_PRESETS
from mission.errors import UserError
from mission.fields import WEEDMAP_FIELDS
from sitl_bridge.autopilots import AUTOPILOTS

log = logging.getLogger(__name__)

PAPER_LAW = LAW_PRESETS["paper"]
# Bridge parameters for evaluation flights: return at the survey altitude, climb and descend briskly.
FAST_RETURN_PARAMS = (
    "RTL_RETURN_ALT=10",
    "MPC_TKO_SPEED=3",
    "MPC_Z_VEL_MAX_DN=3",
    "MPC_LAND_SPEED=1.5",
    "COM_DISARM_LAND=1",
)
# The same on ArduCopter (cm, cm/s): return at 10 m, descend and land briskly
ARDUPILOT_FAST_RETURN_PARAMS = (
    "RTL_ALT=1000",
    "WPNAV_SPEED_DN=300",
    "LAND_SPEED=150",
)


@dataclass(frozen=True, kw_only=True)
class Method:
    name: str
    law: str  # what `overfomo fly --law` takes
    law_config: str | None  # "paper", "calibrated", or None (the companion's default)
    description: str


METHODS = {
    "stc-pa": Method(
        name="stc-pa",
        law="constant",
        law_config=None,
        description="STC-PA: the same path at the constant nominal speed",
    ),
    "overfomo-paper": Method(
        name="overfomo-paper",
        law="overfomo",
        law_config="paper",
        description="OverFOMO with the paper's key points",
    ),
    "overfomo-calibrated": Method(
        name="overfomo-calibrated",
        law="overfomo",
        law_config="calibrated",
        description="OverFOMO with cl key points calibrated to the model "
        "(overfomo calibrate-law) at each nominal speed",
    ),
    "overfomo": Method(
        name="overfomo",
        law="overfomo",
        law_config=None,
        description="OverFOMO with the product's default law (key points calibrated for the "
        "model when NAME-law.toml lies beside NAME.onnx, else the paper's)",
    ),
    "oracle": Method(
        name="oracle",
        law="oracle",
        law_config=None,
        description="oracle (evaluation only): G = g1(cr) on the ground-truth cr under each frame, "
        "read from the field's labels, cl ignored: what a cr-driven law could gain "
        "with this model and this vehicle",
    ),
}


@dataclass(frozen=True, kw_only=True)
class FlightSpec:
    field: str
    method: str
    speed: float
    q: float
    ideal: bool = False  # STC-PA at the ideal speed without blur

    @property
    def key(self) -> str:
        return f"ideal-{self.speed:g}" if self.ideal else f"{self.method}-{self.speed:g}"

    @property
    def label(self) -> str:
        return f"{self.field} {self.key}"


@dataclass(frozen=True, kw_only=True)
class FieldSpec:
    name: str
    folder: Path | None = None  # an existing field folder
    seed: int | None = None  # or a synthetic field to generate
    size_m: tuple[float, float] | None = None
    weedmap: str | None = None  # or the twin of this WeedMap RedEdge field ("000" .. "004"), fixed seed


# The paper's protocol: its five WeedMap RedEdge fields, as twins made from the outlines shipped in
# mission/fields (each with its fixed seed, mission.synth.WEEDMAP_TWIN_SEEDS).
DEFAULT_FIELDS = tuple(f"weedmap:{name}" for name in WEEDMAP_FIELDS)


def parse_field_spec(text: str, *, default_size_m: tuple[float, float]) -> FieldSpec:
    """`synth:SEED`, `synth:SEED:WxH` (metres), `weedmap:NNN` (a WeedMap RedEdge twin) or a field folder."""
    if text.startswith("weedmap:"):
        name = text.split(":", 1)[1]
        if name not in WEEDMAP_FIELDS:
            raise UserError(f"field {text!r}: write weedmap:NNN with NNN one of {', '.join(WEEDMAP_FIELDS)}")
        return FieldSpec(name=f"weedmap-{name}", weedmap=name)
    if text.startswith("synth:"):
        parts = text.split(":")
        try:
            seed = int(parts[1])
            size = tuple(float(v) for v in parts[2].lower().split("x")) if len(parts) > 2 else default_size_m
        except (ValueError, IndexError):
            raise UserError(f"field {text!r}: write synth:SEED or synth:SEED:WIDTHxHEIGHT (metres)") from None
        if len(size) != 2 or seed < 0:
            raise UserError(f"field {text!r}: write synth:SEED or synth:SEED:WIDTHxHEIGHT (metres)")
        if seed >= 1000:
            log.warning("field %s: seeds >= 1000 are the training fields; the model has seen this one", text)
        return FieldSpec(name=f"synthetic-{seed}", seed=seed, size_m=size)  # type: ignore[arg-type]
    folder = Path(text)
    if not (folder / "field.geojson").is_file():
        raise UserError(f"field {text!r} is neither synth:SEED nor a field folder with field.geojson")
    return FieldSpec(name=folder.resolve().name, folder=folder)


@dataclass(frozen=True, kw_only=True)
class RaySettings:
    """`overfomo evaluate --ray [ADDRESS]`: each flight a Ray task (overfomo/evaluation/ray_runner.py)."""

    address: str | None = None  # HOST:PORT of a running cluster (`ray start --head`); None: a local instance
    cpus_per_flight: float = 1.0  # the CPUs Ray reserves for one flight (its simulator and companion)
    # A local instance only: its CPUs (None: the machine's) and its object store, small because the
    # tasks pass paths and results, never rasters.
    num_cpus: int | None = None
    object_store_mb: int = 100


@dataclass(kw_only=True)
class EvalConfig:
    out: Path
    fields: list[str] = field(default_factory=lambda: list(DEFAULT_FIELDS))
    speeds: list[float] = field(default_factory=lambda: [3.0, 4.0, 5.0, 6.0])
    q: float = 1.0
    methods: list[str] = field(default_factory=lambda: ["stc-pa", "overfomo-paper", "overfomo-calibrated"])
    ideal: bool = True
    ideal_speed: float = 2.0
    jobs: int = 2
    model: Path | None = None
    law_calibrated: Path | None = None  # one law file for every speed instead of calibrating
    calibration_fields: list[str] = field(default_factory=lambda: ["synth:97:20x20", "synth:98:20x20"])
    synth_size_m: tuple[float, float] = (30.0, 40.0)
    flight_timeout_s: float = 1800.0
    flight_figures: bool = False
    # The return leg is no part of the scores (flight time and frames are the survey's): shorten it.
    sitl_params: list[str] = field(default_factory=lambda: list(FAST_RETURN_PARAMS))
    ssim_speed: float = 3.0  # the paper's SSIM comparison speed
    # Standard deviation of the simulated vehicle's GNSS error (`overfomo sitl --gps-noise`); 0: exact
    # geotags, as the paper's AirSim.
    gps_noise_m: float = 0.0
    # Ground control points laid over each simulated flight and marked from its true poses (`overfomo gcp`);
    # 0: none. With GNSS noise they tie each mosaic to the ground, as a crew's surveyed markers do.
    gcp_markers: int = 0
    title: str = "OverFOMO evaluation"
    ray: RaySettings | None = None  # None: flights in threads here (`jobs` at a time)
    # The vehicle every flight flies: the built-in one in lockstep, "px4-sih", PX4 SITL from `px4_sitl`
    # (default $OVERFOMO_PX4_SITL) at PX4_SIM_SPEED_FACTOR `speedup`, or "ardupilot-sitl", ArduCopter SITL from
    # `ardupilot_sitl` (default $OVERFOMO_ARDUPILOT_SITL) at its --speedup; flights side by side on instances.
    autopilot: str = "builtin"
    px4_sitl: Path | None = None
    ardupilot_sitl: Path | None = None
    speedup: float = 1.0
    # Score each flight with its frames at the true poses the simulator rendered them at (the paper's exact
    # AirSim geotags), not the vehicle's estimate: PX4's EKF is decimetres and degrees off, and a 2 px
    # placement error costs a quarter of the IoU crop, which would hide what the flight control did.
    true_poses: bool = False

    def check(self) -> None:
        if not self.fields:
            raise UserError("give at least one field (--fields weedmap:000 synth:2 ... or field folders)")
        unknown = [m for m in self.methods if m not in METHODS]
        if unknown:
            raise UserError(f"unknown method(s) {', '.join(unknown)}; choose from {', '.join(METHODS)}")
        if not self.methods:
            raise UserError("give at least one method")
        if "oracle" in self.methods:  # it reads the ground truth: every field folder given must have labels
            for text in self.fields:
                folder = Path(text)
                if (
                    not text.startswith(("synth:", "weedmap:"))
                    and (folder / "field.geojson").is_file()
                    and not any((folder / n).is_file() for n in ("labels.tif", "labels.png"))
                ):
                    raise UserError(
                        f"field {text} has no labels.tif or labels.png: the oracle method reads the "
                        "ground truth from the field's labels"
                    )
        for speed in [*self.speeds, self.ideal_speed]:
            if not (math.isfinite(speed) and 0 < speed <= 20):
                raise UserError(f"speed {speed} m/s is out of range (0, 20]")
        if not (math.isfinite(self.q) and 0 <= self.q < min(self.speeds)):
            raise UserError(f"--q {self.q} must be in [0, the lowest nominal speed)")
        if self.jobs < 1:
            raise UserError(f"--jobs must be at least 1, got {self.jobs}")
        if self.model is not None and not self.model.is_file():
            raise UserError(f"model {self.model} does not exist")
        if self.law_calibrated is not None and not self.law_calibrated.is_file():
            raise UserError(f"law file {self.law_calibrated} does not exist")
        if not (
            isinstance(self.gps_noise_m, int | float)
            and math.isfinite(self.gps_noise_m)
            and self.gps_noise_m >= 0
        ):
            raise UserError(f"--gps-noise must be a non-negative number of metres, got {self.gps_noise_m!r}")
        if not (isinstance(self.gcp_markers, int) and 0 <= self.gcp_markers <= 9):
            raise UserError(f"--gcps must be 0 to 9 markers, got {self.gcp_markers!r}")
        if self.true_poses and (self.gcp_markers or self.gps_noise_m):
            raise UserError(
                "--true-poses places the frames at the truth: --gcps and --gps-noise have no use then"
            )
        if self.out.exists() and not self.out.is_dir():
            raise UserError(f"--out {self.out} exists and is not a folder")
        self.check_autopilot()

    def check_autopilot(self) -> None:
        if self.autopilot not in AUTOPILOTS:
            raise UserError(f"--autopilot {self.autopilot!r}: choose from {', '.join(AUTOPILOTS)}")
        if self.autopilot == "builtin":
            if self.px4_sitl is not None or self.ardupilot_sitl is not None or self.speedup != 1.0:
                raise UserError(
                    "--px4-sitl, --ardupilot-sitl and --speedup are for a real autopilot (the built-in "
                    "vehicle flies in lockstep, as fast as the companion)"
                )
            return
        from sitl_bridge.autopilots import ardupilot, px4

        name = "PX4 SIH" if self.autopilot == "px4-sih" else "ArduCopter SITL"
        if self.autopilot == "px4-sih":
            if self.ardupilot_sitl is not None:
                raise UserError("--ardupilot-sitl is for --autopilot ardupilot-sitl")
            self.px4_sitl = px4.check_sitl_dir(self.px4_sitl or os.environ.get("OVERFOMO_PX4_SITL"))
        else:
            if self.px4_sitl is not None:
                raise UserError("--px4-sitl is for --autopilot px4-sih")
            self.ardupilot_sitl = ardupilot.check_sitl_dir(
                self.ardupilot_sitl or os.environ.get("OVERFOMO_ARDUPILOT_SITL")
            )
            if list(self.sitl_params) == list(FAST_RETURN_PARAMS):  # PX4's names: ArduCopter's own instead
                self.sitl_params = list(ARDUPILOT_FAST_RETURN_PARAMS)
        if not (math.isfinite(self.speedup) and 0 < self.speedup <= 10):
            raise UserError(f"--speedup must be in (0, 10], got {self.speedup:g}")
        if self.gps_noise_m > 0:
            raise UserError(f"--gps-noise is for the built-in vehicle: {name} simulates its own GNSS")
        if self.ray is not None:
            raise UserError("--ray flies the built-in vehicle only: SITL instances are numbered per machine")
        if self.jobs > px4.MAX_INSTANCE + 1:
            raise UserError(
                f"--jobs {self.jobs}: at most {px4.MAX_INSTANCE + 1} {name} instances run side by side"
            )
        if not (self.true_poses or self.gcp_markers):
            log.warning(
                "%s's geotags are its EKF's (decimetres and degrees off): mosaics stitched from them score far "
                "below the flight; give --true-poses to score the flight control, or --gcps 5 for a crew's mosaic",
                name,
            )

    @property
    def sitl_dir(self) -> Path | None:
        """The real autopilot's SITL folder (after `check`)."""
        return self.px4_sitl if self.autopilot == "px4-sih" else self.ardupilot_sitl


def default_jobs() -> int:
    """Flights in parallel: 2, but 1 where two companions would share two cores (their inference would
    overrun the frame budget, and the law would fall back to the nominal speed)."""
    return 2 if (os.cpu_count() or 1) > 2 else 1


def flight_specs(config: EvalConfig, field_names: list[str]) -> list[FlightSpec]:
    specs = []
    for name in field_names:
        if config.ideal:
            specs.append(
                FlightSpec(field=name, method="stc-pa", speed=config.ideal_speed, q=config.q, ideal=True)
            )
        for speed in config.speeds:
            for method in config.methods:
                specs.append(FlightSpec(field=name, method=method, speed=speed, q=config.q))
    return specs


def demo_config(
    out: Path,
    *,
    seed: int = 1,
    size_m=(30.0, 40.0),
    speed: float = 3.0,
    jobs: int = 2,
    model: Path | None = None,
) -> EvalConfig:
    """The one-command demo: one synthetic field, STC-PA and OverFOMO (the default law) at one speed."""
    w, h = size_m
    return EvalConfig(
        out=out,
        fields=[f"synth:{seed}:{w:g}x{h:g}"],
        speeds=[speed],
        q=1.0,
        methods=["stc-pa", "overfomo"],
        ideal=False,
        jobs=jobs,
        model=model,
        flight_figures=True,
        ssim_speed=speed,
        title="OverFOMO demo",
    )
