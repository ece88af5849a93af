"""Run (or resume) an evaluation: every flight through its stages, a few in parallel, a failed flight recorded
against itself while the others go on; then results.csv / results.json and the report."""

from __future__ import annotations

import csv
import json
import logging
import time
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

from ground_tools.scoring.tiled_segmentation import SegmenterLike
from mission.errors import UserError
from mission.files import atomic_path, write_json_atomic
from mission.progress import ProgressCallback, no_progress
from overfomo.evaluation.battery import field_battery_minutes, slowest_speed
from overfomo.evaluation.paths import EvalPaths
from overfomo.evaluation.processes import StageError
from overfomo.evaluation.report import write_evaluation_report
from overfomo.evaluation.specs import EvalConfig, FlightSpec, flight_specs, parse_field_spec
from overfomo.evaluation.stages import (
    ROW_COLUMNS,
    EvalContext,
    FlightResult,
    FlyStage,
    flight_stage,
    fly_in_sitl,
    prepare_field,
)

log = logging.getLogger(__name__)

PROGRESS_TASK = "flights"


@dataclass(kw_only=True)
class EvalOutcome:
    results: list[FlightResult]  # every flight's, in spec order
    ran: list[str]  # flights flown (or scored) in this run
    skipped: list[str]  # flights whose results were already there
    failed: list[str]
    report: Path | None = None

    @property
    def rows(self) -> list[dict]:
        """The results as results.csv lists them."""
        return [result.row() for result in self.results]


def run_evaluation(
    config: EvalConfig,
    *,
    fly: FlyStage | None = None,
    segmenter: SegmenterLike | None = None,
    progress: ProgressCallback = no_progress,
) -> EvalOutcome:
    """Run (or resume) an evaluation; returns every flight's result, this run's work, and the report.
    `progress` hears of each finished flight, with the frames the flights in the air have logged.
    With `config.ray`, each flight is a Ray task (ray_runner), else `config.jobs` flights run in threads."""
    config.check()
    if config.ray is None:
        return _run_evaluation(config, fly=fly, segmenter=segmenter, progress=progress)
    from overfomo.evaluation import ray_runner

    joined = ray_runner.connect(config.ray)  # first: an unreachable cluster fails in seconds, before any work
    try:
        return _run_evaluation(config, fly=fly, segmenter=segmenter, progress=progress)
    finally:
        if joined:
            ray_runner.disconnect()


def _run_evaluation(
    config: EvalConfig, *, fly: FlyStage | None, segmenter: SegmenterLike | None, progress: ProgressCallback
) -> EvalOutcome:
    paths = EvalPaths(config.out)
    field_specs = [parse_field_spec(f, default_size_m=config.synth_size_m) for f in config.fields]
    names = [f.name for f in field_specs]
    if len(set(names)) != len(names):
        raise UserError(f"fields named twice: {', '.join(sorted({n for n in names if names.count(n) > 1}))}")
    config.out.mkdir(parents=True, exist_ok=True)
    check_setup(config, paths)
    fields = {spec.name: prepare_field(spec, paths, progress=progress) for spec in field_specs}
    specs = flight_specs(config, names)
    done = [s for s in specs if paths.result(s).is_file()]
    pending = [s for s in specs if not paths.result(s).is_file()]
    if fly is None:  # each field's battery, or the field no battery flies named before any flight
        for name in dict.fromkeys(s.field for s in pending):
            field_battery_minutes(fields[name], name, slowest_speed(config))
    if pending and segmenter is None and config.ray is None:  # a Ray task loads its own
        from companion.perception.segmenter import load_segmenter
        from ground_tools.scoring.score import scoring_backend

        segmenter = load_segmenter(config.model, scoring_backend())
    ctx = EvalContext(config=config, paths=paths, fields=fields, fly=fly or fly_in_sitl, segmenter=segmenter)
    if done:
        log.info(
            "%d of %d flights already done; resuming with the other %d", len(done), len(specs), len(pending)
        )
    results = {s: FlightResult.read(s, paths) for s in done}
    ran: list[str] = []
    failed: list[str] = []
    progress(PROGRESS_TASK, len(results), len(specs))
    if config.ray is not None:
        from overfomo.evaluation.ray_runner import RayFlights, prepare_shared_inputs

        prepare_shared_inputs(pending, ctx)
        pool = RayFlights(ctx, segmenter=segmenter)
    else:
        pool = ThreadFlights(ctx)
    try:
        queue = list(pending)
        futures: dict = {}
        while queue or futures:
            while queue and len(futures) < pool.slots:  # submit as slots free up: nothing waits queued
                spec = queue.pop(0)
                futures[pool.submit(spec)] = spec
            finished, _ = wait(futures, timeout=1.0, return_when=FIRST_COMPLETED)
            for future in finished:
                spec = futures.pop(future)
                results[spec] = _collect(spec, future, paths)
                (ran if results[spec].ok else failed).append(spec.label)
            if finished or ctx.frames_seen:
                note = ", ".join(f"{k}: {v} frames" for k, v in list(ctx.frames_seen.items()))
                progress(PROGRESS_TASK, len(results), len(specs), note)
    except BaseException:
        ctx.stop.set()  # the workers stop their simulators and companions
        pool.shutdown(cancel=True)
        raise
    pool.shutdown(cancel=False)
    ordered = [results[s] for s in specs]
    write_results(ordered, paths)
    report = write_evaluation_report(config, paths, fields, ordered)
    return EvalOutcome(
        results=ordered, ran=ran, skipped=[s.label for s in done], failed=failed, report=report
    )


def check_setup(config: EvalConfig, paths: EvalPaths) -> None:
    """Record what every flight shares (the vehicle, and where the scoring places the frames) in
    OUT/setup.json, or refuse to resume OUT with another: its flights would be mixed in one table. A folder
    from before setup.json was flown on the built-in vehicle and scored from its geotags."""
    setup = {"autopilot": config.autopilot, "speedup": config.speedup, "true_poses": config.true_poses}
    if paths.setup.is_file():
        before = json.loads(paths.setup.read_text())
    elif any(paths.out.glob("flights/*/*/log")):
        before = {"autopilot": "builtin", "speedup": 1.0, "true_poses": False}
    else:
        before = setup
    if before != setup:
        raise UserError(
            f"--out {paths.out} holds flights {describe_setup(before)}; this run would have them "
            f"{describe_setup(setup)}: give another --out"
        )
    write_json_atomic(paths.setup, setup)


def describe_setup(setup: dict) -> str:
    vehicle = (
        "on the built-in vehicle"
        if setup["autopilot"] == "builtin"
        else f"on {setup['autopilot']} at speed factor {setup['speedup']:g}"
    )
    return vehicle + (", scored at their true poses" if setup.get("true_poses") else "")


class ThreadFlights:
    """`config.jobs` flights at a time in threads of this process."""

    def __init__(self, ctx: EvalContext):
        self.ctx = ctx
        self.slots = ctx.config.jobs
        self._pool = ThreadPoolExecutor(max_workers=self.slots, thread_name_prefix="flight")

    def submit(self, spec: FlightSpec) -> Future:
        return self._pool.submit(flight_stage, spec, self.ctx)

    def shutdown(self, *, cancel: bool) -> None:
        self._pool.shutdown(wait=True, cancel_futures=cancel)


def _collect(spec: FlightSpec, future, paths: EvalPaths) -> FlightResult:
    """A finished flight's result; a failure is recorded in its failed.json and becomes a failed result."""
    try:
        result = future.result()
        log.info("done %s", spec.label)
        return result
    except (StageError, UserError) as exc:
        error = str(exc)
    except Exception as exc:  # a bug in one flight must not lose the others (logged with its traceback)
        log.debug("flight %s", spec.label, exc_info=True)
        error = f"internal error: {type(exc).__name__}: {exc}"
    write_json_atomic(paths.failed(spec), {"error": error, "time": time.time()})
    log.error("flight %s failed: %s", spec.label, error)
    return FlightResult(spec=spec, error=error)


def write_results(results: list[FlightResult], paths: EvalPaths) -> None:
    rows = [result.row() for result in results]
    with atomic_path(paths.results_csv) as staged, open(staged, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=ROW_COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    write_json_atomic(paths.results_json, {"flights": rows})
