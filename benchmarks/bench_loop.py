"""Loop latency of the companion: frame received -> DO_CHANGE_SPEED acknowledged, p50 and p99.

Flies a small synthetic field with `overfomo fly`'s app against `overfomo sitl --lockstep` (a separate
process, as a real autopilot would be) and reads the numbers back from the flight log:

    command latency   frame received -> speed command acknowledged (frames that sent one)
    ack               DO_CHANGE_SPEED sent -> COMMAND_ACK
    loop              frame received -> frame fully handled (command acked, frame acked)
    inference         segmentation + cr / cl

    .venv/bin/python benchmarks/bench_loop.py [--model M.onnx] [--size 12x16] [--seed 7]

The model is the shipped default if there is one, else a 1x1-convolution excess-green stand-in (the
latency of a real model adds to `inference`, which the loop runs in its own thread).
"""

from __future__ import annotations

import argparse
import asyncio
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from benchmarks._sitl import lockstep_bridge  # noqa: E402
from companion.flight.app import FlyConfig, fly  # noqa: E402
from companion.log.flight_log import read_flight_log  # noqa: E402
from companion.perception.segmenter import DEFAULT_MODEL  # noqa: E402
from ground_tools.training.export import write_excess_green_model  # noqa: E402
from mission.synth import write_synthetic_field  # noqa: E402


def percentiles(values: list[float]) -> str:
    if not values:
        return "n/a"
    arr = np.asarray(values, dtype=float)
    return (
        f"p50 {np.percentile(arr, 50):7.1f} ms   p99 {np.percentile(arr, 99):7.1f} ms   "
        f"max {arr.max():7.1f} ms   (n = {arr.size})"
    )


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--model", type=Path, help="ONNX model (default: the shipped one, else a stand-in)")
    parser.add_argument("--size", default="20x30", help="field width x height in metres (default 20x30)")
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()
    width, height = (float(v) for v in args.size.split("x"))

    with tempfile.TemporaryDirectory(prefix="bench-loop-") as tmp:
        tmp = Path(tmp)
        model = args.model or (
            DEFAULT_MODEL if DEFAULT_MODEL.is_file() else write_excess_green_model(tmp / "exg.onnx")
        )
        field = write_synthetic_field(tmp / "field", seed=args.seed, size_m=(width, height))
        with lockstep_bridge(field) as bridge:
            config = FlyConfig(
                connect=bridge.connect,
                camera=bridge.camera,
                field=field,
                model=model,
                log_dir=tmp / "log",
                auto_start=True,
                progress=False,
            )
            started = time.monotonic()
            result = asyncio.run(asyncio.wait_for(fly(config), 300))
            wall = time.monotonic() - started
        log = read_flight_log(tmp / "log")

    frames = log.frames
    sent = [f for f in frames if f.get("sent")]
    print(f"bench_loop: {args.size} m field, model {Path(model).name}, lockstep SITL (separate process)")
    print(f"  flight: {result.outcome}; {len(frames)} frames, {len(sent)} speed commands, {wall:.1f} s wall")
    print(
        f"  command latency (frame received -> DO_CHANGE_SPEED acked): "
        f"{percentiles([f['command_latency_ms'] for f in sent])}"
    )
    print(
        f"  ack (DO_CHANGE_SPEED -> COMMAND_ACK):                    {percentiles([f['ack_ms'] for f in sent])}"
    )
    print(
        f"  loop (frame received -> frame handled):                  "
        f"{percentiles([f['latency_ms'] for f in frames])}"
    )
    print(
        f"  inference:                                               {percentiles([f['infer_ms'] for f in frames])}"
    )
    print(
        f"  waiting for the frame's pose telemetry:                  "
        f"{percentiles([f['geotag_wait_ms'] for f in frames])}"
    )
    return 0 if result.exit_code == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
