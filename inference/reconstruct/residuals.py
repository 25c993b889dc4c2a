"""The points a part's program leaves unexplained: connected sets of them far from its surface, each big
enough to pay for a part of its own (a stub of a neighbouring part that came along in the decomposition)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from inference.pointcloud import sample_surface
from inference.reconstruct.geometry.neighbourhoods import linked_sets

# A part's points farther than RESIDUAL_FAR spacings from its program's surface, in connected sets of at least
# RESIDUAL_MIN points (and RESIDUAL_SHARE of the part), become parts of their own (the engine takes at most
# MAX_EXTRA_PARTS).
RESIDUAL_FAR = 4.0
RESIDUAL_MIN = 60
RESIDUAL_SHARE = 0.03
RESIDUAL_LINK = 4.0
RESIDUAL_SAMPLES = 8192


def unexplained(points: np.ndarray, index: np.ndarray, mesh, spacing: float, seed: int) -> list[np.ndarray]:
    """Connected sets of a part's points that its program leaves far from its surface, each big enough to
    pay for a part of its own (a stub of a neighbouring part that came along in the decomposition)."""
    samples, _ = sample_surface(mesh.vertices, mesh.faces, RESIDUAL_SAMPLES, seed=seed, normals=False)
    dist, _ = cKDTree(samples).query(points[index])
    far = index[dist > RESIDUAL_FAR * spacing]
    if len(far) < max(RESIDUAL_MIN, RESIDUAL_SHARE * len(index)) or len(index) - len(far) < RESIDUAL_MIN:
        return []
    return connected_sets(points, far, spacing)


def connected_sets(points: np.ndarray, index: np.ndarray, spacing: float) -> list[np.ndarray]:
    """The connected sets (points within RESIDUAL_LINK spacings) of ``index`` with RESIDUAL_MIN points or more."""
    return [index[s] for s in linked_sets(points[index], RESIDUAL_LINK * spacing) if len(s) >= RESIDUAL_MIN]
