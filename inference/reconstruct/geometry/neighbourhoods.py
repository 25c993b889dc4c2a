"""A point cloud's neighbourhoods: its median spacing, and its connected sets (points linked when they lie
closer than a distance, mostly a few spacings)."""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree


def linked_sets(points: np.ndarray, link: float) -> list[np.ndarray]:
    """Index arrays (ascending) of the connected sets of ``points`` whose links are shorter than ``link``,
    in the order of their labels (the set of point 0 first)."""
    n = len(points)
    if n == 0:
        return []
    pairs = cKDTree(points).query_pairs(link, output_type="ndarray").reshape(-1, 2)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    count, labels = connected_components(graph, directed=False)
    order = np.argsort(labels, kind="stable")
    return np.split(order, np.cumsum(np.bincount(labels, minlength=count))[:-1])


def median_spacing(points: np.ndarray, tree: cKDTree | None = None) -> float:
    """The median distance from each of ``points`` to its nearest other point (``tree``: theirs, if built)."""
    tree = cKDTree(points) if tree is None else tree
    return float(np.median(tree.query(points, k=2)[0][:, 1]))
