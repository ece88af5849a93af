"""The camera stream server: frames out to every connected client (mission/frame_stream.py's format),
acks in. In lockstep the simulation waits, through `wait_for_acks`, until every client connected when a
frame went out has acknowledged it (or left). A client too slow to drain its socket skips frames rather
than making the bridge buffer without bound.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging

from mission.frame_stream import StreamFormatError, parse_tcp_url, read_ack

log = logging.getLogger(__name__)

MAX_BUFFERED_BYTES = 8 * 1024 * 1024  # about 9 rgb8 frames queued for one client: beyond, skip frames


class _Client:
    def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter):
        self.reader, self.writer = reader, writer
        self.last_ack = -1
        self.closed = False
        self.changed = asyncio.Event()
        peer = writer.get_extra_info("peername")
        self.name = f"{peer[0]}:{peer[1]}" if peer else "client"


class CameraStreamServer:
    def __init__(self, url: str):
        self.host, self.port = parse_tcp_url(url)
        self._server: asyncio.base_events.Server | None = None
        self._clients: list[_Client] = []
        self._tasks: set[asyncio.Task] = set()
        self.frames_sent = 0
        self.frames_skipped = 0

    @property
    def url(self) -> str:
        return f"tcp://{self.host}:{self.port}"

    async def start(self) -> None:
        self._server = await asyncio.start_server(self._on_client, self.host, self.port)
        self.port = self._server.sockets[0].getsockname()[1]

    async def _on_client(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        client = _Client(reader, writer)
        self._clients.append(client)
        log.info("camera client %s connected", client.name)
        try:
            while True:
                seq = await read_ack(reader)
                client.last_ack = max(client.last_ack, seq)
                client.changed.set()
        except (asyncio.IncompleteReadError, ConnectionError):
            pass
        except StreamFormatError as exc:
            log.warning(
                "camera client %s sent something that is not an ack (%s); disconnecting it", client.name, exc
            )
        finally:
            client.closed = True
            client.changed.set()
            self._clients.remove(client)
            writer.close()
            with contextlib.suppress(Exception):
                await writer.wait_closed()
            log.info("camera client %s disconnected", client.name)

    def broadcast(self, message: bytes) -> list[_Client]:
        """Send one encoded frame to every client; returns the clients that got it."""
        receivers = []
        for client in list(self._clients):
            if client.closed:
                continue
            transport = client.writer.transport
            if transport.is_closing():
                continue
            if transport.get_write_buffer_size() > MAX_BUFFERED_BYTES:
                self.frames_skipped += 1
                continue
            client.writer.write(message)
            receivers.append(client)
        if receivers:
            self.frames_sent += 1
        return receivers

    async def wait_for_acks(self, clients: list[_Client], seq: int, timeout_s: float) -> bool:
        """Wait until each of `clients` acked `seq` or disconnected; False on timeout."""

        async def one(client: _Client) -> None:
            while not client.closed and client.last_ack < seq:
                client.changed.clear()
                await client.changed.wait()

        tasks = [asyncio.ensure_future(one(c)) for c in clients]
        try:
            _, pending = await asyncio.wait(tasks, timeout=timeout_s)
            return not pending
        finally:
            for task in tasks:
                task.cancel()

    async def close(self) -> None:
        if self._server is not None:
            self._server.close()
            for client in list(self._clients):
                client.writer.close()
            with contextlib.suppress(Exception):
                await asyncio.wait_for(self._server.wait_closed(), 2.0)
            self._server = None
