"""`overfomo sitl --autopilot px4-sih | ardupilot-sitl`: a real autopilot's SITL as the vehicle, the camera
at its true pose, until stopped (Ctrl-C, SIGTERM), landed (`exit_on_landed`) or out of simulated time. The
autopilot never outlives it.

What differs between the autopilots is a `RealAutopilot`: how it starts, how its truth reaches the camera
(PX4's display link, ArduPilot's SIM_STATE with its MAVLink routed to UDP), what the ready line says.
"""

from __future__ import annotations

import asyncio
import contextlib
import signal
import threading
from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from mission.camera import CameraModel
from mission.errors import UserError
from sitl_bridge.autopilots.ardupilot import ArduCopterConfig
from sitl_bridge.autopilots.camera import AIRBORNE_ALT_M, TruePoseCamera
from sitl_bridge.autopilots.process import SitlProcess
from sitl_bridge.autopilots.px4 import Px4SihConfig
from sitl_bridge.camera.emulator import CameraEmulator
from sitl_bridge.camera.stream import CameraStreamServer

POLL_S = 0.2  # how often the run looks at the autopilot's process and the vehicle
LINGER_S = 2.0  # after the disarm, before the autopilot stops: its clients hear the disarm first


class RealAutopilot(Protocol):
    """One autopilot's SITL as the run needs it (sitl_bridge.autopilots.px4.Px4Sih,
    sitl_bridge.autopilots.ardupilot_run.ArduCopterSitl)."""

    source: str  # the frame header's source
    home_amsl: float

    def start(self, tcp_ports: tuple[int, ...]) -> SitlProcess: ...

    async def connect(self, camera: TruePoseCamera, process: SitlProcess) -> Callable[[], Awaitable[None]]:
        """Feed the camera its truth (and route what must be routed) until the returned close is awaited."""

    def ready_line(self, camera_url: str) -> str: ...


def autopilot_for(config: Px4SihConfig | ArduCopterConfig) -> RealAutopilot:
    if isinstance(config, ArduCopterConfig):
        from sitl_bridge.autopilots.ardupilot_run import ArduCopterSitl

        return ArduCopterSitl(config)
    from sitl_bridge.autopilots.px4 import Px4Sih

    return Px4Sih(config)


@dataclass(frozen=True, kw_only=True)
class RealSitlConfig:
    field_dir: Path
    autopilot: Px4SihConfig | ArduCopterConfig
    camera_url: str = "tcp://127.0.0.1:5600"
    camera: CameraModel = CameraModel()
    exposure_s: float | None = None
    blur: bool = True
    encoding: str = "rgb8"
    exit_on_landed: bool = False
    max_sim_time_s: float | None = None


class RealSitlRun:
    """One run; `exit_code` once it is over."""

    def __init__(self, config: RealSitlConfig, *, on_ready: Callable[[str], None] | None = None):
        from mission.field import load_field_dir

        field_dir = Path(config.field_dir)
        if not field_dir.is_dir():
            raise UserError(f"{field_dir}: not a field folder")
        folder = load_field_dir(field_dir)
        self.autopilot = autopilot_for(config.autopilot)
        self.config = config
        self.on_ready = on_ready
        # what can be refused is refused before the autopilot starts
        self.emulator = CameraEmulator.from_file(
            folder.orthomosaic or field_dir / "orthomosaic.tif", config.camera, exposure_s=config.exposure_s
        )
        try:
            self.server = CameraStreamServer(config.camera_url)
        except ValueError as exc:
            raise UserError(str(exc)) from None
        self.process: SitlProcess | None = None
        self.camera: TruePoseCamera | None = None
        self.exit_code: int | None = None
        self.reason = ""
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None

    def stop(self) -> None:
        """End the run from another thread (as SIGTERM does for the command)."""
        if self._loop is not None and self._stop is not None and not self._loop.is_closed():
            with contextlib.suppress(RuntimeError):  # the loop already finished
                self._loop.call_soon_threadsafe(self._stop.set)

    def ready_line(self) -> str:
        return self.autopilot.ready_line(self.server.url)

    def run(self) -> int:
        self.process = self.autopilot.start((self.server.port,) if self.server.port else ())
        try:
            asyncio.run(self._serve())
        finally:
            self.process.stop()
        return self.exit_code if self.exit_code is not None else 0

    async def _serve(self) -> None:
        loop = asyncio.get_running_loop()
        stop = self._stop = asyncio.Event()
        self._loop = loop
        if threading.current_thread() is threading.main_thread():  # as a command; in a thread, `stop()`
            for sig in (signal.SIGINT, signal.SIGTERM):
                loop.add_signal_handler(sig, stop.set)
        try:
            await self.server.start()
        except OSError as exc:
            raise UserError(
                f"cannot serve the camera stream on {self.config.camera_url}: {exc.strerror}"
            ) from None
        self.camera = TruePoseCamera(
            self.emulator,
            self.server,
            camera=self.config.camera,
            home_amsl=self.autopilot.home_amsl,
            blur=self.config.blur,
            encoding=self.config.encoding,
            source=self.autopilot.source,
        )
        # getting ready can take a while (ArduCopter: its EKF, 40 simulated seconds): a stop ends it too
        connecting = asyncio.ensure_future(self.autopilot.connect(self.camera, self.process))
        stopped = asyncio.ensure_future(stop.wait())
        await asyncio.wait({connecting, stopped}, return_when=asyncio.FIRST_COMPLETED)
        if not connecting.done():
            connecting.cancel()
            await asyncio.wait({connecting})
        if connecting.cancelled() or connecting.exception() is not None:
            stopped.cancel()
            await self.server.close()
            if connecting.cancelled():
                self._end(0, "stopped before the autopilot was ready")
                return
            raise connecting.exception()
        close_truth = connecting.result()
        if self.on_ready is not None:
            self.on_ready(self.ready_line())
        took_off = False
        try:
            while not stop.is_set():
                await asyncio.wait({stopped}, timeout=POLL_S)
                if not self.process.running():
                    self._end(1, f"{self.process.name} exited during the run: {self.process.log_tail()}")
                    return
                latest = self.camera.latest
                if latest is None:
                    continue
                took_off = took_off or latest.alt > AIRBORNE_ALT_M
                if self.config.exit_on_landed and took_off and self.camera.armed is False:
                    # the autopilot disarms a second or two after it lands; its clients hear it at 1 Hz
                    await asyncio.wait({stopped}, timeout=LINGER_S)
                    self._end(0, "landed and disarmed")
                    return
                if self.config.max_sim_time_s is not None and latest.t >= self.config.max_sim_time_s:
                    self._end(3 if self.config.exit_on_landed else 0, "simulated time limit reached")
                    return
            self._end(0, "stopped")
        finally:
            stopped.cancel()
            await close_truth()
            await self.server.close()

    def _end(self, code: int, reason: str) -> None:
        self.exit_code, self.reason = code, reason
