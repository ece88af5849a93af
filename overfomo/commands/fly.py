"""`overfomo fly`: the onboard app. Connects to the autopilot (a real PX4 / ArduPilot or `overfomo sitl`),
uploads the survey, flies it and adapts the speed once a second from what the camera sees."""

from __future__ import annotations

import argparse
from pathlib import Path

from companion.perception import BACKENDS

DESCRIPTION = """\
Fly a survey with adaptive speed. Connects to the autopilot through MAVSDK, waits for a position fix and
home, uploads the mission (a .plan / .waypoints file, or a field folder planned on the spot) and checks it
by downloading it, then starts it (--auto-start: arm, take off, AUTO.MISSION) or waits for the pilot to
start it. For every camera frame it segments the image, computes the coverage ratio cr and confidence cl,
applies the speed law and sends DO_CHANGE_SPEED while the vehicle flies AUTO.MISSION. Speeds stay within
[nominal - q, nominal + q]; when frames stop or inference fails it returns to the nominal speed within 2 s.
Everything goes into a flight log folder that `overfomo stitch` and `overfomo score` read.

With the simulator, these two find each other with no other flag:
  overfomo sitl --field F --lockstep
  overfomo fly --field F --auto-start
"""


def register(subparsers) -> None:
    p = subparsers.add_parser("fly", help="fly a survey, adapting the speed to what the camera sees",
                              description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--connect", default="udpin://0.0.0.0:14540", metavar="URL",
                   help="MAVLink connection as MAVSDK takes it: udpin://0.0.0.0:14540 (default), "
                        "serial:///dev/ttyACM0:921600, tcpout://HOST:PORT")
    p.add_argument("--camera", default="tcp://127.0.0.1:5600", metavar="URL",
                   help="tcp://HOST:PORT (the frame stream; default: the simulator's), /dev/video0, "
                        "rtsp://..., http://... or a video file")
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--mission", type=Path, metavar="FILE", help="a QGroundControl .plan or .waypoints file")
    where.add_argument("--field", type=Path, metavar="DIR", help="a field folder: plan its coverage now")
    p.add_argument("--law", choices=("overfomo", "constant"), default="overfomo",
                   help="overfomo: the G-law (default); constant: the nominal speed throughout (STC-PA)")
    p.add_argument("--law-config", type=Path, metavar="TOML",
                   help="key points and speeds (overfomo calibrate-law writes one); default: the calibrated "
                        "law shipped with the default model if there is one, else the paper's key points")
    p.add_argument("--nominal", type=float, metavar="M/S", help="nominal speed (default 3, or the law file's)")
    p.add_argument("--q", type=float, metavar="M/S", help="adaptation range (default 1, or the law file's)")
    p.add_argument("--model", type=Path, metavar="ONNX", help="segmentation model (default: the shipped one)")
    p.add_argument("--backend", choices=BACKENDS, default="onnxruntime",
                   help="inference runtime: onnxruntime (default, fp32), openvino (bf16 on AMX CPUs), "
                        "openvino-int8 (the model's NAME.int8.xml, fastest; needs the openvino extra) or torch")
    p.add_argument("--log", type=Path, metavar="DIR", help="flight log folder (default runs/flight-DATE-TIME)")
    p.add_argument("--auto-start", action="store_true",
                   help="arm, take off and start the mission (SITL, tests); without it the pilot starts it")
    p.add_argument("--max-flight-time", type=float, metavar="S",
                   help="flight-time budget: raise the speed floor to finish in time, or return to launch")
    p.add_argument("--max-speed", type=float, metavar="M/S",
                   help="the vehicle's top speed, when it does not report MPC_XY_VEL_MAX / WPNAV_SPEED")
    p.add_argument("--connect-timeout", type=float, default=10.0, metavar="S",
                   help="how long to wait for the autopilot's heartbeat (default 10)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar, only log lines")
    p.set_defaults(handler=run)


def run(args) -> int:
    import asyncio

    from companion.app import FlyConfig, fly
    from companion.progress import Progress

    config = FlyConfig(
        connect=args.connect, camera=args.camera, mission=args.mission, field=args.field, law=args.law,
        law_config=args.law_config, nominal=args.nominal, q=args.q, model=args.model, backend=args.backend,
        log_dir=args.log,
        auto_start=args.auto_start, max_flight_time_s=args.max_flight_time, max_speed_mps=args.max_speed,
        connect_timeout_s=args.connect_timeout, progress=not args.no_progress,
    )
    progress = Progress(enabled=True) if config.progress else None
    result = asyncio.run(fly(config, progress=progress))
    print(f"{result.outcome}: {result.frames} frames, {result.commands} speed commands; log {result.log_dir}")
    return result.exit_code
