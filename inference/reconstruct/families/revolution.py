"""Surfaces of revolution -> ``bezier_rotation``: the axis (normal lines meet it; PCA axes through the centroid
as alternatives, the most rotationally symmetric wins), the (radius, height) profile as an ordered curve with
few knots, and the wall thickness of shells (bowls, vases) or a closed profile for solids; then the knots and
the thickness least-squares fitted to the points (``bezier_profile``), so the executed wall lies on them."""

from __future__ import annotations

import functools

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.geometry import bezier_profile
from inference.reconstruct.geometry.frames import frame_with_z, principal_axes, quat
from inference.reconstruct.geometry.section_region import revolved_section
from inference.reconstruct.geometry.skeleton import greedy_knots, ordered_curve
from inference.reconstruct.literals import num, vec

FAMILY = "revolution"
MAX_POINTS = 2000
SECTORS = 12
# Mean (height, radius) distance between alternate 30° sectors, relative to the size: synthesized revolves
# (2,000 points) measure 0.001-0.0027, boxes 0.0056-0.0084, bridged loops 0.006-0.01. Above it: no revolution.
MAX_ASYMMETRY = 0.004
SYMMETRY_POINTS = 800
LINE_ROUNDS = 3  # refits of the normal-line axis on its nearest lines
LINE_KEEP = 0.8  # share of the normal lines kept in each refit
LINE_PARALLEL = 0.2  # a normal line this close to parallel with the axis (sine) meets it at infinity
CONCENTRIC_ROUNDS = 3
CONCENTRIC_SLICE = 0.02  # slice height for the concentric-circle axis fit, relative to the size
CONCENTRIC_KEEP = 0.8  # share of the points (best fitting) the next round of that fit uses
AXIS_SNAP = 0.2       # an end of the profile this close to the axis (relative to the largest radius) closes it,
AXIS_REACH = 0.08     # ... when the points at its height come this close to the axis
AXIS_START = 0.12     # the profile starts at its lower end, or at the end this close to the axis
CORNER = np.radians(35)  # turn at a knot above which it is a corner (VECTOR) rather than smooth (AUTO)
KNOTS = (5, 7, 9)
HOOK = 0.15  # share of the traced curve's length at either end within which a turn back is cut off
WALL_NEIGHBOURS = 16  # opposite-facing neighbours searched for the point across the wall
WALL_ACROSS = 0.7  # ... which must lie within 45° of the point's inward normal
MERIDIAN = 0.8  # a revolved surface's normal lies in its meridian plane: points whose normal's share there is
# below this (a handle's root beside the wall) are left out of the profile
MIN_PROFILE = 20  # points a profile is fitted on
FIT_SCALE = 0.003  # residual scale of the profile's least-squares fit (soft L1), relative to the size
SOLID_WALL = 0.15  # a median distance across the wall above this (relative to the size): a solid, not a shell
ENVELOPE_SLICES = 160  # height slices of a solid's outer envelope, at most ...
ENVELOPE_PER_SLICE = 8  # ... and at least this many points a slice on average
ENVELOPE_STRAYS = 2  # a slice's radius ignores its this many largest (a stray point does not widen it; a
# quantile would, on a slice of cap alone, fall short of the rim)
ENVELOPE_TOLERANCE = 1.5  # slice heights the simplified envelope may leave the staircase by
ENVELOPE_KNOTS = 12  # an envelope needing more knots is a curved solid, which the traced profile serves


def _line_geometry_axis(p: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """The line all normal lines meet best: smallest eigenvector of the 6x6 normal-line complex."""
    c = p.mean(axis=0)
    q = p - c
    rows = np.concatenate([np.cross(q, n), n], axis=1)
    _, vecs = np.linalg.eigh(rows.T @ rows)
    d, moment = vecs[:3, 0], vecs[3:, 0]
    norm = np.linalg.norm(d)
    if norm < 1e-6:
        return None
    return c + np.cross(d, moment) / norm ** 2, d / norm


def _trimmed_line_axis(p: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """The normal-line axis refitted on the normal lines that pass nearest it (a handle's normals meet
    elsewhere and tilt the plain fit); lines along the axis (a cap's) meet it at infinity and are kept."""
    found = _line_geometry_axis(p, n)
    for _ in range(LINE_ROUNDS):
        if found is None:
            return None
        origin, axis = found
        across = np.cross(n, axis)
        sine = np.linalg.norm(across, axis=1)
        miss = np.abs(np.einsum("ij,ij->i", p - origin, across)) / np.maximum(sine, 1e-9)
        miss[sine < LINE_PARALLEL] = 0.0
        keep = miss <= np.quantile(miss, LINE_KEEP)
        found = _line_geometry_axis(p[keep], n[keep])
    return found


def _cylindrical(p: np.ndarray, origin: np.ndarray, axis: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    m = frame_with_z(axis)
    local = (p - origin) @ m
    return local[:, 2], np.hypot(local[:, 0], local[:, 1]), np.arctan2(local[:, 1], local[:, 0])


def _asymmetry(p: np.ndarray, origin: np.ndarray, axis: np.ndarray, size: float) -> float:
    """How far the (height, radius) images of alternate angular sectors lie from each other."""
    h, r, theta = _cylindrical(p, origin, axis)
    return _split_distance(np.stack([h, r], axis=1),
                           np.floor((theta + np.pi) / (2 * np.pi) * SECTORS).astype(int) % 2 == 0) / size


def _split_distance(hr: np.ndarray, side: np.ndarray) -> float:
    a, b = hr[side], hr[~side]
    if len(a) < 10 or len(b) < 10:
        return np.inf
    da, _ = cKDTree(b).query(a)
    db, _ = cKDTree(a).query(b)
    return float((da.mean() + db.mean()) / 2)


def _best_axis(p: np.ndarray, n: np.ndarray, size: float) -> tuple[np.ndarray, np.ndarray, float]:
    """The most rotationally symmetric candidate axis and its asymmetry, scaled to what it would be on
    SYMMETRY_POINTS points (sparser clouds have larger neighbour distances). Candidates: the principal axes
    through the centroid, the normal-line axis (plain and trimmed), and each of them moved onto the centres
    of the circles the points make."""
    c, axes, _ = principal_axes(p)
    candidates = [(c, a) for a in axes]
    candidates += [found for found in (_line_geometry_axis(p, n), _trimmed_line_axis(p, n)) if found is not None]
    candidates += [(_concentric(p, o, a, size), a) for o, a in candidates]
    few = p[:: max(1, len(p) // SYMMETRY_POINTS)]
    scored = [(_asymmetry(few, o, a, size), o, a) for o, a in candidates]
    err, origin, axis = min(scored, key=lambda t: t[0])
    return origin, axis, err * np.sqrt(min(len(few), SYMMETRY_POINTS) / SYMMETRY_POINTS)


def _concentric(p: np.ndarray, origin: np.ndarray, axis: np.ndarray, size: float) -> np.ndarray:
    """The point where the axis direction passes through the centres of the circles the points make at every
    height: per slice across the axis x² + y² = 2 a x + 2 b y + c_slice (least squares; the centre (a, b) is
    shared, each slice has its own radius term, eliminated by centring within the slice), with the
    worst-fitting points (a handle's root) trimmed each round. A centroid or a normal-line axis is pulled off
    the centres by whatever is not revolved; this fit only by what is not round."""
    m = frame_with_z(axis)
    x, y, h = ((p - origin) @ m).T
    slices = np.unique(np.floor((h - h.min()) / (CONCENTRIC_SLICE * size)).astype(int), return_inverse=True)[1]
    columns = np.stack([2 * x, 2 * y, x ** 2 + y ** 2], axis=1)
    keep = np.ones(len(p), dtype=bool)
    centre = np.zeros(2)
    for _ in range(CONCENTRIC_ROUNDS):
        count = np.bincount(slices[keep], minlength=slices.max() + 1)
        means = np.stack([np.bincount(slices[keep], columns[keep, j], minlength=len(count)) for j in range(3)], 1)
        centred = columns - means[slices] / np.maximum(count[slices], 1)[:, None]
        a, b = centred[keep, :2], centred[keep, 2]
        centre = np.linalg.lstsq(a, b, rcond=None)[0]
        miss = np.abs(centred[:, :2] @ centre - centred[:, 2])
        keep = miss <= np.quantile(miss, CONCENTRIC_KEEP)
    return origin + m[:, :2] @ centre


def _wall(hr: np.ndarray, n2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each point's distance to the nearest point facing the opposite way across the wall (along its own
    inward normal, so a stray point beside it with an odd normal does not count) and the midpoint."""
    ang = np.floor((np.arctan2(n2[:, 1], n2[:, 0]) + np.pi) / (2 * np.pi) * 8).astype(int) % 8
    inward = -n2 / np.maximum(np.linalg.norm(n2, axis=1, keepdims=True), 1e-12)
    dist = np.full(len(hr), np.inf)
    mid = hr.copy()
    for b in range(8):
        mine = np.flatnonzero(ang == b)
        other = np.flatnonzero(np.isin(ang, [(b + 3) % 8, (b + 4) % 8, (b + 5) % 8]))
        if len(mine) == 0 or len(other) == 0:
            continue
        k = min(WALL_NEIGHBOURS, len(other))
        d, j = cKDTree(hr[other]).query(hr[mine], k)
        d, j = d.reshape(len(mine), k), j.reshape(len(mine), k)
        offset = hr[other[j]] - hr[mine, None]
        d = np.where(np.einsum("mkc,mc->mk", offset, inward[mine]) >= WALL_ACROSS * d, d, np.inf)
        pick = np.argmin(d, axis=1)
        rows = np.arange(len(mine))
        dist[mine] = d[rows, pick]
        mid[mine] = (hr[mine] + hr[other[j[rows, pick]]]) / 2
    return dist, mid


def _unhooked(curve: np.ndarray) -> np.ndarray:
    """The traced curve without a hook at either end: where, within HOOK of its length from an end, it turns
    back on itself (a thick rim's mid-points trace a short way back along the wall), it ends at the turn."""
    step = np.diff(curve, axis=0)
    unit = step / np.maximum(np.linalg.norm(step, axis=1, keepdims=True), 1e-12)
    turns = np.flatnonzero(np.einsum("ij,ij->i", unit[:-1], unit[1:]) < np.cos(bezier_profile.FOLD)) + 1
    reach = max(2, int(HOOK * len(curve)))
    low = turns[turns <= reach]
    high = turns[turns >= len(curve) - 1 - reach]
    return curve[(low.max() if len(low) else 0):(high.min() + 1 if len(high) else len(curve))]


def _knot_codes(c: np.ndarray, corners: bool) -> list[int]:
    codes = []
    for i in range(len(c)):
        if i in (0, len(c) - 1) or not corners:
            codes += [1, 1]
            continue
        u, v = c[i] - c[i - 1], c[i + 1] - c[i]
        cos = np.dot(u, v) / max(np.linalg.norm(u) * np.linalg.norm(v), 1e-12)
        codes += [1, 1] if np.arccos(np.clip(cos, -1, 1)) > CORNER else [0, 0]
    return codes


def _offset(c: np.ndarray, distance: float) -> np.ndarray:
    """Polyline ``c`` (radius, height) moved ``distance`` along its left normal, radii kept >= 0."""
    t = np.gradient(c, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
    out = c + distance * np.stack([-t[:, 1], t[:, 0]], axis=1)
    out[:, 0] = np.maximum(out[:, 0], 0.0)
    out[c[:, 0] == 0, 0] = 0.0
    return out


def _code(profile: np.ndarray, codes: list[int], origin: np.ndarray, axis: np.ndarray, thickness: float,
          closed: bool = False) -> str:
    pts = np.concatenate([profile, np.zeros((len(profile), 1))], axis=1)
    loop = ", closed=True" if closed else ""
    return (f"create_curve(name='part_profile', control_points={vec(pts)}, handle_type={codes}{loop})\n"
            f"bezier_rotation(name='part', profile_name='part_profile', location={vec(origin)}, "
            f"rotation={quat(frame_with_z(axis))}, thickness={num(thickness)})\n")


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator,
            max_asymmetry: float = MAX_ASYMMETRY) -> list[Proposal]:
    """``bezier_rotation`` proposals (one per knot count in KNOTS, the knots and the wall thickness fitted to
    the points through the numpy stand-in of the executed profile) or [] when the points are not rotationally
    symmetric about any candidate axis (asymmetry above ``max_asymmetry``; ``inf`` where the caller verifies
    the symmetry itself)."""
    return guarded(functools.partial(_fit, max_asymmetry=max_asymmetry), points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator, max_asymmetry: float) -> list[Proposal]:
    size = float(np.ptp(p, axis=0).max())
    origin, axis, err = _best_axis(p, n, size)
    if err > max_asymmetry:
        return []
    h, r, theta = _cylindrical(p, origin, axis)
    hr = np.stack([r, h], axis=1)
    m = frame_with_z(axis)
    radial = np.stack([np.cos(theta), np.sin(theta), np.zeros_like(theta)], axis=1) @ m.T
    n2 = np.stack([np.einsum("ij,ij->i", n, radial), n @ axis], axis=1)
    meridian = np.linalg.norm(n2, axis=1) >= MERIDIAN
    if meridian.sum() >= MIN_PROFILE:
        hr, n2 = hr[meridian], n2[meridian]
    dist, mid = _wall(hr, n2)
    # no point across within reach (inf) counts as a thick wall: most points without one make a solid
    thickness = float(np.median(dist))
    solid = not thickness <= SOLID_WALL * size
    if solid:
        thickness, profile_points = 0.0, hr
    else:
        profile_points = mid[dist < 2 * thickness + 1e-9]
    if len(profile_points) < MIN_PROFILE:
        return []
    sub = profile_points[rng.choice(len(profile_points), min(800, len(profile_points)), replace=False)]
    curve = ordered_curve(sub, n=80, window=7)
    rmax = float(r.max())
    if curve[0, 1] > curve[-1, 1] or (curve[-1, 0] < AXIS_START * rmax < curve[0, 0]):
        curve = curve[::-1]
    for end in (0, -1):
        # Closed at the axis only where the surface reaches it (a cap), not at a narrow open neck.
        level = np.abs(hr[:, 1] - curve[end, 1]) < 0.03 * size
        if curve[end, 0] < AXIS_SNAP * rmax and level.any() and hr[level, 0].min() < AXIS_REACH * rmax:
            curve[end, 0] = 0.0
    if solid:  # a solid's profile runs from the axis back to the axis, or its surface is an open tube
        if curve[0, 0] > 0:
            curve = np.vstack([[0.0, curve[0, 1]], curve])
        if curve[-1, 0] > 0:
            curve = np.vstack([curve, [0.0, curve[-1, 1]]])
    curve = _unhooked(curve)
    # The profile starts at its bottom: base the heights there.
    bottom = np.array([0.0, curve[:, 1].min()])
    curve = curve - bottom
    scale = FIT_SCALE * size
    out = []
    for count in KNOTS:
        knots = curve[greedy_knots(curve, count)]
        # the wall grows to the right of the profile: the profile runs along the mid-line's left face
        out.append(_fitted(hr, _offset(knots, thickness / 2), thickness, bottom, origin, axis, scale,
                           f"{count} knots"))
    envelope = _envelope(hr) if solid else None
    if envelope is not None:  # as traced too: its corners are where the radius steps, which a fit may round off
        low = np.array([0.0, envelope[0, 1]])
        out.append(_fitted(hr, envelope - low, 0.0, low, origin, axis, scale, f"envelope of {len(envelope)} knots"))
        code = _code(envelope - low, _knot_codes(envelope, corners=True), origin + axis * low[1], axis, 0.0)
        out.append((False, Proposal(FAMILY, code, f"envelope of {len(envelope)} knots, wall 0 as traced")))
    out += _sectioned(hr, origin, axis, scale)
    # A profile folding back on itself (a rim's loosely held end hooked back along the wall, as traced or as
    # fitted) is proposed only when every knot count's does.
    return [p for folded, p in out if not folded] or [p for _, p in out]


def _fitted(hr: np.ndarray, prof: np.ndarray, thickness: float, bottom: np.ndarray, origin: np.ndarray,
            axis: np.ndarray, scale: float, what: str) -> tuple[bool, Proposal]:
    """Whether it folds, and the proposal of profile ``prof`` (heights from ``bottom``) with its knots and the
    wall thickness least-squares fitted to ``hr`` (the profile as given where the fit folds and it does not)."""
    codes = _knot_codes(prof, corners=True)
    fitted = bezier_profile.smoothed(hr - bottom, bezier_profile.fit(hr - bottom, prof, codes, thickness, scale),
                                     scale)
    if bezier_profile.folds(fitted.knots, fitted.codes) and not bezier_profile.folds(prof, codes):
        fitted = bezier_profile.Fitted(prof, codes, thickness, np.inf, np.inf)  # the profile as traced stands
    base = origin + axis * bottom[1]
    return (bezier_profile.folds(fitted.knots, fitted.codes),
            Proposal(FAMILY, _code(fitted.knots, fitted.codes, base, axis, fitted.thickness),
                     f"{what}, wall {fitted.thickness:.3g} "
                     + ("as traced" if np.isinf(fitted.miss) else f"fitted, median miss {fitted.miss:.2g}")))


def _sectioned(hr: np.ndarray, origin: np.ndarray, axis: np.ndarray, scale: float) -> list[tuple[bool, Proposal]]:
    """The outline of the region the section's points enclose, a polygon (every knot a corner: a smooth knot
    overshoots across a thin wall), as traced and (when it reaches the axis) its corners least-squares
    fitted: a thick wall whose thickness changes (a mug's wall and bottom) is one solid, not a shell."""
    found = revolved_section(hr)
    if found is None:
        return []
    corners, closed = found
    low = np.array([0.0, corners[:, 1].min()])
    what = f"section of {len(corners)} corners"
    codes = [1, 1] * len(corners)
    base = origin + axis * low[1]
    out = [(False, Proposal(FAMILY, _code(corners - low, codes, base, axis, 0.0, closed), f"{what}, wall 0 as traced"))]
    if not closed:
        fitted = bezier_profile.fit(hr - low, corners - low, codes, 0.0, scale)
        if np.isfinite(fitted.miss) and not bezier_profile.folds(fitted.knots, codes):
            out.append((False, Proposal(FAMILY, _code(fitted.knots, codes, base, axis, 0.0),
                                        f"{what}, wall 0 fitted, median miss {fitted.miss:.2g}")))
    return out


def _envelope(hr: np.ndarray) -> np.ndarray | None:
    """A solid's (radius, height) profile as its outer envelope: per height slice the radius its surface
    reaches, as a staircase from the axis at the bottom to the axis at the top, simplified to its corners (a
    drum table's overhanging top, a stool's seat on its post, a knob's steps: where the traced mid-line of
    the points cuts across a thin flange), or None where that takes more than ENVELOPE_KNOTS knots."""
    h = hr[:, 1]
    low, high = float(h.min()), float(h.max())
    slices = int(np.clip(len(hr) // ENVELOPE_PER_SLICE, 4, ENVELOPE_SLICES))
    if high - low <= 0:
        return None
    edges = np.linspace(low, high, slices + 1)
    which = np.clip(np.searchsorted(edges, h, side="right") - 1, 0, slices - 1)
    radius = np.zeros(slices)
    filled = np.zeros(slices, dtype=bool)
    for k in np.unique(which):
        radii = np.sort(hr[which == k, 0])
        radius[k], filled[k] = radii[max(len(radii) - 1 - ENVELOPE_STRAYS, 0)], True
    seen = np.flatnonzero(filled)  # an empty slice takes its nearest filled neighbour's radius
    radius = radius[seen[np.abs(np.arange(slices)[:, None] - seen[None]).argmin(axis=1)]]
    steps = np.stack([np.repeat(radius, 2), np.stack([edges[:-1], edges[1:]], axis=1).ravel()], axis=1)
    stairs = np.concatenate([[[0.0, low]], steps, [[0.0, high]]])
    keep = greedy_knots(stairs, len(stairs), ENVELOPE_TOLERANCE * (high - low) / slices)
    return stairs[keep] if len(keep) <= ENVELOPE_KNOTS else None
