"""The registration table of docs/ground_tools.md: each simulated flight of some evaluation folders stitched
three ways (the geotags as they are, registered, registered and tied to the ground by the ground control
points the evaluation marked from the flight's truth), each placement measured against the true poses and
each mosaic scored against the field with the shipped model.

    .venv/bin/overfomo evaluate --fields synth:2:16x24 --methods stc-pa --speeds 3 6 --gps-noise 1.5 \\
        --gcps 5 --out runs/gcp/noise-1.5      (one folder per noise level)
    .venv/bin/python scripts/registration_table.py runs/gcp/noise-*

Prints one markdown row per flight: speed, GNSS noise, the flight's mean GNSS error, then per way the
placement error (median, p95, in pixels), IoU crop / weed and mean SSIM, and the pairs matched.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from companion.log.flight_log import read_flight_log
from companion.perception.segmenter import load_segmenter
from ground_tools.frames import camera_of_log
from ground_tools.register.registration import placement_errors_px, true_pose
from ground_tools.scoring.grid import load_field_rasters
from ground_tools.scoring.mosaic_score import score_mosaic
from ground_tools.scoring.score import scoring_backend
from ground_tools.stitching.gcp import read_gcp_list
from ground_tools.stitching.geotiff import Mosaic
from ground_tools.stitching.stitch import stitch_log
from mission.geodesy import WGS84, transformer


def mean_gnss_error_m(placements, camera, crs) -> float:
    """How far the geotags sit off the truth on average (the norm of the mean offset vector)."""
    to_crs = transformer(WGS84, crs)
    offsets = []
    for record, pose in placements:
        truth = true_pose(record, camera, to_crs)
        if truth is not None:
            offsets.append((pose.east - truth.east, pose.north - truth.north))
    return float(np.hypot(*np.mean(offsets, axis=0)))


def one_way(log: Path, field_rasters, segmenter, **stitch) -> dict:
    result = stitch_log(log, **stitch)
    camera = camera_of_log(read_flight_log(log).metadata)
    errors = placement_errors_px(result.placements, camera, result.grid.crs)
    mosaic = Mosaic(rgb=result.canvas.rgb, covered=result.canvas.covered, grid=result.grid, tags={})
    score = score_mosaic(mosaic, field_rasters, segmenter).summary
    reg = result.registration
    return {
        "error_px": (float(np.median(errors)), float(np.percentile(errors, 95))),
        "iou": (score["iou"]["crop"], score["iou"]["weed"]),
        "ssim": score["ssim_mean"],
        "pairs": f"{reg.pairs_matched}/{reg.pairs_tried}, {len(reg.fallback)}"
        if reg and not reg.skipped
        else "",
        "result": result,
        "camera": camera,
    }


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("evaluations", type=Path, nargs="+", help="`overfomo evaluate` output folders")
    args = parser.parse_args()
    segmenter = load_segmenter(None, scoring_backend())
    print(
        "| speed | GNSS noise | mean GNSS error | geotags: error (median, p95) | IoU crop / weed | SSIM "
        "| registered: error | IoU crop / weed | SSIM | pairs matched, fallback frames "
        "| registered + 5 GCPs: error | IoU crop / weed | SSIM |"
    )
    print("| --- " * 13 + "|")
    for out in args.evaluations:
        config = json.loads((out / "results.json").read_text()).get("config", {})
        for log in sorted(out.glob("flights/*/*/log")):
            flight_dir = log.parent
            field_rasters = load_field_rasters(out / "fields" / flight_dir.parent.name)
            noise = float(config.get("gps_noise_m", out.name.rpartition("-")[2]))
            speed = flight_dir.name.rpartition("-")[2]
            plain = one_way(log, field_rasters, segmenter, register=False)
            registered = one_way(log, field_rasters, segmenter)
            gcp_file = flight_dir / "gcp_list.txt"
            tied = (
                one_way(log, field_rasters, segmenter, gcps=read_gcp_list(gcp_file))
                if gcp_file.is_file()
                else None
            )
            gnss = mean_gnss_error_m(plain["result"].placements, plain["camera"], plain["result"].grid.crs)

            def cells(way):
                if way is None:
                    return "| - | - | -"
                (median, p95), (crop, weed) = way["error_px"], way["iou"]
                return f"| {median:.1f}, {p95:.1f} px | {crop:.3f} / {weed:.3f} | {way['ssim']:.3f}"

            print(
                f"| {speed} m/s | {noise:g} m | {gnss:.2f} m {cells(plain)} {cells(registered)} "
                f"| {registered['pairs']} {cells(tied)} |",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
