"""Numpy helpers shared by the analytic proposers: input checks, normals, frames, number formatting."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.spatial import QhullError, cKDTree

from shape_api.transform.rotations import matrix_to_quat

MIN_POINTS = 30
NORMAL_NEIGHBOURS = 12


def prepare(points: np.ndarray, normals: np.ndarray | None, max_points: int,
            rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray] | None:
    """Finite float64 points (subsampled to ``max_points``) with unit normals (estimated when missing or
    unusable), or None when the cloud is too small, non-finite or has no extent."""
    try:
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    except (ValueError, TypeError):
        return None
    n = None
    if normals is not None:
        try:
            n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
        except (ValueError, TypeError):
            n = None
        if n is not None and len(n) != len(p):
            n = None
    keep = np.all(np.isfinite(p), axis=1)
    if n is not None:
        keep &= np.all(np.isfinite(n), axis=1)
    p = p[keep]
    n = n[keep] if n is not None else None
    if len(p) < MIN_POINTS or not np.ptp(p, axis=0).max() > 1e-9:
        return None
    if len(p) > max_points:
        idx = rng.choice(len(p), max_points, replace=False)
        p, n = p[idx], (n[idx] if n is not None else None)
    if n is not None:
        length = np.linalg.norm(n, axis=1)
        if np.median(length) < 0.5:
            n = None
        else:
            n = n / np.maximum(length, 1e-12)[:, None]
    return p, (n if n is not None else estimate_normals(p))


Fit = Callable[[np.ndarray, np.ndarray, np.random.Generator], list]
FAILURES = (ValueError, IndexError, FloatingPointError, np.linalg.LinAlgError, QhullError)


def guarded(fit: Fit, points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator,
            max_points: int) -> list:
    """``fit(p, n, rng)`` on the prepared cloud; [] when the cloud is unusable or the numbers break down
    (a proposer never raises on odd input)."""
    try:
        prep = prepare(points, normals, max_points, rng)
        return [] if prep is None else fit(prep[0], prep[1], rng)
    except FAILURES:
        return []


def estimate_normals(p: np.ndarray) -> np.ndarray:
    """k-neighbour PCA normals, turned to point away from the centroid."""
    k = min(NORMAL_NEIGHBOURS, len(p))
    _, idx = cKDTree(p).query(p, k)
    nb = p[idx] - p[idx].mean(axis=1, keepdims=True)
    _, vecs = np.linalg.eigh(np.einsum("nki,nkj->nij", nb, nb))
    n = vecs[:, :, 0]
    flip = np.einsum("ni,ni->n", n, p - p.mean(axis=0)) < 0
    n[flip] *= -1
    return n


def principal_axes(p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centroid, axes as rows by decreasing spread (right-handed), and the variances."""
    c = p.mean(axis=0)
    d = p - c
    vals, vecs = np.linalg.eigh(d.T @ d / max(len(p) - 1, 1))  # np.cov, but a single point gives zeros, not NaN
    axes = vecs[:, ::-1].T.copy()
    if np.linalg.det(axes) < 0:
        axes[2] *= -1
    return c, axes, vals[::-1]


def frame_with_z(z: np.ndarray, x_hint: np.ndarray | None = None) -> np.ndarray:
    """A rotation matrix (columns = local X, Y, Z in world) whose local Z is ``z``."""
    z = np.asarray(z, dtype=float) / np.linalg.norm(z)
    if x_hint is None or np.linalg.norm(np.cross(z, x_hint)) < 1e-6:
        x_hint = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = x_hint - z * np.dot(x_hint, z)
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def quat(m: np.ndarray) -> list[float]:
    """The [w, x, y, z] quaternion of rotation matrix ``m`` (columns = local axes in world)."""
    return [round(float(v), 6) for v in matrix_to_quat(m)]


def num(x: float) -> str:
    """A literal for the code: 4 decimals, or 4 significant digits below 0.1."""
    x = float(x)
    if not np.isfinite(x):
        raise ValueError(f"num(): cannot write non-finite value {x!r}")
    v = round(x, 4) if abs(x) >= 0.1 else float(f"{x:.4g}")
    return repr(v if v != 0 else 0.0)


def vec(v: object) -> str:
    """A (nested) list literal of numbers."""
    arr = np.asarray(v, dtype=float)
    if arr.ndim == 0:
        return num(float(arr))
    return "[" + ", ".join(vec(x) for x in arr) + "]"


@dataclass(frozen=True)
class PrimitiveFit:
    """A Blender primitive placed by ``centre``, half-extent ``scale`` and rotation ``frame`` (columns)."""

    kind: str
    centre: np.ndarray
    scale: np.ndarray
    frame: np.ndarray

    def call(self, name: str, apply: bool = False) -> str:
        tail = ", apply=True" if apply else ""
        return (f"create_primitive(name='{name}', primitive_type='{self.kind}', location={vec(self.centre)}, "
                f"scale={vec(self.scale)}, rotation={quat(self.frame)}{tail})")

    def inside(self, x: np.ndarray) -> np.ndarray:
        """Which points of ``x`` lie inside the primitive."""
        u = (x - self.centre) @ self.frame / self.scale
        r2 = u[:, 0] ** 2 + u[:, 1] ** 2
        if self.kind == "cube":
            return np.all(np.abs(u) <= 1, axis=1)
        if self.kind == "cylinder":
            return (r2 <= 1) & (np.abs(u[:, 2]) <= 1)
        if self.kind == "uv_sphere":
            return r2 + u[:, 2] ** 2 <= 1
        if self.kind == "cone":
            return (np.abs(u[:, 2]) <= 1) & (np.sqrt(r2) <= (1 - u[:, 2]) / 2)
        return (np.sqrt(r2) - 1) ** 2 + u[:, 2] ** 2 <= 0.25 ** 2


def _turn(axis: int, angle: float) -> np.ndarray:
    c, s_ = np.cos(angle), np.sin(angle)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    m = np.eye(3)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s_, s_, c
    return m


def _box(p: np.ndarray) -> PrimitiveFit:
    """The oriented box: principal axes turned about each axis in turn (4°, 1°, 0.25° steps) while the box
    volume shrinks (principal axes of a box's points wobble when two extents are close); half-extents from
    robust percentiles."""
    _, axes, _ = principal_axes(p)
    sub = p[:: max(1, len(p) // 1500)]

    def volume(rows: np.ndarray) -> float:
        return float(np.prod(np.ptp(sub @ rows.T, axis=0)))

    best = volume(axes)
    for step in np.radians([4.0, 1.0, 0.25]):
        improved = True
        while improved:
            improved = False
            for k in range(3):
                for sign in (-1.0, 1.0):
                    trial = _turn(k, sign * step) @ axes
                    v = volume(trial)
                    if v < best * (1 - 1e-6):
                        axes, best, improved = trial, v, True
    local = p @ axes.T
    lo, hi = np.percentile(local, 0.2, axis=0), np.percentile(local, 99.8, axis=0)
    return PrimitiveFit("cube", ((lo + hi) / 2) @ axes, np.maximum((hi - lo) / 2, 1e-4), axes.T)


def primitive_fits(p: np.ndarray) -> list[PrimitiveFit]:
    """A box (the smallest near the principal axes), an ellipsoid, a torus, and a cylinder and a cone along
    each principal axis (elliptic: scaled per axis, as a baked primitive's are), half-extents from robust
    percentiles in the principal frame."""
    c, axes, _ = principal_axes(p)
    local = (p - c) @ axes.T
    lo, hi = np.percentile(local, 0.5, axis=0), np.percentile(local, 99.5, axis=0)
    half = np.maximum((hi - lo) / 2, 1e-4)
    mid = (lo + hi) / 2
    centre = c + mid @ axes
    m = axes.T
    fits = [_box(p), PrimitiveFit("uv_sphere", centre, half, m),
            # Torus (ring 1 + 0.25, tube height 2 x 0.25) lying across the thinnest axis.
            PrimitiveFit("torus", centre, np.array([half[0] / 1.25, half[1] / 1.25, half[2] / 0.25]), m)]
    for k in range(3):
        j, l_ = (k + 1) % 3, (k + 2) % 3  # a cyclic turn of right-handed rows stays right-handed
        frame = np.stack([axes[j], axes[l_], axes[k]], axis=1)
        scale = half[[j, l_, k]]
        # Cone: base (local z = -1) at the end whose cross-section is wider.
        h = local[:, k] - mid[k]
        cross = np.linalg.norm((local[:, [j, l_]] - mid[[j, l_]]) / half[[j, l_]], axis=1)
        wide_low = cross[h < 0].mean() > cross[h > 0].mean() if (h < 0).any() and (h > 0).any() else True
        fits += [PrimitiveFit("cylinder", centre, scale, frame),
                 PrimitiveFit("cone", centre, scale, frame if wide_low else frame * np.array([1.0, -1.0, -1.0]))]
    return fits
