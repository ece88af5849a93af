"""The link to the autopilot, through MAVSDK's asyncio API (PyPI `mavsdk` >= 4, the native binding).

`VehicleLink` connects, keeps a `VehicleState` current from telemetry watchers (flight mode, armed, in air,
mission progress, home, connection), records timestamped positions for geotagging (GLOBAL_POSITION_INT
through MavlinkDirect, which keeps the message's `time_boot_ms`), and sends commands. Every wait is bounded;
every refusal comes back as a `CommandFailed` naming the call and MAVSDK's result, never as a traceback.
MAVSDK keeps the connection: when an autopilot reboots or a link comes back, its heartbeats restore the
same System, and the watchers here carry on; `VehicleState.connected` and the `link_lost` / `link_back`
events say what happened.

The pure parts (`PositionHistory`, `VehicleClock`, the mission item conversions) have no I/O.
"""

from __future__ import annotations

import asyncio
import bisect
import contextlib
import json
import logging
import math
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from mission.errors import UserError

log = logging.getLogger(__name__)
mavsdk_log = logging.getLogger("companion.mavsdk")

EARTH_RADIUS_M = 6378137.0
# Frames whose x / y are WGS84 degrees scaled by 1e7 in MISSION_ITEM_INT.
GLOBAL_FRAMES = frozenset({0, 3, 5, 6, 10, 11})


class LinkError(UserError):
    """No autopilot, no fix, a mission the vehicle will not take: the flight cannot start."""


class CommandFailed(Exception):
    """The autopilot refused a command or never answered it."""

    def __init__(self, origin: str, result: str):
        super().__init__(f"{origin}: {result}")
        self.origin = origin
        self.result = result


@dataclass(kw_only=True)
class LinkConfig:
    url: str = "udpin://0.0.0.0:14540"
    connect_timeout_s: float = 10.0
    ready_timeout_s: float = 30.0
    command_timeout_s: float = 5.0
    mission_timeout_s: float = 20.0  # per transfer (upload or download), tried up to 4 times
    position_rate_hz: float = 20.0  # geotags and the frame watchdog's clock


# --- pure parts -------------------------------------------------------------------------------------------

# What MAVSDK's add_any_connection takes (udp:// and tcp:// are its deprecated spellings).
CONNECTION_SCHEMES = ("udpin", "udpout", "udp", "tcpin", "tcpout", "tcp", "serial", "serial_flowcontrol", "raw")
CONNECTION_FORMS = "udpin://0.0.0.0:14540, udpout://HOST:PORT, tcpout://HOST:PORT, serial:///dev/ttyACM0:921600"


def check_connection_url(url: str) -> None:
    """A LinkError for a URL MAVSDK would refuse by scheme (it also prints its own line to stderr then)."""
    scheme, sep, rest = url.partition("://")
    if not sep or scheme.lower() not in CONNECTION_SCHEMES or (not rest and scheme.lower() != "raw"):
        raise LinkError(f"cannot open MAVLink connection {url!r}: unknown form (forms: {CONNECTION_FORMS})")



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
            return Geotag(lat=math.nan, lon=math.nan, alt=math.nan, yaw=math.nan, speed=math.nan, source="none",
                          gap_s=math.inf)
        times = [s.t for s in samples]
        i = bisect.bisect_left(times, t)
        if i < len(samples) and samples[i].t == t:
            s = samples[i]
            return Geotag(lat=s.lat, lon=s.lon, alt=s.alt, yaw=s.yaw, speed=math.hypot(s.vn, s.ve),
                          source="interpolated", gap_s=0.0)
        if 0 < i < len(samples):
            a, b = samples[i - 1], samples[i]
            w = (t - a.t) / (b.t - a.t)
            return Geotag(
                lat=a.lat + w * (b.lat - a.lat), lon=a.lon + w * (b.lon - a.lon), alt=a.alt + w * (b.alt - a.alt),
                yaw=_lerp_angle(a.yaw, b.yaw, w),
                speed=(1 - w) * math.hypot(a.vn, a.ve) + w * math.hypot(b.vn, b.ve),
                source="interpolated", gap_s=min(t - a.t, b.t - t),
            )
        s = samples[-1] if i >= len(samples) else samples[0]
        dt = t - s.t
        if abs(dt) <= self.max_extrapolation_s:
            lat, lon = _offset(s.lat, s.lon, s.vn * dt, s.ve * dt)
            source = "extrapolated"
        else:
            lat, lon, source = s.lat, s.lon, "stale"
        return Geotag(lat=lat, lon=lon, alt=s.alt, yaw=s.yaw, speed=math.hypot(s.vn, s.ve), source=source,
                      gap_s=abs(dt))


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
    hdg = fields.get("hdg", 65535)
    vn, ve = fields.get("vx", 0) / 100.0, fields.get("vy", 0) / 100.0
    if hdg == 65535:
        yaw = math.degrees(math.atan2(ve, vn)) % 360.0
    else:
        yaw = hdg / 100.0
    return PositionSample(t=fields["time_boot_ms"] / 1000.0, lat=fields["lat"] / 1e7, lon=fields["lon"] / 1e7,
                          alt=fields["relative_alt"] / 1000.0, vn=vn, ve=ve, yaw=yaw, received=received)


def to_mavsdk_item(item: Any, mission_type: int = 0):
    """A mission item (seq, frame, command, current, autocontinue, param1..4, x = lat deg, y = lon deg, z)
    as MAVSDK's raw MissionItem (x, y scaled to int32 for global frames)."""
    from mavsdk.plugins.mission_raw import MissionItem

    frame = int(item.frame)
    if frame in GLOBAL_FRAMES:
        x, y = int(round(float(item.x) * 1e7)), int(round(float(item.y) * 1e7))
    else:
        x, y = int(round(float(item.x))), int(round(float(item.y)))
    return MissionItem(
        seq=int(item.seq), frame=frame, command=int(item.command), current=int(item.current),
        autocontinue=int(item.autocontinue), param1=float(item.param1), param2=float(item.param2),
        param3=float(item.param3), param4=float(item.param4), x=x, y=y, z=float(item.z),
        mission_type=mission_type,
    )


def _same_param(a: float, b: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= 1e-3 * max(1.0, abs(a))


def mission_differences(sent: list, got: list) -> list[str]:
    """What differs between the uploaded and the downloaded raw items (empty: they match)."""
    if len(sent) != len(got):
        return [f"{len(sent)} items uploaded, {len(got)} downloaded"]
    problems = []
    for a, b in zip(sent, got, strict=True):
        for name in ("frame", "command", "x", "y"):
            if int(getattr(a, name)) != int(getattr(b, name)):
                problems.append(f"item {a.seq}: {name} {getattr(a, name)} != {getattr(b, name)}")
        for name in ("param1", "param2", "param3", "param4", "z"):
            if not _same_param(float(getattr(a, name)), float(getattr(b, name))):
                problems.append(f"item {a.seq}: {name} {getattr(a, name)} != {getattr(b, name)}")
    return problems


# --- the link -----------------------------------------------------------------------------------------------


@dataclass
class VehicleState:
    connected: bool = False
    mode: str = "UNKNOWN"
    armed: bool = False
    in_air: bool = False
    mission_current: int = 0
    mission_total: int = 0
    home: tuple[float, float, float] | None = None  # lat, lon, absolute altitude
    global_position_ok: bool = False
    home_position_ok: bool = False
    last_reached: int = -1
    mission_state: int = 0  # MISSION_CURRENT.mission_state (MAVLink 2 extension; 5 = complete), 0 unknown
    reboots: int = 0
    version: int = 0  # bumped on every update
    _waiters: list = field(default_factory=list, repr=False)

    @property
    def mission_finished(self) -> bool:
        if self.mission_total <= 0:
            return False
        return (self.mission_state == 5 or self.last_reached >= self.mission_total - 1
                or self.mission_current >= self.mission_total)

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


def _route_mavsdk_logs() -> None:
    from mavsdk import LogLevel, log_subscribe

    levels = {LogLevel.DEBUG: logging.DEBUG, LogLevel.INFO: logging.DEBUG, LogLevel.WARN: logging.WARNING,
              LogLevel.ERROR: logging.WARNING}

    def handler(level, message, file, line):
        mavsdk_log.log(levels.get(level, logging.INFO), "%s", message)
        return True  # not to stdout: the terminal belongs to the progress display

    log_subscribe(handler)


def _settle(fut: asyncio.Future, value) -> None:
    if not fut.done():
        fut.set_result(value)


class VehicleLink:
    """One autopilot over MAVSDK. Use `async with VehicleLink(config, on_event) as link:`."""

    def __init__(self, config: LinkConfig, on_event: Callable[[str, str], None] | None = None):
        self.config = config
        self.state = VehicleState()
        self.positions = PositionHistory()
        self.clock = VehicleClock()
        self._on_event = on_event or (lambda kind, message: None)
        self._mavsdk = None
        self._system = None
        self._tasks: list[asyncio.Task] = []

    async def __aenter__(self) -> VehicleLink:
        await self.connect()
        return self

    async def __aexit__(self, *exc) -> None:
        await self.close()

    # -- connection ------------------------------------------------------------------------------------------

    async def connect(self) -> None:
        from mavsdk.asyncio import ComponentType, Configuration, Mavsdk, MavsdkConnectionError
        from mavsdk.asyncio.plugins.action import ActionAsync
        from mavsdk.asyncio.plugins.mavlink_direct import MavlinkDirectAsync
        from mavsdk.asyncio.plugins.mission_raw import MissionRawAsync
        from mavsdk.asyncio.plugins.telemetry import TelemetryAsync

        url = self.config.url
        check_connection_url(url)
        _route_mavsdk_logs()
        self._mavsdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
        try:
            await asyncio.wait_for(self._mavsdk.add_any_connection(url), self.config.connect_timeout_s)
        except (MavsdkConnectionError, TimeoutError) as exc:
            await self.close()
            raise LinkError(f"cannot open MAVLink connection {url!r}: {exc or 'timed out'} (forms: "
                            f"{CONNECTION_FORMS})") from None
        system = await self._mavsdk.first_autopilot(timeout_s=self.config.connect_timeout_s)
        if system is None:
            await self.close()
            raise LinkError(f"no autopilot heard on {url} within {self.config.connect_timeout_s:.0f} s; is the "
                            f"vehicle (or `overfomo sitl`) running and sending to this address?")
        self._system = system
        self.state.connected = True
        self.action = ActionAsync(system)
        self.telemetry = TelemetryAsync(system)
        self.mission = MissionRawAsync(system)
        self.direct = MavlinkDirectAsync(system)
        self._watch(self._watch_connection(), "connection")
        self._watch(self._watch_positions(), "positions")
        self._watch(self._watch_direct("MISSION_ITEM_REACHED", self._on_item_reached), "item-reached")
        self._watch(self._watch_direct("MISSION_CURRENT", self._on_mission_current), "mission-current")
        self._watch(self._watch_stream(self.telemetry.subscribe_flight_mode(), self._on_mode), "flight-mode")
        self._watch(self._watch_stream(self.telemetry.subscribe_armed(), self._on_armed), "armed")
        self._watch(self._watch_stream(self.telemetry.subscribe_in_air(), self._on_in_air), "in-air")
        self._watch(self._watch_stream(self.telemetry.subscribe_home(), self._on_home), "home")
        self._watch(self._watch_stream(self.telemetry.subscribe_health(), self._on_health), "health")
        self._watch(self._watch_stream(self.mission.subscribe_mission_progress(), self._on_progress), "progress")
        self._watch(self._watch_stream(self.telemetry.subscribe_status_text(), self._on_status_text), "statustext")
        await self._request_rates()

    async def _request_rates(self) -> None:
        rate = self.config.position_rate_hz
        for name in ("set_rate_position", "set_rate_in_air", "set_rate_home"):
            try:
                await asyncio.wait_for(getattr(self.telemetry, name)(rate if name == "set_rate_position" else 2.0),
                                       self.config.command_timeout_s)
            except Exception as exc:  # noqa: BLE001 - a rate the vehicle will not set is not fatal
                log.debug("%s refused: %s", name, exc)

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
        stream = self._system.is_connected_state()
        try:
            async for connected in stream:
                if connected == self.state.connected:
                    continue
                self.state.connected = connected
                self._on_event("link_back" if connected else "link_lost",
                               "autopilot link restored" if connected else "autopilot link lost; waiting for it")
                self.state.touch()
        finally:
            await stream.aclose()

    async def _watch_positions(self) -> None:
        stream = self.direct.subscribe_message("GLOBAL_POSITION_INT")
        try:
            async for message in stream:
                received = time.monotonic()
                try:
                    sample = parse_global_position_int(json.loads(message.fields_json), received)
                except (KeyError, ValueError, TypeError) as exc:
                    log.debug("unusable GLOBAL_POSITION_INT: %s", exc)
                    continue
                latest = self.positions.latest
                if latest is not None and sample.t < latest.t - 5.0:
                    self.state.reboots += 1
                    self._on_event("vehicle_rebooted", f"vehicle clock went back from {latest.t:.1f} s to "
                                                       f"{sample.t:.1f} s: the autopilot restarted")
                self.positions.add(sample)
                self.clock.observe(sample.t, received)
                self.state.touch()
        finally:
            await stream.aclose()

    async def _watch_direct(self, name: str, handler) -> None:
        stream = self.direct.subscribe_message(name)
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

    def _on_item_reached(self, fields: dict) -> None:
        self.state.last_reached = max(self.state.last_reached, int(fields["seq"]))

    def _on_mission_current(self, fields: dict) -> None:
        self.state.mission_state = int(fields.get("mission_state", 0))
        if self.state.mission_state in (1, 2):  # no mission / not started: a fresh upload or a reboot
            self.state.last_reached = -1

    def _on_mode(self, mode) -> None:
        self.state.mode = getattr(mode, "name", str(mode))

    def _on_armed(self, armed: bool) -> None:
        self.state.armed = bool(armed)

    def _on_in_air(self, in_air: bool) -> None:
        self.state.in_air = bool(in_air)

    def _on_home(self, home) -> None:
        if math.isfinite(home.latitude_deg) and math.isfinite(home.longitude_deg):
            self.state.home = (home.latitude_deg, home.longitude_deg, home.absolute_altitude_m)

    def _on_health(self, health) -> None:
        self.state.global_position_ok = bool(health.is_global_position_ok)
        self.state.home_position_ok = bool(health.is_home_position_ok)

    def _on_status_text(self, status) -> None:
        # What the autopilot says (arming refused, failsafes, mission events) belongs in the flight log.
        kind = getattr(getattr(status, "type", None), "name", "INFO")
        self._on_event("vehicle", f"vehicle {kind.lower()}: {status.text}")

    def _on_progress(self, progress) -> None:
        self.state.mission_current, self.state.mission_total = int(progress.current), int(progress.total)

    @property
    def vehicle_time(self) -> float | None:
        """The vehicle's time since boot as last reported (None before the first position)."""
        latest = self.positions.latest
        return None if latest is None else latest.t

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
            if latest is not None and latest.t >= t - 1e-6:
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
            self.config.ready_timeout_s)
        if not ready:
            missing = [what for what, ok in (("a global position fix", self.state.global_position_ok),
                                             ("a home position", self.state.home is not None),
                                             ("position telemetry", len(self.positions) > 0)) if not ok]
            raise LinkError(f"the vehicle reported no {' and no '.join(missing)} within "
                            f"{self.config.ready_timeout_s:.0f} s; check its GPS and telemetry")
        return self.state.home

    # -- commands --------------------------------------------------------------------------------------------

    async def _callback_call(self, plugin, name: str, *args, timeout_s: float):
        """Call a plugin's `<name>_async(*args, callback)` and await its callback, bounded. Returns the
        callback's data (if any); raises CommandFailed unless MAVSDK says SUCCESS."""
        loop = asyncio.get_running_loop()
        fut = loop.create_future()

        def callback(result, *rest):
            loop.call_soon_threadsafe(_settle, fut, (result, rest[:-1]))

        # The C call only queues the request, but it takes MAVSDK's locks: keep it off the event loop.
        await loop.run_in_executor(None, lambda: getattr(plugin, f"{name}_async")(*args, callback))
        try:
            result, data = await asyncio.wait_for(fut, timeout_s)
        except TimeoutError:
            raise CommandFailed(f"{name}()", f"no answer within {timeout_s:.1f} s") from None
        if getattr(result, "name", "") != "SUCCESS":
            shown = ", ".join(f"{len(a)} items" if isinstance(a, list) else str(a) for a in args)
            raise CommandFailed(f"{name}({shown})", getattr(result, "name", str(result)))
        return data[0] if data else None

    async def set_speed(self, speed_mps: float) -> float:
        """DO_CHANGE_SPEED (ground speed); returns seconds until the autopilot's ack."""
        started = time.monotonic()
        await self._callback_call(self.action._plugin, "set_current_speed", float(speed_mps),
                                  timeout_s=self.config.command_timeout_s)
        return time.monotonic() - started

    async def arm(self) -> None:
        await self._callback_call(self.action._plugin, "arm", timeout_s=self.config.command_timeout_s)

    async def takeoff(self) -> None:
        await self._callback_call(self.action._plugin, "takeoff", timeout_s=self.config.command_timeout_s)

    async def set_takeoff_altitude(self, altitude_m: float) -> None:
        await self._callback_call(self.action._plugin, "set_takeoff_altitude", float(altitude_m),
                                  timeout_s=self.config.command_timeout_s)

    async def return_to_launch(self) -> None:
        await self._callback_call(self.action._plugin, "return_to_launch", timeout_s=self.config.command_timeout_s)

    async def hold(self) -> None:
        await self._callback_call(self.action._plugin, "hold", timeout_s=self.config.command_timeout_s)

    async def start_mission(self) -> None:
        await self._callback_call(self.mission._plugin, "start_mission", timeout_s=self.config.command_timeout_s)
        # Accepted means the vehicle is in AUTO.MISSION now; the next heartbeat (1 Hz, maybe lost) will say so
        # again, but adaptation need not wait for it.
        self.state.mode = "MISSION"
        self.state.touch()

    async def set_current_mission_item(self, index: int) -> None:
        await self._callback_call(self.mission._plugin, "set_current_mission_item", int(index),
                                  timeout_s=self.config.command_timeout_s)

    async def upload_mission(self, raw_items: list) -> None:
        await self._callback_call(self.mission._plugin, "upload_mission", raw_items,
                                  timeout_s=self.config.mission_timeout_s)

    async def download_mission(self) -> list:
        return await self._callback_call(self.mission._plugin, "download_mission",
                                         timeout_s=self.config.mission_timeout_s) or []

    async def upload_and_verify(self, raw_items: list, *, attempts: int = 4) -> None:
        """Upload, download, compare: the vehicle flies exactly the mission we planned or we do not fly.
        A lossy link may fail a transfer: try again, a few times."""
        for attempt in range(1, attempts + 1):
            try:
                await self.upload_mission(raw_items)
                problems = mission_differences(raw_items, await self.download_mission())
            except CommandFailed as exc:
                if attempt == attempts:
                    raise
                self._on_event("upload_retry", f"mission transfer failed ({exc}); trying again")
                with contextlib.suppress(Exception):
                    await asyncio.wait_for(self.mission.cancel_mission_upload(), 2.0)
                continue
            if not problems:
                return
            if attempt == attempts:
                raise LinkError("the mission read back from the vehicle differs from the one sent: "
                                + "; ".join(problems[:3]))
            self._on_event("upload_retry", f"mission read back differs ({problems[0]}); uploading again")

    async def close(self) -> None:
        tasks, self._tasks = self._tasks, []
        for task in tasks:
            task.cancel()
        if tasks:
            await asyncio.wait(tasks, timeout=2.0)
        for name in ("action", "telemetry", "mission", "direct"):
            plugin = self.__dict__.pop(name, None)
            if plugin is not None:
                with contextlib.suppress(Exception):
                    plugin.destroy()
        if self._mavsdk is not None:
            mavsdk, self._mavsdk = self._mavsdk, None
            mavsdk.destroy()
        self.state.connected = False
