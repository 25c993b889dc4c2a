"""Statement-by-statement conformance of bpy_lib with the interface spec (/work/shared/specs/meshcoder_api.md).

Each test quotes the spec statement it checks. Where bpy itself offers the operator the reference calls
(mesh primitives, Bridge Edge Loops, Set Origin), the check compares with that operator's real output.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

bpy = pytest.importorskip("bpy")

from bpy_mesh_helpers import mesh, names  # noqa: E402

import shape_api.bpy_lib as lib  # noqa: E402
from shape_api.bpy_lib import (  # noqa: E402
    add_curve_modifier_to_object,
    add_simple_deform_modifier,
    array_1d,
    bevel,
    bezier_rotation,
    boolean_operation,
    bridge_edge_loops,
    create_arc_by_3Dpoints,
    create_arc_points,
    create_circle,
    create_curve,
    create_polygon,
    create_primitive,
    create_quad,
    create_rectangle,
    create_spiral,
    create_wave,
    delete_all,
    delete_obj,
    fill_grid,
    get_faces,
    join_obj,
    solidify,
    subsurf,
    weld,
)
from shape_api.bpy_lib._ops import edit_mode  # noqa: E402
from shape_api.bpy_lib.sweep import volume_centre  # noqa: E402

pytestmark = pytest.mark.usefixtures("blender_scene")
HANDLE = 4 / 3 * math.tan(math.pi / 8)
LINE_Y = {"control_points": [[0, 0, 0], [0, 1, 0]], "handle_type": [1] * 4}


def obj(name: str):
    bpy.context.view_layer.update()
    return bpy.data.objects[name]


def world_verts(name: str) -> np.ndarray:
    o = obj(name)
    return np.array([(o.matrix_world @ v.co)[:] for v in o.data.vertices])


def knots(name: str) -> np.ndarray:
    o = obj(name)
    spline = o.data.splines[0]
    points = spline.bezier_points if spline.type == "BEZIER" else spline.points
    return np.array([(o.matrix_world @ p.co.to_3d())[:] for p in points])


def wire(name: str) -> np.ndarray:
    """Evaluated (meshed) points of a curve, in object coordinates."""
    o = obj(name)
    m = bpy.data.meshes.new_from_object(o.evaluated_get(bpy.context.evaluated_depsgraph_get()))
    try:
        return np.array([v.co[:] for v in m.vertices])
    finally:
        bpy.data.meshes.remove(m)


def n_verts(name: str) -> int:
    return len(bpy.data.objects[name].data.vertices)


def ngon_sizes(name: str) -> list[int]:
    return sorted(len(p.vertices) for p in bpy.data.objects[name].data.polygons if len(p.vertices) > 4)


def profile(name: str = "pc", radius: float = 0.1, **kw) -> None:
    create_circle(name, radius=radius, **kw)


def active_after(operator, **kw):
    operator(**kw)
    return bpy.context.view_layer.objects.active


# §1 Conventions ----------------------------------------------------------------------------------------------


def test_star_import_exports_the_harness_names():
    """'star-import must also export `bpy bmesh math np pi radians copy mathutils Vector Quaternion`,
    `USE_MINIMUM_FACE=True` and `AVERAGE_EDGE_LENGTH=None`.'"""
    ns: dict = {}
    exec("from shape_api.bpy_lib import *", ns)
    for key in "bpy bmesh math np pi radians copy mathutils Vector Quaternion get_faces delete_all".split():
        assert key in ns, key
    assert ns["USE_MINIMUM_FACE"] is True and ns["AVERAGE_EDGE_LENGTH"] is None
    assert ns["np"] is np and ns["pi"] == math.pi


@pytest.mark.parametrize("build", ["primitive", "revolve", "spiral"])
def test_all_zero_quaternion_is_a_half_turn_about_x(build):
    """'The all-zero quaternion, a default in several functions, acts as a 180° turn about X (m).'"""
    def make(name, rotation):
        if build == "primitive":
            create_primitive(name, "cone", rotation=rotation)
        elif build == "revolve":
            create_curve("p" + name, control_points=[[0.1, 0, 0], [0.2, 0.3, 0]])
            bezier_rotation(name, "p" + name, rotation=rotation)
        else:
            create_spiral(name, turns=1, rotation=rotation)
    make("zero", [0, 0, 0, 0])
    make("half", [0, 1, 0, 0])
    if build == "spiral":
        np.testing.assert_allclose(knots("zero"), knots("half"), atol=1e-6)
        assert knots("zero")[-1][2] < 0
    else:
        np.testing.assert_allclose(world_verts("zero"), world_verts("half"), atol=1e-6)


@pytest.mark.parametrize("case", ["rotation_rad", "euler", "deform", "bend_angle"])
def test_angles_in_units_of_pi(case):
    """'Units of π rad: `rotation_rad` (a turn about local Z), deform `angle`/`bend_angle`, and Euler
    `rotation_mode='XYZ'`.'"""
    if case == "rotation_rad":
        create_rectangle("r", width=2, length=1, rotation_rad=0.5)
        np.testing.assert_allclose(np.ptp(knots("r"), axis=0), [1, 2, 0], atol=1e-6)
    elif case == "euler":
        create_primitive("e", "cone", rotation=[0.5, 0, 0], rotation_mode="XYZ")
        create_primitive("q", "cone", rotation=[math.cos(math.pi / 4), math.sin(math.pi / 4), 0, 0])
        np.testing.assert_allclose(world_verts("e"), world_verts("q"), atol=1e-6)
    elif case == "deform":
        # A straight bar of length L bent by a full turn (angle=2) closes into a circle of circumference L.
        create_primitive("bar", "grid", x_subdivisions=64, y_subdivisions=1, scale=[1, 0.01, 1], apply=True)
        add_simple_deform_modifier("bar", "BEND", angle=2.0, axis="Z")
        v = world_verts("bar")
        assert np.ptp(v[:, 0]) == pytest.approx(2 / math.pi + 0.02, abs=2e-3)  # diameter plus the bar's width
    else:
        create_circle("ring", radius=1.0, bend_angle=1.0)
        flat = create_circle("flat", radius=1.0)
        assert flat["name"] == "flat" and obj("ring").type == "MESH"
        assert not np.allclose(np.ptp(world_verts("ring"), axis=0), [2, 2, 0], atol=1e-3)


def test_create_arc_points_uses_degrees():
    """'`create_arc_points` uses degrees.' / 'an arc from start to end angle (degrees, counter-clockwise),
    5 knots. Returns the start, middle and end points relative to the start.'"""
    start, mid, end = create_arc_points("a", 1.0, 0, 90)
    assert len(knots("a")) == 5
    np.testing.assert_allclose(start, [0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(mid, [math.cos(math.pi / 4) - 1, math.sin(math.pi / 4), 0], atol=1e-6)
    np.testing.assert_allclose(end, [-1, 1, 0], atol=1e-6)


def test_deform_frames_given_as_lists_use_the_last_entry():
    """'When the deform functions get a list of lists for `origin`/`rotation`, they use the last entry.'"""
    for name, origin in (("listed", [[5, 5, 5], [0.5, 0, 0]]), ("plain", [0.5, 0, 0])):
        create_primitive(name, "grid", x_subdivisions=16, y_subdivisions=1, apply=True)
        add_simple_deform_modifier(name, "TWIST", angle=0.5, origin=origin, rotation=[[0, 0, 0, 1], [1, 0, 0, 0]],
                                   axis="X")
    np.testing.assert_allclose(world_verts("listed"), world_verts("plain"), atol=1e-6)


PRIMITIVE_OPERATORS = {"cube": "primitive_cube_add", "cylinder": "primitive_cylinder_add",
                       "cone": "primitive_cone_add", "uv_sphere": "primitive_uv_sphere_add",
                       "torus": "primitive_torus_add", "grid": "primitive_grid_add"}


@pytest.mark.parametrize("kind", sorted(PRIMITIVE_OPERATORS))
def test_primitives_have_blender_default_sizes(kind):
    """'Primitives. Blender defaults apply, so `scale` is a half-extent: cube: edge 2; cylinder: r 1, height 2 on
    local Z, 32 sides, n-gon caps; cone: base at z=−1, apex at +1, 32 sides; uv_sphere: r 1, 32×16; torus: 1 /
    0.25, 48×12; grid: 2×2 in XY.' Checked against Blender's own Add Mesh operators."""
    ours = create_primitive("ours", kind)
    ref = active_after(getattr(bpy.ops.mesh, PRIMITIVE_OPERATORS[kind]))
    a = np.array([v.co[:] for v in ours.data.vertices])
    b = np.array([v.co[:] for v in ref.data.vertices])
    assert len(a) == len(b)
    from scipy.spatial import cKDTree

    assert cKDTree(b).query(a)[0].max() < 1e-6
    assert sorted(len(p.vertices) for p in ours.data.polygons) == sorted(len(p.vertices) for p in ref.data.polygons)
    if kind == "cone":
        assert sum(1 for v in a if v[2] < 0) == 32 and a[:, 2].max() == pytest.approx(1)


def test_grid_subdivisions_are_cuts():
    """'For grid, subdivisions are cuts, giving n+1 vertices per side (m).'"""
    create_primitive("g", "grid", x_subdivisions=3, y_subdivisions=5)
    v = world_verts("g")
    assert len(np.unique(v[:, 0].round(6))) == 4 and len(np.unique(v[:, 1].round(6))) == 6


def test_primitive_transform_stays_live_unless_applied():
    """'create_primitive keeps location/rotation/scale on the object over a unit mesh (unless `apply=True`)' /
    'A primitive's origin is at `location`.' / '`apply=True` bakes everything'."""
    live = create_primitive("live", "cube", location=[1, 2, 3], scale=[0.1, 0.2, 0.3], rotation=[0.9, 0.1, 0.2, 0.3])
    assert tuple(live.location) == pytest.approx((1, 2, 3)) and tuple(live.scale) == pytest.approx((0.1, 0.2, 0.3))
    assert np.abs([v.co[:] for v in live.data.vertices]).max() == pytest.approx(1)
    baked = create_primitive("baked", "cube", location=[1, 2, 3], scale=[0.1, 0.2, 0.3],
                             rotation=[0.9, 0.1, 0.2, 0.3], apply=True)
    assert tuple(baked.location) == (0, 0, 0) and tuple(baked.scale) == (1, 1, 1)
    np.testing.assert_allclose(world_verts("baked"), world_verts("live"), atol=1e-6)


def test_matrix_rotation_mode_keeps_the_scale():
    """'MATRIX takes 9 row-major values as a local rotation, with the scale kept.'"""
    o = create_primitive("m", "cube", scale=[0.5, 1, 2], rotation=[0, -1, 0, 1, 0, 0, 0, 0, 1], rotation_mode="MATRIX")
    assert tuple(o.scale) == pytest.approx((0.5, 1, 2))
    np.testing.assert_allclose(np.ptp(world_verts("m"), axis=0), [2, 1, 4], atol=1e-6)  # x/y extents swapped


def test_duplicate_names_get_a_suffix_and_lookups_find_the_old_object():
    """'A duplicate becomes `name.001`, and lookups then find the old object.'"""
    profile("dup", radius=1.0)
    profile("dup", radius=0.01)
    assert {"dup", "dup.001"} <= names()
    create_curve("tube", "dup", **LINE_Y)
    assert np.ptp(world_verts("tube")[:, 0]) == pytest.approx(2, abs=1e-6)  # swept the radius-1 circle
    assert "dup" not in names() and "dup.001" in names()


@pytest.mark.parametrize("call", [
    lambda: create_curve("t", "missing", **LINE_Y),
    lambda: bevel("missing", 0.1),
    lambda: boolean_operation("missing", "missing2"),
    lambda: join_obj("j", ["missing"]),
    lambda: bridge_edge_loops("b", ["missing", "missing2"]),
    lambda: fill_grid("missing"),
    lambda: add_simple_deform_modifier("missing"),
])
def test_unknown_names_raise_key_error(call):
    """'An unknown name raises KeyError.'"""
    with pytest.raises(KeyError, match="missing"):
        call()


@pytest.mark.parametrize("case", ["sweep", "bridge", "boolean", "curve_modifier", "deform", "array_rotate"])
def test_helper_objects_are_deleted(case):
    """'Sweep profiles, bridge loops, the boolean operand, the curve-modifier curve and temporary empties are all
    deleted after use.'"""
    if case == "sweep":
        profile()
        create_curve("out", "pc", **LINE_Y)
    elif case == "bridge":
        create_circle(["l1", "l2"], location=[[0, 0, 0], [0, 0, 1]])
        bridge_edge_loops("out", ["l1", "l2"])
    elif case == "boolean":
        create_primitive("out", "cube")
        create_primitive("cutter", "cube", location=[1, 1, 1])
        boolean_operation("out", "cutter", "DIFFERENCE")
    elif case == "curve_modifier":
        create_primitive("out", "grid", apply=True)
        create_curve("path", control_points=[[0, 0, 0], [1, 1, 0], [2, 0, 0]])
        add_curve_modifier_to_object("out", "path")
    elif case == "deform":
        create_primitive("out", "cube")
        add_simple_deform_modifier("out", "TWIST", angle=0.25)
    else:
        create_primitive("out", "cube", location=[1, 0, 0])
        lib.array_rotate("out", count=4, rotation_angle=0.5)
    assert names() == {"out"}
    assert len(bpy.data.curves) == 0


def test_profile_less_curves_stay_curves_and_are_skipped_by_get_faces():
    """'Curves made without a profile remain CURVE objects and are ignored at export.' / get_faces: 'curves and
    empties are skipped'; 'It returns torch `(verts float32 [V,3], faces int64 [F,3])`'."""
    import torch

    create_curve("c", control_points=[[0, 0, 0], [1, 0, 0]])
    create_primitive("cube", "cube", location=[2, 0, 0])
    assert obj("c").type == "CURVE"
    verts, faces = get_faces()
    assert verts.dtype == torch.float32 and faces.dtype == torch.int64
    assert tuple(verts.shape) == (8, 3) and tuple(faces.shape) == (12, 3)
    assert float(verts[:, 0].min()) == pytest.approx(1)


def test_bevel_widths_are_local_units_of_the_unscaled_primitive():
    """'local-unit widths act on the unscaled primitive. Example: bevel 0.15 on a cube scaled [.2,.2,.01] is 0.15
    of the 2-unit cube'."""
    create_primitive("top", "cube", scale=[0.2, 0.2, 0.01])
    bevel("top", 0.15, 2)
    local = np.array([v.co[:] for v in obj("top").data.vertices])
    top = local[np.isclose(local[:, 2], 1)]
    assert np.abs(top[:, 0]).max() == pytest.approx(0.85, abs=1e-6)


@pytest.mark.parametrize("offset, inner, outer", [(-1, 0.0, 0.1), (1, -0.1, 0.0)])
def test_solidify_bakes_rotation_and_scale_so_thickness_is_world(offset, inner, outer):
    """'`solidify` bakes rotation+scale first, so its thickness is in world units.' / '`offset` −1 grows against
    the normals, +1 along them.'"""
    create_primitive("g", "grid", x_subdivisions=1, y_subdivisions=1, scale=[3, 3, 3], location=[0, 0, 1],
                     rotation=[0, 1, 0, 0])  # flipped: the face normal points down
    solidify("g", thickness=0.1, offset=offset)
    z = world_verts("g")[:, 2] - 1
    assert (z.min(), z.max()) == pytest.approx((inner, outer), abs=1e-6)
    assert tuple(obj("g").location) == pytest.approx((0, 0, 1))


def test_meshed_sweeps_put_the_origin_at_the_volume_centre():
    """'Meshed sweeps move the origin to the volume centre without moving geometry' (checked against Blender's
    Set Origin > Origin to Center of Mass (Volume))."""
    profile()
    sweep = create_curve("s", "pc", control_points=[[0, 0, 0], [0, 1, 0], [1, 1, 0.3]], volumn_origin=False)
    before = world_verts("s")
    profile()
    moved = create_curve("v", "pc", control_points=[[0, 0, 0], [0, 1, 0], [1, 1, 0.3]])
    np.testing.assert_allclose(world_verts("v"), before, atol=1e-6)
    for o in list(bpy.context.view_layer.objects):
        o.select_set(o is sweep)
    bpy.context.view_layer.objects.active = sweep
    bpy.ops.object.origin_set(type="ORIGIN_CENTER_OF_VOLUME")
    bpy.context.view_layer.update()
    np.testing.assert_allclose(moved.location, sweep.location, atol=1e-5)


def test_rectangle_frames_keep_location_as_origin():
    """'create_rectangle keeps `location`' / 'With p: a frame path at `location`/`rotation` (both required);
    pipeline `B S C K T!`; origin kept.'"""
    profile(radius=0.05)
    o = create_rectangle("frame", "pc", width=2, length=1, location=[0.3, 0.2, 0.1], rotation=[1, 0, 0, 0])
    assert tuple(o.location) == pytest.approx((0.3, 0.2, 0.1))
    v = world_verts("frame")
    assert len(v) == 2 * 4 * 32  # T! at thickness 0: a coincident double shell
    np.testing.assert_allclose((v.min(0) + v.max(0)) / 2, [0.3, 0.2, 0.1], atol=1e-6)
    profile(radius=0.05)
    with pytest.raises(ValueError, match="location"):
        create_rectangle("frame2", "pc", width=2, length=1)


def test_profile_less_curves_sit_at_the_world_origin_and_median_moves_the_origin_only():
    """'A curve made without a profile sits at the world origin, with data = the given points ('POINT'). 'MEDIAN'
    moves the origin to the mean of knots and handles (m); geometry stays put.'"""
    pts = [[0, 0, 0], [1, 0, 0], [1, 1, 0]]
    create_curve("p", control_points=pts, handle_type=[1] * 6)
    assert tuple(obj("p").location) == (0, 0, 0)
    np.testing.assert_allclose([bp.co[:] for bp in obj("p").data.splines[0].bezier_points], pts, atol=1e-7)
    create_curve("m", control_points=pts, handle_type=[1] * 6, center="MEDIAN")
    bp = obj("m").data.splines[0].bezier_points
    controls = np.array([[b.handle_left[:], b.co[:], b.handle_right[:]] for b in bp]).reshape(-1, 3)
    np.testing.assert_allclose(obj("m").location, controls.mean(0) + obj("m").location, atol=1e-6)
    np.testing.assert_allclose(controls.mean(0), 0, atol=1e-6)
    np.testing.assert_allclose(knots("m"), pts, atol=1e-6)


def test_sweeps_read_the_profile_data_times_its_xy_scale():
    """'A sweep reads its profile in data coordinates, times the profile object's X/Y scale; the profile object's
    location and rotation are ignored (m).'"""
    create_circle("pc", radius=0.1, location=[5, 5, 5], rotation=[0.9, 0.3, 0.2, 0.1], scale=[2, 1, 7])
    create_curve("s", "pc", **LINE_Y)
    v = world_verts("s")
    np.testing.assert_allclose([v[:, 0].min(), v[:, 0].max(), v[:, 2].min(), v[:, 2].max()],
                               [-0.2, 0.2, -0.1, 0.1], atol=1e-6)


def test_median_centres_the_profile_and_point_puts_its_origin_on_the_path():
    """'So 'MEDIAN' centres the profile on the path, and 'POINT' puts the profile's (0,0) on the path.' /
    'a path along +Y gives X→+X, Y→+Z'."""
    create_rectangle("med", width=0.2, length=0.1)
    create_curve("a", "med", **LINE_Y)
    create_rectangle("pt", width=0.2, length=0.1, center="POINT")
    create_curve("b", "pt", **LINE_Y)
    for name, lo, hi in (("a", [-0.1, 0, -0.05], [0.1, 1, 0.05]), ("b", [0, 0, 0], [0.2, 1, 0.1])):
        v = world_verts(name)
        np.testing.assert_allclose([v.min(0), v.max(0)], [lo, hi], atol=1e-6)


def test_circle_paths_map_profile_x_outward_and_y_up():
    """'a circle path gives X→outward, Y→+Z.'"""
    create_rectangle("pt", width=0.2, length=0.1, center="POINT")
    create_circle("ring", profile_name="pt", radius=1)
    v = world_verts("ring")
    r = np.hypot(v[:, 0], v[:, 1])
    # (A 4-knot Bezier circle strays from the true circle by up to 2.7e-4 of its radius.)
    assert (r.min(), r.max(), v[:, 2].min(), v[:, 2].max()) == pytest.approx((1, 1.2, 0, 0.1), abs=5e-4)


# Resolutions -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("resolution, rings", [(24, 49), (0, 25), (None, 25), (5, 11)])
def test_create_curve_resolution_defaults_to_24_and_falsy_means_12(resolution, rings):
    """'create_curve: `resolution` (24; 12 if falsy)'."""
    profile()
    kw = {} if resolution == 24 else {"resolution": resolution}
    create_curve("s", "pc", control_points=[[0, 0, 0], [0, 1, 0], [1, 1, 0]], **kw)
    assert n_verts("s") == rings * 32


def test_section_resolutions():
    """'profile-less circle: 8; circle/polygon path: 24; rectangle/arc: 12' and `USE_MINIMUM_FACE` makes the
    `resolution` argument of create_circle a no-op."""
    create_circle("c", radius=1, resolution=128)
    assert len(wire("c")) == 4 * 8
    create_arc_by_3Dpoints("arc", control_points=[[1, 0, 0], [0, 1, 0], [-1, 0, 0]])
    assert obj("arc").data.resolution_u == 12 and len(wire("arc")) == 2 * 12 + 1
    assert create_rectangle("r").data.resolution_u == 12
    create_rectangle("pr", width=0.01, length=0.01)
    create_circle("ring", profile_name="pr", radius=1)
    assert n_verts("ring") == 2 * 4 * 24 * 4
    create_rectangle("pr", width=0.01, length=0.01)
    create_polygon("hex", sides=6, profile_name="pr", radius=1)
    assert n_verts("hex") == 2 * 6 * 4  # VECTOR corners: one edge per side whatever the resolution


def test_primitive_resolution_is_a_no_op_with_minimum_faces():
    """'`USE_MINIMUM_FACE` makes the `resolution` arguments of create_primitive and create_circle no-ops'."""
    create_primitive("c", "cylinder", resolution=7)
    assert n_verts("c") == 64


def test_spiral_and_revolve_resolutions():
    """'spiral: `resolution` (8)'; 'bezier_rotation: 4·resolution angular steps'."""
    assert create_spiral("s", turns=1).data.resolution_u == 8
    assert create_spiral("s3", turns=1, resolution=3).data.resolution_u == 3
    create_curve("p", control_points=[[0.1, 0, 0], [0.2, 0.1, 0], [0.15, 0.3, 0]])
    bezier_rotation("rev", "p", resolution=6)
    assert n_verts("rev") == 2 * (2 * 12 + 1) * 4 * 6  # profile at 12, T! doubles


def test_vector_segments_are_single_edges():
    """'A segment whose two inner handles are VECTOR is a single edge (m).'"""
    create_curve("c", control_points=[[0, 0, 0], [1, 0, 0], [1, 1, 0], [2, 2, 0]], handle_type=[1, 1, 1, 1, 1, 0, 0, 0])
    assert len(wire("c")) == 1 + 1 + 1 + 12  # two VECTOR-VECTOR segments, then one sampled at 12
    profile()
    create_curve("s", "pc", control_points=[[0, 0, 0], [1, 0, 0], [1, 1, 0]], handle_type=[1] * 6)
    assert n_verts("s") == 3 * 32


# Weld, normals, errors ---------------------------------------------------------------------------------------


def test_create_curve_sweeps_weld_at_1e5_as_the_last_step():
    """'Weld (mode ALL): create_curve and create_spiral sweeps at 1e-5, as the last step'."""
    profile()
    create_curve("cone", "pc", points_radius=[1, 0], **LINE_Y)  # the end ring collapses onto one vertex
    assert n_verts("cone") == 32 + 1
    profile()
    create_curve("kept", "pc", points_radius=[1, 1e-2], **LINE_Y)
    assert n_verts("kept") == 64


def test_fill_grid_welds_at_1e4_so_coincident_ends_close():
    """'fill_grid conversion at 1e-4' / 'a curve with coincident ends becomes closed'."""
    pts = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [5e-5, 0, 0]]
    create_curve("g", control_points=pts, handle_type=[1] * 10)
    fill_grid("g")
    assert n_verts("g") == 4 and len(obj("g").data.polygons) == 1


def test_weld_defaults_to_1e3_and_join_welds_only_when_asked():
    """'`weld()` defaults to 1e-3; join_obj only if `weld_threshold` is given.'"""
    for name, gap in (("a", 0.0), ("b", 5e-4)):
        create_primitive(name, "grid", x_subdivisions=1, y_subdivisions=1, location=[2 + gap, 0, 0], apply=True)
    create_primitive("c", "grid", x_subdivisions=1, y_subdivisions=1, apply=True)
    join_obj("ab", ["a", "b"])
    assert n_verts("ab") == 8
    weld("ab")
    assert n_verts("ab") == 4
    create_primitive("d", "grid", x_subdivisions=1, y_subdivisions=1, location=[2, 0, 0], apply=True)
    join_obj("cd", ["c", "d"], weld_threshold=1e-3)
    assert n_verts("cd") == 6


def test_flip_normals_points_the_normals_inward():
    """'**N** below means: recalculate normals consistently outward, or inward when `flip_normals`.'"""
    for name, flip in (("out", False), ("in", True)):
        profile()
        create_curve(name, "pc", fill_caps="both", flip_normals=flip, **LINE_Y)
    assert mesh("out").volume > 0 > mesh("in").volume


def test_error_types():
    """'An unknown `primitive_type` raises UnboundLocalError. A handle/point mismatch raises AssertionError or
    IndexError. A sweep with `thickness=None` ... treat None as 0.'"""
    with pytest.raises(UnboundLocalError, match="prism"):
        create_primitive("x", "prism")
    with pytest.raises((AssertionError, IndexError)):
        create_curve("x", control_points=[[0, 0, 0], [1, 0, 0]], handle_type=[3, 0, 0, 0])
    profile()
    create_curve("t", "pc", thickness=None, **LINE_Y)
    assert n_verts("t") == 64


@pytest.mark.parametrize("points, message", [
    ([[0, 0, 0], [0, 0, 0], [1, 0, 0]], "points can't form an arc"),
    ([[0, 0, 0], [1, 0, 0], [2, 0, 0]], "Three-point collinear"),
])
def test_degenerate_arcs_raise_the_two_tolerated_messages(points, message):
    """'Degenerate arcs raise ValueError with exactly `"points can't form an arc"` or `"Three-point collinear"`.'"""
    with pytest.raises(ValueError) as info:
        create_arc_by_3Dpoints("a", control_points=points)
    assert str(info.value) == message


# §2.1 Curves and sweeps ------------------------------------------------------------------------------------


def test_handle_codes_and_control_point_layout():
    """'`handle_type` holds two codes per knot, left then right: 0 AUTO, 1 VECTOR, 2 ALIGNED, 3 FREE.
    Integer-valued floats are accepted.' / 'Example: `[0,3, 3,1, 1,3, 3,0]` with 8 points gives 4 knots laid
    out as K H | H K | K H | H K.'"""
    pts = [[0, 0, 0], [0, 3, 0], [3, 1, 0], [1, 1, 0], [1, 3, 0], [3, 0, 0], [2, 0, 0], [4, 0, 0]]
    create_curve("c", control_points=pts, handle_type=[0.0, 3, 3, 1, 1, 3, 3, 2.0])
    bp = obj("c").data.splines[0].bezier_points
    assert [tuple(b.co) for b in bp] == [(0, 0, 0), (1, 1, 0), (1, 3, 0), (4, 0, 0)]
    assert [(b.handle_left_type, b.handle_right_type) for b in bp] == [
        ("AUTO", "FREE"), ("FREE", "VECTOR"), ("VECTOR", "FREE"), ("FREE", "ALIGNED")]
    assert tuple(bp[0].handle_right) == (0, 3, 0) and tuple(bp[1].handle_left) == (3, 1, 0)
    assert tuple(bp[2].handle_right) == (3, 0, 0) and tuple(bp[3].handle_left) == (2, 0, 0)


def test_create_curve_forms():
    """'Single, no p: returns `{name, points (raw array), handle_type, closed, center}`.' / 'Batch: a list of names
    with p=None and `control_points` per curve. `points_radius`, `handle_type`, `closed` and `center` are shared
    (flat list, bool or str) or per curve.'"""
    out = create_curve("one", control_points=[[0, 0, 0], [1, 0, 0]], handle_type=[1] * 4)
    assert set(out) == {"name", "points", "handle_type", "closed", "center"}
    assert isinstance(out["points"], np.ndarray) and out["name"] == "one"
    outs = create_curve(["a", "b"], control_points=[[[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [1, 0, 0], [1, 1, 0]]],
                        handle_type=[[1] * 4, [0] * 6], closed=[False, True], center="MEDIAN",
                        points_radius=[[1, 2], [1, 2, 3]])
    assert [o["name"] for o in outs] == ["a", "b"]
    assert not obj("a").data.splines[0].use_cyclic_u and obj("b").data.splines[0].use_cyclic_u
    assert obj("a").data.splines[0].bezier_points[0].handle_left_type == "VECTOR"
    assert obj("b").data.splines[0].bezier_points[2].radius == pytest.approx(3)
    assert tuple(obj("a").location) == pytest.approx((0.5, 0, 0))
    create_curve(["s1", "s2"], control_points=[[[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 1, 0]]],
                 handle_type=[1, 1, 1, 1], closed=True)
    assert all(obj(n).data.splines[0].use_cyclic_u for n in ("s1", "s2"))


@pytest.mark.parametrize("caps", ["start", "end"])
def test_start_and_end_caps_close_one_ring_even_when_both_ends_share_a_plane(caps):
    """'**K**: 'start'/'end' cap the first or last ring with one n-gon.' A U-shaped path puts both end rings in one
    plane; only the named one is capped."""
    profile(radius=0.05)
    o = create_curve("u", "pc", control_points=[[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]], handle_type=[1] * 8,
                     fill_caps=caps)
    big = [p for p in o.data.polygons if len(p.vertices) > 4]
    assert len(big) == 1
    bpy.context.view_layer.update()
    assert (o.matrix_world @ big[0].center).x == pytest.approx(0 if caps == "start" else 1, abs=1e-6)
    create_curve("chain", control_points=[[-0.1, 0, 0], [0, 0.1, 0], [0.1, 0, 0]])
    o = create_curve("sheet", "chain", control_points=[[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]],
                     handle_type=[1] * 8, fill_caps=caps)
    assert len([p for p in o.data.polygons if len(p.vertices) > 4]) == 1


def test_both_caps_use_blender_end_caps():
    """''both' uses Blender's end caps and needs a closed profile.'"""
    profile()
    create_curve("t", "pc", fill_caps="both", **LINE_Y)
    assert mesh("t").is_watertight or len(mesh("t").faces) > 64
    assert mesh("t").volume == pytest.approx(32 * 0.5 * 0.01 * math.sin(2 * math.pi / 32), rel=0.03)


@pytest.mark.parametrize("build, doubled", [("curve", False), ("circle", True), ("curve_thick", True),
                                            ("arc", False)])
def test_t_solidifies_above_1e10_and_t_bang_always(build, doubled):
    """'**T**: solidify if thickness > 1e-10; **T!** solidifies always. T! at 0 gives a coincident double shell
    (m)' (create_curve and create_arc_by_3Dpoints have T, create_circle with p has T!)."""
    profile(radius=0.01)
    if build == "circle":
        create_circle("s", profile_name="pc", radius=1, thickness=0.0)
        single = 4 * 24 * 32
    elif build == "arc":
        create_arc_by_3Dpoints("s", "pc", control_points=[[1, 0, 0], [0, 1, 0], [-1, 0, 0]], thickness=0.0)
        single = (2 * 12 + 1) * 32
    else:
        create_curve("s", "pc", thickness=0.001 if build == "curve_thick" else 1e-11, **LINE_Y)
        single = 64
    assert n_verts("s") == (2 if doubled else 1) * single


def test_profile_less_circle_knots():
    """'A 4-knot circle in local XY, with knots at 0/90/180/270° counter-clockwise from +X and FREE tangent
    handles of length (4/3)·tan(π/8)·r.'"""
    create_circle("c", radius=2.0)
    bp = obj("c").data.splines[0].bezier_points
    np.testing.assert_allclose([b.co[:] for b in bp], [[2, 0, 0], [0, 2, 0], [-2, 0, 0], [0, -2, 0]], atol=1e-6)
    assert all(b.handle_left_type == b.handle_right_type == "FREE" for b in bp)
    np.testing.assert_allclose(bp[0].handle_right[:], [2, 2 * HANDLE, 0], atol=1e-6)
    np.testing.assert_allclose(bp[1].handle_right[:], [-2 * HANDLE, 2, 0], atol=1e-6)


def test_profile_less_circle_batches_broadcast_scalars():
    """'create_circle, profile-less (batchable; scalars broadcast)' / 'The object gets `location[i]`, `rotation[i]`
    and `scale[i]`.' / 'Returns `{name, radius, center}` of the last entry.'"""
    out = create_circle(["a", "b", "c"], radius=[0.1, 0.2, 0.3], location=[[0, 0, 0], [0, 1, 0], [0, 2, 0]],
                        scale=[1, 2, 1], rotation=[0.5, 0.5, 0.5, 0.5])
    assert out == {"name": "c", "radius": 0.3, "center": "MEDIAN"}
    assert [tuple(obj(n).location) for n in "abc"] == [(0, 0, 0), (0, 1, 0), (0, 2, 0)]
    assert all(tuple(obj(n).scale) == (1, 2, 1) for n in "abc")
    assert all(tuple(obj(n).rotation_quaternion) == pytest.approx((0.5, 0.5, 0.5, 0.5)) for n in "abc")


def test_point_circles_bake_the_rotation_and_put_the_180_knot_on_the_origin():
    """''POINT' bakes the rotation and shifts the data +r in X, putting the 180° knot on the origin (location
    ignored).'"""
    create_circle("p", radius=0.5, center="POINT", location=[3, 3, 3], rotation=[math.sqrt(0.5), 0, 0, math.sqrt(0.5)])
    assert tuple(obj("p").location) == (0, 0, 0) and tuple(obj("p").rotation_quaternion) == (1, 0, 0, 0)
    np.testing.assert_allclose(knots("p"), [[0, 1, 0], [-0.5, 0.5, 0], [0, 0, 0], [0.5, 0.5, 0]], atol=1e-6)


def test_bend_angle_makes_a_bent_mesh_ring_at_location():
    """'`bend_angle≠0` makes a mesh ring bent with BEND about Z by bend_angle·π, at `location`.'"""
    create_circle("ring", radius=0.5, bend_angle=0.5, location=[1, 0, 0])
    o = obj("ring")
    assert o.type == "MESH" and len(o.data.vertices) == 32 and len(o.data.polygons) == 0
    assert tuple(o.location) == (1, 0, 0)
    create_primitive("ref", "grid", x_subdivisions=1, y_subdivisions=1)  # keeps the scene non-empty
    local = np.array([v.co[:] for v in o.data.vertices])
    # BEND about Z keeps the ring in its plane but curls it: it is no longer a circle about the origin.
    np.testing.assert_allclose(local[:, 2], 0, atol=1e-6)
    assert np.ptp(np.linalg.norm(local, axis=1)) > 0.05


def test_polygon_first_corner_on_plus_y_then_clockwise():
    """'**create_polygon** is the same with `sides` VECTOR corners, the first at (0,r) and the rest clockwise'."""
    create_polygon("p", sides=4, radius=2)
    np.testing.assert_allclose(knots("p"), [[0, 2, 0], [2, 0, 0], [0, -2, 0], [-2, 0, 0]], atol=1e-6)
    assert {b.handle_left_type for b in obj("p").data.splines[0].bezier_points} == {"VECTOR"}


def test_rectangle_corners_point_shift_then_turn():
    """'No p: a centred width(X)×length(Y) rectangle with VECTOR corners from (−w/2,+l/2) running clockwise;
    cyclic if `closed`. 'POINT' shifts it by (+w/2,+l/2); it is then turned by rotation_rad·π and baked.'"""
    create_rectangle("r", width=2, length=1)
    np.testing.assert_allclose(knots("r"), [[-1, 0.5, 0], [1, 0.5, 0], [1, -0.5, 0], [-1, -0.5, 0]], atol=1e-6)
    assert obj("r").data.splines[0].use_cyclic_u
    create_rectangle("p", width=2, length=1, center="POINT", rotation_rad=0.5, closed=False)
    np.testing.assert_allclose(knots("p"), [[-1, 0, 0], [-1, 2, 0], [0, 2, 0], [0, 0, 0]], atol=1e-6)
    assert not obj("p").data.splines[0].use_cyclic_u and tuple(obj("p").rotation_euler) == (0, 0, 0)


def test_arc_runs_from_p3_to_p1_with_interpolated_radii():
    """'The reference spline runs p3→p1, so radius[0] and 'start' belong to p3.' / 'split into ≤90° cubic pieces
    with handles (4/3)·tan(θ/4)·r' / 'Build the arc through p2.'"""
    create_arc_by_3Dpoints("a", control_points=[[1, 0, 0], [0, 1, 0], [-1, 0, 0]], points_radius=[0.5, 2.0])
    bp = obj("a").data.splines[0].bezier_points
    np.testing.assert_allclose([b.co[:] for b in bp], [[-1, 0, 0], [0, 1, 0], [1, 0, 0]], atol=1e-6)
    assert [b.radius for b in bp] == pytest.approx([0.5, 1.25, 2.0])
    assert np.linalg.norm(np.array(bp[0].handle_right) - bp[0].co) == pytest.approx(HANDLE)
    create_arc_by_3Dpoints("b", control_points=[[1, 0, 0], [0, -1, 0], [-1, 0, 0]])
    assert knots("b")[1][1] == pytest.approx(-1)  # through p2, not the complement
    create_circle("pc", radius=0.05)
    o = create_arc_by_3Dpoints("s", "pc", control_points=[[1, 0, 0], [0, 1, 0], [-1, 0, 0]], fill_caps="start")
    cap = next(p for p in o.data.polygons if len(p.vertices) > 4)
    bpy.context.view_layer.update()
    assert (o.matrix_world @ cap.center).x == pytest.approx(-1, abs=1e-6)


@pytest.mark.parametrize("turns, count", [(1, 13), (2, 26), (5, 62), (6, 73), (24, 289), (25, 302), (51, 614),
                                          (52, 625)])
def test_spiral_knot_counts_follow_the_add_on_quirk(turns, count):
    """'A helix about local +Z from (radius,0,0), with 12 `handle_type` knots per turn, rising
    dif_z·turns/(12·turns−1) per knot' / 'Quirk: turns 2–5 get one extra knot (turns=5 gives 62).' The quirk is
    the add-on's floating-point loop, which gives the extra knot again for 25-51 turns."""
    create_spiral("s", dif_z=0.6, radius=0.5, turns=turns, rotation=[1, 0, 0, 0])
    pts = knots("s")
    assert len(pts) == count
    np.testing.assert_allclose(pts[0], [0.5, 0, 0], atol=1e-6)
    np.testing.assert_allclose(np.diff(pts[:, 2]), 0.6 * turns / (12 * turns - 1), atol=1e-5)  # float32 knots
    np.testing.assert_allclose(pts[12][:2], [0.5, 0], atol=1e-5)


def test_spiral_direction_and_placement():
    """'wound in `direction`' / 'Then `rotation` and `location` are set and baked. A swept spiral therefore has its
    volume centroid at `location`; without p, the axis base is there (or the median, with 'MEDIAN').'"""
    create_spiral("ccw", turns=1, rotation=[1, 0, 0, 0], location=[1, 2, 3])
    create_spiral("cw", turns=1, rotation=[1, 0, 0, 0], direction="CLOCKWISE")
    assert knots("ccw")[1][1] > 2 and knots("cw")[1][1] < 0
    np.testing.assert_allclose(knots("ccw")[0], [1.5, 2, 3], atol=1e-6)
    create_spiral("m", turns=2, center="MEDIAN", rotation=[1, 0, 0, 0], location=[1, 1, 1])
    bp = obj("m").data.splines[0].bezier_points
    controls = np.array([[b.handle_left[:], b.co[:], b.handle_right[:]] for b in bp]).reshape(-1, 3)
    np.testing.assert_allclose(controls.mean(0), [1, 1, 1], atol=1e-6)
    profile(radius=0.01)
    o = create_spiral("swept", "pc", dif_z=0.1, radius=0.2, turns=3, location=[0.1, 0.2, 0.3],
                      rotation=[0.7, 0.7, 0, 0])
    assert tuple(o.location) == (0, 0, 0)
    np.testing.assert_allclose(volume_centre(o), [0.1, 0.2, 0.3], atol=1e-5)


def test_wave_formula():
    """'An open 200-knot AUTO curve spanning `length` on X, centred. y = altitude·sin(2π·frequency·u), with u linear
    from `shift` to 1+shift+length. Resolution 24; turned by rotation_rad·π and baked.'"""
    create_wave("w", shift=0.1, frequency=1.5, altitude=0.2, length=2, rotation_rad=0.5)
    o = obj("w")
    pts = knots("w")
    assert len(pts) == 200 and o.data.resolution_u == 24 and not o.data.splines[0].use_cyclic_u
    # (Baking the turn leaves the AUTO handles ALIGNED, as Blender's Apply Transform does.)
    u = np.linspace(0.1, 1 + 0.1 + 2, 200)
    # Turned by 90°: the wave's x runs along +Y and its y along -X.
    np.testing.assert_allclose(pts[:, 1], np.linspace(-1, 1, 200), atol=1e-6)
    np.testing.assert_allclose(-pts[:, 0], 0.2 * np.sin(2 * math.pi * 1.5 * u), atol=1e-6)


def test_bezier_rotation_is_a_surface_of_revolution():
    """'profile X is the radius about local Z and profile Y the height along it, over a full turn, at
    `location`/`rotation`.' / 'Pipeline `S C V T!`, with no caps.'"""
    create_curve("p", control_points=[[0.1, 0, 0], [0.3, 0.2, 0]], handle_type=[1] * 4)
    bezier_rotation("rev", "p", location=[1, 2, 3], rotation=[1, 0, 0, 0])
    v = world_verts("rev") - [1, 2, 3]
    r = np.hypot(v[:, 0], v[:, 1])
    # The straight profile gives a cone frustum (the unit 4-knot Bezier path circle is true to 2.7e-4).
    np.testing.assert_allclose(r, 0.1 + v[:, 2], atol=3e-4)
    assert (v[:, 2].min(), v[:, 2].max()) == pytest.approx((0, 0.2), abs=1e-6)
    assert not ngon_sizes("rev") and n_verts("rev") == 2 * 2 * 48


def test_quads_are_closed_vector_polylines_in_batches():
    """'**create_quad** makes closed VECTOR polylines (batchable).'"""
    out = create_quad(["q1", "q2"], [[[0, 0, 0], [1, 0, 0], [1, 1, 0]], [[0, 0, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1]]])
    assert [o.name for o in out] == ["q1", "q2"]
    for n, k in (("q1", 3), ("q2", 4)):
        spline = obj(n).data.splines[0]
        assert spline.use_cyclic_u and len(spline.bezier_points) == k
        assert {b.handle_right_type for b in spline.bezier_points} == {"VECTOR"}


# §2.2 Meshes and operations -------------------------------------------------------------------------------


def _operator_bridge(specs, **kw) -> np.ndarray:
    """World vertices of Blender's own Bridge Edge Loops on circles meshed at their resolution."""
    parts = []
    for i, (r, loc) in enumerate(specs):
        create_circle(f"rl{i}", radius=r, location=loc)
        o = obj(f"rl{i}")
        m = bpy.data.meshes.new_from_object(o.evaluated_get(bpy.context.evaluated_depsgraph_get()))
        m.transform(o.matrix_world)
        bpy.data.objects.remove(o)
        parts.append(m)
    import bmesh

    bm = bmesh.new()
    for m in parts:
        bm.from_mesh(m)
    joined = bpy.data.meshes.new("joined")
    bm.to_mesh(joined)
    bm.free()
    ref = bpy.data.objects.new("ref", joined)
    bpy.context.scene.collection.objects.link(ref)
    with edit_mode(ref):
        bpy.ops.mesh.select_all(action="SELECT")
        bpy.ops.mesh.bridge_edge_loops(**kw)
    v = world_verts("ref")
    bpy.data.objects.remove(ref)
    return v


@pytest.mark.parametrize("opts", [
    {"number_cuts": None},
    {"number_cuts": 5, "smoothness": 0.7, "interpolation": "SURFACE", "profile_shape": "SPHERE",
     "profile_shape_factor": 0.3},
    {"number_cuts": 3, "twist": 2, "interpolation": "LINEAR"},
])
def test_bridge_matches_blenders_bridge_edge_loops(opts):
    """'Blender *Bridge Edge Loops* chains them (ordered by position) with `number_cuts`, `smoothness`,
    `profile_shape_factor`, `twist` (as the twist offset), `interpolation` and `profile_shape`' / 'bridge with
    `number_cuts=None`: 32.'"""
    from scipy.spatial import cKDTree

    specs = [(0.5, [0, 0, 0]), (0.3, [0, 0.2, 1]), (0.5, [0, 0, 2])]
    kw = {"number_cuts": 32 if opts["number_cuts"] is None else opts["number_cuts"],
          "smoothness": opts.get("smoothness", 0.0), "twist_offset": opts.get("twist", 0)}
    kw.update({k: opts[k] for k in ("interpolation", "profile_shape", "profile_shape_factor") if k in opts})
    ref = _operator_bridge(specs, **kw)
    create_circle(["a", "b", "c"], radius=[s[0] for s in specs], location=[s[1] for s in specs])
    bridge_edge_loops("ours", ["c", "a", "b"], **opts)  # listed out of order: the chain follows positions
    ours = world_verts("ours")
    assert len(ours) == len(ref) == 32 * (3 + 2 * kw["number_cuts"])
    assert cKDTree(ref).query(ours)[0].max() < 1e-5


def test_bridge_forms_shared_loops_caps_and_frame():
    """'a list of names with p a list of lists; options are scalar or per bridge' / 'loops can be shared by several
    bridges within one call' / 'joined into `name`, which takes the first loop's transform' / ''start'/'end' fill
    the first or last loop with an n-gon' / 'All input loops are deleted.' / 'Returns `name`.'"""
    create_circle(["l1", "l2", "l3"], location=[[0, 0, 0], [0, 0, 1], [0, 0, 2]])
    out = bridge_edge_loops(["A", "B"], [["l1", "l2"], ["l2", "l3"]], number_cuts=[0, 1], fill_caps=["start", "end"])
    assert out == ["A", "B"] and names() == {"A", "B"}
    assert tuple(obj("B").location) == (0, 0, 1)
    assert ngon_sizes("A") == [32] and ngon_sizes("B") == [32]
    assert n_verts("A") == 64 and n_verts("B") == 96
    bpy.context.view_layer.update()
    cap_a = next(p for p in obj("A").data.polygons if len(p.vertices) == 32)
    assert (obj("A").matrix_world @ cap_a.center).z == pytest.approx(0, abs=1e-6)
    create_circle(["m1", "m2"], location=[[0, 0, 5], [0, 0, 6]])
    assert bridge_edge_loops("C", ["m1", "m2"], fill_caps="both") == "C"
    assert mesh("C").is_watertight


@pytest.mark.parametrize("kwargs", [{"profile_name": ["l1"]}, {"profile_name": ["l1", "l2"], "interpolation": "X"},
                                    {"profile_name": ["l1", "l2"], "profile_shape": "ROUND"}])
def test_bridge_rejects_bad_enums_and_single_loops_with_assertion_error(kwargs):
    """'Bad enums or fewer than 2 loops raise AssertionError.'"""
    create_circle(["l1", "l2"], location=[[0, 0, 0], [0, 0, 1]])
    with pytest.raises(AssertionError):
        bridge_edge_loops("b", **kwargs)


def test_fill_grid_solidifies_when_given_a_thickness():
    """'fill_grid ... runs Grid Fill (which needs an even vertex count), and solidifies if a thickness is given.'"""
    create_rectangle("r", width=1, length=1)
    fill_grid("r", thickness=0.1)
    assert mesh("r").is_watertight and mesh("r").volume == pytest.approx(0.1, rel=1e-6)
    create_polygon("tri", sides=3)
    with pytest.raises(ValueError, match="even"):
        fill_grid("tri")


def test_solidify_boundary_mode_selects_non_manifold():
    """'`boundary_mode` (NONE/ROUND/FLAT) selects non-manifold mode.' / 'Solidify with rim on'."""
    create_primitive("a", "grid", x_subdivisions=2, y_subdivisions=2)
    solidify("a", thickness=0.1)
    create_primitive("b", "grid", x_subdivisions=2, y_subdivisions=2)
    solidify("b", thickness=0.1, boundary_mode="FLAT")
    assert mesh("a").is_watertight and mesh("b").is_watertight
    assert mesh("a").volume == pytest.approx(0.4, rel=1e-6) and mesh("b").volume == pytest.approx(0.4, rel=1e-3)
    assert abs(mesh("b").volume - mesh("a").volume) > 1e-5  # the non-manifold solver shapes the rim differently
    with pytest.raises(ValueError, match="boundary_mode"):
        solidify("a", boundary_mode="SQUARE")


def test_bevel_width_zero_and_curve_bevel():
    """'**bevel** does nothing at width 0.' / 'On a CURVE it vertex-bevels the polyline, and the object stays a
    CURVE with one POLY spline (m).'"""
    create_primitive("c", "cube")
    bevel("c", 0)
    assert n_verts("c") == 8
    create_curve("l", control_points=[[0, 0, 0], [1, 0, 0], [1, 1, 0]], handle_type=[1] * 6)
    bevel("l", 0.2, 4)
    o = obj("l")
    assert o.type == "CURVE" and len(o.data.splines) == 1 and o.data.splines[0].type == "POLY"
    assert len(o.data.splines[0].points) == 2 + 5


def test_smooth_subsurf_and_weld_are_batchable_and_convert_curves():
    """'**corrective_smooth / subsurf / weld** are batchable, convert curves first, and apply the modifier'."""
    create_primitive("a", "cube")
    create_primitive("b", "cube", location=[3, 0, 0])
    subsurf(["a", "b"], 1)
    assert n_verts("a") == n_verts("b") == 26 and not obj("a").modifiers
    create_rectangle("r")
    lib.corrective_smooth("r")
    assert obj("r").type == "MESH"
    create_quad("q", [[0, 0, 0], [1, 0, 0], [1, 1e-4, 0]])
    weld(["q"])
    assert obj("q").type == "MESH" and n_verts("q") == 2


def test_boolean_uses_world_space_operand_and_deletes_it():
    """'**boolean_operation** puts a Boolean on name1 with world-space name2 (UNION/DIFFERENCE/INTERSECT;
    EXACT/FAST), deletes name2, then applies N.'"""
    create_primitive("a", "cube")
    create_primitive("b", "cube", location=[1, 1, 1])
    boolean_operation("a", "b", "INTERSECT", solver_mode="FAST")
    assert names() == {"a"}
    assert mesh("a").volume == pytest.approx(1.0, rel=1e-6)
    create_primitive("c", "cube", scale=[2, 2, 2])
    create_primitive("d", "cube", location=[2, 2, 2])
    boolean_operation("c", "d", "DIFFERENCE", flip_normals=True)
    assert mesh("c").volume == pytest.approx(-(64 - 1), rel=1e-6)


def test_simple_deform_frame_is_an_empty_at_origin_and_rotation():
    """'Simple Deform with `mode` (BEND/TWIST/TAPER/STRETCH) and `axis`, angle·π. The frame is an empty at
    `origin` oriented by `rotation`.'"""
    create_primitive("a", "grid", x_subdivisions=8, y_subdivisions=8, apply=True)
    add_simple_deform_modifier("a", "TWIST", angle=0.5, axis="Z", origin=[0.5, 0.5, 0], rotation=[0, 0, 1, 0])
    v = world_verts("a")
    # A twist about the Z axis through (0.5, 0.5) leaves the points on that axis where they are; the turned
    # frame (180° about Y) flips Z, which a flat grid does not notice.
    assert np.min(np.linalg.norm(v[:, :2] - [0.5, 0.5], axis=1)) < 1e-6
    # TAPER reads `angle`·π as its factor (Blender keeps both in one field): compare with the modifier itself.
    for name in ("t", "ref"):
        create_primitive(name, "cube", apply=True)
    add_simple_deform_modifier("t", "TAPER", angle=0.5 / math.pi, axis="Z")
    lib._scene.add_modifier(obj("ref"), "SIMPLE_DEFORM", deform_method="TAPER", deform_axis="Z", factor=0.5)
    np.testing.assert_allclose(world_verts("t"), world_verts("ref"), atol=1e-6)
    assert np.ptp(world_verts("t")[:, 0]) > 2.2


def test_curve_modifier_maps_the_axis_coordinate_to_distance_along_the_curve():
    """'**add_curve_modifier_to_object** resamples the curve as a polyline and re-expresses it in the (`origin`,
    `rotation`) frame. The mesh coordinate along `axis` maps to distance along the curve; the curve is then
    deleted.'"""
    create_primitive("bar", "grid", x_subdivisions=20, y_subdivisions=1, scale=[1, 0.01, 1], location=[1, 0, 0],
                     apply=True)
    create_curve("path", control_points=[[0, 0, 0], [0, 1, 0], [0, 2, 0]], handle_type=[1] * 6)
    add_curve_modifier_to_object("bar", "path", axis="POS_X")
    v = world_verts("bar")
    assert (v[:, 1].min(), v[:, 1].max()) == pytest.approx((0, 2), abs=1e-4)
    assert np.abs(v[:, 0]).max() == pytest.approx(0.01, abs=1e-4)
    assert names() == {"bar"}


@pytest.mark.parametrize("kwargs, extent", [
    ({}, 0.2), ({"relative_offset": [1, 0, 0]}, 0.6), ({"constant_offset": [1, 0, 0]}, 0.4),
])
def test_array_relative_offset_is_off_unless_given(kwargs, extent):
    """'FIXED_COUNT (`count` is the total)' / 'Relative offset is **off** unless given. `constant_offset` is in local
    units.'"""
    create_primitive("a", "cube", scale=[0.1, 0.1, 0.1])
    array_1d("a", "FIXED_COUNT", count=3, **kwargs)
    assert n_verts("a") == 24
    assert np.ptp(world_verts("a")[:, 0]) == pytest.approx(extent, abs=1e-6)


def test_join_merges_into_the_last_object_and_delete_obj_matches_substrings():
    """'**join_obj** merges into the last listed object, renames it `name`' / '**delete_all** removes all objects;
    **delete_obj** removes names containing the substring.'"""
    create_primitive("first", "cube", location=[-1, 0, 0])
    create_primitive("last", "cube", location=[2, 0, 0], scale=[0.5, 0.5, 0.5])
    joined = join_obj("table top", ["first", "last"])
    assert joined.name == "table top" and tuple(joined.location) == (2, 0, 0)
    assert tuple(joined.scale) == (0.5, 0.5, 0.5) and names() == {"table top"}
    assert (world_verts("table top")[:, 0].min(), world_verts("table top")[:, 0].max()) == pytest.approx((-2, 2.5))
    create_primitive("leg_1", "cube")
    create_primitive("leg_2", "cube")
    delete_obj("leg")
    assert names() == {"table top"}
    create_curve("c", control_points=[[0, 0, 0], [1, 0, 0]])
    delete_all()
    assert names() == set()


def test_circle_paths_sit_at_location_and_rotation():
    """'create_circle with p (single name): the circle is the path, at `location`/`rotation`; pipeline
    `S C V K T!`.'"""
    profile(radius=0.01)
    o = create_circle("ring", profile_name="pc", radius=0.5, location=[1, 2, 3],
                      rotation=[math.sqrt(0.5), math.sqrt(0.5), 0, 0], fill_caps="start")
    v = world_verts("ring") - [1, 2, 3]
    assert np.abs(v[:, 1]).max() == pytest.approx(0.01, abs=1e-6)  # the ring now lies in the XZ plane
    assert np.hypot(v[:, 0], v[:, 2]).max() == pytest.approx(0.51, abs=5e-4)
    np.testing.assert_allclose(o.location, [1, 2, 3], atol=1e-5)  # V: the volume centre is the ring centre
    assert not ngon_sizes("ring")  # K has no end ring to cap on a closed path


def test_rectangle_frames_round_their_corners_with_bevel_width():
    """'With p: ... pipeline `B S C K T!`' / '**B**: `bevel_width` rounds the path corners with `bevel_segments`
    segments, making it a polyline.'"""
    profile(radius=0.01)
    create_rectangle("sharp", "pc", width=1, length=1, location=[0, 0, 0], rotation=[1, 0, 0, 0])
    profile(radius=0.01)
    create_rectangle("round", "pc", width=1, length=1, location=[0, 0, 0], rotation=[1, 0, 0, 0], bevel_width=0.2,
                     bevel_segments=4)
    assert n_verts("sharp") == 2 * 4 * 32 and n_verts("round") == 2 * 4 * 5 * 32
    corner = np.linalg.norm(world_verts("round")[:, :2], axis=1).max()
    assert corner < np.linalg.norm(world_verts("sharp")[:, :2], axis=1).max() - 0.05


def test_rarely_used_sections():
    """'**create_square** is a rectangle with equal sides' / '**create_oval** makes an a(X)×b(Y) ellipse from a unit
    circle (baked)' / '**create_star:** 2·num_points knots alternating outer and inner radius, VECTOR handles if
    edge='sharp'.'"""
    lib.create_square("sq", length=0.5)
    np.testing.assert_allclose(np.ptp(knots("sq"), axis=0), [0.5, 0.5, 0], atol=1e-6)
    lib.create_oval("ov", 2, 1)
    assert tuple(obj("ov").scale) == (1, 1, 1)
    np.testing.assert_allclose(np.ptp(knots("ov"), axis=0), [4, 2, 0], atol=1e-6)
    lib.create_star("st", 1.0, 0.4, 5, edge="sharp")
    r = np.linalg.norm(knots("st"), axis=1)
    assert len(r) == 10 and r[::2] == pytest.approx([1] * 5) and r[1::2] == pytest.approx([0.4] * 5)
    assert {b.handle_left_type for b in obj("st").data.splines[0].bezier_points} == {"VECTOR"}


def test_array_rotate_turns_and_lifts_each_copy():
    """'**array_rotate:** `count` copies, copy k turned k·rotation_angle·π and shifted k·z_offset along the axis
    `rotation_axis`·Ẑ through `rotation_origin`.'"""
    create_primitive("p", "cube", scale=[0.05, 0.05, 0.05], location=[1, 0, 0])
    lib.array_rotate("p", count=4, rotation_angle=0.5, z_offset=0.2, rotation_origin=(0, 0, 0))
    v = world_verts("p").reshape(4, 8, 3).mean(axis=1)
    np.testing.assert_allclose(v, [[1, 0, 0], [0, 1, 0.2], [-1, 0, 0.4], [0, -1, 0.6]], atol=1e-6)


def test_trapezoid_body_is_an_eight_vertex_frustum_along_x():
    """'**create_trapezoid_body:** an 8-vertex frustum along X, `size`=[top Y, top Z, bottom Y, bottom Z, height].'"""
    lib.create_trapezoid_body("t", size=[0.2, 0.4, 0.6, 0.8, 2.0])
    v = world_verts("t")
    assert len(v) == 8 and np.ptp(v[:, 0]) == pytest.approx(2)
    top, bottom = v[v[:, 0] > 0], v[v[:, 0] < 0]
    assert (np.ptp(top[:, 1]), np.ptp(top[:, 2])) == pytest.approx((0.2, 0.4))
    assert (np.ptp(bottom[:, 1]), np.ptp(bottom[:, 2])) == pytest.approx((0.6, 0.8))


def test_change_origin_leaves_the_cursor_there():
    """'**change_origin:** moves the origin; the reference leaves the 3D cursor there.'"""
    create_primitive("c", "cube")
    before = world_verts("c")
    lib.change_origin("c", [1, 2, 3])
    assert tuple(obj("c").location) == pytest.approx((1, 2, 3))
    assert tuple(bpy.context.scene.cursor.location) == pytest.approx((1, 2, 3))
    np.testing.assert_allclose(world_verts("c"), before, atol=1e-6)
