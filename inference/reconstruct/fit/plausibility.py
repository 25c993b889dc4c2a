"""Plausible surfaces only: an executed candidate whose mesh crosses itself or folds back is not a fit, however
low its CD (a free-form sweep or bridge can bend to any point set and explain it by a crumpled shell).

Only the free-form families are judged (FREE_FORM; in a program, the parts calling more than
CLOSED_FORM_CALLS: ``free_form_names``): a closed-form primitive, a boolean or an array of them, and the
cutlery calls are closed, convex-piece surfaces by construction (a flat cone's rim turns by over 120 degrees
by design), and the oriented-box fallback must always remain.

- **crosses itself**: two triangles of one connected piece of the mesh that share no (welded) vertex pierce
  each other (each crosses the other's plane and their segments on the common line overlap). Coplanar or
  merely touching triangles do not count, so a coincident double shell (a solid revolution of thickness 0)
  is not a crossing; separate pieces (two objects of one program) may overlap.
- **folds**: more than FOLD_SHARE of the edges between exactly two faces, and at least FOLD_MIN_EDGES, join
  faces whose normals are more than 120 degrees apart (a surface turning back on itself; one sharp rim is a
  design, crumpling is spread).
A third rule, "surface where no points are" (precision at 1 % of the object's size under 0.8), was tried and
left out: a part's faces where it meets another part carry no points, so it rejected sound parts of objects
(the reference lamp and table lost 0.06-0.13 IoU with it).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from inference.reconstruct.deadline import NEVER, Deadline
from inference.reconstruct.fit.scoring import Mesh
from shape_api.program import call_sites, parse_blocks

FREE_FORM = frozenset({"translation", "loop", "bridge_loop", "fill_grid", "revolution"})
# the calls of the closed-form families: a program part made of these alone is not judged
CLOSED_FORM_CALLS = frozenset({"create_primitive", "array", "array_1d", "array_2d", "array_3d", "array_rotate",
                               "boolean_operation", "join_obj", "transform_object", "rebase_object", "bevel",
                               "delete_obj", "create_spoon", "create_fork"})
FOLD_COS = -0.5  # cos 120 degrees
FOLD_SHARE = 0.01
FOLD_MIN_EDGES = 8  # a fold is a line of turned edges: a coarse mesh's few sharp ones are its tessellation (a
# 32-segment elliptic cylinder of 16:450 turns by 140 degrees at the two side edges of each narrow end)
WELD = 1e-7  # of the mesh's size: vertices this close are one
PIERCE = 1e-3  # of the mesh's size: signed distances within it are on the plane
# (1e-9 counted float32 noise: a polygon section revolved solid, a coincident double shell, crossed itself at
# its fans by under 1e-4 of the size; a crumpled sweep crosses by far more)
JUDGED = 3  # free-form candidates per part given the crossing test (it costs 0.1-1 s a sweep)
PAIR_CHUNK = 200_000  # triangle pairs tested at once
LARGE_FACE_QUANTILE = 0.95  # faces larger than this share of them are searched one by one


@dataclass
class Welded:
    """A mesh with coincident vertices merged and degenerate faces dropped."""

    vertices: np.ndarray
    faces: np.ndarray
    size: float

    @classmethod
    def of(cls, mesh: Mesh) -> Welded:
        v = np.asarray(mesh.vertices, dtype=np.float64)
        size = float(np.ptp(v, axis=0).max()) if len(v) else 0.0
        # within WELD of each other, not on one rounding cell: two copies of a seam vertex that differ in the
        # last bits can straddle a cell's edge, and their faces would then share no vertex and seem to pierce
        pairs = (cKDTree(v).query_pairs(max(size * WELD, 1e-300), output_type="ndarray") if len(v)
                 else np.zeros((0, 2), dtype=np.int64))
        links = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(v), len(v)))
        _, labels = connected_components(links, directed=False)
        _, first, inverse = np.unique(labels, return_index=True, return_inverse=True)
        faces = inverse.reshape(-1)[np.asarray(mesh.faces, dtype=np.int64)]
        faces = faces[(faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])]
        return cls(v[first], faces, size)

    @cached_property
    def normals(self) -> np.ndarray:
        """Unit face normals (zero for a zero-area face)."""
        t = self.vertices[self.faces]
        n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
        length = np.linalg.norm(n, axis=1, keepdims=True)
        return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def folds(mesh: Welded) -> bool:
    """More than FOLD_SHARE of the two-face edges turn by over 120 degrees (back-to-back twins left out)."""
    f = mesh.faces
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    owner = np.tile(np.arange(len(f)), 3)
    _, inverse, counts = np.unique(edges, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    two = counts[inverse] == 2
    if not two.any():
        return False
    order = np.argsort(inverse[two], kind="stable")
    pairs = owner[two][order].reshape(-1, 2)
    a, b = pairs[:, 0], pairs[:, 1]
    twins = np.all(np.sort(f[a], axis=1) == np.sort(f[b], axis=1), axis=1)
    cos = np.einsum("ij,ij->i", mesh.normals[a], mesh.normals[b])
    seen = np.any(mesh.normals[a] != 0, axis=1) & np.any(mesh.normals[b] != 0, axis=1) & ~twins
    turned = np.count_nonzero(seen & (cos < FOLD_COS))
    return bool(turned > FOLD_SHARE * max(int(seen.sum()), 1) and turned >= FOLD_MIN_EDGES)


def crosses_itself(mesh: Welded) -> bool:
    """Two triangles of one connected piece that share no vertex pierce each other."""
    f, v = mesh.faces, mesh.vertices
    if len(f) < 2:
        return False
    n_faces = len(f)
    graph = coo_matrix((np.ones(3 * n_faces), (np.repeat(np.arange(n_faces), 3), f.reshape(-1))),
                       shape=(n_faces, len(v)))
    _, piece = connected_components(graph @ graph.T, directed=False)
    tri = v[f]
    centre = tri.mean(axis=1)
    reach = np.linalg.norm(tri - centre[:, None], axis=2).max(axis=1)
    i, j = _near_pairs(centre, reach)
    keep = (piece[i] == piece[j]) & ~np.any(f[i][:, :, None] == f[j][:, None, :], axis=(1, 2))
    i, j = i[keep], j[keep]
    eps = PIERCE * mesh.size
    for at in range(0, len(i), PAIR_CHUNK):
        if np.any(_pierce(tri[i[at:at + PAIR_CHUNK]], tri[j[at:at + PAIR_CHUNK]], eps)):
            return True
    return False


def _near_pairs(centre: np.ndarray, reach: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pairs (i < j) of faces whose bounding spheres (``centre``, ``reach``) meet. The few large faces (a
    cap's fan) are paired with everything near them, the rest among themselves, so one large face does not
    widen every face's search."""
    tree = cKDTree(centre)
    small = float(np.quantile(reach, LARGE_FACE_QUANTILE))
    pairs = tree.query_pairs(2 * small, output_type="ndarray").reshape(-1, 2)
    pairs = pairs[(reach[pairs[:, 0]] <= small) & (reach[pairs[:, 1]] <= small)]
    large = np.flatnonzero(reach > small)
    if len(large):
        found = tree.query_ball_point(centre[large], reach[large] + float(reach.max()))
        other = np.concatenate([np.asarray(f, dtype=np.int64) for f in found])
        mine = np.repeat(large, [len(f) for f in found])
        n = len(centre)
        code = np.concatenate([pairs[:, 0] * n + pairs[:, 1], np.minimum(mine, other) * n + np.maximum(mine, other)])
        code = np.unique(code[np.concatenate([np.ones(len(pairs), bool), mine != other])])
        pairs = np.column_stack([code // n, code % n])
    i, j = pairs[:, 0], pairs[:, 1]
    near = np.linalg.norm(centre[i] - centre[j], axis=1) <= reach[i] + reach[j]
    return i[near], j[near]


def _pierce(a: np.ndarray, b: np.ndarray, eps: float) -> np.ndarray:
    """Per pair of triangles (K,3,3): whether they cross transversally (the interval test on the line where
    their planes meet)."""
    na = np.cross(a[:, 1] - a[:, 0], a[:, 2] - a[:, 0])
    nb = np.cross(b[:, 1] - b[:, 0], b[:, 2] - b[:, 0])
    na /= np.maximum(np.linalg.norm(na, axis=1, keepdims=True), 1e-300)
    nb /= np.maximum(np.linalg.norm(nb, axis=1, keepdims=True), 1e-300)
    db = np.einsum("kij,kj->ki", b - a[:, :1], na)  # b's vertices against a's plane
    da = np.einsum("kij,kj->ki", a - b[:, :1], nb)
    sb, sa = _signs(db, eps), _signs(da, eps)
    both = np.any(sb > 0, axis=1) & np.any(sb < 0, axis=1) & np.any(sa > 0, axis=1) & np.any(sa < 0, axis=1)
    line = np.cross(na, nb)
    both &= np.linalg.norm(line, axis=1) > 1e-9  # parallel planes cannot be crossed by both
    lo_a, hi_a = _interval(a, da, sa, line)
    lo_b, hi_b = _interval(b, db, sb, line)
    return both & (np.maximum(lo_a, lo_b) < np.minimum(hi_a, hi_b) - eps)


def _signs(d: np.ndarray, eps: float) -> np.ndarray:
    return np.where(d > eps, 1, np.where(d < -eps, -1, 0))


def _interval(t: np.ndarray, d: np.ndarray, s: np.ndarray, line: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The span along ``line`` of where each triangle meets the other's plane (its vertices on the plane and
    its edges' crossings)."""
    lo = np.full(len(t), np.inf)
    hi = np.full(len(t), -np.inf)
    for p, q in ((0, 1), (1, 2), (2, 0)):
        cross = s[:, p] * s[:, q] < 0
        w = np.divide(d[:, p], d[:, p] - d[:, q], out=np.zeros(len(t)), where=cross)
        at = np.einsum("ki,ki->k", t[:, p] + w[:, None] * (t[:, q] - t[:, p]), line)
        lo, hi = np.where(cross, np.minimum(lo, at), lo), np.where(cross, np.maximum(hi, at), hi)
        on = s[:, p] == 0
        at = np.einsum("ki,ki->k", t[:, p], line)
        lo, hi = np.where(on, np.minimum(lo, at), lo), np.where(on, np.maximum(hi, at), hi)
    return lo, hi


class Judge:
    """Tells implausible executed candidates of a part apart. The costly crossing test is made for the first
    JUDGED free-form candidates asked (the best ones); a free-form candidate asked once ``deadline`` is set is
    not taken: the closed forms stand."""

    def __init__(self, deadline: Deadline = NEVER) -> None:
        self.deadline = deadline
        self._verdicts: dict[int, str | None] = {}

    def plausible(self, family: str, mesh: Mesh | None) -> bool:
        return self.problem(family, mesh) is None

    def problem(self, family: str, mesh: Mesh | None) -> str | None:
        """Why the candidate is not taken ('crosses itself', 'folds', 'not judged'), or None. Judged once per
        mesh."""
        if family not in FREE_FORM or mesh is None:
            return None
        key = id(mesh)
        if key not in self._verdicts:
            crossing = len(self._verdicts) < JUDGED
            self._verdicts[key] = "not judged" if self.deadline.is_set() else defect(mesh, crossing)
        return self._verdicts[key]


def defect(mesh: Mesh, crossing: bool = True) -> str | None:
    """Why an executed mesh is not a plausible surface: 'folds', 'crosses itself' (tested with ``crossing``
    only: it is the costly one), or None."""
    welded = Welded.of(mesh)
    if folds(welded):
        return "folds"
    if crossing and crosses_itself(welded):
        return "crosses itself"
    return None


def free_form_names(code: str) -> set[str]:
    """The object names given in ``code``'s part blocks that call anything beyond CLOSED_FORM_CALLS (a sweep,
    a revolution, a bridge, a filled grid): the parts the plausibility rules judge, as the part search does."""
    names: set[str] = set()
    lines = code.splitlines()
    for block in parse_blocks(code):  # its lines with its first (a script without part comments starts there)
        text = "\n".join(lines[block.start_line - 1:block.end_line])
        if {site.func for site in call_sites(text)} - CLOSED_FORM_CALLS:
            names.update(block.names)
    return names
