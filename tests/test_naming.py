"""Part labels follow the shape: a semantic label is kept only where the part looks like what it names."""

from __future__ import annotations

import numpy as np
import pytest

from inference.reconstruct.naming import part_label


def _box_cloud(extents, seed=0):
    rng = np.random.default_rng(seed)
    return (rng.random((2000, 3)) - 0.5) * np.asarray(extents)


ROD = _box_cloud([0.04, 0.8, 0.04])  # a round leg's extents
BOARD = _box_cloud([0.8, 0.03, 0.5])
BLOCK = _box_cloud([0.4, 0.35, 0.3])


@pytest.mark.parametrize("semantic, points, family, expected", [
    ("seat", ROD, "cylinder", "rod"),  # a leg the segmenter called a seat
    ("table top", ROD, "box", "bar"),
    ("leg", BOARD, "box", "plate"),  # a board the segmenter called a leg
    ("seat", BOARD, "box", "seat"),
    ("leg", ROD, "cylinder", "leg"),
    ("table top", BOARD, "cylinder", "table top"),  # a round top is a flat cylinder: kept
    ("drawer", BLOCK, "box", "drawer"),  # a word that promises no particular shape is kept
    (None, BLOCK, "box", "block"),
    (None, ROD, "cylinder", "rod"),
    (None, BOARD, "sphere", "disc"),  # a flat ellipsoid
    (None, BLOCK, "sphere", "ball"),
])
def test_labels_follow_the_shape(semantic, points, family, expected):
    assert part_label(semantic, family, points) == expected
