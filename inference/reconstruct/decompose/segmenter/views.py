"""Partial views of a point cloud for training: the points a few viewpoints see, by a splatted depth buffer.

Meshes are scanned with a real depth buffer (``inference.scan``); a training batch holds only points, so each
point here is splatted into a coarse image seen from the viewpoint, and a point is seen when no nearer point
lies in front of it in its pixel's neighbourhood (within a depth tolerance).
"""

from __future__ import annotations

import numpy as np

DEPTH_TOLERANCE = 2.0  # in pixel widths (at the point's depth): how far behind the nearest point one still counts


def visible_from(points: np.ndarray, viewpoint: np.ndarray, tolerance: float = DEPTH_TOLERANCE) -> np.ndarray:
    """Boolean mask of the points seen from ``viewpoint`` (outside the points' bounding box)."""
    rel = points - viewpoint
    depth = np.linalg.norm(rel, axis=1)
    forward = -viewpoint + points.mean(axis=0)
    forward /= np.linalg.norm(forward)
    side = np.cross(forward, [0.0, 1.0, 0.0] if abs(forward[1]) < 0.9 else [1.0, 0.0, 0.0])
    side /= np.linalg.norm(side)
    up = np.cross(side, forward)
    ahead = np.maximum(rel @ forward, 1e-9)
    uv = np.stack([rel @ side, rel @ up], axis=1) / ahead[:, None]
    grid = max(int(np.sqrt(len(points)) / 5), 4)  # ~5 near points a pixel where they are sparsest
    lo, hi = uv.min(axis=0), uv.max(axis=0)
    cell = np.minimum(((uv - lo) / np.maximum(hi - lo, 1e-12) * grid).astype(int), grid - 1)
    nearest = np.full((grid, grid), np.inf)
    np.minimum.at(nearest, (cell[:, 0], cell[:, 1]), depth)
    pixel = float(np.max(hi - lo)) / grid * ahead  # a pixel's width in space at each point's depth
    return depth <= nearest[cell[:, 0], cell[:, 1]] + tolerance * pixel


def view_directions(rng: np.random.Generator, count: int, min_elevation: float = -0.2) -> np.ndarray:
    """``count`` unit directions from the object to its viewers, spread over azimuth, mostly from above
    (sine of the elevation in [min_elevation, 0.9]); Y is up."""
    azimuth = rng.uniform(0, 2 * np.pi) + np.arange(count) * 2 * np.pi / count + rng.normal(0, 0.3, count)
    sin_el = rng.uniform(min_elevation, 0.9, count)
    cos_el = np.sqrt(1 - sin_el ** 2)
    return np.stack([cos_el * np.cos(azimuth), sin_el, cos_el * np.sin(azimuth)], axis=1)


def partial_view(points: np.ndarray, rng: np.random.Generator, views: int,
                 distance: float = 2.5) -> np.ndarray:
    """Indices of the points seen from ``views`` random viewpoints at ``distance`` object sizes from the
    bounding-box centre (all points when the views see fewer than a tenth of them)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, size = (lo + hi) / 2, float(np.max(hi - lo)) or 1.0
    seen = np.zeros(len(points), dtype=bool)
    for direction in view_directions(rng, views):
        seen |= visible_from(points, centre + direction * distance * size)
    keep = np.flatnonzero(seen)
    return keep if len(keep) >= len(points) // 10 else np.arange(len(points))
