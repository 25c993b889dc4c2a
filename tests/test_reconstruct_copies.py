"""A part congruent to one already solved: the proper motion between their points, and none for a mirror image
no rotation reproduces or for a part of another size."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from inference.reconstruct.fit.copies import congruent_motion
from inference.reconstruct.geometry.neighbourhoods import median_spacing

ARMS = [(np.array([1.0, 0.0, 0.0]), 0.9), (np.array([0.0, 1.0, 0.0]), 0.5), (np.array([0.0, 0.0, 1.0]), 0.25)]


def _corner(n: int = 3000, seed: int = 0) -> np.ndarray:
    """Points on three square rods of different lengths from one corner along +X, +Y, +Z: a chiral shape (its
    mirror image is no rotation of it)."""
    rng = np.random.default_rng(seed)
    out = []
    for axis, length in ARMS:
        t = rng.uniform(0.0, length, n // 3)
        side = rng.uniform(-0.04, 0.04, (n // 3, 2))
        u, v = np.roll(axis, 1), np.roll(axis, 2)
        face = rng.integers(0, 4, n // 3)  # one of the rod's four faces
        side[face == 0, 0], side[face == 1, 0] = 0.04, -0.04
        side[face == 2, 1], side[face == 3, 1] = 0.04, -0.04
        out.append(t[:, None] * axis + side[:, :1] * u + side[:, 1:] * v)
    return np.concatenate(out)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_moved_copy_is_found_with_its_motion(seed):
    source = _corner(seed=0)
    R = Rotation.random(random_state=seed).as_matrix()
    T = np.array([0.7, -0.3, 1.2]) * seed
    target = _corner(seed=10 + seed) @ R.T + T  # another sampling of the same shape, moved
    motion = congruent_motion(source, target, median_spacing(source), seed=0)
    assert motion is not None
    assert np.allclose(motion.R, R, atol=0.03) and np.allclose(motion.T, T, atol=0.03)
    assert motion.match >= 0.9


def test_a_mirror_image_no_rotation_reproduces_is_not_a_copy():
    source = _corner(seed=0)
    mirrored = _corner(seed=4) * [-1.0, 1.0, 1.0]
    assert congruent_motion(source, mirrored, median_spacing(source)) is None


def test_a_mirror_image_of_a_symmetric_part_is_a_copy():
    source = _corner(seed=0)
    symmetric = source[source[:, 2] < 0.05]  # the X and Y rods only: symmetric across their own plane
    flipped = symmetric * [1.0, 1.0, -1.0] + [0.0, 0.0, 2.0]
    motion = congruent_motion(symmetric, flipped, median_spacing(symmetric))
    assert motion is not None and np.isclose(np.linalg.det(motion.R), 1.0)


@pytest.mark.parametrize("scale", [1.25, 0.8])
def test_a_part_of_another_size_is_not_a_copy(scale):
    source = _corner(seed=0)
    assert congruent_motion(source, _corner(seed=5) * scale, median_spacing(source)) is None
