"""Pure geometry helpers of the API: rotations in the spec's conventions, circles through points, arc Beziers."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from mathutils import Euler, Matrix, Quaternion

from ._args import fail, vector

__all__ = ["find_circle", "calculate_angle", "arc2bezier", "get_bezier_points_by_angles"]

ARC_ERROR = "points can't form an arc"
COLLINEAR_ERROR = "Three-point collinear"


def quaternion(func: str, arg: str, value: object, default: Sequence[float] = (1.0, 0.0, 0.0, 0.0)) -> Quaternion:
    """A [w,x,y,z] rotation normalised like Blender does (the all-zero quaternion is a 180° turn about X)."""
    wxyz = vector(func, arg, value, 4, default)
    norm = float(np.linalg.norm(wxyz))
    if norm < 1e-12:
        return Quaternion((0.0, 1.0, 0.0, 0.0))
    return Quaternion(wxyz / norm)


def rotation_matrix(func: str, arg: str, value: object, mode: str = "QUATERNION") -> Matrix:
    """3x3 rotation for ``value`` read as a wxyz quaternion, π-unit XYZ Euler angles, or 9 row-major values."""
    if mode == "QUATERNION":
        return quaternion(func, arg, value).to_matrix()
    if mode == "XYZ":
        angles = vector(func, arg, value, 3) * math.pi
        return Euler(angles.tolist(), "XYZ").to_matrix()
    if mode == "MATRIX":
        rows = vector(func, arg, value, 9).reshape(3, 3)
        return Matrix(rows.tolist())
    raise fail(func, "rotation_mode", mode, "one of 'QUATERNION', 'XYZ', 'MATRIX'")


def turn_z(rotation_rad: float) -> Matrix:
    """4x4 turn about Z by ``rotation_rad`` given in units of π."""
    return Matrix.Rotation(float(rotation_rad) * math.pi, 4, "Z")


def _as_points(points: Sequence[Sequence[float]]) -> np.ndarray:
    arr = np.asarray(points, dtype=float)
    if arr.ndim != 2 or arr.shape[1] not in (2, 3):
        raise ValueError(ARC_ERROR)
    if arr.shape[1] == 2:
        arr = np.hstack([arr, np.zeros((len(arr), 1))])
    return arr


def find_circle(p1: Sequence[float], p2: Sequence[float], p3: Sequence[float]) -> tuple[np.ndarray, float, np.ndarray]:
    """Centre, radius and unit plane normal ((p2-p1)x(p3-p1) direction) of the circle through three 3-D points.

    Raises ValueError "points can't form an arc" for coincident points and "Three-point collinear" for
    distinct points on one line.
    """
    a, b, c = _as_points([p1, p2, p3])
    ab, ac = b - a, c - a
    span = max(np.linalg.norm(ab), np.linalg.norm(ac), np.linalg.norm(c - b))
    if span < 1e-12 or min(np.linalg.norm(ab), np.linalg.norm(ac), np.linalg.norm(c - b)) < 1e-9 * max(span, 1.0):
        raise ValueError(ARC_ERROR)
    normal = np.cross(ab, ac)
    n2 = float(normal @ normal)
    if n2 < (1e-9 * span * span) ** 2:
        raise ValueError(COLLINEAR_ERROR)
    centre = a + (np.cross(normal, ab) * (ac @ ac) + np.cross(ac, normal) * (ab @ ab)) / (2.0 * n2)
    return centre, float(np.linalg.norm(a - centre)), normal / math.sqrt(n2)


def calculate_angle(v1: Sequence[float], v2: Sequence[float], normal: Sequence[float] = (0.0, 0.0, 1.0)) -> float:
    """Counter-clockwise angle in radians, in [0, 2π), turning ``v1`` onto ``v2`` about ``normal``."""
    a, b, n = (np.asarray(v, dtype=float).reshape(-1)[:3] for v in (v1, v2, normal))
    n = n / np.linalg.norm(n)
    angle = math.atan2(float(np.cross(a, b) @ n), float(a @ b))
    return angle % (2.0 * math.pi)


BezierKnot = tuple[np.ndarray, np.ndarray, np.ndarray]


def get_bezier_points_by_angles(radius: float, angles: Sequence[float], centre: Sequence[float] = (0.0, 0.0, 0.0),
                                u: Sequence[float] = (1.0, 0.0, 0.0),
                                v: Sequence[float] = (0.0, 1.0, 0.0)) -> list[BezierKnot]:
    """(left handle, knot, right handle) of a cubic Bezier arc through the knots at ``angles`` (radians, increasing).

    The circle lies in the plane spanned by orthonormal ``u``/``v`` about ``centre``; each piece's handles have
    length (4/3)·tan(θ/4)·r, and the outer handles of the first and last knot continue the circle.
    """
    c, eu, ev = (np.asarray(x, dtype=float) for x in (centre, u, v))
    angles = [float(a) for a in angles]
    knots = []
    for i, ang in enumerate(angles):
        before = angles[i] - angles[i - 1] if i > 0 else angles[1] - angles[0]
        after = angles[i + 1] - angles[i] if i + 1 < len(angles) else angles[-1] - angles[-2]
        point = c + radius * (math.cos(ang) * eu + math.sin(ang) * ev)
        tangent = -math.sin(ang) * eu + math.cos(ang) * ev
        left = point - tangent * (4.0 / 3.0) * math.tan(before / 4.0) * radius
        right = point + tangent * (4.0 / 3.0) * math.tan(after / 4.0) * radius
        knots.append((left, point, right))
    return knots


def arc2bezier(p_start: Sequence[float], p_mid: Sequence[float],
               p_end: Sequence[float]) -> list[BezierKnot]:
    """Bezier knots (left, knot, right) of the circular arc from ``p_start`` through ``p_mid`` to ``p_end``.

    The arc is split into equal pieces of at most 90°.
    """
    start, mid, end = _as_points([p_start, p_mid, p_end])
    centre, radius, normal = find_circle(start, mid, end)
    eu = (start - centre) / radius
    ev = np.cross(normal, eu)
    total = calculate_angle(eu, end - centre, normal)
    if total < 1e-9:
        raise ValueError(ARC_ERROR)
    # The normal follows start->mid->end, so the counter-clockwise sweep of ``total`` passes through mid.
    pieces = max(1, math.ceil(total / (math.pi / 2) - 1e-9))
    angles = np.linspace(0.0, total, pieces + 1)
    return get_bezier_points_by_angles(radius, angles, centre, eu, ev)
