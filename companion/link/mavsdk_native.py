"""MAVSDK's native binding under asyncio: bounded commands, subscriptions as async iterators.

The one place that knows how `mavsdk`'s synchronous plugins call back; companion.link.vehicle_link builds on it.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import logging
from collections.abc import AsyncIterator, Callable

mavsdk_log = logging.getLogger("companion.mavsdk")


class CommandFailed(Exception):
    """The autopilot refused a command or never answered it."""

    def __init__(self, origin: str, result: str):
        super().__init__(f"{origin}: {result}")
        self.origin = origin
        self.result = result


def route_mavsdk_logs() -> None:
    from mavsdk import LogLevel, log_subscribe

    levels = {
        LogLevel.DEBUG: logging.DEBUG,
        LogLevel.INFO: logging.DEBUG,
        LogLevel.WARN: logging.WARNING,
        LogLevel.ERROR: logging.WARNING,
    }

    def handler(level, message, file, line):
        mavsdk_log.log(levels.get(level, logging.INFO), "%s", message)
        return True  # not to stdout: the terminal belongs to the progress display

    log_subscribe(handler)


def settle(fut: asyncio.Future, value) -> None:
    if not fut.done():
        fut.set_result(value)


class NativeCalls:
    """asyncio over MAVSDK's native (synchronous) plugins, with every wait bounded.

    Why not `mavsdk.asyncio`'s plugins: their commands run the blocking native call in the event loop's
    default executor, where a call the autopilot never answers holds a thread for as long as MAVSDK waits,
    and asyncio cannot bound it. The native plugins' `<name>_async(..., callback)` calls return at once:
    awaiting their callback with a timeout bounds every command. Their `subscribe_*` / `unsubscribe_*`
    pairs become async iterators. The few calls that only block run in this object's own threads, never
    in the loop's default executor.
    """

    def __init__(self, threads: int = 4):
        self._executor = concurrent.futures.ThreadPoolExecutor(
            max_workers=threads, thread_name_prefix="mavsdk"
        )

    async def blocking(self, fn: Callable, *args, timeout_s: float):
        """A call that blocks, in this object's threads, bounded (the thread may run on after a timeout)."""
        loop = asyncio.get_running_loop()
        return await asyncio.wait_for(loop.run_in_executor(self._executor, lambda: fn(*args)), timeout_s)

    async def command(self, plugin, name: str, *args, timeout_s: float):
        """`plugin.<name>_async(*args, callback)`, its callback awaited, bounded. Returns the callback's data
        (if any); raises CommandFailed unless MAVSDK says SUCCESS."""
        loop = asyncio.get_running_loop()
        fut = loop.create_future()

        def callback(result, *rest):
            loop.call_soon_threadsafe(settle, fut, (result, rest[:-1]))  # the last one is user_data

        # The C call only queues the request, but it takes MAVSDK's locks: keep it off the event loop.
        await loop.run_in_executor(self._executor, lambda: getattr(plugin, f"{name}_async")(*args, callback))
        try:
            result, data = await asyncio.wait_for(fut, timeout_s)
        except TimeoutError:
            raise CommandFailed(f"{name}()", f"no answer within {timeout_s:.1f} s") from None
        if getattr(result, "name", "") != "SUCCESS":
            shown = ", ".join(f"{len(a)} items" if isinstance(a, list) else str(a) for a in args)
            raise CommandFailed(f"{name}({shown})", getattr(result, "name", str(result)))
        return data[0] if data else None

    @staticmethod
    async def stream(subscribe: Callable, unsubscribe: Callable, *args) -> AsyncIterator:
        """`subscribe(*args, callback)` as an async iterator; `unsubscribe(handle)` when it is closed."""
        loop = asyncio.get_running_loop()
        queue: asyncio.Queue = asyncio.Queue()

        def callback(data, _user_data=None):
            loop.call_soon_threadsafe(queue.put_nowait, data)

        handle = subscribe(*args, callback)
        try:
            while True:
                yield await queue.get()
        finally:
            unsubscribe(handle)

    def close(self) -> None:
        self._executor.shutdown(wait=False, cancel_futures=True)
