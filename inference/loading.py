"""The one reader of a reconstruction's input, called by the CLI, the studio and the evaluation alike.

Points, normals, a part id per point and the units, from any file :mod:`inference.pointcloud` reads. A mesh
with several pieces (the named nodes of a scene, else the connected pieces of one mesh) is sampled piece by
piece and each point's part id names its piece: a *proposal* of parts that the engine verifies like any
split of its own (``reconstruct(part_ids=...)``), never a decomposition it must keep.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from inference.metrics import surface_area
from inference.pointcloud import is_mesh_file, load_mesh, load_points, sample_surface, unreadable_mesh

INPUT_POINTS = 16384  # points sampled from a mesh (the engine's working cloud holds as many)
MAX_PIECES = 64  # a mesh with more pieces (triangle soup, a scan's fragments) proposes no parts
METRE_SUFFIXES = frozenset({".glb", ".gltf"})  # glTF's coordinates are metres by its specification


@dataclass
class LoadedInput:
    """``points`` (N,3); ``normals`` (N,3) when the file has them (meshes always); ``part_ids`` (N,) the mesh
    piece each point was sampled on (None for point files and one-piece meshes); ``units`` 'm' where the format
    fixes them, else None (the file's own numbers, whatever they measure)."""

    points: np.ndarray
    normals: np.ndarray | None
    part_ids: np.ndarray | None
    units: str | None


def load_input(path: str | Path, n: int = INPUT_POINTS, seed: int = 0) -> LoadedInput:
    """Every point of a point file (the engine subsamples), or ``n`` points sampled from a mesh with face
    normals: area-uniformly, or, for a mesh of 2..MAX_PIECES pieces, piece by piece in proportion to area."""
    path = Path(path)
    units = "m" if path.suffix.lower() in METRE_SUFFIXES else None
    if not is_mesh_file(path):
        cloud = load_points(path, n=None, seed=seed)
        return LoadedInput(cloud.points, cloud.normals, None, units)
    pieces = [(v, f) for v, f in _pieces(path) if surface_area(v, f) > 0]
    if not 2 <= len(pieces) <= MAX_PIECES:
        cloud = load_points(path, n=n, seed=seed)
        return LoadedInput(cloud.points, cloud.normals, None, units)
    areas = np.array([surface_area(v, f) for v, f in pieces])
    counts = np.maximum(np.floor(n * areas / areas.sum()).astype(int), 1)
    counts[int(np.argmax(areas))] += n - counts.sum()
    points, normals, ids = [], [], []
    for k, ((v, f), count) in enumerate(zip(pieces, counts, strict=True)):
        p, nrm = sample_surface(v, f, int(count), seed=seed + k)
        points.append(p)
        normals.append(nrm)
        ids.append(np.full(len(p), k))
    return LoadedInput(np.concatenate(points), np.concatenate(normals), np.concatenate(ids), units)


def _pieces(path: Path) -> list[tuple[np.ndarray, np.ndarray]]:
    """(vertices, faces) per node of a mesh scene (node transforms applied), or per connected piece of a
    single mesh when it has 2..MAX_PIECES of them."""
    import trimesh  # heavy import, only needed for mesh formats

    try:
        loaded = trimesh.load(str(path), process=False)
    except Exception as exc:  # trimesh raises many types for malformed files
        load_mesh(path)  # raises the mesh reader's own words where it has them (an empty file, ...)
        raise unreadable_mesh(path, exc) from None
    if isinstance(loaded, trimesh.Scene):
        meshes = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh) and len(g.faces)]
    else:
        meshes = [loaded] if isinstance(loaded, trimesh.Trimesh) and len(loaded.faces) else []
    if len(meshes) == 1:
        split = meshes[0].split(only_watertight=False)
        if 1 < len(split) <= MAX_PIECES:
            meshes = list(split)
    return [(np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64)) for m in meshes]
