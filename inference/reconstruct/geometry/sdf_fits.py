"""Robust least-squares fits of Blender primitives to points by their signed distance.

A primitive (cube, cylinder, UV sphere, cone, torus: Blender's unit shapes) is placed by a centre, per-axis
half-extents and a rotation. Its distance at a point is the unit shape's signed distance divided by the
length of its gradient in world units (first order, exact for a uniform scale). A soft-L1 loss with a
scale of about the sampling noise lets the fit follow the majority of the points and ignore the rest, so
a boolean's base primitive is found from the part of its surface the operands left alone."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.geometry.frames import frame_with_z, principal_axes
from inference.reconstruct.geometry.moment_fits import PrimitiveFit

KINDS = ("cube", "cylinder", "uv_sphere", "cone", "torus")
TORUS_MINOR = 0.25
TOL = 0.008  # soft-L1 scale and inlier distance, in part sizes (the part's points span about 1)
MAX_ITERATIONS = 40
FINAL_ITERATIONS = 20  # per stage of a kind's final fit
SCREEN_POINTS = 300    # starts are screened on an even subset of this many points
WIDE = 3.0  # the first fits use a loss this many times wider (graduated: far starts still see the surface)


def _unit(v: np.ndarray, length: np.ndarray) -> np.ndarray:
    return v / np.maximum(length, 1e-12)[:, None]


def _radial(u: np.ndarray, dr: np.ndarray, dz: np.ndarray) -> np.ndarray:
    """A gradient in (radius, z) of a solid of revolution about local Z, as a 3D gradient."""
    r = np.maximum(np.hypot(u[:, 0], u[:, 1]), 1e-12)
    return np.stack([dr * u[:, 0] / r, dr * u[:, 1] / r, dz], axis=1)


def _capsule_box(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Signed distance of a 2D box from per-axis excesses ``a``, ``b`` (distance minus half size), and its
    gradient in (a, b)."""
    ma, mb = np.maximum(a, 0.0), np.maximum(b, 0.0)
    out = np.hypot(ma, mb)
    outside = out > 0
    first = a >= b
    ga = np.where(outside, ma / np.maximum(out, 1e-12), first * 1.0)
    gb = np.where(outside, mb / np.maximum(out, 1e-12), (~first) * 1.0)
    return out + np.minimum(np.maximum(a, b), 0.0), ga, gb


def _cone(u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    r, z = np.hypot(u[:, 0], u[:, 1]), u[:, 2]
    best_d = np.full(len(u), np.inf)
    vec = np.zeros((len(u), 2))
    for (ar, az), (br, bz) in (((0.0, -1.0), (1.0, -1.0)), ((1.0, -1.0), (0.0, 1.0))):
        dr, dz = br - ar, bz - az
        t = np.clip(((r - ar) * dr + (z - az) * dz) / (dr * dr + dz * dz), 0.0, 1.0)
        vr, vz = r - ar - t * dr, z - az - t * dz
        d = np.hypot(vr, vz)
        closer = d < best_d
        best_d = np.where(closer, d, best_d)
        vec[closer] = np.column_stack([vr, vz])[closer]
    inside = (z >= -1.0) & (z <= 1.0) & (r <= (1.0 - z) / 2)
    sign = np.where(inside, -1.0, 1.0)
    g = _unit(vec, best_d) * sign[:, None]
    return sign * best_d, _radial(u, g[:, 0], g[:, 1])


def unit_sdf(kind: str, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed distance (negative inside) to Blender's unit ``kind`` at unit-space points ``u`` (n, 3), and
    its gradient in unit space."""
    if kind == "cube":
        q = np.abs(u) - 1.0
        m = np.maximum(q, 0.0)
        out = np.linalg.norm(m, axis=1)
        inner = np.eye(3)[np.argmax(q, axis=1)]
        g = np.where((out > 0)[:, None], _unit(m, out), inner) * np.sign(u + 1e-300)
        return out + np.minimum(q.max(axis=1), 0.0), g
    if kind == "uv_sphere":
        length = np.linalg.norm(u, axis=1)
        return length - 1.0, _unit(u, length)
    r, z = np.hypot(u[:, 0], u[:, 1]), u[:, 2]
    if kind == "cylinder":
        d, gr, gz = _capsule_box(r - 1.0, np.abs(z) - 1.0)
        return d, _radial(u, gr, gz * np.sign(z + 1e-300))
    if kind == "cone":  # base radius 1 at z = -1, apex at z = +1
        return _cone(u)
    if kind == "torus":
        h = np.hypot(r - 1.0, z)
        return h - TORUS_MINOR, _radial(u, (r - 1.0) / np.maximum(h, 1e-12), z / np.maximum(h, 1e-12))
    raise ValueError(f"unit_sdf(): unknown primitive kind {kind!r}")


def _distance_and_jacobian(fit: PrimitiveFit, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First-order world distance and its Jacobian in (centre, log scale, small turn of the frame)."""
    x = points - fit.centre
    u = x @ fit.frame / fit.scale
    d, grad = unit_sdf(fit.kind, u)
    world = (grad / fit.scale) @ fit.frame.T
    g = np.maximum(np.linalg.norm(world, axis=1), 1e-3)
    jac = np.concatenate([-world, -grad * u, np.cross(world, x)], axis=1) / g[:, None]
    return d / g, jac


def distance(fit: PrimitiveFit, points: np.ndarray) -> np.ndarray:
    """Approximate signed distance of ``points`` to the placed primitive, in world units."""
    return _distance_and_jacobian(fit, points)[0]


def _turn(w: np.ndarray) -> np.ndarray:
    """The rotation matrix of rotation vector ``w`` (Rodrigues)."""
    angle = float(np.sqrt(w @ w))
    if angle < 1e-12:
        return np.eye(3)
    k = w / angle
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(angle) * cross + (1 - np.cos(angle)) * (cross @ cross)


def _step(fit: PrimitiveFit, delta: np.ndarray) -> PrimitiveFit:
    frame = _turn(delta[6:9]) @ fit.frame
    return PrimitiveFit(fit.kind, fit.centre + delta[:3], fit.scale * np.exp(np.clip(delta[3:6], -1, 1)), frame)


def solve_small(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x = b`` for a small symmetric positive definite ``a`` by elimination without pivoting (LAPACK's
    threads cost milliseconds per call for a 9 x 9 system on a loaded machine)."""
    m = np.column_stack([a, b])
    n = len(b)
    for k in range(n):
        m[k] /= m[k, k]
        rows = np.arange(n) != k
        m[rows] -= np.outer(m[rows, k], m[k])
    return m[:, n]


def _cost(d: np.ndarray, tol: float, cauchy: bool) -> float:
    z = (d / tol) ** 2
    return float(np.sum(np.log1p(z) if cauchy else np.sqrt(1.0 + z) - 1.0))


def _weights(d: np.ndarray, tol: float, cauchy: bool) -> np.ndarray:
    z = (d / tol) ** 2
    return 1.0 / (1.0 + z) if cauchy else 1.0 / np.sqrt(1.0 + z)


# (centre, log scale, turn) steps of a shape that keeps its proportions: one log scale for all three axes
_TIED = np.zeros((9, 7))
_TIED[:3, :3] = np.eye(3)
_TIED[3:6, 3] = 1.0
_TIED[6:, 4:] = np.eye(3)


def refit(init: PrimitiveFit, points: np.ndarray, tol: float = TOL, iterations: int = MAX_ITERATIONS,
          cauchy: bool = False, tied: bool = False) -> PrimitiveFit:
    """``init`` moved, scaled and turned to minimise the soft-L1 (or, ``cauchy``, the Cauchy) loss of the
    distance of ``points`` to its surface (Levenberg-Marquardt on iteratively reweighted residuals). The
    Cauchy loss all but ignores far points: it locks a good start onto the majority surface. ``tied`` keeps
    the proportions of ``init`` (one scale factor for all axes: a round sphere stays round)."""
    fit, damping = init, 1e-3
    d, jac = _distance_and_jacobian(fit, points)
    cost = _cost(d, tol, cauchy)
    for _ in range(iterations):
        w = _weights(d, tol, cauchy)
        j = jac @ _TIED if tied else jac
        a = np.einsum("ni,nj->ij", j, j * w[:, None])
        b = -np.einsum("ni,n->i", j, w * d)
        delta = solve_small(a + damping * np.diag(np.diag(a) + 1e-9), b)
        trial = _step(fit, _TIED @ delta if tied else delta)
        td, tjac = _distance_and_jacobian(trial, points)
        tcost = _cost(td, tol, cauchy)
        if tcost < cost:
            converged = cost - tcost < 1e-6 * cost
            fit, d, jac, cost, damping = trial, td, tjac, tcost, max(damping / 3, 1e-7)
            if converged:
                break
        else:
            damping *= 4
            if damping > 1e6:
                break
    return fit


def inlier_share(fit: PrimitiveFit, points: np.ndarray, tol: float = TOL) -> float:
    return float(np.mean(np.abs(distance(fit, points)) < 2 * tol))


def _extents(points: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centre and robust half-extents of ``points`` along the frame ``rows``."""
    local = points @ rows.T
    lo, hi = np.percentile(local, 1, axis=0), np.percentile(local, 99, axis=0)
    return ((lo + hi) / 2) @ rows, np.maximum((hi - lo) / 2, 1e-3)


def normal_axes(points: np.ndarray, normals: np.ndarray, rng: np.random.Generator,
                patches: int = 3) -> list[np.ndarray]:
    """Likely axes of a cylindrical surface: the direction least spanned by the normals, of all the points
    and of a few neighbourhoods of random points (one of several crossing cylinders each)."""
    out = []
    k = min(len(points), max(20, len(points) // 4))
    tree = cKDTree(points)
    picks = [np.arange(len(points))] + [tree.query(points[i], k)[1] for i in rng.choice(len(points), patches)]
    for idx in picks:
        nn = normals[idx]
        out.append(np.linalg.eigh(nn.T @ nn)[1][:, 0])
    return out


FLAT = np.cos(np.radians(8.0))  # normals within this angle of each other count as one flat direction
FRAME_NORMALS = 400


def normal_frame(normals: np.ndarray) -> np.ndarray | None:
    """Rows of a frame from the two densest perpendicular normal directions (a box's faces stand out from
    the spread normals of a curved operand), or None when the normals have no flat direction."""
    n = normals[:: max(1, len(normals) // FRAME_NORMALS)]
    close = np.abs(n @ n.T) > FLAT
    density = close.sum(axis=1)
    first = int(np.argmax(density))
    if density[first] < 0.05 * len(n):
        return None
    across = np.abs(n @ n[first]) < np.sin(np.radians(10.0))
    if not across.any():
        return None
    second = int(np.flatnonzero(across)[np.argmax(density[across])])
    a = n[first]
    b = n[second] - a * (a @ n[second])
    b /= np.linalg.norm(b)
    return np.array([a, b, np.cross(a, b)])


def _faces_box(points: np.ndarray, normals: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centre and half-extents along ``rows`` from the points whose normals face along each row (the
    box's own faces), else from all points."""
    centre, half = np.zeros(3), np.zeros(3)
    for k, axis in enumerate(rows):
        t = points @ axis
        facing = np.abs(normals @ axis) > FLAT
        if facing.sum() >= 6:
            t = t[facing]
        lo, hi = np.percentile(t, 2), np.percentile(t, 98)
        centre += axis * (lo + hi) / 2
        half[k] = max((hi - lo) / 2, 1e-3)
    return centre, half


def initial_fits(points: np.ndarray, kinds: tuple[str, ...] = KINDS, normals: np.ndarray | None = None,
                 rng: np.random.Generator | None = None) -> list[PrimitiveFit]:
    """Starting placements of each kind in the points' principal frame: a cylinder, cone and torus about
    each principal axis (a cone with its base at either end), half-extents from robust percentiles; with
    ``normals``, also cylinders about the axes the normals suggest."""
    _, axes, _ = principal_axes(points)
    centre, half = _extents(points, axes)
    out = []
    for kind in kinds:
        if kind in ("cube", "uv_sphere"):
            out.append(PrimitiveFit(kind, centre, half, axes.T))
            continue
        for k in range(3):
            i, j = (k + 1) % 3, (k + 2) % 3
            scale = np.array([half[i], half[j], half[k]])
            if kind == "torus":
                scale = np.array([half[i] / 1.25, half[j] / 1.25, half[k] / TORUS_MINOR])
            for sign in ((1.0, -1.0) if kind == "cone" else (1.0,)):
                out.append(PrimitiveFit(kind, centre, scale, frame_with_z(sign * axes[k], axes[i])))
    rows = None if normals is None else normal_frame(normals)
    if rows is not None and "cube" in kinds:
        out.append(PrimitiveFit("cube", *_faces_box(points, normals, rows), rows.T))
    if "cylinder" in kinds and normals is not None:
        for axis in normal_axes(points, normals, rng if rng is not None else np.random.default_rng(0)):
            frame = frame_with_z(axis)
            c, h = _extents(points, frame.T)
            out.append(PrimitiveFit("cylinder", c, h, frame))
    return out


def best_fits(points: np.ndarray, kinds: tuple[str, ...] = KINDS, keep: int = 3, tol: float = TOL,
              screen_iterations: int = 6, normals: np.ndarray | None = None,
              rng: np.random.Generator | None = None, extra: int = 0,
              usable: Callable[[PrimitiveFit], bool] | None = None,
              round_spheres: bool = False) -> list[tuple[PrimitiveFit, float]]:
    """The ``keep`` best robust fits (with their inlier share), at most one per kind: every start screened
    by a short fit, the best start of each kind fitted to convergence; with ``extra``, also that many of the
    kinds the screening left out whose full fit has more points on it than every kept one's (and that
    ``usable`` says may be used), the best first (a short fit can rank the true kind low); with
    ``round_spheres`` also spheres from round starts (see _starts)."""
    screened: dict[str, tuple[float, PrimitiveFit, bool]] = {}
    few = points[:: max(1, len(points) // SCREEN_POINTS)]
    for init, tied in _starts(points, kinds, normals, rng, round_spheres):
        fit = refit(init, few, WIDE * tol, screen_iterations, cauchy=True, tied=tied)
        share = inlier_share(fit, few, tol)
        if init.kind not in screened or share > screened[init.kind][0]:
            screened[init.kind] = (share, fit, tied)
    ranked = sorted(screened.values(), key=lambda e: -e[0])
    out = []
    for _, fit, tied in ranked[:len(ranked) if extra else keep]:
        final = refit(refit(fit, points, WIDE * tol, FINAL_ITERATIONS, cauchy=True, tied=tied), points, tol,
                      FINAL_ITERATIONS, cauchy=True, tied=tied)
        out.append((final, inlier_share(final, points, tol)))
    top = max((e[1] for e in out[:keep]), default=0.0)
    others = [e for e in out[keep:] if e[1] > top and (usable is None or usable(e[0]))]
    return sorted(out[:keep] + sorted(others, key=lambda e: -e[1])[:extra], key=lambda e: -e[1])


def _starts(points: np.ndarray, kinds: tuple[str, ...], normals: np.ndarray | None,
            rng: np.random.Generator | None, round_spheres: bool) -> list[tuple[PrimitiveFit, bool]]:
    """The initial fits (free to change their proportions) and, with ``round_spheres``, round ones as wide as the
    points across their longest axis, at its middle and either end, which keep their proportions (an
    ellipsoid stretched over a union's base and its block fits neither; a round base does)."""
    out = [(init, False) for init in initial_fits(points, kinds, normals, rng)]
    if round_spheres and "uv_sphere" in kinds:
        _, axes, _ = principal_axes(points)
        centre, half = _extents(points, axes)
        radius = float(np.sqrt(half[1] * half[2]))
        out += [(PrimitiveFit("uv_sphere", centre + t * max(half[0] - radius, 0.0) * axes[0], np.full(3, radius),
                              axes.T), True) for t in (-1.0, 0.0, 1.0)]
    return out


def surface_samples(fit: PrimitiveFit, n: int, rng: np.random.Generator) -> np.ndarray:
    """About ``n`` points on the placed primitive's surface (random unit-space points projected onto the unit
    shape by two Newton steps; not area-uniform, enough for coverage tests)."""
    u = rng.uniform(-1.3, 1.3, (n, 3))
    for _ in range(2):
        d, grad = unit_sdf(fit.kind, u)
        u = u - d[:, None] * grad
    keep = np.abs(unit_sdf(fit.kind, u)[0]) < 1e-3
    return fit.centre + (u[keep] * fit.scale) @ fit.frame.T
