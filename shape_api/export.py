"""Write executed parts to mesh files: .glb (one named node per part), .obj, .stl, .ply.

Coordinates are written as they are: MeshCoder scripts are already Y-up, which is glTF's convention, so
no axis conversion happens here. ``.blend`` files come from ``Executor.save_blend`` instead.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path
from typing import Protocol

import numpy as np

FORMATS = (".glb", ".obj", ".stl", ".ply")
_UNSAFE = re.compile(r'[\\/:*?"<>|\x00-\x1f]')


class MeshPart(Protocol):
    vertices: np.ndarray  # (V,3) float32, world space
    faces: np.ndarray  # (F,3) int32 triangles


def export_parts(parts: Mapping[str, MeshPart], path: str | Path, merged: bool = True) -> list[Path]:
    """Write ``parts`` to ``path`` (format from its suffix) and return the files written.

    ``merged=True`` writes one file: a GLB or OBJ keeps one named node / object per part, STL and PLY
    hold the concatenated triangles. ``merged=False`` writes ``<stem>_<part>.<ext>`` per part, with
    characters that file systems reject in the part name replaced by ``_``.
    """
    import trimesh  # heavy import, needed only when writing

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".blend":
        raise ValueError(f"export_parts(): cannot write {path}: .blend files come from Executor.save_blend()")
    if suffix not in FORMATS:
        raise ValueError(f"export_parts(): cannot write {path}: suffix must be one of {', '.join(FORMATS)}")
    if not parts:
        raise ValueError(f"export_parts(): nothing to write to {path}: no parts")
    meshes = {name: _trimesh(trimesh, name, part) for name, part in parts.items()}
    if not path.parent.is_dir():
        raise ValueError(f"export_parts(): cannot write {path}: folder {path.parent} does not exist")
    if merged:
        _write(trimesh, meshes, path)
        return [path]
    targets: dict[Path, str] = {}
    for name in meshes:
        target = path.with_name(f"{path.stem}_{_file_safe(name)}{path.suffix}")
        if target in targets:
            raise ValueError(f"export_parts(): parts {targets[target]!r} and {name!r} both map to file {target.name}")
        targets[target] = name
    for target, name in targets.items():
        _write(trimesh, {name: meshes[name]}, target)
    return list(targets)


def _trimesh(trimesh, name: str, part: MeshPart):
    vertices = np.asarray(part.vertices, dtype=np.float64)
    faces = np.asarray(part.faces, dtype=np.int64)
    if vertices.ndim != 2 or vertices.shape[1] != 3:
        raise ValueError(f"export_parts(): part {name!r} has vertices of shape {vertices.shape}, not (V,3)")
    if faces.size == 0:
        faces = faces.reshape(0, 3)
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise ValueError(f"export_parts(): part {name!r} has faces of shape {faces.shape}, not (F,3)")
    if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
        raise ValueError(f"export_parts(): part {name!r} has face indices outside 0..{len(vertices) - 1}")
    return trimesh.Trimesh(vertices=vertices, faces=faces, process=False)


def _write(trimesh, meshes: dict, path: Path) -> None:
    suffix = path.suffix.lower()
    if suffix in (".glb", ".obj"):
        scene = trimesh.Scene()
        for name, mesh in meshes.items():
            scene.add_geometry(mesh, node_name=name, geom_name=name)
        scene.export(str(path), file_type=suffix[1:])
    else:
        merged = trimesh.util.concatenate(list(meshes.values())) if len(meshes) > 1 else next(iter(meshes.values()))
        merged.export(str(path), file_type=suffix[1:])


def _file_safe(name: str) -> str:
    return _UNSAFE.sub("_", name).strip(" .") or "part"
