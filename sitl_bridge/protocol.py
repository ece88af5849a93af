"""The autopilot's MAVLink side, as PX4 presents itself: identity, heartbeat and telemetry streams,
commands with COMMAND_ACK, parameters, the mission protocol, STATUSTEXT, and optional MAVLink 2 signing.

Links are UDP endpoints: `udpout://HOST:PORT` sends to a fixed address (PX4 SITL's default toward
127.0.0.1:14540) and answers whoever talks back; `udpin://HOST:PORT` (or `udp://`) listens and answers the
last sender. Every link carries the same telemetry; a reply goes out on the link its request came in on.
Telemetry rates are in wall-clock time (a client sees the usual rates whatever the speed-up), stamped with
simulated time (time_boot_ms).
"""

from __future__ import annotations

import asyncio
import hashlib
import logging
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import urlparse

os.environ["MAVLINK20"] = "1"  # before pymavlink: MAVLink 2 framing (signing, extensions)

from pymavlink.dialects.v20 import common as mavlink  # noqa: E402

from mission.errors import UserError  # noqa: E402
from sitl_bridge import navigator as nav  # noqa: E402
from sitl_bridge.mission import TYPE_MISSION, MissionTransfer, Outgoing  # noqa: E402
from sitl_bridge.params import PARAM_INT32, ParamError, ParamStore  # noqa: E402
from sitl_bridge.vehicle import SimVehicle  # noqa: E402

log = logging.getLogger(__name__)

SIGNING_EPOCH = 1420070400  # 2015-01-01, the MAVLink signing timestamp origin
FORCE_MAGIC = 21196  # param2 of ARM_DISARM that forces it
PX4_VERSION = (1, 14, 0)

# Wall-clock intervals of the telemetry streams (PX4's rates on its 14540 link, roughly).
DEFAULT_STREAMS_S: dict[str, float] = {
    "HEARTBEAT": 1.0,
    "SYS_STATUS": 1.0,
    "BATTERY_STATUS": 2.0,
    "GLOBAL_POSITION_INT": 0.1,
    "LOCAL_POSITION_NED": 0.1,
    "ATTITUDE": 0.05,
    "ATTITUDE_QUATERNION": 0.1,
    "GPS_RAW_INT": 0.2,
    "VFR_HUD": 0.25,
    "EXTENDED_SYS_STATE": 0.5,
    "HOME_POSITION": 2.0,
    "MISSION_CURRENT": 1.0,
    "SYSTEM_TIME": 1.0,
}

CAPABILITIES = (
    mavlink.MAV_PROTOCOL_CAPABILITY_MISSION_INT
    | mavlink.MAV_PROTOCOL_CAPABILITY_COMMAND_INT
    | mavlink.MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_BYTEWISE
    | mavlink.MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_GLOBAL_INT
    | mavlink.MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_LOCAL_NED
    | mavlink.MAV_PROTOCOL_CAPABILITY_MAVLINK2
    | mavlink.MAV_PROTOCOL_CAPABILITY_MISSION_FENCE
    | mavlink.MAV_PROTOCOL_CAPABILITY_MISSION_RALLY
)

SENSORS = (
    mavlink.MAV_SYS_STATUS_SENSOR_3D_GYRO | mavlink.MAV_SYS_STATUS_SENSOR_3D_ACCEL
    | mavlink.MAV_SYS_STATUS_SENSOR_3D_MAG | mavlink.MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE
    | mavlink.MAV_SYS_STATUS_SENSOR_GPS | mavlink.MAV_SYS_STATUS_SENSOR_ANGULAR_RATE_CONTROL
    | mavlink.MAV_SYS_STATUS_SENSOR_ATTITUDE_STABILIZATION | mavlink.MAV_SYS_STATUS_SENSOR_YAW_POSITION
    | mavlink.MAV_SYS_STATUS_SENSOR_Z_ALTITUDE_CONTROL | mavlink.MAV_SYS_STATUS_SENSOR_XY_POSITION_CONTROL
    | mavlink.MAV_SYS_STATUS_SENSOR_MOTOR_OUTPUTS | mavlink.MAV_SYS_STATUS_AHRS
    | mavlink.MAV_SYS_STATUS_SENSOR_BATTERY
)


def load_signing_key(path: str | Path) -> bytes:
    """A 32-byte key from a file: 64 hex digits, or any passphrase (its SHA-256, as MAVProxy derives it)."""
    path = Path(path)
    try:
        text = path.read_bytes().strip()
    except OSError as exc:
        raise UserError(f"{path}: cannot read the signing key: {exc.strerror}") from None
    if not text:
        raise UserError(f"{path}: the signing key file is empty")
    try:
        decoded = bytes.fromhex(text.decode("ascii"))
        if len(decoded) == 32:
            return decoded
    except (UnicodeDecodeError, ValueError):
        pass
    return hashlib.sha256(text).digest()


def parse_link_url(url: str) -> tuple[str, str, int]:
    """'udpout://HOST:PORT' | 'udpin://HOST:PORT' | 'udp://HOST:PORT' -> (mode 'out' | 'in', host, port)."""
    parsed = urlparse(url)
    scheme = parsed.scheme.lower()
    if scheme not in ("udpout", "udpin", "udp") or parsed.port is None:
        raise UserError(f"MAVLink link {url!r} must look like udpout://HOST:PORT or udpin://HOST:PORT")
    host = parsed.hostname or "0.0.0.0"
    return ("out" if scheme == "udpout" else "in"), host, int(parsed.port)


class _Datagrams(asyncio.DatagramProtocol):
    def __init__(self, link: Link):
        self.link = link

    def datagram_received(self, data: bytes, addr) -> None:
        self.link.received(data, addr)

    def error_received(self, exc: Exception) -> None:  # e.g. ICMP port unreachable: nobody listens yet
        log.debug("link %s: %s", self.link.url, exc)


class Link:
    """One UDP MAVLink endpoint with its own parser, sequence numbers and signing state."""

    def __init__(self, url: str, index: int, owner: AutopilotProtocol):
        self.url = url
        self.mode, self.host, self.port = parse_link_url(url)
        self.index = index
        self.owner = owner
        self.remote: tuple[str, int] | None = (self.host, self.port) if self.mode == "out" else None
        self.transport: asyncio.DatagramTransport | None = None
        self.out = self._new_mav()
        self.parser = self._new_mav()
        self.received_count = 0
        self.rejected_count = 0

    def _new_mav(self) -> mavlink.MAVLink:
        mav = mavlink.MAVLink(None, srcSystem=self.owner.sysid, srcComponent=self.owner.compid)
        mav.robust_parsing = True
        key = self.owner.signing_key
        if key is not None:
            mav.signing.secret_key = key
            mav.signing.link_id = self.index & 0xFF
            mav.signing.sign_outgoing = True
            mav.signing.timestamp = int((time.time() - SIGNING_EPOCH) * 100_000)
        return mav

    async def open(self) -> None:
        loop = asyncio.get_running_loop()
        if self.mode == "out":
            self.transport, _ = await loop.create_datagram_endpoint(
                lambda: _Datagrams(self), local_addr=("0.0.0.0" if self.host != "127.0.0.1" else "127.0.0.1", 0))
        else:
            try:
                self.transport, _ = await loop.create_datagram_endpoint(
                    lambda: _Datagrams(self), local_addr=(self.host, self.port))
            except OSError as exc:
                raise UserError(f"cannot listen on {self.url}: {exc.strerror}") from None
            self.port = self.transport.get_extra_info("sockname")[1]

    @property
    def address(self) -> str:
        return f"udp{self.mode}://{self.host}:{self.port}"

    def received(self, data: bytes, addr) -> None:
        try:
            messages = self.parser.parse_buffer(data) or []
        except Exception as exc:  # noqa: BLE001 - the parser can throw on garbage; a fresh one recovers
            log.debug("link %s: unparsable datagram (%s)", self.url, exc)
            self.parser = self._new_mav()
            self.rejected_count += 1
            return
        good = [m for m in messages if m.get_type() not in ("BAD_DATA", "UNKNOWN")]
        self.rejected_count += len(messages) - len(good)
        if not good:
            return
        if self.mode == "in" or self.remote is None or addr != self.remote:
            self.remote = addr  # answer whoever talks to us (PX4 locks onto the GCS's address the same way)
        for msg in good:
            self.received_count += 1
            try:
                self.owner.handle(self, msg)
            except Exception:  # noqa: BLE001 - one malformed request must not take the vehicle down
                log.exception("link %s: error handling %s", self.url, msg.get_type())

    def send(self, msg) -> None:
        if self.transport is None or self.remote is None or self.transport.is_closing():
            return
        try:
            buf = msg.pack(self.out)
        except Exception:  # noqa: BLE001 - a value out of range for its field: log, never crash
            log.exception("cannot encode %s", msg.get_type())
            return
        self.out.seq = (self.out.seq + 1) % 256
        self.transport.sendto(buf, self.remote)

    def close(self) -> None:
        if self.transport is not None:
            self.transport.close()


@dataclass(frozen=True, kw_only=True)
class ProtocolConfig:
    sysid: int = 1
    compid: int = 1
    mission_retry_s: float = 0.25
    mission_max_retries: int = 25
    signing_key: bytes | None = None


def _i32(value: float) -> int:
    return int(max(-2**31, min(2**31 - 1, round(value))))


def _int(value: float, default: int = 0) -> int:
    """A command parameter as an int (NaN, as MAVSDK sends for 'unused', gives the default)."""
    return int(value) if math.isfinite(value) else default


def _param_float(value: float, param_type: int) -> float:
    """PX4 sends integer parameters bytewise: the int32's bytes in the float field."""
    if param_type == PARAM_INT32:
        import struct

        return struct.unpack("<f", struct.pack("<i", int(value)))[0]
    return float(value)


def _param_from_wire(value: float, param_type: int) -> float:
    if param_type == PARAM_INT32:
        import struct

        return float(struct.unpack("<i", struct.pack("<f", value))[0])
    return float(value)


class AutopilotProtocol:
    """Turns MAVLink in into vehicle actions and vehicle state into MAVLink out."""

    def __init__(self, vehicle: SimVehicle, params: ParamStore, config: ProtocolConfig | None = None):
        self.config = config or ProtocolConfig()
        self.sysid, self.compid = self.config.sysid, self.config.compid
        self.signing_key = self.config.signing_key
        self.vehicle = vehicle
        self.params = params
        self.missions = MissionTransfer(retry_s=self.config.mission_retry_s,
                                        max_retries=self.config.mission_max_retries)
        self.links: list[Link] = []
        self.intervals = dict(DEFAULT_STREAMS_S)
        self._next_due: dict[str, float] = {}
        self._partner_links: dict[tuple[int, int], Link] = {}  # where each sender was last heard
        self._builders = {
            "HEARTBEAT": self.heartbeat, "SYS_STATUS": self.sys_status, "BATTERY_STATUS": self.battery_status,
            "GLOBAL_POSITION_INT": self.global_position_int, "LOCAL_POSITION_NED": self.local_position_ned,
            "ATTITUDE": self.attitude, "ATTITUDE_QUATERNION": self.attitude_quaternion,
            "GPS_RAW_INT": self.gps_raw_int, "VFR_HUD": self.vfr_hud,
            "EXTENDED_SYS_STATE": self.extended_sys_state, "HOME_POSITION": self.home_position,
            "MISSION_CURRENT": self.mission_current, "SYSTEM_TIME": self.system_time,
            "AUTOPILOT_VERSION": self.autopilot_version, "PROTOCOL_VERSION": self.protocol_version,
            "ALTITUDE": self.altitude,
        }
        self._id_to_name = {}
        for name in self._builders:
            msg_id = getattr(mavlink, f"MAVLINK_MSG_ID_{name}", None)
            if msg_id is not None:
                self._id_to_name[msg_id] = name

    @property
    def navigator(self) -> nav.Navigator:
        return self.vehicle.navigator

    async def open(self, urls: list[str]) -> None:
        for url in urls:
            link = Link(url, len(self.links), self)
            await link.open()
            self.links.append(link)

    def close(self) -> None:
        for link in self.links:
            link.close()

    # -- sending -------------------------------------------------------------------------------------------
    def send_all(self, msg) -> None:
        for link in self.links:
            link.send(msg)

    def _send_outgoing(self, link: Link, items: list[Outgoing]) -> None:
        for item in items:
            encoder = getattr(mavlink, f"MAVLink_{item.name.lower()}_message")
            link.send(encoder(**item.fields))

    def statustext(self, severity: int, text: str) -> None:
        self.send_all(mavlink.MAVLink_statustext_message(severity, text[:50].encode()))

    def tick(self, wall_now: float) -> None:
        """Send the telemetry streams that are due, and re-request missing mission items."""
        for name, interval in self.intervals.items():
            if interval <= 0:
                continue
            due = self._next_due.get(name, 0.0)
            if wall_now >= due:
                self._next_due[name] = max(due + interval, wall_now - interval) if due else wall_now + interval
                try:
                    self.send_all(self._builders[name]())
                except Exception:  # noqa: BLE001 - one bad value must not stop the telemetry
                    log.exception("cannot build %s", name)
        partner = self.missions.upload_partner
        retries = self.missions.tick(wall_now)
        if retries and partner is not None:
            self._send_outgoing(self._link_for(partner), retries)

    def _link_for(self, partner) -> Link:
        return self._partner_links.get(partner, self.links[0])

    def send_state_now(self) -> None:
        """A burst of the pose messages (after a lockstep frame: the client's state matches the frame)."""
        for name in ("GLOBAL_POSITION_INT", "LOCAL_POSITION_NED", "ATTITUDE", "VFR_HUD"):
            self.send_all(self._builders[name]())

    def on_navigator_events(self, events: list) -> None:
        for event in events:
            if isinstance(event, nav.ItemReached):
                self.send_all(mavlink.MAVLink_mission_item_reached_message(event.seq))
            elif isinstance(event, nav.CurrentChanged):
                self.send_all(self.mission_current())
            elif isinstance(event, nav.Text):
                self.statustext(event.severity, event.text)
            elif isinstance(event, (nav.ModeChanged, nav.Landed, nav.Disarmed)):
                self.send_all(self.heartbeat())
                self.send_all(self.extended_sys_state())
                if isinstance(event, nav.ModeChanged):
                    self.send_all(self.mission_current())

    def camera_image_captured(self, seq: int, pose_lat: float, pose_lon: float, alt: float, yaw_deg: float,
                              t: float) -> None:
        half = math.radians(yaw_deg) / 2.0
        q = [math.cos(half), 0.0, 0.0, math.sin(half)]
        home_amsl = self.navigator.home_amsl
        self.send_all(mavlink.MAVLink_camera_image_captured_message(
            time_boot_ms=self._boot_ms(), time_utc=int(time.time() * 1e6), camera_id=0,
            lat=_i32(pose_lat * 1e7), lon=_i32(pose_lon * 1e7), alt=_i32((home_amsl + alt) * 1000),
            relative_alt=_i32(alt * 1000), q=q, image_index=seq, capture_result=1,
            file_url=f"frame-{seq:06d}".encode()))

    # -- message builders ----------------------------------------------------------------------------------
    def _boot_ms(self) -> int:
        return int(self.vehicle.t * 1000) & 0xFFFFFFFF

    def heartbeat(self):
        navigator = self.navigator
        base = mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mavlink.MAV_MODE_FLAG_STABILIZE_ENABLED
        if navigator.mode.value[0] == nav.PX4_MAIN_AUTO:
            base |= mavlink.MAV_MODE_FLAG_AUTO_ENABLED | mavlink.MAV_MODE_FLAG_GUIDED_ENABLED
        if navigator.armed:
            base |= mavlink.MAV_MODE_FLAG_SAFETY_ARMED
        status = mavlink.MAV_STATE_ACTIVE if navigator.armed else mavlink.MAV_STATE_STANDBY
        if self.vehicle.battery_fraction < self.params["BAT_CRIT_THR"]:
            status = mavlink.MAV_STATE_CRITICAL
        return mavlink.MAVLink_heartbeat_message(
            mavlink.MAV_TYPE_QUADROTOR, mavlink.MAV_AUTOPILOT_PX4, base, navigator.mode.custom_mode, status, 3)

    def sys_status(self):
        healthy = SENSORS if self.vehicle.has_fix else SENSORS & ~mavlink.MAV_SYS_STATUS_SENSOR_GPS
        if self.vehicle.has_fix:
            healthy |= mavlink.MAV_SYS_STATUS_PREARM_CHECK
        state = self.vehicle.state
        return mavlink.MAVLink_sys_status_message(
            SENSORS | mavlink.MAV_SYS_STATUS_PREARM_CHECK, SENSORS | mavlink.MAV_SYS_STATUS_PREARM_CHECK,
            healthy, 250, _i32(self.vehicle.battery_voltage * 1000), _i32(state.current_a * 100),
            int(round(self.vehicle.battery_fraction * 100)), 0, 0, 0, 0, 0, 0)

    def battery_status(self):
        cells = int(self.params["BAT1_N_CELLS"])
        cell_mv = int(self.vehicle.battery_voltage * 1000 / cells)
        voltages = [cell_mv if i < cells else 65535 for i in range(10)]
        state = self.vehicle.state
        fraction = self.vehicle.battery_fraction
        remaining_s = int(fraction * self.params["BAT1_CAPACITY"] / 1000 * 3600 / max(1.0, state.current_a))
        return mavlink.MAVLink_battery_status_message(
            0, mavlink.MAV_BATTERY_FUNCTION_ALL, mavlink.MAV_BATTERY_TYPE_LIPO, 32767, voltages,
            _i32(state.current_a * 100), _i32(state.battery_used_mah), -1, int(round(fraction * 100)),
            remaining_s, mavlink.MAV_BATTERY_CHARGE_STATE_OK)

    def global_position_int(self):
        v = self.vehicle
        lat, lon = v.reported_position()
        s = v.state
        return mavlink.MAVLink_global_position_int_message(
            self._boot_ms(), _i32(lat * 1e7), _i32(lon * 1e7), _i32((self.navigator.home_amsl + s.alt) * 1000),
            _i32(s.alt * 1000), _i32(s.vel_north * 100), _i32(s.vel_east * 100), _i32(-s.climb * 100),
            int(math.degrees(s.yaw) % 360 * 100) % 36000)

    def local_position_ned(self):
        north, east = self.vehicle.reported_ned()
        s = self.vehicle.state
        return mavlink.MAVLink_local_position_ned_message(
            self._boot_ms(), north, east, -s.alt, s.vel_north, s.vel_east, -s.climb)

    def attitude(self):
        s = self.vehicle.state
        return mavlink.MAVLink_attitude_message(self._boot_ms(), s.roll, s.pitch, s.yaw, 0.0, 0.0, 0.0)

    def attitude_quaternion(self):
        s = self.vehicle.state
        cr, sr = math.cos(s.roll / 2), math.sin(s.roll / 2)
        cp, sp = math.cos(s.pitch / 2), math.sin(s.pitch / 2)
        cy, sy = math.cos(s.yaw / 2), math.sin(s.yaw / 2)
        q = (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
             cr * cp * sy - sr * sp * cy)
        return mavlink.MAVLink_attitude_quaternion_message(self._boot_ms(), *q, 0.0, 0.0, 0.0)

    def gps_raw_int(self):
        v = self.vehicle
        lat, lon = v.reported_position()
        s = v.state
        fix = mavlink.GPS_FIX_TYPE_3D_FIX if v.has_fix else mavlink.GPS_FIX_TYPE_NO_FIX
        course = int(math.degrees(s.course) % 360 * 100) % 36000 if s.ground_speed > 0.2 else 65535
        h_acc = max(0.3, v.config.gps_noise_m * 2)
        return mavlink.MAVLink_gps_raw_int_message(
            int(s.t * 1e6), fix, _i32(lat * 1e7), _i32(lon * 1e7), _i32((self.navigator.home_amsl + s.alt) * 1000),
            int(h_acc * 60), 120, int(s.ground_speed * 100), course, 12 if v.has_fix else 0,
            alt_ellipsoid=_i32((self.navigator.home_amsl + s.alt + 47.0) * 1000), h_acc=int(h_acc * 1000),
            v_acc=int(h_acc * 1500), vel_acc=300, hdg_acc=0, yaw=0)

    def vfr_hud(self):
        s = self.vehicle.state
        env = self.vehicle.env
        airspeed = math.hypot(s.vel_north - env.wind_north, s.vel_east - env.wind_east)
        throttle = int(max(0, min(100, 50 * s.current_a / 18.0))) if self.navigator.armed else 0
        return mavlink.MAVLink_vfr_hud_message(airspeed, s.ground_speed, int(math.degrees(s.yaw) % 360), throttle,
                                               self.navigator.home_amsl + s.alt, s.climb)

    def altitude(self):
        s = self.vehicle.state
        amsl = self.navigator.home_amsl + s.alt
        return mavlink.MAVLink_altitude_message(int(s.t * 1e6), amsl, amsl, s.alt, s.alt, s.alt, -1000.0)

    def extended_sys_state(self):
        return mavlink.MAVLink_extended_sys_state_message(
            mavlink.MAV_VTOL_STATE_UNDEFINED, self.navigator.landed_state(self.vehicle.state))

    def home_position(self):
        lat, lon, amsl = self.vehicle.home_position()
        n = self.navigator
        return mavlink.MAVLink_home_position_message(
            _i32(lat * 1e7), _i32(lon * 1e7), _i32(amsl * 1000), n.home_north, n.home_east, 0.0,
            [1.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0, time_usec=int(self.vehicle.t * 1e6))

    def mission_current(self):
        n = self.navigator
        total = len(n.mission)
        mode = 1 if n.mode == nav.FlightMode.MISSION else 0
        return mavlink.MAVLink_mission_current_message(n.current_seq if total else 0, total, n.mission_state, mode)

    def system_time(self):
        return mavlink.MAVLink_system_time_message(int(time.time() * 1e6), self._boot_ms())

    def autopilot_version(self):
        major, minor, patch = PX4_VERSION
        version = (major << 24) | (minor << 16) | (patch << 8) | 255
        return mavlink.MAVLink_autopilot_version_message(
            CAPABILITIES, version, version, 0, 0, [0] * 8, [0] * 8, [0] * 8, 0x26AC, 0x0011, 0x4F564552464F4D4F,
            uid2=[0] * 18)

    def protocol_version(self):
        return mavlink.MAVLink_protocol_version_message(200, 100, 200, [0] * 8, [0] * 8)

    def param_value(self, name: str):
        spec = self.params.spec(name)
        value = self.params[name]
        return mavlink.MAVLink_param_value_message(name.encode(), _param_float(value, spec.param_type),
                                                   spec.param_type, len(self.params), self.params.index(name))

    # -- receiving -----------------------------------------------------------------------------------------
    def _for_us(self, msg) -> bool:
        target = getattr(msg, "target_system", 0)
        return target in (0, self.sysid)

    def handle(self, link: Link, msg) -> None:
        if msg.get_srcSystem() == self.sysid and msg.get_srcComponent() == self.compid:
            return  # our own messages looped back
        kind = msg.get_type()
        self._partner_links[(msg.get_srcSystem(), msg.get_srcComponent())] = link
        if not self._for_us(msg):
            return
        if kind in ("COMMAND_LONG", "COMMAND_INT"):
            self._on_command(link, msg)
        elif kind.startswith("MISSION_"):
            self._on_mission(link, msg)
        elif kind == "PARAM_REQUEST_LIST":
            for name in self.params.names():
                link.send(self.param_value(name))
        elif kind == "PARAM_REQUEST_READ":
            name = self._param_name(msg)
            if name is not None:
                link.send(self.param_value(name))
        elif kind == "PARAM_SET":
            self._on_param_set(link, msg)
        elif kind == "SET_MODE":
            self._set_mode(msg.base_mode, msg.custom_mode)
        elif kind == "TIMESYNC":
            if msg.tc1 == 0:
                link.send(mavlink.MAVLink_timesync_message(int(self.vehicle.t * 1e9), msg.ts1,
                                                           msg.get_srcSystem(), msg.get_srcComponent()))

    def _param_name(self, msg) -> str | None:
        name = msg.param_id if isinstance(msg.param_id, str) else msg.param_id.decode(errors="replace")
        name = name.rstrip("\x00")
        if msg.param_index >= 0:
            return self.params.name_at(msg.param_index)
        return name if name in self.params else None

    def _on_param_set(self, link: Link, msg) -> None:
        name = msg.param_id if isinstance(msg.param_id, str) else msg.param_id.decode(errors="replace")
        name = name.rstrip("\x00")
        if name not in self.params:
            self.statustext(mavlink.MAV_SEVERITY_WARNING, f"Parameter {name} unknown")
            return
        spec = self.params.spec(name)
        try:
            self.params.set(name, _param_from_wire(msg.param_value, spec.param_type))
        except ParamError as exc:
            self.statustext(mavlink.MAV_SEVERITY_WARNING, str(exc))
        self.send_all(self.param_value(name))

    def _on_mission(self, link: Link, msg) -> None:
        if msg.get_type() == "MISSION_SET_CURRENT":
            if self.navigator.set_current(int(msg.seq)):
                self.missions.current_seq = self.navigator.current_seq
            self.send_all(self.mission_current())
            return
        self.missions.current_seq = self.navigator.current_seq
        replies = self.missions.handle(msg, time.monotonic())
        self._send_outgoing(link, replies)
        for event in self.missions.take_events():
            if event.mission_type == TYPE_MISSION:
                self.navigator.set_mission(self.missions.mission)
                self.on_navigator_events(self.navigator.events)
                self.navigator.events.clear()

    def _set_mode(self, base_mode: int, custom_mode: int) -> int:
        if not base_mode & mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED:
            return nav.UNSUPPORTED
        main, sub = (custom_mode >> 16) & 0xFF, (custom_mode >> 24) & 0xFF
        mode = nav.FlightMode.from_px4(main, sub)
        if mode is None or mode in (nav.FlightMode.MANUAL, nav.FlightMode.ALTCTL, nav.FlightMode.POSCTL):
            self.statustext(mavlink.MAV_SEVERITY_WARNING, "Mode denied: no manual control input in simulation")
            return nav.DENIED
        return self.navigator.set_mode(mode, self.vehicle.state)

    def _on_command(self, link: Link, msg) -> None:
        if msg.get_type() == "COMMAND_INT":
            lat = msg.x / 1e7 if msg.frame != mavlink.MAV_FRAME_LOCAL_NED else float(msg.x)
            lon = msg.y / 1e7 if msg.frame != mavlink.MAV_FRAME_LOCAL_NED else float(msg.y)
            z = msg.z
            if msg.frame in (mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT, mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                             mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT, mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT_INT):
                z = msg.z + self.navigator.home_amsl  # the commands take altitudes above mean sea level
            params = [msg.param1, msg.param2, msg.param3, msg.param4, lat, lon, z]
        else:
            params = [msg.param1, msg.param2, msg.param3, msg.param4, msg.param5, msg.param6, msg.param7]
        command = int(msg.command)
        try:
            result = self.execute_command(link, command, params)
        except (ValueError, OverflowError, TypeError):
            result = nav.DENIED
        log.debug("command %d %s from %d/%d -> result %d", command, params, msg.get_srcSystem(),
                  msg.get_srcComponent(), result)
        link.send(mavlink.MAVLink_command_ack_message(command, result, 0, 0, msg.get_srcSystem(),
                                                      msg.get_srcComponent()))
        self.on_navigator_events(self.navigator.events)
        self.navigator.events.clear()

    def execute_command(self, link: Link, command: int, p: list[float]) -> int:
        """Run one MAV_CMD; returns the MAV_RESULT for its COMMAND_ACK."""
        n, state = self.navigator, self.vehicle.state
        if command == mavlink.MAV_CMD_COMPONENT_ARM_DISARM:
            force = math.isfinite(p[1]) and round(p[1]) == FORCE_MAGIC
            if p[0] >= 0.5:
                return n.arm(state, has_fix=self.vehicle.has_fix, force=force)
            return n.disarm(state, force=force)
        if command == mavlink.MAV_CMD_NAV_TAKEOFF:
            alt = p[6] if math.isfinite(p[6]) and p[6] > n.home_amsl + 0.5 else math.nan
            return n.takeoff(state, alt)
        if command == mavlink.MAV_CMD_DO_SET_MODE:
            return self._set_mode(_int(p[0]), (_int(p[1]) << 16) | (_int(p[2]) << 24))
        if command == mavlink.MAV_CMD_MISSION_START:
            return n.mission_start(state, _int(p[0], -1))
        if command == mavlink.MAV_CMD_DO_CHANGE_SPEED:
            return n.change_speed(_int(p[0], 1), p[1])
        if command == mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            return n.return_to_launch(state)
        if command == mavlink.MAV_CMD_NAV_LAND:
            return n.land(state)
        if command == mavlink.MAV_CMD_NAV_LOITER_UNLIM:
            return n.set_mode(nav.FlightMode.LOITER, state)
        if command == mavlink.MAV_CMD_DO_REPOSITION:
            return n.reposition(state, p[4], p[5], p[6], p[0])
        if command == mavlink.MAV_CMD_DO_PAUSE_CONTINUE:
            mode = nav.FlightMode.MISSION if p[0] >= 0.5 else nav.FlightMode.LOITER
            return n.set_mode(mode, state)
        if command == mavlink.MAV_CMD_DO_SET_HOME:
            if p[0] >= 0.5:
                return n.set_home(state)
            return n.set_home(state, p[4], p[5], p[6])
        if command == mavlink.MAV_CMD_DO_SET_MISSION_CURRENT:
            ok = n.set_current(_int(p[0], -1))
            self.send_all(self.mission_current())
            return nav.ACCEPTED if ok else nav.DENIED
        if command == mavlink.MAV_CMD_DO_FLIGHTTERMINATION:
            return n.disarm(state, force=True) if p[0] >= 0.5 else nav.ACCEPTED
        if command == mavlink.MAV_CMD_REQUEST_MESSAGE:
            name = self._id_to_name.get(_int(p[0], -1))
            if name is None:
                return nav.UNSUPPORTED
            link.send(self._builders[name]())
            return nav.ACCEPTED
        if command == mavlink.MAV_CMD_SET_MESSAGE_INTERVAL:
            name = self._id_to_name.get(_int(p[0], -1))
            if name is None or name in ("AUTOPILOT_VERSION", "PROTOCOL_VERSION"):
                return nav.UNSUPPORTED
            interval_us = p[1]
            if interval_us == 0:
                self.intervals[name] = DEFAULT_STREAMS_S.get(name, 0.0)
            elif interval_us < 0:
                self.intervals[name] = 0.0
            else:
                self.intervals[name] = max(0.005, interval_us / 1e6)  # at most 200 Hz
            self._next_due.pop(name, None)
            return nav.ACCEPTED
        if command == mavlink.MAV_CMD_GET_MESSAGE_INTERVAL:
            name = self._id_to_name.get(_int(p[0], -1))
            interval = self.intervals.get(name, 0.0) if name else 0.0
            link.send(mavlink.MAVLink_message_interval_message(_int(p[0], -1), int(interval * 1e6) if interval else -1))
            return nav.ACCEPTED
        if command == mavlink.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
            link.send(self.autopilot_version())
            return nav.ACCEPTED
        if command == mavlink.MAV_CMD_REQUEST_PROTOCOL_VERSION:
            link.send(self.protocol_version())
            return nav.ACCEPTED
        if command == mavlink.MAV_CMD_GET_HOME_POSITION:
            link.send(self.home_position())
            return nav.ACCEPTED
        if command in (mavlink.MAV_CMD_IMAGE_START_CAPTURE, mavlink.MAV_CMD_IMAGE_STOP_CAPTURE,
                       mavlink.MAV_CMD_DO_SET_CAM_TRIGG_DIST, mavlink.MAV_CMD_DO_MOUNT_CONTROL,
                       mavlink.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW):
            return nav.ACCEPTED  # the camera streams at its frame rate and the gimbal stays nadir
        return nav.UNSUPPORTED
