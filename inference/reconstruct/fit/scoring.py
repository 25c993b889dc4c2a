"""Execute part programs on the executor pool and score the meshes they build against a set of points."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.spatial import cKDTree

from inference.metrics import bbox_frame, matches, voxel_iou
from inference.pointcloud import sample_surface
from inference.reconstruct.fit.design_cost import cd_floor
from shape_api.executor import ExecutorPool
from shape_api.executor.result import merge_parts
from shape_api.program import HEADER

SCORE_POINTS = 1024
IOU_RESOLUTION = 32
MIN_SEEN = 0.2  # share of a program's samples that must face seen directions for the unseen ones to be left out


@dataclass
class Mesh:
    vertices: np.ndarray
    faces: np.ndarray


@dataclass
class Scored:
    """One executed program: its CD to the target (bbox-normalised, inf when it failed) and its mesh."""

    code: str
    cd: float
    mesh: Mesh | None
    seconds: float
    error: str = ""
    voxel_iou: float | None = None  # Scorer.scored_iou's value, once measured


def run_mesh(parts: dict) -> Mesh | None:
    """The MESH objects of a run that have faces, in the run's order, as one mesh (None when there is none)."""
    vertices, faces = merge_parts(parts, [name for name, part in parts.items() if len(part.faces)])
    if not len(faces):
        return None
    return Mesh(vertices.astype(np.float64), faces.astype(np.int64))


def signed_volume(mesh: Mesh) -> float:
    """The volume a mesh's faces enclose, negative when they are wound inwards."""
    tri = mesh.vertices[mesh.faces]
    return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6.0)


class Scorer:
    """Scores programs against ``points``, both mapped by the points' bounding box (centre, longest side 2).

    ``unseen`` (a partial cloud's ``completion.Coverage.unseen``) says which of a program's surface normals face
    directions the input never saw: those samples have nothing to be compared with and are left out of the
    program→points half of the distance (the points→program half keeps every sample)."""

    def __init__(self, points: np.ndarray, pool: ExecutorPool, seed: int = 0, n: int = SCORE_POINTS,
                 noise: float = 0.0, unseen: Callable[[np.ndarray], np.ndarray] | None = None) -> None:
        self.noise = noise  # the points' measured noise deviation, in their units
        self.points = np.asarray(points, dtype=np.float64)
        self.unseen = unseen
        self.centre, self.scale = bbox_frame(self.points)
        self.pool = pool
        self.seed = seed
        self.n = n
        rng = np.random.default_rng(seed)
        pick = rng.choice(len(self.points), n, replace=False) if len(self.points) > n else np.arange(len(self.points))
        self.target = self.normalise(self.points[pick])
        self.tree = cKDTree(self.target)
        self.executions = 0
        self._pick, self._rng = pick, rng

    @cached_property
    def floor(self) -> float:
        """The sampling floor: the CD of ``n`` other points of the same cloud (what a perfect program's
        samples score; 0 when the cloud has too few points to tell), raised by the points' noise
        (``design_cost.cd_floor``)."""
        others = np.setdiff1d(np.arange(len(self.points)), self._pick)
        sampling = self.cd(self.points[self._rng.choice(others, self.n, replace=False)]) if len(others) >= self.n \
            else 0.0
        return cd_floor(sampling, self.noise * self.scale)

    def normalise(self, points: np.ndarray) -> np.ndarray:
        return (np.asarray(points, dtype=np.float64) - self.centre) * self.scale

    def run(self, codes: Sequence[str]) -> list[Scored]:
        results = self.pool.map([HEADER + code for code in codes])
        self.executions += len(codes)
        return [self._score(code, result) for code, result in zip(codes, results, strict=True)]

    def _score(self, code: str, result) -> Scored:
        if not result.ok:
            return Scored(code, float("inf"), None, result.seconds, str(result.error))
        mesh = run_mesh(result.parts)
        if mesh is None:
            return Scored(code, float("inf"), None, result.seconds, "the program makes no mesh")
        try:
            samples, normals = sample_surface(mesh.vertices, mesh.faces, self.n, seed=self.seed,
                                              normals=self.unseen is not None)
        except ValueError as exc:
            return Scored(code, float("inf"), None, result.seconds, str(exc))
        if normals is not None and signed_volume(mesh) < 0:
            normals = -normals  # faces wound inwards: their normals turned outwards
        return Scored(code, self.cd(samples, normals), mesh, result.seconds)

    def cd(self, samples: np.ndarray, normals: np.ndarray | None = None) -> float:
        """L2 Chamfer distance of surface samples (caller's coordinates) to the target (its KD-tree kept);
        with their outward ``normals`` and ``unseen``, samples facing unseen directions count only towards
        the points→program half."""
        seen = None if normals is None or self.unseen is None else ~self.unseen(normals)
        if seen is None or seen.all() or seen.mean() < MIN_SEEN:
            return matches(self.normalise(samples), self.target, b_tree=self.tree).chamfer()
        a = self.normalise(samples)
        to_target, _ = self.tree.query(a[seen])
        to_program, _ = cKDTree(a).query(self.target)
        return float(np.mean(to_target ** 2) + np.mean(to_program ** 2))

    def scored_iou(self, scored: Scored) -> float:
        """:meth:`iou` of an executed program's mesh, measured once and kept on ``scored``."""
        if scored.voxel_iou is None:
            scored.voxel_iou = self.iou(scored.mesh)
        return scored.voxel_iou

    def iou(self, mesh: Mesh) -> float:
        """Voxel IoU (32³, surface occupancy) of the mesh against all of the points."""
        value, _ = voxel_iou((self.normalise(mesh.vertices), mesh.faces), self.normalise(self.points),
                             resolution=IOU_RESOLUTION)
        return float(value)


def run_together(pool: ExecutorPool, batches: Sequence[tuple[Scorer, Sequence[str]]]) -> list[list[Scored]]:
    """Each (scorer, codes) pair's programs executed and scored by that scorer, all in one map on ``pool``
    (many small point sets, each with a few programs, keep every worker busy)."""
    codes = [(scorer, code) for scorer, batch in batches for code in batch]
    results = pool.map([HEADER + code for _, code in codes])
    scored = [scorer._score(code, result) for (scorer, code), result in zip(codes, results, strict=True)]
    out, at = [], 0
    for scorer, batch in batches:
        scorer.executions += len(batch)
        out.append(scored[at:at + len(batch)])
        at += len(batch)
    return out
