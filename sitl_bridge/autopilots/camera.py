"""The camera on a real autopilot's simulated vehicle: its true pose in (the simulator's ground truth, not
the estimator's), one frame out at each frame instant of its simulated time.

The pose of an instant is interpolated between the two truth samples around it (25 Hz of simulated time).
- PX4's SIH sends HIL_STATE_QUATERNION with time_usec 0, so a sample's time is that of the
  HIL_ACTUATOR_CONTROLS before it on the same link (200 Hz, PX4's boot clock): a sample may be up to 5 ms
  older than its stamp, 3 cm at 6 m/s.
- ArduCopter SITL sends SIM_STATE (its physics' state, no time stamp) right after the SYSTEM_TIME it asked
  for at the same rate, in the same loop (ArduPilot's message-interval buckets): one 400 Hz loop at most.
Frames go out on the same stream, with the same header, as the built-in vehicle's; nothing waits for their
acks (neither autopilot's clock waits for a MAVLink client).
"""

from __future__ import annotations

import asyncio
import logging
import math
from dataclasses import dataclass

from mission.camera import CameraModel
from mission.frame_stream import encode_frame
from sitl_bridge.camera.emulator import CameraEmulator, CameraPose
from sitl_bridge.camera.header import frame_header
from sitl_bridge.camera.stream import CameraStreamServer
from sitl_bridge.dialect import mavlink

log = logging.getLogger(__name__)

AIRBORNE_ALT_M = 0.5  # as the built-in vehicle: no frames on the ground


@dataclass(frozen=True)
class TruthSample:
    """One HIL_STATE_QUATERNION: vehicle seconds since boot, WGS84 degrees, metres above home, radians,
    m/s north / east / down."""

    t: float
    lat: float
    lon: float
    alt: float
    roll: float
    pitch: float
    yaw: float
    vn: float
    ve: float
    vd: float

    @property
    def ground_speed(self) -> float:
        return math.hypot(self.vn, self.ve)


def truth_sample(msg, t: float, home_amsl: float) -> TruthSample:
    """A HIL_STATE_QUATERNION message taken at vehicle time t as a TruthSample (its attitude quaternion as
    roll, pitch, yaw)."""
    w, x, y, z = msg.attitude_quaternion
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return TruthSample(
        t=t,
        lat=msg.lat / 1e7,
        lon=msg.lon / 1e7,
        alt=msg.alt / 1000.0 - home_amsl,
        roll=roll,
        pitch=pitch,
        yaw=yaw,
        vn=msg.vx / 100.0,
        ve=msg.vy / 100.0,
        vd=msg.vz / 100.0,
    )


def sim_state_sample(msg, t: float, home_amsl: float) -> TruthSample:
    """ArduPilot's SIM_STATE taken at vehicle time t as a TruthSample (its lat_int / lon_int, degE7)."""
    return TruthSample(
        t=t,
        lat=msg.lat_int / 1e7,
        lon=msg.lon_int / 1e7,
        alt=msg.alt - home_amsl,
        roll=msg.roll,
        pitch=msg.pitch,
        yaw=msg.yaw,
        vn=msg.vn,
        ve=msg.ve,
        vd=msg.vd,
    )


def interpolate(a: TruthSample, b: TruthSample, t: float) -> TruthSample:
    """The sample at time t between a and b (linear; angles the short way round)."""
    if b.t <= a.t:
        return b
    f = min(1.0, max(0.0, (t - a.t) / (b.t - a.t)))

    def mix(u: float, v: float) -> float:
        return u + (v - u) * f

    def mix_angle(u: float, v: float) -> float:
        return u + math.remainder(v - u, 2 * math.pi) * f

    return TruthSample(
        t=t,
        lat=mix(a.lat, b.lat),
        lon=mix(a.lon, b.lon),
        alt=mix(a.alt, b.alt),
        roll=mix_angle(a.roll, b.roll),
        pitch=mix_angle(a.pitch, b.pitch),
        yaw=mix_angle(a.yaw, b.yaw),
        vn=mix(a.vn, b.vn),
        ve=mix(a.ve, b.ve),
        vd=mix(a.vd, b.vd),
    )


class TruePoseCamera(asyncio.DatagramProtocol):
    """Listens for the simulator's truth stream; renders and streams a frame at every frame instant the
    vehicle is airborne. `latest` is the newest truth sample (the simulated clock of the whole run), `armed`
    what the autopilot's latest HEARTBEAT says."""

    def __init__(
        self,
        emulator: CameraEmulator,
        server: CameraStreamServer,
        *,
        camera: CameraModel,
        home_amsl: float,
        blur: bool = True,
        encoding: str = "rgb8",
        source: str,
    ):
        self.emulator, self.server, self.camera = emulator, server, camera
        self.home_amsl, self.blur, self.encoding, self.source = home_amsl, blur, encoding, source
        self.parser = mavlink.MAVLink(None)
        self.parser.robust_parsing = True  # a dialect message it does not know is skipped, not fatal
        self.latest: TruthSample | None = None
        self.armed: bool | None = None  # from the autopilot's HEARTBEAT on the same link
        self.frames_taken = 0
        self._next_t: float | None = None
        self._clock_s: float | None = None
        self._rendering = False

    def datagram_received(self, data: bytes, addr) -> None:  # PX4's truth stream (UDP)
        self.received(data)

    def received(self, data: bytes) -> None:
        """Bytes of the truth link, as they come."""
        try:
            messages = self.parser.parse_buffer(data) or []
        except mavlink.MAVError as exc:
            log.debug("truth stream: %s", exc)
            return
        for msg in messages:
            if msg.get_type() != "BAD_DATA":
                self.on_message(msg)

    def on_message(self, msg) -> None:
        kind = msg.get_type()
        if kind == "HIL_ACTUATOR_CONTROLS":  # PX4: 200 Hz, stamped with its boot clock
            self._clock_s = msg.time_usec / 1e6
        elif kind == "SYSTEM_TIME":  # ArduPilot: just before each SIM_STATE
            self._clock_s = msg.time_boot_ms / 1e3
        elif kind == "HEARTBEAT" and msg.autopilot != mavlink.MAV_AUTOPILOT_INVALID:
            self.armed = bool(msg.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
        elif kind == "HIL_STATE_QUATERNION":
            # PX4 leaves its time_usec 0: the sample is as of the latest actuator stamp (5 ms at most)
            t = msg.time_usec / 1e6 if msg.time_usec else self._clock_s
            if t is not None:
                self._on_sample(truth_sample(msg, t, self.home_amsl))
        elif kind == "SIM_STATE" and self._clock_s is not None:
            self._on_sample(sim_state_sample(msg, self._clock_s, self.home_amsl))

    def _on_sample(self, sample: TruthSample) -> None:
        previous, self.latest = self.latest, sample
        interval = self.camera.frame_interval_s
        if previous is None or sample.t < previous.t:  # the first sample, or the simulator restarted
            self._next_t = (math.floor(sample.t / interval) + 1) * interval
            return
        if sample.t + 1e-9 < self._next_t:
            return
        instant = self._next_t
        self._next_t = (math.floor(sample.t / interval + 1e-9) + 1) * interval
        at = interpolate(previous, sample, instant)
        if at.alt < AIRBORNE_ALT_M:
            return
        if self._rendering:  # the previous frame still renders: this instant is skipped
            return
        self._rendering = True
        asyncio.get_running_loop().create_task(self._take(at))

    async def _take(self, at: TruthSample) -> None:
        try:
            pose = CameraPose(
                lat=at.lat,
                lon=at.lon,
                alt=at.alt,
                yaw_deg=math.degrees(at.yaw) % 360.0,
                speed_mps=at.ground_speed,
            )
            image = await asyncio.get_running_loop().run_in_executor(
                None, lambda: self.emulator.render(pose, blur=self.blur)
            )
            header = frame_header(
                self.frames_taken,
                at.t,
                pose,
                roll_deg=math.degrees(at.roll),
                pitch_deg=math.degrees(at.pitch),
                vel_ned=(at.vn, at.ve, at.vd),
                camera=self.camera,
                exposure_s=self.emulator.exposure_s,
                blur=self.blur,
                source=self.source,
            )
            self.server.broadcast(encode_frame(header, image, self.encoding))
            self.frames_taken += 1
        finally:
            self._rendering = False
