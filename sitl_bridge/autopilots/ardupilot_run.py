"""ArduCopter SITL for `overfomo sitl` (sitl_bridge.autopilots.run.RealAutopilot): SERIAL0 routed to UDP, the
camera on SERIAL1 with SIM_STATE, and ready once ArduCopter would arm (sitl_bridge.autopilots.ardupilot)."""

from __future__ import annotations

import asyncio
import contextlib
import logging
import time

from mission.errors import UserError
from sitl_bridge.autopilots.ardupilot import POSE_STREAMS, ArduCopterConfig, Readiness, start_arducopter
from sitl_bridge.autopilots.camera import TruePoseCamera
from sitl_bridge.autopilots.process import SitlProcess
from sitl_bridge.autopilots.router import MavlinkRouter
from sitl_bridge.dialect import ardupilotmega, mavlink

log = logging.getLogger(__name__)

CONNECT_TIMEOUT_S = 10.0  # its TCP ports listen once its log says so; a little slack
POSE_SYSID = 251  # the camera's link to ArduCopter: a system of its own, as a MAVLink camera is
REQUEST_EVERY_S = 2.0  # the streams are asked for again until they flow (ArduCopter may still be starting)


async def open_tcp(port: int, process: SitlProcess, timeout_s: float = CONNECT_TIMEOUT_S):
    """A connection to ArduCopter's TCP port, retried while it comes up."""
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            return await asyncio.open_connection("127.0.0.1", port)
        except OSError as exc:
            if not process.running() or time.monotonic() > deadline:
                raise UserError(
                    f"cannot connect to ArduCopter SITL on TCP {port}: {exc.strerror or exc} "
                    f"({process.log_tail()}; log {process.log_path})"
                ) from None
            await asyncio.sleep(0.2)


class PoseLink:
    """The camera's MAVLink link to ArduCopter's SERIAL1: asks for POSE_STREAMS, then hands every message to
    the camera and to `readiness`."""

    def __init__(self, port: int, camera: TruePoseCamera, readiness: Readiness):
        self.port, self.camera, self.readiness = port, camera, readiness
        # ArduPilot's dialect (it holds common's messages too): EKF_STATUS_REPORT is its own
        self.mav = ardupilotmega.MAVLink(None, srcSystem=POSE_SYSID, srcComponent=mavlink.MAV_COMP_ID_CAMERA)
        self.mav.robust_parsing = True
        self.target: int | None = None  # ArduCopter's system id, from its heartbeat
        self.sim_states = 0
        self._writer: asyncio.StreamWriter | None = None
        self._task: asyncio.Task | None = None

    async def start(self, process: SitlProcess) -> None:
        reader, self._writer = await open_tcp(self.port, process)
        self._task = asyncio.create_task(self._pump(reader), name="ardupilot-pose")

    def _request_streams(self) -> None:
        if self._writer is None or self.target is None:
            return
        for message_id, rate_hz in POSE_STREAMS:
            msg = self.mav.command_long_encode(
                self.target,
                mavlink.MAV_COMP_ID_AUTOPILOT1,
                mavlink.MAV_CMD_SET_MESSAGE_INTERVAL,
                0,
                message_id,
                1e6 / rate_hz,
                0,
                0,
                0,
                0,
                0,
            )
            self._writer.write(msg.pack(self.mav))

    async def _pump(self, reader: asyncio.StreamReader) -> None:
        asked_at = -REQUEST_EVERY_S
        while True:
            chunk = await reader.read(65536)
            if not chunk:
                return
            for msg in self.mav.parse_buffer(chunk) or []:
                kind = msg.get_type()
                if kind == "BAD_DATA":
                    continue
                if kind == "HEARTBEAT" and msg.autopilot == mavlink.MAV_AUTOPILOT_ARDUPILOTMEGA:
                    self.target = msg.get_srcSystem()
                elif kind == "SIM_STATE":
                    self.sim_states += 1
                self.readiness.observe(msg)
                self.camera.on_message(msg)
            if (
                self.target is not None
                and not self.sim_states
                and time.monotonic() - asked_at > REQUEST_EVERY_S
            ):
                asked_at = time.monotonic()
                self._request_streams()

    async def close(self) -> None:
        if self._task is not None:
            self._task.cancel()
            with contextlib.suppress(asyncio.CancelledError, ConnectionError):
                await self._task
        if self._writer is not None:
            self._writer.close()
            with contextlib.suppress(ConnectionError, OSError):
                await self._writer.wait_closed()


class ArduCopterSitl:
    source = "ardupilot-sitl"

    def __init__(self, config: ArduCopterConfig):
        self.config = config
        self.home_amsl = config.home[2]

    def start(self, tcp_ports: tuple[int, ...]) -> SitlProcess:
        return start_arducopter(self.config, tcp_ports=tcp_ports)

    async def connect(self, camera: TruePoseCamera, process: SitlProcess):
        ports = self.config.ports
        router = MavlinkRouter((ports.api_remote, ports.gcs_remote))
        readiness = Readiness()
        pose = PoseLink(ports.serial1, camera, readiness)

        async def close() -> None:
            await pose.close()
            await router.close()

        try:
            reader_writer = await open_tcp(ports.serial0, process)  # the connection it waits for
            await router.start(*reader_writer)
            await pose.start(process)
            await self._until_ready(readiness, process)
        except BaseException:
            await close()
            raise
        return close

    async def _until_ready(self, readiness: Readiness, process: SitlProcess) -> None:
        deadline = time.monotonic() + self.config.ready_timeout_s
        while not readiness.ready:
            if not process.running():
                raise UserError(
                    f"ArduCopter SITL exited at start (exit {process.stop()}): {process.log_tail()} "
                    f"(log {process.log_path})"
                )
            if time.monotonic() > deadline:
                raise UserError(
                    f"ArduCopter SITL was not ready to arm within {self.config.ready_timeout_s:.0f} s "
                    f"(no {readiness.missing()} yet; log {process.log_path})"
                )
            await asyncio.sleep(0.2)

    def ready_line(self, camera_url: str) -> str:
        ports = self.config.ports
        return (
            f"sitl ready: mavlink -> udpout://127.0.0.1:{ports.api_remote}, "
            f"udpout://127.0.0.1:{ports.gcs_remote}, camera on {camera_url} (ArduCopter SITL, instance "
            f"{self.config.instance}, speedup {self.config.speedup:g}; log "
            f"{self.config.workdir / 'arducopter.log'}); fly with --connect udpin://0.0.0.0:{ports.api_remote}"
        )
