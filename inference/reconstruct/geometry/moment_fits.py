"""Blender primitives placed on points from their moments: ``PrimitiveFit`` (a primitive by centre, half-extents
and rotation, the form the signed-distance fits refine) and ``primitive_fits`` (box, ellipsoid, torus, cylinders
and cones in the principal frame, half-extents from robust percentiles)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from inference.reconstruct.geometry.frames import principal_axes, quat
from inference.reconstruct.literals import vec

VOLUME_LOW = 2.0  # percentile: the extents the box volume is measured between (legs cut with bits of a rail)


@dataclass(frozen=True)
class PrimitiveFit:
    """A Blender primitive placed by ``centre``, half-extent ``scale`` and rotation matrix ``frame`` (columns =
    local axes, see geometry.frames)."""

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
    volume (between the VOLUME_LOW and 100 - VOLUME_LOW percentiles) shrinks (principal axes of a box's points
    wobble when two extents are close); half-extents from robust percentiles."""
    _, axes, _ = principal_axes(p)
    sub = p[:: max(1, len(p) // 1500)]

    def volume(rows: np.ndarray) -> float:  # of robust extents: a few stray points must not turn the box
        lo, hi = np.percentile(sub @ rows.T, [VOLUME_LOW, 100 - VOLUME_LOW], axis=0)
        return float(np.prod(hi - lo))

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
