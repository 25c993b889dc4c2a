"""One scorer for a program's shape against reference points: the figures the evaluation, the engine, the model
and the dataset filter report (``score``), all from :mod:`inference.metrics`.

Both shapes are mapped by the reference's bounding box (centre 0, longest side 2, so it fits [-1,1]³) unless
``normalize="none"``. Chamfer distance (L2): ``n_points`` area-uniform points on the prediction (seed ``seed``)
and on a mesh reference (seed ``seed + 1``), or at most ``n_points`` of a cloud reference's own points (chosen
with seed ``seed + 1``), mean squared nearest-neighbour distance both ways, summed. F-score at ``tau`` (0.02 in
the [-1,1]³ frame, 1 % of the longest side) with its precision (the prediction's samples near the reference)
and recall (the reference's points near the prediction), and the unsigned normal consistency, from the same
samples' nearest neighbours. Voxel IoU at ``resolution``³: solid occupancy when both are closed meshes, surface
occupancy otherwise (see :func:`inference.metrics.voxel_iou`); the mode is reported with every score.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from inference.metrics import bbox_frame, check_tau, matches, unit_rows, voxel_iou
from inference.pointcloud import sample_surface
from shape_api.executor.result import merge_parts

CD_POINTS = 100_000  # the paper's surface samples per shape
VOXELS = 32
TAU = 0.02  # F-score distance in the [-1,1]³ frame
NORMALIZE = ("bbox", "none")

Mesh = tuple[np.ndarray, np.ndarray]


@dataclass(frozen=True)
class ShapeScore:
    """A prediction's figures against its reference; ``normal_consistency`` is None when the reference is a
    cloud given without normals."""

    cd: float
    iou: float
    iou_mode: str  # 'solid' or 'surface'
    fscore: float
    precision: float
    recall: float
    normal_consistency: float | None

    def as_dict(self) -> dict[str, Any]:
        """The figures under the names the evaluation's records use."""
        return asdict(self)


def score(mesh_or_parts: Any, points: Any, normals: np.ndarray | None = None, *, normalize: str = "bbox",
          n_points: int = CD_POINTS, resolution: int = VOXELS, seed: int = 0, tau: float = TAU) -> ShapeScore:
    """Score a predicted shape against a reference (see the module docstring).

    ``mesh_or_parts``: a (vertices, faces) pair, an object with ``.vertices`` / ``.faces``, or an executed run's
    parts (name -> Part, merged in name order with canonical triangles). ``points``: the reference, an (N,3)
    cloud (``normals``: its (N,3) normals, optional), or a (vertices, faces) mesh; (points, None) is a cloud.
    ``normalize``: "bbox" (both mapped by the reference's bounding box) or "none" (the caller's frame; ``tau``
    is then in the caller's units). ValueError for a prediction with no surface to sample.
    """
    if normalize not in NORMALIZE:
        raise ValueError(f"score(): argument 'normalize' must be one of {NORMALIZE}, got {normalize!r}")
    tau = check_tau("score", tau)
    vertices, faces = prediction_mesh(mesh_or_parts)
    ref_vertices, ref_faces = _reference(points)
    if normalize == "bbox":
        centre, scale = bbox_frame(ref_vertices)
        vertices, ref_vertices = (vertices - centre) * scale, (ref_vertices - centre) * scale
    if len(faces) == 0:
        raise ValueError("score(): the prediction has no faces to sample")
    ours, our_normals = sample_surface(vertices, faces, n_points, seed=seed)
    theirs, their_normals = _reference_samples(ref_vertices, ref_faces, normals, n_points, seed + 1)
    near = matches(ours, theirs)
    fscore, precision, recall = near.f_score(tau)
    consistency = None
    if their_normals is not None:
        consistency = near.normal_consistency(unit_rows("score", "normals", our_normals, len(ours)),
                                              unit_rows("score", "normals", their_normals, len(theirs)))
    iou, mode = voxel_iou((vertices, faces), (ref_vertices, ref_faces), resolution=resolution)
    return ShapeScore(cd=near.chamfer(), iou=iou, iou_mode=mode, fscore=fscore, precision=precision,
                      recall=recall, normal_consistency=consistency)


def prediction_mesh(mesh_or_parts: Any) -> Mesh:
    """(vertices float64, faces int64) of a mesh pair, a mesh object or an executed run's parts."""
    if isinstance(mesh_or_parts, Mapping):
        vertices, faces = merge_parts(mesh_or_parts, sorted(mesh_or_parts), canonical=True)
    elif isinstance(mesh_or_parts, tuple) and len(mesh_or_parts) == 2:
        vertices, faces = mesh_or_parts
    elif hasattr(mesh_or_parts, "vertices") and hasattr(mesh_or_parts, "faces"):
        vertices, faces = mesh_or_parts.vertices, mesh_or_parts.faces
    else:
        raise ValueError("score(): argument 'mesh_or_parts' must be a (vertices, faces) pair, a mesh or a run's "
                         f"parts, got {type(mesh_or_parts).__name__}")
    return (np.asarray(vertices, dtype=np.float64).reshape(-1, 3),
            np.asarray(faces, dtype=np.int64).reshape(-1, 3))


def surface_points(shape: tuple[np.ndarray, np.ndarray | None], n: int, seed: int = 0) -> np.ndarray:
    """``n`` area-uniform points on a mesh (vertices, faces), or at most ``n`` of a cloud's points (points, None)."""
    vertices, faces = shape
    return _reference_samples(np.asarray(vertices), faces, None, n, seed)[0]


def _reference(points: Any) -> tuple[np.ndarray, np.ndarray | None]:
    if isinstance(points, tuple) and len(points) == 2:
        vertices, faces = points
    else:
        vertices, faces = points, None
    vertices = np.asarray(vertices, dtype=np.float64)
    if vertices.ndim != 2 or vertices.shape[1] != 3 or len(vertices) == 0:
        raise ValueError(f"score(): argument 'points' must be a non-empty (N,3) array, got shape {vertices.shape}")
    return vertices, (None if faces is None else np.asarray(faces, dtype=np.int64).reshape(-1, 3))


def _reference_samples(vertices: np.ndarray, faces: np.ndarray | None, normals: np.ndarray | None, n: int,
                       seed: int) -> tuple[np.ndarray, np.ndarray | None]:
    """A mesh's ``n`` area-uniform samples with their face normals, or at most ``n`` of a cloud's points (a
    sorted random subset) with their normals when given."""
    if faces is not None:
        return sample_surface(vertices, faces, n, seed=seed)
    if normals is not None:
        normals = unit_rows("score", "normals", normals, len(vertices))
    if len(vertices) <= n:
        return vertices, normals
    pick = np.sort(np.random.default_rng(seed).choice(len(vertices), n, replace=False))
    return vertices[pick], (None if normals is None else normals[pick])
