"""Fixtures for the ground-tools tests: small synthetic fields and simulated flight logs.

Frames are rendered by the bridge's camera emulator (sitl_bridge.camera.emulator) at poses along a lawnmower path,
and logged with the companion's FlightLogWriter, so a flight is simulated without the MAVLink loop.
Imported by tests/test_ground_*.py.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from companion.log.flight_log import FlightLogWriter
from mission.camera import CameraModel
from mission.geodesy import WGS84, transformer


@dataclass(frozen=True)
class FieldInfo:
    folder: Path
    transform: object  # rasterio Affine of the orthomosaic
    crs: object  # pyproj CRS
    size_m: tuple[float, float]


def open_field(folder: Path) -> FieldInfo:
    import rasterio
    from pyproj import CRS

    with rasterio.open(folder / "orthomosaic.tif") as src:
        return FieldInfo(
            folder=folder,
            transform=src.transform,
            crs=CRS.from_wkt(src.crs.to_wkt()),
            size_m=(src.width * src.transform.a, src.height * -src.transform.e),
        )


def synthetic_field(
    folder: Path, *, seed: int = 1, size_m=(12.0, 16.0), origin=(50.6146, 6.9898), labels: bool = True
) -> FieldInfo:
    from mission.synth import write_synthetic_field

    write_synthetic_field(folder, seed=seed, size_m=size_m, origin=origin)
    if not labels:
        (folder / "labels.tif").unlink()
    return open_field(folder)


def copy_field(src: FieldInfo, dst: Path, *, labels: bool = True) -> FieldInfo:
    shutil.copytree(src.folder, dst)
    if not labels:
        (dst / "labels.tif").unlink()
    return open_field(dst)


def lawnmower_poses(
    field: FieldInfo, camera: CameraModel, *, speed: float
) -> list[tuple[float, float, float]]:
    """(east, north, yaw) once per frame interval along north-south lanes covering the field."""
    t = field.transform
    width_m, height_m = field.size_m
    south = t.f - height_m
    poses = []
    step = speed / camera.frame_rate_hz
    for i, x in enumerate(np.arange(camera.lane_spacing_m / 2, width_m, camera.lane_spacing_m)):
        ys = np.arange(0.0, height_m + 1e-9, step)
        for y in ys[::-1] if i % 2 else ys:
            poses.append((t.c + x, south + y, 180.0 if i % 2 else 0.0))
    return poses


def write_flight(
    folder: Path,
    field: FieldInfo,
    *,
    speed: float = 2.0,
    blur: bool = True,
    camera: CameraModel | None = None,
    metadata: dict | None = None,
    poses: list[tuple[float, float, float]] | None = None,
) -> Path:
    """Simulate a flight over `field` into a flight log folder, as the bridge and the companion would."""
    from sitl_bridge.camera.emulator import CameraEmulator, CameraPose

    camera = camera or CameraModel()
    emulator = CameraEmulator.from_file(field.folder / "orthomosaic.tif", camera)
    to_wgs = transformer(field.crs, WGS84)
    meta = {"camera": camera.as_dict(), "law": {"kind": "constant", "nominal": speed}}
    meta.update(metadata or {})
    with FlightLogWriter(folder, meta) as writer:
        writer.event("mission_start", "starting the mission", t=0.0)
        seq = -1
        for seq, (east, north, yaw) in enumerate(poses or lawnmower_poses(field, camera, speed=speed)):
            lon, lat = to_wgs.transform(east, north)
            pose = CameraPose(lat=lat, lon=lon, alt=camera.altitude_m, yaw_deg=yaw, speed_mps=speed)
            writer.write_frame(
                {
                    "seq": seq,
                    "t": float(seq) / camera.frame_rate_hz,
                    "lat": lat,
                    "lon": lon,
                    "alt": camera.altitude_m,
                    "yaw": yaw,
                    "speed": speed,
                    "speed_cmd": speed,
                },
                emulator.render(pose, blur=blur),
            )
        writer.event("mission_finished", "mission complete", t=float(seq + 1) / camera.frame_rate_hz)
    return folder


class GreennessSegmenter:
    """A stand-in for the trained model in plumbing tests: excess green (2G - R - B) above a threshold is
    crop, everything else background; softmax-like probabilities. It never says weed."""

    def probabilities(self, rgb: np.ndarray) -> np.ndarray:
        rgb = rgb.astype(np.float32)
        exg = 2 * rgb[..., 1] - rgb[..., 0] - rgb[..., 2]
        p_crop = 1.0 / (1.0 + np.exp(-(exg - 40.0) / 8.0))
        probs = np.stack([1.0 - p_crop, p_crop, np.zeros_like(p_crop)], axis=-1)
        return probs.astype(np.float32)


def degrade_geotags(
    log: Path, *, sigma_m: float, seed: int = 0, time_constant_s: float = 10.0, heading_bias_deg: float = 0.0
) -> Path:
    """Give a simulated flight log's geotags the GNSS error a real receiver has, as the bridge's `--gps-noise`
    makes it (a first-order Gauss-Markov wander per axis, `sigma_m` standard deviation), and the heading a
    bias `heading_bias_deg`, keeping the exact pose as `true_lat` / `true_lon` / `true_alt` / `true_yaw`, the
    keys the companion logs from the bridge's camera header."""
    import json

    from pyproj import Geod

    geod = Geod(ellps="WGS84")
    rng = np.random.default_rng(seed)
    path = log / "frames.jsonl"
    records = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    error = rng.normal(0.0, sigma_m, 2)
    last_t = None
    for record in records:
        if last_t is not None:
            decay = np.exp(-(record["t"] - last_t) / time_constant_s)
            error = error * decay + sigma_m * np.sqrt(1.0 - decay * decay) * rng.normal(0.0, 1.0, 2)
        last_t = record["t"]
        record.update(
            true_lat=record["lat"], true_lon=record["lon"], true_alt=record["alt"], true_yaw=record["yaw"]
        )
        lon, lat, _ = geod.fwd(record["lon"], record["lat"], 90.0, float(error[0]))
        lon, lat, _ = geod.fwd(lon, lat, 0.0, float(error[1]))
        record["lat"], record["lon"] = lat, lon
        record["yaw"] = (record["yaw"] + heading_bias_deg) % 360.0
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    return log
