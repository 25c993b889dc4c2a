"""The paper's shape-reconstruction metrics for one prediction against its ground truth.

Both shapes are mapped by the ground truth's bounding box (centre 0, longest side 2, so it fits [-1,1]³).
L2 Chamfer distance: 100,000 area-uniform points on each surface (a point-cloud ground truth gives its own
points, subsampled to at most as many), mean squared nearest-neighbour distance both ways, summed (KD-tree).
Voxel IoU at 32³, solid occupancy (surface voxels plus the voxels whose centre is inside) when both are
closed meshes (coincident copies of a face once, every edge borders an even number of faces), surface occupancy
otherwise; the mode is reported with every score. F-score at TAU (1 % of the longest side) on the same points,
and unsigned normal consistency (none against a point cloud without normals).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from inference.metrics import bbox_frame, chamfer_distance, f_score, normal_consistency, voxel_iou
from inference.pointcloud import sample_surface

CD_POINTS = 100_000
VOXELS = 32
TAU = 0.02


@dataclass(frozen=True)
class Score:
    cd: float
    iou: float
    iou_mode: str  # 'solid' or 'surface'
    fscore: float = 0.0
    precision: float = 0.0
    recall: float = 0.0
    normal_consistency: float | None = None


def score(prediction: tuple[np.ndarray, np.ndarray], reference: tuple[np.ndarray, np.ndarray | None],
          n_points: int = CD_POINTS, resolution: int = VOXELS, seed: int = 0) -> Score:
    """Score the predicted mesh (vertices, faces) against the reference (vertices, faces), or against a
    reference point cloud given as (points, None)."""
    ref_vertices, ref_faces = reference
    centre, scale = bbox_frame(np.asarray(ref_vertices, dtype=np.float64))
    pred = (np.asarray(prediction[0], dtype=np.float64) - centre) * scale, np.asarray(prediction[1])
    ref = (np.asarray(ref_vertices, dtype=np.float64) - centre) * scale, ref_faces
    (a, a_normals), (b, b_normals) = surface_samples(pred, n_points, seed), surface_samples(ref, n_points, seed + 1)
    cd = chamfer_distance(a, b)
    iou, mode = voxel_iou(pred, ref, resolution=resolution)
    fscore, precision, recall = f_score(a, b, TAU)
    consistency = None if b_normals is None else normal_consistency(a, a_normals, b, b_normals)
    return Score(cd=cd, iou=iou, iou_mode=mode, fscore=fscore, precision=precision, recall=recall,
                 normal_consistency=consistency)


def surface_points(shape: tuple[np.ndarray, np.ndarray | None], n: int, seed: int = 0) -> np.ndarray:
    """``n`` area-uniform points on a mesh (vertices, faces), or at most ``n`` of a cloud's points (points, None)."""
    return surface_samples(shape, n, seed)[0]


def surface_samples(shape: tuple[np.ndarray, np.ndarray | None], n: int,
                    seed: int = 0) -> tuple[np.ndarray, np.ndarray | None]:
    """:func:`surface_points` with their unit face normals (None for a cloud's points)."""
    vertices, faces = shape
    if faces is not None:
        return sample_surface(vertices, faces, n, seed=seed)
    if len(vertices) <= n:
        return vertices, None
    return vertices[np.sort(np.random.default_rng(seed).choice(len(vertices), n, replace=False))], None
