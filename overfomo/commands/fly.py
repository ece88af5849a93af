"""`overfomo fly`: the onboard app. Connects to the autopilot (a real PX4 / ArduPilot or `overfomo sitl`),
uploads the survey, flies it and adapts the speed once a second from what the camera sees."""

from __future__ import annotations

import argparse
from pathlib import Path

from companion.perception.segmenter import BACKENDS

DESCRIPTION = """\
Fly a survey with adaptive speed. Connects to the autopilot through MAVSDK, waits for a position fix and
home, uploads the mission (a .plan / .waypoints file, or a field folder planned on the spot) and checks it
by downloading it, then starts it (--auto-start: arm, take off, AUTO.MISSION on PX4; arm in GUIDED,
MISSION_START into AUTO on ArduPilot, told from its heartbeat) or waits for the pilot to start it. For
every camera frame it segments the image, computes the coverage ratio cr and confidence cl, applies the
speed law and sends DO_CHANGE_SPEED while the vehicle flies the mission. Speeds stay within
[nominal - q, nominal + q]; when frames stop or inference fails it returns to the nominal speed within 2 s.
Everything goes into a flight log folder that `overfomo stitch` and `overfomo score` read.

When the ground station owns the mission (uploaded from QGroundControl or MAVProxy), --mission-from-vehicle
flies the one the vehicle holds and only adapts the speed. --signing-key FILE signs the link (MAVLink 2)
through a signing router in front of MAVSDK, which cannot sign.

Guards for real vehicles: AUTO.MISSION without progress for --stall-timeout seconds, or the autopilot
rejecting the mission ("No valid mission", "Mission rejected"), stops the adaptation and acts per
--on-stall; a mission without RTL / LAND ends per --on-end (--auto-start); the battery left, less
--battery-reserve, must carry the rest of the path and the way home (else a higher speed floor, or RTL);
in an autopilot failsafe (MAV_STATE_CRITICAL, "Failsafe activated") the companion commands nothing.

With the simulator, these two find each other with no other flag:
  overfomo sitl --field F --lockstep
  overfomo fly --field F --auto-start
"""


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "fly",
        help="fly a survey, adapting the speed to what the camera sees",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--connect",
        default="udpin://0.0.0.0:14540",
        metavar="URL",
        help="MAVLink connection as MAVSDK takes it: udpin://0.0.0.0:14540 (default), "
        "serial:///dev/ttyACM0:921600, tcpout://HOST:PORT",
    )
    p.add_argument(
        "--camera",
        default="tcp://127.0.0.1:5600",
        metavar="URL",
        help="tcp://HOST:PORT (the frame stream; default: the simulator's), /dev/video0, "
        "rtsp://..., http://... or a video file",
    )
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument(
        "--mission", type=Path, metavar="FILE", help="a QGroundControl .plan or .waypoints file"
    )
    where.add_argument("--field", type=Path, metavar="DIR", help="a field folder: plan its coverage now")
    where.add_argument(
        "--mission-from-vehicle",
        action="store_true",
        help="fly the mission the vehicle already holds (uploaded from the ground station): plan "
        "nothing, upload nothing, adapt the speed only; a QGC WPL home row the ground station "
        "sent as item 0 is recognised and skipped",
    )
    p.add_argument(
        "--law",
        choices=("overfomo", "constant", "oracle"),
        default="overfomo",
        help="overfomo: the G-law (default); constant: the nominal speed throughout (STC-PA); "
        "oracle: evaluation in the simulator only, G = g1(true cr) from --oracle-field's labels",
    )
    p.add_argument(
        "--oracle-field",
        type=Path,
        metavar="DIR",
        help="--law oracle only: the simulated field's folder (with labels.tif) whose ground truth "
        "the oracle reads; a real vehicle has none",
    )
    p.add_argument(
        "--law-config",
        type=Path,
        metavar="TOML",
        help="the law file: kind, key points, speeds (overfomo calibrate-law writes one), or `paper` "
        "for the paper's key points; default: the model's NAME-law.toml (the shipped model has "
        "one), else the paper's",
    )
    p.add_argument(
        "--nominal", type=float, metavar="M/S", help="nominal speed (default 3, or the law file's)"
    )
    p.add_argument("--q", type=float, metavar="M/S", help="adaptation range (default 1, or the law file's)")
    p.add_argument("--model", type=Path, metavar="ONNX", help="segmentation model (default: the shipped one)")
    p.add_argument(
        "--backend",
        choices=list(BACKENDS),
        help="inference runtime: openvino-int8 (the model's NAME.int8.xml), openvino (bf16 on AMX "
        "CPUs, else fp32), onnxruntime (fp32) or torch; default: the first of these three "
        "that is installed and whose model files exist (the log names the one taken)",
    )
    p.add_argument(
        "--log", type=Path, metavar="DIR", help="flight log folder (default runs/flight-DATE-TIME)"
    )
    p.add_argument(
        "--auto-start",
        action="store_true",
        help="arm, take off and start the mission (SITL, tests); without it the pilot starts it",
    )
    p.add_argument(
        "--max-flight-time",
        type=float,
        metavar="S",
        help="flight-time budget: raise the speed floor to finish in time, or return to launch",
    )
    p.add_argument(
        "--max-speed",
        type=float,
        metavar="M/S",
        help="the vehicle's top speed, when it does not report MPC_XY_VEL_MAX / WPNAV_SPEED",
    )
    p.add_argument(
        "--connect-timeout",
        type=float,
        default=10.0,
        metavar="S",
        help="how long to wait for the autopilot's heartbeat (default 10)",
    )
    p.add_argument(
        "--signing-key",
        type=Path,
        metavar="FILE",
        help="MAVLink 2 signing, the key file `overfomo sitl --signing-key` takes (64 hex digits or a "
        "passphrase): a signing router between MAVSDK and the vehicle signs what the companion "
        "sends and drops what is not signed with the key",
    )
    p.add_argument(
        "--on-stall",
        default="hold",
        metavar="ACTION",
        help="when the mission makes no progress or the autopilot rejects it: hold (default; the pilot "
        "takes it from there), rtl, or continue (only stop adapting)",
    )
    p.add_argument(
        "--stall-timeout",
        type=float,
        default=30.0,
        metavar="S",
        help="AUTO.MISSION with no new item and no movement along the path this long is a stall (default 30)",
    )
    p.add_argument(
        "--on-end",
        default="rtl",
        metavar="ACTION",
        help="--auto-start and a mission without RTL / LAND: at its end rtl (default), land or hold",
    )
    p.add_argument(
        "--battery-reserve",
        type=float,
        default=20.0,
        metavar="PCT",
        help="battery percentage to land with: raise the speed floor so that the rest of the path and "
        "the way home keep it, or return to launch (default 20)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar, only log lines")
    p.add_argument(
        "--live-view",
        metavar="HOST:PORT",
        help="serve the live view (what `overfomo watch` shows) from the flight itself, e.g. "
        "127.0.0.1:8080; 0.0.0.0:PORT serves every interface",
    )
    p.add_argument(
        "--live-view-token",
        metavar="TOKEN",
        help="the token the live view's pages must present: open http://HOST:PORT/?token=TOKEN",
    )
    p.set_defaults(handler=run)


def run(args) -> int:
    import asyncio

    from companion.flight.app import FlyConfig, fly
    from companion.flight.guards import GuardConfig
    from companion.log.display import FlightDisplay

    guards = GuardConfig(  # bad values: a one-line UserError, before anything opens
        on_stall=args.on_stall,
        stall_after_s=args.stall_timeout,
        on_end=args.on_end,
        battery_reserve_pct=args.battery_reserve,
    )
    config = FlyConfig(
        connect=args.connect,
        camera=args.camera,
        mission=args.mission,
        field=args.field,
        mission_from_vehicle=args.mission_from_vehicle,
        signing_key=args.signing_key,
        law=args.law,
        law_config=args.law_config,
        oracle_field=args.oracle_field,
        nominal=args.nominal,
        q=args.q,
        model=args.model,
        backend=args.backend,
        log_dir=args.log,
        auto_start=args.auto_start,
        max_flight_time_s=args.max_flight_time,
        max_speed_mps=args.max_speed,
        connect_timeout_s=args.connect_timeout,
        progress=not args.no_progress,
        live_view=args.live_view,
        live_view_token=args.live_view_token,
        guards=guards,
    )
    progress = FlightDisplay(enabled=True) if config.progress else None
    result = asyncio.run(fly(config, progress=progress))
    print(f"{result.outcome}: {result.frames} frames, {result.commands} speed commands; log {result.log_dir}")
    return result.exit_code
