"""Reconstruction input from a file: points, normals and, for meshes, a starting part id per point.

A mesh with several named nodes (GLB, glTF, OBJ groups) gives one part id per node; a single mesh with
separate connected pieces one per piece (up to MAX_HINT_PARTS). Point files carry no part ids.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from inference.metrics import surface_area
from inference.pointcloud import PointCloudError, is_mesh_file, load_points, sample_surface
from inference.reconstruct.inputs.cloud import MAX_POINTS

MAX_HINT_PARTS = 64


@dataclass
class LoadedInput:
    points: np.ndarray
    normals: np.ndarray | None
    part_ids: np.ndarray | None


def _pieces(path: Path) -> list[tuple[np.ndarray, np.ndarray]]:
    """(vertices, faces) per node of a mesh scene, or per connected piece of a single mesh."""
    import trimesh

    try:
        loaded = trimesh.load(str(path), process=False)
    except Exception as exc:  # trimesh raises many types for malformed files
        raise PointCloudError(f"{path}: not a readable mesh ({exc})") from None
    if isinstance(loaded, trimesh.Scene):
        meshes = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh) and len(g.faces)]
    elif isinstance(loaded, trimesh.Trimesh):
        meshes = [loaded]
    else:
        meshes = []
    if len(meshes) == 1:
        split = meshes[0].split(only_watertight=False)
        if 1 < len(split) <= MAX_HINT_PARTS:
            meshes = list(split)
    return [(np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64)) for m in meshes]


def load_input(path: str | Path, n: int = MAX_POINTS, seed: int = 0) -> LoadedInput:
    """Points (meshes sampled to ``n`` with normals), normals when known, part ids when the mesh has pieces."""
    path = Path(path)
    if not is_mesh_file(path):
        cloud = load_points(path, n=None, seed=seed)
        return LoadedInput(cloud.points, cloud.normals, None)
    pieces = [p for p in _pieces(path) if surface_area(*p) > 0]
    if len(pieces) < 2 or len(pieces) > MAX_HINT_PARTS:
        cloud = load_points(path, n=n, seed=seed)
        return LoadedInput(cloud.points, cloud.normals, None)
    areas = np.array([surface_area(v, f) for v, f in pieces])
    counts = np.maximum(np.floor(n * areas / areas.sum()).astype(int), 1)
    counts[int(np.argmax(areas))] += n - counts.sum()
    points, normals, ids = [], [], []
    for k, ((v, f), count) in enumerate(zip(pieces, counts, strict=True)):
        if count < 1:
            continue
        p, nrm = sample_surface(v, f, int(count), seed=seed + k)
        points.append(p)
        normals.append(nrm)
        ids.append(np.full(len(p), k))
    return LoadedInput(np.concatenate(points), np.concatenate(normals), np.concatenate(ids))
