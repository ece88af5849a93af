"""How fast the SITL bridge simulates: dynamics alone, dynamics + camera (render, blur, encode), and the
whole bridge flying a lawn-mower survey at --speedup 100 with a camera client reading every frame.

Run: .venv/bin/python benchmarks/bench_sitl.py [--field DIR]   (default: a 40 x 60 m, 1 cm/px mosaic of
random texture written to a temporary folder; the cost does not depend on what the pixels show).
Prints simulated seconds per wall-clock second ("x real time").
"""

from __future__ import annotations

import argparse
import json
import math
import os
import socket
import struct
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ORIGIN = (50.6146, 6.9898)


def write_mosaic_field(folder: Path, size_m=(40.0, 60.0), gsd_m=0.01) -> Path:
    import cv2
    import rasterio
    from affine import Affine

    from mission.geodesy import WGS84, raster_crs_for, transformer

    folder.mkdir(parents=True, exist_ok=True)
    crs = raster_crs_for(*ORIGIN)
    cx, cy = transformer(WGS84, crs).transform(ORIGIN[1], ORIGIN[0])
    width, height = int(size_m[0] / gsd_m), int(size_m[1] / gsd_m)
    rng = np.random.default_rng(0)
    image = cv2.resize(rng.integers(0, 256, (height // 16, width // 16, 3), dtype=np.uint8), (width, height))
    left, top = cx - size_m[0] / 2, cy + size_m[1] / 2
    with rasterio.open(
        folder / "orthomosaic.tif",
        "w",
        driver="GTiff",
        width=width,
        height=height,
        count=3,
        dtype="uint8",
        crs=crs.to_wkt(),
        transform=Affine(gsd_m, 0, left, 0, -gsd_m, top),
    ) as dst:
        dst.write(np.moveaxis(image, -1, 0))
    to_wgs = transformer(crs, WGS84)
    ring = [
        list(to_wgs.transform(x, y))
        for x, y in [
            (left, top),
            (left + size_m[0], top),
            (left + size_m[0], top - size_m[1]),
            (left, top - size_m[1]),
        ]
    ]
    geometry = {"type": "Polygon", "coordinates": [ring + [ring[0]]]}
    (folder / "field.geojson").write_text(
        json.dumps(
            {
                "type": "FeatureCollection",
                "features": [{"type": "Feature", "properties": {}, "geometry": geometry}],
            }
        )
    )
    return folder


def lawnmower(vehicle, *, length=50.0, lanes=6, spacing=2.67, speed=5.0):
    from sitl_bridge.vehicle.mission_item import MissionItem

    items = [MissionItem(seq=0, frame=2, command=178, param1=1, param2=speed, param3=-1)]
    for lane in range(lanes):
        for north in (0.0, -length) if lane % 2 == 0 else (-length, 0.0):
            lat, lon = vehicle.frame.ned_to_wgs84(north + 5.0, lane * spacing - 6.0)
            items.append(
                MissionItem(
                    seq=len(items),
                    frame=6,
                    command=16,
                    param4=math.nan,
                    x=int(round(lat * 1e7)),
                    y=int(round(lon * 1e7)),
                    z=10.0,
                )
            )
    items.append(MissionItem(seq=len(items), frame=2, command=20))
    return items


def bench_inner(field: Path) -> None:
    from mission.camera import CameraModel
    from mission.frame_stream import encode_frame
    from sitl_bridge.camera.emulator import CameraEmulator, CameraPose
    from sitl_bridge.vehicle.params import ParamStore
    from sitl_bridge.vehicle.sim_vehicle import SimVehicle, VehicleConfig

    camera = CameraModel()
    t0 = time.perf_counter()
    emulator = CameraEmulator.from_file(field / "orthomosaic.tif", camera)
    print(
        f"mosaic load + reduce to {emulator.mosaic.gsd_m * 100:.2f} cm/px: {time.perf_counter() - t0:.2f} s "
        f"({emulator.mosaic.image.shape[1]} x {emulator.mosaic.image.shape[0]} px)"
    )
    for with_camera in (False, True):
        vehicle = SimVehicle(
            VehicleConfig(home_lat=ORIGIN[0], home_lon=ORIGIN[1], wind_speed=3.0, gps_noise_m=0.5),
            ParamStore(),
        )
        vehicle.navigator.set_mission(lawnmower(vehicle))
        vehicle.run_until(1.5)
        vehicle.commander.arm(vehicle.state, has_fix=True)
        vehicle.commander.mission_start(vehicle.state)
        frames, render_s = 0, 0.0
        start_t, wall = vehicle.t, time.perf_counter()
        next_frame = math.ceil(vehicle.t)
        while vehicle.commander.armed:
            vehicle.advance()
            vehicle.take_events()
            if with_camera and vehicle.t + 1e-9 >= next_frame:
                next_frame += 1
                if vehicle.state.alt > 0.5:
                    r0 = time.perf_counter()
                    lat, lon, alt = vehicle.true_position()
                    pose = CameraPose(
                        lat=lat,
                        lon=lon,
                        alt=alt,
                        yaw_deg=math.degrees(vehicle.state.yaw) % 360,
                        speed_mps=vehicle.state.ground_speed,
                    )
                    encode_frame({"seq": frames, "t": vehicle.t}, emulator.render(pose))
                    render_s += time.perf_counter() - r0
                    frames += 1
        elapsed = time.perf_counter() - wall
        sim = vehicle.t - start_t
        label = "dynamics + camera" if with_camera else "dynamics only    "
        extra = f", {frames} frames at {render_s / max(frames, 1) * 1000:.1f} ms each" if with_camera else ""
        print(
            f"{label}: {sim:.0f} s of flight in {elapsed:.2f} s wall = {sim / elapsed:,.0f} x real time "
            f"({sim / vehicle.config.step_s / elapsed:,.0f} steps/s{extra})"
        )


def bench_bridge(field: Path, speedup: float) -> None:
    os.environ["MAVLINK20"] = "1"
    from mission.frame_stream import FRAME_MAGIC, encode_ack
    from sitl_bridge.bridge import Bridge, BridgeConfig
    from sitl_bridge.clock import ClockMode

    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    listener = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)  # a GCS that only listens
    listener.bind(("127.0.0.1", port))
    listener.settimeout(0.2)
    bridge = Bridge(
        BridgeConfig(
            field_dir=field,
            home=ORIGIN,
            mavlink_url=f"udpout://127.0.0.1:{port}",
            camera_url="tcp://127.0.0.1:0",
            clock=ClockMode.SPEEDUP,
            speedup=speedup,
            exit_on_landed=True,
        )
    ).start()
    frames = []

    def camera_client() -> None:
        host, cport = bridge.camera_url[len("tcp://") :].rsplit(":", 1)
        with socket.create_connection((host, int(cport))) as sock:
            reader = sock.makefile("rb")
            try:
                while True:
                    assert reader.read(4) == FRAME_MAGIC
                    header = json.loads(reader.read(struct.unpack("<I", reader.read(4))[0]))
                    reader.read(struct.unpack("<I", reader.read(4))[0])
                    frames.append(header["seq"])
                    sock.sendall(encode_ack(header["seq"]))
            except (AssertionError, struct.error, OSError):
                pass

    client = threading.Thread(target=camera_client, daemon=True)
    client.start()
    drain = threading.Event()

    def drain_udp() -> None:
        while not drain.is_set():
            try:
                listener.recv(65536)
            except OSError:
                pass

    drainer = threading.Thread(target=drain_udp, daemon=True)
    drainer.start()
    time.sleep(0.3)
    vehicle = bridge.vehicle
    navigator, commander = vehicle.navigator, vehicle.commander
    # Arm and start through the commander directly: this measures the simulation, not a GCS.
    bridge.call_soon(
        lambda: (
            navigator.set_mission(lawnmower(vehicle)),
            commander.arm(vehicle.state, has_fix=True),
            commander.mission_start(vehicle.state),
        )
    )
    start_sim, wall = vehicle.t, time.perf_counter()
    while not bridge.finished and time.perf_counter() - wall < 120:
        time.sleep(0.05)
    elapsed = time.perf_counter() - wall
    sim = vehicle.t - start_sim
    bridge.stop()
    drain.set()
    listener.close()
    print(
        f"whole bridge at --speedup {speedup:g}: {sim:.0f} s of flight in {elapsed:.2f} s wall = "
        f"{sim / elapsed:.0f} x real time, {len(frames)} frames streamed (rgb8) and acked"
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--field", type=Path, help="a field folder with orthomosaic.tif")
    parser.add_argument("--speedup", type=float, default=100.0)
    args = parser.parse_args()
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    with tempfile.TemporaryDirectory() as tmp:
        field = args.field or write_mosaic_field(Path(tmp) / "field")
        bench_inner(field)
        bench_bridge(field, args.speedup)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
