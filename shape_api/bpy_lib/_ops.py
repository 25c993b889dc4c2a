"""Helpers shared by the mesh-operation families: name batches, meshes on demand, polylines, caps, edit mode."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager

import bmesh
import bpy
import numpy as np
from mathutils import Matrix

from ._args import fail
from ._scene import convert_to_mesh, get_object, remove_object
from .splines import sample_spline

CONVERTIBLE = ("CURVE", "SURFACE", "FONT", "META")


def name_list(func: str, arg: str, value: object) -> list[str]:
    """``value`` (one name or a list of names) as a list of names."""
    if isinstance(value, str):
        return [value]
    if isinstance(value, bpy.types.Object):
        return [value.name]
    if isinstance(value, Sequence) and value and all(isinstance(v, (str, bpy.types.Object)) for v in value):
        return [v if isinstance(v, str) else v.name for v in value]
    raise fail(func, arg, value, "an object name or a non-empty list of names")


def object_of(func: str, arg: str, value: object) -> bpy.types.Object:
    """The object named ``value`` (an Object passes through); KeyError naming it when absent."""
    if isinstance(value, bpy.types.Object):
        return value
    if not isinstance(value, str):
        raise fail(func, arg, value, "an object name")
    return get_object(value)


def mesh_object(func: str, value: object, arg: str = "name") -> bpy.types.Object:
    """The named object as a MESH object, converting a curve (or text, surface, metaball) in place first."""
    obj = object_of(func, arg, value)
    if obj.type in CONVERTIBLE:
        obj = convert_to_mesh(obj)
    if obj.type != "MESH":
        raise fail(func, arg, value, f"a mesh or curve object (it is a {obj.type})")
    return obj


def world_matrix(obj: bpy.types.Object) -> Matrix:
    """``obj``'s current world matrix (brought up to date first: setting a location leaves matrix_world stale)."""
    bpy.context.view_layer.update()
    return obj.matrix_world.copy()


def curve_polylines(obj: bpy.types.Object) -> list[tuple[np.ndarray, bool]]:
    """The splines of a curve object sampled at their resolution, in object coordinates: [(points (N,3), cyclic)]."""
    return [(sample_spline(s, obj.data.resolution_u)[0], s.use_cyclic_u) for s in obj.data.splines]


def fill_boundaries(bm: bmesh.types.BMesh, edges: Sequence[bmesh.types.BMEdge]) -> list[bmesh.types.BMFace]:
    """Close every closed chain of boundary ``edges`` with one n-gon wound consistently with its neighbours."""
    after: dict[bmesh.types.BMVert, bmesh.types.BMVert] = {}
    for edge in edges:
        if not edge.is_boundary:
            continue
        loop = edge.link_loops[0]
        # The neighbour face runs a -> b along this edge, so the cap runs b -> a.
        after[loop.link_loop_next.vert] = loop.vert
    faces, used = [], set()
    for start in list(after):
        if start in used:
            continue
        ring, cur = [start], after[start]
        while cur is not start and cur in after and cur not in used and cur not in ring:
            ring.append(cur)
            cur = after[cur]
        if cur is start and len(ring) >= 3:
            used.update(ring)
            faces.append(bm.faces.new(ring))
    return faces


@contextmanager
def edit_mode(obj: bpy.types.Object) -> Iterator[None]:
    """Run edit-mode mesh operators on ``obj`` alone; the active object and selection are restored afterwards."""
    layer = bpy.context.view_layer
    active = layer.objects.active
    selected = [o for o in layer.objects if o.select_get()]
    for o in selected:
        o.select_set(False)
    layer.objects.active = obj
    obj.select_set(True)
    try:
        with bpy.context.temp_override(active_object=obj, object=obj, selected_objects=[obj],
                                       selected_editable_objects=[obj]):
            bpy.ops.object.mode_set(mode="EDIT")
            try:
                yield
            finally:
                bpy.ops.object.mode_set(mode="OBJECT")
    finally:
        obj.select_set(False)
        for o in selected:
            if o.name in layer.objects:
                o.select_set(True)
        layer.objects.active = active if active is not None and active.name in bpy.data.objects else None


def delete_helpers(objects: Sequence[bpy.types.Object]) -> None:
    """Remove helper objects (and their data), skipping any already gone."""
    for obj in objects:
        try:
            alive = obj.name in bpy.data.objects
        except ReferenceError:
            continue
        if alive:
            remove_object(obj)
