"""The autopilot's MAVLink behaviour, as PX4 presents itself: commands with COMMAND_ACK, parameters, the
mission protocol, telemetry scheduling, STATUSTEXT and the events of the flight.

Every link carries the same telemetry (telemetry.py builds it); a reply goes out on the link its request
came in on. Links (links.py) are UDP endpoints with optional MAVLink 2 signing.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

from sitl_bridge.dialect import mavlink
from sitl_bridge.protocol.links import Link
from sitl_bridge.protocol.mission import MissionTransfer, Outgoing
from sitl_bridge.protocol.telemetry import DEFAULT_STREAMS_S, Telemetry
from sitl_bridge.vehicle.events import CurrentChanged, Disarmed, Event, ItemReached, Landed, ModeChanged, Text
from sitl_bridge.vehicle.flight_mode import FlightMode
from sitl_bridge.vehicle.mission_item import int_param
from sitl_bridge.vehicle.navigator import Navigator
from sitl_bridge.vehicle.params import ParamError, ParamStore, param_from_wire
from sitl_bridge.vehicle.sim_vehicle import SimVehicle

log = logging.getLogger(__name__)

FORCE_MAGIC = 21196  # COMPONENT_ARM_DISARM param2 that forces it (common.xml names the value, no enum)
MANUAL_MODES = (FlightMode.MANUAL, FlightMode.ALTCTL, FlightMode.POSCTL)
REACHED_REPEATS = 10
MAX_INTERVAL_US = 2**31 - 1  # MESSAGE_INTERVAL.interval_us is an int32
REACHED_REPEAT_S = 0.1  # wall-clock period of the repeats (PX4's mission manager slow rate)
STATE_BURST = (
    "HEARTBEAT",
    "EXTENDED_SYS_STATE",
    "MISSION_CURRENT",
    "SYS_STATUS",  # the battery, which the companion's guards decide on, at the frame's instant too
    "BATTERY_STATUS",
    "LOCAL_POSITION_NED",
    "ATTITUDE",
    "VFR_HUD",
    "GLOBAL_POSITION_INT",
)


@dataclass(frozen=True, kw_only=True)
class ProtocolConfig:
    sysid: int = 1
    compid: int = 1
    mission_retry_s: float = 0.25
    mission_timeout_s: float = 5.0  # PX4 gives up on an upload after this much silence
    signing_key: bytes | None = None


class AutopilotProtocol:
    """Turns MAVLink in into vehicle actions and vehicle state into MAVLink out."""

    def __init__(self, vehicle: SimVehicle, params: ParamStore, config: ProtocolConfig | None = None):
        self.config = config or ProtocolConfig()
        self.sysid, self.compid = self.config.sysid, self.config.compid
        self.signing_key = self.config.signing_key
        self.vehicle = vehicle
        self.params = params
        self.missions = MissionTransfer(
            retry_s=self.config.mission_retry_s, timeout_s=self.config.mission_timeout_s
        )
        self.links: list[Link] = []
        self.intervals = dict(DEFAULT_STREAMS_S)
        self._next_due: dict[str, float] = {}
        self._partner_links: dict[tuple[int, int], Link] = {}  # where each sender was last heard
        self.telemetry = Telemetry(vehicle, params)
        self._reached_repeats: tuple[int, int] | None = None  # (seq, repeats left) of MISSION_ITEM_REACHED
        self._next_reached_at = 0.0

    @property
    def navigator(self) -> Navigator:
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
                self._next_due[name] = (
                    max(due + interval, wall_now - interval) if due else wall_now + interval
                )
                try:
                    self.send_all(self.telemetry.build(name))
                except Exception:  # one bad value must not stop the telemetry
                    log.exception("cannot build %s", name)
        self._repeat_reached(wall_now)
        partner = self.missions.upload_partner
        retries = self.missions.tick(wall_now)
        if retries and partner is not None:
            self._send_outgoing(self._link_for(partner), retries)

    def _repeat_reached(self, wall_now: float) -> None:
        """PX4 sends MISSION_ITEM_REACHED once more at each of its next REACHED_REPEATS slow-rate ticks
        (mavlink_mission.cpp: "send the reached message another 10 times")."""
        if self._reached_repeats is None or wall_now < self._next_reached_at:
            return
        seq, left = self._reached_repeats
        self._next_reached_at = wall_now + REACHED_REPEAT_S
        self.send_all(mavlink.MAVLink_mission_item_reached_message(seq))
        self._reached_repeats = (seq, left - 1) if left > 1 else None

    def _link_for(self, partner) -> Link:
        return self._partner_links.get(partner, self.links[0])

    def send_now(self, name: str) -> None:
        """One telemetry message (a STATE_BURST name or SYSTEM_TIME) to every link, now."""
        self.send_all(self.telemetry.build(name))

    def send_state_now(self) -> None:
        """A burst of the state a client decides on, after a lockstep frame, so that its view matches the frame:
        mode and armed state, landed state, mission progress, the battery, then the pose, GLOBAL_POSITION_INT last (a
        client that has the position at the frame's time has everything before it too)."""
        for name in STATE_BURST:
            self.send_all(self.telemetry.build(name))

    def announce(self, events: list[Event]) -> None:
        """Tell every link what the commander and the navigator reported."""
        for event in events:
            if isinstance(event, ItemReached):
                self.send_all(mavlink.MAVLink_mission_item_reached_message(event.seq))
                self._reached_repeats = (event.seq, REACHED_REPEATS)
            elif isinstance(event, CurrentChanged):
                self.send_all(self.telemetry.mission_current())
            elif isinstance(event, Text):
                self.statustext(event.severity, event.text)
            elif isinstance(event, (ModeChanged, Landed, Disarmed)):
                self.send_all(self.telemetry.heartbeat())
                self.send_all(self.telemetry.extended_sys_state())
                if isinstance(event, ModeChanged):
                    self.send_all(self.telemetry.mission_current())

    def camera_image_captured(self, seq: int, lat: float, lon: float, alt: float, yaw_deg: float) -> None:
        self.send_all(self.telemetry.camera_image_captured(seq, lat, lon, alt, yaw_deg))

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
                link.send(self.telemetry.param_value(name))
        elif kind == "PARAM_REQUEST_READ":
            name = self._param_name(msg)
            if name is not None:
                link.send(self.telemetry.param_value(name))
        elif kind == "PARAM_SET":
            self._on_param_set(link, msg)
        elif kind == "SET_MODE":
            self._set_mode(msg.base_mode, msg.custom_mode)
        elif kind == "TIMESYNC":
            if msg.tc1 == 0:
                link.send(
                    mavlink.MAVLink_timesync_message(
                        int(self.vehicle.t * 1e9), msg.ts1, msg.get_srcSystem(), msg.get_srcComponent()
                    )
                )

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
            self.params.set(name, param_from_wire(msg.param_value, spec.param_type))
        except ParamError as exc:
            self.statustext(mavlink.MAV_SEVERITY_WARNING, str(exc))
        self.send_all(self.telemetry.param_value(name))

    def _on_mission(self, link: Link, msg) -> None:
        if msg.get_type() == "MISSION_SET_CURRENT":
            if self.navigator.set_current(int(msg.seq)):
                self.missions.current_seq = self.navigator.current_seq
            self.send_all(self.telemetry.mission_current())
            return
        self.missions.current_seq = self.navigator.current_seq
        replies = self.missions.handle(msg, time.monotonic())
        self._send_outgoing(link, replies)
        for event in self.missions.take_events():
            if event.mission_type == mavlink.MAV_MISSION_TYPE_MISSION:
                self.navigator.set_mission(self.missions.mission)
            elif event.mission_type == mavlink.MAV_MISSION_TYPE_FENCE:
                self.navigator.set_fence(self.missions.lists[mavlink.MAV_MISSION_TYPE_FENCE])
            self.announce(self.vehicle.take_events())

    def _set_mode(self, base_mode: int, custom_mode: int) -> int:
        if not base_mode & mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED:
            return mavlink.MAV_RESULT_UNSUPPORTED
        main, sub = (custom_mode >> 16) & 0xFF, (custom_mode >> 24) & 0xFF
        mode = FlightMode.from_px4(main, sub)
        if mode is None or mode in MANUAL_MODES:
            self.statustext(
                mavlink.MAV_SEVERITY_WARNING, "Mode denied: no manual control input in simulation"
            )
            return mavlink.MAV_RESULT_DENIED
        return self.vehicle.commander.set_mode(mode, self.vehicle.state)

    def _on_command(self, link: Link, msg) -> None:
        if msg.get_type() == "COMMAND_INT":
            lat = msg.x / 1e7 if msg.frame != mavlink.MAV_FRAME_LOCAL_NED else float(msg.x)
            lon = msg.y / 1e7 if msg.frame != mavlink.MAV_FRAME_LOCAL_NED else float(msg.y)
            z = msg.z
            if msg.frame in (
                mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT,
                mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT,
                mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT_INT,
            ):
                z = msg.z + self.navigator.home_amsl  # the commands take altitudes above mean sea level
            params = [msg.param1, msg.param2, msg.param3, msg.param4, lat, lon, z]
        else:
            params = [msg.param1, msg.param2, msg.param3, msg.param4, msg.param5, msg.param6, msg.param7]
        command = int(msg.command)
        try:
            result = self.execute_command(link, command, params)
        except (ValueError, OverflowError, TypeError):
            result = mavlink.MAV_RESULT_DENIED
        log.debug(
            "command %d %s from %d/%d -> result %d",
            command,
            params,
            msg.get_srcSystem(),
            msg.get_srcComponent(),
            result,
        )
        link.send(
            mavlink.MAVLink_command_ack_message(
                command, result, 0, 0, msg.get_srcSystem(), msg.get_srcComponent()
            )
        )
        self.announce(self.vehicle.take_events())

    def execute_command(self, link: Link, command: int, p: list[float]) -> int:
        """Run one MAV_CMD; returns the MAV_RESULT for its COMMAND_ACK."""
        commander, navigator, state = self.vehicle.commander, self.navigator, self.vehicle.state
        accepted, unsupported = mavlink.MAV_RESULT_ACCEPTED, mavlink.MAV_RESULT_UNSUPPORTED
        if command == mavlink.MAV_CMD_COMPONENT_ARM_DISARM:
            force = math.isfinite(p[1]) and round(p[1]) == FORCE_MAGIC
            if p[0] >= 0.5:
                return commander.arm(state, has_fix=self.vehicle.has_fix, force=force)
            return commander.disarm(state, force=force)
        if command == mavlink.MAV_CMD_NAV_TAKEOFF:
            alt = p[6] if math.isfinite(p[6]) and p[6] > navigator.home_amsl + 0.5 else math.nan
            return commander.takeoff(state, alt)
        if command == mavlink.MAV_CMD_DO_SET_MODE:
            return self._set_mode(int_param(p[0], 0), (int_param(p[1], 0) << 16) | (int_param(p[2], 0) << 24))
        if command == mavlink.MAV_CMD_MISSION_START:
            return commander.mission_start(state, int_param(p[0], -1))
        if command == mavlink.MAV_CMD_DO_CHANGE_SPEED:
            return navigator.change_speed(int_param(p[0], mavlink.SPEED_TYPE_GROUNDSPEED), p[1])
        if command == mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            return commander.return_to_launch(state)
        if command == mavlink.MAV_CMD_NAV_LAND:
            return commander.land(state)
        if command == mavlink.MAV_CMD_NAV_LOITER_UNLIM:
            return commander.set_mode(FlightMode.LOITER, state)
        if command == mavlink.MAV_CMD_DO_REPOSITION:
            return commander.reposition(state, p[4], p[5], p[6], p[0])
        if command == mavlink.MAV_CMD_DO_PAUSE_CONTINUE:
            return commander.set_mode(FlightMode.MISSION if p[0] >= 0.5 else FlightMode.LOITER, state)
        if command == mavlink.MAV_CMD_DO_SET_HOME:
            if p[0] >= 0.5:
                return navigator.set_home(state)
            return navigator.set_home(state, p[4], p[5], p[6])
        if command == mavlink.MAV_CMD_DO_SET_MISSION_CURRENT:
            ok = navigator.set_current(int_param(p[0], -1))
            self.send_all(self.telemetry.mission_current())
            return accepted if ok else mavlink.MAV_RESULT_DENIED
        if command == mavlink.MAV_CMD_DO_FLIGHTTERMINATION:
            return commander.disarm(state, force=True) if p[0] >= 0.5 else accepted
        if command == mavlink.MAV_CMD_REQUEST_MESSAGE:
            name = self.telemetry.names_by_id.get(int_param(p[0], -1))
            if name is None:
                return unsupported
            link.send(self.telemetry.build(name))
            return accepted
        if command == mavlink.MAV_CMD_SET_MESSAGE_INTERVAL:
            name = self.telemetry.names_by_id.get(int_param(p[0], -1))
            if name is None or name == "AUTOPILOT_VERSION":
                return unsupported
            interval_us = p[1]
            if not math.isfinite(interval_us) or interval_us > MAX_INTERVAL_US:
                return (
                    mavlink.MAV_RESULT_DENIED
                )  # MESSAGE_INTERVAL reports it as an int32 (found by the fuzz)
            if interval_us == 0:
                self.intervals[name] = DEFAULT_STREAMS_S.get(name, 0.0)
            elif interval_us < 0:
                self.intervals[name] = 0.0
            else:
                self.intervals[name] = max(0.005, interval_us / 1e6)  # at most 200 Hz
            self._next_due.pop(name, None)
            return accepted
        if command == mavlink.MAV_CMD_GET_MESSAGE_INTERVAL:
            message_id = int_param(p[0], -1)
            if not 0 <= message_id <= 0xFFFF:  # MESSAGE_INTERVAL.message_id is a uint16 (found by the fuzz)
                return unsupported
            name = self.telemetry.names_by_id.get(message_id)
            interval = self.intervals.get(name, 0.0) if name else 0.0
            interval_us = int(interval * 1e6) if interval else -1
            link.send(mavlink.MAVLink_message_interval_message(message_id, interval_us))
            return accepted
        if command == mavlink.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
            link.send(self.telemetry.autopilot_version())
            return accepted
        if command == mavlink.MAV_CMD_GET_HOME_POSITION:
            link.send(self.telemetry.home_position())
            return accepted
        if command in (
            mavlink.MAV_CMD_IMAGE_START_CAPTURE,
            mavlink.MAV_CMD_IMAGE_STOP_CAPTURE,
            mavlink.MAV_CMD_DO_SET_CAM_TRIGG_DIST,
            mavlink.MAV_CMD_DO_MOUNT_CONTROL,
            mavlink.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW,
        ):
            return accepted  # the camera streams at its frame rate and the gimbal stays nadir
        return unsupported
