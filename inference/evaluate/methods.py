"""Reconstruction methods the harness measures: the engine's (hybrid, fit, model) and the box baseline.

A method maps an input cloud to a :class:`Program`; the harness executes it and scores it, so a method
that raises or returns a program that does not run is a counted failure, never a crash.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from inference.evaluate.per_thread import PerThread
from inference.oriented_box import oriented_box_code
from inference.registry import METHODS as ENGINE_METHODS
from shape_api.program import HEADER

METHODS = (*ENGINE_METHODS, "box")


class EvaluationError(ValueError):
    """An evaluation that cannot run (unknown or unavailable method, mismatched report folder)."""


@dataclass(frozen=True)
class Program:
    code: str
    parts: int


class Method(Protocol):
    """One sample's input (points, normals, the proposed part ids of a mesh's pieces) -> its Program."""

    def __call__(self, points: np.ndarray, normals: np.ndarray | None,
                 part_ids: np.ndarray | None = None) -> Program: ...


def box_program(points: np.ndarray, single_part: bool) -> Program:
    """The baseline: one oriented box around all the points, as a full program in the template (a part
    program for parts; ``# object name:`` and one ``# part_1: box`` block for objects and meshes)."""
    if single_part:
        return Program(HEADER + "\n" + oriented_box_code(points, name="part") + "\n", 1)
    block = oriented_box_code(points, name="box_1")
    return Program(HEADER + "\n# object name: object\n# part_1: box\n" + block + "\n", 1)


def _pool():
    from inference.reconstruct.pools import make_pool

    return make_pool()


class WarmPools(PerThread):
    """One reconstruction executor pool per evaluation thread, booted on the thread's first sample and kept
    warm for its next samples (as ``meshcoder reconstruct`` keeps one pool for several inputs), all closed
    together by :meth:`close`."""

    def __init__(self) -> None:
        super().__init__(_pool)


def resolve_method(name: str, level: str, budget_s: float, seed: int = 0, up: str = "y",
                   pools: WarmPools | None = None) -> Method:
    """The method called ``name`` for ``level`` ('parts' reconstructs each sample as a single part).

    With ``pools`` the engine runs on its thread's warm pool; without, each sample boots a pool of its own.
    The engine's methods need ``inference.reconstruct.reconstruct``; EvaluationError says so when it is missing.
    """
    if name not in METHODS:
        raise EvaluationError(f"unknown method {name!r}; choose from {', '.join(METHODS)}")
    single_part = level == "parts"
    if name == "box":
        return lambda points, normals, part_ids=None: box_program(points, single_part)
    try:
        from inference.reconstruct import reconstruct
    except ImportError as exc:
        raise EvaluationError(f"method {name!r} needs the reconstruction engine (inference.reconstruct."
                              f"reconstruct), which this installation lacks ({exc}); use --method box") from None

    def engine(points: np.ndarray, normals: np.ndarray | None, part_ids: np.ndarray | None = None) -> Program:
        result = reconstruct(points, normals, up=up, budget_s=budget_s, method=name, single_part=single_part,
                             seed=seed, pool=None if pools is None else pools.get(), part_ids=part_ids)
        return Program(result.code, len(result.parts))

    return engine
