"""Rotation and similarity helpers in numpy: quaternions (w, x, y, z), Blender 'XYZ' Euler angles, 4×4 matrices.

A similarity is ``x' = s·R·x + T`` with R a proper rotation; :func:`similarity_matrix` turns (R, T, s) into
the 4×4 matrix of that map.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

IDENTITY = np.eye(4)

# Rotation taking each signed up axis onto +Y (rows: the images of the x, y, z axes); keys are
# shape_api.program.UP_AXES.
UP_ROTATIONS: dict[str, np.ndarray] = {
    "y": np.eye(3),
    "-y": np.diag([1.0, -1.0, -1.0]),
    "z": np.array([[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]]),
    "-z": np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]]),
    "x": np.array([[0, -1.0, 0], [1.0, 0, 0], [0, 0, 1.0]]),
    "-x": np.array([[0, 1.0, 0], [-1.0, 0, 0], [0, 0, 1.0]]),
}


def up_of(R: np.ndarray) -> str | None:
    """The up axis whose UP_ROTATIONS entry is ``R`` (None for a rotation that is none of them)."""
    return next((axis for axis, turn in UP_ROTATIONS.items() if np.allclose(turn, R, atol=1e-12)), None)


def up_turn(source: str, target: str) -> np.ndarray:
    """The rotation taking a shape whose up axis is ``source`` to one whose up axis is ``target`` (``"y"`` to
    ``"z"`` is +90° about X: +Y becomes +Z). KeyError for an axis not in UP_ROTATIONS."""
    return UP_ROTATIONS[target].T @ UP_ROTATIONS[source]

def check_similarity(R: np.ndarray, T: Sequence[float], s: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(R, T, s) as float arrays; ValueError unless R is a proper rotation, T a 3-vector and s > 0."""
    R = np.asarray(R, dtype=float)
    T = np.asarray(T, dtype=float).reshape(-1)
    if R.shape != (3, 3) or not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
        raise ValueError(f"R must be a proper 3x3 rotation matrix (orthonormal, det +1), got {R.tolist()!r}")
    if T.shape != (3,) or not np.all(np.isfinite(T)):
        raise ValueError(f"T must be 3 finite numbers, got {T.tolist()!r}")
    s = float(s)
    if not np.isfinite(s) or s <= 0:
        raise ValueError(f"s must be a positive number, got {s!r}")
    return R, T, s


def similarity_matrix(R: np.ndarray, T: Sequence[float], s: float) -> np.ndarray:
    """The 4×4 matrix of ``x ↦ s·R·x + T``."""
    m = np.eye(4)
    m[:3, :3] = s * np.asarray(R, dtype=float)
    m[:3, 3] = T
    return m


def split_similarity(m: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """(R, T, s) of a 4×4 similarity matrix."""
    lin = m[:3, :3]
    s = float(np.cbrt(np.linalg.det(lin)))
    return lin / s, m[:3, 3].copy(), s


def invert_similarity(R: np.ndarray, T: Sequence[float], s: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(R, T, s) of the inverse map ``x = (1/s)·Rᵀ·(x' − T)``."""
    R = np.asarray(R, dtype=float)
    return R.T, -(R.T @ np.asarray(T, dtype=float)) / s, 1.0 / s


def quat_to_matrix(q: Sequence[float]) -> np.ndarray:
    """Rotation matrix of a (w, x, y, z) quaternion, normalised like Blender.

    The all-zero quaternion acts as a 180° turn about X in Blender (measured), so it maps to diag(1, -1, -1).
    """
    w, x, y, z = (float(v) for v in q)
    n = np.sqrt(w * w + x * x + y * y + z * z)
    if n < 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def matrix_to_quat(m: np.ndarray) -> np.ndarray:
    """Unit (w, x, y, z) quaternion of a rotation matrix, with w >= 0."""
    m = np.asarray(m, dtype=float)
    tr = np.trace(m)
    if tr > 0:
        k = 2.0 * np.sqrt(tr + 1.0)
        q = [0.25 * k, (m[2, 1] - m[1, 2]) / k, (m[0, 2] - m[2, 0]) / k, (m[1, 0] - m[0, 1]) / k]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k_ = (i + 1) % 3, (i + 2) % 3
        k = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k_, k_])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (m[k_, j] - m[j, k_]) / k
        q[1 + i] = 0.25 * k
        q[1 + j] = (m[j, i] + m[i, j]) / k
        q[1 + k_] = (m[k_, i] + m[i, k_]) / k
    q = np.asarray(q)
    q /= np.linalg.norm(q)
    return -q if q[0] < 0 else q


def euler_to_matrix(angles: Sequence[float]) -> np.ndarray:
    """Blender 'XYZ' Euler angles (radians): R = Rz·Ry·Rx."""
    a, b, c = (float(v) for v in angles)
    ca, sa, cb, sb, cc, sc = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(c), np.sin(c)
    rx = np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
    ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    rz = np.array([[cc, -sc, 0], [sc, cc, 0], [0, 0, 1]])
    return rz @ ry @ rx


def matrix_to_euler(m: np.ndarray) -> np.ndarray:
    """Blender 'XYZ' Euler angles (radians) of a rotation matrix (inverse of :func:`euler_to_matrix`)."""
    m = np.asarray(m, dtype=float)
    sy = np.hypot(m[0, 0], m[1, 0])
    if sy > 1e-9:
        return np.array([np.arctan2(m[2, 1], m[2, 2]), np.arctan2(-m[2, 0], sy), np.arctan2(m[1, 0], m[0, 0])])
    return np.array([np.arctan2(-m[1, 2], m[1, 1]), np.arctan2(-m[2, 0], sy), 0.0])


class Similarity:
    """``x ↦ s·R·x + T`` with helpers that map the shape API's parameter kinds through it."""

    def __init__(self, R: np.ndarray, T: Sequence[float], s: float) -> None:
        self.R, self.T, self.s = check_similarity(R, T, s)
        self.matrix = similarity_matrix(self.R, self.T, self.s)

    @classmethod
    def from_matrix(cls, m: np.ndarray) -> Similarity:
        return cls(*split_similarity(m))

    @property
    def rotation_free(self) -> bool:
        return bool(np.allclose(self.R, np.eye(3), atol=1e-12))

    @property
    def identity(self) -> bool:
        return bool(np.allclose(self.matrix, np.eye(4), atol=1e-12))

    @property
    def linear(self) -> Similarity:
        """The map without its translation."""
        return Similarity(self.R, np.zeros(3), self.s)

    def inverse(self) -> Similarity:
        return Similarity(*invert_similarity(self.R, self.T, self.s))

    def point(self, p: Sequence[float]) -> list[float]:
        return (self.s * (self.R @ np.asarray(p, dtype=float)) + self.T).tolist()

    def points(self, pts: Sequence[Sequence[float]]) -> list[list[float]]:
        return [self.point(p) for p in pts]

    def vector(self, v: Sequence[float]) -> list[float]:
        return (self.s * (self.R @ np.asarray(v, dtype=float))).tolist()

    def quaternion(self, q: Sequence[float] | None) -> list[float]:
        """The rotation R·q as a (w, x, y, z) quaternion (None is the identity)."""
        base = np.eye(3) if q is None else quat_to_matrix(q)
        return matrix_to_quat(self.R @ base).tolist()

    def euler_pi(self, e: Sequence[float] | None) -> list[float]:
        """The rotation R·E for Blender 'XYZ' Euler angles in units of π."""
        base = np.eye(3) if e is None else euler_to_matrix(np.asarray(e, dtype=float) * np.pi)
        return (matrix_to_euler(self.R @ base) / np.pi).tolist()

    def matrix9(self, m: Sequence[float] | None) -> list[float]:
        """The rotation R·M for 9 row-major matrix values."""
        base = np.eye(3) if m is None else np.asarray(m, dtype=float).reshape(3, 3)
        return (self.R @ base).reshape(-1).tolist()

    def rotation(self, value: Sequence[float] | None, mode: str) -> list[float]:
        """R composed onto a rotation given in create_primitive's ``rotation_mode``."""
        if mode == "XYZ":
            return self.euler_pi(value)
        if mode == "MATRIX":
            return self.matrix9(value)
        return self.quaternion(value)

    def conjugate(self, other: Similarity) -> Similarity:
        """``self ∘ other ∘ self⁻¹``."""
        return Similarity.from_matrix(self.matrix @ other.matrix @ self.inverse().matrix)

    def placement(self) -> dict[str, object]:
        """Keyword arguments of ``transform_object``/``rebase_object`` for this map."""
        return {"location": self.T.tolist(), "rotation": matrix_to_quat(self.R).tolist(), "scale": self.s}
