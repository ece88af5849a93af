"""Task lifetimes (companion.flight.tasks) and the app's use of the event loop: nothing it starts outlives it, and
it leaves the caller's loop as it found it."""

import asyncio
import threading

import pytest

from companion.flight.tasks import BackgroundTasks, await_while


def test_background_tasks_get_their_grace_then_are_cancelled_and_awaited():
    async def run():
        tasks = BackgroundTasks()
        finished, hung = asyncio.Event(), asyncio.Event()

        async def quick():
            await asyncio.sleep(0.05)
            finished.set()

        async def forever():
            try:
                await asyncio.sleep(3600)
            finally:
                hung.set()

        a = tasks.spawn(quick(), name="quick")
        b = tasks.spawn(forever(), name="forever")
        await tasks.aclose(grace_s=0.5)
        return a, b, finished.is_set(), hung.is_set(), len(tasks)

    a, b, finished, hung, left = asyncio.run(asyncio.wait_for(run(), 10))
    assert finished and not a.cancelled()  # the grace let it finish
    assert b.cancelled() and hung  # the other was cancelled and ran its cleanup before aclose returned
    assert left == 0


def test_await_while_runs_the_side_work_and_returns_the_result():
    async def run():
        ticks = []
        ticked_enough = asyncio.Event()

        async def tick():
            ticks.append(1)
            if len(ticks) >= 5:
                ticked_enough.set()

        async def slow():  # returns only once the side work has run while it was awaited
            await ticked_enough.wait()
            return 42

        return await await_while(slow(), tick, interval_s=0.02), len(ticks)

    result, ticks = asyncio.run(asyncio.wait_for(run(), 10))
    assert result == 42 and ticks >= 5


def test_await_while_cancelled_cancels_what_it_awaits():
    async def run():
        before = asyncio.all_tasks()
        inner_cancelled = asyncio.Event()

        async def command():
            try:
                await asyncio.sleep(3600)
            except asyncio.CancelledError:
                inner_cancelled.set()
                raise

        async def nothing():
            return None

        outer = asyncio.create_task(await_while(command(), nothing, interval_s=0.01))
        await asyncio.sleep(0.1)
        outer.cancel()
        with pytest.raises(asyncio.CancelledError):
            await outer
        pending = list(asyncio.all_tasks() - before)
        return inner_cancelled.is_set(), pending

    inner_cancelled, pending = asyncio.run(asyncio.wait_for(run(), 10))
    assert inner_cancelled and pending == []


def test_fly_leaves_the_callers_default_executor_alone(tmp_path):
    import concurrent.futures

    from companion.flight.app import FlyConfig, fly
    from mission.errors import UnreachableError

    async def run():
        loop = asyncio.get_running_loop()
        loop.set_default_executor(
            concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="mine")
        )
        config = FlyConfig(
            mission=tmp_path / "m.plan", camera=f"tcp://127.0.0.1:{_closed_port()}", camera_timeout_s=1.0
        )
        _write_tiny_mission(config.mission)
        with pytest.raises(UnreachableError, match="does not open"):
            await fly(config, segmenter=object())
        return await loop.run_in_executor(None, lambda: threading.current_thread().name)

    assert asyncio.run(asyncio.wait_for(run(), 30)).startswith("mine")


def _closed_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _write_tiny_mission(path) -> None:
    from mission.field import load_field_dir
    from mission.formats import write_mission
    from mission.items import build_mission
    from mission.planning import plan_coverage
    from mission.synth import write_synthetic_field

    folder = load_field_dir(write_synthetic_field(path.parent / "field", seed=1, size_m=(12.0, 16.0)))
    write_mission(build_mission(plan_coverage(folder.field), folder.field, nominal_speed=3.0), path)
