"""A box with rounded edges comes back as one bevelled box (``geometry/rounded_edges.py``), a sharp box as a
plain one; real Blender workers build the clouds and run the candidates."""

from __future__ import annotations

import pytest
from executed_clouds import executed_cloud

from inference.reconstruct import fit_part
from inference.reconstruct.families.primitive import obb_axes
from inference.reconstruct.fit.design_cost import literal_count
from inference.reconstruct.geometry.closed_form import fit_box
from inference.reconstruct.geometry.rounded_edges import rounded_edges
from shape_api.program import call_sites

pytestmark = pytest.mark.worker

TURNED = "rotation=[0.9238795, 0.0, 0.3826834, 0.0]"  # 45 degrees about Y: no edge along a world axis
BOX = (f"create_primitive(name='b', primitive_type='cube', location=[0.1, 0.0, -0.05], scale=[0.4, 0.15, 0.25], "
       f"{TURNED}, apply=True)\n")


def test_rounded_edges_read_the_bevel_width_and_a_sharp_box_has_none(pool):
    points, normals = executed_cloud(pool, BOX + "bevel(name='b', width=0.06, segments=8)\n", 4000, seed=1)
    edges = rounded_edges(points, normals, fit_box(points, obb_axes(points)))
    assert edges is not None and abs(edges.radius - 0.06) < 0.012
    sharp_points, sharp_normals = executed_cloud(pool, BOX, 4000, seed=1)
    assert rounded_edges(sharp_points, sharp_normals, fit_box(sharp_points, obb_axes(sharp_points))) is None


def test_a_rounded_box_comes_back_as_one_bevelled_box(pool):
    points, normals = executed_cloud(pool, BOX + "bevel(name='b', width=0.06, segments=8)\n", 4000, seed=1)
    best = fit_part(points, normals, pool=pool, budget_s=5.0)[0]
    sites = call_sites(best.code)
    assert [s.func for s in sites] == ["create_primitive", "bevel"]
    assert "'cube'" in best.code
    assert literal_count(best.code) <= 15
    width = next(lit.value for lit in sites[1].literals if lit.arg == "width")
    assert abs(width - 0.06) < 0.012
