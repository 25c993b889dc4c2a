"""Array calls of bpy_lib on real Blender geometry: counts, extents, offsets, merging, caps, rotation."""

from __future__ import annotations

import math

import bpy
import numpy as np
import pytest
from bpy_mesh_helpers import bounds, counts, mesh, names

from shape_api.bpy_lib import array, array_1d, array_2d, array_3d, array_rotate
from shape_api.bpy_lib.curves import create_curve
from shape_api.bpy_lib.primitives import create_primitive

pytestmark = pytest.mark.usefixtures("blender_scene")  # each test starts from an empty scene


def small_cube(name: str = "c", **kwargs) -> None:
    create_primitive(name=name, primitive_type="cube", scale=[0.1, 0.1, 0.1], **kwargs)


def test_fixed_count_relative_offset_counts_every_copy():
    small_cube()
    array_1d("c", "FIXED_COUNT", count=5, relative_offset=[1.5, 0, 0])
    assert counts("c") == (40, 30)
    np.testing.assert_allclose(bounds("c"), [[-0.1, -0.1, -0.1], [0.1 + 4 * 0.3, 0.1, 0.1]], atol=1e-6)
    assert not bpy.data.objects["c"].modifiers  # applied


def test_relative_offset_is_off_unless_given():
    small_cube()
    array_1d("c", "FIXED_COUNT", count=3)
    assert counts("c")[0] == 24
    np.testing.assert_allclose(bounds("c"), [[-0.1] * 3, [0.1] * 3], atol=1e-6)  # all copies coincide


def test_constant_offset_is_in_local_units():
    small_cube()  # object scale 0.1: a local step of 3 is 0.3 in the world
    array_1d("c", "FIXED_COUNT", count=3, constant_offset=[0, 3, 0])
    np.testing.assert_allclose(bounds("c")[:, 1], [-0.1, 0.1 + 2 * 0.3], atol=1e-6)


def test_fit_length_fills_the_length():
    small_cube()
    # Blender fits floor(length / step) + 1 copies: local steps of 2 into 10 make 6 (in the world 0.2 into 1)
    array_1d("c", "FIT_LENGTH", fit_length=10.0, relative_offset=[1, 0, 0])
    assert counts("c")[0] == 8 * 6
    np.testing.assert_allclose(bounds("c")[:, 0], [-0.1, 1.1], atol=1e-6)


def test_fit_curve_uses_the_curve_length():
    create_curve(name="rail", control_points=[[0, 0, 0], [4, 0, 0]], handle_type=[1, 1, 1, 1])
    create_primitive(name="c", primitive_type="cube", apply=True, scale=[0.5, 0.5, 0.5])
    array_1d("c", "FIT_CURVE", fit_curve="rail", relative_offset=[1, 0, 0])
    assert counts("c")[0] == 8 * 5  # 4 / 1 + 1 unit cubes
    np.testing.assert_allclose(bounds("c")[:, 0], [-0.5, 4.5], atol=1e-6)
    assert "rail" in names()
    with pytest.raises(ValueError, match="fit_curve"):
        array_1d("c", "FIT_CURVE")


def test_offset_object_adds_its_transform_per_copy():
    small_cube()
    create_primitive(name="step", primitive_type="cube", location=[0, 0, 0.25], scale=[0.1, 0.1, 0.1])
    array_1d("c", "FIXED_COUNT", count=4, offset_object="step")
    np.testing.assert_allclose(bounds("c")[:, 2], [-0.1, 0.1 + 3 * 0.25], atol=1e-6)


def test_merge_threshold_welds_touching_copies():
    small_cube("a")
    small_cube("b")
    array_1d("a", "FIXED_COUNT", count=3, relative_offset=[1, 0, 0])
    array_1d("b", "FIXED_COUNT", count=3, relative_offset=[1, 0, 0], merge_threshold=1e-4)
    assert counts("a")[0] == 24 and counts("b")[0] == 24 - 2 * 4
    small_cube("live")
    array_1d("live", "FIXED_COUNT", count=2, merge_threshold=0.01, merge_cap=True, apply=False)
    mod = bpy.data.objects["live"].modifiers[0]
    assert mod.use_merge_vertices and mod.use_merge_vertices_cap and mod.merge_threshold == pytest.approx(0.01)


def test_start_and_end_caps_are_added_at_the_ends():
    small_cube()
    create_primitive(name="knob", primitive_type="uv_sphere", scale=[0.1, 0.1, 0.1])
    array_1d("c", "FIXED_COUNT", count=2, relative_offset=[1, 0, 0], start_cap="knob", end_cap="knob")
    assert counts("c")[0] == 2 * 8 + 2 * 482
    np.testing.assert_allclose(bounds("c")[:, 0], [-0.1 - 0.2, 0.3 + 0.2], atol=1e-5)


def test_apply_false_keeps_a_live_modifier():
    small_cube()
    array(bpy.data.objects["c"], "FIXED_COUNT", count=3, relative_offset=[1, 0, 0], apply=False)
    mods = bpy.data.objects["c"].modifiers
    assert len(mods) == 1 and mods[0].type == "ARRAY" and mods[0].count == 3
    assert counts("c")[0] == 8  # data untouched, the evaluated mesh has the copies
    np.testing.assert_allclose(bounds("c")[:, 0], [-0.1, 0.5], atol=1e-6)


def test_array_2d_and_3d_make_grids():
    small_cube("plane")
    array_2d("plane", "FIXED_COUNT", "FIXED_COUNT", count_1=3, relative_offset_1=[1.5, 0, 0],
             count_2=2, relative_offset_2=[0, 1.5, 0])
    assert counts("plane")[0] == 8 * 6
    np.testing.assert_allclose(bounds("plane")[1, :2], [0.1 + 0.6, 0.1 + 0.3], atol=1e-6)
    small_cube("block")
    array_3d("block", "FIXED_COUNT", "FIXED_COUNT", "FIT_LENGTH", count_1=2, relative_offset_1=[1, 0, 0],
             count_2=2, relative_offset_2=[0, 1, 0], fit_length_3=6.0, relative_offset_3=[0, 0, 1])
    assert counts("block")[0] == 8 * 2 * 2 * 4  # 6 / 2 + 1 layers
    np.testing.assert_allclose(bounds("block"), [[-0.1] * 3, [0.3, 0.3, 0.7]], atol=1e-6)


def test_bad_array_arguments_name_function_and_argument():
    small_cube()
    with pytest.raises(ValueError, match=r"array\(\).*fit_type"):
        array_1d("c", "FIT_SOMETHING", count=2)
    with pytest.raises(ValueError, match=r"array\(\).*count"):
        array_1d("c", "FIXED_COUNT", count=0)
    with pytest.raises(ValueError, match="relative_offset"):
        array_1d("c", "FIXED_COUNT", count=2, relative_offset=[1, 0])
    with pytest.raises(KeyError, match="nobody"):
        array_1d("nobody", "FIXED_COUNT", count=2)


def test_array_rotate_spins_copies_about_the_axis():
    create_primitive(name="blade", primitive_type="cube", location=[1, 0, 0], scale=[0.2, 0.05, 0.05])
    array_rotate("blade", count=4, rotation_angle=0.5)  # quarter turns about world Z through the origin
    assert names() == {"blade"}  # the helper empty is gone
    np.testing.assert_allclose(bounds("blade"), [[-1.2, -1.2, -0.05], [1.2, 1.2, 0.05]], atol=1e-6)
    assert counts("blade")[0] == 32


def test_array_rotate_with_axis_origin_and_rise_makes_a_helix():
    create_primitive(name="step", primitive_type="cube", location=[0.5, 0.0, 1.0], scale=[0.1, 0.1, 0.02])
    # axis = Z turned 90° about X (world -Y), through (0, 0, 1); each copy turns 1/6 and moves 0.1 along it
    array_rotate("step", count=6, rotation_angle=1 / 3, rotation_origin=(0, 0, 1), z_offset=0.1,
                 rotation_axis=(0.5, 0, 0))
    v = mesh("step").vertices
    centres = v.reshape(6, 8, 3).mean(axis=1)
    np.testing.assert_allclose(centres[:, 1], -0.1 * np.arange(6), atol=1e-6)
    radius = np.linalg.norm(centres[:, [0, 2]] - [0, 1], axis=1)
    np.testing.assert_allclose(radius, 0.5, atol=1e-6)
    angles = np.unwrap(np.arctan2(centres[:, 2] - 1, centres[:, 0]))
    np.testing.assert_allclose(np.abs(np.diff(angles)), math.pi / 3, atol=1e-6)
