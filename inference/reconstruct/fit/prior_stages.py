"""The family prior in the part search: which families' proposers are asked first, and when the execution has
confirmed them so the others are not asked.

The search always asks the closed-form primitives first (they are cheap, and the design cost measures every
free-form candidate against them). With the prior, the other families follow in two stages: those the prior
gives at least ASK_P, most likely first, then the rest. After each stage the search stops when the part is
**confirmed**: the best executed candidate by design cost (``fit.design_cost``) lies within CONFIRM_FLOOR x
the part's sampling floor, and no family still unasked has a prior probability of ASK_P or more. A part the
prior is unsure of, or whose likely families leave a CD well above the floor, gets every family, as without
the prior. A confirmed part is not refined (as a near-perfect primitive is not): its CD is already within a
small factor of what a perfect program scores.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from inference.reconstruct.family_prior.classifier import FamilyPrior, bundled_prior
from inference.reconstruct.family_prior.features import MIN_POINTS
from inference.registry import FAMILIES

CONFIRM_FLOOR = 1.6  # a confirmed part's best CD is within this factor of its sampling floor
ASK_P = 0.1  # a family this likely is asked before the search may stop

_FAMILY_OF_PROPOSER = {p: f.name for f in FAMILIES for p in f.proposers}


@dataclass(frozen=True)
class PriorPlan:
    probabilities: dict[str, float]  # registry family -> probability

    def stages(self, first: list[str], rest: list[str]) -> list[list[str]]:
        """``first`` (the primitives), then the proposers of ``rest`` whose family reaches ASK_P (likeliest
        first), then the others (in their registry order)."""
        p = self.probabilities
        likely = sorted((n for n in rest if p.get(_FAMILY_OF_PROPOSER[n], 0.0) >= ASK_P),
                        key=lambda n: -p.get(_FAMILY_OF_PROPOSER[n], 0.0))
        return [first, likely, [n for n in rest if n not in likely]]

    def confirmed(self, asked: list[str], best_cd: float, floor: float) -> bool:
        """The best CD is within CONFIRM_FLOOR of ``floor`` and every family of ASK_P or more was ``asked``."""
        done = {_FAMILY_OF_PROPOSER[n] for n in asked}
        unasked = max((q for f, q in self.probabilities.items() if f not in done), default=0.0)
        return floor > 0 and best_cd <= CONFIRM_FLOOR * floor and unasked < ASK_P


def plan_for(points: np.ndarray, seed: int, prior: FamilyPrior | None = None) -> PriorPlan | None:
    """The prior's plan for a part's points (the bundled prior unless ``prior``); None for a part of too few
    points to describe (it gets every family)."""
    if len(points) < MIN_POINTS:
        return None
    return PriorPlan((prior or bundled_prior()).probabilities(points, seed))
