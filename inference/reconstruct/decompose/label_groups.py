"""Adjacent parts of one label that one executed program explains become one part.

The primitive-driven merge cuts a thin shell of revolution (a lamp's shade) into patches, since no closed
primitive explains a patch pair, and a box whose faces are hidden behind others (a cabinet's body behind its
drawers) into face patches; each then comes back as open strips and sheets. Here each connected set of two or
more parts that share a semantic label is offered one program: the whole-object revolution (``whole.py``: its
revolved core and fitted profile) and every closed-form primitive with the oriented box, all executed on the
group's points. The best by CD that explains them (``whole.explained_by``: GROUP_SHARE of the points near
its surface, SURFACE_SHARE of its surface near the object's points) makes the group one part, with that
verified program as a candidate (what it leaves unexplained is split off after the part is solved, as for any
part). The label only proposes the group; the execution decides.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from inference.reconstruct.decompose.chunks import Stop
from inference.reconstruct.decompose.whole import explained_by, whole_revolution
from inference.reconstruct.families.primitive import PRIMITIVE_PROPOSERS, fallback_box
from inference.reconstruct.fit.scoring import Scorer
from inference.reconstruct.geometry.neighbourhoods import linked_sets, median_spacing

GROUP_POINTS = 3000  # points of a label's parts linked to find its connected sets
LINK = 4.0  # link distance, in spacings of those points
TOUCH = 5  # points of a part a connected set must hold for the part to belong to the group
CHECKED = 3  # best programs by CD whose explanation of the group is checked
# share of a group's points its program must explain (within whole.EXPLAIN_FAR spacings): a row of cushions
# read as one slab explains 0.86 of them and loses on val sofa-22 (0.83 -> 0.70); shades, a cabinet body's
# faces and a round table top cut into patches measure 0.91-1.0
GROUP_SHARE = 0.9


@dataclass
class Regrouped:
    ids: np.ndarray  # a part id per point
    labels_of: dict[int, str]  # the semantic label of the ids that have one
    verified: dict[int, tuple[str, str]]  # id -> (family, executed program) that explains it


def label_groups(points: np.ndarray, ids: np.ndarray, labels_of: dict[int, str],
                 seed: int) -> list[tuple[str, list[int]]]:
    """(label, part ids) of each connected set of two or more adjacent parts that share a label."""
    rng = np.random.default_rng(seed)
    out = []
    for label in sorted(set(labels_of.values())):
        parts = sorted(k for k, v in labels_of.items() if v == label)
        if len(parts) < 2:
            continue
        index = np.flatnonzero(np.isin(ids, parts))
        if len(index) > GROUP_POINTS:
            index = np.sort(rng.choice(index, GROUP_POINTS, replace=False))
        sub = points[index]
        spacing = median_spacing(sub)
        for members in linked_sets(sub, LINK * spacing):
            counts = np.bincount(ids[index[members]], minlength=int(ids.max()) + 1)
            group = [k for k in parts if counts[k] >= TOUCH]
            if len(group) >= 2:
                out.append((label, group))
    return out


def join_label_groups(points: np.ndarray, normals: np.ndarray, ids: np.ndarray, labels_of: dict[int, str],
                      pool, seed: int, spacing: float, stop: Stop | None = None) -> Regrouped:
    """``ids`` with each label group that one executed program explains joined into one new part (the groups
    not reached when ``stop`` is set stay apart)."""
    ids = ids.copy()
    labels_of = dict(labels_of)
    verified: dict[int, tuple[str, str]] = {}
    for label, group in label_groups(points, ids, labels_of, seed):
        if stop is not None and stop.is_set():
            break
        if any(k not in labels_of for k in group):  # a part already joined into an earlier group
            continue
        index = np.flatnonzero(np.isin(ids, group))
        found = _explaining(points[index], normals[index], points, pool, seed, spacing)
        if found is None:
            continue
        new = int(ids.max()) + 1
        ids[index] = new
        for k in group:
            labels_of.pop(k, None)
        labels_of[new] = label
        verified[new] = found
    return Regrouped(ids, labels_of, verified)


def _explaining(points: np.ndarray, normals: np.ndarray, around: np.ndarray, pool, seed: int,
                spacing: float) -> tuple[str, str] | None:
    """(family, code) of the lowest-CD executed program that explains ``points``, its surface lying on them
    or on the rest of the object (``around``: a body's face behind its drawers)."""
    rng = np.random.default_rng(seed)
    proposals = [fallback_box(points)]
    for propose in PRIMITIVE_PROPOSERS.values():
        proposals += propose(points, normals, rng)
    whole = whole_revolution(points, normals, pool, seed, spacing)
    codes = [(p.family, p.code) for p in proposals] + ([("revolution", whole.code)] if whole is not None else [])
    runs = Scorer(points, pool, seed=seed).run([code for _, code in codes])
    ranked = sorted((i for i, s in enumerate(runs) if s.mesh is not None), key=lambda i: runs[i].cd)
    for i in ranked[:CHECKED]:
        if explained_by(runs[i].mesh, points, spacing, seed, around, GROUP_SHARE) is not None:
            return codes[i]
    return None
