"""Placing existing objects by a similarity: move them in the world, or re-express their data in a new local frame.

These two calls are what ``shape_api.transform`` emits where a function's own parameters cannot express a
transformed shape exactly (for instance a sweep, whose profile roll follows Blender's minimum-twist rule).

The similarity is ``x ↦ location + rotation·(scale·x)`` (rotation a [w,x,y,z] quaternion, scale one number),
or a 4×4 ``matrix`` given as 16 row-major numbers; it must be a similarity (uniform scale, no reflection).
Objects are unparented in this API, so the object matrix (``matrix_basis``, always current) is the world matrix;
``matrix_world`` itself can lag behind until the scene is re-evaluated.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from mathutils import Matrix, Quaternion, Vector

from ._args import fail, positive, vector
from ._scene import get_object

__all__ = ["transform_object", "rebase_object"]


def _similarity(func: str, matrix: Sequence[float] | None, location: Sequence[float] | None,
                rotation: Sequence[float] | None, scale: float | None) -> Matrix:
    if matrix is not None:
        if location is not None or rotation is not None or scale is not None:
            raise fail(func, "matrix", matrix, "given alone (not with location/rotation/scale)")
        m = vector(func, "matrix", matrix, 16).reshape(4, 4)
        lin = m[:3, :3]
        det = np.linalg.det(lin)
        s = np.cbrt(det) if det > 0 else 0.0
        if (det <= 0 or not np.allclose(m[3], [0, 0, 0, 1], atol=1e-9)
                or not np.allclose(lin @ lin.T, s * s * np.eye(3), atol=1e-6 * max(s * s, 1.0))):
            raise fail(func, "matrix", matrix, "16 row-major numbers of a similarity (rotation, one scale, shift)")
        return Matrix(m.tolist())
    loc = Vector(vector(func, "location", location, 3, default=(0.0, 0.0, 0.0)))
    quat = vector(func, "rotation", rotation, 4, default=(1.0, 0.0, 0.0, 0.0))
    if np.linalg.norm(quat) < 1e-12:
        raise fail(func, "rotation", rotation, "a non-zero [w,x,y,z] quaternion")
    rot = Quaternion(quat.tolist()).normalized()
    s = positive(func, "scale", 1.0 if scale is None else scale)
    return Matrix.LocRotScale(loc, rot, Vector((s, s, s)))


def _names(func: str, name: str | Sequence[str]) -> list[str]:
    names = [name] if isinstance(name, str) else list(name)
    if not names or not all(isinstance(n, str) for n in names):
        raise fail(func, "name", name, "an object name or a list of names")
    return names


def transform_object(name: str | Sequence[str], matrix: Sequence[float] | None = None,
                     location: Sequence[float] | None = None, rotation: Sequence[float] | None = None,
                     scale: float | None = None) -> None:
    """Move the named object(s) by the similarity: the object matrix becomes ``similarity @ matrix``.

    The object's own data (mesh or curve points, in local coordinates) is left as it is.
    """
    sim = _similarity("transform_object", matrix, location, rotation, scale)
    for n in _names("transform_object", name):
        obj = get_object(n)
        obj.matrix_basis = sim @ obj.matrix_basis


def rebase_object(name: str | Sequence[str], matrix: Sequence[float] | None = None,
                  location: Sequence[float] | None = None, rotation: Sequence[float] | None = None,
                  scale: float | None = None) -> None:
    """Re-express the named object(s) in a local frame changed by the inverse similarity, without moving them.

    Local data becomes ``similarity⁻¹ · data`` and the object matrix ``matrix @ similarity``, so the
    world-space shape is unchanged while local-unit operations (bevel widths, array offsets) see the new frame.
    """
    sim = _similarity("rebase_object", matrix, location, rotation, scale)
    inverse = sim.inverted()
    for n in _names("rebase_object", name):
        obj = get_object(n)
        if obj.data is None:
            raise fail("rebase_object", "name", n, "an object with mesh or curve data")
        obj.data.transform(inverse)
        obj.data.update_tag()
        obj.matrix_basis = obj.matrix_basis @ sim
