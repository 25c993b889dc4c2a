"""Input-to-reconstruction comparison for the overlay: per-point surface distance and per-part Chamfer (no Qt)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from inference.metrics import chamfer_distance, point_to_mesh_distance
from inference.pointcloud import sample_surface


@dataclass(frozen=True)
class Comparison:
    distances: np.ndarray  # (N,) distance of each input point to the nearest part surface
    nearest: list[str]  # the part each input point is nearest to (one name per point)
    chamfer: dict[str, float]  # per part: Chamfer distance between it and the input points nearest to it


def compare(points: np.ndarray, parts: dict[str, tuple[np.ndarray, np.ndarray]], samples: int = 2048,
            seed: int = 0) -> Comparison:
    """Assign each input point to its nearest part, then score every part against its own points."""
    names = [n for n, (_, f) in parts.items() if len(f)]
    if not names:
        raise ValueError("compare(): no part with faces to compare against")
    points = np.asarray(points, dtype=np.float32)
    per_part = np.stack([point_to_mesh_distance(points, *parts[n]) for n in names])
    nearest_index = per_part.argmin(axis=0)
    distances = per_part[nearest_index, np.arange(len(points))]
    chamfer: dict[str, float] = {}
    for i, name in enumerate(names):
        own = points[nearest_index == i]
        if len(own) == 0:
            continue
        try:
            surface, _ = sample_surface(*parts[name], n=samples, seed=seed, normals=False)
        except ValueError:
            continue  # a part without area has nothing to sample
        chamfer[name] = chamfer_distance(own, surface)
    return Comparison(distances.astype(np.float32), [names[i] for i in nearest_index], chamfer)
