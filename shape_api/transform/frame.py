"""Canonical frame of a part: the similarity that maps it into [-1, 1]³ by its minimum-volume oriented bounding box.

Convention: ``x' = s·R·x + T`` maps a world point x to canonical coordinates x'. The box axes become the
canonical axes ordered by decreasing extent (X longest, Z shortest), its centre goes to the origin and its
longest side to 2. Each of the first two axes points towards the side where the part has more mass
(positive skewness of the coordinates along it); for a symmetric part it points along the world axis it
is most aligned with. The third axis completes a right-handed frame, so R is always a proper rotation.
"""

from __future__ import annotations

import numpy as np
import trimesh

# Standardised skewness under which a part counts as symmetric along an axis; well above the sampling noise
# of a point cloud (about sqrt(6/N), 0.02 at 16k points), so resampling a part keeps its frame.
_SKEW_TOL = 0.1
# Smallest over largest spread under which a set is flat (no volume, to rounding).
_FLAT = 1e-9


def _box_axes(points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(axes as rows, centre, extents) of the minimum-volume oriented box; for a flat set the minimum-area
    rectangle in its plane, PCA for a linear one."""
    mean = points.mean(axis=0)
    _, singular, vt = np.linalg.svd(points - mean, full_matrices=True)
    if singular[2] <= _FLAT * max(singular[0], 1e-300):  # no volume: trimesh's hull of it divides by zero
        return _flat_box(points, mean, vt)
    try:
        # Hull-face normals are deduplicated after rounding to ``angle_digits``: the default (1) rounds so
        # coarsely that the box depends on how the part is turned; 8 keeps every distinct normal.
        to_origin, extents = trimesh.bounds.oriented_bounds(points, angle_digits=8)
        rot = to_origin[:3, :3]
        centre = -rot.T @ to_origin[:3, 3]
        if np.all(np.isfinite(extents)) and np.all(np.isfinite(rot)):
            return rot, centre, np.asarray(extents, dtype=float)
    except Exception:  # noqa: BLE001 - qhull raises many kinds on degenerate input; PCA handles those
        pass
    return _pca_box(points, mean, vt)


def _flat_box(points: np.ndarray, mean: np.ndarray, vt: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The box of a set in the plane of ``vt``'s first two rows: its minimum-area rectangle there."""
    local = (points - mean) @ vt.T
    try:
        to_origin, _ = trimesh.bounds.oriented_bounds_2D(local[:, :2])
    except Exception:  # noqa: BLE001 - collinear: qhull finds no polygon
        return _pca_box(points, mean, vt)
    turned = vt.copy()
    turned[:2] = to_origin[:2, :2] @ vt[:2]
    return _pca_box(points, mean, turned)


def _pca_box(points: np.ndarray, mean: np.ndarray, vt: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The box with axes ``vt`` (rows) around ``points``."""
    local = (points - mean) @ vt.T
    lo, hi = local.min(axis=0), local.max(axis=0)
    return vt, mean + vt.T @ ((lo + hi) / 2), hi - lo


def canonical_frame(points: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """(R, T, s) with ``s·R·x + T`` mapping ``points`` (N, 3) into [-1, 1]³ (see the module docstring)."""
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) == 0 or not np.all(np.isfinite(pts)):
        raise ValueError(f"canonical_frame(): points must be a non-empty finite (N, 3) array, got shape {pts.shape}")
    axes, centre, extents = _box_axes(pts)
    order = np.argsort(-extents, kind="stable")
    axes, extents = axes[order], extents[order]
    local = (pts - centre) @ axes.T
    size = max(float(extents.max()), 1e-12)
    for i in range(2):
        spread = float(np.mean(local[:, i] ** 2))
        third = float(np.mean(local[:, i] ** 3)) / spread**1.5 if spread > (1e-9 * size) ** 2 else 0.0
        if abs(third) > _SKEW_TOL:
            flip = third < 0
        else:
            flip = axes[i][int(np.argmax(np.abs(axes[i])))] < 0
        if flip:
            axes[i] = -axes[i]
            local[:, i] = -local[:, i]
    axes[2] = np.cross(axes[0], axes[1])
    s = 2.0 / size
    R = axes
    T = -s * (R @ centre)
    return R, T, s
