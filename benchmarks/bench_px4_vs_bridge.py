"""The built-in vehicle measured against real PX4: the same survey flown by the companion at constant speed on
both, compared by survey flight time and mean ground speed (vehicle time, so the host's speed does not
enter; the issue's bar: within 5 % and 0.3 m/s).

The built-in vehicle flies in lockstep (`overfomo sitl --lockstep`); PX4 is PX4 SITL with SIH
(`overfomo sitl --autopilot px4-sih`, speed factor `--speed-factor`). Each flight is `overfomo fly
--law constant` over a synthetic field, planned on board as a user's flight is; the excess-green stand-in
model keeps inference out of the way. Needs $OVERFOMO_PX4_SITL (or --px4-sitl).

    .venv/bin/python benchmarks/bench_px4_vs_bridge.py [--size 30x40] [--speeds 3,6] [--speed-factor 2]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from benchmarks._sitl import lockstep_bridge  # noqa: E402
from benchmarks.bench_live_view import cpu_name  # noqa: E402
from companion.log.flight_log import read_flight_log  # noqa: E402
from ground_tools.scoring.mosaic_score import flight_summary  # noqa: E402
from ground_tools.training.export import write_excess_green_model  # noqa: E402
from mission.synth import write_synthetic_field  # noqa: E402

FLY_TIMEOUT_S = 900.0


def fly(field: Path, model: Path, log: Path, speed: float, connect: str, camera: str) -> dict:
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "overfomo",
            "fly",
            "--field",
            str(field),
            "--model",
            str(model),
            "--law",
            "constant",
            "--nominal",
            f"{speed:g}",
            "--auto-start",
            "--no-progress",
            "--log",
            str(log),
            "--connect",
            connect,
            "--camera",
            camera,
        ],
        capture_output=True,
        text=True,
        timeout=FLY_TIMEOUT_S,
        check=False,
    )
    if done.returncode != 0:
        raise SystemExit(f"bench_px4_vs_bridge: the flight at {speed} m/s failed: {done.stderr[-800:]}")
    flight = read_flight_log(log)
    summary = flight_summary(flight)
    times = {e["kind"]: e["t"] for e in reversed(flight.events) if e.get("t") is not None}
    # the survey proper: from the first waypoint reached (the climb and the way to it before)
    summary["to_first_waypoint_s"] = times["survey"] - times["mission_start"]
    return summary


def fly_px4(
    field: Path, model: Path, log: Path, speed: float, px4_sitl: str, factor: float, work: Path
) -> dict:
    sitl = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "overfomo",
            "sitl",
            "--field",
            str(field),
            "--autopilot",
            "px4-sih",
            "--px4-sitl",
            px4_sitl,
            "--speedup",
            f"{factor:g}",
            "--px4-workdir",
            str(work),
            "--exit-on-landed",
        ],
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        line = sitl.stderr.readline()
        if not line.startswith("sitl ready"):
            raise SystemExit(
                f"bench_px4_vs_bridge: PX4 SITL did not start: {line}{sitl.stderr.read()[-800:]}"
            )
        return fly(field, model, log, speed, "udpin://0.0.0.0:14540", "tcp://127.0.0.1:5600")
    finally:
        sitl.terminate()
        sitl.wait(30)


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--size", default="30x40", help="synthetic field, WIDTHxHEIGHT metres (default 30x40)"
    )
    parser.add_argument("--seed", type=int, default=15)
    parser.add_argument("--speeds", default="3,6", help="nominal speeds, m/s (default 3,6)")
    parser.add_argument("--speed-factor", type=float, default=2.0, help="PX4_SIM_SPEED_FACTOR (default 2)")
    parser.add_argument(
        "--px4-sitl", default=os.environ.get("OVERFOMO_PX4_SITL"), help="default $OVERFOMO_PX4_SITL"
    )
    parser.add_argument("--keep", metavar="DIR", help="write the fields and flight logs here and keep them")
    parser.add_argument(
        "--builtin-param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a parameter of the built-in vehicle (repeatable), e.g. SIH_KDV=0.4 to try a drag",
    )
    args = parser.parse_args()
    if not args.px4_sitl:
        parser.error("no PX4 SITL: pass --px4-sitl DIR or set OVERFOMO_PX4_SITL")
    try:
        width, height = (float(v) for v in args.size.split("x"))
        speeds = [float(v) for v in args.speeds.split(",")]
    except ValueError:
        parser.error("--size is WIDTHxHEIGHT and --speeds a comma-separated list of numbers")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench-px4-") as tmp:
        tmp = Path(args.keep) if args.keep else Path(tmp)
        field = write_synthetic_field(tmp / "field", seed=args.seed, size_m=(width, height))
        model = write_excess_green_model(tmp / "exg.onnx")
        for speed in speeds:
            params = tuple(f for p in args.builtin_param for f in ("--param", p))
            with lockstep_bridge(field, params) as bridge:
                builtin = fly(field, model, tmp / f"builtin-{speed:g}", speed, bridge.connect, bridge.camera)
            px4 = fly_px4(
                field,
                model,
                tmp / f"px4-{speed:g}",
                speed,
                args.px4_sitl,
                args.speed_factor,
                tmp / f"px4-work-{speed:g}",
            )
            rows.append((speed, builtin, px4))
            print(
                f"  {speed:g} m/s: built-in {builtin['flight_time_s']:.1f} s, PX4 {px4['flight_time_s']:.1f} s",
                flush=True,
            )
    print(
        f"bench_px4_vs_bridge: {args.size} m synthetic field (seed {args.seed}), constant speed, PX4 SIH at speed factor {args.speed_factor:g}; {cpu_name()}"
    )
    print(f"  {'':8} {'flight time (s)':^26} {'to the 1st waypoint (s)':^26} {'mean ground speed (m/s)':^26}")
    header = f"{'built-in':>9} {'PX4':>7} {'diff':>8}"
    print(f"  {'nominal':>8} {header} {header} {header}")
    for speed, builtin, px4 in rows:
        cells = []
        for key, digits in (("flight_time_s", 1), ("to_first_waypoint_s", 1), ("mean_speed_mps", 2)):
            b, x = builtin[key], px4[key]
            cells.append(f"{b:>9.{digits}f} {x:>7.{digits}f} {b - x:>+8.{digits}f}")
        print(f"  {speed:>8g} {' '.join(cells)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
