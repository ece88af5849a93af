"""The link to the autopilot, through MAVSDK (PyPI `mavsdk` >= 4, the native binding).

`VehicleLink` connects, tells the autopilot from its heartbeat (and asks ArduPilot for its streams: it sends
none unasked; companion.link.autopilot), keeps a `VehicleState` (companion.link.vehicle_state) current from
telemetry watchers (companion.link.telemetry: flight mode, armed, in air, mission progress, home, connection,
system status, battery, STATUSTEXTs, and timestamped positions for geotagging), and sends commands.
Every wait is bounded; every refusal comes back as a `CommandFailed` naming the call and MAVSDK's result,
never as a traceback. MAVSDK keeps the connection: when an autopilot reboots or a link comes back, its
heartbeats restore the same System, and the watchers here carry on; `VehicleState.connected` and the
`link_lost` / `link_back` events say what happened.

Mission conversion and the verified upload live in companion.link.mission_transfer.
"""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

from pymavlink.dialects.v20 import common as mavlink

from companion.link.autopilot import ARDUPILOT, ARDUPILOT_STREAMS, GUIDED, PX4, SPEED_LIMIT_PARAM
from companion.link.connection_url import CONNECTION_FORMS, LinkError, check_connection_url
from companion.link.direct_command import command_long
from companion.link.geotag import Geotag, PositionHistory, VehicleClock
from companion.link.mavsdk_native import CommandFailed, NativeCalls, route_mavsdk_logs, settle
from companion.link.telemetry import TelemetryWatchers
from companion.link.vehicle_state import VehicleState
from mission.errors import UnreachableError

log = logging.getLogger(__name__)


@dataclass(kw_only=True)
class LinkConfig:
    url: str = "udpin://0.0.0.0:14540"
    connect_timeout_s: float = 10.0
    ready_timeout_s: float = 30.0
    command_timeout_s: float = 5.0
    mission_timeout_s: float = 20.0  # per transfer (upload or download), tried up to 4 times
    position_rate_hz: float = 20.0  # geotags and the frame watchdog's clock


class VehicleLink:
    """One autopilot over MAVSDK. Use `async with VehicleLink(config, on_event) as link:`."""

    def __init__(self, config: LinkConfig, on_event: Callable[[str, str], None] | None = None):
        self.config = config
        self.state = VehicleState()
        self.positions = PositionHistory()
        self.clock = VehicleClock()
        self._on_event = on_event or (lambda kind, message: None)
        self._native = NativeCalls()
        self._mavsdk = None
        self._system = None
        self._plugins: dict = {}
        self._telemetry: TelemetryWatchers | None = None

    async def __aenter__(self) -> VehicleLink:
        await self.connect()
        return self

    async def __aexit__(self, *exc) -> None:
        await self.close()

    # -- connection ------------------------------------------------------------------------------------------

    async def connect(self) -> None:
        from mavsdk import ComponentType, Configuration, Mavsdk
        from mavsdk.plugins.action import Action
        from mavsdk.plugins.mavlink_direct import MavlinkDirect
        from mavsdk.plugins.mission_raw import MissionRaw
        from mavsdk.plugins.param import Param
        from mavsdk.plugins.telemetry import Telemetry

        url = self.config.url
        check_connection_url(url)
        route_mavsdk_logs()
        self._mavsdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
        try:
            await self._native.blocking(
                self._mavsdk.add_any_connection_with_handle, url, timeout_s=self.config.connect_timeout_s
            )
        except (ConnectionError, OSError, TimeoutError) as exc:
            await self.close()
            raise UnreachableError(
                f"cannot open MAVLink connection {url!r}: {exc or 'timed out'} (forms: {CONNECTION_FORMS})"
            ) from None
        system = await self._first_autopilot(self.config.connect_timeout_s)
        if system is None:
            await self.close()
            raise UnreachableError(
                f"no autopilot heard on {url} within {self.config.connect_timeout_s:.0f} s; "
                f"is the vehicle (or `overfomo sitl`) running and sending to this address?"
            )
        self._system = system
        self.state.connected = True
        self._plugins = {
            "action": Action(system),
            "telemetry": Telemetry(system),
            "mission": MissionRaw(system),
            "direct": MavlinkDirect(system),
            "param": Param(system),
        }
        self._telemetry = TelemetryWatchers(
            self._native, self._plugins, system, self.state, self.positions, self.clock, self._on_event
        )
        self._telemetry.start()
        if not await self.wait_until(lambda s: s.autopilot is not None, self.config.connect_timeout_s):
            await self.close()
            raise UnreachableError(
                f"no autopilot heartbeat on {url} within {self.config.connect_timeout_s:.0f} s"
            )
        if self.state.autopilot == ARDUPILOT:
            await self._request_ardupilot_streams()
        await self._request_rates()

    async def _request_ardupilot_streams(self) -> None:
        """ArduPilot sends a link nothing but heartbeats until asked: SET_MESSAGE_INTERVAL for what the flight
        reads (companion.link.autopilot.ARDUPILOT_STREAMS), on this link only."""
        for message_id, rate_hz in ARDUPILOT_STREAMS:
            try:
                await self.command_long(mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, message_id, 1e6 / rate_hz)
            except CommandFailed as exc:
                log.warning("ArduPilot refused the stream of message %d: %s", message_id, exc)

    async def _first_autopilot(self, timeout_s: float):
        """The first autopilot heard within timeout_s, or None; the wait ends if this task is cancelled."""
        loop = asyncio.get_running_loop()
        fut = loop.create_future()
        handle = self._mavsdk.first_autopilot_async(
            timeout_s, lambda system: loop.call_soon_threadsafe(settle, fut, system)
        )
        try:
            return await asyncio.wait_for(fut, timeout_s + 2.0)
        except TimeoutError:
            return None
        finally:
            self._mavsdk.cancel_first_autopilot(handle)

    async def _request_rates(self) -> None:
        telemetry = self._plugins["telemetry"]
        for name, rate in (
            ("set_rate_position", self.config.position_rate_hz),
            ("set_rate_in_air", 2.0),
            ("set_rate_home", 2.0),
        ):
            try:
                await self._native.command(
                    telemetry, name, float(rate), timeout_s=self.config.command_timeout_s
                )
            except CommandFailed as exc:  # a rate the vehicle will not set is not fatal
                log.debug("%s refused: %s", name, exc)

    @property
    def vehicle_time(self) -> float | None:
        """The vehicle's time since boot as last reported (None before the first report)."""
        return self.state.clock_s

    async def wait_until(self, predicate: Callable[[VehicleState], bool], timeout_s: float) -> bool:
        """Wait, bounded, until the state satisfies predicate; False on timeout."""
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout_s
        while not predicate(self.state):
            remaining = deadline - loop.time()
            if remaining <= 0:
                return False
            await self.state.next_change(min(remaining, 0.5))
        return True

    async def position_at(self, t: float, wait_s: float = 0.25) -> Geotag:
        """The geotag for vehicle time t. When telemetry has not reached t yet, wait up to wait_s for it (a
        lockstep simulator sends the pose of each frame right after the frame)."""
        loop = asyncio.get_running_loop()
        deadline = loop.time() + wait_s
        while True:
            latest = self.positions.latest
            # time_boot_ms counts whole milliseconds, truncated: the sample of instant t may read up to 1 ms
            # early (waiting for a later one waits out wait_s in lockstep, where none comes before the ack).
            if latest is not None and latest.t >= t - 1e-3 - 1e-6:
                break
            remaining = deadline - loop.time()
            if remaining <= 0:
                break
            await self.state.next_change(remaining)
        return self.positions.at(t)

    async def wait_ready(self) -> tuple[float, float, float]:
        """A global position fix, a home position and positions flowing; returns home (lat, lon, abs alt)."""
        ready = await self.wait_until(
            lambda s: s.global_position_ok and s.home is not None and len(self.positions) > 0,
            self.config.ready_timeout_s,
        )
        if not ready:
            missing = [
                what
                for what, ok in (
                    ("a global position fix", self.state.global_position_ok),
                    ("a home position", self.state.home is not None),
                    ("position telemetry", len(self.positions) > 0),
                )
                if not ok
            ]
            raise LinkError(
                f"the vehicle reported no {' and no '.join(missing)} within "
                f"{self.config.ready_timeout_s:.0f} s; check its GPS and telemetry"
            )
        return self.state.home

    # -- commands --------------------------------------------------------------------------------------------

    async def _action(self, name: str, *args) -> None:
        await self._native.command(
            self._plugins["action"], name, *args, timeout_s=self.config.command_timeout_s
        )

    async def command_long(self, command: int, *params: float) -> None:
        """A COMMAND_LONG to the autopilot, its final ack awaited (companion.link.direct_command)."""
        await command_long(
            self._native,
            self._plugins["direct"],
            self._telemetry.target if self._telemetry else None,
            command,
            *params,
            timeout_s=self.config.command_timeout_s,
        )

    async def set_speed(self, speed_mps: float) -> float:
        """DO_CHANGE_SPEED (ground speed); returns seconds until the autopilot's ack."""
        started = time.monotonic()
        await self._action("set_current_speed", float(speed_mps))
        return time.monotonic() - started

    async def arm(self) -> None:
        await self._action("arm")

    async def takeoff(self) -> None:
        await self._action("takeoff")

    async def arm_into_mission(self) -> None:
        """ArduPilot's take-off into a mission: arm in GUIDED, then MAV_CMD_MISSION_START, which switches to
        AUTO and flies the mission's NAV_TAKEOFF (item 1)."""
        await self.command_long(
            mavlink.MAV_CMD_DO_SET_MODE, mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, GUIDED
        )
        await self.arm()
        await self.command_long(mavlink.MAV_CMD_MISSION_START, 0, 0)
        self.state.mode, self.state.autopilot_mode = "MISSION", "AUTO"  # accepted: AUTO now
        self.state.touch()

    async def set_takeoff_altitude(self, altitude_m: float) -> None:
        await self._action("set_takeoff_altitude", float(altitude_m))

    async def return_to_launch(self) -> None:
        await self._action("return_to_launch")

    async def hold(self) -> None:
        await self._action("hold")

    async def land(self) -> None:
        await self._action("land")

    async def start_mission(self) -> None:
        await self._native.command(
            self._plugins["mission"], "start_mission", timeout_s=self.config.command_timeout_s
        )
        # Accepted means the vehicle is in AUTO.MISSION now; the next heartbeat (1 Hz, maybe lost) will say so
        # again, but adaptation need not wait for it.
        self.state.mode = "MISSION"
        self.state.touch()

    async def set_current_mission_item(self, index: int) -> None:
        await self._native.command(
            self._plugins["mission"],
            "set_current_mission_item",
            int(index),
            timeout_s=self.config.command_timeout_s,
        )

    async def upload_mission(self, raw_items: list) -> None:
        await self._native.command(
            self._plugins["mission"], "upload_mission", raw_items, timeout_s=self.config.mission_timeout_s
        )

    async def download_mission(self) -> list:
        return (
            await self._native.command(
                self._plugins["mission"], "download_mission", timeout_s=self.config.mission_timeout_s
            )
            or []
        )

    async def cancel_mission_upload(self) -> None:
        from mavsdk.plugins.mission_raw.mission_raw import MissionRawError

        try:
            await self._native.blocking(
                self._plugins["mission"].cancel_mission_upload, timeout_s=self.config.command_timeout_s
            )
        except MissionRawError as exc:  # MAVSDK answers ERROR when no upload of its own is in flight
            raise CommandFailed("cancel_mission_upload()", str(exc)) from exc

    async def param_value(self, name: str, timeout_s: float = 3.0) -> float | None:
        """One of the autopilot's parameters, float or integer; None when it does not answer in time or has
        no such parameter. (Ask only for the autopilot's own names: MAVSDK retries a name the autopilot
        does not know, and queues what is asked next behind it.)"""
        param = self._plugins["param"]
        for getter in (param.get_param_float, param.get_param_int):
            try:
                return float(await self._native.blocking(getter, name, timeout_s=timeout_s))
            except TimeoutError:
                return None
            except Exception as exc:  # noqa: BLE001 - WRONG_TYPE: the other getter; anything else: unknown
                if "WRONG_TYPE" not in str(exc):
                    return None
        return None

    async def speed_limit(self) -> float | None:
        """The vehicle's top horizontal speed, if it says: PX4's MPC_XY_VEL_MAX (m/s) or ArduPilot's
        WPNAV_SPEED (cm/s)."""
        name, scale = SPEED_LIMIT_PARAM[self.state.autopilot or PX4]
        value = await self.param_value(name)
        return value * scale if value and value > 0 else None

    async def close(self) -> None:
        telemetry, self._telemetry = self._telemetry, None
        if telemetry is not None:
            await telemetry.stop()
        plugins, self._plugins = self._plugins, {}
        for plugin in plugins.values():
            try:
                plugin.destroy()
            except Exception as exc:  # noqa: BLE001 - tearing down: what is left goes with the instance
                log.debug("plugin destroy: %s", exc)
        if self._mavsdk is not None:
            mavsdk, self._mavsdk = self._mavsdk, None
            mavsdk.destroy()
        self._native.close()
        self.state.connected = False
