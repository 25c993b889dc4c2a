"""The engine's geometry toolkit: one PCA, one frame builder and its convention, one normal estimate, the
proposers' cloud preparation on the input check, and the literals on shape_api.program's number format."""

from __future__ import annotations

import numpy as np
import pytest

from inference.reconstruct.families.base import part_cloud
from inference.reconstruct.geometry.frames import axes_with_z, frame_with_z, principal_axes, quat
from inference.reconstruct.geometry.normals import estimate_normals
from inference.reconstruct.literals import num, vec
from shape_api.program import format_number
from shape_api.transform.rotations import quat_to_matrix


def _sphere(n: int, seed: int = 0) -> np.ndarray:
    p = np.random.default_rng(seed).normal(size=(n, 3))
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def test_principal_axes_are_rows_by_decreasing_spread_and_right_handed():
    rng = np.random.default_rng(1)
    turn = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    p = rng.normal(size=(4000, 3)) * [3.0, 1.0, 0.2] @ turn.T + [1.0, 2.0, 3.0]
    c, axes, variances = principal_axes(p)
    np.testing.assert_allclose(c, [1.0, 2.0, 3.0], atol=0.15)
    assert np.all(np.diff(variances) < 0) and np.linalg.det(axes) == pytest.approx(1.0)
    for k in range(3):  # each row is the matching column of the turn, up to sign
        assert abs(axes[k] @ turn[:, k]) > 0.99
    local = (p - c) @ axes.T  # rows: points go into the frame as p @ axes.T
    assert np.std(local, axis=0) == pytest.approx([3.0, 1.0, 0.2], rel=0.05)


@pytest.mark.parametrize("z", [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.3, -0.5, 0.8], [-0.99, 0.1, 0.0]])
def test_frame_with_z_is_a_rotation_with_z_as_its_third_column_and_axes_with_z_its_rows(z):
    z = np.asarray(z) / np.linalg.norm(z)
    m = frame_with_z(z)
    np.testing.assert_allclose(m.T @ m, np.eye(3), atol=1e-12)
    assert np.linalg.det(m) == pytest.approx(1.0)
    np.testing.assert_allclose(m[:, 2], z, atol=1e-12)
    np.testing.assert_allclose(quat_to_matrix(np.array(quat(m))), m, atol=1e-5)  # quat takes the columns form
    rows = axes_with_z(z)
    np.testing.assert_allclose(rows[2], z, atol=1e-12)
    assert np.linalg.det(rows) == pytest.approx(1.0)
    assert abs(rows[0] @ np.eye(3)[int(np.argmin(np.abs(z)))]) < 1e-12  # u is square to the least-z world axis
    hinted = frame_with_z(z, x_hint=rows[0])
    np.testing.assert_allclose(hinted.T, rows, atol=1e-12)  # one builder: the rows are its transpose


def test_estimated_normals_are_unit_and_point_out_of_a_sphere_and_both_ways_off_a_plate():
    p = _sphere(3000)
    n = estimate_normals(p)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-9)
    assert np.mean(np.einsum("ij,ij->i", n, p) > 0.9) > 0.98
    rng = np.random.default_rng(2)
    top = np.column_stack([rng.uniform(-1, 1, (4000, 2)), np.full(4000, 0.1)])  # faces 0.2 apart, spacing 0.03
    plate = np.concatenate([top, top * [1, 1, -1]])
    n = estimate_normals(plate)  # both faces outwards, not both along one side of the centroid's plane
    assert np.mean(n[:4000, 2] > 0.9) > 0.9 and np.mean(n[4000:, 2] < -0.9) > 0.9


def test_part_cloud_keeps_good_normals_estimates_the_others_and_refuses_what_the_input_check_refuses():
    rng = np.random.default_rng(3)
    p = _sphere(800)
    q, n = part_cloud(p, 2.0 * p, 500, rng)
    assert len(q) == 500 and np.allclose(np.einsum("ij,ij->i", n, q), 1.0)  # unit, the given direction
    _, estimated = part_cloud(p, np.ones((3, 3)), 1000, rng)  # normals of another cloud: estimated
    assert np.mean(np.einsum("ij,ij->i", estimated, p) > 0.9) > 0.95
    bad = p.copy()
    bad[5] = np.nan
    assert part_cloud(bad, None, 1000, rng) is None  # as the engine refuses a cloud with NaN
    assert part_cloud(p[:20], None, 1000, rng) is None  # under MIN_POINTS
    assert part_cloud(np.zeros((10, 2)), None, 1000, rng) is None


def test_literals_are_shape_api_short_numbers_with_4_digits():
    for x in (0.123456, -0.0, 1e-5, -0.04567891, 12.345678):
        assert num(x) == format_number(x, 4)
    assert vec([0, 1, 2]) == "[0.0, 1.0, 2.0]" and vec([[0.5, -0.0], [1e-6, 3]]) == "[[0.5, 0.0], [1e-06, 3.0]]"
    with pytest.raises(ValueError, match="non-finite"):
        num(float("nan"))
