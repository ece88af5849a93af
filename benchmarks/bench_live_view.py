"""What the live view costs a flight: the companion's CPU time and per-frame loop time, without and with
`--live-view` and browser-like pages following it.

Flies the same small synthetic field against `overfomo sitl --lockstep` (a separate process, as a real
autopilot would be) twice per round: once plain, once with the live view served from the flight and
`--pages` pages following it from another process, the way a crew's browser does (the update stream, and
the image of each new frame). Rounds alternate the order (A B, B A, ...), so a machine that slows down over
time favours neither. Lockstep makes both fly the same frames, so the flights' CPU times compare directly.
The companion's CPU time (this process, every thread; the model is loaded once, before the first flight)
is the measure a loaded machine disturbs least; the wall time and the loop time (frame received -> frame
handled, from the flight log) are printed beside it. The target: at most 5 % more.

By default it flies the excess-green stand-in model, whose inference is nearly free, so the live view's
cost shows against the rest of the frame path; `--model default` (the shipped model, as `overfomo fly`
loads it) or `--model PATH.onnx` measures what a real flight pays.

    .venv/bin/python benchmarks/bench_live_view.py [--size 12x16] [--seed 15] [--rounds 6] [--pages 1]
        [--model default|PATH.onnx]

`--stalled-page` measures instead what a page that connects and never reads costs the publisher: the time
of each publish and the event loop's lag while 400 large updates go out, beside a page that reads them all
(tests/test_live_view.py checks the behaviour; these wall times are the host's, so they are measured here).

    .venv/bin/python benchmarks/bench_live_view.py --stalled-page [--updates 400]
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import multiprocessing
import os
import socket
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import aiohttp  # noqa: E402

from benchmarks._sitl import free_port, lockstep_bridge  # noqa: E402
from companion.flight.app import FlyConfig, fly  # noqa: E402
from companion.live.feed import LiveFeed  # noqa: E402
from companion.live.server import LiveViewServer  # noqa: E402
from companion.live.view import LiveLogWriter, LiveView, LiveViewConfig  # noqa: E402
from companion.log.flight_log import FlightLogWriter, read_flight_log  # noqa: E402
from companion.perception.segmenter import load_segmenter  # noqa: E402
from ground_tools.training.export import write_excess_green_model  # noqa: E402
from mission.camera import CameraModel  # noqa: E402
from mission.errors import UserError  # noqa: E402
from mission.synth import write_synthetic_field  # noqa: E402

TARGET = 0.05
STAND_IN = "stand-in"  # --model's default: the excess-green model, written for the run
FLIGHT_TIMEOUT_S = 600.0
PAGES_START_S = 60.0  # its imports, on a loaded machine
PAGES_STOP_S = 10.0  # how long the pages' process may take to report once the flight is over
RECONNECT_S = 0.05  # as a page retries: the server listens a moment after the flight starts
REPLAY_GAP_S = 0.05  # between the replayed frames: the page fetches each image in between


# --- the pages: another process, as a browser is ----------------------------------------------------------------


async def follow_page(
    session: aiohttp.ClientSession, url: str, stop: asyncio.Event, connected
) -> tuple[int, int]:
    """One page's traffic: the update stream, the image of each new frame (as the page's newest-frame view
    and its mosaic fetch it; a browser caches it, so once) and its segmentation overlay. Returns (frames
    seen, images fetched)."""
    seen = images = 0
    while not stop.is_set():
        with contextlib.suppress(aiohttp.ClientError, ConnectionError):
            async with session.get(f"{url}updates") as stream:
                event = None
                async for raw in stream.content:
                    line = raw.decode()
                    if line.startswith("event: "):
                        event = line[7:].strip()
                        connected.set()
                    elif line.startswith("data: ") and event == "frame":
                        frame = json.loads(line[6:])
                        seen += 1
                        for kind, route in (("image", "frame"), ("classes", "overlay")):
                            if frame.get(kind):
                                async with session.get(f"{url}{route}/{frame['seq']}") as image:
                                    await image.read()
                                images += 1
        await asyncio.sleep(RECONNECT_S)
    return seen, images


async def follow_pages(url: str, pages: int, stop_flag, connected) -> list[tuple[int, int]]:
    stop = asyncio.Event()

    async def watch_flag() -> None:
        await asyncio.to_thread(stop_flag.wait, FLIGHT_TIMEOUT_S + PAGES_START_S)
        stop.set()

    async with aiohttp.ClientSession() as session:
        watcher = asyncio.create_task(watch_flag())
        results = await asyncio.gather(*(follow_page(session, url, stop, connected) for _ in range(pages)))
        await watcher
    return results


def pages_process(url: str, pages: int, ready, stop_flag, connected, results) -> None:
    ready.set()  # imported: from now on it costs the machine only what a browser would
    results.put(asyncio.run(follow_pages(url, pages, stop_flag, connected)))


class Pages:
    """`count` pages following the live view at `url` from another process, as browsers do; `saw` once
    left: per page, (frames seen, images fetched)."""

    def __init__(self, url: str, count: int):
        context = multiprocessing.get_context("spawn")
        self.ready, self.stop, self.connected = context.Event(), context.Event(), context.Event()
        self.results = context.Queue()
        self.process = context.Process(
            target=pages_process,
            args=(url, count, self.ready, self.stop, self.connected, self.results),
            daemon=True,
        )
        self.saw: list[tuple[int, int]] = []

    def __enter__(self) -> Pages:
        self.process.start()
        if not self.ready.wait(PAGES_START_S):
            self.process.kill()
            raise SystemExit("the pages' process did not start")
        return self

    def __exit__(self, *exc) -> None:
        self.stop.set()
        self.saw = self.results.get(timeout=PAGES_STOP_S)
        self.process.join(PAGES_STOP_S)


# --- one flight ----------------------------------------------------------------------------------------------


class FrameClock:
    """fly()'s progress display, kept as clocks: the companion's CPU time and the wall time at each frame,
    so that the survey (first frame to last) is measured apart from the take-off, upload and landing."""

    def __init__(self):
        self.cpu_s: list[float] = []
        self.wall_s: list[float] = []

    def frame(self, record: dict) -> None:
        self.cpu_s.append(time.process_time())
        self.wall_s.append(time.monotonic())

    def start(self, total: int) -> None: ...

    def mission(self, current: int, total: int) -> None: ...

    def event(self, kind: str, message: str) -> None: ...

    def close(self) -> None: ...


@dataclass(frozen=True)
class Flight:
    live: bool
    wall_s: float
    cpu_s: float  # the companion's: this process, every thread
    frames: int
    survey_cpu_ms: float  # per frame, first frame to last
    survey_wall_ms: float
    loop_ms: float  # median, frame received -> frame handled
    pages_saw: list[tuple[int, int]]  # per page: (frames, images)


async def fly_once(
    field: Path, model: Path | None, segmenter, bridge, log_dir: Path, view: str | None, clock: FrameClock
):
    config = FlyConfig(
        connect=bridge.connect,
        camera=bridge.camera,
        field=field,
        model=model,
        log_dir=log_dir,
        auto_start=True,
        progress=False,
        live_view=view,
    )
    return await asyncio.wait_for(fly(config, segmenter=segmenter, progress=clock), FLIGHT_TIMEOUT_S)


def one_flight(field: Path, model: Path | None, segmenter, log_dir: Path, *, pages: int) -> Flight:
    """A flight with the live view and `pages` pages following it, or none (pages == 0)."""
    view = f"127.0.0.1:{free_port(socket.SOCK_STREAM)}" if pages else None
    with Pages(f"http://{view}/", pages) if pages else contextlib.nullcontext() as following:
        with lockstep_bridge(field) as bridge:
            clock = FrameClock()
            wall0, cpu0 = time.monotonic(), time.process_time()
            result = asyncio.run(fly_once(field, model, segmenter, bridge, log_dir, view, clock))
            wall, cpu = time.monotonic() - wall0, time.process_time() - cpu0
    saw = following.saw if following is not None else []
    if result.exit_code != 0:
        raise SystemExit(f"a flight failed: {result.outcome}")
    loop_ms = statistics.median(f["latency_ms"] for f in read_flight_log(log_dir).frames)
    intervals = len(clock.cpu_s) - 1
    if intervals < 1:
        raise SystemExit(f"a flight saw {len(clock.cpu_s)} frame(s): a bigger field, please")
    survey_cpu_ms = (clock.cpu_s[-1] - clock.cpu_s[0]) / intervals * 1000.0
    survey_wall_ms = (clock.wall_s[-1] - clock.wall_s[0]) / intervals * 1000.0
    return Flight(bool(pages), wall, cpu, result.frames, survey_cpu_ms, survey_wall_ms, loop_ms, saw)


# --- the live view alone: a flown flight's records replayed -------------------------------------------------


Replayed = tuple[dict, np.ndarray, np.ndarray | None]  # a frame's record, its image and its class map


def feed_frames(live_writer: LiveLogWriter, frames: list[Replayed]) -> None:
    """As `fly --live-view`'s log thread does: each frame written and handed to the live view, one each
    REPLAY_GAP_S."""
    for record, image, classes in frames:
        live_writer.write_frame(record, image, classes)
        time.sleep(REPLAY_GAP_S)


async def replay(log_dir: Path, frames: list[Replayed], pages: int) -> float:
    """The log's thread and the live view alone, fed a flown flight's frames, with `pages` pages following
    (or none): this process's CPU time per frame, in ms. Without the flight's noise, the pages' cost shows."""
    view = LiveView(LiveViewConfig(port=free_port(socket.SOCK_STREAM)))
    await view.start()
    live_writer = view.wrap(FlightLogWriter(log_dir, {}))
    try:
        with Pages(view.url, pages) if pages else contextlib.nullcontext() as following:
            if following is not None and not await asyncio.to_thread(following.connected.wait, PAGES_START_S):
                raise SystemExit("no page connected to the live view")
            cpu0 = time.process_time()
            await asyncio.to_thread(feed_frames, live_writer, frames)
            await asyncio.sleep(REPLAY_GAP_S)  # the last frame's image
            cpu = time.process_time() - cpu0
            await view.stop()  # ends the pages' streams: they can report
    finally:
        await view.stop()
        live_writer.close()
    return cpu / len(frames) * 1000.0


# --- the comparison (pure) -------------------------------------------------------------------------------------


def paired_difference(plain: list[float], live: list[float]) -> tuple[float, float]:
    """The mean of the rounds' live - plain, and its 95 % confidence half-width (t, n - 1 dof)."""
    differences = np.asarray(live, dtype=float) - np.asarray(plain, dtype=float)
    if differences.size < 2:
        return float(differences.mean()), float("nan")
    from scipy import stats

    half = stats.t.ppf(0.975, differences.size - 1) * differences.std(ddof=1) / np.sqrt(differences.size)
    return float(differences.mean()), float(half)


def paired_overhead(plain: list[float], live: list[float]) -> tuple[float, float]:
    """The mean of the rounds' live / plain - 1, and its 95 % confidence half-width (t, n - 1 dof)."""
    ratios = np.asarray(live, dtype=float) / np.asarray(plain, dtype=float) - 1.0
    if ratios.size < 2:
        return float(ratios.mean()), float("nan")
    from scipy import stats

    half = stats.t.ppf(0.975, ratios.size - 1) * ratios.std(ddof=1) / np.sqrt(ratios.size)
    return float(ratios.mean()), float(half)


def cpu_name() -> str:
    with contextlib.suppress(OSError):
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return f"{line.split(':', 1)[1].strip()}, {os.cpu_count()} cores"
    return f"{os.cpu_count()} cores"


async def stalled_page(updates: int) -> tuple[list[float], list[float]]:
    """(each publish's seconds, the loop's lag after each) with one page that never reads and one that
    reads every update."""
    feed = LiveFeed()
    port = free_port(socket.SOCK_STREAM)
    server = LiveViewServer(feed, LiveViewConfig(host="127.0.0.1", port=port))
    await server.start()
    stalled = socket.socket()
    stalled.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    stalled.connect(("127.0.0.1", port))
    stalled.sendall(b"GET /updates HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")  # and never reads
    publish_s, lag_s = [], []

    async def read_all(reader) -> None:
        while await reader.content.readline():
            pass

    try:
        async with aiohttp.ClientSession() as session, session.get(f"{server.url}updates") as reader:
            await reader.content.readline()  # the snapshot is on its way: the reader is connected
            reading = asyncio.create_task(read_all(reader))
            for seq in range(updates):
                started = time.perf_counter()
                feed.event({"t": float(seq), "kind": "note", "message": "x" * 20_000})
                publish_s.append(time.perf_counter() - started)
                slept = time.perf_counter()
                await asyncio.sleep(0.002)
                lag_s.append(time.perf_counter() - slept - 0.002)
            reading.cancel()
    finally:
        stalled.close()
        await asyncio.wait_for(server.stop(), 30)
    return publish_s, lag_s


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--size", default="12x16", help="field width x height in metres (default 12x16)")
    parser.add_argument("--seed", type=int, default=15)
    parser.add_argument("--rounds", type=int, default=6, help="pairs of flights (default 6)")
    parser.add_argument("--pages", type=int, default=1, help="pages following the live view (default 1)")
    parser.add_argument(
        "--model",
        default=STAND_IN,
        metavar="default|PATH.onnx",
        help="the segmentation model flown: 'default' for the shipped one, or a model file "
        "(default: the excess-green stand-in, whose inference is nearly free)",
    )
    parser.add_argument(
        "--stalled-page",
        action="store_true",
        help="measure a publish's time and the loop's lag beside a page that never reads, and nothing else",
    )
    parser.add_argument("--updates", type=int, default=400, help="updates published with --stalled-page")
    args = parser.parse_args()
    if args.stalled_page:
        if args.updates < 10:
            parser.error("--updates must be at least 10")
        publish_s, lag_s = asyncio.run(stalled_page(args.updates))
        print(f"bench_live_view --stalled-page: {args.updates} updates of 20 kB; {cpu_name()}")
        for name, values in (("publish", publish_s), ("loop lag", lag_s)):
            ms = np.array(values) * 1000.0
            print(
                f"  {name:9} p50 {np.percentile(ms, 50):7.3f} ms  p99 {np.percentile(ms, 99):7.3f} ms  max {ms.max():7.3f} ms"
            )
        return 0
    if args.rounds < 1 or args.pages < 1:
        parser.error("--rounds and --pages must be at least 1")
    try:
        width, height = (float(v) for v in args.size.split("x"))
    except ValueError:
        parser.error(f"--size {args.size!r} is not WIDTHxHEIGHT in metres, e.g. 12x16")
    try:
        return run(args, width, height)
    except UserError as error:
        print(f"bench_live_view: {error}", file=sys.stderr)
        return 2


def run(args: argparse.Namespace, width: float, height: float) -> int:
    flights: list[Flight] = []
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="bench-live-view-") as tmp:
        tmp = Path(tmp)
        if args.model == STAND_IN:
            model, model_name = write_excess_green_model(tmp / "exg.onnx"), "excess-green stand-in model"
        else:
            # As `overfomo fly` does: no --model (None) is the shipped model, loaded by the same loader.
            model = None if args.model == "default" else Path(args.model)
        segmenter = load_segmenter(model, warm_up_hw=(CameraModel().height_px, CameraModel().width_px))
        if args.model != STAND_IN:
            model_name = f"{'the shipped model' if model is None else 'model'} {segmenter.path.name}"
        model_name += f" on {segmenter.backend}"
        field = write_synthetic_field(tmp / "field", seed=args.seed, size_m=(width, height))
        # Untimed: the first flight of a process pays for the imports and caches both kinds then share.
        one_flight(field, model, segmenter, tmp / "log-warm-up", pages=args.pages)
        for n in range(args.rounds):
            for pages in (0, args.pages) if n % 2 == 0 else (args.pages, 0):
                flight = one_flight(field, model, segmenter, tmp / f"log-{n}-{pages}", pages=pages)
                flights.append(flight)
                print(
                    f"  round {n + 1}, {'with' if pages else 'without'} live view: {flight.wall_s:6.1f} s wall, "
                    f"{flight.cpu_s:6.2f} s CPU, survey {flight.survey_cpu_ms:5.1f} ms CPU per frame, loop p50 {flight.loop_ms:6.1f} ms, {flight.frames} frames"
                    + (f", pages saw (frames, images) {flight.pages_saw}" if pages else ""),
                    flush=True,
                )
        flown = read_flight_log(tmp / "log-warm-up")
        frames = [
            (
                {k: v for k, v in f.items() if k not in ("image", "classes")},
                flown.load_image(f),
                flown.load_classes(f),
            )
            for f in flown.frames
        ]
        alone = {0: [], args.pages: []}
        for n in range(args.rounds):
            for pages in (0, args.pages) if n % 2 == 0 else (args.pages, 0):
                alone[pages].append(asyncio.run(replay(tmp / f"replay-{n}-{pages}", frames, pages)))
    load_after = os.getloadavg()
    plain = [f for f in flights if not f.live]
    live = [f for f in flights if f.live]
    print(
        f"bench_live_view: {args.size} m field, {model_name}, lockstep SITL, {args.rounds} rounds, "
        f"{args.pages} page(s); {cpu_name()}; load average {load_before[0]:.1f} before, {load_after[0]:.1f} after"
    )
    print(f"  {'':24} {'without':>10} {'with':>10} {'overhead (95 % CI)':>22}")
    for name, unit, value in (
        ("survey CPU / frame", "ms", lambda f: f.survey_cpu_ms),
        ("flight CPU", "s", lambda f: f.cpu_s),
        ("loop p50", "ms", lambda f: f.loop_ms),
        ("survey wall / frame", "ms", lambda f: f.survey_wall_ms),
        ("flight wall", "s", lambda f: f.wall_s),
    ):
        a, b = [value(f) for f in plain], [value(f) for f in live]
        mean, half = paired_overhead(a, b)
        print(
            f"  {name + ' (' + unit + ')':24} {statistics.mean(a):10.2f} {statistics.mean(b):10.2f} "
            f"{mean * 100:+13.1f} % +- {half * 100:4.1f}"
        )
    extra, half = paired_difference(alone[0], alone[args.pages])
    survey = statistics.mean(f.survey_cpu_ms for f in plain)
    print(
        f"  the log and the live view alone, {len(frames)} frames replayed, {args.rounds} rounds: "
        f"{statistics.mean(alone[0]):.2f} ms CPU per frame without a page, "
        f"{statistics.mean(alone[args.pages]):.2f} ms with {args.pages}: {extra:+.2f} ms +- {half:.2f} "
        f"= {extra / survey * 100:+.1f} % +- {half / survey * 100:.1f} of the survey's CPU per frame"
    )
    print(f"  target: the survey's CPU per frame at most +{TARGET * 100:.0f} %")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
