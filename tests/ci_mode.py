"""What the suite needs from the machine, and what its absence means: `.ci/run` sets CI=true and installs or
unpacks what the tests need (chromium, buildah, PX4 SITL, ArduCopter SITL), so there a missing part fails the test; on a
user's clone it skips, saying how to get the part."""

from __future__ import annotations

import os

import pytest

IN_CI = os.environ.get("CI", "").strip().lower() in ("1", "true", "yes")


def missing(reason: str) -> None:
    """Skip for `reason`, or fail under CI, where the part must be there."""
    if IN_CI:
        pytest.fail(f"{reason}; under CI=true this test must run, not skip")
    pytest.skip(reason)
