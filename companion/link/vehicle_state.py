"""The companion's view of an autopilot, as its telemetry tells it (companion.link.vehicle_link keeps it current).

`VehicleState` holds what the flight depends on (connection, flight mode, armed, in air, mission progress,
home, health, GNSS accuracy) and applies each telemetry message to itself; no I/O here, so every rule about
what a message means can be tested without a vehicle. Any number of tasks may wait for its next change.
"""

from __future__ import annotations

import asyncio
import math
from dataclasses import dataclass, field

from pymavlink.dialects.v20 import common as mavlink

from companion.link.autopilot import ARDUPILOT, ARDUPILOT_AS_MAVSDK, ardupilot_mode_name, autopilot_of


def gnss_accuracy_m(gps_raw_int: dict) -> float | None:
    """The horizontal accuracy a GPS_RAW_INT states, in metres: its h_acc (mm) with a 3D fix or better. None
    without a fix or where h_acc is 0, the MAVLink 2 extension's value when the receiver does not say."""
    h_acc = gps_raw_int.get("h_acc")
    if int(gps_raw_int.get("fix_type", 0)) < mavlink.GPS_FIX_TYPE_3D_FIX or not isinstance(
        h_acc, int | float
    ):
        return None
    return h_acc / 1000.0 if h_acc > 0 else None


# A report this far behind the vehicle's clock is a restart, not a late message (companion.link counts a
# GLOBAL_POSITION_INT going back this far as an autopilot restart).
CLOCK_RESTART_S = 5.0


def reported_clock(current: float | None, reported: float) -> float | None:
    """The vehicle's clock after a time-stamped report: it moves forward, ignores a report a little behind (a
    message that was overtaken), and follows one far behind (the autopilot restarted)."""
    if current is None or reported >= current or reported < current - CLOCK_RESTART_S:
        return reported
    return current


@dataclass
class VehicleState:
    connected: bool = False
    autopilot: str | None = None  # PX4 or ArduPilot (companion.link.autopilot), from its HEARTBEAT
    # MAVSDK's flight mode (MISSION, HOLD, RETURN_TO_LAUNCH, ...): what the flight's logic reads
    mode: str = "UNKNOWN"
    autopilot_mode: str | None = None  # the autopilot's own name for it where it differs (ArduPilot's AUTO)
    armed: bool = False
    in_air: bool = False
    mission_current: int = 0
    mission_total: int = 0
    home: tuple[float, float, float] | None = None  # lat, lon, absolute altitude
    global_position_ok: bool = False
    home_position_ok: bool = False
    last_reached: int = -1
    mission_state: int = 0  # MISSION_CURRENT.mission_state (MAVLink 2 extension), 0 unknown
    reboots: int = 0
    gnss_accuracy_m: float | None = None  # the latest GPS_RAW_INT.h_acc with a 3D fix; None: not stated
    system_status: int = mavlink.MAV_STATE_UNINIT  # the autopilot's HEARTBEAT.system_status
    battery_pct: float | None = None  # BATTERY_STATUS.battery_remaining; None: not reported
    # The vehicle's time since boot (s) as last reported, by SYSTEM_TIME or GLOBAL_POSITION_INT: what the
    # companion stamps its events with. A lockstep simulator sends SYSTEM_TIME first at each instant, so a
    # change heard at an instant is always stamped with it.
    clock_s: float | None = None
    status_texts: list[str] = field(default_factory=list)  # every STATUSTEXT, in order (guards read them)
    version: int = 0  # bumped on every update
    _waiters: list = field(default_factory=list, repr=False)

    @property
    def mission_finished(self) -> bool:
        if self.mission_total <= 0:
            return False
        return (
            self.mission_state == mavlink.MISSION_STATE_COMPLETE
            or self.last_reached >= self.mission_total - 1
            or self.mission_current >= self.mission_total
        )

    def touch(self) -> None:
        self.version += 1
        waiters, self._waiters = self._waiters, []
        for fut in waiters:
            if not fut.done():
                fut.set_result(None)

    async def next_change(self, timeout_s: float) -> bool:
        """Wait until the next update (True) or the timeout (False). Any number of tasks may wait."""
        fut = asyncio.get_running_loop().create_future()
        self._waiters.append(fut)
        # asyncio.wait, not wait_for: Python 3.11's wait_for can swallow a cancellation that arrives as the
        # future completes, and a watcher that cannot be cancelled never ends.
        await asyncio.wait({fut}, timeout=timeout_s)
        if not fut.done():
            fut.cancel()
            return False
        return True

    # -- MAVLink messages (their fields as MavlinkDirect decodes them) -----------------------------------

    def on_item_reached(self, fields: dict) -> None:
        self.last_reached = max(self.last_reached, int(fields["seq"]))

    def on_gps_raw(self, fields: dict) -> None:
        accuracy = gnss_accuracy_m(fields)
        if accuracy is not None:
            self.gnss_accuracy_m = accuracy

    def on_mission_current(self, fields: dict) -> None:
        self.mission_state = int(fields.get("mission_state", 0))
        if self.mission_state in (mavlink.MISSION_STATE_NO_MISSION, mavlink.MISSION_STATE_NOT_STARTED):
            # a fresh upload or a reboot
            self.last_reached = -1

    @property
    def mode_name(self) -> str:
        """The flight mode as the autopilot calls it: ArduPilot's AUTO, LOITER, RTL; PX4's as MAVSDK names it."""
        return self.autopilot_mode or self.mode

    def on_heartbeat(self, fields: dict) -> bool:
        """True when it is the autopilot's: only its heartbeat says its state, not a ground station's, a
        camera's or a gimbal's."""
        autopilot = autopilot_of(fields)
        if autopilot is None:
            return False
        self.autopilot = autopilot
        self.system_status = int(fields.get("system_status", self.system_status))
        if autopilot == ARDUPILOT:  # the mode and its name from this one message (MAVSDK's mode is ignored)
            name = ardupilot_mode_name(fields)
            if name is not None:
                self.autopilot_mode, self.mode = name, ARDUPILOT_AS_MAVSDK.get(name, name)
        return True

    def on_system_time(self, fields: dict) -> None:
        self.on_clock(int(fields["time_boot_ms"]) / 1000.0)

    def on_clock(self, t: float) -> None:
        self.clock_s = reported_clock(self.clock_s, t)

    def on_battery_status(self, fields: dict) -> None:
        remaining = int(fields.get("battery_remaining", -1))
        if 0 <= remaining <= 100:  # -1: the autopilot does not know
            self.battery_pct = float(remaining)

    def on_status_text(self, text: str) -> None:
        self.status_texts.append(text)

    # -- MAVSDK telemetry values ---------------------------------------------------------------------------

    def on_mode(self, mode) -> None:
        if self.autopilot != ARDUPILOT:  # on ArduPilot the heartbeat says it (on_heartbeat)
            self.mode = getattr(mode, "name", str(mode))

    def on_armed(self, armed: bool) -> None:
        self.armed = bool(armed)

    def on_in_air(self, in_air: bool) -> None:
        self.in_air = bool(in_air)

    def on_home(self, home) -> None:
        if math.isfinite(home.latitude_deg) and math.isfinite(home.longitude_deg):
            self.home = (home.latitude_deg, home.longitude_deg, home.absolute_altitude_m)

    def on_health(self, health) -> None:
        self.global_position_ok = bool(health.is_global_position_ok)
        self.home_position_ok = bool(health.is_home_position_ok)

    def on_progress(self, progress) -> None:
        self.mission_current, self.mission_total = int(progress.current), int(progress.total)
