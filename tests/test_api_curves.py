"""Profile-less curves and sections, and the geometry math helpers, run in-process on real bpy."""

from __future__ import annotations

import math

import numpy as np
import pytest

bpy = pytest.importorskip("bpy")

from shape_api.bpy_lib import (  # noqa: E402
    arc2bezier,
    calculate_angle,
    create_arc_by_3Dpoints,
    create_arc_points,
    create_circle,
    create_curve,
    create_oval,
    create_polygon,
    create_quad,
    create_rectangle,
    create_spiral,
    create_square,
    create_star,
    create_wave,
    find_circle,
    get_bezier_points_by_angles,
)
from shape_api.bpy_lib.splines import parse_knots  # noqa: E402

pytestmark = pytest.mark.usefixtures("blender_scene")
HANDLE = 4 / 3 * math.tan(math.pi / 8)


def knots(name: str) -> np.ndarray:
    """World positions of the knots of the named curve's first spline."""
    bpy.context.view_layer.update()
    obj = bpy.data.objects[name]
    spline = obj.data.splines[0]
    points = spline.bezier_points if spline.type == "BEZIER" else spline.points
    return np.array([obj.matrix_world @ p.co.to_3d() for p in points])


def spline_of(name: str):
    return bpy.data.objects[name].data.splines[0]


def wire_points(name: str) -> np.ndarray:
    """World positions of the curve's evaluated (sampled) points."""
    obj = bpy.data.objects[name]
    depsgraph = bpy.context.evaluated_depsgraph_get()
    mesh = bpy.data.meshes.new_from_object(obj.evaluated_get(depsgraph))
    try:
        mesh.transform(obj.matrix_world)
        return np.array([v.co[:] for v in mesh.vertices])
    finally:
        bpy.data.meshes.remove(mesh)


def test_control_points_follow_the_handle_codes():
    pts = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0], [5, 0, 0], [6, 0, 0], [7, 0, 0]]
    ks = parse_knots("t", pts, [0, 3, 3, 1, 1, 3, 3, 0])
    # 8 points, 4 knots laid out K H | H K | K H | H K.
    assert [k.co[0] for k in ks] == [0, 3, 4, 7]
    assert ks[0].right[0] == 1 and ks[1].left[0] == 2 and ks[2].right[0] == 5 and ks[3].left[0] == 6
    assert [(k.left_type, k.right_type) for k in ks] == [("AUTO", "FREE"), ("FREE", "VECTOR"),
                                                         ("VECTOR", "FREE"), ("FREE", "AUTO")]
    assert parse_knots("t", [[0, 0], [1, 1]], [1.0, 1.0, 2.0, 2.0])[1].co.tolist() == [1, 1, 0]
    with pytest.raises(AssertionError, match="control points"):
        parse_knots("t", pts, [0, 0] * 4)
    with pytest.raises(ValueError, match=r"handle_type\[1\]"):
        parse_knots("t", pts[:2], [0, 1.5, 0, 0])
    with pytest.raises(ValueError, match="points_radius"):
        parse_knots("t", pts[:2], [0] * 4, [1.0])


def test_free_handles_are_used_and_auto_handles_computed():
    create_curve("c", control_points=[[0, 0, 0], [0, 1, 0], [1, 1, 0], [2, 0, 0]], handle_type=[0, 3, 0, 0, 0, 0])
    first, second, _ = spline_of("c").bezier_points
    assert tuple(first.handle_right) == pytest.approx((0, 1, 0))
    assert first.handle_right_type == "FREE" and second.handle_left_type == "AUTO"
    assert (second.handle_left - second.co).length > 0


def test_profile_less_curve_stays_a_curve_at_the_origin():
    pts = [[0, 0, 0], [1, 0, 0], [1, 2, 0]]
    info = create_curve("path", control_points=pts, handle_type=[1] * 6, points_radius=[1, 2, 3], closed=True)
    assert info["name"] == "path" and info["closed"] and info["center"] == "POINT"
    np.testing.assert_array_equal(info["points"], pts)
    obj = bpy.data.objects["path"]
    assert obj.type == "CURVE" and tuple(obj.location) == (0, 0, 0)
    assert spline_of("path").use_cyclic_u
    assert [p.radius for p in spline_of("path").bezier_points] == [1, 2, 3]
    # All VECTOR: each segment is one edge (3 sampled points for the closed triangle).
    assert len(wire_points("path")) == 3
    create_curve("smooth", control_points=pts)
    assert obj.data.resolution_u == 12 and len(wire_points("smooth")) == 2 * 12 + 1


def test_median_center_moves_origin_not_geometry():
    pts = [[0, 0, 0], [2, 0, 0], [2, 2, 0]]
    create_curve("m", control_points=pts, handle_type=[1] * 6, center="MEDIAN")
    obj = bpy.data.objects["m"]
    # VECTOR handles sit a third of the way to the neighbours (mirrored at the ends), so the median of
    # knots and handles is:
    handles = [[-2 / 3, 0, 0], [0, 0, 0], [2 / 3, 0, 0], [4 / 3, 0, 0], [2, 0, 0], [2, 2 / 3, 0], [2, 4 / 3, 0],
               [2, 2, 0], [2, 8 / 3, 0]]
    np.testing.assert_allclose(obj.location, np.mean(handles, axis=0), atol=1e-6)
    np.testing.assert_allclose(knots("m"), pts, atol=1e-6)
    with pytest.raises(ValueError, match="'center'"):
        create_curve("bad", control_points=pts, center="ORIGIN")


def test_batch_curves_share_or_split_options():
    infos = create_curve(["a", "b"], control_points=[[[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 1, 0], [0, 2, 1]]],
                         handle_type=[[1, 1, 1, 1], [0] * 6], closed=[False, True], center="MEDIAN")
    assert [i["name"] for i in infos] == ["a", "b"]
    assert not spline_of("a").use_cyclic_u and spline_of("b").use_cyclic_u
    assert spline_of("a").bezier_points[0].handle_left_type == "VECTOR"
    assert spline_of("b").bezier_points[0].handle_left_type == "AUTO"
    with pytest.raises(ValueError, match="control_points"):
        create_curve(["a2", "b2"], control_points=[[[0, 0, 0], [1, 0, 0]]])


def test_circle_profile_layout_and_resolution():
    info = create_circle("c", radius=2, location=[1, 0, 0], rotation=[1, 0, 0, 0], scale=[1, 1, 1])
    assert info == {"name": "c", "radius": 2, "center": "MEDIAN"}
    sp = spline_of("c")
    assert sp.use_cyclic_u and bpy.data.objects["c"].data.resolution_u == 8
    np.testing.assert_allclose(knots("c"), [[3, 0, 0], [1, 2, 0], [-1, 0, 0], [1, -2, 0]], atol=1e-6)
    first = sp.bezier_points[0]
    assert first.handle_left_type == "FREE"
    np.testing.assert_allclose(first.handle_right - first.co, [0, HANDLE * 2, 0], atol=1e-6)
    assert len(wire_points("c")) == 32


def test_circle_point_center_and_batches():
    create_circle("p", radius=0.5, center="POINT", location=[5, 5, 5], rotation=[0.7071, 0, 0, 0.7071])
    # The 180° knot lands on the origin; the (baked) 90° turn about Z puts the circle on +Y.
    pts = knots("p")
    assert np.min(np.linalg.norm(pts, axis=1)) == pytest.approx(0, abs=1e-6)
    np.testing.assert_allclose(pts.mean(axis=0), [0, 0.5, 0], atol=1e-4)
    info = create_circle(["a", "b"], radius=[0.1, 0.2], location=[[0, 0, 0], [1, 1, 1]])
    assert info["name"] == "b" and info["radius"] == 0.2
    assert tuple(bpy.data.objects["b"].location) == (1, 1, 1)
    assert np.max(np.linalg.norm(knots("a"), axis=1)) == pytest.approx(0.1)
    with pytest.raises(ValueError, match="'radius'"):
        create_circle(["x", "y"], radius=[0.1])


def test_bent_circle_is_a_mesh_ring():
    create_circle("ring", radius=1, bend_angle=0.5, location=[0, 0, 1])
    obj = bpy.data.objects["ring"]
    assert obj.type == "MESH" and len(obj.data.vertices) == 32 and len(obj.data.polygons) == 0
    flat = np.array([v.co[:] for v in obj.data.vertices])
    assert not np.allclose(np.linalg.norm(flat[:, :2], axis=1), 1.0, atol=1e-3)


def test_polygon_starts_at_plus_y_and_runs_clockwise():
    create_polygon("hex", sides=6, radius=1)
    pts = knots("hex")
    np.testing.assert_allclose(pts[0], [0, 1, 0], atol=1e-6)
    assert pts[1][0] > 0  # clockwise from +Y goes towards +X
    assert all(p.handle_left_type == "VECTOR" for p in spline_of("hex").bezier_points)
    with pytest.raises(ValueError, match="'sides'"):
        create_polygon("bad", sides=2)


def test_rectangle_corners_point_shift_and_turn():
    create_rectangle("r", width=2, length=1)
    np.testing.assert_allclose(knots("r"), [[-1, 0.5, 0], [1, 0.5, 0], [1, -0.5, 0], [-1, -0.5, 0]], atol=1e-6)
    assert spline_of("r").use_cyclic_u
    create_rectangle("rp", width=2, length=1, center="POINT", rotation_rad=0.5, closed=False)
    np.testing.assert_allclose(knots("rp")[0], [-1, 0, 0], atol=1e-6)  # (0, 1) turned 90°
    assert not spline_of("rp").use_cyclic_u
    create_rectangle("rb", width=2, length=1, bevel_width=0.2, bevel_segments=4)
    assert spline_of("rb").type == "POLY" and len(spline_of("rb").points) == 4 * 5
    create_square("s", length=0.5)
    np.testing.assert_allclose(np.ptp(knots("s"), axis=0), [0.5, 0.5, 0], atol=1e-6)


def test_oval_star_quad_wave():
    create_oval("o", 2, 0.5, rotation_rad=0.5)
    np.testing.assert_allclose(np.ptp(knots("o"), axis=0), [1, 4, 0], atol=1e-6)
    create_star("st", 1, 0.4, 5, edge="sharp")
    r = np.linalg.norm(knots("st"), axis=1)
    np.testing.assert_allclose(r, [1, 0.4] * 5, atol=1e-6)
    assert spline_of("st").bezier_points[0].handle_left_type == "VECTOR"
    quads = create_quad(["q1", "q2"], [[[0, 0, 0], [1, 0, 0], [1, 1, 0]], [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]])
    assert [q.name for q in quads] == ["q1", "q2"] and spline_of("q2").use_cyclic_u
    assert len(wire_points("q2")) == 4
    create_wave("w", frequency=1, altitude=0.1, segs=50, length=2)
    pts = knots("w")
    assert len(pts) == 50 and pts[0][0] == pytest.approx(-1) and pts[-1][0] == pytest.approx(1)
    assert np.max(np.abs(pts[:, 1])) <= 0.1 + 1e-9
    assert bpy.data.objects["w"].data.resolution_u == 24


def test_arc_through_three_points_runs_from_the_third():
    create_arc_by_3Dpoints("arc", control_points=[[1, 0, 0], [0, 1, 0], [-1, 0, 0]], points_radius=[1, 3])
    pts = knots("arc")
    # A half circle in two 90° pieces, from p3 to p1 through p2.
    np.testing.assert_allclose(pts, [[-1, 0, 0], [0, 1, 0], [1, 0, 0]], atol=1e-6)
    assert [p.radius for p in spline_of("arc").bezier_points] == pytest.approx([1, 2, 3])
    np.testing.assert_allclose(np.linalg.norm(wire_points("arc"), axis=1), 1, atol=3e-4)
    with pytest.raises(ValueError, match="^Three-point collinear$"):
        create_arc_by_3Dpoints("bad", control_points=[[0, 0, 0], [1, 1, 1], [2, 2, 2]])
    with pytest.raises(ValueError, match="^points can't form an arc$"):
        create_arc_by_3Dpoints("bad", control_points=[[0, 0, 0], [0, 0, 0], [1, 0, 0]])


def test_arc_points_returns_points_relative_to_start():
    start, mid, end = create_arc_points("ap", 1, 0, 90)
    assert start == [0, 0, 0]
    np.testing.assert_allclose(mid, [math.cos(math.pi / 4) - 1, math.sin(math.pi / 4), 0], atol=1e-6)
    np.testing.assert_allclose(end, [-1, 1, 0], atol=1e-6)
    assert len(spline_of("ap").bezier_points) == 5


@pytest.mark.parametrize("turns, count", [(1, 13), (5, 62), (6, 73)])
def test_spiral_knots(turns, count):
    create_spiral("s", dif_z=0.6, radius=0.5, turns=turns, location=[0, 0, 0], rotation=[1, 0, 0, 0])
    pts = knots("s")
    assert len(pts) == count
    np.testing.assert_allclose(pts[0], [0.5, 0, 0], atol=1e-6)
    np.testing.assert_allclose(np.diff(pts[:, 2]), 0.6 * turns / (12 * turns - 1), atol=1e-6)
    assert pts[1][1] > 0  # counter-clockwise
    assert bpy.data.objects["s"].data.resolution_u == 8


def test_spiral_direction_placement_and_turns_check():
    create_spiral("cw", turns=1, direction="CLOCKWISE", location=[1, 2, 3], rotation=[1, 0, 0, 0])
    pts = knots("cw")
    assert pts[1][1] < 2
    np.testing.assert_allclose(pts[0], [1.5, 2, 3], atol=1e-6)
    # The default all-zero rotation turns the helix upside down (180° about X).
    create_spiral("down", turns=1)
    assert knots("down")[-1][2] < 0
    with pytest.raises(ValueError, match="'turns'"):
        create_spiral("bad", turns=2.5)


def test_math_helpers():
    centre, radius, normal = find_circle([1, 0, 0], [0, 1, 0], [-1, 0, 0])
    np.testing.assert_allclose(centre, 0, atol=1e-12)
    assert radius == pytest.approx(1) and normal.tolist() == pytest.approx([0, 0, 1])
    assert calculate_angle([1, 0, 0], [0, -1, 0]) == pytest.approx(1.5 * math.pi)
    pieces = arc2bezier([1, 0, 0], [0, 0, 1], [-1, 0, 0])
    assert len(pieces) == 3
    left, co, right = pieces[1]
    np.testing.assert_allclose(co, [0, 0, 1], atol=1e-12)
    assert np.linalg.norm(right - co) == pytest.approx(HANDLE)
    knots3 = get_bezier_points_by_angles(2.0, [0.0, math.pi / 3])
    assert np.linalg.norm(knots3[0][2] - knots3[0][1]) == pytest.approx(4 / 3 * math.tan(math.pi / 12) * 2)
