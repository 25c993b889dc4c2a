"""Mesh operations of bpy_lib on real Blender geometry: modifiers, booleans, scene calls, cutlery, get_faces."""

from __future__ import annotations

import math

import bpy
import numpy as np
import pytest
from bpy_mesh_helpers import bounds, counts, mesh, names, welded

from shape_api.bpy_lib import (
    bevel,
    boolean_operation,
    bridge_edge_loops,
    change_origin,
    corrective_smooth,
    create_fork,
    create_spoon,
    curve2mesh,
    curve2meshgrid,
    delete_all,
    delete_obj,
    fill_grid,
    get_faces,
    join_obj,
    recalculate_normals,
    solidify,
    subsurf,
    weld,
    zoom_upper_face,
)
from shape_api.bpy_lib.primitives import create_primitive
from shape_api.bpy_lib.sections import create_circle, create_rectangle

CIRCLE_32 = 0.5 * 32 * math.sin(2 * math.pi / 32)  # area of the 32-gon a unit create_circle meshes to


pytestmark = pytest.mark.usefixtures("blender_scene")  # each test starts from an empty scene


# --- scene calls -------------------------------------------------------------------------------------------

def test_delete_all_and_delete_obj_by_substring():
    for n in ("leg_1", "leg_2", "top_3"):
        create_primitive(name=n, primitive_type="cube")
    create_circle(name="circle_9", radius=0.1)
    delete_obj("leg")
    assert names() == {"top_3", "circle_9"}
    delete_all()
    assert names() == set() and len(bpy.data.meshes) == 0 and len(bpy.data.curves) == 0


def test_change_origin_keeps_geometry_and_moves_the_cursor():
    create_primitive(name="box", primitive_type="cube", location=[1, 0, 0], scale=[0.5, 0.5, 0.5])
    before = bounds("box")
    change_origin("box", [0.2, 0.3, 0.4])
    np.testing.assert_allclose(bounds("box"), before, atol=1e-6)
    np.testing.assert_allclose(bpy.data.objects["box"].location, [0.2, 0.3, 0.4], atol=1e-6)
    np.testing.assert_allclose(bpy.context.scene.cursor.location, [0.2, 0.3, 0.4], atol=1e-6)


def test_join_obj_merges_into_the_last_and_renames():
    create_primitive(name="a", primitive_type="cube", location=[1.5, 0, 0], scale=[0.5, 0.5, 0.5])
    create_primitive(name="b", primitive_type="cube", location=[-1, 0, 0])
    create_circle(name="ring", radius=0.2)  # a curve is meshed first
    join_obj("joined", ["a", "ring", "b"])
    assert names() == {"joined"}
    np.testing.assert_allclose(bpy.data.objects["joined"].location, [-1, 0, 0], atol=1e-6)
    np.testing.assert_allclose(bounds("joined"), [[-2, -1, -1], [2, 1, 1]], atol=1e-6)
    assert counts("joined")[0] == 8 + 8 + 32


def test_join_obj_welds_only_when_asked():
    create_primitive(name="a", primitive_type="cube")
    create_primitive(name="b", primitive_type="cube", location=[2, 0, 0])
    join_obj("plain", ["a", "b"])
    assert counts("plain")[0] == 16  # a and b touch at x=1 but stay separate
    create_primitive(name="c", primitive_type="cube", location=[4, 0, 0])
    join_obj("welded", ["plain", "c"], weld_threshold=1e-4)
    assert counts("welded")[0] == 24 - 4 - 4  # each touching pair shares 4 corners


def test_recalculate_normals_outward_and_inside():
    create_primitive(name="box", primitive_type="cube")
    recalculate_normals("box", inside=True)
    assert welded("box").volume == pytest.approx(-8)
    recalculate_normals(["box"])
    assert welded("box").volume == pytest.approx(8)


def test_curve2mesh_converts_in_place_and_welds():
    create_circle(name="loop", radius=1.0)
    obj = curve2mesh("loop")
    assert obj.type == "MESH" and obj.name == "loop" and names() == {"loop"}
    assert counts("loop") == (32, 0) and len(obj.data.edges) == 32


def test_get_faces_returns_world_triangles_of_meshes_only():
    create_primitive(name="box", primitive_type="cube", location=[0, 2, 0])
    create_primitive(name="ball", primitive_type="uv_sphere", scale=[0.5, 0.5, 0.5])
    create_circle(name="path", radius=0.3)  # curves are skipped
    verts, faces = get_faces()
    import torch  # get_faces loaded it already

    assert isinstance(verts, torch.Tensor) and verts.dtype == torch.float32 and verts.shape[1] == 3
    assert faces.dtype == torch.int64 and faces.shape[1] == 3
    assert verts.shape[0] == 8 + 482 and faces.shape[0] == 12 + 960
    assert int(faces.max()) == verts.shape[0] - 1
    np.testing.assert_allclose(verts.numpy().max(axis=0), [1, 3, 1], atol=1e-6)


# --- modifiers ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("offset, z_range", [(-1, (-0.1, 0.0)), (1, (0.0, 0.1))])
def test_solidify_thickness_is_world_units_and_offset_picks_the_side(offset, z_range):
    create_primitive(name="sheet", primitive_type="grid", scale=[0.5, 0.25, 1])
    solidify("sheet", thickness=0.1, offset=offset)
    m = welded("sheet")
    assert m.is_watertight
    assert abs(m.volume) == pytest.approx(1.0 * 0.5 * 0.1, rel=1e-6)
    np.testing.assert_allclose(m.bounds[:, 2], z_range, atol=1e-6)


def open_tube(name: str) -> None:
    create_circle(name=f"{name}_lo", radius=1.0)
    create_circle(name=f"{name}_hi", radius=1.0, location=[0, 0, 2])
    bridge_edge_loops(name, [f"{name}_lo", f"{name}_hi"], number_cuts=0)


def test_solidify_boundary_mode_uses_the_non_manifold_method():
    open_tube("simple")
    open_tube("complex")
    solidify("simple", thickness=0.2)
    solidify("complex", thickness=0.2, boundary_mode="ROUND")
    assert welded("complex").is_watertight and counts("complex") == counts("simple")
    # the non-manifold method keeps the wall 0.2 thick along each face normal, the simple one per vertex
    assert abs(welded("complex").volume) > abs(welded("simple").volume) * 1.002
    with pytest.raises(ValueError, match="boundary_mode"):
        solidify("a", boundary_mode="SOFT")


def test_bevel_mesh_rounds_edges_in_local_units_and_zero_does_nothing():
    create_primitive(name="box", primitive_type="cube", scale=[0.2, 0.2, 0.01])
    bevel("box", width=0, segments=4)
    assert counts("box") == (8, 6)
    bevel("box", width=0.15, segments=3)
    v, f = counts("box")
    assert v > 8 and f > 6
    m = welded("box")
    assert m.is_watertight
    np.testing.assert_allclose(m.bounds, [[-0.2, -0.2, -0.01], [0.2, 0.2, 0.01]], atol=1e-6)
    # 0.15 of the unscaled 2-unit cube: the flat top ends at 0.2 * (1 - 0.15) in world x
    top = m.vertices[np.isclose(m.vertices[:, 2], 0.01, atol=1e-7)]
    assert np.abs(top[:, 0]).max() == pytest.approx(0.2 * 0.85, abs=1e-6)


def test_bevel_segments_change_the_vertex_count():
    create_primitive(name="a", primitive_type="cube")
    create_primitive(name="b", primitive_type="cube")
    bevel("a", 0.2, segments=2)
    bevel("b", 0.2, segments=6)
    assert counts("b")[0] > counts("a")[0]
    assert welded("b").volume > welded("a").volume  # rounder corners keep more of the cube


def test_bevel_curve_stays_a_curve_with_rounded_corners():
    create_rectangle(name="frame", width=1.0, length=0.5)
    bevel("frame", width=0.1, segments=4)
    obj = bpy.data.objects["frame"]
    assert obj.type == "CURVE" and len(obj.data.splines) == 1
    spline = obj.data.splines[0]
    assert spline.type == "POLY" and spline.use_cyclic_u and len(spline.points) == 4 * 5
    pts = np.array([p.co[:3] for p in spline.points])
    np.testing.assert_allclose(np.abs(pts[:, :2]).max(axis=0), [0.5, 0.25], atol=1e-6)
    assert np.min(np.linalg.norm(pts[:, :2] - [0.5, 0.25], axis=1)) > 0.02  # the corner itself is gone


def test_corrective_smooth_keeps_the_rest_shape_unless_scaled():
    create_primitive(name="box", primitive_type="cube")
    subsurf("box", 1, simple=True)
    before = mesh("box").vertices.copy()
    corrective_smooth("box")  # nothing deforms it, so the rest-shape correction restores it exactly
    np.testing.assert_allclose(mesh("box").vertices, before, atol=1e-5)
    corrective_smooth(["box"], factor=1.0, repeat=10, scale=0.0)  # no correction: plain smoothing
    assert welded("box").volume < 8 * 0.5


def test_subsurf_levels_and_simple():
    create_primitive(name="cc", primitive_type="cube")
    create_primitive(name="flat", primitive_type="cube")
    subsurf("cc", 2)
    subsurf("flat", 2, simple=True)
    assert counts("cc") == (98, 96) and counts("flat") == (98, 96)
    assert welded("flat").volume == pytest.approx(8)
    assert welded("cc").volume < 8 * 0.7  # Catmull-Clark shrinks it towards a sphere


def test_weld_merges_coincident_vertices():
    create_primitive(name="a", primitive_type="cube")
    create_primitive(name="b", primitive_type="cube", location=[2.0005, 0, 0])
    join_obj("pair", ["a", "b"])
    weld("pair", merge_threshold=1e-4)
    assert counts("pair")[0] == 16
    weld("pair")  # 1e-3 default reaches across the 5e-4 gap
    assert counts("pair")[0] == 12


def test_fill_grid_fills_a_closed_curve_with_quads_and_can_solidify():
    create_circle(name="disc", radius=0.5)
    fill_grid("disc")
    v, f = counts("disc")
    assert bpy.data.objects["disc"].type == "MESH" and (v, f) == (81, 64)
    assert all(len(p.vertices) == 4 for p in bpy.data.objects["disc"].data.polygons)
    assert welded("disc").area == pytest.approx(0.25 * CIRCLE_32, rel=1e-3)
    create_circle(name="plate", radius=0.5)
    fill_grid("plate", thickness=0.1)
    m = welded("plate")
    assert m.is_watertight and abs(m.volume) == pytest.approx(0.25 * CIRCLE_32 * 0.1, rel=1e-3)


def test_fill_grid_rejects_an_odd_loop():
    bm_mesh = bpy.data.meshes.new("tri")
    bm_mesh.from_pydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1), (1, 2), (2, 0)], [])
    bpy.context.scene.collection.objects.link(bpy.data.objects.new("tri", bm_mesh))
    with pytest.raises(ValueError, match=r"fill_grid\(\).*even.*'tri'"):
        fill_grid("tri")


def test_curve2meshgrid_is_a_rounded_solid_plate():
    create_circle(name="seat", radius=0.5)
    curve2meshgrid("seat", thickness=0.05, bevel_width=0.01, is_seat_subsurf=True)
    m = welded("seat")
    assert m.is_watertight
    assert counts("seat")[0] > 2000
    assert m.bounds[1, 2] - m.bounds[0, 2] == pytest.approx(0.05, rel=0.05)


def test_zoom_upper_face_scales_the_top():
    create_primitive(name="box", primitive_type="cube")
    zoom_upper_face("box", 0.5)
    m = welded("box")
    top = m.vertices[m.vertices[:, 2] > 0]
    np.testing.assert_allclose(np.abs(top[:, :2]), 0.5, atol=1e-6)
    assert m.volume == pytest.approx(2 * (4 + 1 + 2) / 3)  # a frustum between 2x2 and 1x1


# --- booleans ----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("operation, volume", [("UNION", 15.0), ("DIFFERENCE", 7.0), ("INTERSECT", 1.0)])
@pytest.mark.parametrize("solver", ["EXACT", "FAST"])
def test_boolean_volumes(operation, volume, solver):
    create_primitive(name="a", primitive_type="cube")
    create_primitive(name="b", primitive_type="cube", location=[1, 1, 1])
    boolean_operation("a", "b", operation=operation, solver_mode=solver)
    assert names() == {"a"}
    m = welded("a")
    assert m.volume == pytest.approx(volume, rel=1e-4)


def test_boolean_flip_normals_and_bad_arguments():
    create_primitive(name="a", primitive_type="cube")
    create_primitive(name="hole", primitive_type="cylinder", scale=[0.5, 0.5, 2])
    boolean_operation("a", "hole", "DIFFERENCE", flip_normals=True)
    assert welded("a").volume == pytest.approx(-(8 - 2 * 0.25 * CIRCLE_32), rel=1e-4)
    with pytest.raises(ValueError, match="operation"):
        boolean_operation("a", "a", "XOR")
    with pytest.raises(ValueError, match="name2"):
        boolean_operation("a", "a")
    with pytest.raises(KeyError, match="ghost"):
        boolean_operation("a", "ghost")


# --- cutlery -----------------------------------------------------------------------------------------------

FORK = dict(x_anchors=[0.0, 0.4, 0.6, 1.0], y_anchors=[0.02, 0.02, 0.06, 0.06], z_anchors=[0.0, 0.0, 0.02, 0.03])


def test_fork_has_tines_and_is_placed_by_its_bounding_box():
    create_fork("fork", x_tip=0.7, thickness=0.01, n_cuts=3, location=[0.1, 0.2, 0.3],
                rotation=[1, 0, 0, 0], **FORK)
    m = welded("fork")
    assert m.is_watertight
    np.testing.assert_allclose(m.bounds.mean(axis=0), [0.1, 0.2, 0.3], atol=1e-6)
    length, width = np.ptp(m.vertices[:, 0]), np.ptp(m.vertices[:, 1])
    assert 0.95 < length <= 1.0 and 0.09 < width <= 0.12
    # a line across the tines crosses 4 tines and 3 slots
    tip = m.vertices[np.abs(m.vertices[:, 0] - (0.1 + 0.5 - 0.1)) < 0.03]
    ys = np.sort(np.unique(np.round(tip[:, 1], 3)))
    gaps = np.diff(ys)
    assert (gaps > 0.01).sum() == 3


def test_fork_slot_count_follows_n_cuts():
    create_fork("f2", x_tip=0.7, thickness=0.01, n_cuts=1, **FORK)
    create_fork("f4", x_tip=0.7, thickness=0.01, n_cuts=4, **FORK)
    assert counts("f4")[0] > counts("f2")[0]
    with pytest.raises(ValueError, match="x_tip"):
        create_fork("bad", x_tip=2.0, thickness=0.01, n_cuts=2, **FORK)


def test_spoon_bowl_is_dented_and_default_rotation_turns_it_over():
    create_spoon("flat", z_depth=0.0, thickness=0.01, rotation=[1, 0, 0, 0], **FORK)
    create_spoon("bowl", z_depth=0.05, thickness=0.01, rotation=[1, 0, 0, 0], **FORK)
    create_spoon("flipped", z_depth=0.05, thickness=0.01, **FORK)  # all-zero quaternion: 180° about X
    assert welded("bowl").is_watertight
    assert np.ptp(bounds("bowl")[:, 2]) > np.ptp(bounds("flat")[:, 2]) + 0.02
    np.testing.assert_allclose(mesh("flipped").vertices[:, 1:] * [-1, -1], mesh("bowl").vertices[:, 1:], atol=1e-6)
    with pytest.raises(ValueError, match="y_anchors"):
        create_spoon("bad", z_depth=0.1, thickness=0.01, x_anchors=[0, 1], y_anchors=[0.1], z_anchors=[0, 0])


def test_join_obj_rejects_repeats_and_unknown_names():
    create_primitive(name="a", primitive_type="cube")
    with pytest.raises(ValueError, match="twice"):
        join_obj("j", ["a", "a"])
    with pytest.raises(KeyError, match="missing"):
        join_obj("j", ["a", "missing"])
    with pytest.raises(ValueError, match="seq_name"):
        join_obj("j", [])
