"""Copies of solved parts: a part congruent to one already solved (a table's second leg, a chair's other arm)
takes that part's programs moved onto it instead of a search of its own, when the moved program fits it.

Congruence is found on the points: counts and sorted principal spreads alike (COPY_COUNT, COPY_EXTENT), then
a proper motion from the four right-handed pairings of the two principal frames, each refined by rigid ICP,
under which COPY_MATCH of each part's points lie within COPY_REACH spacings of the other's. A mirror image
that no rotation reproduces (a chiral part) is not a copy and gets its own search. The moved program (also
with the motion snapped to a quarter or half turn, as a designer writes a copy) is executed beside the part's
own box (PCA or world axes) and kept when its CD is within COPY_CD of the source's, under the box's, and it ranks before
the box by design cost. A copy costs two batches of executions instead of a search, and a designer reads the
same section, sizes and knots in every leg.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.comparison import icp
from inference.reconstruct.families.primitive import box_code
from inference.reconstruct.fit.design_cost import rank_by_design
from inference.reconstruct.fit.scoring import Scored, Scorer
from inference.reconstruct.geometry.closed_form import fit_box
from inference.reconstruct.geometry.frames import principal_axes, similar_sizes, spreads
from inference.reconstruct.result import Candidate
from shape_api.transform import transform_code
from shape_api.transform.literals import snap_quaternion
from shape_api.transform.rotations import matrix_to_quat, quat_to_matrix

COPY_COUNT = 0.35  # relative difference in point count between congruent parts
COPY_EXTENT = 0.12  # relative difference of any sorted principal extent (standard deviation)
COPY_REACH = 2.5  # spacings: a moved point this near a point of the other part matches
COPY_MATCH = 0.9  # share of each part's points that must match the other's under the motion
COPY_CD = 1.5  # the moved program's CD may be this many times the source program's on its own points
COPY_SOURCE_IOU = 0.5  # a source whose best program overlaps its points less (voxel IoU) is not copied
SNAP_MOTION = 5.0  # degrees: a motion this near a quarter or half turn is also tried as that turn
COPY_TRIES = 3  # solved parts tried as a part's source, the most alike first
ICP_POINTS = 800
ICP_ROUNDS = 15
DIGITS = 6
_PAIRINGS = [np.diag(d) for d in ([1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0])]


@dataclass(frozen=True)
class Motion:
    """``x ↦ R·x + T`` taking one part's points onto a congruent part's, and the smaller of the two match shares."""

    R: np.ndarray
    T: np.ndarray
    match: float


def alike(source: np.ndarray, target: np.ndarray, spacing: float) -> float | None:
    """How far apart the two parts' sorted principal spreads are (the largest relative difference), or None when
    their point counts or spreads differ by more than COPY_COUNT or COPY_EXTENT (a spacing allowed)."""
    if len(source) < 3 or len(target) < 3:
        return None
    e_s, e_t = spreads(source), spreads(target)
    if not similar_sizes(len(source), e_s, len(target), e_t, COPY_COUNT, COPY_EXTENT, spacing):
        return None
    return float(np.max(np.abs(e_t - e_s) / np.maximum(e_s, spacing)))


def congruent_motion(source: np.ndarray, target: np.ndarray, spacing: float, seed: int = 0) -> Motion | None:
    """The proper motion taking the ``source`` part's points onto the ``target`` part's, or None when the two
    are not congruent within the module's tolerances (``spacing``: the cloud's median point spacing)."""
    if alike(source, target, spacing) is None:
        return None
    c_s, axes_s, _ = principal_axes(source)
    c_t, axes_t, _ = principal_axes(target)
    rng = np.random.default_rng(seed)
    few_s = source[rng.choice(len(source), min(len(source), ICP_POINTS), replace=False)]
    few_t = target[rng.choice(len(target), min(len(target), ICP_POINTS), replace=False)]
    tree_t, tree_s = cKDTree(target), cKDTree(source)
    reach = COPY_REACH * spacing
    best: Motion | None = None
    for pairing in _PAIRINGS:
        R = axes_t.T @ pairing @ axes_s  # source's principal axis i onto the target's, signs by the pairing
        R, T = icp(few_s, tree_t, R, c_t - R @ c_s, ICP_ROUNDS)
        forward = np.mean(tree_t.query(few_s @ R.T + T)[0] <= reach)
        backward = np.mean(tree_s.query((few_t - T) @ R)[0] <= reach)
        match = float(min(forward, backward))
        if best is None or match > best.match:
            best = Motion(R, T, match)
        if best.match >= COPY_MATCH:
            break  # a pairing that matches: the others can only be its symmetric twins
    return best if best is not None and best.match >= COPY_MATCH else None


def snapped(motion: Motion, source: np.ndarray, target: np.ndarray) -> Motion | None:
    """``motion`` with its rotation snapped to the axis-aligned one within SNAP_MOTION degrees (a quarter or half
    turn, as a designer writes a copy) and its offset refitted (the nearest-point offsets' mean), or None when
    no axis-aligned rotation is that near or it is the rotation already."""
    q = snap_quaternion(matrix_to_quat(motion.R).tolist(), SNAP_MOTION)
    if q is None or np.allclose(quat_to_matrix(q), motion.R, atol=1e-9):
        return None
    R = quat_to_matrix(q)
    T = target.mean(axis=0) - R @ source.mean(axis=0)
    tree = cKDTree(target)
    for _ in range(ICP_ROUNDS):
        moved = source @ R.T + T
        _, index = tree.query(moved)
        T = T + (target[index] - moved).mean(axis=0)
    return Motion(R, T, motion.match)


def _moved(code: str, motion: Motion) -> str:
    return transform_code(code, motion.R, motion.T, 1.0, digits=DIGITS)


def copied_runs(source: Sequence[Candidate], motions: Sequence[Motion], points: np.ndarray, scorer: Scorer,
                bar: float) -> list[tuple[Candidate, Scored]] | None:
    """The ``source`` part's candidates moved onto ``points`` by the best of ``motions``, executed and scored by
    their ``scorer`` (best source candidate first), or None when no moved best candidate scores a CD within
    ``bar`` and under the points' own box's, and ranks before that box by design cost (a wall's box
    beats a copy of a curved strip that only roughly fits it)."""
    box = box_code(fit_box(points))  # the PCA or world-axis box: the minimum-volume one costs as much as a copy
    tried = scorer.run([_moved(source[0].code, m) for m in motions] + [box])
    entries = [(source[0].family, m, s) for m, s in zip(motions, tried[:-1], strict=True)] + [("box", None, tried[-1])]
    bar = min(bar, tried[-1].cd)
    ranked = rank_by_design([e for e in entries if e[2].cd <= bar or e[1] is None],
                            lambda e: e[0], lambda e: e[2].code, lambda e: e[2].cd, scorer.floor)
    if not ranked or ranked[0][1] is None:
        return None
    _, motion, best = ranked[0]
    rest = scorer.run([_moved(c.code, motion) for c in source[1:]])
    return [(Candidate(c.family, s.code, s.cd, scorer.scored_iou(s), s.seconds, "copied"), s)
            for c, s in zip(source, [best, *rest], strict=True) if s.mesh is not None]


def copy_from_solved(points: np.ndarray, solved: Sequence[tuple[np.ndarray, Sequence[Candidate]]], pool,
                     spacing: float, seed: int = 0, noise: float = 0.0,
                     unseen: Callable[[np.ndarray], np.ndarray] | None = None) -> list[tuple[Candidate, Scored]] | None:
    """Runs for the part ``points`` copied from one of the ``solved`` parts (points, candidates best first),
    scored as the part search scores (``Scorer`` with ``seed``, ``noise``, ``unseen``): of the parts alike in
    count and spreads whose best program explains them (voxel IoU COPY_SOURCE_IOU; a part fitted badly is not
    copied), the COPY_TRIES most alike are tried in turn, and the first congruent one whose moved programs
    pass ``copied_runs`` (within COPY_CD of its own CD, or of the floor) gives them; None when none does."""
    ranked = sorted((d, k) for k, (source_points, candidates) in enumerate(solved)
                    if candidates and candidates[0].iou >= COPY_SOURCE_IOU
                    and (d := alike(source_points, points, spacing)) is not None)
    scorer = None
    for _, k in ranked[:COPY_TRIES]:
        source_points, candidates = solved[k]
        motion = congruent_motion(source_points, points, spacing, seed)
        if motion is None:
            continue
        scorer = scorer or Scorer(points, pool, seed=seed, noise=noise, unseen=unseen)
        motions = [motion, *filter(None, [snapped(motion, source_points, points)])]
        runs = copied_runs(candidates, motions, points, scorer, max(COPY_CD * candidates[0].cd, scorer.floor))
        if runs is not None:
            return runs
    return None
