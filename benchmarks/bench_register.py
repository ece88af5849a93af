"""Registration speed: frames per second of registered and unregistered stitching of the same flight, their
ratio, and the registration stage alone, with the CPU model and the load average it ran under.

The flight is bench_stitch.py's (a lawnmower over a synthetic 40 x 60 m field, frames rendered by the
bridge's camera emulator, geotags given 1.5 m of GNSS error); both stitches run in this process, one after
the other, PNG decoding included. The registration's error against the true poses is printed too, with the
flight's mean offset taken out (no registration can see that without ground control), so a faster
registration that lost accuracy shows here. Pin it to one core for a number that others can compare:

    taskset -c 1 .venv/bin/python benchmarks/bench_register.py [--frames 250] [--keep DIR]
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests"))


def cpu_model() -> str:
    """The CPU's model name (Linux: /proc/cpuinfo), else what the platform says."""
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.exists():
        for line in cpuinfo.read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown CPU"


def relative_errors_px(placements, camera) -> tuple[float, float]:
    """Median and 95th percentile of the frames' errors against their true poses, the block's mean offset
    taken out first."""
    import numpy as np

    from ground_tools.register.registration import pose_error_px, true_pose
    from mission.geodesy import WGS84, raster_crs_for, transformer

    first = placements[0][0]
    to_crs = transformer(WGS84, raster_crs_for(first["lat"], first["lon"]))
    pairs = [(pose, true_pose(record, camera, to_crs)) for record, pose in placements]
    mean = np.mean([(p.east - t.east, p.north - t.north) for p, t in pairs], axis=0)
    errors = [
        pose_error_px(
            replace(p, east=p.east - mean[0], north=p.north - mean[1]), t, camera.width_px, camera.height_px
        )
        for p, t in pairs
    ]
    return float(np.median(errors)), float(np.percentile(errors, 95))


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--frames", type=int, default=250, help="about this many frames (default 250)")
    parser.add_argument("--keep", type=Path, default=None, help="keep (and reuse) the field and log here")
    args = parser.parse_args()
    if args.frames < 20:
        parser.error("--frames must be at least 20")
    from bench_stitch import simulate

    from companion.log.flight_log import read_flight_log
    from ground_tools.frames import camera_of_log
    from ground_tools.stitching.stitch import stitch_log
    from mission.synth import write_synthetic_field

    work = args.keep or Path(tempfile.mkdtemp(prefix="bench-register-"))
    field_dir, log = work / "field", work / f"log-{args.frames}"
    if not (field_dir / "field.json").exists():
        write_synthetic_field(field_dir, seed=1, size_m=(40.0, 60.0))
    if not (log / "frames.jsonl").exists():
        simulate(log, field_dir, args.frames)
    for frame in (log / "frames").iterdir():
        frame.read_bytes()  # into the page cache, so the first run does not pay the disk for both
    load_before = os.getloadavg()[0]
    # Wall time, and this process's CPU time: on a shared machine the wall clock also counts the others.
    c0, t0 = time.process_time(), time.perf_counter()
    plain = stitch_log(log, register=False)
    c1, t1 = time.process_time(), time.perf_counter()
    registered = stitch_log(log, gnss_sigma_m=1.5)
    c2, t2 = time.process_time(), time.perf_counter()
    load_after = os.getloadavg()[0]
    reg = registered.registration
    if reg.skipped:
        raise SystemExit(f"nothing to measure: {reg.summary()}")
    frames = registered.frames_used
    plain_fps, registered_fps = plain.frames_used / (t1 - t0), frames / (t2 - t1)
    plain_per_cpu, registered_per_cpu = plain.frames_used / (c1 - c0), frames / (c2 - c1)
    register_s = sum(reg.seconds.values())
    stages = ", ".join(f"{name} {seconds:.1f} s" for name, seconds in reg.seconds.items())
    print(
        f"CPU: {cpu_model()} ({os.cpu_count()} logical cores; load average {load_before:.1f} -> {load_after:.1f})"
    )
    print(f"flight: {frames} frames, 1.5 m GNSS error; {reg.summary()}")
    print(f"unregistered stitch: {plain_fps:6.1f} frames/s ({t1 - t0:.1f} s; {plain_per_cpu:.1f} per CPU s)")
    print(
        f"registered stitch:   {registered_fps:6.1f} frames/s ({t2 - t1:.1f} s; {registered_per_cpu:.1f} per CPU s)"
    )
    extra_cpu = (c2 - c1) - (c1 - c0)
    print(
        f"registration alone:  {frames / register_s:6.1f} frames/s ({register_s:.1f} s: {stages}; "
        f"{frames / extra_cpu:.1f} per CPU s, from the two stitches' difference)"
    )
    print(
        f"ratio registered / unregistered stitch: {registered_fps / plain_fps:.2f} "
        f"(CPU time: {registered_per_cpu / plain_per_cpu:.2f})"
    )
    camera = camera_of_log(read_flight_log(log).metadata)
    before = relative_errors_px(plain.placements, camera)
    after = relative_errors_px(registered.placements, camera)
    print(
        f"error vs the true poses, the mean offset taken out (median, p95): geotags {before[0]:.1f}, "
        f"{before[1]:.1f} px; registered {after[0]:.2f}, {after[1]:.2f} px"
    )
    if args.keep is None:
        import shutil

        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
