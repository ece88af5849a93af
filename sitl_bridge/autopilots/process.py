"""A SITL autopilot's process: started in a folder of its own with its output in a log there, ready once its
log says so, and never outliving `overfomo sitl` (stopped on exit, Ctrl-C or SIGTERM, and by the kernel when
its parent dies: PR_SET_PDEATHSIG)."""

from __future__ import annotations

import contextlib
import ctypes
import os
import re
import signal
import socket
import subprocess
import time
from collections.abc import Sequence
from pathlib import Path

from mission.errors import UserError

PR_SET_PDEATHSIG = 1  # linux/prctl.h
LOG_TAIL_LINES = 5


def _die_with_parent() -> None:  # in the child, between fork and exec
    os.setsid()  # its own session: a terminal's Ctrl-C reaches `overfomo sitl`, which then stops it
    with_libc = ctypes.CDLL(None, use_errno=True)
    with_libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


def check_ports_free(udp: Sequence[int] = (), tcp: Sequence[int] = ()) -> None:
    """A UserError naming the first local port an autopilot instance needs that something already holds."""
    for kind, ports in ((socket.SOCK_STREAM, tcp), (socket.SOCK_DGRAM, udp)):
        for port in ports:
            with socket.socket(socket.AF_INET, kind) as sock:
                if (
                    kind == socket.SOCK_STREAM
                ):  # a port left in TIME_WAIT by the last run is free to listen on
                    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
                try:
                    sock.bind(("127.0.0.1", port))
                except OSError:
                    name = "UDP" if kind == socket.SOCK_DGRAM else "TCP"
                    raise UserError(
                        f"{name} port {port} is already taken (another SITL or ground station?): stop it, "
                        "or choose another instance"
                    ) from None


class SitlProcess:
    """`argv` run in `workdir` (created), stdout and stderr to `workdir/log_name`."""

    def __init__(self, argv: Sequence[str], workdir: Path, *, env: dict[str, str], log_name: str, name: str):
        self.argv, self.workdir, self.env, self.name = list(argv), Path(workdir), env, name
        self.log_path = self.workdir / log_name
        self._proc: subprocess.Popen | None = None

    def start(self) -> SitlProcess:
        self.workdir.mkdir(parents=True, exist_ok=True)
        with open(self.log_path, "wb") as log:
            self._proc = subprocess.Popen(
                self.argv,
                cwd=self.workdir,
                env={**os.environ, **self.env},
                stdin=subprocess.DEVNULL,
                stdout=log,
                stderr=subprocess.STDOUT,
                preexec_fn=_die_with_parent,  # prctl must run in the child, before exec
            )
        return self

    @property
    def pid(self) -> int | None:
        return self._proc.pid if self._proc else None

    def running(self) -> bool:
        return self._proc is not None and self._proc.poll() is None

    def log_text(self) -> str:
        try:
            return self.log_path.read_text(errors="replace")
        except OSError:
            return ""

    def log_tail(self) -> str:
        lines = [line for line in self.log_text().splitlines() if line.strip()]
        return " | ".join(lines[-LOG_TAIL_LINES:]) or "(no output)"

    def wait_for_line(self, pattern: str, timeout_s: float) -> None:
        """Until its log holds `pattern` (a regex); a UserError if it exits first or is not there within
        timeout_s, once it is stopped. Interrupted (Ctrl-C while it boots), it is stopped too."""
        try:
            self._wait_for_line(re.compile(pattern), timeout_s)
        except BaseException:
            self.stop()
            raise

    def _wait_for_line(self, regex: re.Pattern, timeout_s: float) -> None:
        deadline = time.monotonic() + timeout_s
        while not regex.search(self.log_text()):
            if not self.running():
                code = self._proc.returncode if self._proc else None
                raise UserError(
                    f"{self.name} exited at start (exit {code}): {self.log_tail()} (log {self.log_path})"
                )
            if time.monotonic() > deadline:
                raise UserError(
                    f"{self.name} was not ready within {timeout_s:.0f} s: {self.log_tail()} (log {self.log_path})"
                )
            time.sleep(0.1)

    def stop(self, timeout_s: float = 10.0) -> int | None:
        """SIGTERM, then SIGKILL after timeout_s; its exit code (None if it never started)."""
        if self._proc is None:
            return None
        if self._proc.poll() is None:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(self._proc.pid, signal.SIGTERM)
            try:
                self._proc.wait(timeout_s)
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(self._proc.pid, signal.SIGKILL)
                self._proc.wait(timeout_s)
        return self._proc.returncode
