"""create_primitive and create_trapezoid_body, run in-process on real bpy: sizes, counts, rotations, baking."""

from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh

bpy = pytest.importorskip("bpy")

from shape_api.bpy_lib import create_primitive, create_trapezoid_body  # noqa: E402
from shape_api.bpy_lib._scene import mesh_arrays  # noqa: E402

pytestmark = pytest.mark.usefixtures("blender_scene")


def tri_mesh(obj) -> trimesh.Trimesh:
    v, f = mesh_arrays(obj)
    m = trimesh.Trimesh(v.astype(float), f, process=False)
    m.merge_vertices()
    return m


def ngon_area(sides: int, r: float = 1.0) -> float:
    return sides / 2 * math.sin(2 * math.pi / sides) * r * r


@pytest.mark.parametrize("kind, verts, volume", [
    ("cube", 8, 8.0),
    ("cylinder", 64, ngon_area(32) * 2),
    ("cone", 33, ngon_area(32) * 2 / 3),
    ("uv_sphere", 482, None),
    ("torus", 576, None),
])
def test_default_primitives_have_blender_sizes(kind, verts, volume):
    obj = create_primitive(f"p_{kind}", kind)
    assert obj.type == "MESH" and obj.name == f"p_{kind}"
    assert len(obj.data.vertices) == verts
    m = tri_mesh(obj)
    assert m.is_watertight
    if volume is not None:
        assert m.volume == pytest.approx(volume, rel=1e-5)
    expected = {"torus": ([-1.25, -1.25, -0.25], [1.25, 1.25, 0.25])}.get(kind, ([-1, -1, -1], [1, 1, 1]))
    np.testing.assert_allclose(m.bounds, expected, atol=1e-5)


def test_scale_is_a_half_extent_and_location_the_origin():
    obj = create_primitive("box", "cube", location=[1, 2, 3], scale=[0.5, 0.25, 0.1])
    np.testing.assert_allclose(tri_mesh(obj).bounds, [[0.5, 1.75, 2.9], [1.5, 2.25, 3.1]], atol=1e-6)
    assert tuple(obj.location) == pytest.approx((1, 2, 3))
    # Transforms stay live on the object over the unit mesh unless apply=True.
    assert max(abs(v.co.x) for v in obj.data.vertices) == pytest.approx(1.0)


def test_grid_subdivisions_are_cuts():
    obj = create_primitive("g", "grid", x_subdivisions=3, y_subdivisions=2)
    assert len(obj.data.vertices) == 4 * 3
    np.testing.assert_allclose(tri_mesh(obj).bounds, [[-1, -1, 0], [1, 1, 0]], atol=1e-6)
    assert len(create_primitive("g10", "grid").data.vertices) == 11 * 11


def apex(obj) -> np.ndarray:
    """World position of the cone's apex (its only vertex at local z=+1)."""
    bpy.context.view_layer.update()
    local = next(v.co for v in obj.data.vertices if v.co.z > 0.99)
    return np.array(obj.matrix_world @ local)


def test_quaternion_is_wxyz_and_upright_cylinder_points_along_y():
    cyl = create_primitive("c", "cylinder", scale=[0.1, 0.1, 0.5], rotation=[0.707, 0.707, 0, 0])
    ext = np.ptp(tri_mesh(cyl).bounds, axis=0)
    np.testing.assert_allclose(ext, [0.2, 1.0, 0.2], atol=1e-3)
    # An unnormalised quaternion is normalised: a 90° turn about X sends the apex (local +Z) to -Y.
    np.testing.assert_allclose(apex(create_primitive("k", "cone", rotation=[2, 2, 0, 0])), [0, -1, 0], atol=1e-6)


def test_all_zero_quaternion_turns_180_about_x():
    np.testing.assert_allclose(apex(create_primitive("k", "cone", rotation=[0, 0, 0, 0])), [0, 0, -1], atol=1e-6)


def test_euler_mode_is_in_units_of_pi_and_matrix_mode_keeps_scale():
    np.testing.assert_allclose(apex(create_primitive("e", "cone", rotation=[0.5, 0, 0], rotation_mode="XYZ")),
                               [0, -1, 0], atol=1e-6)
    rot_x90 = [1, 0, 0, 0, 0, -1, 0, 1, 0]
    m = create_primitive("m", "cone", rotation=rot_x90, rotation_mode="MATRIX", scale=[1, 1, 3])
    np.testing.assert_allclose(apex(m), [0, -3, 0], atol=1e-6)


def test_apply_bakes_everything():
    obj = create_primitive("a", "cube", location=[1, 0, 0], scale=[0.5, 0.5, 0.5], rotation=[0.9, 0, 0, 0.4],
                           apply=True)
    np.testing.assert_allclose(np.array(obj.matrix_world), np.eye(4), atol=1e-7)
    assert tri_mesh(obj).volume == pytest.approx(1.0, rel=1e-5)
    assert np.mean([v.co.x for v in obj.data.vertices]) == pytest.approx(1.0, abs=1e-6)


def test_resolution_only_counts_without_minimum_face():
    assert len(create_primitive("r1", "cylinder", resolution=8).data.vertices) == 64
    assert len(create_primitive("r2", "cylinder", resolution=8, use_minimum_face=False).data.vertices) == 16


def test_duplicate_name_gets_a_suffix():
    create_primitive("dup", "cube")
    second = create_primitive("dup", "cube")
    assert second.name == "dup.001"


def test_bad_arguments_name_the_problem():
    with pytest.raises(UnboundLocalError, match="primitive_type 'pyramid'"):
        create_primitive("x", "pyramid")
    with pytest.raises(ValueError, match=r"create_primitive\(\): argument 'location'"):
        create_primitive("x", "cube", location=[1, 2])
    with pytest.raises(ValueError, match="rotation_mode"):
        create_primitive("x", "cube", rotation=[1, 0, 0, 0], rotation_mode="AXIS")
    with pytest.raises(ValueError, match="x_subdivisions"):
        create_primitive("x", "grid", x_subdivisions=2.5)


def test_trapezoid_body_is_a_frustum_along_x():
    obj = create_trapezoid_body("t", size=[1, 1, 0.5, 0.5, 2], location=[0, 1, 0])
    m = tri_mesh(obj)
    assert len(obj.data.vertices) == 8 and m.is_watertight
    np.testing.assert_allclose(m.bounds, [[-1, 0.5, -0.5], [1, 1.5, 0.5]], atol=1e-6)
    assert m.volume == pytest.approx(2 / 3 * (1 + 0.25 + 0.5), rel=1e-6)
    top = [v.co for v in obj.data.vertices if v.co.x > 0]
    assert max(abs(c.y) for c in top) == pytest.approx(0.5)
    with pytest.raises(ValueError, match="'size'"):
        create_trapezoid_body("t2", size=[1, 1, 1])
