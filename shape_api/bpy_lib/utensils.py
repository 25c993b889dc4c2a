"""Cutlery built from a grid sheet lofted through anchor rows: forks (slotted tip) and spoons (dented bowl)."""

from __future__ import annotations

from collections.abc import Sequence

import bmesh
import bpy
import numpy as np
from mathutils import Matrix, Vector

from ._args import count, fail, number, vector
from ._scene import bake_transform, new_object
from .geometry_math import quaternion
from .modifiers import solidify, subsurf

__all__ = ["create_fork", "create_spoon"]

SUBSURF_LEVELS = 1


def _anchors(func: str, x_anchors: Sequence, y_anchors: Sequence, z_anchors: Sequence) -> np.ndarray:
    """Anchor rows (K,3) as (x, half width, height), sorted along x."""
    cols = [vector(func, arg, v, len(x_anchors)) for arg, v in
            (("x_anchors", x_anchors), ("y_anchors", y_anchors), ("z_anchors", z_anchors))]
    rows = np.stack(cols, axis=1)
    if len(rows) < 2:
        raise fail(func, "x_anchors", x_anchors, "at least 2 anchors")
    if np.any(rows[:, 1] < 0):
        raise fail(func, "y_anchors", y_anchors, "non-negative half widths")
    rows = rows[np.argsort(rows[:, 0], kind="stable")]
    if np.any(np.diff(rows[:, 0]) <= 0):
        raise fail(func, "x_anchors", x_anchors, "distinct positions")
    return rows


def _insert_row(rows: np.ndarray, x: float) -> np.ndarray:
    """``rows`` with a row interpolated at ``x`` (inside the anchor span) unless one is there already."""
    if np.any(np.isclose(rows[:, 0], x)) or not rows[0, 0] < x < rows[-1, 0]:
        return rows
    new = [x, np.interp(x, rows[:, 0], rows[:, 1]), np.interp(x, rows[:, 0], rows[:, 2])]
    return np.vstack([rows, new])[np.argsort(np.append(rows[:, 0], x), kind="stable")]


def _sheet(rows: np.ndarray, columns: int) -> tuple[bmesh.types.BMesh, list[list[bmesh.types.BMVert]]]:
    """A quad sheet with one vertex row per anchor row and ``columns`` faces across the width."""
    bm = bmesh.new()
    across = np.linspace(-1.0, 1.0, columns + 1)
    grid = [[bm.verts.new((x, half * s, z)) for s in across] for x, half, z in rows]
    for i in range(len(grid) - 1):
        for j in range(columns):
            bm.faces.new((grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]))
    return bm, grid


def _finish(func: str, name: str, bm: bmesh.types.BMesh, thickness: float, location, rotation,
            scale) -> bpy.types.Object:
    mesh = bpy.data.meshes.new(name)
    bm.to_mesh(mesh)
    bm.free()
    obj = new_object(name, mesh)
    solidify(obj.name, thickness)
    subsurf(obj.name, SUBSURF_LEVELS)
    co = np.array([v.co[:] for v in obj.data.vertices])
    centre = (co.min(axis=0) + co.max(axis=0)) / 2
    obj.data.transform(Matrix.Translation(Vector(-centre)))
    obj.matrix_world = Matrix.LocRotScale(Vector(vector(func, "location", location, 3)),
                                          quaternion(func, "rotation", rotation),
                                          Vector(vector(func, "scale", scale, 3)))
    bake_transform(obj)
    return obj


def create_fork(name: str, x_tip: float, thickness: float, n_cuts: int, x_anchors: Sequence[float],
                y_anchors: Sequence[float], z_anchors: Sequence[float], location=(0, 0, 0), rotation=(0, 0, 0, 0),
                scale=(1, 1, 1)) -> bpy.types.Object:
    """A fork: a sheet through the anchors (x, half width y, height z) whose part beyond ``x_tip`` is cut
    into ``n_cuts`` slots (n_cuts + 1 tines), solidified, subdivided, centred on its bounding box, then
    scaled, turned (wxyz; all-zero is 180° about X) and moved, all baked.
    """
    func = "create_fork"
    rows = _anchors(func, x_anchors, y_anchors, z_anchors)
    n_cuts = count(func, "n_cuts", n_cuts, minimum=1)
    x_tip = number(func, "x_tip", x_tip)
    if not rows[0, 0] <= x_tip < rows[-1, 0]:
        raise fail(func, "x_tip", x_tip, f"within the anchors [{rows[0, 0]}, {rows[-1, 0]})")
    rows = _insert_row(rows, x_tip)
    bm, _ = _sheet(rows, 2 * n_cuts + 1)
    columns = 2 * n_cuts + 1
    slots = [f for k, f in enumerate(bm.faces) if k % columns % 2 == 1 and f.calc_center_median().x > x_tip]
    bmesh.ops.delete(bm, geom=slots, context="FACES")
    return _finish(func, name, bm, number(func, "thickness", thickness), location, rotation, scale)


def create_spoon(name: str, z_depth: float, thickness: float, x_anchors: Sequence[float], y_anchors: Sequence[float],
                 z_anchors: Sequence[float], location=(0, 0, 0), rotation=(0, 0, 0, 0),
                 scale=(1, 1, 1)) -> bpy.types.Object:
    """A spoon: a sheet through the anchors (x, half width y, height z) whose middle vertex line is lowered
    by ``z_depth`` between the end rows (the bowl), solidified, subdivided, centred on its bounding box,
    then scaled, turned (wxyz; all-zero is 180° about X) and moved, all baked.
    """
    func = "create_spoon"
    rows = _anchors(func, x_anchors, y_anchors, z_anchors)
    depth = number(func, "z_depth", z_depth)
    bm, grid = _sheet(rows, 4)
    for row in grid[1:-1]:
        row[2].co.z -= depth
    return _finish(func, name, bm, number(func, "thickness", thickness), location, rotation, scale)
