"""Adjacent parts of one label that one executed revolution explains become one part.

The primitive-driven merge cuts a thin shell of revolution (a lamp's shade) into patches, since no closed
primitive explains a patch pair; each patch then comes back as an open strip. Here each connected set of two
or more parts that share a semantic label is handed to the whole-object revolution test (``whole.py``: its
revolved core, the executed revolution explaining EXPLAINED_SHARE of the points and lying on them); when it
passes, the points it explains form one part whose program is that verified revolution (one closed wall), and
what it leaves stays with the parts it came from. The label only proposes the group; the execution decides.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.linked import linked_sets
from inference.reconstruct.whole import whole_revolution

GROUP_POINTS = 3000  # points of a label's parts linked to find its connected sets
LINK = 4.0  # link distance, in spacings of those points
TOUCH = 5  # points of a part a connected set must hold for the part to belong to the group
MIN_LEFT = 60  # a part keeps the points the revolution leaves when it has this many, else they join it


@dataclass
class Regrouped:
    ids: np.ndarray  # a part id per point
    labels_of: dict[int, str]  # the semantic label of the ids that have one
    verified: dict[int, str]  # id -> the executed revolution that explains it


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
        spacing = float(np.median(cKDTree(sub).query(sub, k=2)[0][:, 1]))
        for members in linked_sets(sub, LINK * spacing):
            counts = np.bincount(ids[index[members]], minlength=int(ids.max()) + 1)
            group = [k for k in parts if counts[k] >= TOUCH]
            if len(group) >= 2:
                out.append((label, group))
    return out


def revolved_groups(points: np.ndarray, normals: np.ndarray, ids: np.ndarray, labels_of: dict[int, str],
                    pool, seed: int, spacing: float) -> Regrouped:
    """``ids`` with each label group that one executed revolution explains joined into one new part."""
    ids = ids.copy()
    labels_of = dict(labels_of)
    verified: dict[int, str] = {}
    for label, group in label_groups(points, ids, labels_of, seed):
        index = np.flatnonzero(np.isin(ids, group))
        whole = whole_revolution(points[index], normals[index], pool, seed, spacing)
        if whole is None:
            continue
        new = int(ids.max()) + 1
        ids[index[whole.index]] = new
        for k in group:  # what the revolution leaves of a part stays with it, unless too few to be a part
            left = np.flatnonzero(ids == k)
            if len(left) < MIN_LEFT:
                ids[left] = new
                labels_of.pop(k, None)
        labels_of[new] = label
        verified[new] = whole.code
    return Regrouped(ids, labels_of, verified)
