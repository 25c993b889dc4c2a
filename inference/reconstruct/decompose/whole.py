"""Whole-object candidate before decomposition: one solid of revolution for the revolved core of the object.

A vessel (bowl, vase, bottle, a mug's body) is one ``bezier_rotation``, which the primitive-driven merge never
reaches: it cuts a thin shell into patches. So the revolved core is tried first: about each principal axis,
the (height, radius) cells whose points go all round the axis (a handle, a spout or a box's flat face covers
a few angles only); the revolution proposer fits that core; its programs are executed, and the best one is
kept when it explains most of the object's points. The points it leaves unexplained (a handle) are
decomposed as usual. Decided by the executed surface, so it holds for any up axis and any units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.pointcloud import sample_surface
from inference.reconstruct.families import revolution
from inference.reconstruct.fit.scoring import Scorer
from inference.reconstruct.geometry.closed_form import cylinder_axes
from inference.reconstruct.geometry.frames import principal_axes

CELLS = 40  # (height, radius) cells along the object's size
SECTORS = 12  # angular sectors a cell's points are counted in
COVERED = 9  # sectors a cell's points (with its radial neighbours') must reach to count as revolved
QUARTERS = 4  # a core point has a point at its (height, radius) within MATCH spacings in every quarter turn
MATCH = 2.0
NEAR_AXIS = 1.5  # cells from the axis within which any cell counts as revolved (too few points to tell)
CORE_SHARE = 0.6  # the revolved core must hold this share of the points for a whole-object try
CENTRE_ROUNDS = 3  # refine the axis on its core this many times
SIDE_NORMAL = 0.7  # normals at least this far across the axis are a side wall's
TRIM_ROUNDS = 3
TRIM_KEEP = 0.7  # share of the side-wall normal lines kept in each round of the meeting point
MEETING_PULL = 1e-9  # of the normal lines' system's trace: the pull of the meeting point to the current centre
MIN_CORE = 0.2  # share of the points a core needs to refine an axis on
EXPLAIN_FAR = 4.0  # spacings from the executed surface within which a point is explained
EXPLAINED_SHARE = 0.85  # the revolution must explain this share of the object's points to be kept
# ... and this share of its executed surface must lie as near the points: a profile traced through a lamp's
# shade, pole and base at once spans a cone where there are no points (measured on training objects: vessels
# 0.975-1.0, lamps 0.41-0.87)
SURFACE_SHARE = 0.93
# a revolution whose surface lies this cleanly on the points may explain LOOSE_SHARE of them only: a wheel's
# tread lugs or a bolt head's flats are the rest, left to the parts around it
CLEAN_SURFACE = 0.95
LOOSE_SHARE = 0.8
SURFACE_SAMPLES = 8192
# points the proposals are told apart on: the fitted profiles differ by less than the sampling floor of
# the per-part scorer's 1,024
SCORE_POINTS = 8192


@dataclass
class Whole:
    """A verified whole-object candidate: the points it explains (indices) and its CD on them."""

    index: np.ndarray
    code: str
    cd: float
    share: float


def revolved_core(points: np.ndarray, normals: np.ndarray | None, spacing: float) -> np.ndarray | None:
    """Indices of the points that lie on a surface of revolution about the best candidate axis, or None when
    under CORE_SHARE of the points do. Each candidate axis (normals' and principal directions) passes where
    the side walls' normal lines meet; the axis is refitted on its core while that grows the core (coarse
    cells that go all round), then the core is the points matched at their (height, radius) in every quarter
    turn (a handle's root beside a wall is not)."""
    size = float(np.ptp(points, axis=0).max())
    if not size > 0:
        return None

    def centre(mask: np.ndarray, axis: np.ndarray) -> np.ndarray:
        return _meeting_point(points[mask], None if normals is None else normals[mask], axis)

    everything = np.ones(len(points), dtype=bool)
    best: np.ndarray | None = None
    for axis in cylinder_axes(points, normals):
        mask = _covered(points, centre(everything, axis), axis, size / CELLS)
        for _ in range(CENTRE_ROUNDS):
            if mask.sum() < MIN_CORE * len(points):
                break
            # about the same axis or the core's principal direction nearest it, through the core's centre
            tries = [(_covered(points, centre(mask, a), a, size / CELLS), a)
                     for a in (axis, _nearest(points[mask], axis))]
            better, a = max(tries, key=lambda t: int(t[0].sum()))
            if better.sum() <= mask.sum():
                break
            mask, axis = better, a
        if mask.sum() < CORE_SHARE * len(points):
            continue
        cells = mask
        for _ in range(CENTRE_ROUNDS):  # each round's core centres the next
            mask = cells & _matched(points, centre(mask, axis), axis, MATCH * spacing)
            if mask.sum() < MIN_CORE * len(points):
                break
        if mask.sum() >= CORE_SHARE * len(points) and (best is None or mask.sum() > len(best)):
            best = np.flatnonzero(mask)
    return best


def _matched(points: np.ndarray, origin: np.ndarray, axis: np.ndarray, reach: float) -> np.ndarray:
    """Points with a point of every quarter turn about the line (origin, axis) within ``reach`` of their
    (height, radius)."""
    h, radial = _cylindrical(points, origin, axis)
    r = np.linalg.norm(radial, axis=1)
    quarter = _sectors(radial, axis, r, QUARTERS)
    hr = np.stack([h, r], axis=1)
    ok = np.ones(len(points), dtype=bool)
    for q in range(QUARTERS):
        mine = quarter == q
        if not mine.any():
            return np.zeros(len(points), dtype=bool)
        dist, _ = cKDTree(hr[mine]).query(hr, distance_upper_bound=reach)
        ok &= np.isfinite(dist)
    return ok


def _cylindrical(points: np.ndarray, origin: np.ndarray, axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Heights along the axis and radial vectors from it."""
    d = points - origin
    h = d @ axis
    return h, d - h[:, None] * axis


def _sectors(radial: np.ndarray, axis: np.ndarray, r: np.ndarray, count: int) -> np.ndarray:
    """The angular sector (of ``count``) of each radial vector, from the farthest point's direction."""
    u = radial[int(np.argmax(r))] / max(float(r.max()), 1e-12)
    v = np.cross(axis, u)
    return np.floor((np.arctan2(radial @ v, radial @ u) + np.pi) / (2 * np.pi) * count).astype(int) % count


def _meeting_point(points: np.ndarray, normals: np.ndarray | None, axis: np.ndarray) -> np.ndarray:
    """Where the normal lines of the side walls meet, across ``axis`` (trimmed least squares: a handle's
    normals meet elsewhere); the centroid without usable normals."""
    centre = points.mean(axis=0)
    if normals is None:
        return centre
    flat = normals - np.outer(normals @ axis, axis)
    length = np.linalg.norm(flat, axis=1)
    side = length > SIDE_NORMAL
    if side.sum() < 3:
        return centre
    d, p = flat[side] / length[side, None], points[side]
    keep = np.ones(len(p), dtype=bool)
    for _ in range(TRIM_ROUNDS):
        # the point nearest all lines p + t d (and on the plane through the centroid across the axis)
        proj = np.eye(3)[None] - d[keep, :, None] * d[keep, None, :]
        A = proj.sum(axis=0) + np.outer(axis, axis)
        b = np.einsum("nij,nj->i", proj, p[keep]) + axis * (axis @ centre)
        # lines all along one direction (a box's two large faces) fix no point along it: a small pull to
        # the current centre keeps the system regular and leaves that coordinate where it is
        pull = MEETING_PULL * np.trace(A)
        centre = np.linalg.solve(A + pull * np.eye(3), b + pull * centre)
        off = p - centre
        miss = np.linalg.norm(off - np.einsum("ni,ni->n", off, d)[:, None] * d - np.outer(off @ axis, axis), axis=1)
        keep = miss <= np.quantile(miss, TRIM_KEEP)
    return centre


def _nearest(core: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """The core's principal direction nearest ``axis`` (a handle tilts the whole object's)."""
    axes = principal_axes(core)[1]
    nearest = axes[int(np.argmax(np.abs(axes @ axis)))]
    return nearest * np.sign(nearest @ axis)


def _covered(points: np.ndarray, origin: np.ndarray, axis: np.ndarray, cell: float) -> np.ndarray:
    """Points whose (height, radius) cell about the line (origin, axis), with its radial neighbours (an axis
    a little off spreads a ring over two radii), holds points in COVERED sectors."""
    h, radial = _cylindrical(points, origin, axis)
    r = np.linalg.norm(radial, axis=1)
    sector = _sectors(radial, axis, r, SECTORS)
    hi = np.floor(h / cell).astype(int)
    hi -= hi.min()
    ri = np.floor(r / cell).astype(int) + 1
    seen = np.zeros((hi.max() + 1, ri.max() + 2, SECTORS), dtype=bool)
    seen[hi, ri, sector] = True
    around = seen[:, :-2] | seen[:, 1:-1] | seen[:, 2:]  # radius cell k+1 with its neighbours k, k+2
    return (around.sum(axis=2)[hi, ri - 1] >= COVERED) | (r < NEAR_AXIS * cell)


def whole_revolution(points: np.ndarray, normals: np.ndarray, pool, seed: int, spacing: float) -> Whole | None:
    """The executed revolution of the object's revolved core that explains at least EXPLAINED_SHARE of
    ``points`` (within EXPLAIN_FAR ``spacing`` of its surface) and whose surface lies that near them for
    SURFACE_SHARE of it, or None. (Explaining its core alone is not
    enough: a floor lamp's shade and pole about one axis leave a tripod the revolution must not own.)"""
    core = revolved_core(points, normals, spacing)
    if core is None:
        return None
    proposals = revolution.propose(points[core], normals[core], np.random.default_rng(seed), max_asymmetry=np.inf)
    if not proposals:
        return None
    scorer = Scorer(points[core], pool, seed=seed, n=SCORE_POINTS)
    runs = [s for s in scorer.run([p.code for p in proposals]) if s.mesh is not None]
    if not runs:
        return None
    best = min(runs, key=lambda s: s.cd)
    explained = explained_by(best.mesh, points, spacing, seed, loose=True)
    if explained is None:
        return None
    return Whole(explained, best.code, best.cd, len(explained) / len(points))


def explained_by(mesh, points: np.ndarray, spacing: float, seed: int, around: np.ndarray | None = None,
                 share: float = EXPLAINED_SHARE, loose: bool = False) -> np.ndarray | None:
    """The indices of ``points`` within EXPLAIN_FAR ``spacing`` of the executed ``mesh``'s surface when they
    are at least ``share`` of them and SURFACE_SHARE of the surface lies that near them (or near the
    ``around`` points: a face hidden behind a neighbouring part), else None. With ``loose``, LOOSE_SHARE of
    the points are enough where CLEAN_SURFACE of the surface lies near them."""
    samples, _ = sample_surface(mesh.vertices, mesh.faces, SURFACE_SAMPLES, seed=seed, normals=False)
    dist, _ = cKDTree(samples).query(points)
    explained = np.flatnonzero(dist <= EXPLAIN_FAR * spacing)
    if len(explained) < min(share, LOOSE_SHARE if loose else share) * len(points):
        return None
    seen, _ = cKDTree(points if around is None else around).query(samples)
    surface = np.mean(seen <= EXPLAIN_FAR * spacing)
    clean = len(explained) >= share * len(points) or surface >= CLEAN_SURFACE
    if surface < SURFACE_SHARE or not clean:
        return None
    return explained
