"""Pacing the part searches against the deadline: a part starts its whole search only while the time left
would still let every part after it have its closed-form primitives; else it is held to those primitives (a
leg as a cylinder, not its bounding box). Past the deadline itself the parts keep their boxes.

The estimates start from figures measured on two cores and follow the searches actually run (their mean wall
time), so a loaded machine narrows the searches early instead of boxing the last half of the object. Without a
deadline (``at = inf``), or whenever the machine keeps up, every part gets its whole search: the same input
and seed give the same program.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

FULL_SEARCH_S = 1.0  # first estimate of one part's whole search, wall seconds on two free cores (median of the objects)
PRIMITIVES_S = 0.5  # ... and of its closed-form primitives alone
PRIMITIVES = "primitive"  # the family group fit.search.solve takes for the closed-form stage


@dataclass
class Pace:
    """Running means of the part searches' wall times, by kind (None: the whole search; PRIMITIVES)."""

    seconds: dict[str | None, list[float]] = field(default_factory=lambda: {None: [], PRIMITIVES: []})

    def estimate(self, family: str | None) -> float:
        measured = self.seconds[family]
        first = FULL_SEARCH_S if family is None else PRIMITIVES_S
        return max(first, sum(measured) / len(measured)) if measured else first

    def family_for(self, deadline_at: float, parts_left: int) -> str | None:
        """None (this part's whole search) while it and the closed-form primitives of the ``parts_left - 1``
        parts after it fit before ``deadline_at``, else PRIMITIVES."""
        if math.isinf(deadline_at):
            return None
        left = deadline_at - time.perf_counter()
        needed = self.estimate(None) + (parts_left - 1) * self.estimate(PRIMITIVES)
        return None if left >= needed else PRIMITIVES

    def record(self, family: str | None, seconds: float) -> None:
        self.seconds[family].append(seconds)
