"""The paper's evaluation protocol (section 4) as resumable stages with files between them.

For every field, nominal speed and method: plan -> fly in the SITL bridge (lockstep, own ports, a few
flights in parallel) -> stitch -> score; plus the ideal (STC-PA at 2 m/s without blur) per field. Every
stage writes its output under OUT in the places `EvalPaths` names, and a flight whose `score.json`
exists is not flown again, so an interrupted evaluation resumes where it stopped (OpenDroneMap-style).
At the end: results.csv / results.json, the paper's figures and report.md / report.html.

    OUT/fields/NAME/                     synthetic fields (generated once, for `synth:SEED` field specs)
    OUT/plans/NAME/survey-S.plan         the coverage path, one per field and nominal speed
    OUT/laws/calibrated-S.toml           law files from `overfomo calibrate-law`, one per nominal speed
    OUT/flights/NAME/METHOD-S/log/       the flight log (written through log.partial/)
    OUT/flights/NAME/METHOD-S/score/     mosaic.tif, score.json (the flight's result), figures/
    OUT/flights/NAME/METHOD-S/failed.json  why the last try failed (removed on success)
"""

from __future__ import annotations

import csv
import json
import logging
import math
import os
import shutil
import subprocess
import threading
import time
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

from ground_tools.pipeline import PortAllocator, SitlFlight, StageError, advice_for_exit, overfomo_command
from ground_tools.score import RESULT_FILE, ScoreRun, SegmenterLike, run_score, write_json_atomic
from mission.errors import UserError

log = logging.getLogger(__name__)

PAPER_LAW = Path(__file__).resolve().parents[1] / "companion" / "laws" / "paper.toml"
# Bridge parameters for evaluation flights: return at the survey altitude, climb and descend briskly.
FAST_RETURN_PARAMS = ("RTL_RETURN_ALT=10", "MPC_TKO_SPEED=3", "MPC_Z_VEL_MAX_DN=3", "MPC_LAND_SPEED=1.5",
                      "COM_DISARM_LAND=1")


@dataclass(frozen=True, kw_only=True)
class Method:
    name: str
    law: str  # what `overfomo fly --law` takes
    law_config: str | None  # "paper", "calibrated", or None (the companion's default)
    description: str


METHODS = {
    "stc-pa": Method(name="stc-pa", law="constant", law_config=None,
                     description="STC-PA: the same path at the constant nominal speed"),
    "overfomo-paper": Method(name="overfomo-paper", law="overfomo", law_config="paper",
                             description="OverFOMO with the paper's key points"),
    "overfomo-calibrated": Method(name="overfomo-calibrated", law="overfomo", law_config="calibrated",
                                  description="OverFOMO with cl key points calibrated to the model "
                                              "(overfomo calibrate-law) at each nominal speed"),
    "overfomo": Method(name="overfomo", law="overfomo", law_config=None,
                       description="OverFOMO with the product's default law (key points calibrated for the "
                                   "model when NAME-law.toml lies beside NAME.onnx, else the paper's)"),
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


def parse_field_spec(text: str, *, default_size_m: tuple[float, float]) -> FieldSpec:
    """`synth:SEED`, `synth:SEED:WxH` (metres) or a field folder."""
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


@dataclass(kw_only=True)
class EvalConfig:
    out: Path
    fields: list[str]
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
    progress: bool = False
    title: str = "OverFOMO evaluation"

    def check(self) -> None:
        if not self.fields:
            raise UserError("give at least one field (--fields synth:2 synth:3 ... or field folders)")
        unknown = [m for m in self.methods if m not in METHODS]
        if unknown:
            raise UserError(f"unknown method(s) {', '.join(unknown)}; choose from {', '.join(METHODS)}")
        if not self.methods:
            raise UserError("give at least one method")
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
        if self.out.exists() and not self.out.is_dir():
            raise UserError(f"--out {self.out} exists and is not a folder")


@dataclass(frozen=True)
class EvalPaths:
    """Every file the evaluation reads or writes, named in one place."""

    out: Path

    def field(self, name: str) -> Path:
        return self.out / "fields" / name

    def plan(self, field_name: str, speed: float) -> Path:
        return self.out / "plans" / field_name / f"survey-{speed:g}.plan"

    def law(self, speed: float) -> Path:
        return self.out / "laws" / f"calibrated-{speed:g}.toml"

    def flight(self, spec: FlightSpec) -> Path:
        return self.out / "flights" / spec.field / spec.key

    def log(self, spec: FlightSpec) -> Path:
        return self.flight(spec) / "log"

    def score(self, spec: FlightSpec) -> Path:
        return self.flight(spec) / "score"

    def result(self, spec: FlightSpec) -> Path:
        return self.score(spec) / RESULT_FILE

    def failed(self, spec: FlightSpec) -> Path:
        return self.flight(spec) / "failed.json"

    @property
    def results_csv(self) -> Path:
        return self.out / "results.csv"

    @property
    def results_json(self) -> Path:
        return self.out / "results.json"

    @property
    def figures(self) -> Path:
        return self.out / "figures"


# A stage that produces a flight log for a spec: the real one flies in the bridge; tests may simulate.
FlyStage = Callable[[FlightSpec, "EvalContext"], Path]


@dataclass(kw_only=True)
class EvalContext:
    """What the stages share (typed, not a dict): configuration, paths, fields, and the run's tools."""

    config: EvalConfig
    paths: EvalPaths
    fields: dict[str, Path]
    fly: FlyStage
    segmenter: SegmenterLike | None = None
    ports: PortAllocator = field(default_factory=PortAllocator)
    stop: threading.Event = field(default_factory=threading.Event)
    frames_seen: dict[str, int] = field(default_factory=dict)
    _locks: dict[str, threading.Lock] = field(default_factory=dict)
    _locks_guard: threading.Lock = field(default_factory=threading.Lock)

    def lock(self, name: str) -> threading.Lock:
        with self._locks_guard:
            return self._locks.setdefault(name, threading.Lock())


def default_jobs() -> int:
    """Flights in parallel: 2, but 1 where two companions would share two cores (their inference would
    overrun the frame budget, and the law would fall back to the nominal speed)."""
    return 2 if (os.cpu_count() or 1) > 2 else 1


def flight_specs(config: EvalConfig, field_names: list[str]) -> list[FlightSpec]:
    specs = []
    for name in field_names:
        if config.ideal:
            specs.append(FlightSpec(field=name, method="stc-pa", speed=config.ideal_speed, q=config.q, ideal=True))
        for speed in config.speeds:
            for method in config.methods:
                specs.append(FlightSpec(field=name, method=method, speed=speed, q=config.q))
    return specs


# ---- stages -------------------------------------------------------------------------------------------


def prepare_field(spec: FieldSpec, paths: EvalPaths, *, progress: bool = False) -> Path:
    """Stage: the field folder (a synthetic one is generated once and reused)."""
    if spec.folder is not None:
        return spec.folder
    from mission.synth import write_synthetic_field

    folder = paths.field(spec.name)
    if (folder / "field.json").is_file() and (folder / "orthomosaic.tif").is_file():
        return folder
    if folder.exists():
        shutil.rmtree(folder)  # an incomplete folder from an interrupted run
    log.info("generating synthetic field seed %d (%g x %g m)", spec.seed, *spec.size_m)
    return write_synthetic_field(folder, seed=spec.seed, size_m=spec.size_m, progress=progress)


def _run_child(stage: str, cmd: list[str], log_file: Path, timeout_s: float) -> None:
    log_file.parent.mkdir(parents=True, exist_ok=True)
    with open(log_file, "w") as out:
        out.write(" ".join(cmd) + "\n")
        out.flush()
        try:
            proc = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                  timeout=timeout_s, check=False)
        except subprocess.TimeoutExpired:
            raise StageError(stage, f"took longer than {timeout_s:.0f} s", f"see {log_file}") from None
    if proc.returncode != 0:
        lines = [ln for ln in log_file.read_text(errors="replace").splitlines() if ln.strip()]
        raise StageError(stage, f"exited with {proc.returncode}: {lines[-1] if lines else ''}",
                         advice_for_exit(proc.returncode) + f"; see {log_file}")


def plan_stage(ctx: EvalContext, field_name: str, speed: float) -> Path:
    """Stage: the coverage mission for a field (`overfomo plan`), shared by every method at this speed."""
    path = ctx.paths.plan(field_name, speed)
    with ctx.lock(f"plan:{path}"):
        if not path.is_file():
            _run_child("plan", overfomo_command("plan", str(ctx.fields[field_name]), "--out", str(path),
                                                "--nominal-speed", f"{speed:g}"),
                       path.with_suffix(".log"), 300)
            if not path.is_file():
                raise StageError("plan", f"`overfomo plan` wrote no {path.name}", f"see {path.with_suffix('.log')}")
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
            folders = [prepare_field(parse_field_spec(f, default_size_m=(20.0, 20.0)), ctx.paths)
                       for f in ctx.config.calibration_fields]
            cmd = overfomo_command("calibrate-law", "--fields", *map(str, folders), "--nominal", f"{speed:g}",
                                   "--q", f"{ctx.config.q:g}", "--out", str(path))
            if ctx.config.model is not None:
                cmd += ["--model", str(ctx.config.model)]
            _run_child("calibrate-law", cmd, path.with_suffix(".log"), 900)
    return path


def sitl_supports(flag: str) -> bool:
    """Whether `overfomo sitl` takes an option (the bridge grows options; the pipeline adapts)."""
    import argparse

    from overfomo.cli import build_parser

    parser = build_parser()
    for action in parser._actions:  # noqa: SLF001 - argparse has no public way to list subcommands
        if isinstance(action, argparse._SubParsersAction) and "sitl" in action.choices:  # noqa: SLF001
            return any(flag in a.option_strings for a in action.choices["sitl"]._actions)  # noqa: SLF001
    return False


def fly_in_sitl(spec: FlightSpec, ctx: EvalContext) -> Path:
    """Stage: fly one flight in the bridge, lockstep (the real thing)."""
    method = METHODS[spec.method]
    mission = plan_stage(ctx, spec.field, spec.speed)
    law_config = law_stage(ctx, method, spec.speed)
    blur = not spec.ideal
    if not blur and not sitl_supports("--no-blur"):
        blur = True  # the paper's blur law has no blur at 2 m/s anyway: L(2) = 1 px
    flight = SitlFlight(field_dir=ctx.fields[spec.field], log_dir=ctx.paths.log(spec),
                        work_dir=ctx.paths.flight(spec), law=method.law, nominal=spec.speed, q=spec.q,
                        mission=mission, law_config=law_config, model=ctx.config.model, blur=blur,
                        flight_timeout_s=ctx.config.flight_timeout_s,
                        extra_sitl_args=[a for p in ctx.config.sitl_params for a in ("--param", p)])

    def seen(frames: int) -> None:
        ctx.frames_seen[spec.label] = frames

    try:
        return flight.run(ctx.ports, stop=ctx.stop, on_frames=seen)
    finally:
        ctx.frames_seen.pop(spec.label, None)


def flight_stage(spec: FlightSpec, ctx: EvalContext) -> dict:
    """One flight through all its stages; skips a stage whose output exists. Returns the result."""
    paths = ctx.paths
    if ctx.stop.is_set():
        raise KeyboardInterrupt
    if paths.result(spec).is_file():
        return json.loads(paths.result(spec).read_text())
    log_dir = paths.log(spec)
    if not (log_dir / "frames.jsonl").is_file():
        log_dir = ctx.fly(spec, ctx)
    if ctx.stop.is_set():
        raise KeyboardInterrupt
    summary = run_score(ScoreRun(source=log_dir, field_dir=ctx.fields[spec.field], out_dir=paths.score(spec),
                                 model=ctx.config.model, figures=ctx.config.flight_figures,
                                 title=f"{spec.field}: {spec.key}"), segmenter=ctx.segmenter)
    paths.failed(spec).unlink(missing_ok=True)
    return json.loads(paths.result(spec).read_text()) if paths.result(spec).is_file() else summary


def result_row(spec: FlightSpec, result: dict | None, error: str | None = None) -> dict:
    iou = (result or {}).get("iou") or {}
    flight = (result or {}).get("flight") or {}
    return {
        "field": spec.field, "method": spec.method, "speed": spec.speed, "q": spec.q, "ideal": spec.ideal,
        "iou_crop": iou.get("crop"), "iou_weed": iou.get("weed"),
        "flight_time_s": flight.get("flight_time_s"), "coverage": (result or {}).get("coverage"),
        "ssim_mean": (result or {}).get("ssim_mean"), "frames": flight.get("frames"),
        "mean_speed_mps": flight.get("mean_speed_mps"), "mean_speed_cmd_mps": flight.get("mean_speed_cmd_mps"),
        "speed_excess_mps": flight.get("speed_excess_mps"), "status": "ok" if result else "failed",
        "error": error or "",
    }


@dataclass(kw_only=True)
class EvalOutcome:
    rows: list[dict]
    ran: list[str]  # flights flown (or scored) in this run
    skipped: list[str]  # flights whose results were already there
    failed: list[str]
    report: Path | None = None


def run_evaluation(config: EvalConfig, *, fly: FlyStage | None = None,
                   segmenter: SegmenterLike | None = None) -> EvalOutcome:
    """Run (or resume) an evaluation; returns every flight's row, this run's work, and the report."""
    from tqdm import tqdm

    config.check()
    paths = EvalPaths(config.out)
    field_specs = [parse_field_spec(f, default_size_m=config.synth_size_m) for f in config.fields]
    names = [f.name for f in field_specs]
    if len(set(names)) != len(names):
        raise UserError(f"fields named twice: {', '.join(sorted({n for n in names if names.count(n) > 1}))}")
    config.out.mkdir(parents=True, exist_ok=True)
    fields = {spec.name: prepare_field(spec, paths, progress=config.progress) for spec in field_specs}
    specs = flight_specs(config, names)
    done = [s for s in specs if paths.result(s).is_file()]
    pending = [s for s in specs if not paths.result(s).is_file()]
    if pending and segmenter is None:
        from ground_tools.score import load_segmenter

        segmenter = load_segmenter(config.model)
    ctx = EvalContext(config=config, paths=paths, fields=fields, fly=fly or fly_in_sitl, segmenter=segmenter)
    if done:
        log.info("%d of %d flights already done; resuming with the other %d", len(done), len(specs), len(pending))
    results: dict[FlightSpec, dict] = {s: json.loads(paths.result(s).read_text()) for s in done}
    errors: dict[FlightSpec, str] = {}
    ran: list[str] = []
    bar = tqdm(total=len(specs), initial=len(done), desc="flights", unit="flight", disable=not config.progress)
    pool = ThreadPoolExecutor(max_workers=config.jobs, thread_name_prefix="flight")
    try:
        queue = list(pending)
        futures: dict = {}
        while queue or futures:
            while queue and len(futures) < config.jobs:  # submit as slots free up: nothing waits queued
                spec = queue.pop(0)
                futures[pool.submit(flight_stage, spec, ctx)] = spec
            finished, _ = wait(futures, timeout=1.0, return_when=FIRST_COMPLETED)
            if ctx.frames_seen:
                bar.set_postfix_str(", ".join(f"{k}: {v} frames" for k, v in list(ctx.frames_seen.items())))
            for future in finished:
                spec = futures.pop(future)
                try:
                    results[spec] = future.result()
                    ran.append(spec.label)
                    log.info("done %s", spec.label)
                except (StageError, UserError) as exc:
                    errors[spec] = str(exc)
                except Exception as exc:  # noqa: BLE001 - a bug in one flight must not lose the others
                    log.debug("flight %s", spec.label, exc_info=True)
                    errors[spec] = f"internal error: {type(exc).__name__}: {exc}"
                if spec in errors:
                    write_json_atomic(paths.failed(spec), {"error": errors[spec], "time": time.time()})
                    log.error("flight %s failed: %s", spec.label, errors[spec])
                bar.update()
    except BaseException:
        ctx.stop.set()  # the workers stop their simulators and companions
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    finally:
        bar.close()
    pool.shutdown(wait=True)
    rows = [result_row(s, results.get(s), errors.get(s)) for s in specs]
    write_results(rows, paths)
    report = write_evaluation_report(config, ctx, specs, rows, results)
    return EvalOutcome(rows=rows, ran=ran, skipped=[s.label for s in done], failed=[s.label for s in errors],
                       report=report)


# ---- results, figures, report ---------------------------------------------------------------------------


CSV_COLUMNS = ["field", "method", "speed", "q", "ideal", "iou_crop", "iou_weed", "flight_time_s", "coverage",
               "ssim_mean", "frames", "mean_speed_mps", "mean_speed_cmd_mps", "speed_excess_mps", "status",
               "error"]


def write_results(rows: list[dict], paths: EvalPaths) -> None:
    paths.out.mkdir(parents=True, exist_ok=True)
    tmp = paths.results_csv.with_name(".results.csv.partial")
    with open(tmp, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=CSV_COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    os.replace(tmp, paths.results_csv)
    write_json_atomic(paths.results_json, {"flights": rows})


def summary_table(rows: list[dict]) -> tuple[list[str], list[list[str]]]:
    """Per nominal speed and method: mean (std) over fields of IoU crop, IoU weed and flight time."""
    from ground_tools.report import fmt

    def stat(values: list[float], digits: int) -> str:
        values = [v for v in values if isinstance(v, int | float) and math.isfinite(v)]
        if not values:
            return "-"
        mean = sum(values) / len(values)
        if len(values) == 1:
            return fmt(mean, digits)
        std = math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))
        return f"{fmt(mean, digits)} ± {fmt(std, digits)}"

    groups: dict[tuple, list[dict]] = {}
    for row in rows:
        groups.setdefault((row["speed"], not row["ideal"], row["method"] if not row["ideal"] else "ideal"),
                          []).append(row)
    header = ["nominal speed (m/s)", "method", "IoU crop", "IoU weed", "flight time (s)", "fields"]
    table = []
    order = {m: i for i, m in enumerate(METHODS)}
    for (speed, _, method), group in sorted(groups.items(), key=lambda kv: (kv[0][0], kv[0][1],
                                                                             order.get(kv[0][2], -1))):
        ok = [r for r in group if r["status"] == "ok"]
        name = "ideal (STC-PA, no blur)" if method == "ideal" else method
        table.append([f"{speed:g}", name, stat([r["iou_crop"] for r in ok], 3), stat([r["iou_weed"] for r in ok], 3),
                      stat([r["flight_time_s"] for r in ok], 0), f"{len(ok)}/{len(group)}"])
    return header, table


def comparison_notes(rows: list[dict]) -> list[str]:
    """Plain statements of where each OverFOMO variant beats STC-PA and where it does not (mean over fields)."""
    def mean(method: str, speed: float, key: str) -> float | None:
        values = [r[key] for r in rows if r["method"] == method and r["speed"] == speed and not r["ideal"]
                  and isinstance(r[key], int | float)]
        return sum(values) / len(values) if values else None

    notes = []
    speeds = sorted({r["speed"] for r in rows if not r["ideal"]})
    for method in [m for m in METHODS if m != "stc-pa" and any(r["method"] == m for r in rows)]:
        for speed in speeds:
            parts = []
            for key, what in (("iou_crop", "IoU crop"), ("iou_weed", "IoU weed")):
                a, b = mean(method, speed, key), mean("stc-pa", speed, key)
                if a is not None and b is not None:
                    verdict = "equal" if abs(a - b) < 0.0005 else "better" if a > b else "worse"
                    parts.append(f"{what} {a:.3f} vs {b:.3f} ({verdict})")
            ta, tb = mean(method, speed, "flight_time_s"), mean("stc-pa", speed, "flight_time_s")
            if ta is not None and tb is not None:
                parts.append(f"flight time {ta:.0f} s vs {tb:.0f} s ({(ta - tb) / tb:+.0%})")
            if parts:
                notes.append(f"{method} vs stc-pa at {speed:g} m/s: " + "; ".join(parts) + ".")
    return notes


def write_evaluation_report(config: EvalConfig, ctx: EvalContext, specs: list[FlightSpec], rows: list[dict],
                            results: dict[FlightSpec, dict]) -> Path:
    from ground_tools.report import (
        ReportSection,
        plot_flight_time,
        plot_iou_vs_speed,
        plot_paths,
        plot_ssim_comparison,
        write_report,
    )

    paths = ctx.paths
    figures = []
    if len(config.speeds) > 1:
        figures += [plot_iou_vs_speed(rows, paths.figures / "iou_vs_speed.png"),
                    plot_flight_time(rows, paths.figures / "flight_time.png")]
    comparison = _comparison_views(config, ctx, specs, results)
    if comparison:
        field_name, speed, views = comparison
        if any(v.ssim_map is not None for v in views):
            figures.append(plot_ssim_comparison(views, paths.figures / "ssim_comparison.png",
                                                title=f"SSIM against the orthomosaic: {field_name}, {speed:g} m/s"))
        figures.append(plot_paths(views, paths.figures / "paths.png",
                                  title=f"paths coloured by commanded speed: {field_name}, {speed:g} m/s"))
    header, table = summary_table(rows)
    failed = [r for r in rows if r["status"] != "ok"]
    intro = [f"Fields: {', '.join(sorted({r['field'] for r in rows}))}. Nominal speeds: "
             f"{', '.join(f'{s:g}' for s in config.speeds)} m/s, q = {config.q:g} m/s. Methods: "
             + "; ".join(METHODS[m].description for m in config.methods) + "."]
    if config.ideal:
        intro.append(f"Ideal: STC-PA at {config.ideal_speed:g} m/s without motion blur.")
    intro.append("IoU is over the field outline with pixels no frame covered counted as background; flight time "
                 "is the mission's (start to finish) in simulated seconds. Mean ± std over fields.")
    sections = [ReportSection(heading="Results", paragraphs=intro, table=(header, table)),
                ReportSection(heading="OverFOMO against STC-PA", paragraphs=comparison_notes(rows) or ["-"]),
                ReportSection(heading="Figures", figures=figures)]
    notes = [f"{spec.label}: {problem}" for spec in specs for problem in (results.get(spec) or {}).get("problems", [])
             if "survey altitude" not in problem and "survey started" not in problem]
    if notes:
        sections.append(ReportSection(heading="Notes from the flights", paragraphs=notes))
    if config.flight_figures:
        per_flight = [paths.score(spec) / "figures" / "maps.png" for spec in specs]
        sections.append(ReportSection(heading="Each flight: mosaic, segmentation, ground truth",
                                      figures=[p for p in per_flight if p.is_file()]))
    if failed:
        sections.append(ReportSection(heading="Failed flights", paragraphs=[
            f"{r['field']} {r['method']} {r['speed']:g} m/s: {r['error']}" for r in failed]))
    md, _ = write_report(paths.out, config.title, sections)
    return md


def _comparison_views(config: EvalConfig, ctx: EvalContext, specs: list[FlightSpec],
                      results: dict[FlightSpec, dict]):
    """The SSIM maps and paths of every method for one field at the paper's comparison speed."""
    from companion.flight_log import read_flight_log
    from ground_tools.report import FlightView, display_step
    from ground_tools.score import load_field_rasters, mission_frames, score_mosaic
    from ground_tools.stitch import read_mosaic

    candidates = [s for s in specs if s in results and not s.ideal]
    if not candidates:
        return None
    speeds = sorted({s.speed for s in candidates}, key=lambda v: abs(v - config.ssim_speed))
    speed = speeds[0]
    field_name = next(s.field for s in candidates if s.speed == speed)
    views = []
    for spec in [s for s in candidates if s.field == field_name and s.speed == speed]:
        mosaic_path = ctx.paths.score(spec) / "mosaic.tif"
        if not mosaic_path.is_file():
            continue
        scored = score_mosaic(read_mosaic(mosaic_path), load_field_rasters(ctx.fields[field_name]), None)
        background = (scored.reference_rgb if scored.reference_rgb is not None else scored.mosaic_rgb).copy()
        background[~scored.region] = 200  # grey outside the field
        step = display_step(background.shape)
        frames = mission_frames(read_flight_log(ctx.paths.log(spec))) if ctx.paths.log(spec).is_dir() else []
        views.append(FlightView(label=f"{spec.method} (mean SSIM {scored.summary.get('ssim_mean') or 0:.3f})",
                                grid=scored.grid, ssim_map=scored.ssim_map,
                                ssim_histogram=scored.summary.get("ssim_histogram"), frames=frames,
                                background=background[::step, ::step]))
    return (field_name, speed, views) if views else None


def demo_config(out: Path, *, seed: int = 1, size_m=(30.0, 40.0), speed: float = 3.0, jobs: int = 2,
                model: Path | None = None, progress: bool = True) -> EvalConfig:
    """The one-command demo: one synthetic field, STC-PA and OverFOMO (the default law) at one speed."""
    w, h = size_m
    return EvalConfig(out=out, fields=[f"synth:{seed}:{w:g}x{h:g}"], speeds=[speed], q=1.0,
                      methods=["stc-pa", "overfomo"], ideal=False, jobs=jobs, model=model, flight_figures=True,
                      ssim_speed=speed, progress=progress, title="OverFOMO demo")


