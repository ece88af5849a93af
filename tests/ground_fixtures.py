"""Fixtures for the ground-tools tests: a tiny field, a nadir renderer and simulated flight logs.

The renderer is the inverse of the stitcher's frame geometry (ground_tools.stitch): it samples a field's
orthomosaic at a pose, so a flight can be simulated without the bridge. Imported by tests/test_ground_*.py.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from companion.flight_log import FlightLogWriter
from ground_tools.stitch import FramePose, frame_to_ground
from mission.camera import CameraModel
from mission.geodesy import WGS84, raster_crs_for, transformer
from mission.motion_blur import blur_length_px, motion_blur

ORIGIN = (50.6146, 6.9898)  # a field near Bonn, as in the geodesy tests


@dataclass(frozen=True)
class TinyField:
    folder: Path
    rgb: np.ndarray
    labels: np.ndarray
    transform: object  # rasterio Affine
    crs: object  # pyproj CRS


def make_field(folder: Path, *, seed: int = 7, size_m=(12.0, 16.0), gsd_m: float = 0.01,
               origin=ORIGIN, with_labels: bool = True) -> TinyField:
    """A field folder: soil texture with crop rows (green) and weeds (red-green blobs), 1 cm GSD."""
    import cv2
    import rasterio
    from rasterio.transform import from_origin

    rng = np.random.default_rng(seed)
    width, height = int(round(size_m[0] / gsd_m)), int(round(size_m[1] / gsd_m))
    crs = raster_crs_for(*origin)
    east0, north0 = transformer(WGS84, crs).transform(origin[1], origin[0])
    west, north = math.floor(east0) , math.floor(north0) + size_m[1]
    transform = from_origin(west, north, gsd_m, gsd_m)
    noise = cv2.GaussianBlur(rng.normal(0, 1, (height, width)).astype(np.float32), (0, 0), 6)
    noise /= noise.std() + 1e-6
    soil = np.stack([120 + 18 * noise, 90 + 14 * noise, 60 + 10 * noise], axis=-1)
    labels = np.zeros((height, width), np.uint8)
    for col in np.arange(0.5, size_m[0], 0.6):  # crop rows along north
        for row in np.arange(0.3, size_m[1], 0.35):
            cx = int((col + rng.normal(0, 0.03)) / gsd_m)
            cy = int((row + rng.normal(0, 0.03)) / gsd_m)
            cv2.circle(labels, (cx, cy), int(rng.uniform(4, 8)), 1, -1)
    for _ in range(int(size_m[0] * size_m[1] / 3)):
        cx, cy = int(rng.uniform(0, width)), int(rng.uniform(0, height))
        cv2.ellipse(labels, (cx, cy), (int(rng.uniform(3, 7)), int(rng.uniform(3, 6))), rng.uniform(0, 180),
                    0, 360, 2, -1)
    rgb = soil.copy()
    rgb[labels == 1] = (40, 150, 45)
    rgb[labels == 2] = (110, 160, 40)
    rgb += 6 * noise[..., None]
    rgb = cv2.GaussianBlur(rgb.astype(np.float32), (0, 0), 1.0)
    rgb = np.clip(rgb, 0, 255).astype(np.uint8)
    folder.mkdir(parents=True, exist_ok=True)
    profile = {"driver": "GTiff", "width": width, "height": height, "crs": rasterio.crs.CRS.from_wkt(crs.to_wkt()),
               "transform": transform}
    with rasterio.open(folder / "orthomosaic.tif", "w", count=3, dtype="uint8", **profile) as dst:
        dst.write(np.moveaxis(rgb, -1, 0))
    if with_labels:
        with rasterio.open(folder / "labels.tif", "w", count=1, dtype="uint8", **profile) as dst:
            dst.write(labels[None])
    to_wgs = transformer(crs, WGS84)
    ring = [to_wgs.transform(x, y) for x, y in
            [(west, north - size_m[1]), (west + size_m[0], north - size_m[1]), (west + size_m[0], north),
             (west, north), (west, north - size_m[1])]]
    geojson = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [ring]}}]}
    (folder / "field.geojson").write_text(json.dumps(geojson))
    return TinyField(folder=folder, rgb=rgb, labels=labels, transform=transform, crs=crs)


def open_field(folder: Path) -> TinyField:
    """A field folder written by anyone (e.g. mission.synth), loaded for rendering."""
    import rasterio
    from pyproj import CRS

    with rasterio.open(folder / "orthomosaic.tif") as src:
        rgb = np.moveaxis(src.read([1, 2, 3]), 0, -1)
        transform, crs = src.transform, CRS.from_wkt(src.crs.to_wkt())
    labels = None
    if (folder / "labels.tif").exists():
        with rasterio.open(folder / "labels.tif") as src:
            labels = src.read(1)
    return TinyField(folder=folder, rgb=rgb, labels=labels, transform=transform, crs=crs)


def synthetic_field(folder: Path, *, seed: int = 1, size_m=(12.0, 16.0)) -> TinyField:
    from mission.synth import write_synthetic_field

    write_synthetic_field(folder, seed=seed, size_m=size_m)
    return open_field(folder)


def render_frame(field: TinyField, pose: FramePose, camera: CameraModel) -> np.ndarray:
    """The nadir frame a camera at `pose` sees (bilinear), OpenCV pixel-centre convention."""
    import cv2

    t = field.transform
    ground_to_ortho = np.array([[1 / t.a, 0, -t.c / t.a - 0.5], [0, 1 / t.e, -t.f / t.e - 0.5], [0, 0, 1]])
    frame_to_ortho = ground_to_ortho @ frame_to_ground(pose, camera.width_px, camera.height_px)
    return cv2.warpAffine(field.rgb, frame_to_ortho[:2], (camera.width_px, camera.height_px),
                          flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_REFLECT)


def lawnmower_poses(field: TinyField, camera: CameraModel, *, speed: float) -> list[tuple[float, float, float]]:
    """(east, north, yaw) once per frame interval along north-south lanes covering the field."""
    t = field.transform
    height_m = field.rgb.shape[0] * abs(t.e)
    width_m = field.rgb.shape[1] * t.a
    south = t.f - height_m
    poses = []
    step = speed / camera.frame_rate_hz
    lanes = np.arange(camera.lane_spacing_m / 2, width_m, camera.lane_spacing_m)
    for i, x in enumerate(lanes):
        ys = np.arange(0.0, height_m + 1e-9, step)
        if i % 2:
            ys = ys[::-1]
        for y in ys:
            poses.append((t.c + x, south + y, 0.0 if i % 2 == 0 else 180.0))
    return poses


def write_flight(folder: Path, field: TinyField, *, speed: float = 2.0, blur: bool = True,
                 camera: CameraModel | None = None, metadata: dict | None = None) -> Path:
    """Simulate a lawnmower flight over `field` into a flight log folder, as the companion would."""
    camera = camera or CameraModel()
    to_wgs = transformer(field.crs, WGS84)
    length = blur_length_px(speed) if blur else 1.0
    meta = {"camera": camera.as_dict(), "law": {"name": "constant"}, "nominal_speed": speed}
    meta.update(metadata or {})
    with FlightLogWriter(folder, meta) as writer:
        for seq, (east, north, yaw) in enumerate(lawnmower_poses(field, camera, speed=speed)):
            pose = FramePose(east=east, north=north, yaw_deg=yaw, gsd_m=camera.gsd_m)
            image = motion_blur(render_frame(field, pose, camera), length)
            lon, lat = to_wgs.transform(east, north)
            writer.write_frame({"seq": seq, "t": float(seq) / camera.frame_rate_hz, "lat": lat, "lon": lon,
                                "alt": camera.altitude_m, "yaw": yaw, "speed": speed, "speed_cmd": speed}, image)
    return folder
