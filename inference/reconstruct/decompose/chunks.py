"""Geometric decomposition: over-segment into small volumetric chunks, then merge greedily while one primitive
explains a pair about as well as two do.

A piece's cost is ``n · (two-sided mean squared distance to its best closed-form primitive)``; the pair whose
union adds the least cost is merged first, as long as the increase stays under a part's price
(``PART_PRICE · n_total · spacing²``).
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from scipy.cluster.vq import kmeans2
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from inference.reconstruct.decompose.boxes import box_labels, fold_normals
from inference.reconstruct.geometry.closed_form import Unseen, best_fit

SEGMENT_POINTS = 2000
CHUNK_POINTS = 45  # target size of an over-segmentation chunk
FIT_POINTS = 120  # points of a piece used to fit it
FIT_SAMPLES = 160  # surface samples of the stand-in primitive
FIT_AXES = 2  # cylinder axis candidates
MIN_PART = 12  # points (of SEGMENT_POINTS) a part needs
LINK = 4.0  # neighbour radius, in median nearest-neighbour distances
MERGE_REACH = 2.0  # pieces this many neighbour radii apart may still merge
PART_PRICE = 1.0
NORMAL_WEIGHT = 1.0  # normals' weight in the chunking, in neighbour radii
GROUP_ROUNDS = 6
FAR = 3.0  # spacings from a primitive's surface beyond which a point is unexplained


class Stop(Protocol):
    """What stops a decomposition early (a threading.Event, or anything with ``is_set``)."""

    def is_set(self) -> bool: ...


@dataclass
class Piece:
    index: np.ndarray  # into the segmentation points
    cost: float
    far: int = 0  # points the piece's best primitive leaves unexplained


class Decomposer:
    def __init__(self, points: np.ndarray, normals: np.ndarray, seed: int,
                 cancel: Stop | None = None, unseen: Unseen | None = None) -> None:
        self.points, self.normals = points, normals
        self.unseen = unseen
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.cancel = cancel
        tree = cKDTree(points)
        dist, _ = tree.query(points, k=2)
        self.spacing = float(np.median(dist[:, 1]))
        self.radius = LINK * self.spacing
        self.price = PART_PRICE * len(points) * self.spacing ** 2
        self.pairs = tree.query_pairs(self.radius, output_type="ndarray").reshape(-1, 2)
        # merge candidates may also be a little apart (a leg interrupted by the rail that joins it)
        self.near_pairs = tree.query_pairs(MERGE_REACH * self.radius, output_type="ndarray").reshape(-1, 2)

    def piece(self, index: np.ndarray) -> Piece:
        return Piece(index, *self.fit(index))

    def fit(self, index: np.ndarray) -> tuple[float, int]:
        """(cost, how many of the points lie farther than FAR spacings from the best primitive's surface);
        (0, 0) once stopped: every loop that weighs the costs ends then, and the pieces stay as they are."""
        if self._cancelled():
            return 0.0, 0
        pick = index if len(index) <= FIT_POINTS else index[np.linspace(0, len(index) - 1, FIT_POINTS).astype(int)]
        value, shape = best_fit(self.points[pick], self.normals[pick], self.rng, FIT_SAMPLES, FIT_AXES,
                                self.points[index], ellipsoid=False, unseen=self.unseen)
        far = int(np.count_nonzero(np.abs(shape.distance(self.points[index])) > FAR * self.spacing))
        return value * len(index), far

    def components(self, index: np.ndarray) -> list[np.ndarray]:
        """The connected pieces of a subset (points linked within ``radius``)."""
        local = np.full(len(self.points), -1)
        local[index] = np.arange(len(index))
        a, b = local[self.pairs[:, 0]], local[self.pairs[:, 1]]
        keep = (a >= 0) & (b >= 0)
        n = len(index)
        graph = coo_matrix((np.ones(int(keep.sum())), (a[keep], b[keep])), shape=(n, n))
        count, labels = connected_components(graph, directed=False)
        return [index[labels == k] for k in range(count)]

    def chunks(self, subset: np.ndarray | None = None) -> list[np.ndarray]:
        """k-means cells of about CHUNK_POINTS points (of ``subset``, default all), each split into its
        connected pieces. The cells see normals as well as positions (folded to one hemisphere, so a plate's
        two faces stay together), so a cell does not straddle the crease where two parts meet."""
        subset = np.arange(len(self.points)) if subset is None else subset
        if len(subset) == 0:
            return []
        k = max(1, len(subset) // CHUNK_POINTS)
        folded = fold_normals(self.normals[subset])
        features = np.hstack([self.points[subset], NORMAL_WEIGHT * self.radius * folded])
        _, labels = kmeans2(features, k, minit="++", seed=self.seed, iter=10)
        out = []
        for c in range(k):
            index = subset[labels == c]
            if len(index):
                out += self.components(index)
        return out

    def boxes_then_chunks(self, box_of: np.ndarray) -> list[np.ndarray]:
        """The whole boxes the cloud is built of (``box_of``: a box id per point, -1 for none), then chunks
        of the rest."""
        boxes = [np.flatnonzero(box_of == k) for k in np.unique(box_of[box_of >= 0])]
        return [b for b in boxes if len(b)] + self.chunks(np.flatnonzero(box_of < 0))

    def merge(self, pieces: list[Piece]) -> list[Piece]:
        """Greedy: join the adjacent pair whose union one primitive explains best, while that pays."""
        alive = dict(enumerate(pieces))
        owner = np.full(len(self.points), -1)
        for k, p in alive.items():
            owner[p.index] = k
        heap: list[tuple[float, int, int]] = []

        def push(i: int, j: int) -> None:
            union = np.concatenate([alive[i].index, alive[j].index])
            cost, far = self.fit(union)
            delta = cost - alive[i].cost - alive[j].cost
            # a merge must pay, and must not leave a part's worth of points unexplained
            if delta < self.price and far < alive[i].far + alive[j].far + MIN_PART:
                heapq.heappush(heap, (delta, min(i, j), max(i, j)))

        neighbours = self._neighbours(owner, len(pieces))
        for i in range(len(pieces)):
            for j in sorted(neighbours[i]):
                if j > i:
                    push(i, j)
        next_id = len(pieces)
        while heap and not self._cancelled():
            _, i, j = heapq.heappop(heap)
            if i not in alive or j not in alive:
                continue
            union = np.concatenate([alive.pop(i).index, alive.pop(j).index])
            alive[next_id] = self.piece(union)
            owner[union] = next_id
            # the union's neighbours are its halves' (adjacency is point-wise, so no recount is needed)
            joined = (neighbours.pop(i) | neighbours.pop(j)) - {i, j}
            neighbours[next_id] = joined
            for k in sorted(joined):
                neighbours[k] -= {i, j}
                neighbours[k].add(next_id)
                push(k, next_id)
            next_id += 1
        return list(alive.values())

    def _neighbours(self, owner: np.ndarray, count: int) -> dict[int, set[int]]:
        """Piece id -> the ids of the pieces adjacent to it."""
        out: dict[int, set[int]] = {k: set() for k in range(count)}
        for i, j in self._adjacent_pairs(owner):
            out[i].add(j)
            out[j].add(i)
        return out

    def merge_groups(self, pieces: list[Piece]) -> tuple[list[Piece], bool]:
        """Join a piece with all of its neighbours at once when one primitive explains the group: the pairwise
        greedy merge cannot reach a box from its separate faces, since two faces alone make a poor box."""
        owner = np.full(len(self.points), -1)
        for k, p in enumerate(pieces):
            owner[p.index] = k
        neighbours = self._neighbours(owner, len(pieces))
        order = sorted(range(len(pieces)), key=lambda k: -len(pieces[k].index))
        for k in order:
            group = sorted({k} | neighbours[k])
            if len(group) < 3 or self._cancelled():
                continue
            union = np.concatenate([pieces[g].index for g in group])
            cost, far = self.fit(union)
            if cost - sum(pieces[g].cost for g in group) < self.price \
                    and far < sum(pieces[g].far for g in group) + MIN_PART:
                rest = [p for g, p in enumerate(pieces) if g not in group]
                return rest + [Piece(union, cost, far)], True
        return pieces, False

    def _adjacent_pairs(self, owner: np.ndarray) -> list[tuple[int, int]]:
        a, b = owner[self.near_pairs[:, 0]], owner[self.near_pairs[:, 1]]
        cross = (a != b) & (a >= 0) & (b >= 0)
        pairs = np.unique(np.sort(np.column_stack([a[cross], b[cross]]), axis=1), axis=0)
        return [(int(i), int(j)) for i, j in pairs]

    def absorb_small(self, pieces: list[Piece]) -> list[Piece]:
        """Pieces under MIN_PART points join the piece most of their nearest points belong to."""
        big = [p for p in pieces if len(p.index) >= MIN_PART]
        small = [p for p in pieces if len(p.index) < MIN_PART]
        if not small:
            return pieces
        if not big:
            return [Piece(np.concatenate([p.index for p in pieces]), 0.0)]
        owner = np.full(len(self.points), -1)
        for k, p in enumerate(big):
            owner[p.index] = k
        big_index = np.concatenate([p.index for p in big])
        big_tree = cKDTree(self.points[big_index])
        extra: list[list[np.ndarray]] = [[] for _ in big]
        for p in small:
            _, near = big_tree.query(self.points[p.index])
            votes = np.bincount(owner[big_index[near]], minlength=len(big))
            extra[int(np.argmax(votes))].append(p.index)
        out = []
        for p, more in zip(big, extra, strict=True):
            index = np.concatenate([p.index, *more]) if more else p.index
            out.append(self.piece(index) if more else p)
        return out

    def _cancelled(self) -> bool:
        return self.cancel is not None and self.cancel.is_set()


def decompose(points: np.ndarray, normals: np.ndarray, seed: int = 0, hint: np.ndarray | None = None,
              cancel: Stop | None = None, unseen: Unseen | None = None) -> np.ndarray:
    """A part id (0..K-1) for each point. ``hint`` (proposed part ids, e.g. a mesh's pieces) cuts the
    over-segmentation's pieces along its borders: a proposal like any other split, merged across where one
    primitive explains a pair, and split within where its pieces are not one primitive (a leg frame's legs)."""
    rng = np.random.default_rng(seed)
    pick = np.sort(rng.choice(len(points), SEGMENT_POINTS, replace=False)) if len(points) > SEGMENT_POINTS \
        else np.arange(len(points))
    dec = Decomposer(points[pick], normals[pick], seed, cancel, unseen)
    start = dec.boxes_then_chunks(box_labels(points, normals, seed)[pick])
    if hint is not None:
        hint_ids = np.asarray(hint)[pick]
        start = [s[hint_ids[s] == k] for s in start for k in np.unique(hint_ids[s])]
    pieces = [dec.piece(i) for i in start if len(i)]
    pieces = dec.merge(pieces)
    for _ in range(GROUP_ROUNDS):
        pieces, changed = dec.merge_groups(pieces)
        if not changed:
            break
        pieces = dec.merge(pieces)
    pieces = dec.absorb_small(pieces)
    labels = np.empty(len(pick), dtype=int)
    pieces.sort(key=lambda p: int(p.index.min()))
    for k, p in enumerate(pieces):
        labels[p.index] = k
    _, near = cKDTree(points[pick]).query(points)
    return labels[near]
