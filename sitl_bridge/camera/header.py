"""A frame's header on the camera stream (mission/frame_stream.py): the true pose and motion it was
rendered at, for the companion's geotag, the oracle and `overfomo gcp`. One builder for every vehicle the
camera rides on: the built-in one and a real autopilot's simulator."""

from __future__ import annotations

import math

from mission.camera import CameraModel
from sitl_bridge.camera.emulator import CameraPose, frame_blur_px, frame_gsd_m


def frame_header(
    seq: int,
    t: float,
    pose: CameraPose,
    *,
    roll_deg: float,
    pitch_deg: float,
    vel_ned: tuple[float, float, float],
    camera: CameraModel,
    exposure_s: float | None,
    blur: bool,
    source: str,
    **extra,
) -> dict:
    """`t`: vehicle seconds since boot; `vel_ned`: m/s north, east, down; `extra`: what the vehicle adds
    (its mode, its mission item)."""
    vn, ve, vd = vel_ned
    return {
        "seq": seq,
        "t": round(t, 6),
        "lat": pose.lat,
        "lon": pose.lon,
        "alt": pose.alt,
        "yaw": pose.yaw_deg,
        "speed": pose.speed_mps,
        "roll": roll_deg,
        "pitch": pitch_deg,
        "vn": vn,
        "ve": ve,
        "vd": vd,
        "course": math.degrees(math.atan2(ve, vn)) % 360.0,
        "gsd_m": frame_gsd_m(camera, pose.alt),
        **extra,
        "source": source,
        "blur_px": round(frame_blur_px(camera, pose.speed_mps, pose.alt, exposure_s), 3) if blur else 0.0,
    }
