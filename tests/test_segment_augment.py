"""The segmenter's training augmentations: uniform rotations, partial views, and labels that stay aligned."""

from __future__ import annotations

import numpy as np
import pytest

from inference.reconstruct.decompose.segmenter.data import Objects
from inference.reconstruct.decompose.segmenter.frame import augment, random_rotation
from inference.reconstruct.decompose.segmenter.train import Encoded, make_batch
from inference.reconstruct.decompose.segmenter.views import partial_view, visible_from


def _sphere(n: int, rng: np.random.Generator) -> np.ndarray:
    p = rng.normal(size=(n, 3))
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def _cube(n: int, rng: np.random.Generator) -> np.ndarray:
    p = rng.uniform(-1, 1, (n, 3))
    face = rng.integers(0, 3, n)
    p[np.arange(n), face] = np.sign(p[np.arange(n), face])
    return p


def test_random_rotations_are_proper_and_turn_up_anywhere():
    rng = np.random.default_rng(0)
    turns = [random_rotation(rng) for _ in range(2000)]
    assert all(np.allclose(r @ r.T, np.eye(3), atol=1e-9) and np.linalg.det(r) == pytest.approx(1) for r in turns)
    ups = np.array([r @ [0.0, 1.0, 0.0] for r in turns])
    assert np.abs(ups.mean(axis=0)).max() < 0.06  # uniform: the turned up axis averages out
    assert (ups[:, 1] < -0.5).mean() > 0.2  # a quarter of the sphere's area lies below y = -0.5


def test_a_sphere_seen_from_one_side_keeps_its_near_cap():
    rng = np.random.default_rng(1)
    points = _sphere(4096, rng)
    seen = visible_from(points, np.array([0.0, 0.0, 3.0]))
    cap = points[:, 2] > 1 / 3  # the part of a unit sphere that a viewer at distance 3 sees
    assert (cap[seen]).mean() > 0.85 and seen[cap].mean() > 0.8
    assert seen[points[:, 2] < -0.2].mean() < 0.02  # a few stragglers where a pixel holds no near point


def test_a_cube_seen_from_a_corner_keeps_its_three_near_faces():
    rng = np.random.default_rng(2)
    points = _cube(4096, rng)
    seen = visible_from(points, np.array([2.5, 2.7, 3.0]))
    near = (points == 1).any(axis=1)
    assert near[seen].mean() > 0.85 and seen[near].mean() > 0.85
    far = (points == -1).any(axis=1) & ~near
    assert seen[far].mean() < 0.15  # within a pixel's depth tolerance of a near face's edge


def test_partial_views_hide_points_and_more_views_see_more():
    rng = np.random.default_rng(3)
    points = _cube(4096, rng)
    one = [len(partial_view(points, np.random.default_rng(s), 1)) for s in range(8)]
    three = [len(partial_view(points, np.random.default_rng(s), 3)) for s in range(8)]
    assert max(one) < 0.8 * len(points)
    assert np.mean(three) > np.mean(one)


def _two_blobs() -> Objects:
    rng = np.random.default_rng(4)
    a = rng.normal([-0.3, 0.0, 0.0], 0.05, (300, 3))
    b = rng.normal([0.3, 0.2, 0.1], 0.05, (200, 3))
    points = np.concatenate([a, b])
    normals = _sphere(len(points), rng)
    ids = np.repeat([0, 1], [300, 200])
    return Objects(["o"], ["thing"], [points], [normals], [ids], [["left", "right"]])


def test_augment_moves_part_centres_with_their_points():
    objects = _two_blobs()
    centres = np.array([objects.points[0][:300].mean(0), objects.points[0][300:].mean(0)])
    for seed in range(10):
        pts, nrm, cts = augment(objects.points[0], objects.normals[0], centres, np.random.default_rng(seed),
                                noise=0.0, any_rotation=True)
        assert np.allclose(pts[:300].mean(0), cts[0], atol=1e-5) and np.allclose(pts[300:].mean(0), cts[1], atol=1e-5)
        assert np.allclose(np.linalg.norm(nrm, axis=1), 1.0, atol=1e-5)


def test_batches_keep_labels_and_offsets_aligned_under_every_augmentation():
    data = Encoded(_two_blobs(), ["left", "right"], ["thing"])
    partial = 0
    for seed in range(20):  # partial views and uniform rotations are drawn in a share of these
        batch = make_batch(data, np.random.default_rng(seed), 4, 128)
        targets = (batch.points + batch.offsets).numpy()
        labels = batch.labels.numpy()
        partial += sum(len(np.unique(lab)) < 2 for lab in labels)
        for cloud, label in zip(targets, labels, strict=True):
            for k in (0, 1):  # every point of a part points at the same centre
                if (label == k).any():
                    assert np.ptp(cloud[label == k], axis=0).max() < 1e-4
            if (label == 0).any() and (label == 1).any():
                assert np.linalg.norm(cloud[label == 0][0] - cloud[label == 1][0]) > 0.2
    assert partial > 0  # some views hide a whole part, as a scan does
