"""The paper's part order: parts sorted by a characteristic voxel cell, bottom to top, left to right, front to back.

Space (the union bounding box of all parts, or ``bounds``) is cut into ``grid``³ cells. A part's characteristic
cell is, among the cells its points occupy, the lowest one along the **up axis Y** (the published scripts are
Y-up), ties broken by the smallest X index, then by the smallest Z index. Parts are sorted lexicographically by
that (y, x, z) cell; parts with equal cells keep their input order.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

UP_AXIS = 1
# Sort-key axis order: up (Y) first, then X, then the remaining axis Z.
KEY_AXES = (1, 0, 2)


def _as_points(index: int, points: np.ndarray) -> np.ndarray:
    arr = np.asarray(points, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 3 or arr.shape[0] == 0:
        raise ValueError(f"part_order(): part {index} must be a non-empty (N, 3) array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"part_order(): part {index} has non-finite coordinates")
    return arr


def characteristic_cells(part_points: Sequence[np.ndarray], grid: int = 32,
                         bounds: tuple[Sequence[float], Sequence[float]] | None = None) -> list[tuple[int, int, int]]:
    """Each part's characteristic cell as a (y, x, z) index triple (the sort key of :func:`part_order`)."""
    if grid < 1:
        raise ValueError(f"part_order(): argument 'grid' must be a positive integer, got {grid!r}")
    parts = [_as_points(i, p) for i, p in enumerate(part_points)]
    if not parts:
        return []
    if bounds is None:
        lo = np.min([p.min(axis=0) for p in parts], axis=0)
        hi = np.max([p.max(axis=0) for p in parts], axis=0)
    else:
        lo, hi = (np.asarray(b, dtype=float).reshape(3) for b in bounds)
        if np.any(hi < lo):
            raise ValueError(f"part_order(): argument 'bounds' must be (min, max) with min <= max, got {bounds!r}")
    extent = np.where(hi - lo > 0, hi - lo, 1.0)
    keys = []
    for pts in parts:
        cells = np.clip(np.floor((pts - lo) / extent * grid), 0, grid - 1).astype(np.int64)
        ordered = cells[:, KEY_AXES]
        # Lexicographic minimum over (y, x, z): np.lexsort sorts by its last key first.
        best = ordered[np.lexsort(ordered.T[::-1])[0]]
        keys.append(tuple(int(v) for v in best))
    return keys


def part_order(part_points: Sequence[np.ndarray], grid: int = 32,
               bounds: tuple[Sequence[float], Sequence[float]] | None = None) -> list[int]:
    """Indices of ``part_points`` in the paper's order (see the module docstring); stable for equal cells."""
    keys = characteristic_cells(part_points, grid=grid, bounds=bounds)
    return sorted(range(len(keys)), key=lambda i: keys[i])
