"""Part instances from per-point labels and predicted part centres: density clustering of the shifted points."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from inference.part_order import part_order


@dataclass(frozen=True)
class ClusterParams:
    """Shifted points closer than ``radius`` (object side 1) join; a point with at least ``core`` neighbours
    seeds a cluster; clusters with fewer than ``min_points`` points are absorbed by their nearest neighbour.
    With ``adjacency`` > 0, only points also closer than ``adjacency`` in the input join (region growing over
    the surface, split where the predicted centres disagree). ``per_label``: cluster each predicted label
    apart; otherwise cluster all points together and give each part its most probable label."""

    radius: float = 0.03
    core: int = 4
    min_points: int = 4
    adjacency: float = 0.0
    per_label: bool = True

    def to_dict(self) -> dict:
        return asdict(self)


def _pairs(points: np.ndarray, shifted: np.ndarray, params: ClusterParams) -> np.ndarray:
    if params.adjacency <= 0:
        return cKDTree(shifted).query_pairs(params.radius, output_type="ndarray")
    pairs = cKDTree(points).query_pairs(params.adjacency, output_type="ndarray")
    return pairs[np.linalg.norm(shifted[pairs[:, 0]] - shifted[pairs[:, 1]], axis=1) < params.radius]


def _components(points: np.ndarray, shifted: np.ndarray, params: ClusterParams) -> np.ndarray:
    """Cluster index per point of one semantic class."""
    n = len(shifted)
    pairs = _pairs(points, shifted, params).reshape(-1, 2)
    degree = np.bincount(pairs.reshape(-1), minlength=n)
    core = degree >= params.core
    if not core.any():
        return np.zeros(n, np.int64)
    both = pairs[core[pairs[:, 0]] & core[pairs[:, 1]]]
    graph = coo_matrix((np.ones(len(both)), (both[:, 0], both[:, 1])), shape=(n, n))
    _, comp = connected_components(graph, directed=False)
    out = np.full(n, -1, np.int64)
    out[core] = comp[core]
    core_idx = np.flatnonzero(core)
    rest = np.flatnonzero(~core)
    if len(rest):
        _, near = cKDTree(shifted[core_idx]).query(shifted[rest])
        out[rest] = out[core_idx[near]]
    _, out = np.unique(out, return_inverse=True)
    return out


def _absorb_small(points: np.ndarray, ids: np.ndarray, min_points: int) -> np.ndarray:
    counts = np.bincount(ids)
    small = counts[ids] < min_points
    if small.all() or not small.any():
        return ids
    _, near = cKDTree(points[~small]).query(points[small])
    ids = ids.copy()
    ids[small] = ids[~small][near]
    return ids


def cluster(points: np.ndarray, offsets: np.ndarray, probabilities: np.ndarray,
            params: ClusterParams) -> tuple[np.ndarray, np.ndarray]:
    """``(part_ids, part_label)``: part index per point (parts in the paper's part order) and the label index
    of each part, from (N, 3) points, predicted (N, 3) offsets to the part centre and (N, L) label
    probabilities."""
    shifted = points + offsets
    semantic = probabilities.argmax(1) if params.per_label else np.zeros(len(points), np.int64)
    ids = np.zeros(len(points), np.int64)
    n_parts = 0
    for c in np.unique(semantic):
        mask = semantic == c
        comp = _components(points[mask], shifted[mask], params)
        ids[mask] = comp + n_parts
        n_parts += int(comp.max()) + 1
    ids = _absorb_small(points, ids, params.min_points)
    present, ids = np.unique(ids, return_inverse=True)
    votes = np.zeros((len(present), probabilities.shape[1]))
    np.add.at(votes, ids, probabilities)
    order = part_order([points[ids == k] for k in range(len(present))])
    remap = np.empty(len(present), np.int64)
    remap[order] = np.arange(len(order))
    return remap[ids], votes[order].argmax(1)
