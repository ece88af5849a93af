"""The live view: a web page that shows a flight while it flies, and a finished flight as a replay.

    LiveFeed        companion.live.feed: what the page shows (the flight's metadata, every frame's record,
                    the events) and the fan-out of each update to the connected pages; event loop only
    LiveViewServer  companion.live.server: aiohttp in the caller's event loop: the page
                    (companion/live/static/), the updates as server-sent events (/updates), each frame's
                    image (/frame/SEQ) and the model's class map over it (/overlay/SEQ)
    LiveLogWriter   `overfomo fly --live-view`: wraps the flight log's writer and feeds each record as it is
                    written, from the log's own thread, so the frame path never waits for a page; while a
                    page is open it also makes the frame's small JPEG and its overlay there, once for
                    every page
    LogFollower     `overfomo watch`: feeds a flight log folder's records as its files grow

The flight loop never waits for a browser: publishing an update appends it to one small bounded queue per
page. A page that reads too slowly loses its oldest updates and gets the whole state once it reads again;
a page that stops reading holds only its own handler, blocked on its own socket. With a token, every
request must present it (`?token=`, `Authorization: Bearer`, or the cookie the page gets with it).
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import time
from pathlib import Path

from companion.live.feed import LiveFeed
from companion.live.images import page_pictures
from companion.live.server import LiveViewConfig, LiveViewServer, parse_listen
from companion.log.flight_log import EVENTS_FILE, FRAMES_FILE, METADATA_FILE
from mission.errors import UserError

# What `fly --live-view` and `overfomo watch` use: this module is the live view's face. Its parts are
# companion.live.feed (what the page shows, the fan-out) and companion.live.server (aiohttp, the address).
__all__ = [
    "LiveLogWriter",
    "LiveView",
    "LiveViewConfig",
    "LogFollower",
    "check_flight_log_folder",
    "parse_listen",
    "serve_flight_log",
]

FOLLOW_POLL_S = 0.2  # how often `watch` looks for new lines in a log that grows


def check_flight_log_folder(folder: str | Path) -> Path:
    """The folder, if it holds a flight log (or the start of one); else UserError."""
    folder = Path(folder)
    if not folder.is_dir():
        raise UserError(f"{folder} is not a folder")
    if not ((folder / METADATA_FILE).is_file() or (folder / FRAMES_FILE).is_file()):
        raise UserError(f"{folder} is not a flight log: it has neither {METADATA_FILE} nor {FRAMES_FILE}")
    return folder


# --- `fly --live-view`: fed by the flight log's writer ---------------------------------------------------------


class LiveLogWriter:
    """Wraps a companion.log.flight_log.FlightLogWriter: writes as it does, then hands the record to the feed
    on the event loop (write_frame runs in the log's thread; the loop gets the record when it is free).
    With a server, while a page is open, it also makes the frame's small image and its class map's overlay
    for the pages there, once for all of them."""

    def __init__(
        self, writer, feed: LiveFeed, loop: asyncio.AbstractEventLoop, server: LiveViewServer | None = None
    ):
        self.writer, self.feed, self.loop, self.server = writer, feed, loop, server
        feed.folder = Path(writer.folder)
        with contextlib.suppress(OSError, json.JSONDecodeError):
            feed.set_metadata(json.loads((feed.folder / METADATA_FILE).read_text(encoding="utf-8")))

    @property
    def folder(self) -> Path:
        return self.writer.folder

    def write_frame(self, record: dict, image, classes=None) -> dict:
        written = self.writer.write_frame(record, image, classes)
        watched = self.server is not None and self.server.pages_open > 0 and image is not None
        small, overlaid = page_pictures(image, classes) if watched else (None, None)
        with contextlib.suppress(RuntimeError):  # the loop is closing: no page is left to show it
            self.loop.call_soon_threadsafe(self._publish, written, small, overlaid)
        return written

    def _publish(self, record: dict, small: bytes | None, overlaid: bytes | None) -> None:
        seq = record.get("seq")
        if isinstance(seq, int):
            if small is not None:
                self.server.page_images.add(seq, small)
            if overlaid is not None:
                self.server.page_overlays.add(seq, overlaid)
        self.feed.frame(record)

    def event(self, kind: str, message: str, *, t: float | None = None, **extra) -> None:
        self.writer.event(kind, message, t=t, **extra)
        record = {"t_wall": time.time(), "t": t, "kind": kind, "message": message}
        try:
            on_loop = asyncio.get_running_loop() is self.loop
        except RuntimeError:
            on_loop = False
        if on_loop:
            self.feed.event(record)
        else:
            with contextlib.suppress(RuntimeError):
                self.loop.call_soon_threadsafe(self.feed.event, record)

    def close(self) -> None:
        self.writer.close()


class LiveView:
    """`overfomo fly --live-view`: the server and its feed for one flight."""

    def __init__(self, config: LiveViewConfig):
        self.feed = LiveFeed()
        self.server = LiveViewServer(self.feed, config)

    @property
    def url(self) -> str:
        return self.server.url

    async def start(self) -> None:
        await self.server.start()

    def wrap(self, writer) -> LiveLogWriter:
        return LiveLogWriter(writer, self.feed, asyncio.get_running_loop(), self.server)

    async def stop(self) -> None:
        await self.server.stop()


# --- `overfomo watch`: fed by a log folder that grows ----------------------------------------------------------


class _GrowingLines:
    """The complete lines appended to a file since the last call (a half-written last line waits)."""

    def __init__(self, path: Path):
        self.path, self.offset, self.partial = path, 0, b""

    def new_records(self) -> list[dict]:
        try:
            with open(self.path, "rb") as fh:
                fh.seek(self.offset)
                data = fh.read()
        except FileNotFoundError:
            return []
        self.offset += len(data)
        lines = (self.partial + data).split(b"\n")
        self.partial = lines.pop()
        records = []
        for line in lines:
            with contextlib.suppress(ValueError):
                record = json.loads(line)
                if isinstance(record, dict):
                    records.append(record)
        return records


class LogFollower:
    """Feeds a flight log folder to a LiveFeed: what is there, then what is appended, every FOLLOW_POLL_S."""

    def __init__(self, folder: Path, feed: LiveFeed):
        self.folder, self.feed = Path(folder), feed
        feed.folder = self.folder
        self._frames = _GrowingLines(self.folder / FRAMES_FILE)
        self._events = _GrowingLines(self.folder / EVENTS_FILE)
        self._have_metadata = False

    def poll(self) -> int:
        """Feed what is new; returns how many records that was."""
        if not self._have_metadata:
            with contextlib.suppress(FileNotFoundError, json.JSONDecodeError):
                metadata = json.loads((self.folder / METADATA_FILE).read_text(encoding="utf-8"))
                self.feed.set_metadata(metadata if isinstance(metadata, dict) else {})
                self._have_metadata = True
        frames, events = self._frames.new_records(), self._events.new_records()
        for record in frames:
            self.feed.frame(record)
        for record in events:
            self.feed.event(record)
        return len(frames) + len(events)

    async def run(self) -> None:
        while True:
            self.poll()
            await asyncio.sleep(FOLLOW_POLL_S)


async def serve_flight_log(folder: Path, config: LiveViewConfig, *, started=None) -> None:
    """`overfomo watch`: serve the page following `folder` until cancelled. `started(url)` once listening."""
    feed = LiveFeed()
    follower = LogFollower(check_flight_log_folder(folder), feed)
    follower.poll()
    server = LiveViewServer(feed, config)
    await server.start()
    try:
        if started is not None:
            started(server.url)
        await follower.run()
    finally:
        await server.stop()
