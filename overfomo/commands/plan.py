"""`overfomo plan FIELD --out mission.plan`: a coverage survey mission for a field."""

from __future__ import annotations

import argparse

from mission.errors import UserError
from overfomo.commands._args import parse_lat_lon, parse_size

DESCRIPTION = """\
Plan a coverage survey of a field and write it as a mission file.

FIELD is an outline file (.geojson/.json, .kml, or a QGC .plan with a survey polygon or geofence) or a field
folder holding field.geojson. The path is Spanning-Tree Coverage (default) or boustrophedon over lanes one
lane spacing apart ((1 - overlap) x the footprint width), checked so that the camera footprint sweeps the
whole field minus its holes and no leg leaves the field or crosses a hole. The mission: take-off to the
altitude, one DO_CHANGE_SPEED to the nominal speed, the waypoints (altitude relative to home), return to
launch. The output type follows the extension: .plan (QGroundControl) or .waypoints (QGC WPL 110).
"""


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "plan",
        help="plan a coverage survey mission (.plan / .waypoints) for a field",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("field", metavar="FIELD", help="outline file or field folder")
    p.add_argument(
        "--out", required=True, metavar="PATH", help="mission file to write: *.plan or *.waypoints"
    )
    p.add_argument(
        "--no-home-row",
        action="store_true",
        help="a .waypoints file without QGC's home line, the take-off first: for PX4 through MAVProxy, whose "
        "`wp load` uploads the home line as mission item 0, and PX4 rejects a mission whose take-off is not "
        "its first item (ArduPilot wants the home line: keep it there)",
    )
    p.add_argument(
        "--planner",
        choices=("stc", "boustrophedon"),
        default="stc",
        help="coverage pattern (default: %(default)s)",
    )
    p.add_argument(
        "--altitude",
        type=float,
        default=10.0,
        metavar="M",
        help="survey altitude above take-off, metres (default: %(default)s)",
    )
    p.add_argument(
        "--overlap",
        type=float,
        default=0.70,
        metavar="FRACTION",
        help="side overlap between neighbouring lanes, 0..1 (default: %(default)s)",
    )
    p.add_argument(
        "--hfov",
        type=float,
        default=None,
        metavar="DEG",
        help="camera horizontal field of view across the track (default: 47.92, an 8.89 m footprint at 10 m)",
    )
    p.add_argument(
        "--image",
        default=None,
        metavar="WxH",
        help="image size in pixels, W across the track (default: 640x480)",
    )
    p.add_argument(
        "--frame-rate",
        type=float,
        default=1.0,
        metavar="HZ",
        help="camera frame rate, for the frame count (default: %(default)s)",
    )
    p.add_argument(
        "--nominal-speed",
        type=float,
        default=3.0,
        metavar="M/S",
        help="survey ground speed, the DO_CHANGE_SPEED item (default: %(default)s)",
    )
    p.add_argument(
        "--start",
        default=None,
        metavar="LAT,LON",
        help="take-off point; the path starts at its end nearer this (default: the path's start)",
    )
    p.add_argument(
        "--heading",
        type=float,
        default=None,
        metavar="DEG",
        help="lane direction, degrees clockwise from north (default: chosen for the fewest turns)",
    )
    p.set_defaults(handler=run)


def run(args) -> int:
    import logging
    from pathlib import Path

    from mission.camera import CameraModel
    from mission.field import load_field_dir, load_outline
    from mission.formats import SUFFIXES, write_mission
    from mission.items import build_mission
    from mission.planning import plan_coverage

    out = Path(args.out)
    if out.suffix.lower() not in SUFFIXES:
        raise UserError(
            f"{out}: unknown mission file type {out.suffix or '(none)'!r}; use .plan or .waypoints"
        )
    if not out.parent.is_dir():
        raise UserError(f"{out}: cannot write: folder {out.parent} does not exist")
    if args.no_home_row and out.suffix.lower() != ".waypoints":
        raise UserError("--no-home-row is for a .waypoints file (a .plan holds home apart from its items)")
    image = (
        parse_size(args.image, "--image", unit="pixels", example="640x480", integer=True)
        if args.image
        else None
    )
    start = parse_lat_lon(args.start, "--start") if args.start else None
    if not (args.nominal_speed > 0):
        raise UserError(f"--nominal-speed must be positive, got {args.nominal_speed}")
    camera_kwargs = {
        "altitude_m": args.altitude,
        "side_overlap": args.overlap,
        "frame_rate_hz": args.frame_rate,
    }
    if image is not None:
        camera_kwargs["width_px"], camera_kwargs["height_px"] = image
    if args.hfov is not None:
        camera_kwargs["hfov_deg"] = args.hfov
    camera = CameraModel(**camera_kwargs)
    if camera.forward_overlap(args.nominal_speed) < 0:
        logging.getLogger("overfomo.plan").warning(
            "at %g m/s the %g Hz frames leave gaps along the track (footprint %.2f m long); fly slower than %.1f m/s",
            args.nominal_speed,
            camera.frame_rate_hz,
            camera.footprint_length_m,
            camera.gapless_speed_mps,
        )

    source = Path(args.field)
    field = load_field_dir(source).field if source.is_dir() else load_outline(source)
    plan = plan_coverage(
        field,
        camera=camera,
        planner=args.planner,
        heading_deg=args.heading,
        start=start,
        nominal_speed_mps=args.nominal_speed,
    )
    if plan.legs_outside:
        raise UserError(
            f"field {field.name!r}: {len(plan.legs_outside)} legs would leave the field or cross a "
            "hole; try another --heading"
        )
    mission = build_mission(plan, field, nominal_speed=args.nominal_speed, camera=camera, home=start)
    write_mission(mission, out, home_row=not args.no_home_row)

    seconds = plan.flight_time_s(args.nominal_speed)
    planner = "STC" if args.planner == "stc" else "boustrophedon"
    print(
        f"field {field.name}: {field.area_m2:,.0f} m2; {planner}, lanes {camera.lane_spacing_m:.2f} m apart at heading {plan.heading_deg:.1f} deg"
    )
    print(
        f"lanes {plan.lanes}, turns {plan.turns}, path {plan.length_m:,.1f} m, "
        f"footprint sweeps {100 * plan.swept_fraction:.2f} % of the field"
    )
    print(
        f"predicted flight time {seconds / 60:.1f} min ({seconds:.0f} s) at {args.nominal_speed:g} m/s, "
        f"{plan.frames(args.nominal_speed):,} frames at {camera.frame_rate_hz:g} Hz"
    )
    print(f"wrote {out} ({len(mission.items)} mission items)")
    return 0
