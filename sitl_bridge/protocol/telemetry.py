"""The messages the vehicle sends, built from the simulated state: heartbeat, telemetry streams, identity.

Rates are in wall-clock time (a client sees the usual rates whatever the speed-up); timestamps are
simulated time since boot.
"""

from __future__ import annotations

import math
import time

from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.flight_mode import FlightMode
from sitl_bridge.vehicle.navigator import Navigator
from sitl_bridge.vehicle.params import ParamStore, param_to_wire
from sitl_bridge.vehicle.sim_vehicle import SimVehicle

MAVLINK_VERSION = 3  # HEARTBEAT.mavlink_version, as every MAVLink 1 and 2 system sends it
EXACT_H_ACC_MM = 1  # GPS_RAW_INT.h_acc of exact positions (no --gps-noise): the field's finest step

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
    mavlink.MAV_SYS_STATUS_SENSOR_3D_GYRO
    | mavlink.MAV_SYS_STATUS_SENSOR_3D_ACCEL
    | mavlink.MAV_SYS_STATUS_SENSOR_3D_MAG
    | mavlink.MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE
    | mavlink.MAV_SYS_STATUS_SENSOR_GPS
    | mavlink.MAV_SYS_STATUS_SENSOR_ANGULAR_RATE_CONTROL
    | mavlink.MAV_SYS_STATUS_SENSOR_ATTITUDE_STABILIZATION
    | mavlink.MAV_SYS_STATUS_SENSOR_YAW_POSITION
    | mavlink.MAV_SYS_STATUS_SENSOR_Z_ALTITUDE_CONTROL
    | mavlink.MAV_SYS_STATUS_SENSOR_XY_POSITION_CONTROL
    | mavlink.MAV_SYS_STATUS_SENSOR_MOTOR_OUTPUTS
    | mavlink.MAV_SYS_STATUS_AHRS
    | mavlink.MAV_SYS_STATUS_SENSOR_BATTERY
)


def _i32(value: float) -> int:
    return int(max(-(2**31), min(2**31 - 1, round(value))))


class Telemetry:
    """Message builders over the vehicle; `build(name)` for the streams and on-request messages."""

    def __init__(self, vehicle: SimVehicle, params: ParamStore):
        self.vehicle = vehicle
        self.params = params
        self.builders = {
            "HEARTBEAT": self.heartbeat,
            "SYS_STATUS": self.sys_status,
            "BATTERY_STATUS": self.battery_status,
            "GLOBAL_POSITION_INT": self.global_position_int,
            "LOCAL_POSITION_NED": self.local_position_ned,
            "ATTITUDE": self.attitude,
            "ATTITUDE_QUATERNION": self.attitude_quaternion,
            "GPS_RAW_INT": self.gps_raw_int,
            "VFR_HUD": self.vfr_hud,
            "EXTENDED_SYS_STATE": self.extended_sys_state,
            "HOME_POSITION": self.home_position,
            "MISSION_CURRENT": self.mission_current,
            "SYSTEM_TIME": self.system_time,
            "AUTOPILOT_VERSION": self.autopilot_version,
            "ALTITUDE": self.altitude,
        }
        self.names_by_id = {
            getattr(mavlink, f"MAVLink_{name.lower()}_message").id: name for name in self.builders
        }

    @property
    def navigator(self) -> Navigator:
        return self.vehicle.navigator

    def build(self, name: str):
        return self.builders[name]()

    def _boot_ms(self) -> int:
        return int(self.vehicle.t * 1000) & 0xFFFFFFFF

    def heartbeat(self):
        mode, armed = self.navigator.mode, self.vehicle.commander.armed
        base = mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mavlink.MAV_MODE_FLAG_STABILIZE_ENABLED
        if mode.is_auto:
            base |= mavlink.MAV_MODE_FLAG_AUTO_ENABLED | mavlink.MAV_MODE_FLAG_GUIDED_ENABLED
        if armed:
            base |= mavlink.MAV_MODE_FLAG_SAFETY_ARMED
        status = mavlink.MAV_STATE_ACTIVE if armed else mavlink.MAV_STATE_STANDBY
        if self.vehicle.commander.in_failsafe:
            status = mavlink.MAV_STATE_CRITICAL
        return mavlink.MAVLink_heartbeat_message(
            mavlink.MAV_TYPE_QUADROTOR,
            mavlink.MAV_AUTOPILOT_PX4,
            base,
            mode.custom_mode,
            status,
            MAVLINK_VERSION,
        )

    def sys_status(self):
        healthy = SENSORS if self.vehicle.has_fix else SENSORS & ~mavlink.MAV_SYS_STATUS_SENSOR_GPS
        if self.vehicle.has_fix:
            healthy |= mavlink.MAV_SYS_STATUS_PREARM_CHECK
        state = self.vehicle.state
        return mavlink.MAVLink_sys_status_message(
            SENSORS | mavlink.MAV_SYS_STATUS_PREARM_CHECK,
            SENSORS | mavlink.MAV_SYS_STATUS_PREARM_CHECK,
            healthy,
            250,
            _i32(self.vehicle.battery_voltage * 1000),
            _i32(state.current_a * 100),
            int(round(self.vehicle.battery_fraction * 100)),
            0,
            0,
            0,
            0,
            0,
            0,
        )

    def battery_status(self):
        cells = int(self.params["BAT1_N_CELLS"])
        cell_mv = int(self.vehicle.battery_voltage * 1000 / cells)
        voltages = [cell_mv if i < cells else 65535 for i in range(10)]
        state = self.vehicle.state
        fraction = self.vehicle.battery_fraction
        remaining_s = int(fraction * self.params["BAT1_CAPACITY"] / 1000 * 3600 / max(1.0, state.current_a))
        return mavlink.MAVLink_battery_status_message(
            0,
            mavlink.MAV_BATTERY_FUNCTION_ALL,
            mavlink.MAV_BATTERY_TYPE_LIPO,
            32767,
            voltages,
            _i32(state.current_a * 100),
            _i32(state.battery_used_mah),
            -1,
            int(round(fraction * 100)),
            remaining_s,
            mavlink.MAV_BATTERY_CHARGE_STATE_OK,
        )

    def global_position_int(self):
        v = self.vehicle
        lat, lon = v.reported_position()
        s = v.state
        return mavlink.MAVLink_global_position_int_message(
            self._boot_ms(),
            _i32(lat * 1e7),
            _i32(lon * 1e7),
            _i32((self.navigator.home_amsl + s.alt) * 1000),
            _i32(s.alt * 1000),
            _i32(s.vel_north * 100),
            _i32(s.vel_east * 100),
            _i32(-s.climb * 100),
            int(math.degrees(s.yaw) % 360 * 100) % 36000,
        )

    def local_position_ned(self):
        north, east = self.vehicle.reported_ned()
        s = self.vehicle.state
        return mavlink.MAVLink_local_position_ned_message(
            self._boot_ms(), north, east, -s.alt, s.vel_north, s.vel_east, -s.climb
        )

    def attitude(self):
        s = self.vehicle.state
        return mavlink.MAVLink_attitude_message(self._boot_ms(), s.roll, s.pitch, s.yaw, 0.0, 0.0, 0.0)

    def attitude_quaternion(self):
        s = self.vehicle.state
        cr, sr = math.cos(s.roll / 2), math.sin(s.roll / 2)
        cp, sp = math.cos(s.pitch / 2), math.sin(s.pitch / 2)
        cy, sy = math.cos(s.yaw / 2), math.sin(s.yaw / 2)
        q = (
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        )
        return mavlink.MAVLink_attitude_quaternion_message(self._boot_ms(), *q, 0.0, 0.0, 0.0)

    def gps_raw_int(self):
        v = self.vehicle
        lat, lon = v.reported_position()
        s = v.state
        fix = mavlink.GPS_FIX_TYPE_3D_FIX if v.has_fix else mavlink.GPS_FIX_TYPE_NO_FIX
        course = int(math.degrees(s.course) % 360 * 100) % 36000 if s.ground_speed > 0.2 else 65535
        h_acc = max(0.3, v.config.gps_noise_m * 2)
        return mavlink.MAVLink_gps_raw_int_message(
            int(s.t * 1e6),
            fix,
            _i32(lat * 1e7),
            _i32(lon * 1e7),
            _i32((self.navigator.home_amsl + s.alt) * 1000),
            int(h_acc * 60),
            120,
            int(s.ground_speed * 100),
            course,
            12 if v.has_fix else 0,
            alt_ellipsoid=_i32((self.navigator.home_amsl + s.alt + 47.0) * 1000),
            # Without GPS noise the positions are exact: say so with 1 mm (0 would read as "not stated").
            h_acc=int(h_acc * 1000) if v.config.gps_noise_m > 0 else EXACT_H_ACC_MM,
            v_acc=int(h_acc * 1500),
            vel_acc=300,
            hdg_acc=0,
            yaw=0,
        )

    def vfr_hud(self):
        s = self.vehicle.state
        env = self.vehicle.env
        airspeed = math.hypot(s.vel_north - env.wind_north, s.vel_east - env.wind_east)
        throttle = int(max(0, min(100, 50 * s.current_a / 18.0))) if self.vehicle.commander.armed else 0
        return mavlink.MAVLink_vfr_hud_message(
            airspeed,
            s.ground_speed,
            int(math.degrees(s.yaw) % 360),
            throttle,
            self.navigator.home_amsl + s.alt,
            s.climb,
        )

    def altitude(self):
        s = self.vehicle.state
        amsl = self.navigator.home_amsl + s.alt
        return mavlink.MAVLink_altitude_message(int(s.t * 1e6), amsl, amsl, s.alt, s.alt, s.alt, -1000.0)

    def extended_sys_state(self):
        return mavlink.MAVLink_extended_sys_state_message(
            mavlink.MAV_VTOL_STATE_UNDEFINED, self.vehicle.commander.landed_state(self.vehicle.state)
        )

    def home_position(self):
        lat, lon, amsl = self.vehicle.home_position()
        n = self.navigator
        return mavlink.MAVLink_home_position_message(
            _i32(lat * 1e7),
            _i32(lon * 1e7),
            _i32(amsl * 1000),
            n.home_north,
            n.home_east,
            0.0,
            [1.0, 0.0, 0.0, 0.0],
            0.0,
            0.0,
            0.0,
            time_usec=int(self.vehicle.t * 1e6),
        )

    def mission_current(self):
        n = self.navigator
        total = len(n.mission)
        mode = 1 if n.mode == FlightMode.MISSION else 0  # MISSION_CURRENT.mission_mode: 1 in mission mode
        state = n.mission_state
        if not n.profile.mission_current_has_state:  # PX4 v1.14 / v1.15 leave the extensions 0
            state = mode = 0
        return mavlink.MAVLink_mission_current_message(n.current_seq if total else 0, total, state, mode)

    def system_time(self):
        return mavlink.MAVLink_system_time_message(int(time.time() * 1e6), self._boot_ms())

    def autopilot_version(self):
        major, minor, patch = self.navigator.profile.version
        version = (major << 24) | (minor << 16) | (patch << 8) | 255
        return mavlink.MAVLink_autopilot_version_message(
            CAPABILITIES,
            version,
            version,
            0,
            0,
            [0] * 8,
            [0] * 8,
            [0] * 8,
            0x26AC,
            0x0011,
            0x4F564552464F4D4F,
            uid2=[0] * 18,
        )

    def param_value(self, name: str):
        spec = self.params.spec(name)
        value = self.params[name]
        return mavlink.MAVLink_param_value_message(
            name.encode(),
            param_to_wire(value, spec.param_type),
            spec.param_type,
            len(self.params),
            self.params.index(name),
        )

    def camera_image_captured(self, seq: int, lat: float, lon: float, alt: float, yaw_deg: float):
        half = math.radians(yaw_deg) / 2.0
        return mavlink.MAVLink_camera_image_captured_message(
            time_boot_ms=self._boot_ms(),
            time_utc=int(time.time() * 1e6),
            camera_id=0,
            lat=_i32(lat * 1e7),
            lon=_i32(lon * 1e7),
            alt=_i32((self.navigator.home_amsl + alt) * 1000),
            relative_alt=_i32(alt * 1000),
            q=[math.cos(half), 0.0, 0.0, math.sin(half)],
            image_index=seq,
            capture_result=1,
            file_url=f"frame-{seq:06d}".encode(),
        )
