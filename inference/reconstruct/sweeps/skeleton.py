"""The path a sweep follows: a part's curve skeleton (midpoints across the solid, contracted, the longest path of
their spanning tree, or the centroids of slices along its principal axis; ends extended to the caps; closed loops
detected), recentred in its sections, its knots (sharp corners where the path turns) or the one circular arc it
stays on, and the executor's sweep frames along it (profile X = T x Z, Y = X x T, minimum twist)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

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
    smooth,
)

SEEDS = 300
SLICES = 12
SAMPLES = 64
MAX_KNOTS = 8
ARC_FIT = 0.3  # a path within this many section sizes of a circle (and its plane) is a circular arc ...
ARC_FIT_LENGTH = 0.02
ARC_TURN = np.radians(20.0)  # ... when it turns at least this far
ARC_TRIM = 90  # percentile of the path samples' distances held to ARC_FIT (a glitch of the skeleton aside) ...
ARC_STRAY = 3.0  # ... with none farther than this many times ARC_FIT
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


def path_knots(sk: Skeleton, size: float, tolerance: float) -> np.ndarray:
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
