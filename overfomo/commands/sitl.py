"""`overfomo sitl`: a simulated multicopter on MAVLink (the built-in PX4-like one, PX4 SITL or ArduCopter
SITL), with a camera emulated from a field's orthomosaic."""

from __future__ import annotations

import argparse
import math
import os
import sys

from mission.errors import UserError
from overfomo.commands._args import EXAMPLE_LAT_LON, positive_number, split_numbers
from sitl_bridge.autopilots import AUTOPILOTS
from sitl_bridge.autopilots.px4 import DEFAULT_BATTERY_MINUTES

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
        help="simulate a multicopter with a camera over a field (MAVLink + camera stream)",
        description=(
            "Run a simulated quadrotor that any MAVLink client (MAVSDK, QGroundControl, pymavlink) flies "
            "like the real one: missions, commands, parameters and telemetry on UDP, by default sent to "
            "127.0.0.1:14540 like PX4 SITL (connect with udpin://0.0.0.0:14540). The vehicle is the built-in "
            "PX4-like one, or a real autopilot's SITL (--autopilot px4-sih: PX4 with SIH; ardupilot-sitl: "
            "ArduCopter, its TCP SERIAL0 routed to the same UDP ports). A nadir camera emulated from "
            "FIELD/orthomosaic.tif streams one frame per simulated second while airborne, blurred by the "
            "speed, on a TCP stream (see docs/sitl_bridge.md for the wire format). Prints 'sitl ready: ...' "
            "on stderr when it listens (on a real autopilot: once it is ready to arm)."
        ),
        epilog="Examples: overfomo sitl --field fields/demo --speedup 10 --exit-on-landed; "
        "overfomo sitl --field fields/demo --autopilot ardupilot-sitl --speedup 2",
    )
    parser.add_argument(
        "--field", required=True, metavar="DIR", help="field folder with field.geojson and orthomosaic.tif"
    )
    parser.add_argument(
        "--autopilot",
        choices=AUTOPILOTS,
        default="builtin",
        help="the vehicle: 'builtin' (this bridge's PX4-like multicopter, the default), 'px4-sih' (real PX4 "
        "SITL with its SIH simulator, from --px4-sitl) or 'ardupilot-sitl' (real ArduCopter SITL with its "
        "built-in physics, from --ardupilot-sitl); on a real autopilot the camera rides on its simulated "
        "true pose",
    )
    parser.add_argument(
        "--px4-sitl",
        metavar="DIR",
        help="with --autopilot px4-sih: a PX4 SITL folder holding bin/px4 and etc/ (PX4-Autopilot's "
        "build/px4_sitl_default after `make px4_sitl_default`; default $OVERFOMO_PX4_SITL)",
    )
    parser.add_argument(
        "--ardupilot-sitl",
        metavar="DIR",
        help="with --autopilot ardupilot-sitl: a folder holding arducopter and copter.parm (ArduPilot's "
        "build/sitl/bin after `./waf configure --board sitl && ./waf copter`, with "
        "Tools/autotest/default_params/copter.parm; default $OVERFOMO_ARDUPILOT_SITL)",
    )
    parser.add_argument(
        "--instance",
        type=int,
        default=0,
        metavar="N",
        help="with a real autopilot: its instance, which moves its ports (PX4 -i N: the API link to 14540 + N; "
        "ArduCopter -I N: its TCP ports to 5760 + 10 N, routed to 14540 + N)",
    )
    parser.add_argument(
        "--battery-minutes",
        metavar="M",
        help="how long the simulated battery lasts: the built-in vehicle's in hover (BAT1_CAPACITY, unless "
        "--param sets it), PX4's armed (SIM_BAT_DRAIN), ArduCopter's in hover (BATT_CAPACITY); default "
        f"{DEFAULT_BATTERY_MINUTES:g}, a survey multicopter's",
    )
    parser.add_argument(
        "--ready-timeout",
        metavar="SECONDS",
        help="with a real autopilot: how long it may take to be ready for take-off, in seconds (default: "
        "PX4 60, ArduCopter 120)",
    )
    parser.add_argument(
        "--autopilot-workdir",
        "--px4-workdir",
        dest="autopilot_workdir",
        metavar="DIR",
        help="with a real autopilot: its own folder for its parameters and logs, empty or new (default: a new "
        "temporary one)",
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
        help="set an autopilot parameter at boot (repeatable), e.g. MPC_XY_VEL_MAX=8 (PX4, the built-in "
        "vehicle) or WPNAV_SPEED=600 (ArduCopter)",
    )
    parser.add_argument(
        "--signing-key",
        metavar="FILE",
        help="MAVLink 2 signing: 64 hex digits or a passphrase; unsigned messages are ignored (px4-sih: the "
        "key is installed in PX4 before it boots, which then signs and checks every link)",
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


# The built-in vehicle's flags that a real autopilot has no use for, with why: (dest, default, reason).
NOT_FOR_REAL = (
    ("mavlink", DEFAULT_MAVLINK, "a real autopilot's link sends to udp 14540 + --instance"),
    ("lockstep", False, "a real autopilot's clock does not wait for the camera; --speedup sets its speed"),
    ("wind", None, "the autopilot simulates its own wind (PX4's SIH_*, ArduCopter's SIM_WIND_*: --param)"),
    ("gps_noise", "0", "the autopilot simulates its own sensor noise"),
    ("fault", [], "the autopilot has its own failure injection (PX4's SYS_FAILURE_EN, ArduPilot's SIM_*)"),
    ("px4", "main", "this is the real autopilot itself"),
)
REAL_ONLY = ("px4_sitl", "ardupilot_sitl", "autopilot_workdir", "ready_timeout")


def run(args: argparse.Namespace) -> int:
    if args.autopilot != "builtin":
        return run_real(args)
    for flag in REAL_ONLY:
        if getattr(args, flag) is not None:
            raise UserError(
                f"--{flag.replace('_', '-')} is for a real autopilot (--autopilot px4-sih or ardupilot-sitl)"
            )
    if args.instance != 0:
        raise UserError("--instance is for a real autopilot (--autopilot px4-sih or ardupilot-sitl)")
    return run_builtin(args)


def camera_model(args: argparse.Namespace):
    """The camera both vehicles carry: mission.camera.CameraModel, at --frame-rate."""
    from dataclasses import replace

    from mission.camera import CameraModel

    camera = CameraModel()
    if args.frame_rate:
        camera = replace(camera, frame_rate_hz=positive_number(args.frame_rate, "--frame-rate"))
    return camera


def battery_minutes(args: argparse.Namespace) -> float:
    return (
        positive_number(args.battery_minutes, "--battery-minutes")
        if args.battery_minutes
        else DEFAULT_BATTERY_MINUTES
    )


def autopilot_config(args: argparse.Namespace, home: tuple[float, float, float], workdir):
    """The real autopilot's configuration from the command line: PX4 SITL's or ArduCopter SITL's."""
    common = {
        "workdir": workdir,
        "home": home,
        "instance": args.instance,
        "battery_minutes": battery_minutes(args),
        "params": dict(parse_param(p) for p in args.param),
    }
    if args.ready_timeout:
        common["ready_timeout_s"] = positive_number(args.ready_timeout, "--ready-timeout")
    speedup = positive_number(args.speedup, "--speedup") if args.speedup else 1.0
    if args.autopilot == "ardupilot-sitl":
        from sitl_bridge.autopilots.ardupilot import ArduCopterConfig, check_sitl_dir

        if args.px4_sitl is not None:
            raise UserError("--px4-sitl is for --autopilot px4-sih; ArduCopter's folder is --ardupilot-sitl")
        if args.signing_key:
            raise UserError(
                "--signing-key: overfomo sitl does not set up signing on ArduCopter; set it up as ArduPilot "
                "users do (MAVProxy's `signing setup`), or fly it unsigned"
            )
        sitl_dir = check_sitl_dir(args.ardupilot_sitl or os.environ.get("OVERFOMO_ARDUPILOT_SITL"))
        return ArduCopterConfig(sitl_dir=sitl_dir, speedup=speedup, **common)
    from mission.signing_key import load_signing_key
    from sitl_bridge.autopilots.px4 import Px4SihConfig, check_sitl_dir

    if args.ardupilot_sitl is not None:
        raise UserError("--ardupilot-sitl is for --autopilot ardupilot-sitl; PX4's folder is --px4-sitl")
    sitl_dir = check_sitl_dir(args.px4_sitl or os.environ.get("OVERFOMO_PX4_SITL"))
    return Px4SihConfig(
        sitl_dir=sitl_dir,
        speed_factor=speedup,
        signing_key=load_signing_key(args.signing_key) if args.signing_key else None,
        **common,
    )


def run_real(args: argparse.Namespace) -> int:
    import tempfile
    from pathlib import Path

    from mission.frame_stream import parse_tcp_url
    from sitl_bridge.autopilots.run import RealSitlConfig, RealSitlRun

    for dest, default, why in NOT_FOR_REAL:
        if getattr(args, dest) != default:
            raise UserError(
                f"--{dest.replace('_', '-')} does not apply to --autopilot {args.autopilot}: {why}"
            )
    if args.gcs not in (None, "udpout://127.0.0.1:14550"):
        raise UserError(
            "--gcs: a real autopilot's ground-station link always sends to udpout://127.0.0.1:14550"
        )
    home = parse_home(args.home) if args.home else None
    if home is None:
        from mission.field import load_field_dir

        home = (*load_field_dir(args.field).field.default_home, None)
    camera = camera_model(args)
    try:
        parse_tcp_url(args.camera)
    except ValueError as exc:
        raise UserError(str(exc)) from None
    given = args.autopilot_workdir
    if given and Path(given).exists() and any(Path(given).iterdir()):
        raise UserError(
            f"--autopilot-workdir {given} is not empty: the autopilot would boot with what it holds"
        )
    workdir = Path(given) if given else Path(tempfile.mkdtemp(prefix=f"overfomo-{args.autopilot}-"))
    autopilot = autopilot_config(args, (home[0], home[1], home[2] if home[2] is not None else 100.0), workdir)
    config = RealSitlConfig(
        field_dir=Path(args.field),
        autopilot=autopilot,
        camera_url=args.camera,
        camera=camera,
        exposure_s=positive_number(args.exposure, "--exposure") if args.exposure else None,
        blur=not args.no_blur,
        encoding=args.encoding,
        exit_on_landed=args.exit_on_landed,
        max_sim_time_s=positive_number(args.max_sim_time, "--max-sim-time") if args.max_sim_time else None,
    )
    run = RealSitlRun(config, on_ready=lambda line: print(line, file=sys.stderr, flush=True))
    code = run.run()
    if code != 0:
        print(f"overfomo sitl: {run.reason}", file=sys.stderr)
    return code


def run_builtin(args: argparse.Namespace) -> int:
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
    camera = camera_model(args)
    if args.lockstep:
        mode, speedup = ClockMode.LOCKSTEP, None
    elif args.speedup:
        mode, speedup = ClockMode.SPEEDUP, positive_number(args.speedup, "--speedup")
    else:
        mode, speedup = ClockMode.REALTIME, None
    from sitl_bridge.vehicle.dynamics import battery_capacity_mah

    params = dict(parse_param(p) for p in args.param)
    params.setdefault("BAT1_CAPACITY", battery_capacity_mah(battery_minutes(args)))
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
        params=params,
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
