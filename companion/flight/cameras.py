"""Cameras behind one small interface: open, read the next frame, acknowledge it, close.

- `StreamCamera`: the frame stream of mission/frame_stream.py (`tcp://HOST:PORT`; the SITL bridge's camera,
  or any program that speaks it). Frames carry their capture time in vehicle time and, from a simulator,
  the true pose. A lockstep camera waits for each frame's ack before it lets time go on.
- `OpenCvCamera`: what a real board has: a V4L2 device (`/dev/video0`, `v4l2:///dev/video0`, `0`), an
  RTSP or HTTP URL, or a video file. Frames are stamped with the companion's monotonic clock; the app maps
  that to vehicle time. Acks are no-ops.

`open_camera(url)` picks the kind from the URL. `LatestFrame` runs a camera in a background task and hands
out only the newest frame (a slow loop never works through a queue of stale ones), reconnecting a stream
that drops or goes silent, with a bounded back-off: a camera that stays away ends it.

A camera that cannot be reached is an `UnreachableError` (mission.errors); a camera URL or file that cannot
be one is a `CameraError`.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

import numpy as np

from mission.errors import UnreachableError, UserError
from mission.frame_stream import (
    DEFAULT_CAMERA_URL,
    StreamFormatError,
    encode_ack,
    parse_tcp_url,
    read_frame,
)

log = logging.getLogger(__name__)

__all__ = [
    "DEFAULT_CAMERA_URL",
    "Camera",
    "CameraClosed",
    "CameraError",
    "Frame",
    "LatestFrame",
    "OpenCvCamera",
    "StreamCamera",
    "open_camera",
]


class CameraError(UserError):
    """A camera that cannot be opened: the message says which and why."""


class CameraClosed(Exception):
    """The camera stopped delivering frames (stream closed, end of file, device gone)."""


@dataclass(kw_only=True)
class Frame:
    seq: int
    image: np.ndarray = field(repr=False)  # H x W x 3 uint8 RGB
    t: float  # capture time, seconds on `clock`
    clock: str  # "vehicle": seconds since the autopilot booted; "local": time.monotonic() of this process
    received: float  # time.monotonic() when the companion got it
    header: dict = field(default_factory=dict)  # everything the source said about the frame (true pose ...)


class Camera(Protocol):
    description: str

    async def open(self, timeout_s: float) -> None: ...

    async def read(self) -> Frame: ...

    async def ack(self, seq: int) -> None: ...

    async def close(self) -> None: ...


class StreamCamera:
    """A client of the frame stream (mission/frame_stream.py). A stream that sends no frame for
    `read_timeout_s` (a half-open TCP connection, a hung camera) counts as closed."""

    def __init__(self, url: str = DEFAULT_CAMERA_URL, *, read_timeout_s: float = 10.0):
        try:
            self.host, self.port = parse_tcp_url(url)
        except ValueError as exc:
            raise CameraError(str(exc)) from None
        if not read_timeout_s > 0:
            raise ValueError(f"read_timeout_s must be positive, got {read_timeout_s}")
        self.description = url
        self.read_timeout_s = read_timeout_s
        self._reader: asyncio.StreamReader | None = None
        self._writer: asyncio.StreamWriter | None = None

    async def open(self, timeout_s: float = 5.0) -> None:
        await self.close()
        try:
            self._reader, self._writer = await asyncio.wait_for(
                asyncio.open_connection(self.host, self.port), timeout_s
            )
        except (TimeoutError, OSError) as exc:
            reason = "timed out" if isinstance(exc, TimeoutError) else (exc.strerror or str(exc))
            raise UnreachableError(
                f"camera stream {self.description} does not open ({reason}); is the camera "
                f"(or `overfomo sitl`) running?"
            ) from None

    async def read(self) -> Frame:
        if self._reader is None:
            raise CameraClosed(f"{self.description} is not open")
        try:
            message = await asyncio.wait_for(read_frame(self._reader), self.read_timeout_s)
        except TimeoutError:
            # Half a message may have been read: the stream is out of step and must be reopened.
            raise CameraClosed(f"{self.description} sent no frame for {self.read_timeout_s:g} s") from None
        except (asyncio.IncompleteReadError, ConnectionError, OSError) as exc:
            raise CameraClosed(f"{self.description} closed: {type(exc).__name__}") from None
        except StreamFormatError as exc:
            raise CameraClosed(f"{self.description} sent a bad message: {exc}") from None
        header = message.header
        return Frame(
            seq=message.seq,
            image=message.image,
            t=float(header.get("t", 0.0)),
            clock="vehicle",
            received=time.monotonic(),
            header=header,
        )

    async def ack(self, seq: int) -> None:
        if self._writer is None or self._writer.is_closing():
            return
        try:
            self._writer.write(encode_ack(seq))
            await asyncio.wait_for(self._writer.drain(), 2.0)
        except (TimeoutError, ConnectionError, OSError) as exc:
            log.debug("ack %d not sent: %s", seq, exc)

    async def close(self) -> None:
        writer, self._writer, self._reader = self._writer, None, None
        if writer is not None:
            writer.close()
            with contextlib.suppress(Exception):
                await asyncio.wait_for(writer.wait_closed(), 1.0)


def _opencv_source(url: str) -> tuple[str | int, str]:
    """(what cv2.VideoCapture takes, kind) for a camera URL; raises CameraError for what it cannot be."""
    if url.startswith("v4l2://"):
        url = url[len("v4l2://") :]
    if url.isdigit():
        return int(url), "device"
    if url.startswith("/dev/"):
        return url, "device"
    if url.split("://", 1)[0] in ("rtsp", "rtsps", "http", "https"):
        return url, "url"
    if "://" in url:
        raise CameraError(
            f"camera {url!r}: unknown scheme; use tcp://HOST:PORT (frame stream), /dev/videoN, "
            f"rtsp://..., http(s)://... or a video file"
        )
    if not Path(url).is_file():
        raise CameraError(f"camera {url!r} is neither a device, a URL nor an existing video file")
    return url, "file"


class OpenCvCamera:
    """A V4L2 device, RTSP/HTTP URL or video file through OpenCV, delivered at `frame_rate_hz`.

    A thread keeps reading so that a live camera's buffer never goes stale; `read()` returns the newest
    frame once a frame interval has passed. A video file plays at its own frame rate, like a live camera.
    """

    def __init__(self, url: str, *, frame_rate_hz: float = 1.0):
        self.source, self.kind = _opencv_source(url)
        self.description = url
        self.interval_s = 1.0 / frame_rate_hz
        self._capture = None
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._cond = threading.Condition()
        self._latest: tuple[np.ndarray, float] | None = None
        self._ended = False
        self._seq = 0
        self._last_delivered = -float("inf")

    async def open(self, timeout_s: float = 10.0) -> None:
        import cv2

        def _open():
            api = cv2.CAP_V4L2 if self.kind == "device" else cv2.CAP_ANY
            capture = cv2.VideoCapture(self.source, api)
            if not capture.isOpened():
                capture.release()
                return None
            ok, image = capture.read()
            if not ok or image is None:
                capture.release()
                return None
            return capture, image

        loop = asyncio.get_running_loop()
        try:
            opened = await asyncio.wait_for(loop.run_in_executor(None, _open), timeout_s)
        except TimeoutError:
            opened = None
        if opened is None:
            if self.kind == "file":
                raise CameraError(f"camera {self.description} does not open or gives no image")
            raise UnreachableError(
                f"camera {self.description} does not open or gives no image; is it "
                f"connected (and not in use by another program)?"
            )
        self._capture, first = opened
        self._latest = (first[:, :, ::-1].copy(), time.monotonic())
        fps = self._capture.get(cv2.CAP_PROP_FPS) if self.kind == "file" else 0.0
        self._stop.clear()
        self._thread = threading.Thread(
            target=self._grab, args=(fps if fps and fps > 0 else 0.0,), name="opencv-camera", daemon=True
        )
        self._thread.start()

    def _grab(self, file_fps: float) -> None:
        period = 1.0 / file_fps if file_fps else 0.0
        next_at = time.monotonic() + period
        while not self._stop.is_set():
            ok, image = self._capture.read()
            now = time.monotonic()
            with self._cond:
                if not ok or image is None:
                    self._ended = True
                    self._cond.notify_all()
                    return
                self._latest = (image[:, :, ::-1].copy(), now)
                self._cond.notify_all()
            if period:
                # Play a file at its own pace, like a live camera would deliver it.
                delay = next_at - time.monotonic()
                next_at += period
                if delay > 0:
                    self._stop.wait(delay)

    def _next_blocking(self, not_before: float) -> tuple[np.ndarray, float] | None:
        with self._cond:
            while True:
                latest = self._latest
                if latest is not None and latest[1] >= not_before:
                    self._latest = None
                    return latest
                if self._ended or self._stop.is_set():
                    return None
                self._cond.wait(0.2)

    async def read(self) -> Frame:
        if self._thread is None:
            raise CameraClosed(f"{self.description} is not open")
        wait = self._last_delivered + self.interval_s - time.monotonic()
        if wait > 0:
            await asyncio.sleep(wait)
        loop = asyncio.get_running_loop()
        got = await loop.run_in_executor(
            None, self._next_blocking, self._last_delivered + self.interval_s * 0.5
        )
        if got is None:
            raise CameraClosed(f"{self.description} ended")
        image, t = got
        self._last_delivered = t
        self._seq += 1
        return Frame(
            seq=self._seq,
            image=image,
            t=t,
            clock="local",
            received=time.monotonic(),
            header={"source": self.kind},
        )

    async def ack(self, seq: int) -> None:
        return None

    async def close(self) -> None:
        self._stop.set()
        thread, self._thread = self._thread, None
        if thread is not None:
            await asyncio.get_running_loop().run_in_executor(None, thread.join, 2.0)
        if self._capture is not None:
            self._capture.release()
            self._capture = None


def open_camera(url: str, *, frame_rate_hz: float = 1.0) -> Camera:
    """The camera for a URL (not yet opened). A frame stream silent for ten frame intervals (at least 10 s)
    counts as closed."""
    if url.startswith("tcp://"):
        return StreamCamera(url, read_timeout_s=max(10.0, 10.0 / frame_rate_hz))
    return OpenCvCamera(url, frame_rate_hz=frame_rate_hz)


@dataclass(frozen=True)
class Backoff:
    """Waits between reconnection attempts: `first_s`, doubling up to `max_s`; after `attempts` the
    camera is given up on."""

    first_s: float = 0.5
    max_s: float = 5.0
    attempts: int = 12  # with the defaults about 45 s of trying

    def delays(self):
        delay = self.first_s
        for _ in range(self.attempts):
            yield delay
            delay = min(self.max_s, delay * 2.0)


class LatestFrame:
    """Runs a camera in a task and keeps only the newest unread frame. Frames replaced before anyone read
    them are acknowledged at once (a lockstep camera never waits on a frame nobody will process) and
    counted in `dropped`. A closed stream is reopened with the `backoff` until `stop()`; one that does not
    come back ends the task (`ended`), with a `camera_gone` event."""

    def __init__(
        self, camera: Camera, *, backoff: Backoff | None = None, open_timeout_s: float = 2.0, on_event=None
    ):
        self.camera = camera
        self.backoff = backoff or Backoff()
        self.open_timeout_s = open_timeout_s
        self.dropped = 0
        self.reconnects = 0
        self.connected = True
        self._on_event = on_event or (lambda kind, message: None)
        self._latest: Frame | None = None
        self._new = asyncio.Event()
        self._task: asyncio.Task | None = None

    def start(self) -> None:
        self._task = asyncio.create_task(self._run(), name="camera-reader")

    async def _run(self) -> None:
        while True:
            try:
                frame = await self.camera.read()
            except CameraClosed as exc:
                if isinstance(self.camera, OpenCvCamera):
                    self.connected = False
                    self._on_event("camera_lost", str(exc))
                    return  # a file ended or a device vanished: nothing to reconnect to
                if not await self._reconnect(str(exc)):
                    return
                continue
            previous, self._latest = self._latest, frame
            if previous is not None:
                self.dropped += 1
                await self.camera.ack(previous.seq)
            self._new.set()

    async def _reconnect(self, reason: str) -> bool:
        """Reopen the camera, waiting longer after each failure; False when it stays away."""
        self.connected = False
        self._on_event("camera_lost", f"{reason}; reconnecting")
        await self.camera.close()
        started = time.monotonic()
        for delay in self.backoff.delays():
            await asyncio.sleep(delay)
            try:
                await self.camera.open(timeout_s=self.open_timeout_s)
            except (CameraError, UnreachableError):
                continue
            self.connected = True
            self.reconnects += 1
            self._on_event("camera_back", f"camera {self.camera.description} reconnected")
            return True
        self._on_event(
            "camera_gone",
            f"camera {self.camera.description} unreachable for {time.monotonic() - started:.0f} s "
            f"({self.backoff.attempts} attempts): giving up on it",
        )
        return False

    async def next(self, timeout_s: float) -> Frame | None:
        """The newest frame not handed out yet, waiting up to timeout_s; None if none came."""
        if self._latest is None:
            self._new.clear()
            waiter = asyncio.ensure_future(self._new.wait())
            try:
                await asyncio.wait({waiter}, timeout=timeout_s)  # not wait_for: see VehicleState.next_change
            finally:
                waiter.cancel()
            if self._latest is None:
                return None
        frame, self._latest = self._latest, None
        return frame

    @property
    def waiting(self) -> bool:
        """A frame has come that nobody has taken yet."""
        return self._latest is not None

    @property
    def ended(self) -> bool:
        return self._task is not None and self._task.done()

    async def stop(self) -> None:
        if self._task is not None:
            self._task.cancel()
            await asyncio.wait({self._task}, timeout=2.0)
        await self.camera.close()
