"""Sweeps -> ``create_curve`` (or ``create_arc_by_3Dpoints``) with a profile: the curve skeleton (midpoints
across the solid, contracted, the longest path of their spanning tree; ends extended to the caps; closed loops
detected), knots where the path turns (or one circular arc when the path stays on a circle), the cross-section
in the executor's sweep frame (profile X = T x Z, Y = X x T, minimum twist) as a circle, a turned rectangle, a
polar outline, a polygon with sharp corners or an open arc (a strip, solidified when its points spread across
it), and a per-knot radius from the section size along the path."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.geometry.closed_form import fit_circle
from inference.reconstruct.geometry.frames import principal_axes
from inference.reconstruct.geometry.skeleton import (
    antipodes,
    arc_length,
    contract,
    greedy_knots,
    ordered_curve,
    point_to_polyline,
    resample,
    sector_edges,
    smooth,
)
from inference.reconstruct.literals import num, vec

FAMILY = "translation"
MAX_POINTS = 1500
SEEDS = 300
SLICES = 12
SAMPLES = 64
MAX_KNOTS = 8
OUTLINE_KNOTS = 12
ARC_GAP = np.radians(60.0)  # a section whose points leave a wider gap around their circle is an open arc
POLYGON_SECTORS = 48  # polar sectors of the outline a polygon section is read from
POLYGON_CUT = 0.03  # a polygon's corner cutting off less than this share of its area is no corner (a 9-gon's cut 5 %)
POLYGON_MAX = 9   # more corners: a round section
POLYGON_SIDE = 0.05  # a side holds at least this share of the points
STRIP = 0.02  # an arc section thicker than this share of its length is a solidified strip ...
MAX_STRIP = 0.5  # ... up to this share of its radius
ARC_FIT = 0.3  # a path within this many section sizes of a circle (and its plane) is a circular arc ...
ARC_FIT_LENGTH = 0.02
ARC_TURN = np.radians(20.0)  # ... when it turns at least this far
ARC_TRIM = 90  # percentile of the path samples' distances held to ARC_FIT (a glitch of the skeleton aside) ...
ARC_STRAY = 3.0  # ... with none farther than this many times ARC_FIT
CAP_FACING = 0.8  # a point whose normal is this close to the path's tangent at an end may lie on a cap ...
CAP_FLAT = 0.95   # ... and does when this close (a cap is square to the path; a wall beyond a bend is not)
CAP_SHARE = 0.05  # an end is capped when cap points are this share of those within a section size of it
CAP_SECTORS = 16  # an end is open only when also under CAP_INSIDE of its points lie inside half their polar
CAP_INSIDE = 0.02  # sector's edge (an open tube's points are all on its wall; a curved cap's fill the inside)
Z = np.array([0.0, 0.0, 1.0])


@dataclass
class Skeleton:
    curve: np.ndarray      # (SAMPLES, 3) along the path
    closed: bool
    frames: np.ndarray     # (SAMPLES, 2, 3): profile X and Y at each sample
    s: np.ndarray          # arc length of each sample


def _dot(a: list[float], b: list[float]) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _reflect(x: list[float], v: list[float], vv: float) -> list[float]:
    k = 2 * _dot(v, x) / vv
    return [a - k * b for a, b in zip(x, v, strict=True)]


def sweep_frames(curve: np.ndarray, closed: bool = False) -> np.ndarray:
    """Profile X and Y axes at each point of ``curve``: X = T x Z at the start (X when T is vertical),
    Y = X x T, carried along by minimum twist (double reflection)."""
    t = np.gradient(curve, axis=0) if not closed else np.roll(curve, -1, axis=0) - np.roll(curve, 1, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
    x = np.cross(t[0], Z)
    if np.linalg.norm(x) < 1e-6:
        x = np.array([1.0, 0.0, 0.0]) - t[0] * t[0, 0]
    x /= np.linalg.norm(x)
    # Scalar maths on Python lists: a per-step numpy call costs more than the step itself.
    pts, tan = curve.tolist(), t.tolist()
    xs = [x.tolist()]
    for i in range(1, len(pts)):
        v1 = [a - b for a, b in zip(pts[i], pts[i - 1], strict=True)]
        c1 = _dot(v1, v1)
        if c1 < 1e-18:
            xs.append(xs[-1])
            continue
        xl = _reflect(xs[-1], v1, c1)
        v2 = [a - b for a, b in zip(tan[i], _reflect(tan[i - 1], v1, c1), strict=True)]
        c2 = _dot(v2, v2)
        xn = _reflect(xl, v2, c2) if c2 > 1e-18 else xl
        k = _dot(xn, tan[i])
        xn = [a - k * b for a, b in zip(xn, tan[i], strict=True)]
        length = max(_dot(xn, xn) ** 0.5, 1e-12)
        xs.append([a / length for a in xn])
    xs = np.array(xs)
    return np.stack([xs, np.cross(xs, t)], axis=1)


def medial_curve(p: np.ndarray, n: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Ordered centre curve from midpoints across the solid (or the points themselves), contracted."""
    seeds = rng.choice(len(p), min(SEEDS, len(p)), replace=False)
    dist, mid = antipodes(p, n, seeds)
    found = np.isfinite(dist)
    if found.sum() < 20:
        mid = contract(p[seeds], 16, 6)
    else:
        mid = contract(mid[found & (dist < 3 * np.median(dist[found]))], 12, 3)
    return ordered_curve(mid, n=SAMPLES, window=9)


def slice_curve(p: np.ndarray) -> np.ndarray:
    """Centroids of slices across the principal direction (straight or gently bent parts)."""
    c, axes, _ = principal_axes(p)
    u = (p - c) @ axes[0]
    edges = np.linspace(*np.percentile(u, [1, 99]), SLICES + 1)
    cents = [p[(u >= lo) & (u <= hi)].mean(axis=0) for lo, hi in zip(edges[:-1], edges[1:], strict=True)
             if ((u >= lo) & (u <= hi)).sum() >= 5]
    return resample(smooth(np.array(cents), 3), SAMPLES)


def skeleton(p: np.ndarray, n: np.ndarray, curve: np.ndarray) -> Skeleton | None:
    """The path through ``curve`` (closed when its ends meet, else extended to the caps), or None when it
    is no longer than the section."""
    length = arc_length(curve)[-1]
    radius, _ = point_to_polyline(p[:: max(1, len(p) // 300)], curve)
    size = float(np.median(radius))
    if not length > 2 * size:
        return None
    gap = float(np.linalg.norm(curve[0] - curve[-1]))
    closed = gap < 0.2 * length and gap < 2.5 * size and length > 6 * size
    if closed:
        curve = resample(np.concatenate([curve, curve[:1]]), SAMPLES + 1)[:-1]
    else:
        curve = _extend(p, n, curve, size)
    return Skeleton(curve, closed, sweep_frames(curve, closed), arc_length(curve))


def _extend(p: np.ndarray, n: np.ndarray, curve: np.ndarray, size: float) -> np.ndarray:
    """The curve's ends moved along their tangents to the caps: the farthest points ahead that face along the
    tangent (a cap), or, without caps, the farthest points ahead within the section."""
    out = curve.copy()
    for end, inner in ((0, 3), (-1, -4)):
        t = curve[end] - curve[inner]
        t /= max(np.linalg.norm(t), 1e-12)
        rel = p - curve[end]
        ahead = rel @ t
        side = np.linalg.norm(rel - ahead[:, None] * t, axis=1)
        cap = (np.abs(n @ t) > 0.9) & (side < 2 * size) & (ahead > -size)
        near = cap if cap.sum() >= 5 else (side < 1.5 * size) & (ahead > 0)
        if near.any():
            out[end] = curve[end] + t * max(float(np.percentile(ahead[near], 98)), 0.0)
    return resample(out, len(curve))


def section_points(p: np.ndarray, sk: Skeleton) -> tuple[np.ndarray, np.ndarray]:
    """Each point in its section's 2D profile coordinates and its arc-length position on the path."""
    closed_curve = np.concatenate([sk.curve, sk.curve[:1]]) if sk.closed else sk.curve
    _, s = point_to_polyline(p, closed_curve)
    i = np.clip(np.searchsorted(sk.s, s), 0, len(sk.curve) - 1)
    rel = p - sk.curve[i]
    return np.stack([np.einsum("nd,nd->n", rel, sk.frames[i, 0]), np.einsum("nd,nd->n", rel, sk.frames[i, 1])],
                    axis=1), s


def _knots(sk: Skeleton, size: float, tolerance: float) -> np.ndarray:
    """Sample indices of the fewest knots (up to MAX_KNOTS) whose polyline stays within ``tolerance`` x the
    section size of the skeleton."""
    c = np.concatenate([sk.curve, sk.curve[:1]]) if sk.closed else sk.curve
    for count in range(2, MAX_KNOTS + 1):
        idx = greedy_knots(c, count)
        _, dev = _deviation(c, idx)
        if dev < tolerance * size:
            break
    return idx[:-1] if sk.closed else idx


def sharpen(c: np.ndarray, idx: np.ndarray, closed: bool) -> np.ndarray:
    """Knots of a polyline path with each corner moved to where the lines fitted to its two neighbouring
    stretches of the skeleton meet (smoothing rounds corners off; a VECTOR path has them sharp)."""
    loop = np.concatenate([c, c[:1]]) if closed else c
    ends = np.concatenate([idx, [len(c)]]) if closed else idx
    lines = []
    for a, b in zip(ends[:-1], ends[1:], strict=True):
        inner = loop[a + (b - a) // 5: b - (b - a) // 5 + 1]
        if len(inner) < 2:
            inner = loop[a:b + 1]
        centre = inner.mean(axis=0)
        _, _, vt = np.linalg.svd(inner - centre)
        lines.append((centre, vt[0]))
    knots = c[idx].copy()
    corners = range(len(idx)) if closed else range(1, len(idx) - 1)
    for k in corners:
        (p1, d1), (p2, d2) = lines[k - 1], lines[k % len(lines)]
        cross = np.cross(d1, d2)
        if np.linalg.norm(cross) < np.sin(np.radians(10)):
            continue
        # Closest points of the two lines, then their midpoint.
        w = p1 - p2
        a, b, e = np.dot(d1, d1), np.dot(d1, d2), np.dot(d2, d2)
        d, f = np.dot(d1, w), np.dot(d2, w)
        den = a * e - b * b
        t1, t2 = (b * f - e * d) / den, (a * f - b * d) / den
        corner = (p1 + t1 * d1 + p2 + t2 * d2) / 2
        if np.linalg.norm(corner - knots[k]) < 0.25 * float(np.linalg.norm(np.ptp(c, axis=0))):
            knots[k] = corner
    return knots


def _deviation(c: np.ndarray, idx: np.ndarray) -> tuple[np.ndarray, float]:
    d, _ = point_to_polyline(c, c[idx])
    return d, float(d.max())


def _codes(count: int, closed: bool, corners: bool) -> list[int]:
    """VECTOR knots (a polyline) or AUTO knots (a smooth Bezier; open ends VECTOR)."""
    if corners:
        return [1] * (2 * count)
    return [0] * (2 * count) if closed else [1, 1] + [0] * (2 * count - 4) + [1, 1]


def _radii(rad: np.ndarray, s: np.ndarray, knot_s: np.ndarray, span: float) -> np.ndarray:
    """Section size at each knot relative to the median, from the points' distances to the path: a straight
    line fitted to distance against arc length near the knot (a taper reads right up to the end knots)."""
    overall = float(np.median(rad))
    out = []
    for k in knot_s:
        near = np.abs(s - k) < span
        if near.sum() <= 10:
            out.append(1.0)
            continue
        x = s[near] - k
        if np.ptp(x) > 0.5 * span:
            slope, at = np.polyfit(x, rad[near], 1)
            at = float(np.clip(at, np.percentile(rad[near], 10), np.percentile(rad[near], 90) + abs(slope) * span))
        else:
            at = float(np.median(rad[near]))
        out.append(at / overall)
    return np.clip(np.array(out), 0.2, 5.0)


def _rot(a: float) -> np.ndarray:
    return np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])


def section_calls(q: np.ndarray) -> list[tuple[float, str, str]]:
    """Profile calls named 'part_section' for 2D section points ``q`` (circle, turned rectangle, polar
    outline, polygon with VECTOR corners, open arc), each with its mean distance from the points to the
    outline it makes."""
    r = np.linalg.norm(q, axis=1)
    radius = float(np.percentile(r, 75))
    out = [(float(np.mean(np.abs(r - radius))), "circle",
            f"create_circle(name='part_section', radius={num(radius)}, center='MEDIAN')")]
    few = q[:: max(1, len(q) // 400)]
    a = min(np.linspace(0, np.pi / 2, 19)[:-1],
            key=lambda t: float(np.prod(np.percentile(np.abs(few @ _rot(t)), 97, axis=0))))
    rot = q @ _rot(a)
    half = np.percentile(np.abs(rot), 97, axis=0)
    gap = np.abs(np.abs(rot) - half)
    err = float(np.mean(np.min(np.where(np.abs(rot) <= half * 1.05, gap, np.linalg.norm(gap, axis=1)[:, None]),
                               axis=1)))
    out.append((err, "rectangle", f"create_rectangle(name='part_section', width={num(2 * half[0])}, "
                                  f"length={num(2 * half[1])}, rotation_rad={num(a / np.pi)})"))
    ang = np.arctan2(q[:, 1], q[:, 0])
    edges = np.linspace(-np.pi, np.pi, OUTLINE_KNOTS + 1)
    bins = np.clip(np.searchsorted(edges, ang, side="right") - 1, 0, OUTLINE_KNOTS - 1)
    rr = np.array([np.percentile(r[bins == b], 95) if (bins == b).sum() >= 3 else radius
                   for b in range(OUTLINE_KNOTS)])
    mids = (edges[:-1] + edges[1:]) / 2
    pts = np.stack([rr * np.cos(mids), rr * np.sin(mids), np.zeros(OUTLINE_KNOTS)], axis=1)
    out.append((float(np.mean(np.abs(r - np.interp(ang, mids, rr, period=2 * np.pi)))), "outline",
                f"create_curve(name='part_section', control_points={vec(pts)}, "
                f"handle_type={[0] * (2 * OUTLINE_KNOTS)}, closed=True, center='MEDIAN')"))
    corners = polygon_corners(_outline(q, POLYGON_SECTORS), q[:: max(1, len(q) // 600)])
    if corners is not None:
        pts = np.column_stack([corners, np.zeros(len(corners))])
        out.append((_polygon_error(q, corners), "polygon",
                    f"create_curve(name='part_section', control_points={vec(pts)}, "
                    f"handle_type={[1] * (2 * len(corners))}, closed=True, center='POINT')"))
    arc = arc_section(q)
    if arc is not None:
        out.append(arc)
    return sorted(out, key=lambda t: t[0])


def _outline(q: np.ndarray, sectors: int) -> np.ndarray:
    """The 95th-percentile distance of each of ``sectors`` polar sectors as 2D points (the sector's middle
    angle; sectors with fewer than 3 points left out)."""
    a, rr, counts = sector_edges(q, sectors, 95)
    keep = counts >= 3
    return np.stack([rr[keep] * np.cos(a[keep]), rr[keep] * np.sin(a[keep])], axis=1)


def polygon_corners(outline: np.ndarray, q: np.ndarray) -> np.ndarray | None:
    """The corners of a convex polygon with at most POLYGON_MAX corners around the 2D section points ``q``:
    the convex hull of their polar ``outline``, the corner cutting off the least area dropped while it cuts
    off less than POLYGON_CUT of the area, then each side a line fitted to the points nearest it and the
    corners where neighbouring lines meet (sides that hold too few points dropped). None when more corners
    are needed (a round section)."""
    if len(outline) < 3:
        return None
    hull = outline[ConvexHull(outline).vertices]
    area = _area(hull)
    while len(hull) > 3:
        prev, nxt = np.roll(hull, 1, axis=0), np.roll(hull, -1, axis=0)
        cut = np.abs(np.cross(hull - prev, nxt - prev)) / 2
        k = int(np.argmin(cut))
        if cut[k] > POLYGON_CUT * area:
            break
        hull = np.delete(hull, k, axis=0)
    for _ in range(2):
        if not 3 <= len(hull) <= POLYGON_MAX:
            return None
        side = np.argmin(_side_distances(q, hull), axis=1)
        lines = []
        for k in range(len(hull)):
            on = q[side == k]
            if len(on) < POLYGON_SIDE * len(q):
                continue
            centre = on.mean(axis=0)
            direction = np.linalg.svd(on - centre)[2][0]
            lines.append((centre, direction))
        if len(lines) < 3:
            return None
        corners = []
        for (p1, d1), (p2, d2) in zip(lines, lines[1:] + lines[:1], strict=True):
            den = d1[0] * d2[1] - d1[1] * d2[0]
            if abs(den) < 1e-9:
                return None
            w = p2 - p1
            corners.append(p1 + d1 * (w[0] * d2[1] - w[1] * d2[0]) / den)
        hull = np.array(corners)
    reach = float(np.max(np.linalg.norm(q, axis=1)))
    return hull if 3 <= len(hull) <= POLYGON_MAX and np.linalg.norm(hull, axis=1).max() < 2 * reach else None


def _side_distances(q: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """(points, sides) distances from the points to the polygon's sides (segments)."""
    a, b = corners, np.roll(corners, -1, axis=0)
    d = b - a
    t = np.clip(np.einsum("nkd,kd->nk", q[:, None, :] - a[None], d) / np.maximum(np.einsum("kd,kd->k", d, d),
                                                                                 1e-18), 0, 1)
    foot = a[None] + t[:, :, None] * d[None]
    return np.linalg.norm(q[:, None, :] - foot, axis=2)


def _area(poly: np.ndarray) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return float(abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) / 2)


def _polygon_error(q: np.ndarray, corners: np.ndarray) -> float:
    """Mean distance from the points to the polygon's sides."""
    return float(np.mean(np.min(_side_distances(q, corners), axis=1)))


@dataclass(frozen=True)
class Arc:
    """A circular arc fitted to 2D section points: centre, radius, start angle and span (radians), the mean
    distance of the points to it and the spread of that distance (a strip's thickness)."""

    centre: np.ndarray
    radius: float
    start: float
    span: float
    err: float
    thickness: float

    def call(self, offset: float = 0.0) -> str:
        """The arc (its radius moved by ``offset``) as a profile named 'part_section'."""
        a = self.start + np.array([0.0, self.span / 2, self.span])
        r = self.radius + offset
        pts = np.stack([self.centre[0] + r * np.cos(a), self.centre[1] + r * np.sin(a), np.zeros(3)], axis=1)
        return f"create_arc_by_3Dpoints(name='part_section', control_points={vec(pts)})"


def fit_arc(q: np.ndarray) -> Arc | None:
    """The open circular arc through the section points, when they leave a gap of more than ARC_GAP around
    the circle fitted to them; None otherwise."""
    if len(q) < 10:
        return None
    centre, radius = fit_circle(q)
    if not 0 < radius < 50 * float(np.max(np.ptp(q, axis=0))):
        return None
    ang = np.sort(np.arctan2(q[:, 1] - centre[1], q[:, 0] - centre[0]))
    gaps = np.diff(np.concatenate([ang, ang[:1] + 2 * np.pi]))
    k = int(np.argmax(gaps))
    if gaps[k] < ARC_GAP:
        return None
    resid = np.abs(np.linalg.norm(q - centre, axis=1) - radius)
    # a strip's two faces lie half its thickness either side of the middle arc
    return Arc(centre, radius, float(ang[(k + 1) % len(ang)]), float(2 * np.pi - gaps[k]), float(np.mean(resid)),
               2 * float(np.median(resid)))


def arc_section(q: np.ndarray) -> tuple[float, str, str] | None:
    """An open circular arc through the section points (an open profile swept into a strip) with its mean
    distance to them, or None (see fit_arc)."""
    arc = fit_arc(q)
    return None if arc is None else (arc.err, "arc", arc.call())


def profiles(shape: np.ndarray, best: int = 2) -> list[tuple[str, str, float]]:
    """(kind, profile call, sweep thickness) of the ``best`` sections of the 2D section points ``shape``;
    an arc whose points spread across it may be a solidified strip: then also with its thickness, the arc on
    either face (the side solidify grows to follows the surface's normals)."""
    out = []
    for _, kind, call in section_calls(shape)[:best]:
        out.append((kind, call, 0.0))  # also for a strip: a sheet thinner than the data resolves is one
        arc = fit_arc(shape) if kind == "arc" else None
        if arc is not None and STRIP * arc.radius * arc.span < arc.thickness < MAX_STRIP * arc.radius:
            out += [(f"arc strip ({side})", arc.call(sign * arc.thickness / 2), arc.thickness)
                    for side, sign in (("inner", -1.0), ("outer", 1.0))]
    return out


def cap_options(n: np.ndarray, q: np.ndarray, s: np.ndarray, sk: Skeleton, size: float) -> list[tuple[bool, bool]]:
    """The (start capped, end capped) readings of a sweep's ends, likeliest first, from the points' normals
    ``n``, section coordinates ``q`` and arc lengths ``s``. An end is open only when the points within a
    section size of it show no cap: under CAP_SHARE of them face along the path within CAP_FACING and under
    CAP_INSIDE lie inside the section's wall (an open tube's rim); a closed input gets closed ends. An end
    whose points face along the path only within CAP_FACING (a wall just past a bend, a cap at a slant) is
    read both ways (the executions decide; two such ends together, so there are at most two readings)."""
    if sk.closed:
        return [(False, False)]
    length = float(sk.s[-1])
    ends = []
    for near, t in ((s <= size, sk.curve[1] - sk.curve[0]), (s >= length - size, sk.curve[-1] - sk.curve[-2])):
        along = np.abs(n[near] @ (t / max(float(np.linalg.norm(t)), 1e-12)))
        least = max(3, CAP_SHARE * near.sum())
        if (along > CAP_FLAT).sum() >= least or _inside_share(q[near]) >= CAP_INSIDE:
            ends.append((True,))
        else:
            ends.append((False,) if (along > CAP_FACING).sum() < least else (True, False))
    return list(dict.fromkeys((ends[0][k % len(ends[0])], ends[1][k % len(ends[1])]) for k in range(2)))


def _inside_share(q: np.ndarray) -> float:
    """The share of 2D section points nearer the path than half the 90th-percentile distance of their polar
    sector (of CAP_SECTORS)."""
    if len(q) < CAP_SECTORS:
        return 1.0
    r = np.linalg.norm(q, axis=1)
    sector = np.minimum((np.mod(np.arctan2(q[:, 1], q[:, 0]), 2 * np.pi) / (2 * np.pi) * CAP_SECTORS).astype(int),
                        CAP_SECTORS - 1)
    edge = np.array([np.percentile(r[sector == k], 90) if (sector == k).sum() >= 3 else np.percentile(r, 90)
                     for k in range(CAP_SECTORS)])
    return float(np.mean(r < 0.5 * edge[sector]))


def fill_caps(caps: tuple[bool, bool]) -> str:
    """The ``fill_caps`` argument for (start capped, end capped)."""
    return {(True, True): "both", (True, False): "start", (False, True): "end", (False, False): "none"}[caps]


def sweep_code(section: str, knots: np.ndarray, radii: np.ndarray, codes: list[int], closed: bool,
               open_section: bool = False, thickness: float = 0.0, caps: tuple[bool, bool] = (True, True)) -> str:
    """``section`` swept along the path through ``knots``, its ends capped per ``caps`` (start, end) unless
    the path is closed or the section open."""
    caps = "none" if closed or open_section else fill_caps(caps)
    return (f"{section}\ncreate_curve(name='part', profile_name='part_section', control_points={vec(knots)}, "
            f"points_radius={vec(np.round(radii, 3))}, handle_type={codes}, closed={closed}, "
            f"thickness={num(thickness)}, fill_caps='{caps}')\n")


def arc_sweep_code(section: str, ends: np.ndarray, radii: np.ndarray, open_section: bool = False,
                   thickness: float = 0.0, caps: tuple[bool, bool] = (True, True)) -> str:
    """``section`` swept along the circular arc through ``ends`` (start, middle, end; the call runs from its
    third point to its first, the radii and ``caps`` (start, end) in that order)."""
    caps = "none" if open_section else fill_caps(caps)
    return (f"{section}\ncreate_arc_by_3Dpoints(name='part', profile_name='part_section', "
            f"control_points={vec(ends[::-1])}, points_radius={vec(np.round(radii, 3))}, "
            f"thickness={num(thickness)}, fill_caps='{caps}')\n")


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator,
            open_ends: bool = False) -> list[Proposal]:
    """Sweep proposals (circle / rectangle / outline section on the fitted path) or [] when the points have
    no curve skeleton longer than their section. With ``open_ends`` (the points are all of the shape) an
    end the points leave uncapped is left open (see cap_options); otherwise a closed section's sweep is
    capped at both ends (a part's bare end in an object is where it meets another part)."""
    return guarded(functools.partial(_fit, open_ends=open_ends), points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator, open_ends: bool = False) -> list[Proposal]:
    return [prop for source, sk in skeletons(p, n, rng) for prop in _sweeps(p, n, sk, source, open_ends)]


def skeletons(p: np.ndarray, n: np.ndarray, rng: np.random.Generator) -> list[tuple[str, Skeleton]]:
    """The usable skeletons from the medial curve and from principal slices, named by their source."""
    found = [(source, skeleton(p, n, curve)) for source, curve in (("medial", medial_curve(p, n, rng)),
                                                                   ("slices", slice_curve(p)))]
    return [(source, sk) for source, sk in found if sk is not None]


def recentre(p: np.ndarray, sk: Skeleton) -> Skeleton:
    """The path moved to the middle of its sections (box centre of the section points near each sample)."""
    q, s = section_points(p, sk)
    i = np.clip(np.searchsorted(sk.s, s), 0, len(sk.curve) - 1)
    offset = np.zeros((len(sk.curve), 2))
    have = np.zeros(len(sk.curve), bool)
    for k in range(len(sk.curve)):
        near = q[np.abs(i - k) <= 2]
        if len(near) >= 12:
            offset[k] = (near.min(axis=0) + near.max(axis=0)) / 2
            have[k] = True
    if not have.any():
        return sk
    for j in range(2):
        offset[:, j] = np.interp(np.arange(len(offset)), np.flatnonzero(have), offset[have, j])
    offset = smooth(offset, 7)
    # The end samples keep their neighbours' offset: their sections are mostly cap.
    offset[:3], offset[-3:] = offset[3], offset[-4]
    curve = sk.curve + offset[:, :1] * sk.frames[:, 0] + offset[:, 1:] * sk.frames[:, 1]
    return Skeleton(curve, sk.closed, sweep_frames(curve, sk.closed), arc_length(curve))


def polyline_skeleton(knots: np.ndarray, closed: bool) -> Skeleton:
    """The skeleton of the knot polyline itself, with the frames the sweep will use along it."""
    loop = np.concatenate([knots, knots[:1]]) if closed else knots
    dense = resample(loop, 2 * SAMPLES + 1)
    if closed:
        dense = dense[:-1]
    return Skeleton(dense, closed, sweep_frames(dense, closed), arc_length(dense))


def _sweeps(p: np.ndarray, n: np.ndarray, sk: Skeleton, source: str, open_ends: bool) -> list[Proposal]:
    sk = recentre(p, sk)
    q, s = section_points(p, sk)
    size = float(np.median(np.linalg.norm(q, axis=1)))
    readings = cap_options(n, q, s, sk, size) if open_ends else [(True, True)]
    out = []
    for corners in (True, False):
        idx = _knots(sk, size, 0.5 if corners else 0.25)
        knots = sharpen(sk.curve, idx, sk.closed) if corners else sk.curve[idx]
        path = polyline_skeleton(knots, sk.closed)
        knot_s = arc_length(np.concatenate([knots, knots[:1]]) if sk.closed else knots)[:len(knots)]
        radii, shape = read_sections(p, path, knot_s, size)
        codes = _codes(len(knots), sk.closed, corners)
        out += [Proposal(FAMILY, sweep_code(call, knots, radii, codes, sk.closed, kind.startswith("arc"), thick, caps),
                         f"{source} path, {kind} section, {len(knots)} {'VECTOR' if corners else 'AUTO'} "
                         f"knots{' closed' if sk.closed else ''}{_caps_note(caps, readings, kind)}")
                for kind, call, thick in profiles(shape, 2 if corners else 1)  # a smooth path: its best only
                for caps in _readings(readings, kind)]
    ends = None if sk.closed else arc_path(sk.curve, size)
    if ends is not None:
        path = arc_skeleton(ends)
        radii, shape = read_sections(p, path, np.array([0.0, path.s[-1]]), size)
        out += [Proposal(FAMILY, arc_sweep_code(call, ends, radii, kind.startswith("arc"), thick, caps),
                         f"{source} path, {kind} section, circular arc{_caps_note(caps, readings, kind)}")
                for kind, call, thick in profiles(shape) for caps in _readings(readings, kind)]
    return out


def _readings(readings: list[tuple[bool, bool]], kind: str) -> list[tuple[bool, bool]]:
    """The cap readings a section of ``kind`` is proposed with (an open arc has no caps to fill)."""
    return readings[:1] if kind.startswith("arc") else readings


def _caps_note(caps: tuple[bool, bool], readings: list[tuple[bool, bool]], kind: str) -> str:
    return f", caps {fill_caps(caps)}" if len(_readings(readings, kind)) > 1 else ""


def read_sections(p: np.ndarray, path: Skeleton, knot_s: np.ndarray, size: float) -> tuple[np.ndarray, np.ndarray]:
    """The relative section size at each knot and the 2D section points scaled back to size 1, read in the
    frames of the path that will be written (its twist follows the knots), caps left out."""
    q, s = section_points(p, path)
    rad = np.linalg.norm(q, axis=1)
    body = np.ones(len(s), bool) if path.closed else (s > 0.5 * size) & (s < path.s[-1] - 0.5 * size)
    if body.sum() <= 20:
        body[:] = True
    radii = _radii(rad[body], s[body], knot_s, span=max(2 * size, 0.05 * path.s[-1]))
    scale = np.interp(s[body], knot_s, radii) if len(knot_s) > 1 else np.ones(int(body.sum()))
    return radii, q[body] / scale[:, None]


def arc_path(curve: np.ndarray, size: float) -> np.ndarray | None:
    """Start, middle and end of the circular arc the path ``curve`` follows (away from its ends, which turn
    with the caps: in a plane and on one circle to within ARC_FIT section sizes or ARC_FIT_LENGTH of its
    length at ARC_TRIM of its samples and ARC_STRAY times that at all, turning ARC_TURN or more one way), or
    None."""
    inner = curve[len(curve) // 16: len(curve) - len(curve) // 16]
    tol = max(ARC_FIT * size, ARC_FIT_LENGTH * float(arc_length(curve)[-1]))
    centre = inner.mean(axis=0)
    _, _, vt = np.linalg.svd(inner - centre)
    if _strays(np.abs((inner - centre) @ vt[2]), tol):
        return None
    c2, radius = fit_circle((inner - centre) @ vt[:2].T)
    uv = (curve - centre) @ vt[:2].T
    if _strays(np.abs(np.linalg.norm(uv[len(curve) // 16: len(curve) - len(curve) // 16] - c2, axis=1) - radius), tol):
        return None
    ang = np.unwrap(np.arctan2(uv[:, 1] - c2[1], uv[:, 0] - c2[0]))
    turn = ang[-1] - ang[0]
    if not ARC_TURN <= abs(turn) < 2 * np.pi - ARC_TURN or np.any(np.diff(ang) * np.sign(turn) < -0.05):
        return None
    a = ang[0] + np.array([0.0, 0.5, 1.0]) * turn
    flat = c2 + radius * np.stack([np.cos(a), np.sin(a)], axis=1)
    return centre + flat @ vt[:2]


def _strays(dev: np.ndarray, tol: float) -> bool:
    return bool(np.percentile(dev, ARC_TRIM) > tol or dev.max() > ARC_STRAY * tol)


def arc_skeleton(ends: np.ndarray) -> Skeleton:
    """The skeleton of the circular arc through ``ends`` (start, middle, end) with the sweep's frames."""
    a, b, c = ends
    ab, ac = b - a, c - a
    normal = np.cross(ab, ac)
    # circumcentre of the three points
    centre = a + (np.cross(normal, ab) * (ac @ ac) + np.cross(ac, normal) * (ab @ ab)) / (2 * (normal @ normal))
    u = (a - centre) / np.linalg.norm(a - centre)
    v = np.cross(normal / np.linalg.norm(normal), u)
    radius = float(np.linalg.norm(a - centre))
    turn = float(np.arctan2((c - centre) @ v, (c - centre) @ u)) % (2 * np.pi)
    t = np.linspace(0.0, turn, 2 * SAMPLES + 1)[:, None]
    dense = centre + radius * (np.cos(t) * u + np.sin(t) * v)
    return Skeleton(dense, False, sweep_frames(dense), arc_length(dense))
