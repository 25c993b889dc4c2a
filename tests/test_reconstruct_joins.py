"""Solved parts a designer would write as one (``decompose/joins.py``), verified by execution on real Blender
workers: a row of identical pegs becomes one array part, a plank cut in three one box, unlike parts stay."""

from __future__ import annotations

import numpy as np
import pytest
from executed_clouds import executed_cloud

from inference.reconstruct import reconstruct
from inference.reconstruct.decompose.joins import congruent_sets, join_parts
from inference.reconstruct.geometry.neighbourhoods import median_spacing
from inference.reconstruct.result import Candidate
from shape_api.program import call_sites

pytestmark = pytest.mark.worker

UPRIGHT = "rotation=[0.7071068, 0.7071068, 0.0, 0.0]"  # a cylinder's axis along +Y


def _peg(x: float, radius: float = 0.03, half_height: float = 0.08) -> str:
    return (f"create_primitive(name='peg', primitive_type='cylinder', location=[{x}, 0.1, 0.0], "
            f"scale=[{radius}, {radius}, {half_height}], {UPRIGHT})\n")


def _plank(x0: float, x1: float) -> str:
    return (f"create_primitive(name='plank', primitive_type='cube', location=[{(x0 + x1) / 2}, 0.0, 0.0], "
            f"scale=[{(x1 - x0) / 2}, 0.02, 0.1])\n")


def _solved(pool, truth: list[str], fitted: list[str], family: str, n: int = 700):
    """The parts' clouds stacked, their index sets, and each part's fitted program as its best candidate."""
    clouds = [executed_cloud(pool, code, n, seed=i) for i, code in enumerate(truth)]
    points = np.concatenate([c[0] for c in clouds])
    normals = np.concatenate([c[1] for c in clouds])
    groups = list(np.split(np.arange(len(points)), np.cumsum([len(c[0]) for c in clouds])[:-1]))
    best = [Candidate(family, code, 1e-4, 0.9, 0.1, "fit") for code in fitted]
    return points, normals, groups, best


def test_a_row_of_six_identical_pegs_becomes_one_array_part(pool):
    truth = [_peg(-0.4 + 0.16 * k) for k in range(6)]
    # fitted one by one, each a little off (as the per-part search returns them)
    fitted = [_peg(-0.4 + 0.16 * k + 0.001 * (k % 2), 0.03 * (1 + 0.01 * k)) for k in range(6)]
    points, normals, groups, best = _solved(pool, truth, fitted, "cylinder")
    joins = join_parts(points, normals, groups, best, pool, median_spacing(points))
    assert [j.members for j in joins] == [(0, 1, 2, 3, 4, 5)]
    sites = call_sites(joins[0].candidate.code)
    assert [s.func for s in sites] == ["create_primitive", "array_1d"]
    count = next(lit.value for lit in sites[1].literals if lit.arg == "count")
    assert count == 6
    assert "'cylinder'" in joins[0].candidate.code


def test_a_plank_cut_in_three_comes_back_as_one_box(pool):
    cuts = [-0.5, -0.15, 0.2, 0.5]
    truth = [_plank(a, b) for a, b in zip(cuts, cuts[1:], strict=False)]
    points, normals, groups, best = _solved(pool, truth, truth, "box")
    joins = join_parts(points, normals, groups, best, pool, median_spacing(points))
    assert [j.members for j in joins] == [(0, 1, 2)]
    sites = call_sites(joins[0].candidate.code)
    assert len(sites) == 1 and "'cube'" in joins[0].candidate.code
    scale = sorted(abs(lit.value) for lit in sites[0].literals if lit.arg == "scale")
    assert np.allclose(scale, [0.02, 0.1, 0.5], atol=0.01)


def test_a_post_on_a_plate_and_pegs_of_two_sizes_stay_apart(pool):
    plate = ("create_primitive(name='plate', primitive_type='cube', location=[0.0, -0.02, 0.0], "
             "scale=[0.5, 0.02, 0.3])\n")
    post = (f"create_primitive(name='post', primitive_type='cylinder', location=[0.0, 0.3, 0.0], "
            f"scale=[0.04, 0.04, 0.3], {UPRIGHT})\n")
    small, large = _peg(-0.4, 0.02, 0.05), _peg(0.4, 0.05, 0.12)
    truth = [plate, post, small, large]
    points, normals, groups, best = _solved(pool, truth, truth, "box")
    assert congruent_sets(points, groups) == []
    assert join_parts(points, normals, groups, best, pool, median_spacing(points)) == []


def test_a_row_of_six_cylinders_reconstructs_as_one_array_part(pool):
    code = "".join(_peg(-0.4 + 0.16 * k) for k in range(6))
    points, normals = executed_cloud(pool, code, 8000, seed=3)
    result = reconstruct(points, normals, up="y", budget_s=10.0, pool=pool, deadline_s=float("inf"))
    arrays = [s for s in call_sites(result.code) if s.func.startswith("array")]
    assert len(result.parts) == 1 and len(arrays) == 1
    assert next(lit.value for lit in arrays[0].literals if lit.arg == "count") == 6
    assert result.iou >= 0.8


def _star_leg(turn: float, length: float = 0.18) -> str:
    """A box leg from the hub outwards, turned by ``turn`` radians about +Y (the legs meet at the hub)."""
    c, s = np.cos(turn), np.sin(turn)
    return (f"create_primitive(name='leg', primitive_type='cube', location=[{0.2 * c}, 0.0, {-0.2 * s}], "
            f"scale=[{length}, 0.02, 0.03], rotation=[{np.cos(turn / 2)}, 0.0, {np.sin(turn / 2)}, 0.0])\n")


def test_the_legs_of_a_star_base_meeting_at_its_hub_become_one_turned_array(pool):
    turns = [2 * np.pi * k / 5 for k in range(5)]
    truth = [_star_leg(t) for t in turns]
    fitted = [_star_leg(t + 0.01 * (k % 2), 0.18 * (1 + 0.01 * k)) for k, t in enumerate(turns)]
    points, normals, groups, best = _solved(pool, truth, fitted, "box")
    joins = join_parts(points, normals, groups, best, pool, median_spacing(points))
    assert [j.members for j in joins] == [(0, 1, 2, 3, 4)]
    code = joins[0].candidate.code
    assert [s.func for s in call_sites(code)] == ["create_primitive", "array_rotate"]
    # five equal turns about the world's up axis (+Y: Z turned by -90 degrees about X) through the hub
    assert "count=5, rotation_angle=0.4," in code and "rotation_axis=[-0.5, 0.0, 0.0]" in code
