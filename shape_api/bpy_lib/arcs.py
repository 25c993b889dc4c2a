"""Circular arcs as Bezier curves: through three 3-D points, or between two angles."""

from __future__ import annotations

import math

import numpy as np
from mathutils import Euler, Matrix, Vector

from ._args import positive, vector
from ._scene import bake_transform
from .geometry_math import ARC_ERROR, arc2bezier, get_bezier_points_by_angles, turn_z
from .splines import Knot, apply_center, curve_object, point3
from .sweep import check_caps, finish, profile_object, sweep, thickness_value

__all__ = ["create_arc_by_3Dpoints", "create_arc_points"]

ARC_RESOLUTION = 12


def _arc_knots(pieces: list, radii: tuple[float, float], closed: bool) -> list[Knot]:
    """FREE-handled knots of an arc; a closed arc shuts along the straight chord."""
    weights = np.linspace(0.0, 1.0, len(pieces))
    knots = [Knot(co, "FREE", "FREE", left, right, radii[0] + (radii[1] - radii[0]) * w)
             for (left, co, right), w in zip(pieces, weights, strict=True)]
    if closed:
        knots[0].left_type, knots[0].left = "VECTOR", None
        knots[-1].right_type, knots[-1].right = "VECTOR", None
    return knots


def create_arc_by_3Dpoints(name, profile_name=None, control_points=[], center="POINT",  # noqa: B006
                           points_radius=[1.0, 1.0], closed=False, thickness=None, fill_caps="none"):  # noqa: B006
    """The circular arc through three points, run from the third to the first through the second.

    Pieces span at most 90°; radii go from ``points_radius[0]`` (at the third point) to ``[1]``. Swept by
    ``profile_name`` into a mesh when given. Degenerate points raise ValueError "points can't form an arc"
    or "Three-point collinear".
    """
    func = "create_arc_by_3Dpoints"
    if control_points is None or len(control_points) != 3:
        raise ValueError(ARC_ERROR)
    p1, p2, p3 = (point3(func, f"control_points[{i}]", p) for i, p in enumerate(control_points))
    radii = vector(func, "points_radius", points_radius, 2, (1.0, 1.0))
    knots = _arc_knots(arc2bezier(p3, p2, p1), (float(radii[0]), float(radii[1])), bool(closed))
    if profile_name is None:
        obj = curve_object(name, knots, bool(closed), ARC_RESOLUTION)
        apply_center(func, obj, center)
        return obj
    caps = check_caps(func, fill_caps)
    thick = thickness_value(func, thickness)
    profile = profile_object(func, profile_name)
    path = curve_object(name, knots, bool(closed), ARC_RESOLUTION)
    apply_center(func, path, center)
    obj, ends = sweep(path, profile, caps)
    return finish(func, obj, ends, "VKT", caps, thick)


def create_arc_points(name, radius, start_angle, end_angle, rotation_rad=0, location=[0, 0, 0],  # noqa: B006
                      rotation=[0, 0, 0], center="POINT", closed=False):  # noqa: B006
    """A 5-knot arc of ``radius`` from ``start_angle`` counter-clockwise to ``end_angle`` (degrees).

    'POINT' puts the start on the origin. The arc is turned by rotation_rad·π about Z, then by the π-unit XYZ
    Euler ``rotation``, moved to ``location`` and baked. Returns the start, middle and end points relative to
    the start.
    """
    func = "create_arc_points"
    r = positive(func, "radius", radius)
    a0 = math.radians(float(start_angle))
    sweep_angle = math.radians((float(end_angle) - float(start_angle)) % 360.0)
    if sweep_angle < 1e-9:
        raise ValueError(ARC_ERROR)
    pieces = get_bezier_points_by_angles(r, np.linspace(a0, a0 + sweep_angle, 5))
    knots = _arc_knots(pieces, (1.0, 1.0), bool(closed))
    obj = curve_object(name, knots, bool(closed), ARC_RESOLUTION)
    if center == "POINT":
        obj.data.transform(Matrix.Translation(-Vector(pieces[0][1])))
    else:
        apply_center(func, obj, center)
    euler = Euler((vector(func, "rotation", rotation, 3) * math.pi).tolist(), "XYZ")
    obj.matrix_basis = Matrix.Translation(vector(func, "location", location, 3)) @ euler.to_matrix().to_4x4() \
        @ turn_z(rotation_rad) @ obj.matrix_basis
    bake_transform(obj)
    points = [np.array(obj.data.splines[0].bezier_points[i].co) for i in (0, 2, 4)]
    return [(p - points[0]).tolist() for p in points]
