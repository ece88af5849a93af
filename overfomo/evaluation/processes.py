"""The evaluation's child processes: `overfomo` commands run with this interpreter, one SITL flight as two
processes (`overfomo sitl` + `overfomo fly`: the built-in vehicle in lockstep, or PX4 SITL), free ports and PX4
instances for parallel flights, and how they fail.

Failure kinds: `UserError` (mission.errors) is bad input, found before any work; `StageError` is a stage
that ran and failed (a flight that crashed, a simulator that never became ready), with advice. The runner
records a StageError against its flight and carries on with the others; the command exits 1 at the end.
"""

from __future__ import annotations

import logging
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

log = logging.getLogger(__name__)

READY_LINE = "sitl ready"


class StageError(Exception):
    """A stage that ran and failed. `advice` says what to try."""

    def __init__(self, stage: str, message: str, advice: str = ""):
        super().__init__(f"{stage}: {message}" + (f" ({advice})" if advice else ""))
        self.stage = stage
        self.message = message
        self.advice = advice

    def __reduce__(self):  # pickled whole (a Ray task's failure travels to the driver)
        return (type(self), (self.stage, self.message, self.advice))


def advice_for_exit(code: int | None) -> str:
    """Turn a child's exit status into advice, as OpenDroneMap does for its stages."""
    if code is None:
        return "it did not exit in time; raise --flight-timeout or check the logs"
    if code in (137, -signal.SIGKILL):
        return "killed, most likely out of memory: run fewer flights at once (--jobs 1)"
    if code in (143, -signal.SIGTERM):
        return "terminated from outside"
    if code == 130 or code == -signal.SIGINT:
        return "interrupted"
    if code == 2:
        return "it refused its input; its log has the one-line reason"
    if code == 1:
        return "an internal error; rerun that command with --debug for the traceback"
    return f"exit status {code}"


class PortAllocator:
    """Free loopback ports, never the same one twice in this process (parallel flights)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._given: set[int] = set()

    def take(self, kind: int) -> int:
        with self._lock:
            for _ in range(100):
                with socket.socket(socket.AF_INET, kind) as sock:
                    sock.bind(("127.0.0.1", 0))
                    port = sock.getsockname()[1]
                if port not in self._given:
                    self._given.add(port)
                    return port
        raise StageError("ports", "no free port found")

    def udp(self) -> int:
        return self.take(socket.SOCK_DGRAM)

    def tcp(self) -> int:
        return self.take(socket.SOCK_STREAM)


class InstancePool:
    """SITL instance numbers (PX4's `-i N`, ArduCopter's `-I N`: they move the ports) for flights side by side: each flight
    takes the lowest one that no other flight holds and `usable` accepts (its ports free on this machine),
    and gives it back when it ends."""

    def __init__(self, size: int, usable: Callable[[int], bool] = lambda instance: True) -> None:
        self._lock = threading.Lock()
        self._free = list(range(size))
        self._usable = usable

    @contextmanager
    def take(self) -> Iterator[int]:
        with self._lock:
            instance = next((i for i in self._free if self._usable(i)), None)
            if instance is None:
                raise StageError(
                    "sitl",
                    "no SITL instance free: each one's ports are taken",
                    "stop the other SITL or ground station, or run fewer flights at once (--jobs)",
                )
            self._free.remove(instance)
        try:
            yield instance
        finally:
            with self._lock:
                self._free = sorted([*self._free, instance])


def overfomo_command(*args: str) -> list[str]:
    """The command line that runs `overfomo ARGS` with this interpreter (works without the entry point)."""
    return [sys.executable, "-m", "overfomo", *args]


def run_child(stage: str, cmd: list[str], log_file: Path, timeout_s: float) -> None:
    """Run one `overfomo` command to completion, its output in `log_file`; a failure is a StageError."""
    log_file.parent.mkdir(parents=True, exist_ok=True)
    with open(log_file, "w") as out:
        out.write(" ".join(cmd) + "\n")
        out.flush()
        try:
            proc = subprocess.run(
                cmd,
                stdout=out,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                timeout=timeout_s,
                check=False,
            )
        except subprocess.TimeoutExpired:
            raise StageError(stage, f"took longer than {timeout_s:.0f} s", f"see {log_file}") from None
    if proc.returncode != 0:
        lines = [ln for ln in log_file.read_text(errors="replace").splitlines() if ln.strip()]
        raise StageError(
            stage,
            f"exited with {proc.returncode}: {lines[-1] if lines else ''}",
            advice_for_exit(proc.returncode) + f"; see {log_file}",
        )


def _spawn(cmd: list[str], out, env: dict) -> subprocess.Popen:
    """Start a child in its own process group (so `_stop_group` can end it and its children), its command
    line first in its log, then its output."""
    out.write(" ".join(cmd) + "\n")
    out.flush()
    return subprocess.Popen(
        cmd, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env, start_new_session=True
    )


def _stop_group(proc: subprocess.Popen, *, grace_s: float = 5.0) -> None:
    """Stop a child we started, and its children: SIGINT, then SIGTERM, then SIGKILL."""
    if proc.poll() is not None:
        return
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=grace_s)
            return
        except subprocess.TimeoutExpired:
            continue


@dataclass(frozen=True, kw_only=True)
class RealVehicle:
    """A flight's vehicle when it is a real autopilot's SITL (`overfomo sitl --autopilot px4-sih |
    ardupilot-sitl`) instead of the built-in one: it sends its MAVLink to 14540 + instance, where the
    companion listens."""

    autopilot: str  # px4-sih | ardupilot-sitl
    sitl_dir: Path  # PX4's bin/px4 and etc/, or ArduCopter's arducopter and copter.parm
    instance: int = 0
    # PX4_SIM_SPEED_FACTOR or ArduCopter's --speedup: neither waits for the companion
    speed_factor: float = 1.0

    @property
    def api_port(self) -> int:
        from sitl_bridge.autopilots.ardupilot import ArduPilotPorts
        from sitl_bridge.autopilots.px4 import Px4Ports

        ports = Px4Ports if self.autopilot == "px4-sih" else ArduPilotPorts
        return ports(self.instance).api_remote

    @property
    def dir_flag(self) -> str:
        return "--px4-sitl" if self.autopilot == "px4-sih" else "--ardupilot-sitl"


@dataclass(kw_only=True)
class SitlFlight:
    """One simulated flight and the companion over loopback, on its own ports: the built-in vehicle in
    lockstep, or a real autopilot's SITL (`real`) in its own time."""

    field_dir: Path
    log_dir: Path  # written through LOG.partial, renamed when the flight ended well
    work_dir: Path  # where sitl.log and fly.log go
    law: str  # overfomo | constant | oracle
    nominal: float
    q: float
    mission: Path | None = None  # None: the companion plans the field itself
    law_config: Path | None = None
    model: Path | None = None
    blur: bool = True
    extra_sitl_args: list[str] = field(default_factory=list)
    oracle_field: Path | None = None  # law "oracle": the field whose labels it reads (evaluation only)
    gps_noise_m: float = 0.0  # the simulated GNSS error (`overfomo sitl --gps-noise`); 0: exact geotags
    seed: int = 0  # of the GNSS noise (and the gusts)
    real: RealVehicle | None = None  # None: the built-in vehicle
    ready_timeout_s: float = 90.0
    flight_timeout_s: float = 1800.0

    @property
    def autopilot_workdir(self) -> Path:
        return self.work_dir / (
            "px4" if self.real is None or self.real.autopilot == "px4-sih" else "ardupilot"
        )

    def vehicle_args(self, mavlink_port: int) -> tuple[list[str], int]:
        """`overfomo sitl`'s vehicle flags, and the UDP port the companion listens on."""
        if self.real is None:
            return ["--lockstep", "--mavlink", f"udpout://127.0.0.1:{mavlink_port}"], mavlink_port
        return [
            "--autopilot",
            self.real.autopilot,
            self.real.dir_flag,
            str(self.real.sitl_dir),
            "--instance",
            str(self.real.instance),
            "--autopilot-workdir",
            str(self.autopilot_workdir),
            "--speedup",
            f"{self.real.speed_factor:g}",
        ], self.real.api_port

    def commands(self, mavlink_port: int, camera_port: int, partial: Path) -> tuple[list[str], list[str]]:
        vehicle, listen_port = self.vehicle_args(mavlink_port)
        sitl = overfomo_command(
            "sitl",
            "--field",
            str(self.field_dir),
            *vehicle,
            "--camera",
            f"tcp://127.0.0.1:{camera_port}",
            "--exit-on-landed",
            *([] if self.blur else ["--no-blur"]),
            *(
                ["--gps-noise", f"{self.gps_noise_m:g}", "--seed", str(self.seed)]
                if self.gps_noise_m > 0
                else []
            ),
            *self.extra_sitl_args,
        )
        fly = overfomo_command(
            "fly",
            "--connect",
            f"udpin://0.0.0.0:{listen_port}",
            "--camera",
            f"tcp://127.0.0.1:{camera_port}",
            *(["--mission", str(self.mission)] if self.mission else ["--field", str(self.field_dir)]),
            "--law",
            self.law,
            "--nominal",
            f"{self.nominal:g}",
            "--q",
            f"{self.q:g}",
            "--log",
            str(partial),
            "--auto-start",
            "--no-progress",
        )
        if self.law_config is not None:
            fly += ["--law-config", str(self.law_config)]
        if self.oracle_field is not None:
            fly += ["--oracle-field", str(self.oracle_field)]
        if self.model is not None:
            fly += ["--model", str(self.model)]
        return sitl, fly

    def run(
        self,
        ports: PortAllocator,
        *,
        stop: threading.Event | None = None,
        on_frames: Callable[[int], None] | None = None,
    ) -> Path:
        """Fly; returns the log folder. Raises StageError on any failure (both processes are stopped)."""
        stop = stop or threading.Event()
        self.work_dir.mkdir(parents=True, exist_ok=True)
        partial = self.log_dir.with_name(self.log_dir.name + ".partial")
        shutil.rmtree(partial, ignore_errors=True)  # a previous, interrupted try of this flight
        if self.real is not None:
            shutil.rmtree(self.autopilot_workdir, ignore_errors=True)  # it boots only in an empty folder
        sitl_cmd, fly_cmd = self.commands(ports.udp(), ports.tcp(), partial)
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        sitl_log, fly_log = self.work_dir / "sitl.log", self.work_dir / "fly.log"
        with open(sitl_log, "w") as sitl_out, open(fly_log, "w") as fly_out:
            sitl = _spawn(sitl_cmd, sitl_out, env)
            fly = None
            try:
                self._wait_ready(sitl, sitl_log, stop)
                fly = _spawn(fly_cmd, fly_out, env)
                code = self._wait_flight(fly, sitl, partial, stop, on_frames)
                if code != 0:
                    raise StageError(
                        "fly",
                        f"the companion exited with {code}: {_tail(fly_log)}",
                        advice_for_exit(code) + f"; see {fly_log}",
                    )
                try:  # the bridge exits by itself once landed
                    sitl.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    pass
            finally:
                if fly is not None:
                    _stop_group(fly)
                _stop_group(sitl)
        if not (partial / "frames.jsonl").exists():
            raise StageError("fly", f"the companion wrote no flight log ({_tail(fly_log)})", f"see {fly_log}")
        shutil.rmtree(self.log_dir, ignore_errors=True)
        os.replace(partial, self.log_dir)
        return self.log_dir

    def _wait_ready(self, sitl: subprocess.Popen, sitl_log: Path, stop: threading.Event) -> None:
        deadline = time.monotonic() + self.ready_timeout_s
        while time.monotonic() < deadline:
            if stop.is_set():
                raise KeyboardInterrupt
            if READY_LINE in sitl_log.read_text(errors="replace"):
                return
            if sitl.poll() is not None:
                raise StageError(
                    "sitl",
                    f"the simulator exited with {sitl.returncode}: {_tail(sitl_log)}",
                    advice_for_exit(sitl.returncode) + f"; see {sitl_log}",
                )
            time.sleep(0.1)
        raise StageError(
            "sitl", f"the simulator was not ready after {self.ready_timeout_s:.0f} s", f"see {sitl_log}"
        )

    def _wait_flight(self, fly, sitl, partial: Path, stop: threading.Event, on_frames) -> int | None:
        deadline = time.monotonic() + self.flight_timeout_s
        frames_file = partial / "frames.jsonl"
        while time.monotonic() < deadline:
            if stop.is_set():
                raise KeyboardInterrupt
            code = fly.poll()
            if on_frames is not None and frames_file.exists():
                with open(frames_file, "rb") as fh:
                    on_frames(sum(1 for _ in fh))
            if code is not None:
                return code
            if sitl.poll() is not None and fly.poll() is None:
                # The bridge is gone (exit 0: landed, as asked) before the companion finished: give the
                # companion time to notice and close its log.
                try:
                    # (the companion may first wait out its link-loss timeout, 120 s by default)
                    return fly.wait(timeout=150 if sitl.returncode == 0 else 30)
                except subprocess.TimeoutExpired:
                    what = "landed" if sitl.returncode == 0 else f"exited with {sitl.returncode} mid-flight"
                    raise StageError(
                        "fly",
                        f"the simulator {what} but the companion did not finish",
                        advice_for_exit(sitl.returncode) + "; see fly.log",
                    ) from None
            time.sleep(0.25)
        raise StageError(
            "fly", f"the flight took longer than {self.flight_timeout_s:.0f} s", advice_for_exit(None)
        )


def _tail(path: Path, lines: int = 1) -> str:
    try:
        text = [line for line in path.read_text(errors="replace").splitlines() if line.strip()]
    except OSError:
        return "(no output)"
    return " | ".join(text[-lines:]) if text else "(no output)"
