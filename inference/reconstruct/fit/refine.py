"""Refinement: CMA-ES over a program's float literals, every evaluation a real execution on the pool."""

from __future__ import annotations

import ast
import threading
import time
from dataclasses import dataclass

import cma
import numpy as np

from inference.reconstruct.fit.scoring import Scored, Scorer

# How far CMA-ES may move each literal, by the argument it belongs to: a fraction of the literal itself plus a
# fraction of the part's size. Sizes stay near their sign (a thin side must not flip through zero); positions
# move in part sizes; quaternion components by a fixed amount.
SPANS = {"scale": (0.3, 0.005), "location": (0.0, 0.05), "control_points": (0.0, 0.05), "rotation": None}
DEFAULT_SPAN = (0.3, 0.01)
ROTATION_RANGE = 0.12
POPULATION = 8


@dataclass(frozen=True)
class Literal:
    start: int  # character offsets into the code (the minus sign included)
    end: int
    value: float
    arg: str


def float_literals(code: str) -> list[Literal]:
    """Float constants of the program's call arguments (integers, names and strings are left alone)."""
    tree = ast.parse(code)
    starts = np.cumsum([0] + [len(line) + 1 for line in code.split("\n")])
    found: list[Literal] = []

    def offset(line: int, col: int) -> int:
        return int(starts[line - 1] + col)

    def visit(node: ast.AST, arg: str) -> None:
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) and isinstance(node.operand, ast.Constant):
            value = node.operand.value
            if isinstance(value, float):
                found.append(Literal(offset(node.lineno, node.col_offset),
                                     offset(node.end_lineno, node.end_col_offset), -value, arg))
            return
        if isinstance(node, ast.Constant):
            if isinstance(node.value, float):
                found.append(Literal(offset(node.lineno, node.col_offset),
                                     offset(node.end_lineno, node.end_col_offset), node.value, arg))
            return
        for child in ast.iter_child_nodes(node):
            visit(child, arg)

    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            for kw in node.keywords:
                visit(kw.value, kw.arg or "")
            for a in node.args:
                visit(a, "")
    return sorted(set(found), key=lambda lit: lit.start)


def literal_span(lit: Literal, size: float) -> float:
    if lit.arg in SPANS and SPANS[lit.arg] is None:
        return ROTATION_RANGE
    relative, absolute = SPANS.get(lit.arg, DEFAULT_SPAN)
    return relative * abs(lit.value) + absolute * size


def substitute(code: str, literals: list[Literal], values: np.ndarray) -> str:
    out, cursor = [], 0
    for lit, value in zip(literals, values, strict=True):
        out += [code[cursor:lit.start], repr(round(float(value), 5) + 0.0)]
        cursor = lit.end
    out.append(code[cursor:])
    return "".join(out)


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
