"""Engine work that can take long, run off the event loop with a time limit.

The engine releases the GIL while it builds a vehicle or steps, so a call in another thread leaves
the event loop (every other session's 60 Hz stream) running. A call that overruns its limit cannot
be killed; it is abandoned: its thread is a daemon (it never keeps the process from exiting on
SIGTERM or Ctrl-C, unlike the default executor's threads), its result is dropped, and while
:attr:`EngineCalls.max_stuck` abandoned calls are still running new ones are refused.
"""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Callable
from typing import Any, TypeVar

from ..errors import GustlabError

T = TypeVar("T")


class EngineTimeout(GustlabError):
    """An engine call that did not finish within the limit."""


class EngineBusy(GustlabError):
    """Too many abandoned engine calls are still running."""


class EngineCalls:
    def __init__(self, timeout_s: float, max_stuck: int) -> None:
        self.timeout_s, self.max_stuck = timeout_s, max_stuck
        self._lock = threading.Lock()
        self._stuck = 0

    @property
    def stuck(self) -> int:
        """Abandoned calls whose threads are still running."""
        with self._lock:
            return self._stuck

    async def run(self, what: str, fn: Callable[..., T], *args: Any) -> T:
        """``fn(*args)`` in a daemon thread; its result or exception, or :class:`EngineTimeout`
        after ``timeout_s`` (``what`` names the call in the message)."""
        if self.stuck >= self.max_stuck:
            raise EngineBusy(f"{what}: refused, {self.stuck} earlier engine calls overran "
                             f"{self.timeout_s:g} s and are still running; try again later")
        loop = asyncio.get_running_loop()
        done: asyncio.Future[T] = loop.create_future()
        fate = {"finished": False, "abandoned": False}  # guarded by self._lock

        def deliver(ok: bool, value: Any) -> None:
            if not done.done():
                done.set_result(value) if ok else done.set_exception(value)

        def work() -> None:
            result: T | BaseException
            try:
                result, ok = fn(*args), True
            except BaseException as err:  # noqa: BLE001 — handed to the awaiting coroutine
                result, ok = err, False
            with self._lock:
                fate["finished"] = True
                if fate["abandoned"]:
                    self._stuck -= 1
                    return
            try:
                loop.call_soon_threadsafe(deliver, ok, result)
            except RuntimeError:  # the loop has closed (server stopped)
                pass

        threading.Thread(target=work, name=f"gustlab-engine: {what}", daemon=True).start()
        try:
            return await asyncio.wait_for(asyncio.shield(done), self.timeout_s)
        except TimeoutError:
            with self._lock:
                late = fate["finished"]  # finished in the last instant: its result is on the way
                if not late:
                    fate["abandoned"] = True
                    self._stuck += 1
            if late:
                return await done
            raise EngineTimeout(f"{what}: the engine did not finish within {self.timeout_s:g} s; "
                                "the call was abandoned") from None
