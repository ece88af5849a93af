"""Task lifetimes: background tasks that are always awaited, and a wait that keeps other work going."""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Awaitable, Callable, Coroutine
from typing import Any, TypeVar

log = logging.getLogger(__name__)
T = TypeVar("T")


class BackgroundTasks:
    """Tasks started on the side (a return-to-launch that must not hold up the frame loop). `aclose()`
    gives them `grace_s` to finish, cancels the rest and awaits them: none outlives its owner."""

    def __init__(self) -> None:
        self._tasks: set[asyncio.Task] = set()

    def spawn(self, coro: Coroutine[Any, Any, Any], name: str) -> asyncio.Task:
        task = asyncio.create_task(coro, name=name)
        self._tasks.add(task)
        task.add_done_callback(self._finished)
        return task

    def _finished(self, task: asyncio.Task) -> None:
        self._tasks.discard(task)
        if not task.cancelled() and task.exception() is not None:
            log.warning("background task %s failed: %r", task.get_name(), task.exception())

    def __len__(self) -> int:
        return len(self._tasks)

    async def wait(self, timeout_s: float) -> None:
        """Wait, at most timeout_s, for the tasks running now to end; they go on running after a timeout."""
        if self._tasks:
            await asyncio.wait(set(self._tasks), timeout=timeout_s)

    async def aclose(self, grace_s: float = 0.0) -> None:
        tasks = set(self._tasks)
        if tasks and grace_s > 0:
            await asyncio.wait(tasks, timeout=grace_s)
        for task in tasks:
            task.cancel()
        if tasks:
            await asyncio.gather(*tasks, return_exceptions=True)


async def await_while(
    awaitable: Awaitable[T], meanwhile: Callable[[], Awaitable[Any]], interval_s: float = 0.05
) -> T:
    """Await `awaitable`, running `meanwhile()` every `interval_s` until it is done (a lockstep camera's
    frames must keep being acknowledged while a command waits for the vehicle). Cancelled, it cancels the
    awaitable too and waits for it to end."""
    task = asyncio.ensure_future(awaitable)
    try:
        while not task.done():
            await asyncio.wait({task}, timeout=interval_s)
            if not task.done():
                await meanwhile()
        return task.result()
    finally:
        if not task.done():
            task.cancel()
            await asyncio.gather(task, return_exceptions=True)
