"""A real MAVProxy process as a crew's ground station, driven through its stdin (tests of a mission the ground
station owns, on the bridge and on PX4 SITL)."""

from __future__ import annotations

import os
import queue
import re
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

MAVPROXY = shutil.which("mavproxy.py", path=str(Path(sys.executable).parent)) or shutil.which("mavproxy.py")


class MavProxy:
    """A real MAVProxy process on the bridge's GCS link, driven through its stdin; every output line kept."""

    def __init__(self, master: str, cwd: Path):
        if MAVPROXY is None:
            pytest.fail("mavproxy.py is not installed: `pip install -e .[dev]` installs MAVProxy")
        self.proc = subprocess.Popen(
            [MAVPROXY, f"--master={master}"],
            cwd=cwd,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            bufsize=1,
            env={**os.environ, "MAVLINK20": "1"},
        )
        self.lines: list[str] = []
        self._new: queue.Queue = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.proc.stdout:
            self.lines.append(line.rstrip())
            self._new.put(line.rstrip())

    def send(self, command: str) -> None:
        self.proc.stdin.write(command + "\n")
        self.proc.stdin.flush()

    def wait_for(self, pattern: str, timeout: float) -> re.Match:
        regex = re.compile(pattern)
        for line in self.lines:
            if (match := regex.search(line)) is not None:
                return match
        deadline = time.monotonic() + timeout
        while (left := deadline - time.monotonic()) > 0:
            try:
                line = self._new.get(timeout=left)
            except queue.Empty:
                break
            if (match := regex.search(line)) is not None:
                return match
        raise AssertionError(
            f"MAVProxy never printed /{pattern}/ within {timeout} s:\n" + "\n".join(self.lines[-40:])
        )

    def close(self) -> None:
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(5)
