"""The SITL bridge: a simulated PX4 multicopter on MAVLink with a camera stream, wired from its parts.

    bridge = Bridge(BridgeConfig(field_dir="fields/demo", clock=ClockMode.SPEEDUP, speedup=10))
    bridge.start()           # in a background thread; returns once it listens
    ...                      # fly it with MAVSDK on udpin://0.0.0.0:14540, read tcp://127.0.0.1:5600
    bridge.stop()

or `bridge.run()` to block (the `overfomo sitl` command). The simulation advances in fixed steps of
simulated time (`vehicle.step_s`); the clock decides when (see clock.py). Frames are taken at whole
multiples of the frame interval of simulated time while the vehicle is airborne (above 0.5 m). In lockstep
those instants are sync instants: time goes from one to the next in one go and clients see only their states.
"""

from __future__ import annotations

import asyncio
import logging
import math
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from mission.camera import CameraModel
from mission.errors import UserError
from mission.frame_stream import DEFAULT_CAMERA_URL, encode_frame
from mission.signing_key import load_signing_key
from sitl_bridge.camera.emulator import CameraEmulator, CameraPose
from sitl_bridge.camera.header import frame_header
from sitl_bridge.camera.stream import CameraStreamServer
from sitl_bridge.clock import DEFAULT_LOCKSTEP_SPEEDUP, ClockMode, SimClock
from sitl_bridge.protocol.autopilot import AutopilotProtocol, ProtocolConfig
from sitl_bridge.protocol.links import parse_link_url
from sitl_bridge.vehicle.events import Text
from sitl_bridge.vehicle.faults import Fault
from sitl_bridge.vehicle.params import ParamError, ParamStore
from sitl_bridge.vehicle.px4_profile import DEFAULT_PROFILE, Px4Profile
from sitl_bridge.vehicle.sim_vehicle import SimVehicle, VehicleConfig

log = logging.getLogger(__name__)

DEFAULT_MAVLINK_URL = "udpout://127.0.0.1:14540"
AIRBORNE_ALT_M = 0.5
TICK_S = 0.005  # wall-clock period of the simulation and telemetry loops

EXIT_LANDED = 0
EXIT_MAX_SIM_TIME = 3


@dataclass(frozen=True, kw_only=True)
class BridgeConfig:
    field_dir: Path | str
    home: tuple[float, float] | None = None  # (lat, lon); default: the first vertex of the field outline
    home_amsl: float = 100.0
    mavlink_url: str = DEFAULT_MAVLINK_URL
    gcs_url: str | None = None
    camera_url: str = DEFAULT_CAMERA_URL
    clock: ClockMode = ClockMode.REALTIME
    speedup: float | None = None  # SPEEDUP: the factor; LOCKSTEP: the cap (default 50)
    seed: int = 0
    wind_speed: float = 0.0
    wind_from_deg: float = 0.0
    gps_noise_m: float = 0.0
    gps_fix_after_s: float = 1.0
    camera: CameraModel = field(default_factory=CameraModel)
    exposure_s: float | None = None  # physical blur model; None: the paper's L(v)
    blur: bool = True  # False: sharp frames at any speed (the evaluation's ideal flight)
    frame_encoding: str = "rgb8"
    params: dict[str, float] = field(default_factory=dict)
    signing_key_file: Path | str | None = None
    exit_on_landed: bool = False
    max_sim_time_s: float | None = None
    mission_retry_s: float = 0.25
    lockstep_timeout_s: float = 30.0
    step_s: float = 0.02
    px4: Px4Profile = DEFAULT_PROFILE  # which PX4 version's behaviour (px4_profile.py)
    faults: tuple[Fault, ...] = ()  # injected faults (faults.py)


class Bridge:
    def __init__(self, config: BridgeConfig, *, on_ready=None):
        """`on_ready(line)` is called (in the bridge's thread) once it listens, with the 'sitl ready' line."""
        self.config = config
        self._on_ready = on_ready
        field_dir = Path(config.field_dir)
        if not field_dir.is_dir():
            raise UserError(f"{field_dir}: not a field folder")
        for url in (config.mavlink_url, config.gcs_url):
            if url:
                parse_link_url(url)
        if config.frame_encoding not in ("rgb8", "png"):
            raise UserError(f"frame encoding must be rgb8 or png, got {config.frame_encoding!r}")
        if config.clock == ClockMode.SPEEDUP and not (config.speedup and config.speedup > 0):
            raise UserError(f"--speedup must be a positive factor, got {config.speedup}")
        for name, value in (("wind speed", config.wind_speed), ("GPS noise", config.gps_noise_m)):
            if not (math.isfinite(value) and value >= 0):
                raise UserError(f"{name} must be a non-negative number, got {value}")
        from mission.field import load_field_dir

        folder = load_field_dir(field_dir)
        home = config.home or folder.field.default_home
        self.emulator = CameraEmulator.from_file(
            folder.orthomosaic or field_dir / "orthomosaic.tif", config.camera, exposure_s=config.exposure_s
        )
        try:
            self.params = ParamStore(overrides=config.params)
        except ParamError as exc:
            raise UserError(str(exc)) from None
        self.vehicle = SimVehicle(
            VehicleConfig(
                home_lat=home[0],
                home_lon=home[1],
                home_amsl=config.home_amsl,
                seed=config.seed,
                step_s=config.step_s,
                wind_speed=config.wind_speed,
                wind_from_deg=config.wind_from_deg,
                gps_noise_m=config.gps_noise_m,
                gps_fix_after_s=config.gps_fix_after_s,
                px4=config.px4,
                faults=config.faults,
            ),
            self.params,
        )
        key = load_signing_key(config.signing_key_file) if config.signing_key_file else None
        self.protocol = AutopilotProtocol(
            self.vehicle, self.params, ProtocolConfig(mission_retry_s=config.mission_retry_s, signing_key=key)
        )
        speedup = config.speedup
        if config.clock == ClockMode.LOCKSTEP and not speedup:
            speedup = DEFAULT_LOCKSTEP_SPEEDUP
        self.clock = SimClock(mode=config.clock, speedup=speedup or 1.0)
        try:
            self.camera_server = CameraStreamServer(config.camera_url)
        except ValueError as exc:
            raise UserError(str(exc)) from None
        self.frames_taken = 0
        self.exit_code: int | None = None
        self.ready = threading.Event()
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None
        self._thread: threading.Thread | None = None
        self._error: BaseException | None = None
        self._took_off = False
        self._frame_seq = 0
        self._held: list = []  # lockstep: what the vehicle reported, for the next sync instant
        self._next_frame_t = config.camera.frame_interval_s

    # -- addresses (valid once ready) ------------------------------------------------------------------
    @property
    def mavlink_addresses(self) -> list[str]:
        return [link.address for link in self.protocol.links]

    @property
    def camera_url(self) -> str:
        return self.camera_server.url

    def ready_line(self) -> str:
        return f"sitl ready: mavlink -> {', '.join(self.mavlink_addresses)}, camera on {self.camera_url}"

    # -- running ---------------------------------------------------------------------------------------
    def run(self) -> int:
        """Run until stopped (Ctrl-C), landed (exit_on_landed) or out of simulated time; the exit code."""
        asyncio.run(self.serve())
        return self.exit_code if self.exit_code is not None else 0

    def start(self, timeout_s: float = 10.0) -> Bridge:
        """Run in a background thread; returns once the links and the camera server listen."""
        self._thread = threading.Thread(target=self._thread_main, name="sitl-bridge", daemon=True)
        self._thread.start()
        if not self.ready.wait(timeout_s):
            raise RuntimeError("the bridge did not start in time")
        if self._error is not None:
            raise self._error
        return self

    def _thread_main(self) -> None:
        try:
            asyncio.run(self.serve())
        except BaseException as exc:  # noqa: BLE001 - handed to the starting thread
            self._error = exc
            self.ready.set()

    def stop(self, timeout_s: float = 10.0) -> None:
        if self._loop is not None and self._stop is not None and not self._loop.is_closed():
            try:
                self._loop.call_soon_threadsafe(self._stop.set)
            except RuntimeError:
                pass  # the loop already finished
        if self._thread is not None:
            self._thread.join(timeout_s)
            self._thread = None

    def __enter__(self) -> Bridge:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    @property
    def finished(self) -> bool:
        return self.exit_code is not None

    @property
    def running(self) -> bool:
        """Started with `start()` and its thread still runs."""
        return self._thread is not None and self._thread.is_alive()

    def call_soon(self, callback) -> None:
        """Run `callback()` on the bridge's event loop (thread-safe): for tools that drive the vehicle
        directly, such as the simulation benchmark."""
        if self._loop is None or self._loop.is_closed():
            raise RuntimeError("the bridge is not running")
        self._loop.call_soon_threadsafe(callback)

    async def serve(self) -> None:
        self._loop = asyncio.get_running_loop()
        self._stop = asyncio.Event()
        urls = [self.config.mavlink_url] + ([self.config.gcs_url] if self.config.gcs_url else [])
        try:
            await self.protocol.open(urls)
            try:
                await self.camera_server.start()
            except OSError as exc:
                raise UserError(
                    f"cannot serve the camera stream on {self.config.camera_url}: {exc.strerror}"
                ) from None
            log.debug("%s", self.ready_line())
            if self._on_ready is not None:
                self._on_ready(self.ready_line())
            self.ready.set()
            simulate = asyncio.create_task(self._simulate())
            telemetry = asyncio.create_task(self._telemetry())
            stop = asyncio.create_task(self._stop.wait())
            done, _ = await asyncio.wait({simulate, telemetry, stop}, return_when=asyncio.FIRST_COMPLETED)
            for task in (simulate, telemetry, stop):
                task.cancel()
            for task in (simulate, telemetry, stop):
                try:
                    await task
                except asyncio.CancelledError:
                    pass
            for task in done:
                if not task.cancelled() and task.exception() is not None:
                    raise task.exception()
        finally:
            self.protocol.close()
            await self.camera_server.close()

    async def _telemetry(self) -> None:
        while True:
            self.protocol.tick(time.monotonic())
            await asyncio.sleep(TICK_S)

    async def _simulate(self) -> None:
        vehicle, clock = self.vehicle, self.clock
        step = self.config.step_s
        lockstep = clock.mode == ClockMode.LOCKSTEP
        clock.start(time.monotonic(), vehicle.t)
        while True:
            if self._holding_on_ground():
                if not clock.paused:  # the hold's instant is a sync instant: clients see it from now on
                    clock.pause()
                    self._announce(vehicle.take_events())
                    self._sync()
                self._announce(vehicle.take_events())  # what the commands said meanwhile ("Armed", a mode)
                self._send_held()
            elif clock.paused:
                if lockstep:  # the hold's end, too: clients see the state a command left before time runs
                    self._sync()
                clock.resume(time.monotonic(), vehicle.t)
            due = clock.due(time.monotonic(), vehicle.t)
            if lockstep:
                if due + step / 2 >= self._next_frame_t and not self._holding_on_ground():
                    if await self._run_to_sync_instant():
                        return
            else:
                while vehicle.t + step / 2 <= due:
                    vehicle.advance()
                    self._announce(vehicle.take_events())
                    if self._check_finished():
                        return
                    self._maybe_take_frame()
            await asyncio.sleep(TICK_S)

    async def _run_to_sync_instant(self) -> bool:
        """Lockstep: simulate up to the next frame instant in one go, without yielding, then send the state
        burst and wait for the frame's acks (a frame instant on the ground has no frame, and waits for
        none). Telemetry goes out only between such instants, so a client only ever sees the state of one,
        and the time of everything it hears is a frame instant. True when the flight is over."""
        vehicle = self.vehicle
        while True:
            vehicle.advance()
            self._announce(vehicle.take_events())
            if self._check_finished():
                self._sync()
                return True
            at_sync = vehicle.t + 1e-9 >= self._next_frame_t
            waiting = self._maybe_take_frame()
            if at_sync:
                break
            if self._holding_on_ground():
                return False  # the hold's instant is the sync instant (see _simulate)
        self._sync()
        if waiting is not None:
            receivers, seq = waiting
            self.clock.pause()
            acked = await self.camera_server.wait_for_acks(receivers, seq, self.config.lockstep_timeout_s)
            if not acked:
                log.warning(
                    "lockstep: frame %d not acknowledged within %.0f s; going on",
                    seq,
                    self.config.lockstep_timeout_s,
                )
            self.clock.resume(time.monotonic(), vehicle.t)
        return False

    def _announce(self, events) -> None:
        """Tell the clients what the vehicle reported. In lockstep it all waits for the next sync instant
        (`_sync`): a client hears nothing between two instants, so it never sees a change (an item reached,
        a new mode) while its clock still reads the instant before, whatever its threads' timing."""
        if self.clock.mode == ClockMode.LOCKSTEP:
            self._held += events
        elif events:
            self.protocol.announce(events)

    def _sync(self) -> None:
        """A lockstep sync instant: SYSTEM_TIME first (a client's clock reads this instant before it hears any
        change), what the vehicle reported since the last instant, the state burst (GLOBAL_POSITION_INT last:
        a client that has the position of the instant has everything before it), then the STATUSTEXTs."""
        self.protocol.send_now("SYSTEM_TIME")
        self._send_held(state_burst=True)

    def _send_held(self, *, state_burst: bool = False) -> None:
        held, self._held = self._held, []
        changes = [event for event in held if not isinstance(event, Text)]
        if changes:
            self.protocol.announce(changes)
        if state_burst:
            self.protocol.send_state_now()
        texts = [event for event in held if isinstance(event, Text)]
        if texts:
            self.protocol.announce(texts)

    def _holding_on_ground(self) -> bool:
        """Lockstep: simulated time stands still while the vehicle waits on the ground for a command, so that a
        flight starts at the same instant however long its client took to load, connect, upload and arm."""
        return self.clock.mode == ClockMode.LOCKSTEP and self.vehicle.waiting_on_ground

    def _check_finished(self) -> bool:
        state = self.vehicle.state
        if state.alt > AIRBORNE_ALT_M:
            self._took_off = True
        if (
            self.config.exit_on_landed
            and self._took_off
            and not self.vehicle.commander.armed
            and state.alt <= 0
        ):
            log.info("landed and disarmed after %.1f s of simulated time", state.t)
            self.exit_code = EXIT_LANDED
            return True
        limit = self.config.max_sim_time_s
        if limit is not None and state.t >= limit:
            log.info("simulated time limit of %.0f s reached", limit)
            self.exit_code = EXIT_MAX_SIM_TIME if self.config.exit_on_landed else 0
            return True
        return False

    def _maybe_take_frame(self):
        """At a frame instant: render, stream and announce a frame. In lockstep, returns (clients, seq)
        to wait for."""
        vehicle = self.vehicle
        if vehicle.t + 1e-9 < self._next_frame_t:
            return None
        interval = self.config.camera.frame_interval_s
        self._next_frame_t = (math.floor(vehicle.t / interval + 1e-9) + 1) * interval
        state = vehicle.state
        if state.alt < AIRBORNE_ALT_M:
            return None
        lat, lon, alt = vehicle.true_position()
        yaw_deg = math.degrees(state.yaw) % 360.0
        speed = state.ground_speed
        pose = CameraPose(lat=lat, lon=lon, alt=alt, yaw_deg=yaw_deg, speed_mps=speed)
        image = self.emulator.render(pose, blur=self.config.blur)
        seq = self._frame_seq
        self._frame_seq += 1
        self.frames_taken += 1
        header = frame_header(
            seq,
            state.t,
            pose,
            roll_deg=math.degrees(state.roll),
            pitch_deg=math.degrees(state.pitch),
            vel_ned=(state.vel_north, state.vel_east, -state.climb),
            camera=self.config.camera,
            exposure_s=self.config.exposure_s,
            blur=self.config.blur,
            source="overfomo-sitl",
            mode=vehicle.navigator.mode.name,
            mission_seq=vehicle.navigator.current_seq,
        )
        receivers = self.camera_server.broadcast(encode_frame(header, image, self.config.frame_encoding))
        self.protocol.camera_image_captured(seq, lat, lon, alt, yaw_deg)
        if self.clock.mode == ClockMode.LOCKSTEP and receivers:
            return receivers, seq
        return None
