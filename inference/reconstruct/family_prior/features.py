"""A part's shape descriptor for the family prior: a fixed-length vector that does not change when the part is
moved, turned, scaled or sampled more or less densely.

What it holds (all measured in the part's principal frame, lengths divided by its largest principal spread):
the principal spreads' and extents' ratios; histograms of the distance to the centroid, of the distance
between random point pairs (D2, Osada et al. 2002) and of |coordinate| along each principal axis; the local
shape of k-neighbourhoods (linearity, planarity, scattering from the neighbourhood covariance's eigenvalues),
the angle of their unsigned normals to the principal axes and between random pairs of them; and how many
connected pieces the points make (an array's elements) and the largest piece's share.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.geometry.frames import principal_axes
from inference.reconstruct.geometry.neighbourhoods import linked_sets, median_spacing

SAMPLE = 1024  # points the descriptor reads (a random subset of larger parts)
CENTRES = 256  # neighbourhoods whose local shape is read
NEIGHBOURS = 12
PAIRS = 3000
LINK_SPACINGS = 4.0  # points closer than this many median spacings are one piece
BINS = 10
MIN_POINTS = 4
_TINY = 1e-12


def _hist(values: np.ndarray, bins: int, high: float = 1.0) -> np.ndarray:
    counts, _ = np.histogram(np.clip(values, 0.0, high), bins=bins, range=(0.0, high))
    return counts / max(len(values), 1)


def _local_shape(pts: np.ndarray, tree: cKDTree, centres: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(linearity, planarity, scattering) per centre, and the unsigned normals (least-spread direction)."""
    _, near = tree.query(pts[centres], k=min(NEIGHBOURS, len(pts)))
    nbrs = pts[near]
    centred = nbrs - nbrs.mean(axis=1, keepdims=True)
    vals, vecs = np.linalg.eigh(np.einsum("nki,nkj->nij", centred, centred))
    l3, l2, l1 = (np.maximum(vals[:, i], 0.0) for i in range(3))
    top = np.maximum(l1, _TINY)
    shape = np.stack([(l1 - l2) / top, (l2 - l3) / top, l3 / top], axis=1)
    return shape, vecs[:, :, 0]


def descriptor(points: np.ndarray, seed: int = 0) -> np.ndarray:
    """The descriptor of ``points`` (N x 3, N >= 4) as float64; the same points and seed give the same vector."""
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) < MIN_POINTS:
        raise ValueError(f"a part descriptor needs N x 3 points with N >= {MIN_POINTS}, got shape {pts.shape}")
    rng = np.random.default_rng(seed)
    if len(pts) > SAMPLE:
        pts = pts[rng.choice(len(pts), SAMPLE, replace=False)]
    centre, axes, variances = principal_axes(pts)
    local = (pts - centre) @ axes.T
    scale = max(float(np.sqrt(max(variances[0], 0.0))), _TINY)
    local /= scale
    spreads = np.sqrt(np.maximum(variances, 0.0)) / scale
    extents = np.percentile(local, 99, axis=0) - np.percentile(local, 1, axis=0)
    extents = extents / max(extents[0], _TINY)
    radius = np.linalg.norm(local, axis=1)
    reach = max(float(radius.max()), _TINY)
    i, j = rng.integers(0, len(local), size=(2, PAIRS))
    d2 = np.linalg.norm(local[i] - local[j], axis=1) / (2 * reach)
    along = np.abs(local) / np.maximum(np.abs(local).max(axis=0), _TINY)
    tree = cKDTree(local)
    centres = rng.choice(len(local), min(CENTRES, len(local)), replace=False)
    shape, normals = _local_shape(local, tree, centres)
    facing = np.abs(normals)  # unsigned normal against each principal axis (the rows of the frame are the axes)
    a, b = rng.integers(0, len(normals), size=(2, PAIRS))
    pair_cos = np.abs(np.einsum("ij,ij->i", normals[a], normals[b]))
    spacing = median_spacing(local, tree)
    pieces = linked_sets(local, LINK_SPACINGS * max(spacing, _TINY))
    sizes = np.sort([len(p) for p in pieces])[::-1] / len(local)
    return np.concatenate([
        spreads[1:], extents[1:],
        _hist(radius / reach, BINS), _hist(d2, BINS),
        *(_hist(along[:, k], BINS // 2) for k in range(3)),
        *(_hist(shape[:, k], BINS // 2) for k in range(3)),
        shape.mean(axis=0),
        *(_hist(facing[:, k], BINS // 2) for k in range(3)),
        _hist(pair_cos, BINS),
        [np.log1p(np.sum(sizes >= 0.01)), sizes[0], sizes[1] if len(sizes) > 1 else 0.0],
    ])


DIMENSION = len(descriptor(np.random.default_rng(0).normal(size=(64, 3))))
