"""An evaluation's flights as Ray tasks (`overfomo evaluate --ray [ADDRESS]`): on a local Ray instance, or on
a running cluster (`ray start --head` on one machine, `ray start --address HEAD:6379` on the others).

Each task is one flight through all its stages (fly, stitch, score), a function of its spec alone: it takes
its own ports, reads its inputs and writes only its own flight folder, OUT/flights/FIELD/METHOD-S/, so a
retry, or a resume after an interruption, is safe. The driver (`run_evaluation`) generates the fields,
plans and law files before it submits anything, and writes results.csv and the report afterwards.

What travels how: Ray's object store carries only each task's spec and its result (a few hundred bytes);
the fields, plans, law files and the model are read from a shared path, and the flight logs and mosaics
are written to it. On a cluster, OUT (and --model, --law-calibrated, field folders) must therefore lie at
the same path on every machine (shared storage such as NFS). Why not the object store: one flight's log
and mosaic are tens of megabytes that the report and a resume read from OUT anyway, and a shared OUT is
what makes "finished flights are not flown again" hold whichever machine flew them.
"""

from __future__ import annotations

import logging
import os
import platform
import socket
from concurrent.futures import Future
from dataclasses import dataclass, replace
from pathlib import Path

from mission.errors import UserError
from overfomo.evaluation.paths import EvalPaths
from overfomo.evaluation.processes import StageError
from overfomo.evaluation.specs import METHODS, EvalConfig, FlightSpec, RaySettings
from overfomo.evaluation.stages import (
    EvalContext,
    FlightResult,
    FlyStage,
    flight_stage,
    fly_in_sitl,
    law_stage,
    plan_stage,
)

log = logging.getLogger(__name__)

CONNECT_TIMEOUT_S = 5.0  # to reach a cluster's head before handing over to ray.init
# Ray's own setting while connecting: something that accepts the connection but is no Ray head, and ray.init
# would try for 20 s, once a second; 10 tries.
CONNECT_ENVIRONMENT = {"RAY_gcs_server_port_wait_time_s": "10"}
RETRIES = 1  # a failed flight is tried once more (any exception, or its worker dying), then recorded
INSTALL_HINT = "pip install 'overfomo[cluster]'"


def parse_address(text: str) -> tuple[str, int]:
    """`HOST:PORT` of a Ray cluster's head (the address `ray start --head` prints, port 6379 by default)."""
    host, sep, port = text.strip().rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise UserError(
            f"--ray {text!r}: give the cluster's head as HOST:PORT (e.g. 10.0.0.5:6379), "
            "or --ray alone for a local Ray instance"
        )
    return host.strip("[]"), int(port)


def check_reachable(host: str, port: int, timeout_s: float = CONNECT_TIMEOUT_S) -> None:
    """Fail in seconds, not minutes: ray.init retries an unreachable head for a long time."""
    try:
        with socket.create_connection((host, port), timeout=timeout_s):
            pass
    except OSError as exc:
        reason = "no answer" if isinstance(exc, TimeoutError) else (exc.strerror or str(exc))
        raise UserError(
            f"--ray {host}:{port}: cannot reach a Ray cluster there ({reason} within "
            f"{timeout_s:g} s); start it with `ray start --head` on that machine, or give --ray "
            "alone for a local instance"
        ) from None


def connect(settings: RaySettings) -> bool:
    """Start a local Ray instance or connect to a cluster; True when this call started or joined Ray (and
    `disconnect` should end it), False when the caller had already initialised Ray."""
    if settings.cpus_per_flight <= 0:
        raise UserError(f"--ray-cpus-per-flight must be positive, got {settings.cpus_per_flight:g}")
    address = parse_address(settings.address) if settings.address is not None else None
    try:
        import ray
    except ImportError:
        raise UserError(f"--ray needs Ray, which is not installed: {INSTALL_HINT}") from None
    if ray.is_initialized():
        return False
    common = {
        "include_dashboard": False,
        "log_to_driver": False,
        "logging_level": logging.WARNING,
        "configure_logging": True,
    }
    if address is None:
        log.info("starting a local Ray instance")
        ray.init(
            num_cpus=settings.num_cpus, object_store_memory=settings.object_store_mb * 1024 * 1024, **common
        )
    else:
        check_reachable(*address)
        log.info("connecting to the Ray cluster at %s:%d", *address)
        added = {k: v for k, v in CONNECT_ENVIRONMENT.items() if k not in os.environ}  # an operator's own win
        os.environ.update(added)
        try:
            ray.init(address=f"{address[0]}:{address[1]}", **common)
        except ConnectionError as exc:
            raise UserError(
                f"--ray {address[0]}:{address[1]}: something answers there, but no Ray cluster "
                f"({exc}); give the address `ray start --head` printed"
            ) from None
        finally:
            for key in added:
                os.environ.pop(key, None)
    return True


def disconnect() -> None:
    import ray

    ray.shutdown()


def prepare_shared_inputs(specs: list[FlightSpec], ctx: EvalContext) -> None:
    """The plans and law files the flights share, made here once before the tasks start, so that each task
    only reads them and writes nothing outside its own flight folder."""
    if ctx.fly is not fly_in_sitl:  # a fly stage of the caller's own (tests) plans nothing
        return
    for field_name, speed in dict.fromkeys((s.field, s.speed) for s in specs):
        plan_stage(ctx, field_name, speed)
    for method, speed in dict.fromkeys((s.method, s.speed) for s in specs):
        law_stage(ctx, METHODS[method], speed)


def fly_one(
    spec: FlightSpec, config: EvalConfig, fields: dict[str, Path], fly: FlyStage, segmenter=None
) -> FlightResult:
    """One flight, as a Ray task runs it on whichever machine: own ports, own segmenter, own folder."""
    missing = [p for p in [config.out, fields[spec.field], config.model] if p is not None and not p.exists()]
    if missing:
        raise StageError(
            "ray",
            f"{missing[0]} is not there on worker {platform.node()}",
            "put OUT, the fields and the model on storage shared by every machine, mounted at "
            "the same path (docs/ground_tools.md)",
        )
    if segmenter is None:
        from companion.perception.segmenter import load_segmenter
        from ground_tools.scoring.score import scoring_backend

        segmenter = load_segmenter(config.model, scoring_backend())
    ctx = EvalContext(config=config, paths=EvalPaths(config.out), fields=fields, fly=fly, segmenter=segmenter)
    return flight_stage(spec, ctx)  # a fresh context: its own PortAllocator, so its own ports


@dataclass
class RayFlights:
    """Submits flights as Ray tasks; each comes back as a concurrent.futures.Future of its FlightResult that
    fails with the flight's own exception (a StageError, ...), as a thread pool's would."""

    ctx: EvalContext
    segmenter: object | None = None  # the caller's own segmenter (tests), shipped to every task
    slots: int = 1 << 30  # everything is submitted at once: Ray queues the tasks by their CPUs

    def __post_init__(self) -> None:
        import ray

        settings = self.ctx.config.ray
        self._task = ray.remote(fly_one).options(
            num_cpus=settings.cpus_per_flight, max_retries=RETRIES, retry_exceptions=True
        )
        self._refs: list = []
        # Absolute paths: a task runs in a folder of Ray's, perhaps on another machine.
        config = self.ctx.config
        self._config = replace(
            config,
            out=config.out.resolve(),
            model=_resolved(config.model),
            law_calibrated=_resolved(config.law_calibrated),
        )
        self._fields = {name: folder.resolve() for name, folder in self.ctx.fields.items()}

    def submit(self, spec: FlightSpec) -> Future:
        ref = self._task.remote(spec, self._config, self._fields, self.ctx.fly, self.segmenter)
        self._refs.append(ref)
        future: Future = Future()
        ref.future().add_done_callback(lambda done: _settle(future, done))
        return future

    def shutdown(self, *, cancel: bool) -> None:
        """With `cancel`, interrupt the flights still running: each stops its simulator and companion."""
        if cancel:
            import ray

            for ref in self._refs:
                ray.cancel(ref)


def _resolved(path: Path | None) -> Path | None:
    return None if path is None else path.resolve()


def _settle(future: Future, done: Future) -> None:
    """Hand on a task's result, or the flight's own exception in place of Ray's wrapper around it."""
    from ray.exceptions import RayError, RayTaskError, TaskCancelledError

    try:
        future.set_result(done.result())
    except RayTaskError as exc:
        cause = exc.cause if isinstance(exc.cause, Exception) else None
        future.set_exception(cause or StageError("ray", str(exc).splitlines()[0]))
    except TaskCancelledError:
        future.set_exception(KeyboardInterrupt())
    except RayError as exc:  # the worker or its machine died, twice
        future.set_exception(
            StageError(
                "ray",
                str(exc).splitlines()[0] if str(exc) else type(exc).__name__,
                "see the Ray logs (/tmp/ray/session_latest/logs on the worker)",
            )
        )
    except Exception as exc:  # noqa: BLE001 - handed on to the runner, not swallowed
        future.set_exception(exc)
