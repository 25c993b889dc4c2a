"""The engine's one normal estimate for a cloud that comes without normals."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

NORMAL_NEIGHBOURS = 16


def estimate_normals(points: np.ndarray, k: int = NORMAL_NEIGHBOURS) -> np.ndarray:
    """Unit normals from the PCA of each point's k neighbours, turned away from the neighbourhood's centre
    (a wider one, so both faces of a thin plate point outwards) or else from the cloud's centre."""
    k = min(k, len(points))
    tree = cKDTree(points)
    _, near = tree.query(points, k=k)
    nbrs = points[near]
    centred = nbrs - nbrs.mean(axis=1, keepdims=True)
    cov = np.einsum("nki,nkj->nij", centred, centred)
    _, vecs = np.linalg.eigh(cov)
    normals = vecs[:, :, 0]
    _, wide = tree.query(points, k=min(4 * k, len(points)))
    away = points - points[wide].mean(axis=1)
    scale = np.linalg.norm(away, axis=1)
    fallback = points - points.mean(axis=0)
    use_wide = scale > 1e-3 * np.ptp(points, axis=0).max()
    direction = np.where(use_wide[:, None], away, fallback)
    flip = np.einsum("ij,ij->i", normals, direction) < 0
    normals[flip] *= -1
    return normals
