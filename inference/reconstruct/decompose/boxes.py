"""Box-first decomposition of objects built of panels and blocks (furniture, cases, frames).

Touching boxes defeat a decomposition that grows pieces from small chunks: a chunk at a seam straddles both
boxes, and the union of two touching boxes is explained by one box about as well as by two when they are
flush. Here the boxes are found whole instead, in the frame the cloud's normals are densest along:

1. planar facets: the points whose normal lies along a frame axis, split by their level along it and into
   connected in-plane pieces;
2. box hypotheses: a facet and an opposite-facing facet below it whose rectangles overlap span a box;
3. each hypothesis grows to the points it explains: near its surface (inside up to a rounded edge's depth)
   with the normal of the face they are near; a box must have each face covered by the points it
   explains (so no box spans a gap or stands on an open side);
   and one that holds a surface parallel to its faces is several boxes stacked or in a row;
4. greedy: the box explaining the most points (enough of them) is kept, its points taken, and again.

What no box explains (cylinders, tilted parts, curved shells) is left to the chunk-and-merge decomposition.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.geometry.neighbourhoods import linked_sets, median_spacing

FRAME_COS = 0.97  # normals within ~14 degrees count towards a frame direction
FRAME_SHARE = 0.3  # share of the normals along the frame's axes needed to look for boxes at all
FACE_COS = 0.9  # a point lies on a facet of axis e when |n·e| exceeds this
LEVEL_GAP = 1.0  # spacings between two planes' levels
OVERLAP = 0.5  # overlap of two opposite facets' rectangles (of the smaller) to span a box
TOL_OUT = 1.5  # spacings outside a box's surface a point it explains may lie
TOL_IN = 3.0  # spacings inside (a rounded edge's points lie inside its sharp box)
SIDE_REACH = 0.5  # of a box's smallest size: how far beyond its rectangle its rounded sides may lie
NORMAL_AGREE = 0.6  # cos between a point's normal and the face it is near
COVER_CELL = 2.5  # spacings: the grid cell of the face coverage test
COVERAGE = 0.4  # share of each face's cells that explained points must reach
INTERIOR_SHARE = 0.05  # of a box's points: parallel surface inside it that makes it a stack of two
STACK_DEPTH = 1.0  # spacings inside a box from which a parallel surface is not one of its own faces
THINNEST = 0.5  # spacings: the thinnest box (opposite faces closer are two parts' faces where they touch)
MIN_BOX = 30  # points a kept box must explain
MIN_FACET = 6  # points of a facet
MAX_BOXES = 40
BOX_POINTS = 8192  # points the boxes are looked for on (thin panels need a dense cloud)
LINK = 3.0  # spacings that link a facet's points


@dataclass
class Facet:
    axis: int
    sign: float
    level: float
    lo: np.ndarray  # (3,) the facet's extent in frame coordinates (its own axis: the level)
    hi: np.ndarray
    count: int


def manhattan_frame(normals: np.ndarray, rng: np.random.Generator) -> np.ndarray | None:
    """Rows: three orthonormal directions the normals cluster along (the densest first), or None when too few
    normals lie along any such frame."""
    folded = fold_normals(normals)
    first = _densest(folded, np.ones(len(folded), bool), rng)
    if first is None:
        return None
    across = np.abs(folded @ first) < np.sqrt(1 - FRAME_COS ** 2)
    second = _densest(folded, across, rng)
    if second is None:
        return None
    second = second - first * (first @ second)
    second /= np.linalg.norm(second)
    frame = np.array([first, second, np.cross(first, second)])
    along = np.max(np.abs(normals @ frame.T), axis=1) > FRAME_COS
    return frame if along.mean() >= FRAME_SHARE else None


def fold_normals(normals: np.ndarray) -> np.ndarray:
    """Normals turned onto one hemisphere (a direction and its opposite are the same axis)."""
    big = np.argmax(np.abs(normals), axis=1)
    return normals * np.where(normals[np.arange(len(normals)), big] < 0, -1.0, 1.0)[:, None]


def _densest(folded: np.ndarray, allowed: np.ndarray, rng: np.random.Generator, tries: int = 200) -> np.ndarray | None:
    """The mean of the largest cluster of (folded) normals among ``allowed`` around one of them."""
    index = np.flatnonzero(allowed)
    if len(index) < MIN_FACET:
        return None
    probe = rng.choice(index, min(tries, len(index)), replace=False)
    near = np.abs(folded[probe] @ folded[index].T) > FRAME_COS
    best = int(np.argmax(near.sum(axis=1)))
    members = folded[index[near[best]]]
    signs = np.where(members @ folded[probe[best]] < 0, -1.0, 1.0)
    mean = (members * signs[:, None]).sum(axis=0)
    return mean / np.linalg.norm(mean)


def facets(x: np.ndarray, n: np.ndarray, spacing: float, radius: float) -> list[Facet]:
    """Planar facets of points ``x`` with normals ``n`` (both in the frame's coordinates)."""
    out = []
    for axis in range(3):
        for sign in (1.0, -1.0):
            on = np.flatnonzero(sign * n[:, axis] > FACE_COS)
            if len(on) < MIN_FACET:
                continue
            order = on[np.argsort(x[on, axis])]
            breaks = np.flatnonzero(np.diff(x[order, axis]) > LEVEL_GAP * spacing) + 1
            for level in np.split(order, breaks):
                if len(level) < MIN_FACET:
                    continue
                for piece in _touching(x[level], linked_sets(x[level], radius), axis, radius):
                    if len(piece) < MIN_FACET:
                        continue
                    pts = x[level[piece]]
                    lo, hi = pts.min(axis=0), pts.max(axis=0)
                    height = float(np.median(pts[:, axis]))
                    lo[axis] = hi[axis] = height
                    out.append(Facet(axis, sign, height, lo, hi, len(piece)))
    return out


def _touching(points: np.ndarray, pieces: list[np.ndarray], axis: int, gap: float) -> list[np.ndarray]:
    """Coplanar pieces joined while their rectangles overlap or lie within ``gap`` (a face the sampling
    left a seam in, or that another part's edge crosses, is one facet)."""
    others = [a for a in range(3) if a != axis]
    pieces = list(pieces)
    rects = [(points[p][:, others].min(axis=0), points[p][:, others].max(axis=0)) for p in pieces]
    joined = True
    while joined:
        joined = False
        for i in range(len(pieces)):
            for j in range(i + 1, len(pieces)):
                (lo_i, hi_i), (lo_j, hi_j) = rects[i], rects[j]
                if np.all(lo_i <= hi_j + gap) and np.all(lo_j <= hi_i + gap):
                    pieces[i] = np.concatenate([pieces[i], pieces.pop(j)])
                    rects[i] = (np.minimum(lo_i, rects[j][0]), np.maximum(hi_i, rects.pop(j)[1]))
                    joined = True
                    break
            if joined:
                break
    return pieces


def hypotheses(found: list[Facet], thinnest: float) -> list[tuple[np.ndarray, np.ndarray, int]]:
    """(lo, hi, spanning axis) boxes spanned by a facet and an opposite-facing facet on its inner side whose rectangles
    overlap, at least ``thinnest`` apart (the box: their rectangles' intersection between their levels)."""
    out = []
    for top in found:
        if top.sign < 0:
            continue
        for bottom in found:
            # two touching parts' faces at their contact plane face apart at one level: no box between them
            if bottom.axis != top.axis or bottom.sign > 0 or top.level - bottom.level < thinnest:
                continue
            lo, hi = np.maximum(top.lo, bottom.lo), np.minimum(top.hi, bottom.hi)
            others = [a for a in range(3) if a != top.axis]
            if np.any(hi[others] <= lo[others]):
                continue
            inter = np.prod(hi[others] - lo[others])
            smaller = min(np.prod(top.hi[others] - top.lo[others]), np.prod(bottom.hi[others] - bottom.lo[others]))
            if inter < OVERLAP * smaller:
                continue
            lo[top.axis], hi[top.axis] = bottom.level, top.level
            out.append((lo, hi, top.axis))
    return out


def explained(x: np.ndarray, n: np.ndarray, lo: np.ndarray, hi: np.ndarray, inside: float,
              outside: float) -> np.ndarray:
    """Mask of the points on the box's surface (within ``inside`` under it or ``outside`` over it) whose normal
    agrees with the box's outward direction there."""
    centre, half = (lo + hi) / 2, (hi - lo) / 2
    rel = x - centre
    q = np.abs(rel) - half
    out = np.maximum(q, 0.0)
    dist_out = np.linalg.norm(out, axis=1)
    beyond = dist_out > 0
    face = np.argmax(q, axis=1)
    expected = np.zeros_like(x)
    expected[np.arange(len(x)), face] = np.sign(rel[np.arange(len(x)), face])
    if np.any(beyond):
        direction = out[beyond] * np.sign(rel[beyond])
        expected[beyond] = direction / dist_out[beyond, None]
    depth = np.where(beyond, -dist_out, -q.max(axis=1))  # > 0 inside
    near = np.where(beyond, dist_out <= outside, depth <= inside)
    return near & (np.einsum("ij,ij->i", n, expected) > NORMAL_AGREE)


def stacked(x: np.ndarray, n: np.ndarray, lo: np.ndarray, hi: np.ndarray, explains: int, depth: float) -> bool:
    """Whether a box holds a surface parallel to its faces deeper than ``depth`` in it (a shelf between the
    books above it and the board below, the sides of cushions in a row): then it is several boxes, not one."""
    inside = np.all((x > lo + depth) & (x < hi - depth), axis=1) & (np.max(np.abs(n), axis=1) > FACE_COS)
    return np.count_nonzero(inside) > INTERIOR_SHARE * explains


def covered(x: np.ndarray, lo: np.ndarray, hi: np.ndarray, cell: float) -> bool:
    """Whether the points explaining a box cover each of its six faces (COVERAGE of the face's grid cells)."""
    for axis in range(3):
        others = [a for a in range(3) if a != axis]
        size = np.maximum(np.ceil((hi[others] - lo[others]) / cell), 1).astype(int)
        for level in (lo[axis], hi[axis]):
            on = np.abs(x[:, axis] - level) <= cell
            if not np.any(on):
                return False
            ij = np.clip(((x[on][:, others] - lo[others]) / cell).astype(int), 0, size - 1)
            cells = len(np.unique(ij[:, 0] * size[1] + ij[:, 1]))
            if cells < COVERAGE * size[0] * size[1]:
                return False
    return True


def with_sides(lo: np.ndarray, hi: np.ndarray, axis: int, found: list[Facet],
               spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """A hypothesis's extents across its spanning axis moved to its side facets: facets facing out along
    another axis, near its rectangle's edge (a rounded box's flat sides lie beyond its flat top's rectangle,
    by up to half its smallest size) and no larger than its cross-section (a neighbour's wall is not a side)."""
    lo, hi = lo.copy(), hi.copy()
    reach = max(TOL_OUT * spacing, SIDE_REACH * float(np.min(hi - lo)))
    slack = TOL_OUT * spacing
    for side in [a for a in range(3) if a != axis]:
        across = [a for a in range(3) if a != side]
        area = np.prod(hi[across] - lo[across] + 2 * reach)
        new_lo, new_hi = lo[side], hi[side]
        for f in found:
            if f.axis != side:
                continue
            edge = hi[side] if f.sign > 0 else lo[side]
            if not -slack <= f.sign * (f.level - edge) <= reach:
                continue
            inter = np.prod(np.clip(np.minimum(f.hi[across], hi[across] + reach)
                                    - np.maximum(f.lo[across], lo[across] - reach), 0, None))
            own = np.prod(np.maximum(f.hi[across] - f.lo[across], spacing))
            if inter < OVERLAP * own or own > area:
                continue
            if f.sign > 0:
                new_hi = max(new_hi, f.level)
            else:
                new_lo = min(new_lo, f.level)
        lo[side], hi[side] = new_lo, new_hi
    return lo, hi


def extract_boxes(points: np.ndarray, normals: np.ndarray, spacing: float, radius: float,
                  rng: np.random.Generator) -> list[np.ndarray]:
    """Point indices of each box found (largest first); the points of no box are in none."""
    frame = manhattan_frame(normals, rng)
    if frame is None:
        return []
    x, n = points @ frame.T, normals @ frame.T
    found = facets(x, n, spacing, radius)
    grown = []
    for lo, hi, axis in hypotheses(found, THINNEST * spacing):
        lo, hi = with_sides(lo, hi, axis, found, spacing)
        mask = explained(x, n, lo, hi, TOL_IN * spacing, TOL_OUT * spacing)
        if not stacked(x, n, lo, hi, int(np.count_nonzero(mask)), STACK_DEPTH * spacing):
            grown.append((lo, hi, mask))
    free = np.ones(len(points), bool)
    boxes: list[np.ndarray] = []
    alive = np.ones(len(grown), bool)
    while len(boxes) < MAX_BOXES:
        counts = np.array([np.count_nonzero(mask & free) if ok else 0
                           for (_, _, mask), ok in zip(grown, alive, strict=True)])
        kept = None
        for k in np.argsort(-counts, kind="stable"):
            if counts[k] < MIN_BOX:
                break
            lo, hi, mask = grown[k]
            # the cover counts every point on the box (another box may have taken a shared face's points)
            if covered(x[mask], lo, hi, COVER_CELL * spacing):
                kept = k
                break
            alive[k] = False
        if kept is None:
            break
        take = grown[kept][2] & free
        boxes.append(np.flatnonzero(take))
        free &= ~take
        alive[kept] = False
    return boxes


def box_labels(points: np.ndarray, normals: np.ndarray, seed: int = 0) -> np.ndarray:
    """Per point, the index of the box it lies on (``extract_boxes`` on a subsample), -1 for none."""
    rng = np.random.default_rng(seed)
    pick = np.sort(rng.choice(len(points), BOX_POINTS, replace=False)) if len(points) > BOX_POINTS \
        else np.arange(len(points))
    tree = cKDTree(points[pick])
    spacing = median_spacing(points[pick], tree)
    labels = np.full(len(pick), -1)
    for k, index in enumerate(extract_boxes(points[pick], normals[pick], spacing, LINK * spacing, rng)):
        labels[index] = k
    return labels[tree.query(points)[1]]
