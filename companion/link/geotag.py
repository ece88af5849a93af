"""Geotagging, free of I/O: where the vehicle was at a frame's capture time, from timestamped telemetry.

`PositionHistory` keeps the last minute or so of GLOBAL_POSITION_INT samples and interpolates between
them (or extrapolates a little past the newest); `VehicleClock` maps this computer's monotonic clock to the
vehicle's time since boot, for cameras that stamp frames locally.
"""

from __future__ import annotations

import bisect
import math
from collections import deque
from dataclasses import dataclass

EARTH_RADIUS_M = 6378137.0
UNKNOWN_HEADING = 65535  # GLOBAL_POSITION_INT.hdg: UINT16_MAX when the vehicle does not know its heading


@dataclass(frozen=True)
class PositionSample:
    t: float  # vehicle time, s since boot
    lat: float
    lon: float
    alt: float  # m above home
    vn: float  # m/s
    ve: float
    yaw: float  # deg clockwise from north
    received: float = 0.0  # time.monotonic() here


@dataclass(frozen=True)
class Geotag:
    lat: float
    lon: float
    alt: float
    yaw: float
    speed: float
    source: str  # "interpolated", "extrapolated", "stale" or "none"
    gap_s: float  # how far from the nearest sample the answer lies


def _offset(lat: float, lon: float, north_m: float, east_m: float) -> tuple[float, float]:
    dlat = math.degrees(north_m / EARTH_RADIUS_M)
    dlon = math.degrees(east_m / (EARTH_RADIUS_M * max(1e-9, math.cos(math.radians(lat)))))
    return lat + dlat, lon + dlon


def _lerp_angle(a: float, b: float, w: float) -> float:
    diff = (b - a + 180.0) % 360.0 - 180.0
    return (a + w * diff) % 360.0


class PositionHistory:
    """The last minute or so of positions, to geotag a frame with where the vehicle was at capture time."""

    def __init__(self, maxlen: int = 1200, max_extrapolation_s: float = 1.0):
        self._samples: deque[PositionSample] = deque(maxlen=maxlen)
        self.max_extrapolation_s = max_extrapolation_s

    def add(self, sample: PositionSample) -> None:
        if self._samples and sample.t < self._samples[-1].t - 5.0:
            self._samples.clear()  # the vehicle's clock went back: it rebooted
        elif self._samples and sample.t <= self._samples[-1].t:
            return
        self._samples.append(sample)

    @property
    def latest(self) -> PositionSample | None:
        return self._samples[-1] if self._samples else None

    def __len__(self) -> int:
        return len(self._samples)

    def at(self, t: float) -> Geotag:
        samples = self._samples
        if not samples:
            return Geotag(
                lat=math.nan,
                lon=math.nan,
                alt=math.nan,
                yaw=math.nan,
                speed=math.nan,
                source="none",
                gap_s=math.inf,
            )
        times = [s.t for s in samples]
        i = bisect.bisect_left(times, t)
        if i < len(samples) and samples[i].t == t:
            s = samples[i]
            return Geotag(
                lat=s.lat,
                lon=s.lon,
                alt=s.alt,
                yaw=s.yaw,
                speed=math.hypot(s.vn, s.ve),
                source="interpolated",
                gap_s=0.0,
            )
        if 0 < i < len(samples):
            a, b = samples[i - 1], samples[i]
            w = (t - a.t) / (b.t - a.t)
            return Geotag(
                lat=a.lat + w * (b.lat - a.lat),
                lon=a.lon + w * (b.lon - a.lon),
                alt=a.alt + w * (b.alt - a.alt),
                yaw=_lerp_angle(a.yaw, b.yaw, w),
                speed=(1 - w) * math.hypot(a.vn, a.ve) + w * math.hypot(b.vn, b.ve),
                source="interpolated",
                gap_s=min(t - a.t, b.t - t),
            )
        s = samples[-1] if i >= len(samples) else samples[0]
        dt = t - s.t
        if abs(dt) <= self.max_extrapolation_s:
            lat, lon = _offset(s.lat, s.lon, s.vn * dt, s.ve * dt)
            source = "extrapolated"
        else:
            lat, lon, source = s.lat, s.lon, "stale"
        return Geotag(
            lat=lat, lon=lon, alt=s.alt, yaw=s.yaw, speed=math.hypot(s.vn, s.ve), source=source, gap_s=abs(dt)
        )


class VehicleClock:
    """Maps this computer's monotonic clock to the vehicle's time since boot, from telemetry arrivals: the
    smallest (arrival - vehicle time) over a recent window is the offset with the least transport delay."""

    def __init__(self, window: int = 200):
        self._offsets: deque[float] = deque(maxlen=window)

    def observe(self, vehicle_t: float, local_t: float) -> None:
        if self._offsets and abs((local_t - vehicle_t) - min(self._offsets)) > 5.0:
            self._offsets.clear()  # reboot or clock jump
        self._offsets.append(local_t - vehicle_t)

    def to_vehicle(self, local_t: float) -> float | None:
        return local_t - min(self._offsets) if self._offsets else None


def parse_global_position_int(fields: dict, received: float) -> PositionSample:
    hdg = fields.get("hdg", UNKNOWN_HEADING)
    vn, ve = fields.get("vx", 0) / 100.0, fields.get("vy", 0) / 100.0
    if hdg == UNKNOWN_HEADING:
        yaw = math.degrees(math.atan2(ve, vn)) % 360.0
    else:
        yaw = hdg / 100.0
    return PositionSample(
        t=fields["time_boot_ms"] / 1000.0,
        lat=fields["lat"] / 1e7,
        lon=fields["lon"] / 1e7,
        alt=fields["relative_alt"] / 1000.0,
        vn=vn,
        ve=ve,
        yaw=yaw,
        received=received,
    )
