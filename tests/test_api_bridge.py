"""bridge_edge_loops and make_caps on real Blender geometry (in-process bpy)."""

from __future__ import annotations

import math

import bpy  # isort: skip  (bmesh is importable only after bpy)
import bmesh
import numpy as np
import pytest
import trimesh
from bpy_mesh_helpers import bounds, counts, mesh, names, welded

from shape_api.bpy_lib import bridge_edge_loops, make_caps
from shape_api.bpy_lib.curves import create_curve
from shape_api.bpy_lib.sections import create_circle, create_rectangle

N = 32  # a profile-less create_circle samples 4 Bezier segments at resolution 8


pytestmark = pytest.mark.usefixtures("blender_scene")  # each test starts from an empty scene


def polygon_area(r: float, n: int = N) -> float:
    return 0.5 * n * r * r * math.sin(2 * math.pi / n)


def three_loops(r=(0.5, 0.3, 0.5), z=(0.0, 1.0, 2.0)) -> list[str]:
    out = []
    for i, (ri, zi) in enumerate(zip(r, z, strict=True)):
        create_circle(name=f"loop_{i}", radius=ri, location=[0, 0, zi])
        out.append(f"loop_{i}")
    return out


def open_edges(m: trimesh.Trimesh) -> np.ndarray:
    """Edges (K,2) used by one face only."""
    return m.edges_sorted[trimesh.grouping.group_rows(m.edges_sorted, require_count=1)]


def radii_at(name: str, z: float) -> np.ndarray:
    v = mesh(name).vertices
    ring = v[np.isclose(v[:, 2], z, atol=1e-4)]
    return np.linalg.norm(ring[:, :2], axis=1)


def test_two_loops_make_an_open_tube_and_are_deleted():
    loops = three_loops()[:2]
    assert bridge_edge_loops("tube", loops, number_cuts=0) == "tube"
    assert names() == {"tube", "loop_2"}
    assert counts("tube") == (2 * N, N)
    m = welded("tube")
    assert not m.is_watertight
    np.testing.assert_allclose(bounds("tube"), [[-0.5, -0.5, 0], [0.5, 0.5, 1]], atol=1e-5)


@pytest.mark.parametrize("cuts", [1, 4])
def test_number_cuts_adds_rings(cuts):
    bridge_edge_loops("tube", three_loops()[:2], number_cuts=cuts)
    assert counts("tube") == ((2 + cuts) * N, (1 + cuts) * N)


def test_default_number_cuts_is_32():
    bridge_edge_loops("tube", three_loops()[:2])
    assert counts("tube")[0] == (2 + 32) * N


def test_both_caps_close_the_solid_with_the_frustum_volume():
    bridge_edge_loops("solid", three_loops(r=(0.5, 0.3, 0.3))[:2], number_cuts=0, fill_caps="both")
    m = welded("solid")
    assert m.is_watertight and m.is_winding_consistent
    a1, a2 = polygon_area(0.5), polygon_area(0.3)
    assert m.volume == pytest.approx((a1 + a2 + math.sqrt(a1 * a2)) / 3, rel=1e-3)  # outward normals: positive


def test_flip_normals_points_them_inward():
    bridge_edge_loops("solid", three_loops()[:2], number_cuts=0, fill_caps="both", flip_normals=True)
    assert welded("solid").volume < 0


@pytest.mark.parametrize("caps, capped_z, open_z", [("start", 0.0, 1.0), ("end", 1.0, 0.0)])
def test_start_and_end_cap_the_first_or_last_listed_loop(caps, capped_z, open_z):
    bridge_edge_loops("cup", three_loops()[:2], number_cuts=2, fill_caps=caps)
    m = welded("cup")
    boundary = open_edges(m)
    z = m.vertices[boundary.ravel(), 2]
    assert len(boundary) == N and np.allclose(z, open_z, atol=1e-5)
    v = mesh("cup").vertices
    assert counts("cup")[1] == 3 * N + 1  # one n-gon
    assert np.isclose(v[:, 2], capped_z).sum() >= N


def ring_heights(name: str) -> np.ndarray:
    return np.unique(np.round(mesh(name).vertices[:, 2], 3))


def test_three_loops_chain_through_the_middle_and_interpolation_matters():
    bridge_edge_loops("linear", three_loops(), number_cuts=3, interpolation="LINEAR")
    np.testing.assert_allclose(ring_heights("linear"), np.arange(9) / 4, atol=1e-4)  # even steps, loop to loop
    assert radii_at("linear", 0.25).mean() == pytest.approx(0.45, abs=1e-3)  # straight from r=0.5 to r=0.3
    bridge_edge_loops("path", three_loops(), number_cuts=3, interpolation="PATH")
    assert len(ring_heights("path")) == 9
    assert np.abs(ring_heights("path") - np.arange(9) / 4).max() > 5e-3  # Hermite path along the loop normals
    bridge_edge_loops("surface", three_loops(), number_cuts=3, interpolation="SURFACE", smoothness=1.0)
    assert np.abs(np.sort(mesh("surface").vertices, axis=0) - np.sort(mesh("path").vertices, axis=0)).max() > 5e-3
    np.testing.assert_allclose(bounds("surface")[:, 2], [0, 2], atol=1e-5)


def test_profile_shape_factor_bulges_the_cut_rings():
    bridge_edge_loops("plain", three_loops()[:2], number_cuts=3)
    bridge_edge_loops("bulge", three_loops()[:2], number_cuts=3, profile_shape="SPHERE", profile_shape_factor=0.5)
    plain = np.sort(np.linalg.norm(mesh("plain").vertices[:, :2], axis=1))
    bulge = np.sort(np.linalg.norm(mesh("bulge").vertices[:, :2], axis=1))
    assert counts("plain") == counts("bulge")
    assert np.abs(bulge - plain).max() > 0.01


def test_twist_offsets_the_pairing():
    def slant(name: str) -> float:  # mean horizontal run of the edges joining the two loops
        data = bpy.data.objects[name].data
        v = np.array([p.co[:] for p in data.vertices])
        e = np.array([ed.vertices[:] for ed in data.edges])
        d = v[e[:, 1]] - v[e[:, 0]]
        rungs = np.abs(d[:, 2]) > 0.5
        return float(np.linalg.norm(d[rungs, :2], axis=1).mean())

    bridge_edge_loops("straight", three_loops(r=(0.5, 0.5, 0.5))[:2], number_cuts=0)
    bridge_edge_loops("twisted", three_loops(r=(0.5, 0.5, 0.5))[:2], number_cuts=0, twist=4)
    assert slant("straight") < 1e-5
    assert slant("twisted") > 0.3  # each rung spans 4 of the 32 steps around the r=0.5 loop


def test_batch_form_shares_loops_and_takes_per_bridge_options():
    loops = three_loops()
    out = bridge_edge_loops(["low", "high"], [loops[:2], loops[1:]], number_cuts=[0, 3], fill_caps=["start", "none"])
    assert out == ["low", "high"]
    assert names() == {"low", "high"}
    assert counts("low") == (2 * N, N + 1)
    assert counts("high") == (5 * N, 4 * N)
    np.testing.assert_allclose(bounds("low")[:, 2], [0, 1], atol=1e-5)
    np.testing.assert_allclose(bounds("high")[:, 2], [1, 2], atol=1e-5)


def test_result_takes_the_first_loops_frame():
    create_circle(name="a", radius=0.5, location=[0.2, 0.1, 0.3], rotation=[0.7071, 0.7071, 0, 0])
    create_circle(name="b", radius=0.5, location=[0.2, 0.6, 0.3], rotation=[0.7071, 0.7071, 0, 0])
    bridge_edge_loops("pipe", ["a", "b"], number_cuts=0)
    np.testing.assert_allclose(bpy.data.objects["pipe"].location, [0.2, 0.1, 0.3], atol=1e-6)
    np.testing.assert_allclose(bounds("pipe"), [[-0.3, 0.1, -0.2], [0.7, 0.6, 0.8]], atol=1e-3)


def test_mesh_edge_loops_bridge_too():
    for name, z in (("m0", 0.0), ("m1", 0.5)):
        bm = bmesh.new()
        bmesh.ops.create_circle(bm, cap_ends=False, radius=0.25, segments=12)
        data = bpy.data.meshes.new(name)
        bm.to_mesh(data)
        bm.free()
        obj = bpy.data.objects.new(name, data)
        bpy.context.scene.collection.objects.link(obj)
        obj.location.z = z
    bridge_edge_loops("ring", ["m0", "m1"], number_cuts=0, fill_caps="both")
    assert welded("ring").volume == pytest.approx(polygon_area(0.25, 12) * 0.5, rel=1e-4)


@pytest.mark.parametrize("kwargs", [{"interpolation": "CUBIC"}, {"profile_shape": "ROUND"}, {"fill_caps": "top"}])
def test_bad_enums_raise_assertion_error(kwargs):
    loops = three_loops()[:2]
    with pytest.raises(AssertionError, match=next(iter(kwargs))):
        bridge_edge_loops("x", loops, **kwargs)
    assert "x" not in names()


def test_fewer_than_two_loops_or_unknown_loops_fail_clearly():
    three_loops()
    with pytest.raises(AssertionError, match="at least 2"):
        bridge_edge_loops("x", ["loop_0"])
    with pytest.raises(AssertionError, match="2 loop lists"):
        bridge_edge_loops(["x", "y"], [["loop_0", "loop_1"]])
    with pytest.raises(KeyError, match="nope"):
        bridge_edge_loops("x", ["loop_0", "nope"])
    with pytest.raises(ValueError, match="number_cuts"):
        bridge_edge_loops("x", ["loop_0", "loop_1"], number_cuts=-1)


def test_make_caps_closes_first_last_or_every_ring():
    for caps, boundary_left in (("start", N), ("end", N), ("both", 0)):
        bridge_edge_loops("t", three_loops()[:2], number_cuts=1)
        make_caps("t", type=caps)
        m = welded("t")
        assert len(open_edges(m)) == boundary_left, caps
        if caps == "start":  # the first ring holds the lowest vertex indices: the first loop, at z=0
            data = bpy.data.objects["t"].data
            cap = max(data.polygons, key=lambda p: len(p.vertices))
            assert len(cap.vertices) == N and abs(cap.center.z) < 1e-6
            assert cap.normal.z < 0  # wound like its neighbours: outward
        bpy.data.objects.remove(bpy.data.objects["t"])
    with pytest.raises(ValueError, match="type"):
        make_caps("loop_0", type="top")



def test_loops_of_different_sizes_and_open_polylines_bridge():
    create_circle(name="round", radius=0.5)
    create_rectangle(name="square", width=1, length=1, location=[0, 0, 1], rotation=[1, 0, 0, 0])
    bridge_edge_loops("transition", ["round", "square"], number_cuts=2, fill_caps="both")
    m = welded("transition")
    assert m.is_watertight and 0.78 < m.volume < 1.0  # between the cylinder (π/4) and the box (1)
    create_curve(name="low", control_points=[[0, 0, 0], [1, 0, 0]], handle_type=[1] * 4)
    create_curve(name="high", control_points=[[0, 0, 1], [1, 0, 1.5]], handle_type=[1] * 4)
    bridge_edge_loops("strip", ["low", "high"], number_cuts=3, interpolation="LINEAR")
    assert counts("strip") == (10, 4)
    assert mesh("strip").area == pytest.approx(1.25, rel=1e-6)  # the planar quad between the two edges


def test_a_bridge_may_take_the_name_of_one_of_its_loops():
    loops = three_loops()[:2]
    bridge_edge_loops(loops[0], loops, number_cuts=0)
    assert names() == {"loop_0", "loop_2"}
    assert bpy.data.objects["loop_0"].type == "MESH" and counts("loop_0") == (2 * N, N)
