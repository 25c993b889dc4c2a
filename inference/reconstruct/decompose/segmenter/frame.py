"""The engine's working frame (bounding-box centre at the origin, longest side 1) and the training augmentation."""

from __future__ import annotations

import numpy as np


def to_frame(points: np.ndarray) -> tuple[np.ndarray, float, np.ndarray]:
    """``(points in the frame, scale, centre)`` with ``frame = (points - centre) * scale``."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2
    side = float(np.max(hi - lo))
    scale = 1.0 / side if side > 0 else 1.0
    return ((points - centre) * scale).astype(np.float32), scale, centre


def rotation_y(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    """A rotation drawn uniformly from SO(3) (QR of a Gaussian matrix, signs fixed)."""
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def augment(points: np.ndarray, normals: np.ndarray, centres: np.ndarray, rng: np.random.Generator,
            noise: float = 0.01, stretch: float = 0.15,
            any_rotation: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A random turn about Y (or, with ``any_rotation``, a uniform rotation of SO(3)), a per-axis stretch in
    [1-stretch, 1+stretch], Gaussian jitter up to ``noise`` (object side 1; 0.01 covers a scan's 0.5 % of the
    diagonal), then back into the working frame. ``centres`` (one point per part) move with the points."""
    turn = random_rotation(rng) if any_rotation else rotation_y(rng.uniform(0, 2 * np.pi))
    linear = turn @ np.diag(rng.uniform(1 - stretch, 1 + stretch, 3))
    pts = points @ linear.T
    cts = centres @ linear.T
    nrm = normals @ np.linalg.inv(linear)  # normals transform by the inverse transpose
    nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
    pts = pts + rng.normal(0, rng.uniform(0, noise), pts.shape)
    pts, scale, centre = to_frame(pts)
    return pts, nrm.astype(np.float32), ((cts - centre) * scale).astype(np.float32)
