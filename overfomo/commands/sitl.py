"""`overfomo sitl`: a simulated PX4 multicopter on MAVLink, with a camera emulated from a field's orthomosaic."""

from __future__ import annotations

import argparse
import math
import sys

from mission.errors import UserError
from overfomo.commands._args import EXAMPLE_LAT_LON, positive_number, split_numbers

DEFAULT_MAVLINK = "udpout://127.0.0.1:14540"
DEFAULT_CAMERA = "tcp://127.0.0.1:5600"


def parse_home(text: str) -> tuple[float, float, float | None]:
    """'LAT,LON' or 'LAT,LON,ALT' (ALT: metres above mean sea level)."""
    values = split_numbers(text)
    if values is None or len(values) not in (2, 3):
        raise UserError(
            f"--home must look like LAT,LON or LAT,LON,ALT_AMSL (e.g. {EXAMPLE_LAT_LON}), got {text!r}"
        )
    from mission.geodesy import check_lat_lon

    check_lat_lon(values[0], values[1])
    return values[0], values[1], values[2] if len(values) == 3 else None


def parse_wind(text: str) -> tuple[float, float]:
    """'SPEED' or 'SPEED,FROM_DEG': m/s, and the direction the wind blows from (clockwise from north)."""
    values = split_numbers(text)
    if values is None or len(values) not in (1, 2) or values[0] < 0:
        raise UserError(
            f"--wind must look like SPEED or SPEED,FROM_DEG (e.g. 4,270 for 4 m/s from the west), "
            f"got {text!r}"
        )
    return values[0], (values[1] % 360.0 if len(values) == 2 else 0.0)


def parse_param(text: str) -> tuple[str, float]:
    name, sep, value = text.partition("=")
    try:
        number = float(value)
    except ValueError:
        number = math.nan
    if not sep or not name or not math.isfinite(number):
        raise UserError(f"--param must look like NAME=VALUE (e.g. MPC_XY_VEL_MAX=8), got {text!r}")
    return name.strip().upper(), number


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "sitl",
        help="simulate a PX4 multicopter with a camera over a field (MAVLink + camera stream)",
        description=(
            "Run a simulated PX4 quadrotor that any MAVLink client (MAVSDK, QGroundControl, pymavlink) flies "
            "like the real one: missions, commands, parameters and telemetry on UDP, by default sent to "
            "127.0.0.1:14540 like PX4 SITL (connect with udpin://0.0.0.0:14540). A nadir camera emulated "
            "from FIELD/orthomosaic.tif streams one frame per simulated second while airborne, blurred by "
            "the speed, on a TCP stream (see docs/sitl_bridge.md for the wire format). Prints 'sitl ready: "
            "...' on stderr when it listens."
        ),
        epilog="Example: overfomo sitl --field fields/demo --speedup 10 --exit-on-landed",
    )
    parser.add_argument(
        "--field", required=True, metavar="DIR", help="field folder with field.geojson and orthomosaic.tif"
    )
    parser.add_argument(
        "--home",
        metavar="LAT,LON[,ALT]",
        help="take-off point (default: the first vertex of the field outline); ALT in m AMSL (default 100)",
    )
    parser.add_argument(
        "--mavlink",
        default=DEFAULT_MAVLINK,
        metavar="URL",
        help=f"MAVLink link: udpout://HOST:PORT sends there, udpin://HOST:PORT listens "
        f"(default {DEFAULT_MAVLINK})",
    )
    parser.add_argument(
        "--gcs",
        metavar="URL",
        help="a second MAVLink link for a ground station, e.g. udpout://127.0.0.1:14550",
    )
    parser.add_argument(
        "--camera",
        default=DEFAULT_CAMERA,
        metavar="URL",
        help=f"camera stream server address (default {DEFAULT_CAMERA}; port 0 picks a free one)",
    )
    clock = parser.add_mutually_exclusive_group()
    clock.add_argument("--speedup", metavar="X", help="run X times faster than real time")
    clock.add_argument(
        "--lockstep",
        action="store_true",
        help="stop simulated time after each frame until the camera client acknowledges it "
        "(between frames: up to 50x real time); no client connected, no waiting",
    )
    parser.add_argument(
        "--seed", type=int, default=0, help="seed of the wind gusts and GPS noise (default 0)"
    )
    parser.add_argument(
        "--wind",
        metavar="SPEED[,FROM_DEG]",
        help="steady wind in m/s, blowing from FROM_DEG "
        "(clockwise from north, default 0), with gusts of 15 %% of its speed",
    )
    parser.add_argument(
        "--gps-noise",
        metavar="METRES",
        default="0",
        help="standard deviation of the reported position error (default 0)",
    )
    parser.add_argument(
        "--exposure",
        metavar="SECONDS",
        help="physical motion blur: length = speed x exposure / GSD (default: the paper's "
        "max(1, 2 v - 3) px)",
    )
    parser.add_argument(
        "--no-blur", action="store_true", help="sharp frames at any speed (the evaluation's ideal flight)"
    )
    parser.add_argument("--frame-rate", metavar="HZ", help="camera frames per simulated second (default 1)")
    parser.add_argument(
        "--encoding", choices=("rgb8", "png"), default="rgb8", help="frame payload encoding (default rgb8)"
    )
    parser.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="set a PX4 parameter at boot (repeatable), e.g. MPC_XY_VEL_MAX=8",
    )
    parser.add_argument(
        "--signing-key",
        metavar="FILE",
        help="MAVLink 2 signing: 64 hex digits or a passphrase; unsigned messages are ignored",
    )
    parser.add_argument(
        "--px4",
        default="main",
        metavar="1.14|1.15|main",
        help="which PX4 version's behaviour to imitate where versions differ (mission resume, "
        "MISSION_CURRENT; default main)",
    )
    parser.add_argument(
        "--fault",
        action="append",
        default=[],
        metavar="SPEC",
        help="inject a fault (repeatable): rc-loss@T (RC present from boot, lost at T), "
        "battery@T:PCT (drops to PCT %% at T), gps-loss@T:S (no GPS for S s from T); "
        "T in simulated seconds",
    )
    parser.add_argument(
        "--exit-on-landed",
        action="store_true",
        help="exit 0 once a flight that took off has landed and disarmed",
    )
    parser.add_argument(
        "--max-sim-time",
        metavar="SECONDS",
        help="stop after this much simulated time (exit 3 if --exit-on-landed had not fired)",
    )
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from mission.camera import CameraModel
    from sitl_bridge.bridge import Bridge, BridgeConfig
    from sitl_bridge.clock import ClockMode
    from sitl_bridge.vehicle.faults import parse_fault
    from sitl_bridge.vehicle.px4_profile import parse_px4_version

    px4 = parse_px4_version(args.px4)
    faults = tuple(parse_fault(spec) for spec in args.fault)
    home = parse_home(args.home) if args.home else None
    wind_speed, wind_from = parse_wind(args.wind) if args.wind else (0.0, 0.0)
    try:
        gps_noise = float(args.gps_noise)
    except ValueError:
        gps_noise = math.nan
    if not (math.isfinite(gps_noise) and gps_noise >= 0):
        raise UserError(f"--gps-noise must be a non-negative number of metres, got {args.gps_noise!r}")
    camera = CameraModel()
    if args.frame_rate:
        camera = replace(camera, frame_rate_hz=positive_number(args.frame_rate, "--frame-rate"))
    if args.lockstep:
        mode, speedup = ClockMode.LOCKSTEP, None
    elif args.speedup:
        mode, speedup = ClockMode.SPEEDUP, positive_number(args.speedup, "--speedup")
    else:
        mode, speedup = ClockMode.REALTIME, None
    config = BridgeConfig(
        field_dir=args.field,
        home=(home[0], home[1]) if home else None,
        home_amsl=home[2] if home and home[2] is not None else 100.0,
        mavlink_url=args.mavlink,
        gcs_url=args.gcs,
        camera_url=args.camera,
        clock=mode,
        speedup=speedup,
        seed=args.seed,
        wind_speed=wind_speed,
        wind_from_deg=wind_from,
        gps_noise_m=gps_noise,
        camera=camera,
        exposure_s=positive_number(args.exposure, "--exposure") if args.exposure else None,
        blur=not args.no_blur,
        frame_encoding=args.encoding,
        params=dict(parse_param(p) for p in args.param),
        signing_key_file=args.signing_key,
        exit_on_landed=args.exit_on_landed,
        px4=px4,
        faults=faults,
        max_sim_time_s=positive_number(args.max_sim_time, "--max-sim-time") if args.max_sim_time else None,
    )
    from mission.frame_stream import parse_tcp_url

    try:
        parse_tcp_url(args.camera)  # the bridge validates the rest of the config
    except ValueError as exc:
        raise UserError(str(exc)) from None
    bridge = Bridge(config, on_ready=lambda line: print(line, file=sys.stderr, flush=True))
    code = bridge.run()
    if code == 3:
        print(
            f"overfomo sitl: simulated time limit of {config.max_sim_time_s:.0f} s reached before landing",
            file=sys.stderr,
        )
    return code
