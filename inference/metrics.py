"""Shape similarity: L2 Chamfer distance, bounding-box normalisation, point-to-mesh distance, voxel IoU, F-score and
normal consistency."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from inference.pointcloud import sample_surface

# Voxel-IoU inputs: (vertices, faces), an object with .vertices/.faces (trimesh.Trimesh, executor Part),
# an object with .points (PointCloud), or a bare (N,3) point array.
Shape = Any


def surface_area(vertices: np.ndarray, faces: np.ndarray) -> float:
    """Total area of a triangle mesh (0 for no faces)."""
    if len(faces) == 0:
        return 0.0
    tri = np.asarray(vertices, dtype=np.float64)[np.asarray(faces, dtype=np.int64)]
    return float(0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum())


@dataclass(frozen=True)
class Matches:
    """Nearest neighbours both ways between point sets ``a`` (a program's surface) and ``b`` (the reference):
    each point's distance to the other set and the index of its nearest point there. Chamfer distance, F-score
    and normal consistency are read off one pair of KD-tree queries."""

    a_to_b: np.ndarray
    a_nearest: np.ndarray
    b_to_a: np.ndarray
    b_nearest: np.ndarray

    def chamfer(self) -> float:
        """L2 Chamfer distance: mean squared nearest-neighbour distance a->b plus b->a."""
        return float(np.mean(self.a_to_b ** 2) + np.mean(self.b_to_a ** 2))

    def f_score(self, tau: float) -> tuple[float, float, float]:
        """(f, precision, recall) at distance ``tau`` (see :func:`f_score`)."""
        precision = float(np.mean(self.a_to_b <= tau))
        recall = float(np.mean(self.b_to_a <= tau))
        total = precision + recall
        return (2.0 * precision * recall / total if total > 0 else 0.0), precision, recall

    def normal_consistency(self, a_normals: np.ndarray, b_normals: np.ndarray) -> float:
        """Mean |cos| between each point's unit normal and its nearest neighbour's, both ways."""
        cos_ab = np.abs(np.einsum("ij,ij->i", a_normals, b_normals[self.a_nearest]))
        cos_ba = np.abs(np.einsum("ij,ij->i", b_normals, a_normals[self.b_nearest]))
        return float(0.5 * (cos_ab.mean() + cos_ba.mean()))


def matches(a: np.ndarray, b: np.ndarray, b_tree: cKDTree | None = None) -> Matches:
    """The nearest neighbours both ways between ``a`` and ``b``; ``b_tree``: a KD-tree over ``b`` already
    built (a caller scoring many surfaces against one reference keeps it)."""
    a = _points("matches", "a", a)
    b = _points("matches", "b", b)
    d_ab, i_ab = (_tree(b) if b_tree is None else b_tree).query(a, workers=-1)
    d_ba, i_ba = _tree(a).query(b, workers=-1)
    return Matches(d_ab, i_ab, d_ba, i_ba)


def chamfer_distance(a: np.ndarray, b: np.ndarray) -> float:
    """L2 Chamfer distance: mean squared nearest-neighbour distance a->b plus b->a."""
    return matches(_points("chamfer_distance", "a", a), _points("chamfer_distance", "b", b)).chamfer()


def _tree(points: np.ndarray) -> cKDTree:
    """A KD-tree for exact nearest-neighbour queries from points that may lie far from ``points`` (a poor
    reconstruction): sliding-midpoint splits on uncompacted nodes with larger leaves answer those 2-5x faster
    than the default median tree on surface samples, and as fast for near queries."""
    return cKDTree(points, leafsize=64, balanced_tree=False, compact_nodes=False)


def bbox_frame(reference: np.ndarray) -> tuple[np.ndarray, float]:
    """Centre and scale that map ``reference``'s bounding box to centre 0, longest side 2."""
    reference = _points("bbox_frame", "reference", reference)
    low, high = reference.min(axis=0), reference.max(axis=0)
    extent = float(np.max(high - low))
    if not extent > 0:
        raise ValueError("bbox_frame(): argument 'reference' has a zero-size bounding box")
    return (low + high) / 2.0, 2.0 / extent


def normalize_by_bbox(points: np.ndarray, reference: np.ndarray | None = None) -> np.ndarray:
    """``points`` moved and scaled so ``reference``'s (default: their own) bbox is centred with longest side 2."""
    points = _points("normalize_by_bbox", "points", points)
    centre, scale = bbox_frame(points if reference is None else reference)
    return ((points - centre) * scale).astype(points.dtype, copy=False)


def point_to_mesh_distance(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray,
                           chunk: int = 8192) -> np.ndarray:
    """Exact Euclidean distance from each point to the nearest triangle, (N,) float64.

    Triangles are grouped by size; for each group a KD-tree over centroids finds every triangle that can
    beat the best distance found among the few nearest centroids, so only those are measured exactly.
    """
    points = _points("point_to_mesh_distance", "points", points).astype(np.float64)
    tri = _triangles("point_to_mesh_distance", vertices, faces)
    centroids = tri.mean(axis=1)
    radii = np.linalg.norm(tri - centroids[:, None], axis=2).max(axis=1)
    everything = cKDTree(centroids)
    groups = _size_groups(radii)
    trees = [(index, cKDTree(centroids[index]), float(radii[index].max())) for index in groups]
    result = np.empty(len(points))
    k = min(4, len(tri))
    for start in range(0, len(points), chunk):
        p = points[start:start + chunk]
        _, near = everything.query(p, k=k)
        near = near.reshape(len(p), k)
        rows = np.repeat(np.arange(len(p)), k)
        best = _point_triangle_distance(p[rows], tri[near.ravel()]).reshape(len(p), k).min(axis=1)
        for index, tree, rmax in trees:
            hits = tree.query_ball_point(p, best + rmax * (1 + 1e-9) + 1e-12, return_sorted=False)
            counts = np.fromiter((len(h) for h in hits), dtype=np.int64, count=len(hits))
            if not counts.sum():
                continue
            rows = np.repeat(np.arange(len(p)), counts)
            cand = index[np.concatenate([np.asarray(h, dtype=np.int64) for h in hits if h])]
            np.minimum.at(best, rows, _point_triangle_distance(p[rows], tri[cand]))
        result[start:start + len(p)] = best
    return result


def voxel_iou(a_mesh: Shape, b_mesh: Shape, resolution: int = 32) -> tuple[float, str]:
    """Voxel IoU of two shapes on one grid over their joint bounding box, and the occupancy mode used.

    The longest side of the joint box is split into ``resolution`` cubic cells. Mode ``"solid"`` is used
    when both inputs are closed meshes (coincident copies of a face counted once, every edge borders an even
    number of faces, so parts that touch along a shared edge still enclose their volume): the voxels the
    surface passes through plus those whose centre is inside (a filled voxelisation, as binvox makes), each
    connected component filled on its own so overlapping parts union. The surface voxels keep a wall or plate
    thinner than a cell from aliasing (with centres alone, it holds a layer of centres or none, by where it
    falls on the grid). Otherwise ``"surface"``: the voxels the surface passes through, from dense
    area-uniform samples.
    """
    if int(resolution) != resolution or resolution < 1:
        raise ValueError(f"voxel_iou(): argument 'resolution' must be a positive int, got {resolution!r}")
    shapes = [_shape("voxel_iou", name, s) for name, s in (("a_mesh", a_mesh), ("b_mesh", b_mesh))]
    stacked = np.concatenate([v for v, _ in shapes])
    low, high = stacked.min(axis=0), stacked.max(axis=0)
    cell = float(np.max(high - low)) / resolution
    if not cell > 0:
        raise ValueError("voxel_iou(): the two shapes together have a zero-size bounding box")
    dims = tuple(int(d) for d in np.maximum(np.ceil((high - low) / cell - 1e-9), 1))
    grid = (low, cell, dims)
    closed = [None if f is None else _closed_faces(v, f) for v, f in shapes]
    if all(c is not None for c in closed):
        return _iou(*(_solid_occupancy(v, *c, grid) for (v, _), c in zip(shapes, closed, strict=True))), "solid"
    return _iou(*(_surface_occupancy(v, f, grid) for v, f in shapes)), "surface"


def f_score(a: np.ndarray, b: np.ndarray, tau: float) -> tuple[float, float, float]:
    """F-score at distance ``tau`` between point sets ``a`` (a program's surface) and ``b`` (the reference).

    Returns (f, precision, recall): precision is the share of ``a`` within ``tau`` of ``b``, recall the share
    of ``b`` within ``tau`` of ``a``. The paper's protocol uses tau = 0.02 in the [-1, 1]^3 frame (1 % of the
    longest side): spurious or missing surface lowers it where CD and IoU average it away.
    """
    a = _points("f_score", "a", a)
    b = _points("f_score", "b", b)
    return matches(a, b).f_score(check_tau("f_score", tau))


def check_tau(func: str, tau: float) -> float:
    if not tau > 0:
        raise ValueError(f"{func}(): argument 'tau' must be positive, got {tau!r}")
    return float(tau)


def normal_consistency(a: np.ndarray, a_normals: np.ndarray, b: np.ndarray, b_normals: np.ndarray) -> float:
    """Mean |cos| between each point's normal and its nearest neighbour's normal in the other set, both ways.

    Unsigned, so it does not depend on how either side orients its normals; 1.0 for matching surfaces, lower
    where a surface folds or crumples.
    """
    a = _points("normal_consistency", "a", a)
    b = _points("normal_consistency", "b", b)
    na = unit_rows("normal_consistency", "a_normals", a_normals, len(a))
    nb = unit_rows("normal_consistency", "b_normals", b_normals, len(b))
    return matches(a, b).normal_consistency(na, nb)


# ---------------------------------------------------------------------------------------------- helpers

def _points(func: str, arg: str, value: Any) -> np.ndarray:
    arr = np.asarray(value)
    if arr.ndim != 2 or arr.shape[1] != 3 or len(arr) == 0:
        raise ValueError(f"{func}(): argument {arg!r} must be a non-empty (N,3) array, got shape {arr.shape}")
    if not np.issubdtype(arr.dtype, np.floating):
        arr = arr.astype(np.float64)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{func}(): argument {arg!r} has non-finite coordinates")
    return arr


def _triangles(func: str, vertices: Any, faces: Any) -> np.ndarray:
    vertices = _points(func, "vertices", vertices).astype(np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    if faces.ndim != 2 or faces.shape[1] != 3 or len(faces) == 0:
        raise ValueError(f"{func}(): argument 'faces' must be a non-empty (F,3) array, got shape {faces.shape}")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise ValueError(f"{func}(): argument 'faces' indexes vertices outside 0..{len(vertices) - 1}")
    return vertices[faces]


def _shape(func: str, arg: str, value: Any) -> tuple[np.ndarray, np.ndarray | None]:
    """(vertices, faces) of a mesh-like value, or (points, None) for a point cloud."""
    if isinstance(value, tuple) and len(value) == 2:
        vertices, faces = value
    elif hasattr(value, "vertices") and hasattr(value, "faces"):
        vertices, faces = value.vertices, value.faces
    elif hasattr(value, "points"):
        vertices, faces = value.points, None
    else:
        vertices, faces = value, None
    vertices = _points(func, arg, vertices).astype(np.float64)
    if faces is not None:
        _triangles(func, vertices, faces)
        faces = np.asarray(faces, dtype=np.int64)
    return vertices, faces


def _point_triangle_distance(p: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """Distance from p[i] to triangle tri[i]: the nearest of its three edges or, if it projects inside, its plane."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    dist = np.minimum(np.minimum(_point_segment_distance(p, a, b), _point_segment_distance(p, b, c)),
                      _point_segment_distance(p, c, a))
    e0, e1, rel = b - a, c - a, p - a
    d00, d01, d11 = _dot(e0, e0), _dot(e0, e1), _dot(e1, e1)
    d20, d21 = _dot(rel, e0), _dot(rel, e1)
    denom = d00 * d11 - d01 * d01
    ok = denom > 1e-30 * np.maximum(d00 * d11, 1e-300)
    safe = np.where(ok, denom, 1.0)
    v = (d11 * d20 - d01 * d21) / safe
    w = (d00 * d21 - d01 * d20) / safe
    inside = ok & (v >= 0) & (w >= 0) & (v + w <= 1)
    normal = np.cross(e0, e1)
    plane = np.abs(_dot(rel, normal)) / np.sqrt(np.where(ok, _dot(normal, normal), 1.0))
    return np.where(inside, np.minimum(dist, plane), dist)


def _point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    length2 = _dot(ab, ab)
    t = np.clip(_dot(p - a, ab) / np.where(length2 > 0, length2, 1.0), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)


def _dot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.einsum("ij,ij->i", x, y)


def _size_groups(radii: np.ndarray) -> list[np.ndarray]:
    """Triangle indices grouped by circumradius in factor-of-two bands, so a few big triangles don't widen
    every KD-tree search."""
    smallest = max(float(radii[radii > 0].min()) if np.any(radii > 0) else 1.0, 1e-300)
    bands = np.floor(np.log2(np.maximum(radii, smallest) / smallest)).astype(np.int64)
    order = np.argsort(bands, kind="stable")
    splits = np.flatnonzero(np.diff(bands[order])) + 1
    return np.split(order, splits)


def _welded(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Faces re-indexed so vertices at the same position share one index (STL and split GLB meshes)."""
    _, inverse = np.unique(vertices.astype(np.float32), axis=0, return_inverse=True)
    return inverse.reshape(-1)[faces]


def _closed_faces(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """The faces with coincident copies dropped, and the same faces position-welded, when every edge of the
    welded result borders an even number of them (its boundary is empty mod 2, so a ray's crossings tell inside
    from outside); None when the surface has a boundary. A zero-thickness solidify lays a second copy on every
    face, which would cancel each crossing; two closed parts that meet along an edge make it border four
    faces, and enclose their volume."""
    welded = _welded(vertices, faces)
    _, first = np.unique(np.sort(welded, axis=1), axis=0, return_index=True)
    first = np.sort(first)
    edges = np.sort(welded[first][:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    edges = edges[edges[:, 0] != edges[:, 1]]
    if len(edges) == 0:
        return None
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return (faces[first], welded[first]) if np.all(counts % 2 == 0) else None


def _components(welded: np.ndarray) -> list[np.ndarray]:
    """Face indices of each connected component of position-welded faces (connected through shared vertices)."""
    n = int(welded.max()) + 1
    rows = np.concatenate([welded[:, 0], welded[:, 1]])
    cols = np.concatenate([welded[:, 1], welded[:, 2]])
    graph = coo_matrix((np.ones(len(rows), dtype=np.int8), (rows, cols)), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    face_label = labels[welded[:, 0]]
    order = np.argsort(face_label, kind="stable")
    return np.split(order, np.flatnonzero(np.diff(face_label[order])) + 1)


# Rays start off the voxel-centre lattice by an irrational fraction of a cell so they never run exactly
# along a triangle edge (e.g. the diagonal of an axis-aligned quad), where a crossing would count twice.
_RAY_JITTER = np.array([1e-3 * np.sqrt(2.0), 1e-3 * np.sqrt(3.0)])


def _solid_occupancy(vertices: np.ndarray, faces: np.ndarray, welded: np.ndarray, grid: tuple) -> np.ndarray:
    """Surface voxels, and voxels whose centre is inside the closed mesh (ray parity along +Z per (x, y)
    column and component; ``welded``: the faces re-indexed by position, see _closed_faces)."""
    low, cell, dims = grid
    occupied = _surface_occupancy(vertices, faces, grid)
    for component in _components(welded):
        occupied |= _parity_fill(vertices[faces[component]], low, cell, dims)
    return occupied


def _parity_fill(tri: np.ndarray, low: np.ndarray, cell: float, dims: tuple[int, int, int]) -> np.ndarray:
    nx, ny, nz = dims
    local = (tri - low) / cell  # grid units; voxel (i, j, k) has centre (i + .5, j + .5, k + .5)
    lo = np.ceil(local[:, :, :2].min(axis=1) - 0.5 - _RAY_JITTER).astype(np.int64)
    hi = np.floor(local[:, :, :2].max(axis=1) - 0.5 - _RAY_JITTER).astype(np.int64)
    lo = np.maximum(lo, 0)
    hi = np.minimum(hi, [nx - 1, ny - 1])
    span = np.maximum(hi - lo + 1, 0)
    counts = span[:, 0] * span[:, 1]
    owner = np.repeat(np.arange(len(tri)), counts)
    if len(owner) == 0:
        return np.zeros(dims, dtype=bool)
    step = np.arange(len(owner)) - np.repeat(np.cumsum(counts) - counts, counts)
    width = span[owner, 1]
    col_i = lo[owner, 0] + step // width
    col_j = lo[owner, 1] + step % width
    x = col_i + 0.5 + _RAY_JITTER[0]
    y = col_j + 0.5 + _RAY_JITTER[1]
    t = local[owner]
    # Barycentric coordinates of the ray's (x, y) in the triangle's XY projection.
    x0, y0 = t[:, 0, 0], t[:, 0, 1]
    ux, uy = t[:, 1, 0] - x0, t[:, 1, 1] - y0
    vx, vy = t[:, 2, 0] - x0, t[:, 2, 1] - y0
    det = ux * vy - uy * vx
    flat = det == 0  # triangles seen edge-on from the ray direction are never crossed
    det = np.where(flat, 1.0, det)
    px, py = x - x0, y - y0
    s = (px * vy - py * vx) / det
    r = (ux * py - uy * px) / det
    hit = ~flat & (s >= 0) & (r >= 0) & (s + r <= 1)
    z = t[hit, 0, 2] + s[hit] * (t[hit, 1, 2] - t[hit, 0, 2]) + r[hit] * (t[hit, 2, 2] - t[hit, 0, 2])
    first_above = np.clip(np.floor(z - 0.5).astype(np.int64) + 1, 0, nz)  # first voxel centre above the hit
    toggles = np.zeros((nx, ny, nz + 1), dtype=np.int32)
    np.add.at(toggles, (col_i[hit], col_j[hit], first_above), 1)
    return (np.cumsum(toggles, axis=2)[:, :, :nz] % 2).astype(bool)


def _surface_occupancy(vertices: np.ndarray, faces: np.ndarray | None, grid: tuple) -> np.ndarray:
    """Voxels holding a point of the cloud, or a vertex or dense area-uniform sample of the mesh surface."""
    low, cell, dims = grid
    points = vertices
    if faces is not None:
        area = surface_area(vertices, faces)
        if area > 0:
            n = int(np.clip(np.ceil(16 * area / cell ** 2), 20_000, 2_000_000))
            samples, _ = sample_surface(vertices, faces, n, seed=0, normals=False)
            points = np.concatenate([vertices, samples.astype(np.float64)])
    index = np.floor((points - low) / cell).astype(np.int64)
    index = np.clip(index, 0, np.asarray(dims) - 1)
    occupied = np.zeros(dims, dtype=bool)
    occupied[index[:, 0], index[:, 1], index[:, 2]] = True
    return occupied


def _iou(a: np.ndarray, b: np.ndarray) -> float:
    union = np.count_nonzero(a | b)
    return float(np.count_nonzero(a & b) / union) if union else 0.0


def unit_rows(func: str, arg: str, value: Any, count: int) -> np.ndarray:
    """(count, 3) rows scaled to unit length (zero rows kept); ValueError naming ``func`` and ``arg`` otherwise."""
    rows = np.asarray(value, dtype=np.float64)
    if rows.shape != (count, 3):
        raise ValueError(f"{func}(): argument '{arg}' must have shape ({count}, 3), got {rows.shape}")
    length = np.linalg.norm(rows, axis=1, keepdims=True)
    return rows / np.where(length > 0, length, 1.0)
