"""Stitching speed (frames per second) and peak memory for a 1000-frame flight, with and without
registration.

Simulates a lawnmower flight over a synthetic 40 x 60 m field (frames rendered by the bridge's camera
emulator, logged by the companion's FlightLogWriter, geotags given 1.5 m of GNSS error as the bridge's
`--gps-noise` makes it), then stitches it in a fresh process, registered and not, and reports the frames per
second (PNG decoding and matching included), that process's peak resident memory and, registered, the
registration error against the true poses. The same field flown with 4x fewer frames shows that memory
follows the canvas, not the number of frames. Pin it to one core for a number that others can compare:

    taskset -c 1 .venv/bin/python benchmarks/bench_stitch.py [--frames 1000] [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

# Peak memory is this process's VmHWM (Linux): ru_maxrss would include the parent's, inherited across exec.
CHILD = """
import json, resource, sys, time
from pathlib import Path
import numpy as np
from ground_tools.register.registration import placement_errors_px
from ground_tools.frames import camera_of_log
from ground_tools.stitching.stitch import stitch_log
from companion.log.flight_log import read_flight_log
register = sys.argv[2] == "register"
t0 = time.perf_counter()
result = stitch_log(sys.argv[1], register=register, gnss_sigma_m=1.5)
dt = time.perf_counter() - t0
camera = camera_of_log(read_flight_log(sys.argv[1]).metadata)
errors = placement_errors_px(result.placements, camera, result.grid.crs)
reg = result.registration
status = Path("/proc/self/status")
hwm = [l for l in status.read_text().splitlines() if l.startswith("VmHWM")] if status.exists() else []
peak_mb = int(hwm[0].split()[1]) / 1024 if hwm else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
g = result.grid
print(json.dumps({"frames": result.frames_used, "seconds": dt, "peak_mb": peak_mb,
                  "canvas_px": [g.width, g.height], "canvas_mb": g.width * g.height * 7 / 2**20,
                  "error_px": [float(np.median(errors)), float(np.percentile(errors, 95))],
                  "stages_s": reg.seconds if reg else {}, "summary": reg.summary() if reg else ""}))
"""


def simulate(folder: Path, field_dir: Path, frames: int) -> Path:
    from ground_fixtures import degrade_geotags, lawnmower_poses, open_field, write_flight

    from mission.camera import CameraModel

    field = open_field(field_dir)
    camera = CameraModel()
    # The lawnmower path is lanes x field length long; pick the speed that gives `frames` frames.
    lanes = math.ceil((field.size_m[0] - camera.lane_spacing_m / 2) / camera.lane_spacing_m)
    speed = lanes * field.size_m[1] / frames
    poses = lawnmower_poses(field, camera, speed=speed)
    return degrade_geotags(
        write_flight(folder, field, speed=speed, blur=False, poses=poses), sigma_m=1.5, seed=3
    )


def stitch_in_child(log: Path, mode: str) -> dict:
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(log), mode], capture_output=True, text=True, check=True, cwd=ROOT
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--frames", type=int, default=1000)
    parser.add_argument("--keep", type=Path, default=None, help="keep (and reuse) the field and logs here")
    args = parser.parse_args()
    from mission.synth import write_synthetic_field

    work = args.keep or Path(tempfile.mkdtemp(prefix="bench-stitch-"))
    field_dir = work / "field"
    if not (field_dir / "field.json").exists():
        t0 = time.perf_counter()
        write_synthetic_field(field_dir, seed=1, size_m=(40.0, 60.0))
        print(f"field: 40 x 60 m synthetic (seed 1) in {time.perf_counter() - t0:.1f} s")
    results = {}
    for frames in (args.frames // 4, args.frames):
        log = work / f"log-{frames}"
        if not (log / "frames.jsonl").exists():
            t0 = time.perf_counter()
            simulate(log, field_dir, frames)
            print(f"simulated a {frames}-frame flight in {time.perf_counter() - t0:.1f} s")
        for mode in ("plain", "register"):
            results[frames, mode] = stitch_in_child(log, mode)
    for (_, mode), r in results.items():
        stages = ", ".join(f"{k} {v:.1f} s" for k, v in r["stages_s"].items())
        print(
            f"{mode:8s} {r['frames']:5d} frames: {r['frames'] / r['seconds']:6.1f} frames/s ({r['seconds']:.1f} s"
            f"{'; ' + stages if stages else ''}), peak memory {r['peak_mb']:.0f} MB (canvas {r['canvas_px'][0]} x "
            f"{r['canvas_px'][1]} px = {r['canvas_mb']:.0f} MB of RGB + distance buffers), error vs the true "
            f"poses median {r['error_px'][0]:.1f} px, p95 {r['error_px'][1]:.1f} px"
        )
    for mode in ("plain", "register"):
        small, large = results[args.frames // 4, mode], results[args.frames, mode]
        print(f"{mode}: 4x the frames, {large['peak_mb'] / small['peak_mb']:.2f}x the peak memory")
    if args.keep is None:
        import shutil

        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
