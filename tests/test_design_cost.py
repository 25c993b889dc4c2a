"""The designer's choice among executed candidates: error plus the price of the program's size."""

from __future__ import annotations

import math

from inference.reconstruct.fit.design_cost import (
    CD_TIE,
    FREE_FORM_MARGIN,
    LITERAL_PRICE,
    TIE_LITERALS,
    design_cost,
    is_free_form,
    literal_count,
    prefer_overlap_in_ties,
    rank_by_design,
)

BOX = "create_primitive(name='p', primitive_type='cube', location=[0.0, 0.0, 0.0], scale=[0.1, 0.2, 0.3])\n"
LOOPS = "".join(f"create_curve(name='l{i}', control_points=[{', '.join(['[0.1, 0.2, 0.3]'] * 12)}], closed=True)\n"
                for i in range(4)) + "bridge_edge_loops(name='p', profile_name=['l0', 'l1', 'l2', 'l3'])\n"


def _rank(entries, floor=1e-4):
    return rank_by_design(entries, lambda e: e[0], lambda e: e[1], lambda e: e[2], floor)


def test_literals_count_every_number_of_every_call():
    assert literal_count(BOX) == 6
    assert literal_count(LOOPS) == 4 * 36


def test_below_the_sampling_floor_the_shorter_program_wins():
    assert design_cost(1e-5, 1e-4, 10) < design_cost(5e-6, 1e-4, 30)
    assert design_cost(math.inf, 1e-4, 0) == math.inf
    # 1 / LITERAL_PRICE literals cost as much as a factor e of CD
    assert math.isclose(design_cost(1e-3, 0.0, round(1 / LITERAL_PRICE)), design_cost(1e-3 * math.e, 0.0, 0))


def test_a_free_form_program_must_beat_the_closed_form_by_the_margin():
    assert is_free_form("bridge_loop", 10) and not is_free_form("box", 500) and is_free_form("translation", 41)
    box = ("box", BOX, 1e-3)
    close_loops = ("bridge_loop", LOOPS, 1e-3 / (0.9 * FREE_FORM_MARGIN))
    far_better_loops = ("bridge_loop", LOOPS, 1e-3 / 100)
    assert _rank([box, close_loops]) == [box]
    assert _rank([box, far_better_loops])[0] is far_better_loops
    assert _rank([close_loops]) == [close_loops]  # nothing closed-form executed: the free form stays


def test_failed_runs_are_left_out():
    assert _rank([("box", BOX, math.inf), ("cylinder", BOX, 2e-3)]) == [("cylinder", BOX, 2e-3)]


def test_near_ties_in_cd_among_programs_of_about_the_cheapest_size_go_to_the_better_overlap():
    def box(i):
        return BOX.replace("'p'", f"'p{i}'")

    longer = box(4) + "create_primitive(name='q', location=[0.0, 0.0, 0.0])\n"  # 3 literals more
    assert literal_count(longer) - literal_count(BOX) <= TIE_LITERALS
    best = (box(1), 1e-3, 0.60)
    tied_better_overlap = (box(2), 1e-3 * (CD_TIE - 0.01), 0.90)
    not_tied = (box(3), 1e-3 * (CD_TIE + 0.1), 0.99)
    tied_longer = (longer, 1e-3 * 1.1, 0.80)
    too_long = (LOOPS, 1e-3 * 1.05, 0.95)  # a tie in CD, but far more literals
    ranked = [best, too_long, tied_longer, tied_better_overlap, not_tied]
    out = prefer_overlap_in_ties(ranked, lambda e: e[0], lambda e: e[1], lambda e: e[2])
    assert out == [tied_better_overlap, tied_longer, best, too_long, not_tied]
    assert prefer_overlap_in_ties([], lambda e: e[0], lambda e: e[1], lambda e: e[2]) == []
