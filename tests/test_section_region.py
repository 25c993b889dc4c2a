"""The region a section's boundary points enclose: its outline comes back as the polygon's few corners, from
the axis round to the axis where it reaches the axis, a closed loop where it does not, nothing for a sheet."""

from __future__ import annotations

import numpy as np

from inference.reconstruct.geometry.section_region import CELLS, outline, revolved_section


def _boundary(polygon: np.ndarray, spacing: float, skip_axis: bool, rng: np.random.Generator):
    """Points a ``spacing`` apart on a counter-clockwise polygon's sides with outward normals (the sides on
    the axis left out when ``skip_axis``: a revolved surface has none there), a little noise added."""
    points, normals = [], []
    for a, b in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        if skip_axis and a[0] == 0 and b[0] == 0:
            continue
        side = b - a
        count = max(2, int(np.linalg.norm(side) / spacing))
        t = rng.uniform(0, 1, count)
        points.append(a + t[:, None] * side)
        out = np.array([side[1], -side[0]]) / np.linalg.norm(side)
        normals.append(np.repeat(out[None], count, axis=0))
    p = np.concatenate(points)
    return p + rng.normal(0, spacing * 0.1, p.shape), np.concatenate(normals)


def _near(found: np.ndarray, polygon: np.ndarray, reach: float) -> bool:
    """Every corner of each within ``reach`` of a corner of the other."""
    d = np.linalg.norm(found[:, None] - polygon[None], axis=2)
    return bool(d.min(axis=1).max() <= reach and d.min(axis=0).max() <= reach)


def test_a_mug_section_is_its_six_corners_from_axis_to_axis():
    # radius, height: outer wall 0.4, inner 0.33, a bottom 0.1 thick (twice the wall's 0.07)
    mug = np.array([[0.0, 0.0], [0.4, 0.0], [0.4, 1.0], [0.33, 1.0], [0.33, 0.1], [0.0, 0.1]])
    points, normals = _boundary(mug, 0.004, True, np.random.default_rng(0))
    found = revolved_section(points)
    assert found is not None
    corners, closed = found
    assert not closed
    assert np.allclose(corners[0], [0.0, 0.0], atol=0.03) and np.allclose(corners[-1], [0.0, 0.1], atol=0.03)
    assert _near(corners, mug, 2.0 / CELLS)


def test_a_ring_off_the_axis_is_a_closed_loop():
    ring = np.array([[0.5, 0.0], [0.8, 0.0], [0.8, 0.2], [0.5, 0.2]])
    points, normals = _boundary(ring, 0.003, False, np.random.default_rng(1))
    found = revolved_section(points)
    assert found is not None
    corners, closed = found
    assert closed and len(corners) == 4
    assert _near(corners, ring, 2.0 * 0.8 / CELLS)


def test_a_sheet_encloses_nothing():
    """An open arc of points all facing one way (a lampshade's sheet): no region the points bound."""
    t = np.linspace(0.2, 1.2, 400)
    points = np.stack([0.3 + 0.2 * np.sin(t), t], axis=1)
    assert revolved_section(points) is None


def test_the_outline_goes_round_the_largest_piece_counter_clockwise():
    mask = np.zeros((8, 6), dtype=bool)
    mask[1:5, 1:4] = True  # the larger piece, 4 x 3 cells
    mask[6:8, 5] = True
    mask[2, 2] = False  # a hole, filled
    loop = outline(mask)
    assert loop is not None
    assert sorted(map(tuple, loop.tolist())) == [(1.0, 1.0), (1.0, 4.0), (5.0, 1.0), (5.0, 4.0)]
    x, y = loop[:, 0], loop[:, 1]
    assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) == 12.0  # positive: counter-clockwise
