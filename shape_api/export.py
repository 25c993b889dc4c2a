"""Write executed parts to mesh files: .glb (one named node per part), .obj, .stl, .ply.

A program's up axis is the one its header records (``shape_api.program.parse_frame``: Y for the published
scripts, or e.g. ``# up: z``); ``program_up`` passes it here. ``up`` is the file's up axis: the program's up axis
is turned onto it (a rotation, so handedness and face winding are kept; none when the two agree). GLB is always
Y-up (glTF's definition); OBJ, STL and PLY have no fixed convention: by default OBJ is Y-up and STL/PLY are Z-up,
as their common readers (DCC tools; slicers, CAD, MeshLab) expect. So a Y-up program's STL is turned +90° about X
and a Z-up program's STL is written as it is, while its GLB and OBJ are turned -90° about X. ``scale`` multiplies
STL/PLY coordinates (1000 writes metres as the millimetres slicers read). ``.blend`` files come from
``Executor.save_blend`` instead (Z-up, as Blender is).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path
from typing import Protocol

import numpy as np

from shape_api.atomic import atomic_path
from shape_api.program import PUBLISHED_UP, check_up
from shape_api.transform.rotations import up_turn

FORMATS = (".glb", ".obj", ".stl", ".ply")
UP_AXES = ("y", "z")
DEFAULT_UP = {".glb": "y", ".obj": "y", ".stl": "z", ".ply": "z", ".blend": "z"}  # each format's usual up axis
SCALABLE = (".stl", ".ply")
_UNSAFE = re.compile(r'[\\/:*?"<>|\x00-\x1f]')


class MeshPart(Protocol):
    vertices: np.ndarray  # (V,3) float32, world space
    faces: np.ndarray  # (F,3) int32 triangles


def check_options(path: str | Path, up: str | None = None, scale: float = 1.0) -> str:
    """The up axis an export of ``path`` gets (``up``, or the format's default); ValueError for a combination
    the format does not take: Z-up GLB (glTF is Y-up by definition), ``scale`` other than 1 outside STL/PLY."""
    suffix = Path(path).suffix.lower()
    axis = DEFAULT_UP.get(suffix, "y") if up is None else up
    if axis not in UP_AXES:
        raise ValueError(f"cannot write {path}: up axis must be 'y' or 'z', got {up!r}")
    if suffix == ".glb" and axis != "y":
        raise ValueError(f"cannot write {path}: glTF (.glb) is always Y-up")
    if not isinstance(scale, int | float) or isinstance(scale, bool) or not np.isfinite(scale) or scale <= 0:
        raise ValueError(f"cannot write {path}: scale must be a positive number, got {scale!r}")
    if scale != 1 and suffix not in SCALABLE:
        raise ValueError(f"cannot write {path}: scale applies to STL and PLY only")
    return axis


def file_turn(program_up: str, file_up: str) -> np.ndarray:
    """The rotation from a program's coordinates (up axis ``program_up``) to a file's (up axis ``file_up``)."""
    return up_turn(check_up(program_up), check_up(file_up))


def describe_up(program_up: str, file_up: str) -> str:
    """How an export turns the program: ``Z-up, as the program`` or ``Y-up, turned from the program's Z-up``."""
    axis = check_up(file_up).upper()
    if check_up(program_up) == check_up(file_up):
        return f"{axis}-up, as the program"
    return f"{axis}-up, turned from the program's {check_up(program_up).upper()}-up"


def export_parts(parts: Mapping[str, MeshPart], path: str | Path, merged: bool = True, up: str | None = None,
                 scale: float = 1.0, file_type: str | None = None, program_up: str = PUBLISHED_UP) -> list[Path]:
    """Write ``parts`` to ``path`` (format ``file_type``, e.g. "glb", or else its suffix) and return the files
    written.

    ``merged=True`` writes one file: a GLB or OBJ keeps one named node / object per part, STL and PLY
    hold the concatenated triangles. ``merged=False`` writes ``<stem>_<part>.<ext>`` per part, with
    characters that file systems reject in the part name replaced by ``_``. ``up`` (the file's), ``scale`` and
    ``program_up`` (the up axis of the program that made the parts): see the module docstring and ``check_options``.
    """
    import trimesh  # heavy import, needed only when writing

    path = Path(path)
    suffix = f".{file_type.lower()}" if file_type else path.suffix.lower()
    if suffix == ".blend":
        raise ValueError(f"export_parts(): cannot write {path}: .blend files come from Executor.save_blend()")
    if suffix not in FORMATS:
        raise ValueError(f"export_parts(): cannot write {path}: suffix must be one of {', '.join(FORMATS)}")
    try:
        axis = check_options(path.with_suffix(suffix), up, scale)
        turn = file_turn(program_up, axis) * scale
    except ValueError as exc:
        raise ValueError(f"export_parts(): {exc}") from None
    if not parts:
        raise ValueError(f"export_parts(): nothing to write to {path}: no parts")
    meshes = {name: _trimesh(trimesh, name, part, turn) for name, part in parts.items()}
    if not path.parent.is_dir():
        raise ValueError(f"export_parts(): cannot write {path}: folder {path.parent} does not exist")
    if merged:
        _write(trimesh, meshes, path, suffix)
        return [path]
    targets: dict[Path, str] = {}
    for name in meshes:
        target = path.with_name(f"{path.stem}_{_file_safe(name)}{path.suffix}")
        if target in targets:
            raise ValueError(f"export_parts(): parts {targets[target]!r} and {name!r} both map to file {target.name}")
        targets[target] = name
    for target, name in targets.items():
        _write(trimesh, {name: meshes[name]}, target, suffix)
    return list(targets)


def _trimesh(trimesh, name: str, part: MeshPart, turn: np.ndarray):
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
    return trimesh.Trimesh(vertices=vertices @ turn.T, faces=faces, process=False)


def _write(trimesh, meshes: dict, path: Path, suffix: str) -> None:
    if suffix in (".glb", ".obj"):
        scene = trimesh.Scene()
        for name, mesh in meshes.items():
            scene.add_geometry(mesh, node_name=name, geom_name=name)
        with atomic_path(path) as temp:
            scene.export(str(temp), file_type=suffix[1:])
    else:
        merged = trimesh.util.concatenate(list(meshes.values())) if len(meshes) > 1 else next(iter(meshes.values()))
        with atomic_path(path) as temp:
            merged.export(str(temp), file_type=suffix[1:])


def _file_safe(name: str) -> str:
    return _UNSAFE.sub("_", name).strip(" .") or "part"
