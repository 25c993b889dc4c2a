"""Arrays -> a baked primitive repeated by ``array_1d`` / ``array_2d``: connected pieces of the points, the
congruent ones (equal point share and extents), their centres on a line or a grid at equal spacing, and a
box / cylinder / ellipsoid fitted to the first piece."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.geometry.frames import principal_axes
from inference.reconstruct.geometry.moment_fits import primitive_fits
from inference.reconstruct.geometry.neighbourhoods import linked_sets
from inference.reconstruct.geometry.sdf_fits import distance
from inference.reconstruct.literals import vec

FAMILY = "array"
MAX_POINTS = 16384  # all of a part: subsampled, the gaps between close pieces close up
LINK = 3.0            # points closer than LINK x the median neighbour spacing are in one piece
MIN_SHARE = 0.01      # pieces with fewer points than this share of the cloud are noise
CONGRUENT = 0.35      # relative tolerance on point count and extents between congruent pieces
SPACING = 0.2         # relative tolerance on the spacing of consecutive centres
MAX_JOINED = 24       # at most this many pieces are written out one by one
COLLINEAR = 0.1       # centres' second spread below this share of the first: a line, not a grid
ON_LATTICE = 0.25     # every centre within this share of a piece's size of its lattice node (else a bent row)
STRAY = 0.1           # a centre this far from its node (piece sizes; regular rows stay under 0.07) ...
JOINED_KINDS = 2      # ... and the pieces are also proposed one by one, in this many element kinds


def pieces(p: np.ndarray) -> list[np.ndarray]:
    """Index sets of the connected pieces of ``p`` (radius graph), largest first, noise dropped."""
    tree = cKDTree(p)
    d, _ = tree.query(p, 2)
    radius = LINK * float(np.median(d[:, 1]))
    out = [ix for ix in linked_sets(p, radius) if len(ix) >= MIN_SHARE * len(p)]
    return sorted(out, key=len, reverse=True)


def congruent(p: np.ndarray, groups: list[np.ndarray]) -> list[np.ndarray]:
    """The pieces alike the median piece in point count and sorted principal extents."""
    if len(groups) < 2:
        return []
    counts = np.array([len(g) for g in groups], float)
    ext = np.array([np.sort(np.sqrt(np.maximum(principal_axes(p[g])[2], 0)))[::-1] for g in groups])
    mc, me = np.median(counts), np.median(ext, axis=0)
    keep = (np.abs(counts - mc) <= CONGRUENT * mc) & np.all(np.abs(ext - me) <= CONGRUENT * me + 1e-6, axis=1)
    return [g for g, k in zip(groups, keep, strict=True) if k]


def _levels(u: np.ndarray, tol: float) -> np.ndarray:
    """Centres of the groups of sorted 1D values separated by gaps above ``tol``."""
    order = np.sort(u)
    cuts = np.flatnonzero(np.diff(order) > tol) + 1
    return np.array([g.mean() for g in np.split(order, cuts)])


def _even(levels: np.ndarray) -> bool:
    if len(levels) < 2:
        return True
    gaps = np.diff(levels)
    return bool(np.all(np.abs(gaps - gaps.mean()) <= SPACING * gaps.mean()))


def lattice(centres: np.ndarray, size: float) -> tuple[np.ndarray, list[int], list[np.ndarray], float] | None:
    """(origin centre, counts, offsets, the farthest centre's distance from its node in piece sizes) of a line
    or grid through ``centres``, or None when uneven."""
    c, axes, var = principal_axes(centres)
    spread = np.sqrt(np.maximum(var, 0))
    tol = 0.5 * size
    dims = 1 if spread[1] < COLLINEAR * spread[0] or spread[1] < tol / 2 else 2
    counts, offsets, start = [], [], c.copy()
    for k in range(dims):
        levels = _levels((centres - c) @ axes[k], tol)
        if not _even(levels):
            return None
        counts.append(len(levels))
        step = (levels[-1] - levels[0]) / max(len(levels) - 1, 1)
        offsets.append(axes[k] * step)
        start = start + axes[k] * levels[0]
    if int(np.prod(counts)) != len(centres):
        return None
    steps = np.stack(np.meshgrid(*[np.arange(n) for n in counts], indexing="ij"), axis=-1).reshape(-1, dims)
    nodes = start + steps @ np.array(offsets)
    off = float(cKDTree(nodes).query(centres)[0].max()) / size
    if off > ON_LATTICE:
        return None
    return start, counts, offsets, off


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    """Array proposals (box / cylinder / ellipsoid element) or [] when the points are not congruent pieces
    at regular spacing."""
    return guarded(_fit, points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, _n: np.ndarray, rng: np.random.Generator) -> list[Proposal]:
    groups = congruent(p, pieces(p))
    if len(groups) < 2:
        return []
    centres = np.array([p[g].mean(axis=0) for g in groups])
    size = float(np.median([np.ptp(p[g], axis=0).max() for g in groups]))
    if not size > 0:  # pieces of one point each (duplicated points) make no element
        return []
    found = lattice(centres, size)
    if found is None:
        return joined(p, groups)
    start, counts, offsets, off = found
    first = int(np.argmin(np.linalg.norm(centres - start, axis=1)))
    # The element is fitted to all pieces moved onto the first (less noise than one piece), where the first
    # piece is, so the array grows from there.
    stacked = np.concatenate([p[g] - centres[k] + centres[first] for k, g in enumerate(groups)])
    if len(counts) == 1:
        arr = (f"array_1d(name='part', fit_type='FIXED_COUNT', count={counts[0]}, "
               f"constant_offset={vec(offsets[0])})")
    else:
        arr = (f"array_2d(name='part', fit_type_1='FIXED_COUNT', fit_type_2='FIXED_COUNT', count_1={counts[0]}, "
               f"count_2={counts[1]}, constant_offset_1={vec(offsets[0])}, constant_offset_2={vec(offsets[1])})")
    shape = "x".join(str(c) for c in counts)
    fits = primitive_fits(stacked)
    out = [Proposal(FAMILY, f"{fit.call('part', apply=True)}\n{arr}\n", f"{shape} array of {fit.kind}")
           for fit in fits]
    if off <= STRAY:
        return out
    # a row that is only nearly straight (a curve's, a bend's): the pieces one by one too, in the elements
    # likeliest by their distance to the stacked pieces
    ranked = sorted(range(len(fits)), key=lambda k: float(np.mean(np.abs(distance(fits[k], stacked)))))
    return out + joined(p, groups, ranked[:JOINED_KINDS])


def joined(p: np.ndarray, groups: list[np.ndarray], which: list[int] | None = None) -> list[Proposal]:
    """Congruent pieces off a straight line or grid (bent or curved rows): one primitive per piece, joined;
    ``which`` picks elements by their index in ``primitive_fits`` (all by default)."""
    if len(groups) > MAX_JOINED:
        return []
    fits = [primitive_fits(p[g]) for g in groups]
    names = [f"part_piece{i + 1}" for i in range(len(groups))]
    out = []
    for k in range(len(fits[0])) if which is None else which:
        kind = fits[0][k].kind
        calls = "\n".join(f[k].call(name, apply=True) for f, name in zip(fits, names, strict=True))
        out.append(Proposal(FAMILY, f"{calls}\njoin_obj(name='part', seq_name={names})\n",
                            f"{len(groups)} {kind} pieces off a line, joined"))
    return out
