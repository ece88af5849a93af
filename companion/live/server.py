"""The live view's web server: aiohttp in the caller's event loop, serving the page (companion/live/static/),
the updates of a LiveFeed as server-sent events (/updates), each frame's image (/frame/SEQ: its small copy
from PageImages where there is one, else the log's file) and the model's class map over it (/overlay/SEQ:
made by the flight's log writer while a page is open, else from the log's two files here). With a token, every request must present it
(`?token=`, `Authorization: Bearer`, or the cookie the page gets with it). A page that stops reading holds
only its own handler, blocked on its own socket.
"""

from __future__ import annotations

import asyncio
import collections
import contextlib
import hmac
import ipaddress
import json
import logging
import mimetypes
import os
from dataclasses import dataclass
from pathlib import Path

from aiohttp import web

from companion.live.feed import LiveFeed, json_default, sse_message
from companion.live.images import overlay_image
from companion.log.flight_log import read_class_map, read_frame_image
from mission.errors import UserError

log = logging.getLogger(__name__)

DEFAULT_LISTEN = "127.0.0.1:8080"
STATIC_DIR = Path(__file__).with_name("static")
HEARTBEAT_S = 10.0  # an SSE comment this often: a closed page is noticed, proxies keep the stream open
SHUTDOWN_S = 1.0  # how long stopping waits for pages that do not read
TOKEN_COOKIE = "overfomo_live_token"
PAGE_IMAGES_KEPT = 256  # the newest frames' small images held for the pages (about 10 kB each at VGA)


# --- configuration ---------------------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class LiveViewConfig:
    host: str = "127.0.0.1"
    port: int = 8080
    token: str | None = None  # None: no token asked for

    @property
    def url(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"http://{host}:{self.port}/"


def parse_listen(text: str, *, token: str | None = None) -> LiveViewConfig:
    """HOST:PORT (an IP address or `localhost`; [::1]:PORT for IPv6) -> LiveViewConfig; UserError if bad."""
    host, sep, port_text = str(text).rpartition(":")
    host = host[1:-1] if host.startswith("[") and host.endswith("]") else host
    if not sep or not host or not port_text.isdigit() or not 0 < int(port_text) < 65536:
        raise UserError(f"bad listen address {text!r}: expected HOST:PORT, e.g. {DEFAULT_LISTEN}")
    if host != "localhost":
        try:
            ipaddress.ip_address(host)
        except ValueError:
            raise UserError(
                f"bad listen address {text!r}: {host!r} is not an IP address "
                f"(e.g. 127.0.0.1, 0.0.0.0 for every interface)"
            ) from None
    if token is not None and not token.strip():
        raise UserError("the live view's token is empty")
    return LiveViewConfig(host=host, port=int(port_text), token=token)


# --- the pages' small images ----------------------------------------------------------------------------------


class PageImages:
    """The newest frames' images as the page shows them (small JPEGs, see companion.live.view), by seq, at
    most `kept`: older ones are served from the log's files. Event loop only."""

    def __init__(self, kept: int = PAGE_IMAGES_KEPT):
        self.kept = kept
        self._images: collections.OrderedDict[int, bytes] = collections.OrderedDict()

    def add(self, seq: int, data: bytes) -> None:
        self._images[seq] = data
        while len(self._images) > self.kept:
            self._images.popitem(last=False)

    def get(self, seq: int) -> bytes | None:
        return self._images.get(seq)


# --- the server ------------------------------------------------------------------------------------------------


class LiveViewServer:
    """The page and its updates, served by aiohttp in the running event loop."""

    def __init__(self, feed: LiveFeed, config: LiveViewConfig):
        self.feed, self.config = feed, config
        self._runner: web.AppRunner | None = None
        self._closing = False
        self._handlers: set[asyncio.Task] = set()
        self.page_images = PageImages()
        self.page_overlays = PageImages()
        # Open update streams. Also read from the flight log's thread (an int: a stale value costs one
        # frame's small image, made or not made, at most).
        self.pages_open = 0

    @property
    def url(self) -> str:
        return self.config.url

    def application(self) -> web.Application:
        app = web.Application(middlewares=[self._check_token])
        app.router.add_get("/", self._index)
        app.router.add_get("/static/{name:.+}", self._static)
        app.router.add_get("/updates", self._updates)
        app.router.add_get("/state", self._state)
        app.router.add_get("/frame/{seq:[0-9]+}", self._frame_image)
        app.router.add_get("/overlay/{seq:[0-9]+}", self._overlay_image)
        return app

    async def start(self) -> None:
        """Bind and serve; UserError where the address cannot be listened on (in use, not this host's)."""
        self._runner = web.AppRunner(
            self.application(), access_log=None, handle_signals=False, shutdown_timeout=SHUTDOWN_S
        )
        await self._runner.setup()
        site = web.TCPSite(self._runner, self.config.host, self.config.port)
        try:
            await site.start()
        except OSError as exc:
            await self._runner.cleanup()
            self._runner = None
            reason = (
                os.strerror(exc.errno) if exc.errno else str(exc)
            )  # asyncio's message repeats the address
            raise UserError(
                f"the live view cannot listen on {self.config.host}:{self.config.port}: {reason.lower()}"
            ) from None
        log.info("live view on %s", self.url)

    async def stop(self) -> None:
        if self._runner is None:
            return
        self._closing = True
        self.feed.wake_all()  # the pages' handlers see `_closing` and end their streams
        for task in list(self._handlers):
            task.cancel()
        await self._runner.cleanup()
        self._runner = None

    # -- middleware: the token

    @web.middleware
    async def _check_token(self, request: web.Request, handler):
        token = self.config.token
        if token is None:
            return await handler(request)
        given = request.query.get("token")
        bearer = request.headers.get("Authorization", "")
        candidates = [
            given,
            bearer.removeprefix("Bearer ").strip() if bearer.startswith("Bearer ") else None,
            request.cookies.get(TOKEN_COOKIE),
        ]
        if not any(c is not None and hmac.compare_digest(c.encode(), token.encode()) for c in candidates):
            return web.Response(status=401, text="this live view needs its token: open it as /?token=TOKEN\n")
        response = await handler(request)
        if given is not None and isinstance(response, web.Response | web.FileResponse):
            response.set_cookie(TOKEN_COOKIE, token, httponly=True, samesite="Strict")
        return response

    # -- handlers

    async def _index(self, request: web.Request) -> web.StreamResponse:
        return self._static_file("index.html")

    async def _static(self, request: web.Request) -> web.StreamResponse:
        return self._static_file(request.match_info["name"])

    def _static_file(self, name: str) -> web.StreamResponse:
        root = STATIC_DIR.resolve()
        path = (root / name).resolve()
        if not path.is_relative_to(root) or not path.is_file():
            raise web.HTTPNotFound(text="no such file\n")
        return web.FileResponse(path, headers={"Cache-Control": "no-cache"})

    async def _state(self, request: web.Request) -> web.Response:
        return web.Response(
            body=json.dumps(self.feed.snapshot(), default=json_default).encode(),
            content_type="application/json",
        )

    async def _frame_image(self, request: web.Request) -> web.Response:
        seq = int(request.match_info["seq"])
        small = self.page_images.get(seq)
        if small is not None:
            return web.Response(
                body=small, content_type="image/jpeg", headers={"Cache-Control": "max-age=3600"}
            )
        # One read in a worker thread, not a FileResponse (stat, open, sendfile, close: three thread hops
        # and a writer per image): a page fetches every frame's image, the flight's loop serves it.
        path = self.feed.image_file(seq)
        try:
            body = await asyncio.get_running_loop().run_in_executor(None, path.read_bytes) if path else None
        except OSError:
            body = None
        if body is None:
            raise web.HTTPNotFound(text="no image for this frame\n")
        return web.Response(
            body=body,
            content_type=mimetypes.guess_type(path.name)[0] or "application/octet-stream",
            headers={"Cache-Control": "max-age=3600"},
        )

    async def _overlay_image(self, request: web.Request) -> web.Response:
        seq = int(request.match_info["seq"])
        body = self.page_overlays.get(seq)
        if body is None:
            image_file, classes_file = self.feed.image_file(seq), self.feed.image_file(seq, "classes")
            if image_file is None or classes_file is None:
                raise web.HTTPNotFound(text="no class map for this frame\n")
            body = await asyncio.get_running_loop().run_in_executor(
                None, _overlay_from_files, image_file, classes_file
            )
            if body is None:
                raise web.HTTPNotFound(text="the frame's image or class map cannot be read\n")
        return web.Response(body=body, content_type="image/jpeg", headers={"Cache-Control": "max-age=3600"})

    async def _updates(self, request: web.Request) -> web.StreamResponse:
        """Server-sent events: the whole state first, then each update as it comes."""
        response = web.StreamResponse(
            headers={
                "Content-Type": "text/event-stream",
                "Cache-Control": "no-cache",
                "X-Accel-Buffering": "no",
            }
        )
        await response.prepare(request)
        task = asyncio.current_task()
        if task is not None:
            self._handlers.add(task)
        page = self.feed.connect()
        self.pages_open += 1
        try:
            await response.write(b"retry: 1000\n\n" + sse_message("snapshot", self.feed.snapshot()))
            while not self._closing:
                with contextlib.suppress(TimeoutError):
                    await asyncio.wait_for(page.wake.wait(), HEARTBEAT_S)
                page.wake.clear()
                if page.behind:  # it lost updates: the whole state instead
                    page.behind = False
                    page.updates.clear()
                    await response.write(sse_message("snapshot", self.feed.snapshot()))
                if not page.updates:
                    await response.write(b": heartbeat\n\n")
                while page.updates and not page.behind:
                    await response.write(page.updates.popleft())
        except ConnectionError:  # the page went away
            pass
        finally:
            self.pages_open -= 1
            self.feed.disconnect(page)
            if task is not None:
                self._handlers.discard(task)
        return response


def _overlay_from_files(image_file: Path, classes_file: Path) -> bytes | None:
    """The overlay JPEG of a logged frame, from its image and its class map."""
    image, classes = read_frame_image(image_file), read_class_map(classes_file)
    return None if image is None or classes is None else overlay_image(image, classes)
