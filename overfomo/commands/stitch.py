"""`overfomo stitch`: a flight log's frames -> a georeferenced orthomosaic (GeoTIFF)."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from mission.errors import UserError

log = logging.getLogger(__name__)


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "stitch",
        help="stitch a flight log's frames into a georeferenced orthomosaic",
        description=(
            "Place every frame of a flight log by its geotag (position, heading, altitude) on a north-up grid "
            "at the camera's ground sampling distance in the field's UTM zone; where frames overlap, each "
            "pixel comes from the frame whose centre is nearest. By default the geotags are first corrected "
            "by registering the frames to each other (features matched between overlapping frames, one "
            "least-squares solve with the geotags as priors); frames with too few matches keep their geotags. "
            "Pixels no frame saw are nodata (the GeoTIFF's mask). Frames with missing images or geotags are "
            "left out with a warning."
        ),
    )
    parser.add_argument(
        "log", type=Path, metavar="LOG", help="the flight log folder (from `overfomo fly --log`)"
    )
    parser.add_argument("--out", type=Path, required=True, help="the mosaic GeoTIFF to write")
    parser.add_argument(
        "--altitude-tolerance",
        type=float,
        default=0.2,
        metavar="FRACTION",
        help="leave out frames further than this fraction off the survey altitude "
        "(take-off, landing, return to launch; default 0.2)",
    )
    parser.add_argument(
        "--all-frames",
        action="store_true",
        help="use the frames before the survey started and after it finished too (by default "
        "only those between the companion's mission_start and mission_finished events)",
    )
    parser.add_argument(
        "--no-register",
        action="store_true",
        help="place the frames at their geotags as they are (exact geotags, e.g. a simulator's)",
    )
    parser.add_argument(
        "--gnss-sigma",
        metavar="METRES",
        help="the geotags' horizontal accuracy, 1 sigma (default: the log's gnss.sigma_m, else 2)",
    )
    parser.add_argument(
        "--gcp",
        type=Path,
        metavar="FILE",
        help="ground control points seen in the frames, as OpenDroneMap's gcp_list.txt (a CRS line, then "
        "geo_x geo_y geo_z im_x im_y image_name [name] per observation): they tie the registered mosaic to "
        "the ground, removing the flight's common GNSS error (`overfomo gcp` makes one for a simulated flight)",
    )
    parser.add_argument(
        "--true-poses",
        action="store_true",
        help="a simulated flight only: place each frame at the true pose the simulator rendered it at "
        "(its camera header's), unregistered, instead of at the vehicle's estimate",
    )
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from ground_tools.stitching.gcp import read_gcp_list
    from ground_tools.stitching.geotiff import write_mosaic
    from ground_tools.stitching.stitch import stitch_log
    from overfomo.commands._args import positive_number
    from overfomo.progress import TqdmProgress

    if args.out.is_dir():
        raise UserError(f"--out {args.out} is a folder; name the GeoTIFF to write")
    if args.out.suffix.lower() not in (".tif", ".tiff"):
        raise UserError(f"--out {args.out} should end in .tif (a GeoTIFF)")
    if not 0 <= args.altitude_tolerance <= 10:
        raise UserError(f"--altitude-tolerance must be in [0, 10], got {args.altitude_tolerance}")
    gnss_sigma = positive_number(args.gnss_sigma, "--gnss-sigma") if args.gnss_sigma is not None else None
    gcps = read_gcp_list(args.gcp) if args.gcp is not None else None
    with TqdmProgress(unit="frame", leave=False) as progress:
        result = stitch_log(
            args.log,
            altitude_tolerance=args.altitude_tolerance,
            survey_only=not args.all_frames,
            register=not args.no_register,
            gnss_sigma_m=gnss_sigma,
            gcps=gcps,
            true_poses=args.true_poses,
            progress=progress,
        )
    grid = result.grid
    write_mosaic(
        args.out,
        result.canvas.rgb,
        result.canvas.covered,
        grid,
        tags={"flight_log": args.log.resolve(), "frames_used": result.frames_used},
    )
    covered = result.canvas.covered.mean()
    print(
        f"wrote {args.out}: {grid.width} x {grid.height} px at {grid.gsd_m * 100:.2f} cm/px "
        f"({grid.crs.to_string()}), {result.frames_used} of {result.frames_total} frames, "
        f"{covered:.0%} of the grid covered"
    )
    if result.registration is not None:
        print(result.registration.summary())
    return 0
