"""The region a plane section's boundary points enclose, and its outline as few corners: a solid of
revolution's (radius, height) section read the way a designer draws it (a mug's wall, rim and thick bottom
as one L-shaped outline), where a mid-line with one wall thickness cannot follow a wall that changes.

The section is a grid. The points and their mirror images across the axis, each joined to its nearest
neighbours, are drawn as walls; the cells the outside reaches round them are outside, the rest inside,
shrunk back by the walls' thickness (a morphological closing of the points). Normals are not used: sampled
double shells and scans have them either way round. The largest inside piece, its holes filled, is traced
along the cell edges, simplified (Ramer-Douglas-Peucker, then kinks of a cell straightened) and each side
moved onto the points along it. A sheet, or a wall a few cells thin, encloses nothing.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from inference.reconstruct.geometry.skeleton import arc_length, greedy_knots, polygon_area, resample

CELLS = 96  # cells along the section's larger side
LINKS = 8  # nearest neighbours each point (and its mirror image) is joined to ...
GAP = 8.0  # ... when they are within this many cells (the points are sparse near the axis)
MARGIN = 3  # empty cells around the points
TOLERANCE = 1.5  # cells the simplified outline may leave the staircase by
MAX_CORNERS = 8  # an outline needing more corners is a curve, which a polygon follows by chords
ON_POINTS = 2.5  # cells from the nearest point within which the outline counts as seen ...
SEEN_SHARE = 0.9  # ... for this share of its length (off the axis), or the region is not the points'
STRAIGHT = np.radians(20)  # a corner turning less than this ...
BUMP = 2.5  # ... whose outline lies within this many cells of the line past it is no corner
MIN_THICKNESS = 2.5  # cells: a thinner region is a sheet's drawn wall, or a wall the shell proposals serve
SNAP = 1.5  # cells from a side within which its points are ...
SIDE_MIDDLE = 0.15  # ... along its middle (this share of its length off either end) ...
SIDE_POINTS = 6  # ... at least this many of them, which move it onto them, ...
SIDE_TURN = np.radians(10)  # ... turned at most this much
MOVE = 3.0  # cells a corner may move so
WALL = np.ones((3, 3), dtype=bool)  # the walls' thickness: every cell within 1.5 cells of a drawn one


def inside_cells(q: np.ndarray, low: np.ndarray, cell: float, shape: tuple[int, int]) -> np.ndarray:
    """(columns, rows) booleans: cell (i, j), spanning ``low + cell * (i, j)`` to ``+ cell``, is inside the
    boundary through the points ``q`` ((N, 2), x >= 0, ``low`` on x = 0), mirrored across the axis x = 0."""
    both = np.concatenate([q, q * [-1.0, 1.0]])
    k = min(LINKS + 1, len(both))
    dist, near = cKDTree(both).query(both, k=k)
    close = dist[:, 1:] <= GAP * cell
    # and across the axis to its mirror image when near it: near the axis a cap's points are sparse, each
    # one's nearest neighbours lying further out on its own side
    by_axis = q[:, 0] <= GAP * cell
    a = np.concatenate([np.repeat(both, k - 1, axis=0)[close.ravel()], q[by_axis]])
    b = np.concatenate([both[near[:, 1:].ravel()][close.ravel()], q[by_axis] * [-1.0, 1.0]])
    t = np.linspace(0.0, 1.0, int(np.ceil(2 * GAP)) + 1)[:, None, None]  # half a cell apart at most
    drawn = np.floor(((a + t * (b - a)).reshape(-1, 2) - low) / cell).astype(int)
    width, height = shape
    walls = np.zeros((2 * width, height), dtype=bool)  # columns -width .. width - 1
    walls[np.clip(drawn[:, 0] + width, 0, 2 * width - 1), np.clip(drawn[:, 1], 0, height - 1)] = True
    walls = ndimage.binary_dilation(walls, WALL)
    pieces, _ = ndimage.label(~walls)
    border = np.unique(np.concatenate([pieces[0], pieces[-1], pieces[:, 0], pieces[:, -1]]))
    outside = np.isin(pieces, border[border > 0])
    return ndimage.binary_erosion(~outside, WALL, border_value=0)[width:]


def outline(mask: np.ndarray) -> np.ndarray | None:
    """The counter-clockwise corner vertices (grid units, (column, row)) around the largest 4-connected
    inside piece of ``mask`` with its holes filled, or None when nothing is inside."""
    labels, count = ndimage.label(mask)
    if count == 0:
        return None
    sizes = np.bincount(labels.ravel())[1:]
    piece = ndimage.binary_fill_holes(labels == 1 + int(np.argmax(sizes)))
    padded = np.pad(piece, 1)
    width, height = piece.shape
    # each inside cell's edge towards an outside neighbour, directed with the inside on its left
    edges: dict[tuple[int, int], list[tuple[int, int]]] = {}
    for (di, dj), start, end in _EDGES:
        outside = ~padded[1 + di:1 + di + width, 1 + dj:1 + dj + height]
        for i, j in np.argwhere(piece & outside):
            edges.setdefault((i + start[0], j + start[1]), []).append((i + end[0], j + end[1]))
    return _chain(edges)


# (neighbour offset, edge start, edge end) per side of a cell, so that the cell lies left of the edge
_EDGES = (((0, -1), (0, 0), (1, 0)), ((1, 0), (1, 0), (1, 1)), ((0, 1), (1, 1), (0, 1)), ((-1, 0), (0, 1), (0, 0)))


def _chain(edges: dict[tuple[int, int], list[tuple[int, int]]]) -> np.ndarray:
    """The loop the directed unit edges make from the lowest-leftmost vertex, turning left where two leave
    one vertex (two cells meeting at a corner), reduced to its corners."""
    start = min(edges)
    loop = [start]
    heading = None
    here = start
    while True:
        options = edges[here]
        if len(options) > 1 and heading is not None:
            options.sort(key=lambda e: -_left_turn(heading, (e[0] - here[0], e[1] - here[1])))
        nxt = options.pop(0)
        heading = (nxt[0] - here[0], nxt[1] - here[1])
        here = nxt
        if here == start:
            break
        loop.append(here)
    v = np.array(loop, dtype=float)
    before, after = v - np.roll(v, 1, axis=0), np.roll(v, -1, axis=0) - v
    turning = np.abs(before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0]) > 0
    return v[turning]


def _left_turn(a: tuple[int, int], b: tuple[int, int]) -> int:
    """+1 for a left turn from direction a to b, 0 straight on, -1 right."""
    return int(np.sign(a[0] * b[1] - a[1] * b[0]))


def revolved_section(hr: np.ndarray) -> tuple[np.ndarray, bool] | None:
    """The (radius, height) outline of the region a solid of revolution's section points ``hr`` enclose, as
    ``(corners, closed)``: from the axis at the bottom round to the axis at the top when the region reaches
    the axis (``closed`` False), else a closed loop; None where the region is thinner than MIN_THICKNESS (a
    sheet encloses nothing), the outline strays from the points or takes over MAX_CORNERS corners."""
    if len(hr) < 20:
        return None
    extent = float(np.ptp(hr, axis=0).max())
    if not extent > 0:
        return None
    cell = extent / CELLS
    low = np.array([0.0, hr[:, 1].min() - MARGIN * cell])
    shape = (int(np.ceil(hr[:, 0].max() / cell)) + MARGIN, int(np.ceil(np.ptp(hr[:, 1]) / cell)) + 2 * MARGIN)
    loop = outline(inside_cells(hr, low, cell, shape))
    if loop is None or _thickness(loop) < MIN_THICKNESS:
        return None
    on_axis = loop[:, 0] == 0
    curve = _off_axis_run(loop, on_axis) if on_axis.sum() >= 2 else None
    closed = curve is None
    if closed:
        curve = np.vstack([loop, loop[:1]])
    keep = greedy_knots(curve, len(curve), TOLERANCE)  # every corner the tolerance needs, then counted
    corners = _straightened(low + cell * curve[keep], closed, cell)
    if len(corners) > MAX_CORNERS or not _seen(low + cell * curve, hr, cell):
        return None
    return _snapped(corners, closed, hr, cell), closed


def _snapped(corners: np.ndarray, closed: bool, hr: np.ndarray, cell: float) -> np.ndarray:
    """The corners where the sides, each moved onto the points along its middle, meet: a grid outline lies up
    to a cell outside the points. A side with few points near it, or a corner that would move more than MOVE
    cells, stays."""
    count = len(corners)
    sides = []
    for k in range(count if closed else count - 1):
        a, b = corners[k], corners[(k + 1) % count]
        length = float(np.linalg.norm(b - a))
        u = (b - a) / max(length, 1e-12)
        rel = hr - a
        t, off = rel @ u, rel @ np.array([-u[1], u[0]])
        near = (t > SIDE_MIDDLE * length) & (t < (1 - SIDE_MIDDLE) * length) & (np.abs(off) <= SNAP * cell)
        if near.sum() < SIDE_POINTS:
            sides.append((a, u))
            continue
        spread = hr[near] - hr[near].mean(axis=0)
        d = np.linalg.svd(spread, full_matrices=False)[2][0]
        d = d * np.sign(d @ u)
        if d @ u < np.cos(SIDE_TURN):
            d = u
        normal = np.array([-d[1], d[0]])
        sides.append((a + normal * float(np.median((hr[near] - a) @ normal)), d))
    # each corner where the sides before and after it meet; an open outline's ends where its first and last
    # sides meet the axis
    befores, afters = (sides[-1:] + sides[:-1], sides) if closed else ([_AXIS] + sides, sides + [_AXIS])
    out = corners.copy()
    for k, (before, after) in enumerate(zip(befores, afters, strict=True)):
        meet = _meeting(before, after)
        if meet is not None and np.linalg.norm(meet - corners[k]) <= MOVE * cell:
            out[k] = meet
    if not closed:
        out[[0, -1], 0] = 0.0
    return out


_AXIS = (np.zeros(2), np.array([0.0, 1.0]))  # the line x = 0 (point, direction)


def _meeting(one: tuple[np.ndarray, np.ndarray], other: tuple[np.ndarray, np.ndarray]) -> np.ndarray | None:
    """Where two lines (point, direction) cross, or None when they are all but parallel."""
    (p, d), (q, e) = one, other
    cross = d[0] * e[1] - d[1] * e[0]
    if abs(cross) < np.sin(np.radians(5)):
        return None
    w = q - p
    return p + d * (w[0] * e[1] - w[1] * e[0]) / cross


def _thickness(loop: np.ndarray) -> float:
    """A closed polygon's mean thickness: twice its area over its perimeter (cells, for a grid outline)."""
    return 2.0 * polygon_area(loop) / float(np.linalg.norm(np.roll(loop, -1, axis=0) - loop, axis=1).sum())


def _straightened(corners: np.ndarray, closed: bool, cell: float) -> np.ndarray:
    """``corners`` (a closed loop's first one repeated at its end) without the corners the outline barely
    turns at (under STRAIGHT) and lies within BUMP cells of the line past them: the staircase's cells
    jitter a side by a cell, which the simplification keeps as a kink. The open outline's ends stay."""
    c = corners[:-1] if closed else corners
    while len(c) > (3 if closed else 2):
        inner = np.arange(len(c)) if closed else np.arange(1, len(c) - 1)
        before, after = c[inner] - c[inner - 1], c[(inner + 1) % len(c)] - c[inner]
        cos = np.einsum("ij,ij->i", before, after) / np.maximum(
            np.linalg.norm(before, axis=1) * np.linalg.norm(after, axis=1), 1e-12)
        chord = c[(inner + 1) % len(c)] - c[inner - 1]
        off = np.abs(chord[:, 0] * before[:, 1] - chord[:, 1] * before[:, 0]) / np.maximum(
            np.linalg.norm(chord, axis=1), 1e-12)
        bends = np.where((cos > np.cos(STRAIGHT)) & (off <= BUMP * cell), cos, -np.inf)
        if not np.isfinite(bends).any():
            break
        c = np.delete(c, inner[int(np.argmax(bends))], axis=0)
    return c


def _off_axis_run(loop: np.ndarray, on_axis: np.ndarray) -> np.ndarray | None:
    """The loop's vertices from the lower end of its longest stretch along the axis round to the upper end
    (the counter-clockwise loop goes down the axis, so the stretch's last vertex is the bottom), or None when
    it only touches the axis."""
    k = len(loop)
    # rotate so the loop starts just after an off-axis vertex; runs are then contiguous
    shift = int(np.flatnonzero(~on_axis)[0]) if (~on_axis).any() else 0
    order = np.roll(np.arange(k), -shift)
    runs: list[list[int]] = []
    for idx in order:
        if on_axis[idx]:
            if runs and runs[-1][-1] == (idx - 1) % k:
                runs[-1].append(idx)
            else:
                runs.append([idx])
    longest = max(runs, key=lambda r: abs(loop[r[0], 1] - loop[r[-1], 1]))
    bottom, top = longest[-1], longest[0]
    if loop[top, 1] <= loop[bottom, 1]:
        return None
    steps = (top - bottom) % k
    return loop[(bottom + np.arange(steps + 1)) % k]


def _seen(curve: np.ndarray, hr: np.ndarray, cell: float) -> bool:
    """Whether SEEN_SHARE of the outline off the axis (sampled a cell apart) lies within ON_POINTS cells of
    a point."""
    along = resample(curve, int(arc_length(curve)[-1] / cell) + 2)
    along = along[along[:, 0] > 0.5 * cell]
    if len(along) == 0:
        return False
    dist, _ = cKDTree(hr).query(along)
    return float(np.mean(dist <= ON_POINTS * cell)) >= SEEN_SHARE
