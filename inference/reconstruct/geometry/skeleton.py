"""Curve skeletons of point sets (2D or 3D): contraction towards the medial curve, the longest path of a
neighbour graph's spanning tree as an ordered curve, arc-length resampling and knot selection."""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components, dijkstra, minimum_spanning_tree
from scipy.spatial import cKDTree


def contract(p: np.ndarray, k: int, iterations: int) -> np.ndarray:
    """Each point moved to the mean of its ``k`` nearest neighbours, ``iterations`` times (a discrete
    mean-curvature flow: tubes shrink onto their centre curve, sheets onto their mid-surface)."""
    q = p.copy()
    k = min(k, len(q))
    for _ in range(iterations):
        _, idx = cKDTree(q).query(q, k)
        q = q[idx].mean(axis=1)
    return q


def _spanning_graph(p: np.ndarray, k: int):
    """The ``k``-neighbour graph of ``p`` with its pieces joined by their closest pairs (so it is connected)."""
    k = min(k, len(p) - 1)
    dist, idx = cKDTree(p).query(p, k + 1)
    rows = list(np.repeat(np.arange(len(p)), k))
    cols, vals = list(idx[:, 1:].ravel()), list(dist[:, 1:].ravel() + 1e-12)
    n_comp, labels = connected_components(coo_matrix((vals, (rows, cols)), shape=(len(p), len(p))), directed=False)
    for c in range(1, n_comp):
        mine, rest = np.flatnonzero(labels == c), np.flatnonzero(labels < c)
        d, j = cKDTree(p[rest]).query(p[mine])
        i = int(np.argmin(d))
        rows.append(int(mine[i]))
        cols.append(int(rest[j[i]]))
        vals.append(float(d[i]) + 1e-12)
    g = coo_matrix((vals, (rows, cols)), shape=(len(p), len(p))).tocsr()
    return g.maximum(g.T)


def longest_path(p: np.ndarray, k: int = 10) -> np.ndarray:
    """Indices of ``p`` along the longest path of the spanning tree of its (joined) ``k``-neighbour graph."""
    _, first = np.unique(np.round(p, 9), axis=0, return_index=True)
    if len(first) < 3:
        return first
    if len(first) < len(p):
        return first[longest_path(p[first], k)]
    tree = minimum_spanning_tree(_spanning_graph(p, k))
    d0 = dijkstra(tree, directed=False, indices=0)
    u = int(np.argmax(np.where(np.isfinite(d0), d0, -1)))
    du, pred = dijkstra(tree, directed=False, indices=u, return_predecessors=True)
    v = int(np.argmax(np.where(np.isfinite(du), du, -1)))
    path = [v]
    while path[-1] != u and pred[path[-1]] >= 0:
        path.append(int(pred[path[-1]]))
    return np.array(path[::-1])


def arc_length(c: np.ndarray) -> np.ndarray:
    """Cumulative length along polyline ``c``, starting at 0."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(c, axis=0), axis=1))])


def polygon_area(poly: np.ndarray) -> float:
    """The area a closed 2D polygon (its vertices in order, the first not repeated) encloses."""
    x, y = poly[:, 0], poly[:, 1]
    return float(abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) / 2)


def resample(c: np.ndarray, n: int) -> np.ndarray:
    """``n`` points evenly spaced by arc length along polyline ``c``."""
    s = arc_length(c)
    if s[-1] <= 0:
        return np.repeat(c[:1], n, axis=0)
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, c[:, j]) for j in range(c.shape[1])], axis=1)


def smooth(c: np.ndarray, window: int) -> np.ndarray:
    """Moving average along the curve with the end points kept (window shrinks near the ends)."""
    if window < 2 or len(c) < 3:
        return c
    h = window // 2
    cum = np.concatenate([np.zeros((1, c.shape[1])), np.cumsum(c, axis=0)])
    i = np.arange(len(c))
    w = np.minimum(np.minimum(h, i), len(c) - 1 - i)
    return (cum[i + w + 1] - cum[i - w]) / (2 * w + 1)[:, None]


def ordered_curve(p: np.ndarray, n: int = 64, window: int = 9) -> np.ndarray:
    """An ordered, smoothed centre curve through point set ``p`` resampled to ``n`` points."""
    path = p[longest_path(p)]
    return resample(smooth(path, window), n)


def greedy_knots(c: np.ndarray, count: int, tolerance: float | None = None) -> np.ndarray:
    """Sorted indices of ``count`` points of curve ``c`` (the ends always), inserted one at a time where the
    polyline through the chosen ones deviates most from the curve; with ``tolerance``, fewer once no point
    deviates more than that (then the Ramer-Douglas-Peucker simplification of ``c``)."""
    chosen = [0, len(c) - 1]
    while len(chosen) < min(count, len(c)):
        chosen.sort()
        best, where = -1.0, None
        for a, b in zip(chosen[:-1], chosen[1:], strict=True):
            if b - a < 2:
                continue
            seg = c[b] - c[a]
            mid = c[a + 1:b] - c[a]
            length = float(np.dot(seg, seg))
            t = np.clip(mid @ seg / length, 0, 1) if length > 0 else np.zeros(len(mid))
            dev = np.linalg.norm(mid - t[:, None] * seg, axis=1)
            i = int(np.argmax(dev))
            if dev[i] > best:
                best, where = float(dev[i]), a + 1 + i
        if where is None or (tolerance is not None and best <= tolerance):
            break
        chosen.append(where)
    return np.array(sorted(chosen))


def point_to_polyline(q: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance of each point of ``q`` to polyline ``c`` and the arc-length position of its foot (to within
    half the spacing of a dense resampling of ``c``)."""
    dense = resample(c, max(8 * len(c), 512))
    d, i = cKDTree(dense).query(q)
    return d, arc_length(dense)[i]


def sector_edges(q: np.ndarray, sectors: int, edge: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Polar sectors of 2D points ``q`` (sector k centred on angle 2 pi k / ``sectors`` from +X): each one's
    middle angle, the ``edge`` percentile of its points' distances from the origin (linear interpolation,
    as np.percentile; 0 where it is empty) and its number of points."""
    ang = np.mod(np.arctan2(q[:, 1], q[:, 0]) + np.pi / sectors, 2 * np.pi)
    r = np.linalg.norm(q, axis=1)
    bins = np.minimum((ang / (2 * np.pi) * sectors).astype(int), sectors - 1)
    counts = np.bincount(bins, minlength=sectors)
    if not len(r):
        return np.arange(sectors) * 2 * np.pi / sectors, np.zeros(sectors), counts
    rs = r[np.lexsort((r, bins))]  # by sector, then distance
    pos = np.concatenate([[0], np.cumsum(counts)[:-1]]) + np.maximum(counts - 1, 0) * edge / 100
    lo = np.minimum(np.floor(pos).astype(int), len(rs) - 1)
    hi = np.minimum(lo + 1, len(rs) - 1)
    radii = np.where(counts > 0, rs[lo] + (pos - lo) * (rs[hi] - rs[lo]), 0.0)
    return np.arange(sectors) * 2 * np.pi / sectors, radii, counts


MAX_TARGETS = 1000


def antipodes(p: np.ndarray, n: np.ndarray, seeds: np.ndarray, parallel: float = 0.85,
              cone: float = 0.85) -> tuple[np.ndarray, np.ndarray]:
    """For each seed index: the distance to the nearest point across the solid (its normal line parallel
    within ``parallel``, lying inside a cone of cosine ``cone`` about the seed's normal line) and the midpoint of
    the pair (a point on the medial surface); inf and the seed itself where there is none. Normal signs are
    ignored, so estimated (unoriented) normals serve as well."""
    dist = np.full(len(seeds), np.inf)
    mid = p[seeds].copy()
    if len(p) > MAX_TARGETS:
        keep = np.unique(np.concatenate([seeds, np.linspace(0, len(p) - 1, MAX_TARGETS).astype(int)]))
        p, n, seeds = p[keep], n[keep], np.searchsorted(keep, seeds)
    for chunk in np.array_split(np.arange(len(seeds)), max(1, len(seeds) // 200)):
        s = seeds[chunk]
        d = p[None, :, :] - p[s][:, None, :]
        length = np.linalg.norm(d, axis=2) + 1e-12
        facing = np.abs(np.einsum("sd,pd->sp", n[s], n)) > parallel
        along = np.abs(np.einsum("spd,sd->sp", d, n[s])) > cone * length
        cand = np.where(facing & along, length, np.inf)
        j = np.argmin(cand, axis=1)
        best = cand[np.arange(len(s)), j]
        ok = np.isfinite(best)
        dist[chunk[ok]] = best[ok]
        mid[chunk[ok]] = (p[s[ok]] + p[j[ok]]) / 2
    return dist, mid
