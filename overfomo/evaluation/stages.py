"""One flight's stages: field -> plan -> law -> fly -> score, each skipped when its output exists, and the
`FlightResult` the scoring stage hands on to the runner and the report."""

from __future__ import annotations

import json
import logging
import shutil
import threading
import zlib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ground_tools.scoring.score import ScoreRun, run_score
from ground_tools.scoring.tiled_segmentation import SegmenterLike
from mission.progress import ProgressCallback, no_progress
from overfomo.evaluation.battery import field_battery_minutes, slowest_speed
from overfomo.evaluation.paths import EvalPaths
from overfomo.evaluation.processes import (
    InstancePool,
    PortAllocator,
    RealVehicle,
    SitlFlight,
    StageError,
    overfomo_command,
    run_child,
)
from overfomo.evaluation.specs import (
    METHODS,
    PAPER_LAW,
    EvalConfig,
    FieldSpec,
    FlightSpec,
    Method,
    parse_field_spec,
)
from sitl_bridge.autopilots import ardupilot, px4

log = logging.getLogger(__name__)

# The columns of results.csv, in order: the flight's spec, its scores, and whether it was scored.
ROW_COLUMNS = [
    "field",
    "method",
    "speed",
    "q",
    "ideal",
    "iou_crop",
    "iou_weed",
    "flight_time_s",
    "coverage",
    "ssim_mean",
    "frames",
    "mean_speed_mps",
    "mean_speed_cmd_mps",
    "speed_excess_mps",
    "status",
    "error",
]


@dataclass(frozen=True, kw_only=True)
class FlightResult:
    """One flight's scores (from its score.json), or why it failed."""

    spec: FlightSpec
    iou_crop: float | None = None
    iou_weed: float | None = None
    flight_time_s: float | None = None
    coverage: float | None = None
    ssim_mean: float | None = None
    frames: int | None = None
    mean_speed_mps: float | None = None
    mean_speed_cmd_mps: float | None = None
    speed_excess_mps: float | None = None
    problems: tuple[str, ...] = ()
    error: str | None = None  # None: scored

    @classmethod
    def from_score(cls, spec: FlightSpec, summary: dict) -> FlightResult:
        iou = summary.get("iou") or {}
        flight = summary.get("flight") or {}
        return cls(
            spec=spec,
            iou_crop=iou.get("crop"),
            iou_weed=iou.get("weed"),
            flight_time_s=flight.get("flight_time_s"),
            coverage=summary.get("coverage"),
            ssim_mean=summary.get("ssim_mean"),
            frames=flight.get("frames"),
            mean_speed_mps=flight.get("mean_speed_mps"),
            mean_speed_cmd_mps=flight.get("mean_speed_cmd_mps"),
            speed_excess_mps=flight.get("speed_excess_mps"),
            problems=tuple(summary.get("problems", [])),
        )

    @classmethod
    def read(cls, spec: FlightSpec, paths: EvalPaths) -> FlightResult:
        return cls.from_score(spec, json.loads(paths.result(spec).read_text()))

    @property
    def ok(self) -> bool:
        return self.error is None

    def row(self) -> dict:
        """The flight's row in results.csv / results.json (ROW_COLUMNS)."""
        spec = self.spec
        return {
            "field": spec.field,
            "method": spec.method,
            "speed": spec.speed,
            "q": spec.q,
            "ideal": spec.ideal,
            "iou_crop": self.iou_crop,
            "iou_weed": self.iou_weed,
            "flight_time_s": self.flight_time_s,
            "coverage": self.coverage,
            "ssim_mean": self.ssim_mean,
            "frames": self.frames,
            "mean_speed_mps": self.mean_speed_mps,
            "mean_speed_cmd_mps": self.mean_speed_cmd_mps,
            "speed_excess_mps": self.speed_excess_mps,
            "status": "ok" if self.ok else "failed",
            "error": self.error or "",
        }


# A stage that produces a flight log for a spec: the real one flies in the bridge; tests may simulate.
FlyStage = Callable[[FlightSpec, "EvalContext"], Path]


@dataclass(kw_only=True)
class EvalContext:
    """What the stages share: configuration, paths, fields, and the run's tools."""

    config: EvalConfig
    paths: EvalPaths
    fields: dict[str, Path]
    fly: FlyStage
    segmenter: SegmenterLike | None = None
    ports: PortAllocator = field(default_factory=PortAllocator)
    # one pool for both autopilots: an instance is free when neither's ports are taken
    sitl_instances: InstancePool = field(
        default_factory=lambda: InstancePool(
            px4.MAX_INSTANCE + 1, lambda i: px4.instance_free(i) and ardupilot.instance_free(i)
        )
    )
    stop: threading.Event = field(default_factory=threading.Event)
    frames_seen: dict[str, int] = field(default_factory=dict)  # flight label -> frames logged so far
    _locks: dict[str, threading.Lock] = field(default_factory=dict)
    _locks_guard: threading.Lock = field(default_factory=threading.Lock)

    def lock(self, name: str) -> threading.Lock:
        with self._locks_guard:
            return self._locks.setdefault(name, threading.Lock())


def prepare_field(spec: FieldSpec, paths: EvalPaths, *, progress: ProgressCallback = no_progress) -> Path:
    """Stage: the field folder (a synthetic one is generated once and reused)."""
    if spec.folder is not None:
        return spec.folder
    from mission.synth import write_synthetic_field, write_weedmap_twin

    folder = paths.field(spec.name)
    if (folder / "field.json").is_file() and (folder / "orthomosaic.tif").is_file():
        return folder
    if folder.exists():
        shutil.rmtree(folder)  # an incomplete folder from an interrupted run
    # mission.synth still draws its own bar, on a flag: shown whenever a progress callback is given.
    if spec.weedmap is not None:
        log.info("generating the twin of WeedMap RedEdge field %s", spec.weedmap)
        return write_weedmap_twin(folder, spec.weedmap, progress=progress is not no_progress)
    log.info("generating synthetic field seed %d (%g x %g m)", spec.seed, *spec.size_m)
    return write_synthetic_field(
        folder, seed=spec.seed, size_m=spec.size_m, progress=progress is not no_progress
    )


def plan_stage(ctx: EvalContext, field_name: str, speed: float) -> Path:
    """Stage: the coverage mission for a field (`overfomo plan`), shared by every method at this speed."""
    path = ctx.paths.plan(field_name, speed)
    with ctx.lock(f"plan:{path}"):
        if not path.is_file():
            run_child(
                "plan",
                overfomo_command(
                    "plan", str(ctx.fields[field_name]), "--out", str(path), "--nominal-speed", f"{speed:g}"
                ),
                path.with_suffix(".log"),
                300,
            )
            if not path.is_file():
                raise StageError(
                    "plan", f"`overfomo plan` wrote no {path.name}", f"see {path.with_suffix('.log')}"
                )
    return path


def law_stage(ctx: EvalContext, method: Method, speed: float) -> Path | None:
    """Stage: the law file a method flies with at a nominal speed (calibrated once per speed)."""
    if method.law_config is None:
        return None
    if method.law_config == "paper":
        return PAPER_LAW
    if ctx.config.law_calibrated is not None:
        return ctx.config.law_calibrated
    path = ctx.paths.law(speed)
    with ctx.lock(f"law:{path}"):
        if not path.is_file():
            folders = [
                prepare_field(parse_field_spec(f, default_size_m=(20.0, 20.0)), ctx.paths)
                for f in ctx.config.calibration_fields
            ]
            cmd = overfomo_command(
                "calibrate-law",
                "--fields",
                *map(str, folders),
                "--nominal",
                f"{speed:g}",
                "--q",
                f"{ctx.config.q:g}",
                "--out",
                str(path),
            )
            if ctx.config.model is not None:
                cmd += ["--model", str(ctx.config.model)]
            run_child("calibrate-law", cmd, path.with_suffix(".log"), 900)
    return path


def fly_in_sitl(spec: FlightSpec, ctx: EvalContext) -> Path:
    """Stage: fly one flight in simulation (the real thing): in the bridge in lockstep, or on a real
    autopilot's SITL on an instance of its own."""
    if ctx.config.autopilot == "builtin":
        return _fly(spec, ctx, real=None)
    with ctx.sitl_instances.take() as instance:
        real = RealVehicle(
            autopilot=ctx.config.autopilot,
            sitl_dir=ctx.config.sitl_dir,
            instance=instance,
            speed_factor=ctx.config.speedup,
        )
        return _fly(spec, ctx, real=real)


def _fly(spec: FlightSpec, ctx: EvalContext, *, real: RealVehicle | None) -> Path:
    method = METHODS[spec.method]
    flight = SitlFlight(
        field_dir=ctx.fields[spec.field],
        log_dir=ctx.paths.log(spec),
        work_dir=ctx.paths.flight(spec),
        law=method.law,
        nominal=spec.speed,
        q=spec.q,
        mission=plan_stage(ctx, spec.field, spec.speed),
        law_config=law_stage(ctx, method, spec.speed),
        model=ctx.config.model,
        blur=not spec.ideal,
        flight_timeout_s=ctx.config.flight_timeout_s,
        extra_sitl_args=[
            "--battery-minutes",
            f"{field_battery_minutes(ctx.fields[spec.field], spec.field, slowest_speed(ctx.config)):g}",
            *(a for p in ctx.config.sitl_params for a in ("--param", p)),
        ],
        oracle_field=ctx.fields[spec.field] if method.law == "oracle" else None,
        gps_noise_m=ctx.config.gps_noise_m,
        seed=gnss_seed(spec.field),
        real=real,
    )

    def seen(frames: int) -> None:
        ctx.frames_seen[spec.label] = frames

    try:
        return flight.run(ctx.ports, stop=ctx.stop, on_frames=seen)
    finally:
        ctx.frames_seen.pop(spec.label, None)


def gnss_seed(field_name: str) -> int:
    """The GNSS noise's seed of a field: stable across runs, and the same for every method flown over it (so
    the paired comparison is between methods, not between noise draws)."""
    return zlib.crc32(field_name.encode()) & 0x7FFFFFFF


def comparison_speed(speeds, target: float) -> float:
    """The nominal speed whose flights the report's SSIM and path comparison shows: the one nearest the
    paper's comparison speed (the lower of two as near)."""
    return min(sorted(set(speeds)), key=lambda speed: abs(speed - target))


def flight_stage(spec: FlightSpec, ctx: EvalContext) -> FlightResult:
    """One flight through all its stages; skips a stage whose output exists."""
    paths = ctx.paths
    if ctx.stop.is_set():
        raise KeyboardInterrupt
    if paths.result(spec).is_file():
        return FlightResult.read(spec, paths)
    log_dir = paths.log(spec)
    if not (log_dir / "frames.jsonl").is_file():
        log_dir = ctx.fly(spec, ctx)
    if ctx.stop.is_set():
        raise KeyboardInterrupt
    gcps = None
    if ctx.config.gcp_markers:
        from ground_tools.stitching.gcp import format_gcp_list, gcps_from_truth
        from mission.files import write_bytes_atomic

        gcps = gcps_from_truth(log_dir, markers=ctx.config.gcp_markers, seed=gnss_seed(spec.field))
        write_bytes_atomic(log_dir.parent / "gcp_list.txt", format_gcp_list(gcps).encode())
    summary = run_score(
        ScoreRun(
            source=log_dir,
            field_dir=ctx.fields[spec.field],
            out_dir=paths.score(spec),
            model=ctx.config.model,
            figures=ctx.config.flight_figures,
            # the maps the report's comparison figures draw, kept for the flights they may show
            display_maps=not spec.ideal
            and spec.speed == comparison_speed(ctx.config.speeds, ctx.config.ssim_speed),
            title=f"{spec.field}: {spec.key}",
            gcps=gcps,
            true_poses=ctx.config.true_poses,
        ),
        segmenter=ctx.segmenter,
    )
    paths.failed(spec).unlink(missing_ok=True)
    if paths.result(spec).is_file():
        return FlightResult.read(spec, paths)
    return FlightResult.from_score(spec, summary)
