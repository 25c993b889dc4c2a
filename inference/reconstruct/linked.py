"""Connected sets of a point cloud: points linked when they lie closer than a distance."""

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
