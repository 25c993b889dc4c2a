"""Input points against reconstructed parts: per-point surface distance, nearest part and per-part Chamfer.

Each part's surface is sampled once (area-uniform samples plus one per triangle, each remembering its
triangle) and kept in a :class:`SurfaceCache` keyed by the part's mesh, so a comparison after an edit
resamples only the parts whose mesh changed. A point's distance is the exact distance to the nearest of the
triangles under its ``k`` nearest samples: never more than the distance to the nearest sample, and equal to
the exact point-to-mesh distance whenever the nearest triangle is among them (with samples this dense,
practically always). The maths is numpy/scipy only, in any units.
"""

from __future__ import annotations

import hashlib
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.metrics import _point_triangle_distance

Mesh = tuple[np.ndarray, np.ndarray]
CHAMFER_SAMPLES = 4096  # surface samples per part for the surface -> points half of its Chamfer distance
Progress = Callable[[float, str], None]


class Cancelled(Exception):
    """The comparison was cancelled through its ``cancel`` event."""


@dataclass(frozen=True)
class Comparison:
    distances: np.ndarray  # (N,) distance of each input point to the reconstructed surface
    nearest: list[str]  # the part whose surface that is, per point
    chamfer: dict[str, float]  # per part: L2 Chamfer distance between it and the input points nearest to it


@dataclass(frozen=True)
class _Surface:
    key: bytes
    samples: np.ndarray  # (M, 3) float64 points on the surface
    triangles: np.ndarray  # (T, 3, 3) float64 corners
    owner: np.ndarray  # (M,) triangle index of each sample
    tree: cKDTree  # over the samples
    low: np.ndarray  # bounding box of the triangles
    high: np.ndarray


def _mesh_key(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    digest = hashlib.blake2b(digest_size=16)
    for array in (np.ascontiguousarray(vertices, dtype=np.float32), np.ascontiguousarray(faces, dtype=np.int64)):
        digest.update(array.shape.__repr__().encode())
        digest.update(array.tobytes())
    return digest.digest()


def _triangle_areas(tri: np.ndarray) -> np.ndarray:
    return 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)


def _sample(key: bytes, vertices: np.ndarray, faces: np.ndarray, density: float, cap: int, seed: int) -> _Surface:
    """Samples by area, but long thin triangles (cylinder sides, fan caps) get about one sample per width
    along their length too, stratified from the apex to the short edge: a point on such a triangle then
    finds its own triangle among its nearest samples."""
    tri = np.asarray(vertices, dtype=np.float64)[np.asarray(faces, dtype=np.int64).reshape(-1, 3)]
    areas = _triangle_areas(tri)
    opposite = np.linalg.norm(np.roll(tri, -1, axis=1) - np.roll(tri, -2, axis=1), axis=2)  # edge facing corner i
    apex = opposite.argmin(axis=1)  # the corner facing the shortest edge: its height runs along the length
    tri_apex = np.take_along_axis(tri, (apex[:, None] + np.arange(3))[:, :, None] % 3, axis=1)
    longest = opposite.max(axis=1)
    # about length / width samples, but never closer than half the sample spacing: a triangle much smaller
    # than the spacing cannot hide a point's nearest surface by more than its own size
    slender = np.minimum(longest ** 2 / np.maximum(2 * areas, 1e-30), 2 * longest * np.sqrt(density))
    counts = np.maximum(np.round(areas * density), np.where(slender > 3, np.ceil(slender), 0)).astype(np.int64)
    if counts.sum() > cap:
        counts = np.floor(counts * (cap / counts.sum())).astype(np.int64)
    chosen = np.repeat(np.arange(len(tri)), counts)
    rng = np.random.default_rng(seed)
    stratum = np.arange(len(chosen)) - np.repeat(np.cumsum(counts) - counts, counts)
    r1 = np.sqrt((stratum + rng.random(len(chosen))) / np.maximum(counts[chosen], 1))
    r2 = rng.random(len(chosen))
    corners = tri_apex[chosen]
    random = ((1 - r1)[:, None] * corners[:, 0] + (r1 * (1 - r2))[:, None] * corners[:, 1]
              + (r1 * r2)[:, None] * corners[:, 2])
    samples = np.concatenate([random, tri.mean(axis=1)])  # every triangle is represented, however small
    owner = np.concatenate([chosen, np.arange(len(tri))])
    return _Surface(key, samples, tri, owner, cKDTree(samples), tri.min(axis=(0, 1)), tri.max(axis=(0, 1)))


class SurfaceCache:
    """Sampled part surfaces, resampled only for parts whose mesh changed.

    ``samples`` sets the density: the first parts seen share about that many samples by area, and later
    parts get the same density. Thread-safe: one comparison at a time uses the cache.
    """

    def __init__(self, samples: int = 60000, candidates: int = 8, seed: int = 0) -> None:
        self.samples, self.candidates, self.seed = samples, candidates, seed
        self._density: float | None = None
        self._surfaces: dict[str, _Surface] = {}
        self._lock = threading.Lock()
        self.resampled = 0  # parts (re)sampled by the last update

    def clear(self) -> None:
        with self._lock:
            self._surfaces.clear()
            self._density = None

    def update(self, parts: Mapping[str, Mesh], cancel: threading.Event | None = None,
               progress: Progress | None = None) -> dict[str, _Surface]:
        """The surfaces of ``parts`` (the ones with area), sampling new or changed meshes only."""
        with self._lock:
            keyed = {n: (_mesh_key(v, f), v, f) for n, (v, f) in parts.items() if len(f)}
            if self._density is None:
                total = sum(float(_triangle_areas(np.asarray(v, np.float64)[np.asarray(f, np.int64)]).sum())
                            for _, v, f in keyed.values())
                if not total > 0:
                    raise ValueError("compare(): no part with surface area to compare against")
                self._density = self.samples / total
            self._surfaces = {n: s for n, s in self._surfaces.items() if n in keyed and s.key == keyed[n][0]}
            todo = [n for n in keyed if n not in self._surfaces]
            for i, name in enumerate(todo):
                if cancel is not None and cancel.is_set():
                    raise Cancelled()
                if progress is not None:
                    progress(i / max(1, len(todo)), f"sampling {name}")
                key, v, f = keyed[name]
                surface = _sample(key, v, f, self._density, 4 * self.samples, self.seed)
                if len(surface.triangles) and _triangle_areas(surface.triangles).sum() > 0:
                    self._surfaces[name] = surface
            self.resampled = len(todo)
            surfaces = {n: self._surfaces[n] for n in keyed if n in self._surfaces}
        if not surfaces:
            raise ValueError("compare(): no part with surface area to compare against")
        return surfaces

    def compare(self, points: np.ndarray, parts: Mapping[str, Mesh], cancel: threading.Event | None = None,
                progress: Progress | None = None) -> Comparison:
        """Distances from ``points`` to ``parts``, the nearest part per point, and per-part Chamfer distances."""
        points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        if not len(points):
            raise ValueError("compare(): no input points")
        surfaces = self.update(parts, cancel, progress)
        names = list(surfaces)
        if progress is not None:
            progress(0.5, "nearest surface samples")
        # An upper bound per point (its nearest of every 8th sample), then, for every part whose box lies within
        # that bound, the exact distance to the triangles under the point's nearest samples of that part.
        coarse = np.concatenate([surfaces[n].samples[::8] for n in names])
        bound, _ = cKDTree(coarse).query(points, workers=1)
        distances = np.full(len(points), np.inf)
        nearest = np.zeros(len(points), dtype=np.int64)
        for i, name in enumerate(names):
            if cancel is not None and cancel.is_set():
                raise Cancelled()
            surface = surfaces[name]
            gap = np.linalg.norm(np.maximum(0.0, np.maximum(surface.low - points, points - surface.high)), axis=1)
            rows = np.flatnonzero(gap <= bound * (1 + 1e-9))
            if not len(rows):
                continue
            k = min(self.candidates, len(surface.samples))
            _, near = surface.tree.query(points[rows], k=k, workers=1)
            # each (point, triangle) pair once: neighbouring samples often lie on one triangle
            pairs = np.unique(np.arange(len(rows))[:, None] * len(surface.triangles)
                              + surface.owner[near.reshape(len(rows), k)])
            row, triangle = np.divmod(pairs, len(surface.triangles))
            d = np.full(len(rows), np.inf)
            np.minimum.at(d, row, _point_triangle_distance(points[rows[row]], surface.triangles[triangle]))
            better = d < distances[rows]
            distances[rows[better]] = d[better]
            nearest[rows[better]] = i
        if progress is not None:
            progress(0.9, "per-part Chamfer")
        chamfer = {}
        for i, name in enumerate(names):
            mine = nearest == i
            if mine.any():
                surface = surfaces[name].samples
                surface = surface[::max(1, len(surface) // CHAMFER_SAMPLES)]
                # points -> surface is the distance just measured; surface -> the points nearest to this part
                back, _ = cKDTree(points[mine]).query(surface, workers=1)
                chamfer[name] = float(np.mean(distances[mine] ** 2) + np.mean(back ** 2))
        return Comparison(distances.astype(np.float32), [names[i] for i in nearest], chamfer)


def compare(points: np.ndarray, parts: Mapping[str, Mesh], samples: int = 60000, candidates: int = 8,
            seed: int = 0) -> Comparison:
    """One-off :meth:`SurfaceCache.compare` (no cache kept)."""
    return SurfaceCache(samples, candidates, seed).compare(points, parts)


@dataclass(frozen=True)
class Alignment:
    """``x ↦ s·R·x + T`` taking the input points onto the parts, and the RMS distance left after it."""

    R: np.ndarray
    T: np.ndarray
    s: float
    residual: float
    residual_before: float

    def apply(self, points: np.ndarray) -> np.ndarray:
        return (self.s * np.asarray(points, dtype=np.float64) @ self.R.T + self.T).astype(np.float32)


_UP_TURNS = [np.eye(3)] + [np.array(m, dtype=float) for m in (
    [[1, 0, 0], [0, 0, 1], [0, -1, 0]], [[1, 0, 0], [0, 0, -1], [0, 1, 0]],  # Z-up <-> Y-up
    [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]])]  # X-up <-> Y-up


def rigid_motion(src: np.ndarray, dst: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares rotation and translation taking ``src`` onto ``dst`` (Kabsch; a proper rotation)."""
    mu_s, mu_d = src.mean(axis=0), dst.mean(axis=0)
    u, _, vt = np.linalg.svd((dst - mu_d).T @ (src - mu_s))
    R = u @ np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt)) or 1.0]) @ vt
    return R, mu_d - R @ mu_s


def icp(sample: np.ndarray, tree: cKDTree, R: np.ndarray, T: np.ndarray, iterations: int,
        cancel: threading.Event | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Rigid ICP from ``x ↦ R·x + T``: ``sample`` moved onto the points of ``tree`` (their nearest), refitted
    ``iterations`` times."""
    for _ in range(iterations):
        if cancel is not None and cancel.is_set():
            raise Cancelled()
        _, index = tree.query(sample @ R.T + T, workers=1)
        R, T = rigid_motion(sample, tree.data[index])
    return R, T


def align_similarity(points: np.ndarray, surface: np.ndarray, iterations: int = 25,
                     cancel: threading.Event | None = None) -> Alignment:
    """Fit a similarity from ``points`` onto ``surface`` samples. The scale matches the two bounding-box
    diagonals; from box-centred starts (as given, and the quarter turns that make Z-up or X-up Y-up) rigid ICP
    fits the rotation and offset; the start with the lowest RMS residual wins."""
    src = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    dst = np.asarray(surface, dtype=np.float64).reshape(-1, 3)
    if len(src) < 3 or len(dst) < 3:
        raise ValueError("align_similarity(): need at least 3 input points and 3 surface points")
    rng = np.random.default_rng(0)
    dst = dst[rng.choice(len(dst), min(len(dst), 20000), replace=False)]
    tree = cKDTree(dst)
    sample = src[rng.choice(len(src), min(len(src), 2000), replace=False)]

    def rms(moved: np.ndarray) -> float:
        return float(np.sqrt(np.mean(tree.query(moved, workers=1)[0] ** 2)))

    before = rms(sample)
    s = float(np.linalg.norm(np.ptp(dst, axis=0))) / (float(np.linalg.norm(np.ptp(sample, axis=0))) or 1.0)
    centre = (dst.min(axis=0) + dst.max(axis=0)) / 2
    best: tuple[float, np.ndarray, np.ndarray] | None = None
    for turn in _UP_TURNS:
        turned = s * sample @ turn.T
        R, T = icp(s * sample, tree, turn, centre - (turned.min(axis=0) + turned.max(axis=0)) / 2, iterations,
                   cancel)
        error = rms(s * sample @ R.T + T)
        if best is None or error < best[0]:
            best = (error, R, T)
    error, R, T = best
    return Alignment(R, T, s, error, before)
