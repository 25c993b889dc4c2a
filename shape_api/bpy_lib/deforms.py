"""Deformations applied at once: Simple Deform in an empty's frame, and bending a mesh along a curve."""

from __future__ import annotations

import math
from collections.abc import Sequence

import bpy
import numpy as np
from mathutils import Matrix, Vector

from ._args import choice, number, vector
from ._ops import curve_polylines, delete_helpers, mesh_object, object_of, world_matrix
from ._scene import add_modifier, new_object
from .geometry_math import quaternion
from .splines import add_poly_spline, new_curve_data

__all__ = ["add_simple_deform_modifier", "add_curve_modifier_to_object"]

DEFORM_MODES = ("BEND", "TWIST", "TAPER", "STRETCH")
DEFORM_AXES = ("X", "Y", "Z")
CURVE_AXES = ("POS_X", "POS_Y", "POS_Z", "NEG_X", "NEG_Y", "NEG_Z")


def _last_entry(value: object) -> object:
    """The last entry of a list of lists (the spec's rule for deform frames); anything else as is."""
    if isinstance(value, (list, tuple, np.ndarray)) and len(value) and isinstance(value[0], (list, tuple, np.ndarray)):
        return value[-1]
    return value


def _frame(func: str, origin: object, rotation: object) -> Matrix:
    """World matrix of a frame at ``origin`` turned by the wxyz quaternion ``rotation``."""
    loc = Vector(vector(func, "origin", _last_entry(origin), 3))
    rot = quaternion(func, "rotation", _last_entry(rotation))
    return Matrix.LocRotScale(loc, rot, None)


def add_simple_deform_modifier(name: str, mode: str = "BEND", angle: float = 0.0,
                               origin: Sequence[float] = (0.0, 0.0, 0.0),
                               rotation: Sequence[float] = (1.0, 0.0, 0.0, 0.0), axis: str = "Z") -> bpy.types.Object:
    """Bend, twist, taper or stretch ``name`` about ``axis`` of a frame at ``origin``/``rotation``.

    ``angle`` is in units of π (for TAPER/STRETCH it is the factor, read the same way, as Blender stores both in
    one field). A list of lists for ``origin``/``rotation`` uses its last entry.
    """
    mode = choice("add_simple_deform_modifier", "mode", mode, DEFORM_MODES)
    axis = choice("add_simple_deform_modifier", "axis", axis, DEFORM_AXES)
    value = number("add_simple_deform_modifier", "angle", angle) * math.pi
    frame = _frame("add_simple_deform_modifier", origin, rotation)
    obj = mesh_object("add_simple_deform_modifier", name)
    empty = new_object("_deform_frame", None)
    try:
        empty.matrix_world = frame
        add_modifier(obj, "SIMPLE_DEFORM", deform_method=mode, deform_axis=axis, angle=value, origin=empty)
    finally:
        delete_helpers([empty])
    return obj


def add_curve_modifier_to_object(name: str, curve_name: str, origin: Sequence[float] = (0.0, 0.0, 0.0),
                                 rotation: Sequence[float] = (1.0, 0.0, 0.0, 0.0),
                                 axis: str = "POS_X") -> bpy.types.Object:
    """Deform ``name`` along the curve ``curve_name`` with Blender's Curve modifier; the curve is deleted.

    The curve is resampled as a polyline and re-expressed in the frame (``origin``, ``rotation``): its world
    position is kept, while its object frame, which the modifier reads the mesh in, becomes that frame. The
    mesh coordinate along ``axis`` maps to the distance along the curve.
    """
    axis = choice("add_curve_modifier_to_object", "axis", axis, CURVE_AXES)
    frame = _frame("add_curve_modifier_to_object", origin, rotation)
    curve = object_of("add_curve_modifier_to_object", "curve_name", curve_name)
    if curve.type != "CURVE":
        raise ValueError(f"add_curve_modifier_to_object(): 'curve_name' {curve_name!r} is a {curve.type}, "
                         "not a curve")
    obj = mesh_object("add_curve_modifier_to_object", name)
    to_frame = np.array(frame.inverted() @ world_matrix(curve))
    data = new_curve_data("_deform_path")
    for points, cyclic in curve_polylines(curve):
        add_poly_spline(data, points @ to_frame[:3, :3].T + to_frame[:3, 3], closed=cyclic)
    path = new_object("_deform_path", data)
    try:
        path.matrix_world = frame
        add_modifier(obj, "CURVE", object=path, deform_axis=axis)
    finally:
        delete_helpers([path, curve])
    return obj
