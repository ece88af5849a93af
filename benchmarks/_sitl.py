"""The benchmarks' lockstep bridge: `overfomo sitl --lockstep` on a field, in its own process (as a real
autopilot would be), on free local ports; `with lockstep_bridge(field) as bridge:` then fly against
`bridge.connect` and `bridge.camera`."""

from __future__ import annotations

import contextlib
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
READY_S = 30.0  # how long the bridge may take to say "sitl ready"
STOP_S = 10.0  # how long it may take to exit once terminated
READY_POLL_S = 0.05


def free_port(kind: int = socket.SOCK_DGRAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass(frozen=True)
class Bridge:
    process: subprocess.Popen
    connect: str  # the companion's MAVLink address
    camera: str  # the frame stream


@contextlib.contextmanager
def lockstep_bridge(field: Path, extra_args: tuple[str, ...] = ()) -> Iterator[Bridge]:
    """A started bridge (it has said "sitl ready"), stopped on leaving; SystemExit if it does not start.
    `extra_args`: more `overfomo sitl` flags (e.g. --param NAME=VALUE)."""
    mavlink_port, camera_port = free_port(), free_port(socket.SOCK_STREAM)
    # Its log goes to a file, not a pipe: nobody reads it after the start, and a full pipe would block it.
    with tempfile.TemporaryFile("w+", encoding="utf-8") as stderr:
        process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "overfomo",
                "sitl",
                "--field",
                str(field),
                "--lockstep",
                "--mavlink",
                f"udpout://127.0.0.1:{mavlink_port}",
                "--camera",
                f"tcp://127.0.0.1:{camera_port}",
                *extra_args,
            ],
            cwd=REPO,
            stdout=subprocess.DEVNULL,
            stderr=stderr,
        )
        try:
            _wait_ready(process, stderr)
            yield Bridge(process, f"udpin://127.0.0.1:{mavlink_port}", f"tcp://127.0.0.1:{camera_port}")
        finally:
            process.terminate()
            try:
                process.wait(STOP_S)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait(STOP_S)


def _wait_ready(process: subprocess.Popen, stderr) -> None:
    deadline = time.monotonic() + READY_S
    while time.monotonic() < deadline and process.poll() is None:
        stderr.seek(0)
        if "sitl ready" in stderr.read():
            return
        time.sleep(READY_POLL_S)
    stderr.seek(0)
    lines = stderr.read().strip().splitlines() or [f"exit code {process.poll()}"]
    raise SystemExit(f"the bridge did not start: {lines[-1]}")
