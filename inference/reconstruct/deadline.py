"""The reconstruction's wall-clock deadline: after it, work only finishes what it must to return a program.

The work is planned from the budget, so that the same input and seed give the same program; the deadline
does not plan, it only cuts what would overrun (a loaded machine, a part whose proposals cost more than
planned). It is also set by the caller's cancel event, so one ``is_set`` stops both (``decompose`` takes it
as its ``cancel``).
"""

from __future__ import annotations

import threading
import time


class Deadline:
    """Set once ``time.perf_counter()`` passes ``at`` or ``cancel`` is set (never, for ``at=inf`` and no cancel)."""

    def __init__(self, at: float, cancel: threading.Event | None = None) -> None:
        self.at = float(at)
        self.cancel = cancel

    def is_set(self) -> bool:
        return (self.cancel is not None and self.cancel.is_set()) or time.perf_counter() > self.at


NEVER = Deadline(float("inf"))
