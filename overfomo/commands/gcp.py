"""`overfomo gcp`: ground control points for a simulated flight, from the true poses of its frames."""

from __future__ import annotations

import argparse
from pathlib import Path

from mission.errors import UserError


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "gcp",
        help="ground control points for a simulated flight (OpenDroneMap's gcp_list.txt), from its true poses",
        description=(
            "Lay MARKERS ground control points over a simulated flight's survey (the corners of the flown area "
            "pulled a fifth of the way in, then its middle) and write where each shows in the frames that see "
            "it most centrally, from the true poses the bridge's camera header gave every frame, plus a "
            "click's error: the simulator's stand-in for markers surveyed by RTK and marked in the images. "
            "The file is OpenDroneMap's gcp_list.txt, which `overfomo stitch --gcp` reads (as ODM does). A "
            "real flight's file comes from its crew."
        ),
    )
    parser.add_argument("log", type=Path, metavar="LOG", help="a simulated flight's log folder")
    parser.add_argument("--out", type=Path, required=True, help="the gcp_list.txt to write (not overwritten)")
    parser.add_argument("--markers", type=int, default=5, help="how many markers (1 to 9, default 5)")
    parser.add_argument(
        "--frames-per-marker",
        type=int,
        default=6,
        metavar="N",
        help="frames each marker is marked in (default 6)",
    )
    parser.add_argument(
        "--click-noise",
        default="0.5",
        metavar="PX",
        help="standard deviation of where a person clicks a marker, in pixels (default 0.5)",
    )
    parser.add_argument("--seed", type=int, default=0, help="seed of the clicks' error (default 0)")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from ground_tools.stitching.gcp import format_gcp_list, gcps_from_truth
    from mission.files import write_bytes_atomic
    from overfomo.commands._args import non_negative_number

    if args.out.exists():
        raise UserError(f"--out {args.out} exists; choose another name (nothing is overwritten)")
    if not 1 <= args.markers <= 9:
        raise UserError(f"--markers must be 1 to 9, got {args.markers}")
    if args.frames_per_marker < 1:
        raise UserError(f"--frames-per-marker must be at least 1, got {args.frames_per_marker}")
    click = non_negative_number(args.click_noise, "--click-noise")
    gcps = gcps_from_truth(
        args.log,
        markers=args.markers,
        frames_per_marker=args.frames_per_marker,
        click_sigma_px=click,
        seed=args.seed,
    )
    write_bytes_atomic(args.out, format_gcp_list(gcps).encode())
    markers = len({o.name for o in gcps.observations})
    print(f"wrote {args.out}: {markers} marker(s), {len(gcps.observations)} observations ({gcps.crs})")
    return 0
