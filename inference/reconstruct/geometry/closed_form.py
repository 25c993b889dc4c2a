"""Closed-form primitive fits in numpy (oriented box, finite cylinder, sphere/ellipsoid) with their surface
distance and area-uniform surface samples: the stand-ins that decomposition and the proposers score with."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.geometry.frames import axes_with_z, cross, principal_axes, proper

LOW, HIGH = 0.5, 99.5  # robust extent percentiles
LATERAL = 0.35  # |n·axis| under which a point counts as on a cylinder's side


def pick_weighted(weights: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` indices drawn with probabilities proportional to ``weights``."""
    cumulative = np.cumsum(weights)
    return np.minimum(np.searchsorted(cumulative, rng.random(n) * cumulative[-1], side="right"), len(weights) - 1)


@dataclass
class Box:
    centre: np.ndarray
    axes: np.ndarray  # rows: the box's local X, Y, Z in world coordinates (right-handed)
    half: np.ndarray

    def distance(self, points: np.ndarray) -> np.ndarray:
        q = np.abs((points - self.centre) @ self.axes.T) - self.half
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
        return np.where(np.any(q > 0, axis=1), outside, -q.max(axis=1))

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        h = np.maximum(self.half, 1e-9)
        areas = np.array([h[1] * h[2], h[0] * h[2], h[0] * h[1]])
        face = pick_weighted(areas, n, rng)
        local = rng.uniform(-1, 1, size=(n, 3)) * h
        side = np.where(rng.random(n) < 0.5, -1.0, 1.0)
        local[np.arange(n), face] = side * h[face]
        return local @ self.axes + self.centre

    def normals_at(self, x: np.ndarray) -> np.ndarray:
        """Outward unit normals at surface points ``x`` (the face each lies on)."""
        q = (x - self.centre) @ self.axes.T
        k = np.argmax(np.abs(q) / np.maximum(self.half, 1e-9), axis=1)
        local = np.zeros_like(q)
        local[np.arange(len(q)), k] = np.sign(q[np.arange(len(q)), k])
        return local @ self.axes


@dataclass
class Cylinder:
    centre: np.ndarray
    axis: np.ndarray  # unit
    radius: float
    half_height: float

    def _local(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = points - self.centre
        t = d @ self.axis
        rho = np.linalg.norm(d - t[:, None] * self.axis, axis=1)
        return t, rho

    def distance(self, points: np.ndarray) -> np.ndarray:
        t, rho = self._local(points)
        dr, dz = rho - self.radius, np.abs(t) - self.half_height
        outside = np.hypot(np.maximum(dr, 0), np.maximum(dz, 0))
        return np.where((dr > 0) | (dz > 0), outside, np.minimum(-dr, -dz))

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        r, hh = max(self.radius, 1e-9), max(self.half_height, 1e-9)
        side, cap = 2 * np.pi * r * 2 * hh, np.pi * r * r
        kind = pick_weighted(np.array([side, cap, cap]), n, rng)
        angle = rng.uniform(0, 2 * np.pi, n)
        radial = np.where(kind == 0, r, r * np.sqrt(rng.random(n)))
        height = np.where(kind == 0, rng.uniform(-hh, hh, n), np.where(kind == 1, hh, -hh))
        frame = axes_with_z(self.axis)
        local = np.stack([radial * np.cos(angle), radial * np.sin(angle), height], axis=1)
        return local @ frame + self.centre

    def normals_at(self, x: np.ndarray) -> np.ndarray:
        """Outward unit normals at surface points ``x`` (a cap's axis or the side's radial direction)."""
        t, rho = self._local(x)
        radial = x - self.centre - t[:, None] * self.axis
        radial /= np.maximum(np.linalg.norm(radial, axis=1, keepdims=True), 1e-12)
        on_cap = (np.abs(t) - self.half_height) > (rho - self.radius)
        return np.where(on_cap[:, None], np.sign(t)[:, None] * self.axis, radial)


@dataclass
class Ellipsoid:
    centre: np.ndarray
    axes: np.ndarray  # rows
    half: np.ndarray

    def distance(self, points: np.ndarray) -> np.ndarray:
        """Approximate surface distance (exact for a sphere): radial gap scaled by the local radius."""
        q = (points - self.centre) @ self.axes.T
        h = np.maximum(self.half, 1e-9)
        k = np.linalg.norm(q / h, axis=1)
        return np.abs(1 - k) * np.linalg.norm(q, axis=1) / np.maximum(k, 1e-9)

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        u = rng.normal(size=(n, 3))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        return (u * self.half) @ self.axes + self.centre

    def normals_at(self, x: np.ndarray) -> np.ndarray:
        """Outward unit normals at surface points ``x`` (the gradient of |q / half|)."""
        g = ((x - self.centre) @ self.axes.T) / np.maximum(self.half, 1e-9) ** 2
        g /= np.maximum(np.linalg.norm(g, axis=1, keepdims=True), 1e-12)
        return g @ self.axes


Shape = Box | Cylinder | Ellipsoid


def fit_box(points: np.ndarray, axes: np.ndarray | None = None) -> Box:
    """Box along ``axes`` (default: the smaller of the PCA box and the world-axis box) from robust extents."""
    options = [axes] if axes is not None else [principal_axes(points)[1], np.eye(3)]
    best = None
    for a in options:
        local = points @ a.T
        lo, hi = np.percentile(local, [LOW, HIGH], axis=0)
        half = np.maximum((hi - lo) / 2, 1e-6)
        volume = float(np.prod(half + 1e-3 * half.max()))
        if best is None or volume < best[0] - 1e-12:
            best = (volume, Box(((lo + hi) / 2) @ a, a, half))
    return best[1]


FACE_BAND = 0.05  # of the box's extent: points this near a face (and over it) are that face's points
FACE_NORMAL = 0.8  # cosine between a face's points' normals and the face's
FACE_MOVE = 0.002  # of the box's size: a face moved less than this stays where it is
FACE_MIN = 0.02  # share of the points a face must hold to be placed on them


def faces_on_points(box: Box, points: np.ndarray, normals: np.ndarray) -> Box:
    """``box`` with each face moved onto the median of the points on it, facing its way (noise spreads a
    scanned face about its plane, and a percentile extent sits outside by the noise), a face with too few such
    points (an unseen bottom) left where the extents put it; ``box`` itself when no face moves by FACE_MOVE."""
    local = (points - box.centre) @ box.axes.T
    facing = normals @ box.axes.T
    low, high = -box.half.copy(), box.half.copy()
    band = FACE_BAND * 2 * box.half.max()
    for k in range(3):
        others = [j for j in range(3) if j != k]
        over = np.all(np.abs(local[:, others]) <= box.half[others], axis=1)
        for side, bound in ((-1, low), (1, high)):
            on = over & (np.abs(local[:, k] - side * box.half[k]) <= band) & (side * facing[:, k] > FACE_NORMAL)
            if on.sum() >= max(10, FACE_MIN * len(points)):
                bound[k] = float(np.median(local[on, k]))
    if np.any(high - low <= 0) or np.abs(np.concatenate([low + box.half, high - box.half])).max() \
            < FACE_MOVE * 2 * box.half.max():
        return box  # a clean face already lies on its extent
    return Box(box.centre + ((low + high) / 2) @ box.axes, box.axes, (high - low) / 2)


def min_area_direction(xy: np.ndarray) -> np.ndarray:
    """Unit 2D direction of the minimum-area bounding rectangle's first side (coarse-to-fine angle search)."""
    def area(theta: np.ndarray) -> np.ndarray:
        c, s = np.cos(theta), np.sin(theta)
        a = xy @ np.stack([c, s])
        b = xy @ np.stack([-s, c])
        return np.ptp(a, axis=0) * np.ptp(b, axis=0)

    coarse = np.linspace(0, np.pi / 2, 37)[:-1]
    best = coarse[int(np.argmin(area(coarse)))]
    fine = best + np.linspace(-np.pi / 72, np.pi / 72, 21)
    best = fine[int(np.argmin(area(fine)))]
    return np.array([np.cos(best), np.sin(best)])


def slab_box(points: np.ndarray, normals: np.ndarray, bins: int = 64, significant: float = 0.25) -> Box | None:
    """A plate's box robust to stubs of other parts: the thickness spans the dense slabs (its two faces) of the
    points' distribution along the dominant normal direction, the outline comes from the points inside."""
    if normals is None or len(points) < 20:
        return None
    _, vecs = np.linalg.eigh(normals.T @ normals)
    n = vecs[:, 2]
    proj = points @ n
    counts, edges = np.histogram(proj, bins=bins)
    dense = np.flatnonzero(counts >= significant * counts.max())
    lo, hi = edges[dense[0]], edges[dense[-1] + 1]
    inside = (proj >= lo) & (proj <= hi)
    if inside.sum() < 10:
        return None
    frame = axes_with_z(n)
    u = min_area_direction(points[inside] @ frame[:2].T)
    axes = proper(np.array([u @ frame[:2], cross(n, u @ frame[:2]), n]))
    local = points[inside] @ axes.T
    low, high = np.percentile(local, [LOW, HIGH], axis=0)
    low[2], high[2] = (lo, hi) if axes[2] @ n > 0 else (-hi, -lo)
    return Box(((low + high) / 2) @ axes, axes, np.maximum((high - low) / 2, 1e-6))


def cylinder_axes(points: np.ndarray, normals: np.ndarray | None) -> list[np.ndarray]:
    """Axis candidates: the direction normals are perpendicular to (when normals are given), then the PCA axes."""
    axes = []
    if normals is not None and len(normals) >= 3:
        _, vecs = np.linalg.eigh(normals.T @ normals)
        axes.append(vecs[:, 0])
    axes.extend(principal_axes(points)[1])
    unique: list[np.ndarray] = []
    for a in axes:
        if all(abs(a @ b) < 0.995 for b in unique):
            unique.append(a / np.linalg.norm(a))
    return unique


def fit_circle(xy: np.ndarray) -> tuple[np.ndarray, float]:
    """Kåsa algebraic circle fit refined by a few Gauss–Newton steps on the geometric distance."""
    A = np.column_stack([2 * xy, np.ones(len(xy))])
    b = (xy ** 2).sum(axis=1)
    sol, *_ = np.linalg.lstsq(A, b, rcond=None)
    centre = sol[:2]
    radius = float(np.sqrt(max(sol[2] + centre @ centre, 1e-12)))
    for _ in range(3):
        d = xy - centre
        rho = np.maximum(np.linalg.norm(d, axis=1), 1e-12)
        J = np.column_stack([-d / rho[:, None], -np.ones(len(xy))])
        res = rho - radius
        step, *_ = np.linalg.lstsq(J, -res, rcond=None)
        centre, radius = centre + step[:2], radius + float(step[2])
    return centre, abs(radius)


def fit_cylinder(points: np.ndarray, normals: np.ndarray | None, axis: np.ndarray) -> Cylinder:
    frame = axes_with_z(axis)
    local = (points - points.mean(axis=0)) @ frame.T
    side = np.ones(len(points), dtype=bool)
    if normals is not None:
        lateral = np.abs(normals @ axis) < LATERAL
        if lateral.sum() >= max(12, 0.2 * len(points)):
            side = lateral
    centre2, radius = fit_circle(local[side, :2])
    if not np.isfinite(radius) or radius > 2 * np.ptp(local[:, :2], axis=0).max():
        centre2 = (local[:, :2].min(axis=0) + local[:, :2].max(axis=0)) / 2
        radius = float(np.ptp(local[:, :2], axis=0).mean() / 2)
    lo, hi = np.percentile(local[:, 2], [LOW, HIGH])
    centre = points.mean(axis=0) + np.array([centre2[0], centre2[1], (lo + hi) / 2]) @ frame
    return Cylinder(centre, frame[2], float(radius), float(max((hi - lo) / 2, 1e-6)))


def fit_ellipsoid(points: np.ndarray) -> Ellipsoid:
    axes = principal_axes(points)[1]
    local = points @ axes.T
    lo, hi = np.percentile(local, [LOW, HIGH], axis=0)
    return Ellipsoid(((lo + hi) / 2) @ axes, axes, np.maximum((hi - lo) / 2, 1e-6))


def fit_sphere(points: np.ndarray) -> Ellipsoid:
    A = np.column_stack([2 * points, np.ones(len(points))])
    sol, *_ = np.linalg.lstsq(A, (points ** 2).sum(axis=1), rcond=None)
    centre = sol[:3]
    radius = float(np.sqrt(max(sol[3] + centre @ centre, 1e-12)))
    return Ellipsoid(centre, np.eye(3), np.full(3, radius))


def candidate_shapes(points: np.ndarray, normals: np.ndarray | None, max_axes: int = 4,
                     ellipsoid: bool = True) -> list[Shape]:
    """The closed-form fits used to judge how well one primitive explains a set of points."""
    shapes: list[Shape] = [fit_box(points)]
    slab = slab_box(points, normals)
    if slab is not None:
        shapes.append(slab)
    shapes += [fit_cylinder(points, normals, a) for a in cylinder_axes(points, normals)[:max_axes]]
    if ellipsoid:
        shapes.append(fit_ellipsoid(points))
    return shapes


Unseen = Callable[[np.ndarray], np.ndarray]  # which unit normals face directions a partial input never saw
MIN_SEEN = 0.2  # share of a stand-in's samples that must face seen directions for the rest to be left out


def two_sided(shape: Shape, points: np.ndarray, tree: cKDTree, rng: np.random.Generator,
              n_samples: int = 400, unseen: Unseen | None = None) -> float:
    """Mean squared distance points→surface plus surface samples→``tree``'s points (a Chamfer distance to
    the stand-in); with ``unseen`` (``completion.Coverage.unseen`` of a scan), the samples facing directions
    the input never saw have nothing to match and are left out of the second half."""
    there = np.mean(shape.distance(points) ** 2)
    samples = shape.sample(n_samples, rng)
    if unseen is not None:
        seen = ~unseen(shape.normals_at(samples))
        if seen.mean() >= MIN_SEEN:
            samples = samples[seen]
    back, _ = tree.query(samples)
    return float(there + np.mean(back ** 2))


def best_fit(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator,
             n_samples: int = 400, max_axes: int = 4, whole: np.ndarray | None = None,
             ellipsoid: bool = True, unseen: Unseen | None = None) -> tuple[float, Shape]:
    """(cost, shape) of the closed-form primitive with the lowest two-sided distance: fitted to ``points``,
    measured against ``whole`` (the piece ``points`` were drawn from; default ``points`` themselves)."""
    whole = points if whole is None else whole
    tree = cKDTree(whole)
    scored = [(two_sided(s, whole, tree, rng, n_samples, unseen), i, s)
              for i, s in enumerate(candidate_shapes(points, normals, max_axes, ellipsoid))]
    cost, _, shape = min(scored, key=lambda item: (item[0], item[1]))
    return cost, shape
