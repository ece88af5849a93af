"""Hostile input against a running bridge (scripts/fuzz_bridge.py, bounded): random bytes, truncated and
bit-flipped frames, well-formed messages with hostile values on the MAVLink port, garbage, bad acks and
resets on the camera port; no crash, no hang, memory bounded, and a normal pymavlink flight afterwards."""

from __future__ import annotations

import importlib.util
import json
import random
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from sitl_fixtures import write_field

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "fuzz_bridge.py"


def load_fuzz_script():
    spec = importlib.util.spec_from_file_location("fuzz_bridge", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_only_sends_the_chosen_kinds():
    fuzz = load_fuzz_script()
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as target:
        target.bind(("127.0.0.1", 0))
        target.settimeout(2.0)
        fuzzer = fuzz.Fuzzer(
            target.getsockname()[1], ("127.0.0.1", 9), random.Random(1), ("random", "hostile")
        )
        for _ in range(200):
            fuzzer.one()
        assert set(fuzzer.counts) == {"random bytes", "hostile message"}
        assert sum(fuzzer.counts.values()) == 200 and min(fuzzer.counts.values()) > 20
        assert target.recv(65535)  # they went to the MAVLink port


@pytest.mark.parametrize("bad", [["--rss-every", "-1"], ["--inputs", "0"], ["--only", "nothing"]])
def test_bad_options_are_refused_before_a_bridge_starts(tmp_path, bad):
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "--field", str(tmp_path), *bad],
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert done.returncode == 2
    assert "Traceback" not in done.stderr and "error:" in done.stderr.strip().splitlines()[-1]


@pytest.mark.slow
def test_the_bridge_survives_the_fuzz_and_flies_afterwards(tmp_path):
    field = write_field(tmp_path / "field", size_m=(14.0, 18.0))
    out = tmp_path / "fuzz.json"
    done = subprocess.run(
        [
            sys.executable,
            str(SCRIPT),
            "--field",
            str(field),
            "--inputs",
            "2500",
            "--seed",
            "3",
            "--speedup",
            "20",
            "--rss-every",
            "500",
            "--json",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=58,
    )
    figures = json.loads(out.read_text())
    assert done.returncode == 0, (figures, done.stderr[-2000:])
    assert figures["inputs"] == 2500 and figures["probes"] >= 5
    assert figures["crashes"] == 0 and figures["hangs"] == 0
    assert figures["bridge_tracebacks"] == 0  # nothing reached the catch-all handlers either
    # Bounded: within 40 MB of what a flight had in use before the fuzz, after it and after the flight. The
    # growth is glibc keeping freed camera write buffers (a plateau: 40,000 inputs grew it 30 MiB, nothing
    # over the last 18,000; see docs/sitl_bridge.md), not state kept per input.
    curve = figures["rss_curve"]
    assert [n for n, _ in curve] == [0, 500, 1000, 1500, 2000, 2500] and curve[0][1] == figures[
        "rss_before_kb"
    ]
    assert figures["rss_after_kb"] - figures["rss_before_kb"] < 40_000
    assert figures["rss_end_kb"] - figures["rss_before_kb"] < 40_000
    assert figures["flight_ok"], figures["flight"]
    kinds = figures["by_kind"]
    assert all(
        kinds.get(kind, 0) > 100
        for kind in ("random bytes", "truncated frame", "bit-flipped frame", "hostile message")
    )
    assert sum(v for k, v in kinds.items() if k.startswith("camera")) > 100
