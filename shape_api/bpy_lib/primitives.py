"""Mesh primitives with Blender's default sizes (create_primitive) and the frustum create_trapezoid_body."""

from __future__ import annotations

import math

import bmesh
import bpy
import numpy as np
from mathutils import Matrix, Vector

from ._args import count, fail, vector
from ._scene import bake_transform, new_object
from .geometry_math import rotation_matrix

__all__ = ["create_primitive", "create_trapezoid_body"]

PRIMITIVES = ("cube", "cylinder", "cone", "uv_sphere", "torus", "grid")
ROTATION_MODES = ("QUATERNION", "XYZ", "MATRIX")
DEFAULT_SEGMENTS = 32
GRID_CUTS = 10


def _unit_mesh(kind: str, segments: int, x_cuts: int, y_cuts: int, name: str) -> bpy.types.Mesh:
    """The default Blender primitive mesh of ``kind``, centred on the origin."""
    bm = bmesh.new()
    try:
        if kind == "cube":
            bmesh.ops.create_cube(bm, size=2.0)
        elif kind in ("cylinder", "cone"):
            bmesh.ops.create_cone(bm, cap_ends=True, cap_tris=False, segments=segments, radius1=1.0,
                                  radius2=1.0 if kind == "cylinder" else 0.0, depth=2.0)
        elif kind == "uv_sphere":
            bmesh.ops.create_uvsphere(bm, u_segments=segments, v_segments=max(3, segments // 2), radius=1.0)
        elif kind == "torus":
            _torus(bm, 1.0, 0.25, 48, 12)
        else:
            bmesh.ops.create_grid(bm, x_segments=x_cuts, y_segments=y_cuts, size=1.0)
        mesh = bpy.data.meshes.new(name)
        bm.to_mesh(mesh)
        return mesh
    finally:
        bm.free()


def _torus(bm: bmesh.types.BMesh, major: float, minor: float, major_segments: int, minor_segments: int) -> None:
    """Blender's default torus layout: rings of ``minor_segments`` vertices around Z, quads between rings."""
    rows = []
    for i in range(major_segments):
        turn = Matrix.Rotation(2 * math.pi * i / major_segments, 3, "Z")
        rows.append([bm.verts.new(turn @ Vector((major + minor * math.cos(a), 0.0, minor * math.sin(a))))
                     for a in 2 * math.pi * np.arange(minor_segments) / minor_segments])
    for i in range(major_segments):
        ring, nxt = rows[i], rows[(i + 1) % major_segments]
        for j in range(minor_segments):
            k = (j + 1) % minor_segments
            bm.faces.new((ring[j], nxt[j], nxt[k], ring[k]))


def _set_rotation(func: str, obj: bpy.types.Object, rotation: object, mode: str) -> None:
    if mode == "QUATERNION":
        obj.rotation_mode = "QUATERNION"
        obj.rotation_quaternion = rotation_matrix(func, "rotation", rotation, mode).to_quaternion()
    elif mode == "XYZ":
        obj.rotation_mode = "XYZ"
        obj.rotation_euler = (vector(func, "rotation", rotation, 3) * math.pi).tolist()
    else:
        matrix = rotation_matrix(func, "rotation", rotation, mode)
        obj.rotation_mode = "QUATERNION"
        obj.rotation_quaternion = matrix.to_quaternion()


def create_primitive(name, primitive_type="cube", location=None, scale=None, rotation=None,
                     rotation_mode="QUATERNION", apply=False, x_subdivisions=None, y_subdivisions=None,
                     use_minimum_face=True, average_edge_length=None, resolution=None):
    """A default Blender primitive (cube edge 2, cylinder/cone r 1 h 2 with 32 sides, sphere 32x16, torus 1/0.25,
    grid 2x2) whose object carries ``location``, ``scale`` (half-extents) and ``rotation``; baked if ``apply``.

    ``rotation`` is a wxyz quaternion, π-unit XYZ Euler angles or 9 row-major matrix values per ``rotation_mode``.
    An unknown ``primitive_type`` raises UnboundLocalError, like the reference.
    """
    func = "create_primitive"
    if primitive_type not in PRIMITIVES:
        raise UnboundLocalError(f"{func}(): unknown primitive_type {primitive_type!r}; expected one of "
                                + ", ".join(repr(p) for p in PRIMITIVES))
    if rotation_mode not in ROTATION_MODES:
        raise fail(func, "rotation_mode", rotation_mode, "one of " + ", ".join(repr(m) for m in ROTATION_MODES))
    segments = DEFAULT_SEGMENTS
    if not use_minimum_face and resolution:
        segments = DEFAULT_SEGMENTS if resolution is None else count(func, "resolution", resolution, 3)
    x_cuts = GRID_CUTS if x_subdivisions is None else count(func, "x_subdivisions", x_subdivisions, 1)
    y_cuts = GRID_CUTS if y_subdivisions is None else count(func, "y_subdivisions", y_subdivisions, 1)
    mesh = _unit_mesh(primitive_type, segments, x_cuts, y_cuts, name)
    return _place(func, new_object(name, mesh), location, scale, rotation, rotation_mode, apply)


def create_trapezoid_body(name="trapezoid_body", size=[1, 1, 0.5, 0.5, 1], location=None, rotation=None,  # noqa: B006
                          rotation_mode="QUATERNION", apply=False):
    """An 8-vertex frustum along X: ``size`` = [top Y, top Z, bottom Y, bottom Z, height] (full extents).

    The top face lies at x = +height/2, the bottom at x = -height/2.
    """
    func = "create_trapezoid_body"
    top_y, top_z, bottom_y, bottom_z, height = vector(func, "size", size, 5)
    if min(top_y, top_z, bottom_y, bottom_z, height) < 0 or height == 0:
        raise fail(func, "size", size, "non-negative extents with a positive height")
    if rotation_mode not in ROTATION_MODES:
        raise fail(func, "rotation_mode", rotation_mode, "one of " + ", ".join(repr(m) for m in ROTATION_MODES))
    verts = []
    for x, hy, hz in ((-height / 2, bottom_y / 2, bottom_z / 2), (height / 2, top_y / 2, top_z / 2)):
        verts += [(x, -hy, -hz), (x, hy, -hz), (x, hy, hz), (x, -hy, hz)]
    faces = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(verts, [], faces)
    mesh.validate()
    return _place(func, new_object(name, mesh), location, None, rotation, rotation_mode, apply)


def _place(func: str, obj: bpy.types.Object, location, scale, rotation, rotation_mode: str,
           apply: bool) -> bpy.types.Object:
    """Set the truthy transform arguments on ``obj`` (kept live unless ``apply`` bakes them)."""
    if location is not None and len(location):
        obj.location = vector(func, "location", location, 3).tolist()
    if scale is not None and len(scale):
        obj.scale = vector(func, "scale", scale, 3).tolist()
    if rotation is not None and len(rotation):
        _set_rotation(func, obj, rotation, rotation_mode)
    if apply:
        bake_transform(obj)
    return obj
