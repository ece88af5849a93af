"""The `overfomo` command as a user runs it: a subprocess of this interpreter (imported by the CLI tests)."""

from __future__ import annotations

import os
import subprocess
import sys


def run_cli(*args: str, timeout: float = 300, unset: tuple[str, ...] = ()) -> subprocess.CompletedProcess:
    """Run `python -m overfomo ARGS` (without the environment variables `unset`); the result holds the exit
    code, stdout and stderr as text. The timeout only bounds a hang: under `pytest -n 2` on two loaded cores a
    stitch or score takes minutes."""
    env = {name: value for name, value in os.environ.items() if name not in unset}
    return subprocess.run(
        [sys.executable, "-m", "overfomo", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
        env=env,
    )


def one_line_error(done: subprocess.CompletedProcess, message: str) -> None:
    """A command refused bad input as the project does: exit 2, one line on stderr holding `message`."""
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2, done.stderr
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in done.stderr, done.stderr
