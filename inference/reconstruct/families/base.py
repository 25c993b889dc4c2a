"""What a proposer takes and returns: its prepared cloud (``part_cloud``, ``guarded``) and candidate code for one
part (``Proposal``), not yet executed."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.spatial import QhullError

from inference.reconstruct.geometry.normals import estimate_normals
from inference.reconstruct.inputs.cloud import check_points
from inference.reconstruct.result import ReconstructionError

MIN_POINTS = 30
NORMAL_NEIGHBOURS = 12  # a part's cloud is smaller than an object's: a tighter neighbourhood for its normals


@dataclass(frozen=True)
class Proposal:
    """Shape-API calls in the coordinates of the part's points.

    The part object is named ``'part'`` and helper objects ``'part_<what>'``; no script header and no
    ``delete_all()``. The engine executes, scores and refines every proposal before it is used.
    """

    family: str
    code: str
    note: str = ""


def part_cloud(points: np.ndarray, normals: np.ndarray | None, max_points: int,
               rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray] | None:
    """The cloud as the engine's input check (:func:`inference.reconstruct.inputs.cloud.check_points`) accepts
    it, subsampled to ``max_points``, with unit normals (estimated when missing, of another shape or unusable);
    None when the check refuses it or it has under MIN_POINTS points or no extent."""
    if normals is not None and np.shape(normals) != np.shape(points):
        normals = None
    try:
        p, n = check_points(points, normals)
    except ReconstructionError:
        return None
    if len(p) < MIN_POINTS or not np.ptp(p, axis=0).max() > 1e-9:
        return None
    if len(p) > max_points:
        idx = rng.choice(len(p), max_points, replace=False)
        p, n = p[idx], (n[idx] if n is not None else None)
    return p, (n if n is not None else estimate_normals(p, NORMAL_NEIGHBOURS, whole=False))


Fit = Callable[[np.ndarray, np.ndarray, np.random.Generator], list]
FAILURES = (ValueError, IndexError, FloatingPointError, np.linalg.LinAlgError, QhullError)


def guarded(fit: Fit, points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator,
            max_points: int) -> list:
    """``fit(p, n, rng)`` on the prepared cloud; [] when the cloud is unusable or the numbers break down
    (a proposer never raises on odd input)."""
    try:
        prep = part_cloud(points, normals, max_points, rng)
        return [] if prep is None else fit(prep[0], prep[1], rng)
    except FAILURES:
        return []
