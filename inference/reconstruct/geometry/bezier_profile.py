"""A numpy stand-in of a Blender Bezier profile (AUTO and VECTOR handles, 12 steps a segment, as
``create_curve`` builds it) and a least-squares fit of its knots, and of a shell's thickness, to the
(radius, height) images of the points of a surface of revolution.

The executed surface of ``bezier_rotation`` is the profile evaluated the way Blender evaluates it, so fitting
the knots of that very curve (not a polyline through points of a smoothed centre line) puts the executed
wall where the points are. A solidified profile is a wall from the curve to its right (the side the
``solidify`` of ``bezier_rotation`` grows towards: a profile running up the axis at radius r gives a wall from
r outwards), so each point's residual is its distance to the nearer face of that wall.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

RESOLUTION = 12  # Blender's parameter steps per Bezier segment of a new curve (DEFAULT_RESOLUTION)
AUTO_LENGTH = 2.5614  # Blender's AUTO handle length divisor (calchandleNurb_intern)
AUTO_CLAMP = 5.0  # ... and its bound on the ratio of the two neighbour distances
VECTOR = 1
FIT_POINTS = 700
ROUNDS = 20  # Levenberg-Marquardt rounds
SMOOTH_ROUNDS = 8  # ... of each refit with a corner made smooth (from the fitted knots)
DAMPING = 1e-3
DAMPING_TRIES = 6
STEP = 1e-5  # finite-difference step of the curve's derivative in its knots, relative to the size
REVERSE = 0.5  # weight of the curve-to-points term against the points-to-wall one
TOLERANCE = 1e-6  # a round that moves no knot further than this (relative to the size) ends the fit
SMOOTHER = 0.95  # a corner made smooth must lower the fit's cost at least this much
FOLD = np.radians(120)
MIN_THICKNESS = 1e-4  # relative to the profile's size


def handles(knots: np.ndarray, codes: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Left and right handles of an open Bezier spline through ``knots`` (k, 2) with ``codes`` two per knot
    (0 AUTO, 1 VECTOR), computed like Blender: an end knot's missing neighbour is its other one mirrored."""
    k = len(knots)
    prev = np.vstack([2 * knots[:1] - knots[1:2], knots[:-1]])
    nxt = np.vstack([knots[1:], 2 * knots[-1:] - knots[-2:-1]])
    a, b = knots - prev, nxt - knots
    len_a, len_b = np.linalg.norm(a, axis=1), np.linalg.norm(b, axis=1)
    len_a[len_a == 0] = 1.0
    len_b[len_b == 0] = 1.0
    tangent = b / len_b[:, None] + a / len_a[:, None]
    length = np.linalg.norm(tangent, axis=1) * AUTO_LENGTH
    length[length == 0] = 1.0
    la, lb = np.minimum(len_a, AUTO_CLAMP * len_b), np.minimum(len_b, AUTO_CLAMP * len_a)
    left = knots - tangent * (la / length)[:, None]
    right = knots + tangent * (lb / length)[:, None]
    codes = np.asarray(codes).reshape(k, 2)
    left = np.where(codes[:, :1] == VECTOR, knots - a / 3, left)
    right = np.where(codes[:, 1:] == VECTOR, knots + b / 3, right)
    return left, right


def sample(knots: np.ndarray, codes: list[int], resolution: int = RESOLUTION) -> np.ndarray:
    """The polyline Blender makes of the spline: ``resolution`` uniform steps per segment, one edge where both
    inner handles of a segment are VECTOR."""
    left, right = handles(knots, codes)
    c = np.asarray(codes).reshape(len(knots), 2)
    t = np.linspace(0.0, 1.0, resolution + 1)[1:, None]
    out = [knots[:1]]
    for s in range(len(knots) - 1):
        if c[s, 1] == VECTOR and c[s + 1, 0] == VECTOR:
            out.append(knots[s + 1:s + 2])
            continue
        p0, p1, p2, p3 = knots[s], right[s], left[s + 1], knots[s + 1]
        out.append((1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3)
    return np.vstack(out)


def _wall(q: np.ndarray, line: np.ndarray, thickness: float) -> tuple[np.ndarray, ...]:
    """Each point's residual to the wall between polyline ``line`` and its offset ``thickness`` to the right
    (the faces; past an end, the rim across them; a solid's wall is the line itself) and how it moves: the
    residual is u . (q - F) with the point F = (1 - w) line[j] + w line[j + 1] + s thickness n on the wall.
    Returns (residual, j, w, u, s, n)."""
    seg = np.diff(line, axis=0)
    length2 = np.maximum(np.einsum("ij,ij->i", seg, seg), 1e-18)
    # every segment (a straight edge may be long: the nearest vertices need not be its ends)
    off = q[:, None] - line[None, :-1]
    raw = np.einsum("nkc,kc->nk", off, seg) / length2
    w = np.clip(raw, 0.0, 1.0)
    gap = off - w[..., None] * seg
    j = np.argmin(np.einsum("nkc,nkc->nk", gap, gap), axis=1)
    rows = np.arange(len(q))
    w, raw = w[rows, j], raw[rows, j]
    unit = seg[j] / np.sqrt(length2[j])[:, None]
    n = np.stack([unit[:, 1], -unit[:, 0]], axis=1)  # the right normal: the side the wall grows to
    foot = line[j] + w[:, None] * seg[j]
    d = np.einsum("nc,nc->n", q - foot, n)
    s = (thickness > 0) & (np.abs(d - thickness) < np.abs(d))  # on the far face
    s = s.astype(float)
    u = n.copy()
    residual = d - s * thickness
    # past an end the nearest wall is its rim, from the end point across to the far face
    past = ((j == 0) & (raw < 0)) | ((j == len(seg) - 1) & (raw > 1))
    if past.any():
        across = np.clip(d[past] / thickness, 0.0, 1.0) if thickness > 0 else np.zeros(past.sum())
        miss = q[past] - foot[past] - across[:, None] * thickness * n[past]
        gap = np.linalg.norm(miss, axis=1)
        s[past], residual[past] = across, gap
        u[past] = miss / np.maximum(gap, 1e-12)[:, None]
    return residual, j, w, u, s, n


def folds(knots: np.ndarray, codes: list[int]) -> bool:
    """Whether the profile turns back on itself somewhere (a hairpin: consecutive steps more than FOLD apart),
    as a fit that hooks a rim's loosely held end back along the wall does; a wall does not."""
    step = np.diff(sample(knots, codes), axis=0)
    step = step[np.linalg.norm(step, axis=1) > 1e-12]
    unit = step / np.linalg.norm(step, axis=1, keepdims=True)
    return bool(np.any(np.einsum("ij,ij->i", unit[:-1], unit[1:]) < np.cos(FOLD)))


def wall_residual(q: np.ndarray, knots: np.ndarray, codes: list[int], thickness: float) -> np.ndarray:
    """Each point's distance to the wall the profile makes (its faces and rims; the curve itself for a solid)."""
    return np.abs(_wall(q, sample(knots, codes), thickness)[0])


@dataclass(frozen=True)
class Fitted:
    """A fitted profile: its knots and handle codes, the wall thickness (0: a solid), the points' median
    distance to the wall and the fit's robust cost."""

    knots: np.ndarray
    codes: list[int]
    thickness: float
    miss: float
    cost: float


def fit(hr: np.ndarray, knots: np.ndarray, codes: list[int], thickness: float, scale: float,
        rounds: int = ROUNDS) -> Fitted:
    """Knots (those on the axis stay on it) and thickness (a shell's; 0 stays 0) that bring the executed wall
    onto the (radius, height) points ``hr`` and keep it near them: Levenberg-Marquardt on each point's
    distance to its nearer wall face and, both ways like the Chamfer distance, on each curve sample's distance
    to its nearest point beyond ``scale`` (weighted by the arc length it stands for; without it an end may run
    on past the points); the feet found again every round, Huber weights at ``scale`` (the points' spread) so a stray
    point does not pull the curve."""
    # evenly through the points (no random draw: the proposers after this one see the caller's stream as it was)
    q = hr[np.unique(np.linspace(0, len(hr) - 1, min(FIT_POINTS, len(hr))).astype(int))]
    tree = cKDTree(q)
    free = knots[:, 0] > 0  # a knot on the axis keeps its zero radius
    shell = thickness > 0
    size = float(np.ptp(hr, axis=0).max())
    step = STEP * size

    def unpack(x: np.ndarray) -> tuple[np.ndarray, float]:
        k = knots.copy()
        k[free, 0] = x[:free.sum()]
        k[:, 1] = x[free.sum():free.sum() + len(k)]
        return k, (x[-1] if shell else 0.0)

    def residual(x: np.ndarray) -> tuple[np.ndarray, tuple]:
        k, t = unpack(x)
        line = sample(k, codes)
        r, j, w, u, s, n = _wall(q, line, t)
        gap, near = tree.query(line)
        edge = np.linalg.norm(np.diff(line, axis=0), axis=1)
        share = np.sqrt(REVERSE * len(q) * (np.r_[edge, 0] + np.r_[0, edge]) / (2 * max(edge.sum(), 1e-12)))
        share = np.where(gap > scale, share, 0.0)  # within the points' spread a sample is on them
        away = (line - q[near]) / np.maximum(gap, 1e-12)[:, None]
        return np.concatenate([r, share * np.maximum(gap - scale, 0.0)]), (j, w, u, s, n, share, away)

    def jacobian(x: np.ndarray, state: tuple) -> np.ndarray:
        j, w, u, s, n, share, away = state
        base = sample(unpack(x)[0], codes)
        jac = np.empty((len(q) + len(base), len(x)))
        for i in range(len(x) - shell):
            dx = x.copy()
            dx[i] += step
            moved = (sample(unpack(dx)[0], codes) - base) / step
            # the wall point F moves with its segment's end points
            jac[:len(q), i] = -np.einsum("nc,nc->n", u, (1 - w)[:, None] * moved[j] + w[:, None] * moved[j + 1])
            jac[len(q):, i] = share * np.einsum("nc,nc->n", away, moved)
        if shell:
            jac[:, -1] = np.r_[-s * np.einsum("nc,nc->n", u, n), np.zeros(len(base))]
        return jac

    def cost(r: np.ndarray) -> float:
        a = np.abs(r)
        return float(np.sum(np.where(a < scale, 0.5 * a ** 2, scale * (a - 0.5 * scale))))

    x = np.concatenate([knots[free, 0], knots[:, 1], [thickness] if shell else []])
    r, state = residual(x)
    now, damping = cost(r), DAMPING
    for _ in range(rounds):
        jac = jacobian(x, state)
        weight = np.where(np.abs(r) < scale, 1.0, scale / np.maximum(np.abs(r), 1e-18))
        a = jac.T @ (weight[:, None] * jac)
        g = jac.T @ (weight * r)
        for _ in range(DAMPING_TRIES):
            delta = -np.linalg.solve(a + damping * np.diag(np.diag(a) + 1e-12), g)
            got, got_state = residual(x + delta)
            if cost(got) < now:
                x, r, state, now = x + delta, got, got_state, cost(got)
                damping /= 3
                break
            damping *= 4
        else:
            break
        if np.abs(delta).max() < TOLERANCE * size:
            break
    k, t = unpack(x)
    k[:, 0] = np.maximum(k[:, 0], 0.0)
    return Fitted(k, list(codes), max(t, MIN_THICKNESS * size) if shell else 0.0,
                  float(np.median(np.abs(r[:len(q)]))), now)


def smoothed(hr: np.ndarray, start: Fitted, scale: float) -> Fitted:
    """``start`` with each inner corner (VECTOR knot) made smooth (AUTO) and refitted where that lowers the
    fit's cost by SMOOTHER: a polyline through few knots turns sharply at every knot, so the corners found
    on it are often bends of a smooth wall."""
    best = start
    for i in range(1, len(start.knots) - 1):
        if best.codes[2 * i] != VECTOR:
            continue
        codes = list(best.codes)
        codes[2 * i:2 * i + 2] = [0, 0]
        trial = fit(hr, best.knots, codes, best.thickness, scale, SMOOTH_ROUNDS)
        if trial.cost < SMOOTHER * best.cost:
            best = trial
    return best
