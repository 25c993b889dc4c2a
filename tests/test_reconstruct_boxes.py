"""Box-first decomposition (inference/reconstruct/boxes.py): touching panels and rounded blocks come out whole,
one box each, in any orientation; clouds that are not built of boxes give none."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from inference.pointcloud import sample_surface
from inference.reconstruct.decompose.boxes import box_labels, manhattan_frame
from inference.reconstruct.decompose.chunks import decompose
from inference.reconstruct.inputs.cloud import prepare
from shape_api.program import HEADER

pytestmark = pytest.mark.worker


def _cube(name: str, location, scale, bevel: float | None = None) -> str:
    code = f"create_primitive(name='{name}', primitive_type='cube', location={list(location)}, scale={list(scale)})\n"
    return code + (f"bevel(name='{name}', width={bevel}, segments=4)\n" if bevel else "")


# side panels, shelves between them (touching, flush at the front), a back panel behind: all thin
BOOKCASE = "".join([
    _cube("side_l", [-0.33, 0.0, 0.0], [0.0075, 0.5, 0.11]),
    _cube("side_r", [0.33, 0.0, 0.0], [0.0075, 0.5, 0.11]),
    _cube("bottom", [0.0, -0.49, 0.0], [0.3225, 0.0075, 0.11]),
    _cube("shelf", [0.0, 0.0, 0.0], [0.3225, 0.0075, 0.105]),
    _cube("top", [0.0, 0.49, 0.0], [0.3225, 0.0075, 0.11]),
    _cube("back", [0.0, 0.0, -0.106], [0.3225, 0.4825, 0.004]),
])
# a base, a rounded cushion on it and two rounded armrests beside the cushion (all touching)
ARMCHAIR = "".join([
    _cube("base", [0.0, -0.283, 0.0], [0.5, 0.0844, 0.429], 0.09),
    _cube("cushion", [0.0, -0.136, 0.0716], [0.353, 0.0622, 0.357], 0.259),
    _cube("arm_l", [-0.426, -0.049, 0.0], [0.0735, 0.15, 0.429], 0.247),
    _cube("arm_r", [0.426, -0.049, 0.0], [0.0735, 0.15, 0.429], 0.124),
    _cube("back", [0.0, 0.0847, -0.357], [0.353, 0.283, 0.0716], 0.186),
])


def _labelled_cloud(pool, code: str, n: int = 16384, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points, normals and the index of the part each point lies on (parts sampled by their area)."""
    result = pool.map([HEADER + code])[0]
    assert result.ok, result.error
    meshes = [(np.asarray(p.vertices, float), np.asarray(p.faces)) for p in result.parts.values()]
    areas = [0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum()
             for v, f in meshes]
    points, normals, labels = [], [], []
    for k, ((v, f), area) in enumerate(zip(meshes, areas, strict=True)):
        p, nrm = sample_surface(v, f, max(64, int(n * area / sum(areas))), seed=seed + k)
        points.append(p)
        normals.append(nrm)
        labels.append(np.full(len(p), k))
    return np.concatenate(points), np.concatenate(normals), np.concatenate(labels)


def _rotate(points: np.ndarray, normals: np.ndarray, angles_deg) -> tuple[np.ndarray, np.ndarray]:
    r = Rotation.from_euler("xyz", angles_deg, degrees=True).as_matrix()
    return points @ r.T, normals @ r.T


def _assert_one_box_per_part(labels: np.ndarray, truth: np.ndarray, share: float = 0.85) -> None:
    """Each true part has most of its points in one box, and that box is mostly that part."""
    for part in np.unique(truth):
        mine = labels[truth == part]
        boxes, counts = np.unique(mine[mine >= 0], return_counts=True)
        assert len(boxes), f"part {part}: no box"
        box = boxes[np.argmax(counts)]
        assert counts.max() >= share * len(mine), f"part {part}: {counts.max()} of {len(mine)} in box {box}"
        assert np.mean(truth[labels == box] == part) >= share, f"box {box} mixes parts"


@pytest.mark.parametrize("angles", [(0, 0, 0), (20, 35, -10)])
def test_touching_thin_panels_come_out_one_box_each_in_any_orientation(pool, angles):
    points, normals, truth = _labelled_cloud(pool, BOOKCASE)
    points, normals = _rotate(points, normals, angles)
    labels = box_labels(points, normals, seed=0)
    assert len(np.unique(labels[labels >= 0])) == 6
    _assert_one_box_per_part(labels, truth)


def test_rounded_touching_blocks_come_out_one_box_each(pool):
    points, normals, truth = _labelled_cloud(pool, ARMCHAIR)
    labels = box_labels(points, normals, seed=0)
    assert len(np.unique(labels[labels >= 0])) == 5
    _assert_one_box_per_part(labels, truth)


def test_decomposition_keeps_the_panels_apart(pool):
    points, normals, truth = _labelled_cloud(pool, BOOKCASE)
    work = prepare(points, normals)
    ids = decompose(work.points, work.normals, seed=0)
    assert 6 <= len(np.unique(ids)) <= 8
    truth = truth[work.source]
    purity = sum(np.bincount(truth[ids == k]).max() for k in np.unique(ids)) / len(ids)
    assert purity >= 0.9  # points on the faces where two panels touch may go to either


def test_a_round_cloud_has_no_frame_and_no_boxes():
    rng = np.random.default_rng(0)
    normals = rng.normal(size=(8192, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    points = 0.5 * normals
    assert manhattan_frame(normals, rng) is None
    assert np.all(box_labels(points, normals, seed=0) == -1)
