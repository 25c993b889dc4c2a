"""Arrays -> a baked primitive repeated by ``array_1d`` / ``array_2d`` / ``array_rotate``: connected pieces of
the points, the congruent ones (equal point share and extents), their centres on a line or a grid at equal
spacing or round an axis at equal turns (a stool's legs, a wheel's spokes, a gear's teeth), and a box /
cylinder / ellipsoid fitted to the pieces moved onto the first."""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize
from scipy.spatial import cKDTree

from inference.reconstruct.families.base import FAILURES, Proposal, guarded
from inference.reconstruct.geometry.closed_form import fit_circle
from inference.reconstruct.geometry.frames import frame_with_z, principal_axes, quat
from inference.reconstruct.geometry.moment_fits import primitive_fits
from inference.reconstruct.geometry.neighbourhoods import linked_sets
from inference.reconstruct.geometry.sdf_fits import distance
from inference.reconstruct.literals import num, vec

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
MIN_RING = 3          # pieces round an axis: at least this many in a full ring,
MIN_ARC = 4           # ... and this many on an arc (any three congruent pieces in a wedge would be one)
MAX_RADIUS = 2.0      # a ring's radius at most this many times its centres' spread
AXIS_SNAP = 2.0       # degrees: a ring's axis this near a world axis is that axis
# the world axes as array_rotate's rotation_axis (Z turned by these π-unit XYZ angles); Z is the default
WORLD_AXES = {0: [0.0, 0.5, 0.0], 1: [-0.5, 0.0, 0.0], 2: None}
SYMMETRY_POINTS = 2000  # points the ring's axis is refined on (the pieces' centres place it a degree or two off)
RING_FIT = 2.0  # point spacings: the points turned by one step land this near the points (median), or the
# pieces are alike in size only, not copies (legs cut with bits of their stretchers, a footrest's short rung)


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


def lattice(centres: np.ndarray, size: float, pieces_at: list[np.ndarray] | None = None
            ) -> tuple[np.ndarray, list[int], list[np.ndarray], float] | None:
    """(origin centre, counts, offsets, the farthest centre's distance from its node in piece sizes) of a line
    or grid through ``centres``, or None when uneven. With the pieces' points (``pieces_at``), levels along
    an axis are told apart by the pieces' extent along it where that is under their size."""
    c, axes, var = principal_axes(centres)
    spread = np.sqrt(np.maximum(var, 0))
    tol = 0.5 * size
    dims = 1 if spread[1] < COLLINEAR * spread[0] or spread[1] < tol / 2 else 2
    counts, offsets, start = [], [], c.copy()
    for k in range(dims):
        # levels apart by more than half a piece's extent along the axis: long slats stacked closer than
        # their length (a louvred window's) are still a row
        along = tol if pieces_at is None else 0.5 * float(np.median([np.ptp(q @ axes[k]) for q in pieces_at]))
        levels = _levels((centres - c) @ axes[k], min(tol, along))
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


def ring_of(p: np.ndarray, groups: list[np.ndarray], rng: np.random.Generator) -> list[Proposal]:
    """``array_rotate`` proposals for ``p`` split into the given pieces (index sets: parts already told apart,
    which may touch, as a star base's legs do at its hub) when all are congruent and round an axis, or []."""
    try:
        if len(congruent(p, groups)) < len(groups):
            return []
        centres, size = _placed(p, groups)
        turned = ring(centres, size) if size > 0 else None
        return [] if turned is None else _ring_array(p, groups, size, rng, *turned)
    except FAILURES:
        return []


def _placed(p: np.ndarray, groups: list[np.ndarray]) -> tuple[np.ndarray, float]:
    """The pieces' centres and their median size (longest side)."""
    centres = np.array([p[g].mean(axis=0) for g in groups])
    return centres, float(np.median([np.ptp(p[g], axis=0).max() for g in groups]))


def _fit(p: np.ndarray, _n: np.ndarray, rng: np.random.Generator) -> list[Proposal]:
    groups = congruent(p, pieces(p))
    if len(groups) < 2:
        return []
    centres, size = _placed(p, groups)
    if not size > 0:  # pieces of one point each (duplicated points) make no element
        return []
    found = lattice(centres, size, [p[g] for g in groups])
    if found is None:
        turned = ring(centres, size)
        return joined(p, groups) if turned is None else _ring_array(p, groups, size, rng, *turned)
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
    # a row that is only nearly straight (a curve's, a bend's): the pieces one by one too
    return out + joined(p, groups, _likeliest(fits, stacked))


def _likeliest(fits: list, stacked: np.ndarray) -> list[int]:
    """The JOINED_KINDS elements of ``fits`` nearest the stacked pieces (mean distance), by index."""
    return sorted(range(len(fits)), key=lambda k: float(np.mean(np.abs(distance(fits[k], stacked)))))[:JOINED_KINDS]


def ring(centres: np.ndarray, size: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float] | None:
    """(origin on the axis, unit axis, the centres' order round it, the turn between neighbours in radians)
    when ``centres`` lie on one circle at equal turns (a full ring or an arc of one), each within ON_LATTICE
    of ``size`` and of the step between neighbours of its place, else None."""
    if len(centres) < MIN_RING:
        return None
    c, axes, _ = principal_axes(centres)
    axis = _snapped(axes[2], 0.0)
    u, v = frame_with_z(axis)[:, :2].T
    local = centres - c
    xy = np.column_stack([local @ u, local @ v])
    middle, radius = fit_circle(xy)
    if not ON_LATTICE * size < radius < MAX_RADIUS * float(np.ptp(xy, axis=0).max()):
        return None  # pieces crowded round a point, or a circle so wide its arc is a row
    angle = np.arctan2(xy[:, 1] - middle[1], xy[:, 0] - middle[0])
    order = np.argsort(angle)
    gaps = np.diff(np.concatenate([angle[order], angle[order[:1]] + 2 * np.pi]))
    widest = int(np.argmax(gaps))
    order = np.roll(order, -(widest + 1))  # from the piece after the widest gap (an arc's start)
    arc = gaps[widest] > 1.5 * np.median(gaps)
    if arc and len(centres) < MIN_ARC:
        return None
    steps = np.delete(gaps, widest) if arc else gaps
    turn = float(np.mean(steps))
    origin = c + middle[0] * u + middle[1] * v
    a0 = angle[order[0]]
    k = np.arange(len(centres))
    places = origin + radius * (np.cos(a0 + k * turn)[:, None] * u + np.sin(a0 + k * turn)[:, None] * v)
    height = local[order] @ axis
    off = np.linalg.norm(places + np.outer(height, axis) - centres[order], axis=1)  # in the ring's plane
    reach = ON_LATTICE * min(size, 2 * radius * np.sin(turn / 2))  # of a piece, and of the step between two
    if np.ptp(height) > reach or off.max() > reach:
        return None
    return origin, axis, order, turn


def _snapped(axis: np.ndarray, degrees: float = AXIS_SNAP) -> np.ndarray:
    """``axis`` with a positive largest component, or that world axis where within ``degrees`` of it."""
    axis = axis / np.linalg.norm(axis)
    k = int(np.argmax(np.abs(axis)))
    axis = axis * np.sign(axis[k])
    if axis[k] >= np.cos(np.radians(degrees)):
        return np.eye(3)[k]
    return axis


def _symmetric(p: np.ndarray, origin: np.ndarray, axis: np.ndarray, turn: float, rng: np.random.Generator,
               size: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(origin, axis, misfit) refined so that the points turned by ``turn`` about the axis land on the points
    (mean distance, Nelder-Mead over the axis' tilt and the origin's shift across it), the axis then snapped;
    the misfit is the median distance of the turned points from the points, in point spacings."""
    tree = cKDTree(p)
    sample = p[rng.choice(len(p), min(len(p), SYMMETRY_POINTS), replace=False)]
    spacing = float(np.median(tree.query(sample, 2)[0][:, 1]))
    frame = frame_with_z(axis)
    u, v = frame[:, 0], frame[:, 1]

    def placed(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        a = axis + x[0] * u + x[1] * v
        return origin + size * (x[2] * u + x[3] * v), a / np.linalg.norm(a)

    def misfit(x: np.ndarray) -> float:
        o, a = placed(x)
        return float(np.mean(tree.query(_turned(sample, o, a, turn))[0]))

    start = np.diag([0.03, 0.03, 0.03, 0.03])
    found = minimize(misfit, np.zeros(4), method="Nelder-Mead",
                     options={"initial_simplex": np.vstack([np.zeros(4), start]), "xatol": 1e-4, "fatol": 1e-7})
    o, a = placed(found.x)
    a = _snapped(a)
    return o, a, float(np.median(tree.query(_turned(sample, o, a, turn))[0])) / max(spacing, 1e-12)


def _turned(points: np.ndarray, origin: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """``points`` turned by ``angle`` (radians, right-handed) about the axis through ``origin``."""
    d = points - origin
    along = np.outer(d @ axis, axis)
    across = d - along
    return origin + along + np.cos(angle) * across + np.sin(angle) * np.cross(axis, across)


def _ring_array(p: np.ndarray, groups: list[np.ndarray], size: float, rng: np.random.Generator, origin: np.ndarray,
                axis: np.ndarray, order: np.ndarray, turn: float) -> list[Proposal]:
    """The element fitted to all pieces turned back onto the first, repeated by ``array_rotate``, and the pieces
    one by one in the two likeliest elements; the pieces one by one only where one turn does not carry the
    pieces onto each other (RING_FIT)."""
    origin, axis, misfit = _symmetric(np.concatenate([p[g] for g in groups]), origin, axis, turn, rng, size)
    if misfit > RING_FIT:
        return joined(p, groups)
    stacked = np.concatenate([_turned(p[groups[g]], origin, axis, -k * turn) for k, g in enumerate(order)])
    world = next((k for k, a in enumerate(np.eye(3)) if np.array_equal(axis, a)), None)
    if world is not None:
        value = WORLD_AXES[world]
        frame = "" if value is None else f", rotation_axis={vec(value)}"
    else:
        frame = f", rotation_axis={vec(quat(frame_with_z(axis)))}, rotation_mode='QUATERNION'"
    arr = (f"array_rotate(name='part', count={len(order)}, rotation_angle={num(turn / np.pi)}, "
           f"rotation_origin={vec(origin)}{frame})")
    fits = primitive_fits(stacked)
    out = [Proposal(FAMILY, f"{fit.call('part', apply=True)}\n{arr}\n", f"ring of {len(order)} {fit.kind}")
           for fit in fits]
    # the pieces one by one too: a ring's pieces are alike within CONGRUENT, not always one element (a stool's
    # footrest ring, one rung shortened where a rod passes)
    return out + joined(p, groups, _likeliest(fits, stacked))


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
