"""The reconstruction's wall-clock deadline: after it, work only finishes what it must to return a program.

The work is planned from the budget, so that the same input and seed give the same program; the deadline
does not plan, it only cuts what would overrun (a loaded machine, a part whose proposals cost more than
planned). It is also set by the caller's cancel event, so one ``is_set`` stops both (``decompose`` takes it
as its ``cancel``).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor, wait
from typing import TypeVar

T = TypeVar("T")
POLL = 0.05  # seconds between looks at the deadline while waiting on a thread


class Deadline:
    """Set once ``time.perf_counter()`` passes ``at`` or ``cancel`` is set (never, for ``at=inf`` and no cancel)."""

    def __init__(self, at: float, cancel: threading.Event | None = None) -> None:
        self.at = float(at)
        self.cancel = cancel

    def is_set(self) -> bool:
        return (self.cancel is not None and self.cancel.is_set()) or time.perf_counter() > self.at


NEVER = Deadline(float("inf"))


class AnyOf:
    """Set when any of its events is (the geometric decomposition stops for the caller's cancel, the deadline or
    a whole-object candidate that was kept)."""

    def __init__(self, *events: threading.Event | Deadline | None) -> None:
        self.events = [e for e in events if e is not None]

    def is_set(self) -> bool:
        return any(e.is_set() for e in self.events)


def within(deadline: Deadline, work: Callable[[], T]) -> tuple[bool, T | None]:
    """(True, ``work()``) when it ends before ``deadline`` is set, else (False, None) at once: ``work`` runs on
    a thread of its own, which is left to end by itself (every stage it reaches checks the same deadline, so
    it stops after its current step). An exception of ``work`` comes through when it ends in time."""
    thread = ThreadPoolExecutor(max_workers=1, thread_name_prefix="within-deadline")
    future: Future = thread.submit(work)
    thread.shutdown(wait=False)
    while not wait([future], timeout=POLL).done:
        if deadline.is_set():
            return False, None
    return True, future.result()
