"""Which executed candidate a designer would keep: geometric error plus the price of the program's size.

Choosing by distance alone lets a free-form family (bridge loops of traced sections, many-knot sweeps with
per-knot radii, polygon sections) win on any point set, and the program comes out crumpled and several times
longer than a person's. The cost here is a description length: ``log(CD) + LITERAL_PRICE * literals``, with
the CD clamped at the part's sampling floor (below it the difference is sampling noise, so the shorter program
wins) and raised by the measured noise of the points (a noisy target adds its noise variance to a perfect
program's CD, so below it noise would buy parts and knots). On top of that a free-form candidate must beat
the best closed-form one (a primitive or the box) by FREE_FORM_MARGIN in CD, or it is not kept at all.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache
from typing import TypeVar

from inference.reconstruct.families.primitive import PRIMITIVE_PROPOSERS
from shape_api.program import program_stats

# lambda: 100 more numeric literals must buy a factor e (2.7x) lower CD. A stated prior, checked on the
# reference GLBs and the synthetic val objects (docs/reconstruct.md), not fitted to an object.
LITERAL_PRICE = 0.01
FREE_FORM_MARGIN = 2.0  # a free-form program is kept only when its CD is under half the best closed form's
FREE_FORM_LITERALS = 40  # more literals than a 6-knot sweep with per-knot radii (the published paths have 2-6 knots)
FREE_FORM_FAMILIES = frozenset({"bridge_loop"})
CD_TIE = 1.3  # within this factor of the best CD, the higher voxel IoU wins...
TIE_LITERALS = 10  # ...among programs at most this many literals longer than the best
CLOSED_FORM_FAMILIES = frozenset(PRIMITIVE_PROPOSERS) | {"box"}
_TINY_CD = 1e-12
# A perfect program's CD against points with normal noise sigma: sigma^2 from the points to the surface, and up
# to as much again from the surface samples to their nearest noisy points.
NOISE_CD = 2.0

Entry = TypeVar("Entry")


@lru_cache(maxsize=4096)
def literal_count(code: str) -> int:
    """Numeric literals of ``code`` (``shape_api.program.program_stats``: every number a person editing it sees);
    counted once per program, however often the ranking and the tie rule ask."""
    return program_stats(code).literals


def cd_floor(sampling_floor: float, noise: float) -> float:
    """The CD below which candidates are not told apart: the sampling floor plus NOISE_CD noise variances
    (``noise``: the points' noise deviation in the CD's normalised units)."""
    return sampling_floor + NOISE_CD * noise * noise


def design_cost(cd: float, floor: float, literals: int) -> float:
    """``log(max(cd, floor)) + LITERAL_PRICE * literals`` (inf for a failed run)."""
    if not math.isfinite(cd):
        return math.inf
    return math.log(max(cd, floor, _TINY_CD)) + LITERAL_PRICE * literals


def is_free_form(family: str, literals: int) -> bool:
    return family in FREE_FORM_FAMILIES or (family not in CLOSED_FORM_FAMILIES and literals > FREE_FORM_LITERALS)


def rank_by_design(entries: Sequence[Entry], family_of, code_of, cd_of, floor: float) -> list[Entry]:
    """``entries`` that executed, cheapest description first; free-form ones that do not beat the best closed
    form by FREE_FORM_MARGIN are left out (all are kept when no closed form executed)."""
    finite = [e for e in entries if math.isfinite(cd_of(e))]
    literals = {id(e): literal_count(code_of(e)) for e in finite}
    closed = [cd_of(e) for e in finite if family_of(e) in CLOSED_FORM_FAMILIES]
    bar = min(closed) / FREE_FORM_MARGIN if closed else math.inf
    kept = [e for e in finite if not is_free_form(family_of(e), literals[id(e)]) or cd_of(e) < bar]
    return sorted(kept, key=lambda e: design_cost(cd_of(e), floor, literals[id(e)]))


def prefer_overlap_in_ties(ranked: Sequence[Entry], code_of, cd_of, iou_of) -> list[Entry]:
    """``ranked`` (best first) with the entries within CD_TIE of the best's CD and at most TIE_LITERALS literals
    longer put first, by voxel IoU: on thin parts CD barely sees the thickness, the overlap does."""
    if not ranked:
        return []
    best = ranked[0]
    size = literal_count(code_of(best))
    close = [e for e in ranked
             if cd_of(e) <= CD_TIE * cd_of(best) and literal_count(code_of(e)) <= size + TIE_LITERALS]
    tied = {id(e) for e in close}
    close.sort(key=lambda e: -iou_of(e))
    return close + [e for e in ranked if id(e) not in tied]
