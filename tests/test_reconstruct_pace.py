"""Pacing the part searches: whole searches while the rest can still have their primitives."""

from __future__ import annotations

import math
import time

from inference.reconstruct.pace import FULL_SEARCH_S, PRIMITIVES, PRIMITIVES_S, Pace


def test_without_a_deadline_every_part_gets_its_whole_search():
    assert Pace().family_for(math.inf, 1000) is None


def test_a_part_searches_whole_while_the_rest_can_still_have_their_primitives():
    pace = Pace()
    now = time.perf_counter()
    room = FULL_SEARCH_S + 9 * PRIMITIVES_S
    assert pace.family_for(now + room + 5.0, 10) is None
    assert pace.family_for(now + room - 0.2, 10) == PRIMITIVES
    assert pace.family_for(now - 1.0, 1) == PRIMITIVES  # already late: nothing but the primitives


def test_the_estimates_follow_the_searches_actually_run():
    pace = Pace()
    assert pace.estimate(None) == FULL_SEARCH_S
    pace.record(None, 4 * FULL_SEARCH_S)
    pace.record(None, 2 * FULL_SEARCH_S)
    assert pace.estimate(None) == 3 * FULL_SEARCH_S  # a loaded machine: slower searches, narrowed earlier
    pace.record(PRIMITIVES, PRIMITIVES_S / 10)
    assert pace.estimate(PRIMITIVES) == PRIMITIVES_S  # never below the first figure
    now = time.perf_counter()
    assert pace.family_for(now + 2 * FULL_SEARCH_S, 1) == PRIMITIVES
