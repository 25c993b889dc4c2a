"""Refinement: CMA-ES over a program's float literals, every evaluation a real execution on the pool."""

from __future__ import annotations

import threading
import time

import cma
import numpy as np

from inference.reconstruct.fit.scoring import Scored, Scorer
from shape_api.program import NumericLiteral, call_sites, format_number, replace_literals

# How far CMA-ES may move each literal, by the argument it belongs to: a fraction of the literal itself plus a
# fraction of the part's size. Sizes stay near their sign (a thin side must not flip through zero); positions
# move in part sizes; quaternion components by a fixed amount.
SPANS = {"scale": (0.3, 0.005), "location": (0.0, 0.05), "control_points": (0.0, 0.05), "rotation": None}
DEFAULT_SPAN = (0.3, 0.01)
ROTATION_RANGE = 0.12
POPULATION = 8
DECIMALS = 5  # of a refined literal


def float_literals(code: str) -> list[NumericLiteral]:
    """Float constants of the program's call arguments (integers, names and strings are left alone)."""
    return sorted((lit for site in call_sites(code) for lit in site.literals if lit.written_as_float),
                  key=lambda lit: lit.start)


def literal_span(lit: NumericLiteral, size: float) -> float:
    if lit.arg in SPANS and SPANS[lit.arg] is None:
        return ROTATION_RANGE
    relative, absolute = SPANS.get(lit.arg, DEFAULT_SPAN)
    return relative * abs(lit.value) + absolute * size


def substitute(code: str, literals: list[NumericLiteral], values: np.ndarray) -> str:
    return replace_literals(code, [(lit, format_number(value, DECIMALS, "decimals"))
                                   for lit, value in zip(literals, values, strict=True)])


def refine(best: Scored, scorer: Scorer, evaluations: int, seed: int, size: float,
           cancel: threading.Event | None = None, deadline: float = float("inf")) -> Scored:
    """The best of ``best`` and up to ``evaluations`` executed variants of its literals (CMA-ES, bounded).

    Stops early when ``cancel`` is set or ``time.perf_counter()`` passes ``deadline``."""
    literals = float_literals(best.code)
    if not literals or evaluations < POPULATION:
        return best
    x0 = np.array([lit.value for lit in literals])
    span = np.array([literal_span(lit, size) for lit in literals])
    options = {"bounds": [-1.0, 1.0], "popsize": POPULATION, "seed": int(seed) + 1, "verbose": -9,
               "maxfevals": evaluations, "CMA_diagonal": True}
    es = cma.CMAEvolutionStrategy(np.zeros(len(x0)), 0.25, options)
    winner = best
    used = 0
    while not es.stop() and used + POPULATION <= evaluations:
        if (cancel is not None and cancel.is_set()) or time.perf_counter() > deadline:
            break
        xs = es.ask()
        scored = scorer.run([substitute(best.code, literals, x0 + np.asarray(x) * span) for x in xs])
        used += len(xs)
        es.tell(xs, [s.cd if np.isfinite(s.cd) else 1e3 for s in scored])
        for s in scored:
            if s.cd < winner.cd:
                winner = s
    return winner
