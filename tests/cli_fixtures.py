"""The `overfomo` command as a user runs it: a subprocess of this interpreter (imported by the CLI tests)."""

from __future__ import annotations

import subprocess
import sys


def run_cli(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    """Run `python -m overfomo ARGS`; the result holds the exit code, stdout and stderr as text. The timeout
    only bounds a hang: under `pytest -n 2` on two loaded cores a stitch or score takes minutes."""
    return subprocess.run(
        [sys.executable, "-m", "overfomo", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )
