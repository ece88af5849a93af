"""The link's telemetry: a task per source, each keeping a `VehicleState` (companion.link.vehicle_state), the
position history and the vehicle clock current. MAVLink messages come through MavlinkDirect (they keep their
time stamps: GLOBAL_POSITION_INT's time_boot_ms is what geotags are interpolated on), the rest are MAVSDK's
telemetry values; the autopilot's own heartbeat also gives the system and component commands go to."""

from __future__ import annotations

import asyncio
import json
import logging
import time
from collections.abc import AsyncIterator, Callable

from companion.link.geotag import PositionHistory, VehicleClock, parse_global_position_int
from companion.link.mavsdk_native import NativeCalls
from companion.link.vehicle_state import CLOCK_RESTART_S, VehicleState

log = logging.getLogger(__name__)


class TelemetryWatchers:
    def __init__(
        self,
        native: NativeCalls,
        plugins: dict,
        system,
        state: VehicleState,
        positions: PositionHistory,
        clock: VehicleClock,
        on_event: Callable[[str, str], None],
    ):
        self._native, self._plugins, self._system = native, plugins, system
        self.state, self.positions, self.clock, self._on_event = state, positions, clock, on_event
        self.target: tuple[int, int] | None = None  # the autopilot's system and component id
        self._tasks: list[asyncio.Task] = []

    def start(self) -> None:
        """A task per telemetry source, each keeping `state` current: MAVLink messages through MavlinkDirect
        (they keep their time stamps), MAVSDK's telemetry values, the connection and the mission progress."""
        state, telemetry, mission = self.state, self._plugins["telemetry"], self._plugins["mission"]
        self._watch(self._watch_connection(), "connection")
        self._watch(self._watch_positions(), "positions")
        self._watch(self._watch_heartbeats(), "heartbeat")
        for message, handler in (
            ("SYSTEM_TIME", state.on_system_time),
            ("MISSION_ITEM_REACHED", state.on_item_reached),
            ("MISSION_CURRENT", state.on_mission_current),
            ("GPS_RAW_INT", state.on_gps_raw),
            ("BATTERY_STATUS", state.on_battery_status),
        ):
            self._watch(self._watch_direct(message, handler), message.lower())
        streams = [
            (
                name,
                getattr(telemetry, f"subscribe_{name}"),
                getattr(telemetry, f"unsubscribe_{name}"),
                handler,
            )
            for name, handler in (
                ("flight_mode", state.on_mode),
                ("armed", state.on_armed),
                ("in_air", state.on_in_air),
                ("home", state.on_home),
                ("health", state.on_health),
                ("status_text", self._on_status_text),
            )
        ]
        streams.append(
            (
                "progress",
                mission.subscribe_mission_progress,
                mission.unsubscribe_mission_progress,
                state.on_progress,
            )
        )
        for name, subscribe, unsubscribe, handler in streams:
            self._watch(self._watch_stream(self._native.stream(subscribe, unsubscribe), handler), name)

    def _watch(self, coro, name: str) -> None:
        self._tasks.append(asyncio.create_task(coro, name=f"link-{name}"))

    async def _watch_stream(self, stream, handler) -> None:
        try:
            async for value in stream:
                handler(value)
                self.state.touch()
        finally:
            await stream.aclose()

    async def _watch_connection(self) -> None:
        stream = self._native.stream(
            self._system.subscribe_is_connected, self._system.unsubscribe_is_connected
        )
        try:
            async for connected in stream:
                if connected == self.state.connected:
                    continue
                self.state.connected = connected
                self._on_event(
                    "link_back" if connected else "link_lost",
                    "autopilot link restored" if connected else "autopilot link lost; waiting for it",
                )
                self.state.touch()
        finally:
            await stream.aclose()

    def _direct_stream(self, name: str) -> AsyncIterator:
        direct = self._plugins["direct"]
        return self._native.stream(direct.subscribe_message, direct.unsubscribe_message, name)

    async def _watch_positions(self) -> None:
        stream = self._direct_stream("GLOBAL_POSITION_INT")
        try:
            async for message in stream:
                received = time.monotonic()
                try:
                    sample = parse_global_position_int(json.loads(message.fields_json), received)
                except (KeyError, ValueError, TypeError) as exc:
                    log.debug("unusable GLOBAL_POSITION_INT: %s", exc)
                    continue
                latest = self.positions.latest
                if latest is not None and sample.t < latest.t - CLOCK_RESTART_S:
                    self.state.reboots += 1
                    self._on_event(
                        "vehicle_rebooted",
                        f"vehicle clock went back from {latest.t:.1f} s to "
                        f"{sample.t:.1f} s: the autopilot restarted",
                    )
                self.positions.add(sample)
                self.state.on_clock(sample.t)
                self.clock.observe(sample.t, received)
                self.state.touch()
        finally:
            await stream.aclose()

    async def _watch_heartbeats(self) -> None:
        stream = self._direct_stream("HEARTBEAT")
        try:
            async for message in stream:
                try:
                    fields = json.loads(message.fields_json)
                except ValueError:
                    continue
                if self.state.on_heartbeat(fields) and self.target is None:
                    self.target = (message.system_id, message.component_id)
                self.state.touch()
        finally:
            await stream.aclose()

    async def _watch_direct(self, name: str, handler) -> None:
        stream = self._direct_stream(name)
        try:
            async for message in stream:
                try:
                    handler(json.loads(message.fields_json))
                except (KeyError, ValueError, TypeError) as exc:
                    log.debug("unusable %s: %s", name, exc)
                    continue
                self.state.touch()
        finally:
            await stream.aclose()

    def _on_status_text(self, status) -> None:
        # What the autopilot says (arming refused, failsafes, mission events) belongs in the flight log.
        kind = getattr(getattr(status, "type", None), "name", "INFO")
        self._on_event("vehicle", f"vehicle {kind.lower()}: {status.text}")
        self.state.on_status_text(str(status.text))

    async def stop(self) -> None:
        tasks, self._tasks = self._tasks, []
        for task in tasks:
            task.cancel()
        if tasks:
            await asyncio.wait(tasks, timeout=2.0)
