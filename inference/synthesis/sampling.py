"""Random draws shared by the generators: directions, orientations as [w, x, y, z] quaternions, rotations."""

from __future__ import annotations

import numpy as np

Z = np.array([0.0, 0.0, 1.0])


def direction(rng: np.random.Generator) -> np.ndarray:
    """A unit vector uniform on the sphere."""
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis])


def align(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """The shortest-arc quaternion turning unit vector ``src`` onto unit vector ``dst``."""
    src = np.asarray(src, dtype=float) / np.linalg.norm(src)
    dst = np.asarray(dst, dtype=float) / np.linalg.norm(dst)
    cross, dot = np.cross(src, dst), float(np.dot(src, dst))
    if dot < -1 + 1e-9:
        ortho = np.cross(src, [1.0, 0.0, 0.0] if abs(src[0]) < 0.9 else [0.0, 1.0, 0.0])
        return axis_angle(ortho, np.pi)
    q = np.concatenate([[1.0 + dot], cross])
    return q / np.linalg.norm(q)


def orientation(rng: np.random.Generator, axis: np.ndarray | None = None) -> np.ndarray:
    """Local +Z onto ``axis`` (uniform on the sphere when None), after a uniform roll about local Z."""
    d = direction(rng) if axis is None else np.asarray(axis, dtype=float)
    return quat_multiply(align(Z, d), axis_angle(Z, rng.uniform(0, 2 * np.pi)))


# Local +Z turned onto world +Y: the "upright" orientation of a cylinder in the Y-up scripts.
UPRIGHT = axis_angle([1.0, 0.0, 0.0], -np.pi / 2)


def upright(angle_about_y: float = 0.0) -> np.ndarray:
    """Local +Z onto world +Y, then turned ``angle_about_y`` radians about world Y."""
    return quat_multiply(axis_angle([0.0, 1.0, 0.0], angle_about_y), UPRIGHT)
