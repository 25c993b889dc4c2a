"""Frames of the engine: the one PCA, the one frame builder, and the rotation a frame writes.

One convention. An ``axes`` array holds a right-handed orthonormal frame as ROWS: ``axes[i]`` is local axis i
in world coordinates, so points go into the frame as ``p @ axes.T`` and back as ``local @ axes``. Its
transpose, ``axes.T``, is the same frame as a rotation matrix (COLUMNS are the local axes: world = R @ local),
the form Blender applies and :func:`quat` takes. A function's docstring says which of the two it returns;
:func:`frame_with_z` and :attr:`PrimitiveFit.frame` give the rotation matrix, :func:`principal_axes` and
:func:`proper` the rows.
"""

from __future__ import annotations

import numpy as np

from shape_api.transform.rotations import matrix_to_quat


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of two 3-vectors (np.cross's generality costs more than the product here)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def proper(axes: np.ndarray) -> np.ndarray:
    """Rows made orthonormal and right-handed (the third row recomputed)."""
    a = np.asarray(axes, dtype=float).copy()
    a[0] /= np.linalg.norm(a[0])
    a[1] -= a[0] * (a[0] @ a[1])
    a[1] /= np.linalg.norm(a[1])
    a[2] = cross(a[0], a[1])
    return a


def principal_axes(p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centroid, axes as rows by decreasing spread (right-handed), and the variances."""
    c = p.mean(axis=0)
    d = p - c
    vals, vecs = np.linalg.eigh(d.T @ d / max(len(p) - 1, 1))  # np.cov, but a single point gives zeros, not NaN
    axes = vecs[:, ::-1].T.copy()
    if np.linalg.det(axes) < 0:
        axes[2] *= -1
    return c, axes, vals[::-1]


def spreads(p: np.ndarray) -> np.ndarray:
    """Standard deviations of the points along their principal axes, largest first."""
    return np.sqrt(np.maximum(principal_axes(p)[2], 0.0))


def similar_sizes(count_a: int, spreads_a: np.ndarray, count_b: int, spreads_b: np.ndarray, count: float,
                  extent: float, slack: float) -> bool:
    """Whether point set b is alike in size to a: its point count within ``count`` of a's (relative) and each
    sorted principal spread within ``extent`` of a's (relative) plus ``slack`` (absolute)."""
    return abs(count_b / count_a - 1.0) <= count and bool(np.all(np.abs(spreads_b - spreads_a)
                                                                 <= extent * spreads_a + slack))


def perpendicular(z: np.ndarray) -> np.ndarray:
    """A unit vector square to ``z``: the world axis least along ``z``, crossed with it."""
    z = np.asarray(z, dtype=float) / np.linalg.norm(z)
    u = cross(np.eye(3)[int(np.argmin(np.abs(z)))], z)
    return u / np.linalg.norm(u)


def frame_with_z(z: np.ndarray, x_hint: np.ndarray | None = None) -> np.ndarray:
    """The rotation matrix (columns = local X, Y, Z in world) whose local Z is ``z``; local X is ``x_hint``
    made square to ``z``, by default world X (world Y when ``z`` is within 26° of X)."""
    z = np.asarray(z, dtype=float) / np.linalg.norm(z)
    if x_hint is None or np.linalg.norm(np.cross(z, x_hint)) < 1e-6:
        x_hint = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = x_hint - z * np.dot(x_hint, z)
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def quat(m: np.ndarray) -> list[float]:
    """The [w, x, y, z] quaternion of rotation matrix ``m`` (columns = local axes in world)."""
    return [round(float(v), 6) for v in matrix_to_quat(m)]


def axes_with_z(z: np.ndarray) -> np.ndarray:
    """:func:`frame_with_z` as rows (u, v, z), u the :func:`perpendicular` of ``z``: the frame the closed-form
    fits measure a cylinder's or a torus's section in."""
    return frame_with_z(z, perpendicular(z)).T
