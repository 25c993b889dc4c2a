"""Measuring scene objects in the in-process Blender for the bpy_lib operation tests (trimesh views, boxes)."""

from __future__ import annotations

import bpy
import numpy as np
import trimesh

from shape_api.bpy_lib._scene import mesh_arrays


def mesh(name: str) -> trimesh.Trimesh:
    """World-space triangle mesh of the named MESH object (asserting it exists and is a mesh)."""
    obj = bpy.data.objects[name]
    assert obj.type == "MESH", f"{name} is a {obj.type}"
    v, f = mesh_arrays(obj)
    return trimesh.Trimesh(v.astype(float), f, process=False)


def welded(name: str) -> trimesh.Trimesh:
    """Like :func:`mesh` with coincident vertices merged, for closedness checks."""
    m = mesh(name)
    m.merge_vertices()
    return m


def bounds(name: str) -> np.ndarray:
    """World bounding box [[min xyz], [max xyz]] of the named mesh."""
    return mesh(name).bounds


def names() -> set[str]:
    return {o.name for o in bpy.data.objects}


def counts(name: str) -> tuple[int, int]:
    """(vertices, polygons) of the named mesh's data."""
    data = bpy.data.objects[name].data
    return len(data.vertices), len(data.polygons)
