"""Input-to-reconstruction comparison for the overlay: per-point surface distance and per-part Chamfer (no Qt).

Measuring every point exactly against every part costs seconds, so each point is measured only against
the parts owning one of its nearest surface samples, and belongs to the closest of those.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.metrics import chamfer_distance, point_to_mesh_distance, surface_area
from inference.pointcloud import sample_surface


@dataclass(frozen=True)
class Comparison:
    distances: np.ndarray  # (N,) distance of each input point to the reconstructed surface
    nearest: list[str]  # the part whose surface that is, per point
    chamfer: dict[str, float]  # per part: Chamfer distance between it and the input points nearest to it


def compare(points: np.ndarray, parts: dict[str, tuple[np.ndarray, np.ndarray]], samples: int = 60000,
            candidates: int = 8, seed: int = 0) -> Comparison:
    """Distances from ``points`` to the parts, the nearest part per point, and per-part Chamfer distances."""
    areas = {n: surface_area(v, f) for n, (v, f) in parts.items() if len(f)}
    names = [n for n, a in areas.items() if a > 0]
    if not names:
        raise ValueError("compare(): no part with surface area to compare against")
    points = np.asarray(points, dtype=np.float32)
    total = sum(areas[n] for n in names)
    surfaces = {n: sample_surface(*parts[n], n=max(64, int(samples * areas[n] / total)), seed=seed,
                                  normals=False)[0] for n in names}
    labels = np.concatenate([np.full(len(surfaces[n]), i) for i, n in enumerate(names)])
    tree = cKDTree(np.concatenate([surfaces[n] for n in names]))
    _, index = tree.query(points, k=min(candidates, len(labels)))
    near_labels = labels[index.reshape(len(points), -1)]
    distances = np.full(len(points), np.inf)
    assigned = np.zeros(len(points), dtype=np.int64)
    for i, name in enumerate(names):
        rows = np.flatnonzero((near_labels == i).any(axis=1))
        if len(rows) == 0:
            continue
        d = point_to_mesh_distance(points[rows], *parts[name])
        better = d < distances[rows]
        distances[rows[better]] = d[better]
        assigned[rows[better]] = i
    chamfer = {name: chamfer_distance(points[assigned == i], surfaces[name])
               for i, name in enumerate(names) if np.any(assigned == i)}
    return Comparison(distances.astype(np.float32), [names[i] for i in assigned], chamfer)
