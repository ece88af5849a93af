"""A MAVLink router between an autopilot's TCP serial port and UDP clients, as MAVProxy's `--out` is for
ArduPilot's sim_vehicle.py: every frame from the autopilot goes to each UDP destination, every frame a client
sends goes to the autopilot. Frames pass byte for byte (signatures included); they are only cut apart, by
MAVLink's framing, one frame a datagram, whatever the dialect.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import Sequence

log = logging.getLogger(__name__)

MAGIC_V1, MAGIC_V2 = 0xFE, 0xFD
SIGNED = 0x01  # MAVLink 2 incompat flag: a 13-byte signature follows the checksum
SIGNATURE_LEN = 13


def frame_length(buffer: bytes | bytearray, start: int) -> int | None:
    """The length of the frame starting at buffer[start] (a magic byte), or None when its header is not all
    there yet."""
    magic = buffer[start]
    if magic == MAGIC_V1:
        return None if len(buffer) - start < 2 else buffer[start + 1] + 8
    if len(buffer) - start < 3:
        return None
    return buffer[start + 1] + 12 + (SIGNATURE_LEN if buffer[start + 2] & SIGNED else 0)


def split_frames(buffer: bytearray) -> list[bytes]:
    """The whole MAVLink frames at the start of `buffer`, removed from it; bytes before a magic byte (noise)
    are dropped, a partial frame at the end stays for the next read."""
    frames = []
    start = 0
    while start < len(buffer):
        if buffer[start] not in (MAGIC_V1, MAGIC_V2):
            start += 1
            continue
        length = frame_length(buffer, start)
        if length is None or start + length > len(buffer):
            break
        frames.append(bytes(buffer[start : start + length]))
        start += length
    del buffer[:start]
    return frames


class _ClientDatagrams(asyncio.DatagramProtocol):
    def __init__(self, router: MavlinkRouter):
        self.router = router

    def datagram_received(self, data: bytes, addr) -> None:
        self.router.from_client(data)

    def error_received(self, exc: Exception) -> None:  # ICMP port unreachable: no client listens yet
        log.debug("router: %s", exc)


class MavlinkRouter:
    """Routes the autopilot's TCP connection to `destinations` (UDP ports on `host`)."""

    def __init__(self, destinations: Sequence[int], host: str = "127.0.0.1"):
        self.destinations, self.host = tuple(destinations), host
        self.frames_out = self.frames_in = 0
        self._writer: asyncio.StreamWriter | None = None
        self._transport: asyncio.DatagramTransport | None = None
        self._task: asyncio.Task | None = None

    async def start(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        loop = asyncio.get_running_loop()
        self._writer = writer
        self._transport, _ = await loop.create_datagram_endpoint(
            lambda: _ClientDatagrams(self), local_addr=(self.host, 0)
        )
        self._task = asyncio.create_task(self._pump(reader), name="mavlink-router")

    @property
    def closed(self) -> bool:
        """The autopilot's end closed (it exited)."""
        return self._task is not None and self._task.done()

    async def _pump(self, reader: asyncio.StreamReader) -> None:
        buffer = bytearray()
        while True:
            chunk = await reader.read(65536)
            if not chunk:
                return
            buffer.extend(chunk)
            frames = split_frames(buffer)
            if not frames or self._transport is None or self._transport.is_closing():
                continue
            self.frames_out += len(frames)
            for frame in frames:  # a frame a datagram, as MAVLink's UDP clients expect (MAVSDK reads 2 KB)
                for port in self.destinations:
                    self._transport.sendto(frame, (self.host, port))

    def from_client(self, data: bytes) -> None:
        if self._writer is None or self._writer.is_closing():
            return
        self.frames_in += 1
        self._writer.write(data)

    async def close(self) -> None:
        if self._task is not None:
            self._task.cancel()
            with contextlib.suppress(asyncio.CancelledError, ConnectionError):
                await self._task
        if self._transport is not None:
            self._transport.close()
        if self._writer is not None:
            self._writer.close()
            with contextlib.suppress(ConnectionError, OSError):
                await self._writer.wait_closed()
