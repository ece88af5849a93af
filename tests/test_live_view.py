"""The live view (companion.live.view, `overfomo watch`, `overfomo fly --live-view`):

- following a flight log folder as it grows, and replaying it; each frame's image and the model's class map
  over it served;
- the token, and static paths that cannot leave the package's folder;
- a page that connects and never reads does not delay publishing;
- bad input: a bad listen address, a port in use, a folder that is not a flight log (exit 2, one line);
- in headless Chromium, during a real lockstep flight with --live-view: the frame counter and the track grow,
  the newest frame's cr on the page is the log's, the model's class map is drawn over a frame; a screenshot.

Chromium is Debian's `chromium` package; where it is missing the browser test skips, except in CI (CI=true),
where it fails.
"""

from __future__ import annotations

import asyncio
import base64
import contextlib
import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import aiohttp
import numpy as np
import pytest
from ci_mode import missing
from sitl_fixtures import free_port

from companion.live.feed import CLIENT_QUEUE_LENGTH, LiveFeed
from companion.live.images import BACKGROUND_DIM, PAGE_IMAGE_WIDTH_PX, overlay
from companion.live.server import TOKEN_COOKIE, LiveViewConfig, LiveViewServer, parse_listen
from companion.live.view import serve_flight_log
from companion.log.flight_log import FlightLogWriter, read_flight_log
from mission.errors import UserError

REPO = Path(__file__).resolve().parents[1]


def metadata(field: Path | None = None) -> dict:
    items = [
        {"seq": i, "command": 16, "x": 50.6146 + 1e-5 * i, "y": 9.0 + 1e-5 * (i % 2), "z": 10.0}
        for i in range(4)
    ]
    mission = {"items": items, **({"field": str(field)} if field else {})}
    return {
        "kind": "overfomo-flight",
        "mission": mission,
        "law": {"kind": "overfomo", "nominal_mps": 3.0, "q_mps": 1.0},
        "camera": {"altitude_m": 10.0, "hfov_deg": 60.0, "width_px": 64, "height_px": 48},
    }


def frame_record(seq: int) -> dict:
    return {
        "seq": seq,
        "t": 10.0 + seq,
        "lat": 50.6146 + 1e-5 * seq,
        "lon": 9.0,
        "alt": 10.0,
        "yaw": 0.0,
        "speed": 3.0,
        "speed_cmd": 2.5 + 0.1 * seq,
        "cr": 0.1 * seq,
        "cl": 0.9,
        "G": 0.5,
        "infer_ms": 3.0,
    }


def image(seq: int) -> np.ndarray:
    return np.full((48, 64, 3), seq * 20 % 256, np.uint8)


def class_map(shape=(24, 32)) -> np.ndarray:
    """Background on the left half, crop on the third quarter, weed on the last (as the model's half-size map)."""
    classes = np.zeros(shape, np.uint8)
    classes[:, shape[1] // 2 :] = 1
    classes[:, 3 * shape[1] // 4 :] = 2
    return classes


def assert_overlay_columns(rgb: np.ndarray, grey: int) -> None:
    """An overlay of `class_map` on a uniform grey frame: dimmed background, green crop, red weed."""
    width = rgb.shape[1]
    background, crop, weed = (rgb[:, int(width * f)].astype(int).mean(axis=0) for f in (0.2, 0.6, 0.9))
    assert np.abs(background - grey * BACKGROUND_DIM).max() <= 6, background
    assert crop[1] > crop[0] + 100 and crop[1] > crop[2] + 100, crop
    assert weed[0] > weed[1] + 100 and weed[0] > weed[2] + 100, weed


async def start_server(feed: LiveFeed, *, token: str | None = None) -> LiveViewServer:
    server = LiveViewServer(
        feed, LiveViewConfig(host="127.0.0.1", port=free_port(socket.SOCK_STREAM), token=token)
    )
    await server.start()
    return server


async def next_sse(response: aiohttp.ClientResponse, kind: str, timeout_s: float = 5.0) -> dict:
    """The data of the next server-sent event of `kind`."""
    event = None
    async with asyncio.timeout(timeout_s):
        while True:
            line = (await response.content.readline()).decode().rstrip("\n")
            if line.startswith("event: "):
                event = line[len("event: ") :]
            elif line.startswith("data: ") and event == kind:
                return json.loads(line[len("data: ") :])


def jpeg_rgb(data: bytes) -> np.ndarray:
    import cv2

    return cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1]


def raw_get(port: int, target: str) -> tuple[int, bytes]:
    """A request exactly as written (no client normalises `../` away): (status, body)."""
    with socket.create_connection(("127.0.0.1", port), timeout=5) as sock:
        sock.sendall(f"GET {target} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n".encode())
        data = b""
        while chunk := sock.recv(65536):
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    return int(head.split()[1]), body


# --- pure: listen addresses ------------------------------------------------------------------------------------


def test_listen_addresses():
    assert parse_listen("127.0.0.1:8080") == LiveViewConfig(host="127.0.0.1", port=8080)
    assert parse_listen("[::1]:9000").url == "http://[::1]:9000/"
    assert parse_listen("0.0.0.0:80", token="t").token == "t"
    for bad in ("8080", "127.0.0.1", "127.0.0.1:0", "127.0.0.1:70000", "host.example:80", ":80", "1.2.3.4:x"):
        with pytest.raises(UserError, match="bad listen address"):
            parse_listen(bad)


# --- pure: the overlay ----------------------------------------------------------------------------------------


def test_the_overlay_lays_crop_green_and_weed_red_over_the_frame_at_the_pages_size():
    frame = np.full((480, 640, 3), 120, np.uint8)
    out = overlay(
        frame, class_map((240, 320))
    )  # the model's map at half the frame's size is stretched over it
    assert out.shape == (PAGE_IMAGE_WIDTH_PX * 3 // 4, PAGE_IMAGE_WIDTH_PX, 3) and out.dtype == np.uint8
    assert_overlay_columns(out, 120)
    grey = overlay(np.full((48, 64), 200, np.uint8), class_map())  # a grey frame, smaller than the page's
    assert grey.shape == (48, 64, 3)
    assert_overlay_columns(grey, 200)


# --- following a log, replaying it ----------------------------------------------------------------------------


def test_watch_replays_a_log_and_follows_it_as_it_grows(tmp_path):
    from sitl_fixtures import write_field

    field = write_field(tmp_path / "field")
    writer = FlightLogWriter(tmp_path / "log", metadata(field))
    for seq in range(3):
        writer.write_frame(frame_record(seq), image(seq))
    writer.event("mission_start", "starting the mission", t=9.0)
    port = free_port(socket.SOCK_STREAM)

    async def scenario():
        started = asyncio.get_running_loop().create_future()
        watch = asyncio.create_task(
            serve_flight_log(tmp_path / "log", LiveViewConfig(port=port), started=started.set_result)
        )
        url = await asyncio.wait_for(started, 10)
        async with aiohttp.ClientSession() as session:
            async with session.get(f"{url}updates") as stream:
                snapshot = await next_sse(stream, "snapshot")
                assert [f["seq"] for f in snapshot["frames"]] == [0, 1, 2]
                assert snapshot["frames"][2]["cr"] == pytest.approx(0.2)
                assert snapshot["events"][0]["kind"] == "mission_start"
                assert snapshot["layers"]["outline"] and len(snapshot["layers"]["path"]) == 4
                assert snapshot["layers"]["law"] == {"kind": "overfomo", "nominal": 3.0, "q": 1.0}
                assert not snapshot["frames"][2]["classes"]  # written without a class map
                await asyncio.to_thread(writer.write_frame, frame_record(3), image(3), class_map())  # goes on
                frame3 = await next_sse(stream, "frame")
                assert frame3["seq"] == 3 and frame3["image"] and frame3["classes"]
                writer.event("end", "flight ended: mission complete", t=20.0)
                assert (await next_sse(stream, "event"))["kind"] == "end"
            async with session.get(f"{url}frame/3") as response:
                assert response.status == 200
                assert await response.read() == (tmp_path / "log" / "frames" / "000003.png").read_bytes()
            async with session.get(f"{url}frame/99") as response:
                assert response.status == 404
            async with session.get(f"{url}overlay/3") as response:  # made here from the log's two files
                assert response.status == 200 and response.content_type == "image/jpeg"
                assert_overlay_columns(jpeg_rgb(await response.read()), 60)
            async with session.get(f"{url}overlay/2") as response:  # this frame has no class map
                assert response.status == 404
            async with session.get(url) as response:
                assert response.status == 200 and "frame-count" in await response.text()
            async with session.get(f"{url}static/app.js") as response:
                assert response.status == 200 and "EventSource" in await response.text()
        watch.cancel()
        await asyncio.gather(watch, return_exceptions=True)

    asyncio.run(scenario())
    writer.close()


def test_watch_command_replays_a_finished_flight(tmp_path):
    writer = FlightLogWriter(tmp_path / "log", metadata())
    for seq in range(5):
        writer.write_frame(frame_record(seq), image(seq))
    writer.event("end", "flight ended: mission complete", t=20.0)
    writer.close()
    port = free_port(socket.SOCK_STREAM)
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "overfomo",
            "watch",
            str(tmp_path / "log"),
            "--listen",
            f"127.0.0.1:{port}",
            "--token",
            "abc",
        ],
        cwd=REPO,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        line = proc.stdout.readline()  # it says where, once it listens
        assert f"http://127.0.0.1:{port}/?token=abc" in line, (
            line,
            proc.stderr.read() if proc.poll() else "",
        )
        request = urllib.request.Request(
            f"http://127.0.0.1:{port}/state", headers={"Authorization": "Bearer abc"}
        )
        with urllib.request.urlopen(request, timeout=10) as response:
            state = json.loads(response.read())
        assert [f["seq"] for f in state["frames"]] == list(range(5)) and state["ended"]
        assert [f["cr"] for f in state["frames"]] == [
            f["cr"] for f in read_flight_log(tmp_path / "log").frames
        ]
    finally:
        proc.terminate()
        proc.communicate(timeout=10)


# --- security --------------------------------------------------------------------------------------------------


def test_requests_without_the_token_are_refused():
    async def scenario():
        feed = LiveFeed()
        server = await start_server(feed, token="s3cret")
        url = server.url
        try:
            async with aiohttp.ClientSession() as session:
                for path in ("", "updates", "state", "static/app.js", "frame/0"):
                    async with session.get(url + path) as response:
                        assert response.status == 401, path
                    async with session.get(f"{url}{path}?token=wrong") as response:
                        assert response.status == 401, path
                async with session.get(f"{url}state", headers={"Authorization": "Bearer s3cret"}) as response:
                    assert response.status == 200
            # the page: opened with ?token=, then its cookie (an IP address's cookie: `unsafe` to aiohttp)
            async with aiohttp.ClientSession(cookie_jar=aiohttp.CookieJar(unsafe=True)) as session:
                async with session.get(f"{url}?token=s3cret") as response:
                    assert response.status == 200
                    assert response.cookies[TOKEN_COOKIE].value == "s3cret"
                async with session.get(f"{url}static/style.css") as response:
                    assert response.status == 200
        finally:
            await server.stop()

    asyncio.run(scenario())


def test_static_paths_cannot_escape_the_package_folder(tmp_path):
    async def scenario():
        feed = LiveFeed(folder=tmp_path)
        (tmp_path / "secret.txt").write_text("not for the page")
        feed.frame({**frame_record(0), "image": "../secret.txt"})  # a log that names a file outside it
        feed.frame({**frame_record(1), "image": str(tmp_path / "secret.txt")})  # inside, but by absolute path
        server = await start_server(feed)
        port = server.config.port
        try:
            for target in (
                "/static/../live_view.py",
                "/static/..%2flive_view.py",
                "/static/%2e%2e/live_view.py",
                "/static/%2e%2e%2flive_view.py",
                "/static/../../companion/live_view.py",
                "/static/..%2f..%2fpyproject.toml",
                "/static//etc/passwd",
                "/static/%2fetc%2fpasswd",
                "/../companion/live_view.py",
            ):
                status, body = await asyncio.to_thread(raw_get, port, target)
                assert status in (400, 403, 404), (target, status)
                assert b"LiveFeed" not in body and b"root:" not in body and b"[project]" not in body, target
            status, _ = await asyncio.to_thread(raw_get, port, "/frame/0")
            assert status == 404
            status, body = await asyncio.to_thread(raw_get, port, "/static/style.css")
            assert status == 200 and b"--panel" in body
        finally:
            await server.stop()

    asyncio.run(scenario())


# --- a page that never reads ---------------------------------------------------------------------------------


def test_a_stalled_page_does_not_delay_publishing():
    """One page connects and never reads, one reads: publishing never waits for the stalled page (each
    publish is a bounded queue put, and the loop stays free to serve the reader), the page that reads sees
    every update, the stalled one loses the oldest (its queue stays bounded), and the server stops. How
    long a publish takes is wall time, which this host's load decides: benchmarks/bench_live_view.py
    --stalled-page measures it."""
    updates = 400

    async def scenario():
        feed = LiveFeed()
        server = await start_server(feed)
        stalled = socket.socket()
        stalled.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        stalled.connect(("127.0.0.1", server.config.port))
        stalled.sendall(b"GET /updates HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")  # and never reads
        try:
            async with aiohttp.ClientSession() as session, session.get(f"{server.url}updates") as reader:
                await next_sse(reader, "snapshot")
                deadline = time.monotonic() + 30
                while len(feed._pages) < 2:  # noqa: SLF001 - the test looks at the feed's own bookkeeping
                    assert time.monotonic() < deadline, "the stalled page never connected"
                    await asyncio.sleep(0.01)
                for seq in range(updates):
                    feed.event(
                        {"t": float(seq), "kind": "note", "message": "x" * 20_000}
                    )  # fills buffers fast
                    await asyncio.sleep(0.002)
                    if seq % 20 == 0:  # the reading page keeps up
                        while (await next_sse(reader, "event"))["t"] != float(seq):
                            pass
                pages = list(feed._pages)  # noqa: SLF001
                assert all(len(page.updates) <= CLIENT_QUEUE_LENGTH for page in pages)
                assert feed.dropped > 0, "the stalled page should have lost its oldest updates"
        finally:
            stalled.close()
            await asyncio.wait_for(server.stop(), 30)  # stopping does not wait on the stalled page

    asyncio.run(asyncio.wait_for(scenario(), 120))  # a publish that waited on the stalled page never ends


# --- bad input on the command line ---------------------------------------------------------------------------


def overfomo(*args, timeout=60) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "overfomo", *args], cwd=REPO, capture_output=True, text=True, timeout=timeout
    )


def assert_one_line_error(proc, message, *, after_log_lines=False):
    """Exit 2 and the error in one line: the only one (`watch`), or the last after `fly`'s log lines."""
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert (after_log_lines or len(lines) == 1) and message in lines[-1], proc.stderr


def test_watch_bad_input_is_a_one_line_error(tmp_path):
    log = FlightLogWriter(tmp_path / "log", metadata())
    log.close()
    (tmp_path / "not-a-log").mkdir()
    assert_one_line_error(overfomo("watch", str(tmp_path / "not-a-log")), "is not a flight log")
    assert_one_line_error(overfomo("watch", str(tmp_path / "nowhere")), "is not a folder")
    assert_one_line_error(
        overfomo("watch", str(tmp_path / "log"), "--listen", "localhost"), "bad listen address"
    )
    assert_one_line_error(
        overfomo("watch", str(tmp_path / "log"), "--listen", "999.1.1.1:80"), "bad listen address"
    )
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen(1)
        port = taken.getsockname()[1]
        assert_one_line_error(
            overfomo("watch", str(tmp_path / "log"), "--listen", f"127.0.0.1:{port}"),
            f"cannot listen on 127.0.0.1:{port}",
        )


def test_fly_live_view_bad_input_is_a_one_line_error_before_take_off(tmp_path):
    import cv2
    from sitl_fixtures import write_field

    from ground_tools.training.export import write_excess_green_model

    model = write_excess_green_model(tmp_path / "exg.onnx")
    field = write_field(tmp_path / "field")
    video = tmp_path / "clip.avi"
    writer = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"MJPG"), 5.0, (64, 48))
    for _ in range(20):
        writer.write(np.zeros((48, 64, 3), np.uint8))
    writer.release()
    log_dir = tmp_path / "log"
    common = (
        "fly",
        "--no-progress",
        "--field",
        str(field),
        "--model",
        str(model),
        "--camera",
        str(video),
        "--connect",
        f"udpin://127.0.0.1:{free_port()}",
        "--connect-timeout",
        "1",
        "--log",
        str(log_dir),
    )
    assert_one_line_error(
        overfomo(*common, "--live-view", "nonsense"), "bad listen address", after_log_lines=True
    )
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen(1)
        port = taken.getsockname()[1]
        assert_one_line_error(
            overfomo(*common, "--live-view", f"127.0.0.1:{port}"),
            f"cannot listen on 127.0.0.1:{port}: address already in use",
            after_log_lines=True,
        )
    assert not log_dir.exists()


# --- in a real browser, during a real flight -----------------------------------------------------------------


def chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found:
        return found
    reason = (
        "no Chromium to run the browser test: install Debian's `chromium` package (apt-get install chromium)"
    )
    missing(reason)


class Browser:
    """Headless Chromium driven over the DevTools protocol (a websocket, aiohttp's client)."""

    def __init__(self, executable: str, profile: Path):
        self.executable, self.profile = executable, profile
        self.proc = None
        self.session = self.ws = None
        self._ids = 0

    async def start(self, timeout_s: float = 60.0) -> Browser:
        self.proc = await asyncio.create_subprocess_exec(
            self.executable,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-dev-shm-usage",
            "--no-first-run",
            "--remote-debugging-port=0",
            f"--user-data-dir={self.profile}",
            "--window-size=1400,1300",
            "about:blank",
            stdout=asyncio.subprocess.DEVNULL,
            stderr=asyncio.subprocess.PIPE,
        )
        async with asyncio.timeout(timeout_s):
            while True:
                line = (await self.proc.stderr.readline()).decode()
                if not line:
                    raise AssertionError("chromium ended before it listened for DevTools")
                if line.startswith("DevTools listening on "):
                    port = int(line.split("ws://", 1)[1].split("/", 1)[0].rsplit(":", 1)[1])
                    break
            self._stderr = asyncio.create_task(self._drain_stderr())  # a full pipe would stall chromium
            self.session = aiohttp.ClientSession()
            async with self.session.get(f"http://127.0.0.1:{port}/json/list") as response:
                targets = await response.json()
            page = next(t for t in targets if t["type"] == "page")
            self.ws = await self.session.ws_connect(page["webSocketDebuggerUrl"], max_msg_size=0)
        return self

    async def _drain_stderr(self) -> None:
        while await self.proc.stderr.readline():
            pass

    async def call(self, method: str, timeout_s: float = 30.0, **params):
        self._ids += 1
        ident = self._ids
        await self.ws.send_json({"id": ident, "method": method, "params": params})
        async with asyncio.timeout(timeout_s):
            while True:
                message = await self.ws.receive_json()
                if message.get("id") == ident:
                    if "error" in message:
                        raise AssertionError(f"{method}: {message['error']}")
                    return message["result"]

    async def evaluate(self, expression: str):
        result = await self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise AssertionError(f"the page's script failed: {result['exceptionDetails']}")
        return result["result"].get("value")

    async def close(self) -> None:
        if self.session is not None:
            await self.session.close()
        if self.proc is not None and self.proc.returncode is None:
            self.proc.terminate()
            try:
                await asyncio.wait_for(self.proc.wait(), 10)
            except TimeoutError:
                self.proc.kill()
                await self.proc.wait()


PAGE_STATE = """(() => !document.getElementById('frame-count') ? null : JSON.stringify({
  count: Number(document.getElementById('frame-count').textContent),
  points: Number(document.getElementById('track').dataset.points),
  segments: document.querySelectorAll('#track line').length,
  seq: document.getElementById('latest-seq').textContent,
  cr: document.getElementById('latest-cr').textContent,
  overlay: document.getElementById('overlay-img').dataset.seq || null,
  overlayWidth: document.getElementById('overlay-img').complete ? document.getElementById('overlay-img').naturalWidth : 0,
  status: document.getElementById('status').textContent}))()"""


@pytest.mark.slow
def test_the_page_shows_the_flight_live_in_chromium(tmp_path):
    executable = chromium()
    from sitl_fixtures import FLIGHT_FIELD_SEED, FLIGHT_FIELD_SIZE
    from test_companion_flight import SitlBridge, fly_config

    from companion.flight.app import EXIT_OK, fly
    from ground_tools.training.export import write_excess_green_model
    from mission.synth import write_synthetic_field

    model = write_excess_green_model(tmp_path / "exg.onnx")
    field = write_synthetic_field(tmp_path / "field", seed=FLIGHT_FIELD_SEED, size_m=FLIGHT_FIELD_SIZE)
    mavlink_port, camera_port = free_port(), free_port(socket.SOCK_STREAM)
    view_port, token = free_port(socket.SOCK_STREAM), "tok-123"
    config = fly_config(
        field,
        model,
        tmp_path / "log",
        mavlink_port=mavlink_port,
        camera_port=camera_port,
        live_view=f"127.0.0.1:{view_port}",
        live_view_token=token,
    )
    bridge = SitlBridge(field, mavlink_port=mavlink_port, camera_port=camera_port).start()
    screenshot = tmp_path / "live-view.png"

    async def page_state(browser):
        state = await browser.evaluate(PAGE_STATE)
        return None if state is None else json.loads(state)  # None: the page is still loading

    async def until(browser, condition, what: str, timeout_s: float = 90.0):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            state = await page_state(browser)
            if state is not None and condition(state):
                return state
            await asyncio.sleep(0.1)
        raise AssertionError(f"the page never showed {what}: {state}")

    async def scenario():
        browser = await Browser(executable, tmp_path / "profile").start()
        stalled = None
        try:
            flight = asyncio.ensure_future(fly(config))
            deadline = time.monotonic() + 60
            while True:  # the live view listens from before take-off
                assert not flight.done(), flight.result()
                with contextlib.suppress(OSError):
                    stalled = socket.create_connection(("127.0.0.1", view_port), timeout=1)
                    break
                assert time.monotonic() < deadline, "the live view never listened"
                await asyncio.sleep(0.1)
            stalled.sendall(f"GET /updates?token={token} HTTP/1.1\r\nHost: x\r\n\r\n".encode())  # never read
            await browser.call("Page.navigate", url=f"http://127.0.0.1:{view_port}/?token={token}")
            first = await until(browser, lambda s: s["count"] >= 2 and s["points"] >= 2, "two frames")
            # later: in the survey proper (this flight has about 60 frames), for a screenshot worth showing
            second = await until(browser, lambda s: s["count"] >= max(first["count"] + 3, 30), "more frames")
            shown = await until(
                browser, lambda s: s["overlay"] and s["overlayWidth"] > 0, "a segmentation overlay"
            )
            shot = await browser.call("Page.captureScreenshot", format="png")
            screenshot.write_bytes(base64.b64decode(shot["data"]))
            result = await asyncio.wait_for(flight, 240)
            return first, second, shown, result
        finally:
            if stalled is not None:
                stalled.close()
            await browser.close()

    try:
        first, second, shown, result = asyncio.run(scenario())
    finally:
        bridge.stop()
    assert result.exit_code == EXIT_OK, result.outcome
    assert second["count"] > first["count"] and second["points"] > first["points"], (first, second)
    assert second["segments"] == second["points"] - 1
    assert second["status"] == "live"
    log = read_flight_log(tmp_path / "log")
    assert second["count"] <= len(log.frames)
    newest = next(f for f in log.frames if str(f["seq"]) == second["seq"])
    assert newest["cr"] is not None and second["cr"] == f"{newest['cr']:.4f}", (second, newest)
    overlaid = next(f for f in log.frames if str(f["seq"]) == shown["overlay"])
    assert overlaid["classes"] and shown["overlayWidth"] == PAGE_IMAGE_WIDTH_PX  # the model's map, drawn
    assert screenshot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and screenshot.stat().st_size > 10_000
    if os.environ.get("LIVE_VIEW_SCREENSHOT"):  # where to keep it (docs/live-view.png is one)
        shutil.copyfile(screenshot, os.environ["LIVE_VIEW_SCREENSHOT"])


def test_fly_live_view_serves_pages_a_small_image_made_only_while_one_is_open(tmp_path):
    import cv2

    from companion.live.view import LiveView

    big = np.full((480, 640, 3), (200, 40, 10), np.uint8)

    async def scenario():
        view = LiveView(LiveViewConfig(host="127.0.0.1", port=free_port(socket.SOCK_STREAM)))
        await view.start()
        writer = view.wrap(FlightLogWriter(tmp_path / "log", metadata()))
        try:
            await asyncio.to_thread(writer.write_frame, frame_record(0), big, class_map())  # nobody watches
            assert view.server.page_images.get(0) is None and view.server.page_overlays.get(0) is None
            async with aiohttp.ClientSession() as session:
                async with session.get(f"{view.url}updates") as stream:
                    await next_sse(stream, "snapshot")
                    await asyncio.to_thread(writer.write_frame, frame_record(1), big, class_map())
                    assert (await next_sse(stream, "frame"))["seq"] == 1
                assert view.server.page_overlays.get(1) is not None  # made by the log's thread, once
                for seq in (0, 1):  # from the log's files, and the page's copy
                    async with session.get(f"{view.url}overlay/{seq}") as response:
                        assert response.status == 200 and response.content_type == "image/jpeg"
                        overlaid = jpeg_rgb(await response.read())
                    assert overlaid.shape == (PAGE_IMAGE_WIDTH_PX * 3 // 4, PAGE_IMAGE_WIDTH_PX, 3)
                    assert overlaid[:, 10].mean(axis=0) == pytest.approx(
                        np.array((200, 40, 10)) * BACKGROUND_DIM, abs=8
                    )
                async with session.get(f"{view.url}frame/0") as response:  # the log's own file
                    assert response.content_type == "image/png"
                    assert await response.read() == (tmp_path / "log" / "frames" / "000000.png").read_bytes()
                async with session.get(f"{view.url}frame/1") as response:  # the page's copy
                    assert response.status == 200 and response.content_type == "image/jpeg"
                    small = cv2.imdecode(np.frombuffer(await response.read(), np.uint8), cv2.IMREAD_COLOR)
            assert small.shape == (PAGE_IMAGE_WIDTH_PX * 3 // 4, PAGE_IMAGE_WIDTH_PX, 3)
            assert np.abs(small[..., ::-1].astype(int) - (200, 40, 10)).max() <= 8  # RGB kept, not swapped
        finally:
            await view.stop()
            writer.close()

    asyncio.run(scenario())
