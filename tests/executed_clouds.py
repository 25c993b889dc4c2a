"""Programs run on a reconstruction pool, and the clouds the reconstruction tests sample from their merged mesh."""

from __future__ import annotations

import numpy as np

from inference.pointcloud import sample_surface
from inference.reconstruct.fit.scoring import run_mesh
from shape_api.program import HEADER


def executed_mesh(pool, code: str):
    """The merged mesh of ``code`` (API calls, the header added) run on ``pool``."""
    result = pool.map([HEADER + code])[0]
    assert result.ok, result.error
    return run_mesh(result.parts)


def executed_cloud(pool, code: str, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """``n`` area-uniform points and their normals (float64) on the mesh of ``code``."""
    mesh = executed_mesh(pool, code)
    points, normals = sample_surface(mesh.vertices, mesh.faces, n, seed=seed)
    return points.astype(np.float64), normals.astype(np.float64)
