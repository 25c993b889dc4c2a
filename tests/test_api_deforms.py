"""Deform calls of bpy_lib on real Blender geometry: Simple Deform modes and frames, Curve modifier."""

from __future__ import annotations

import math

import bpy
import numpy as np
import pytest
from bpy_mesh_helpers import mesh, names

from shape_api.bpy_lib import add_curve_modifier_to_object, add_simple_deform_modifier
from shape_api.bpy_lib.curves import create_curve
from shape_api.bpy_lib.primitives import create_primitive
from shape_api.bpy_lib.sections import create_circle

pytestmark = pytest.mark.usefixtures("blender_scene")  # each test starts from an empty scene


def bar(scale, name: str = "bar") -> np.ndarray:
    """A baked box of half extents ``scale``; returns its vertices (index order survives the deform)."""
    create_primitive(name=name, primitive_type="cube", scale=scale, apply=True)
    return mesh(name).vertices.copy()


def test_bend_turns_a_bar_through_the_angle_and_keeps_its_length():
    before = bar([1, 0.1, 0.1])
    add_simple_deform_modifier("bar", "BEND", angle=0.5, axis="Z")  # 0.5 π: a quarter turn
    after = mesh("bar").vertices
    assert names() == {"bar"}  # the frame empty is deleted
    ends = [after[before[:, 0] > 0].mean(axis=0), after[before[:, 0] < 0].mean(axis=0)]
    radius = 2.0 / (math.pi / 2)  # arc length 2 over a quarter turn
    assert np.linalg.norm(ends[0] - ends[1]) == pytest.approx(2 * radius * math.sin(math.pi / 4), rel=1e-5)
    np.testing.assert_allclose(after[:, 2], before[:, 2], atol=1e-6)  # bending about Z stays in its plane


def test_twist_turns_top_against_bottom_by_the_angle():
    before = bar([0.1, 0.1, 1])
    add_simple_deform_modifier("bar", "TWIST", angle=0.5, axis="Z")
    after = mesh("bar").vertices
    turn = np.degrees(np.arctan2(after[:, 1], after[:, 0]) - np.arctan2(before[:, 1], before[:, 0]))
    turn = (turn + 180) % 360 - 180
    top, bottom = before[:, 2] > 0, before[:, 2] < 0
    assert turn[top].mean() - turn[bottom].mean() == pytest.approx(90, abs=1e-3)


def test_taper_and_stretch_use_the_angle_as_factor():
    bar([0.1, 0.1, 1], "taper")
    bar([0.1, 0.1, 1], "stretch")
    add_simple_deform_modifier("taper", "TAPER", angle=0.1, axis="Z")
    add_simple_deform_modifier("stretch", "STRETCH", angle=0.1, axis="Z")
    factor = 0.1 * math.pi
    v = mesh("taper").vertices
    top, bottom = np.abs(v[v[:, 2] > 0, 0]).max(), np.abs(v[v[:, 2] < 0, 0]).max()
    assert top / bottom == pytest.approx((1 + factor / 2) / (1 - factor / 2), rel=1e-5)
    assert np.ptp(mesh("stretch").vertices[:, 2]) == pytest.approx(2 * (1 + factor / 2), rel=1e-5)


def test_frame_origin_and_rotation_place_the_deform_axis():
    bar([0.1, 0.1, 1], "centred")
    bar([0.1, 0.1, 1], "offset")
    bar([0.1, 0.1, 1], "listed")
    bar([0.1, 0.1, 1], "turned")
    add_simple_deform_modifier("centred", "TWIST", angle=0.5, axis="Z")
    add_simple_deform_modifier("offset", "TWIST", angle=0.5, axis="Z", origin=[0.3, 0, 0])
    add_simple_deform_modifier("listed", "TWIST", angle=0.5, axis="Z", origin=[[9, 9, 9], [0.3, 0, 0]],
                               rotation=[[0, 0, 0, 1], [1, 0, 0, 0]])  # lists of lists: the last entry counts
    # frame turned 90° about Y: its Z axis is world X, so twisting about it turns the bar's cross sections
    add_simple_deform_modifier("turned", "TWIST", angle=0.5, axis="Z", rotation=[0.7071068, 0, 0.7071068, 0])
    centred, offset = mesh("centred").vertices, mesh("offset").vertices
    np.testing.assert_allclose(centred.mean(axis=0), 0, atol=1e-6)  # twisting about its own axis
    top = offset[offset[:, 2] > 0].mean(axis=0)
    assert np.linalg.norm(top[:2] - [0.3, 0]) == pytest.approx(0.3, abs=1e-5)  # the top swings about x=0.3
    assert np.linalg.norm(top[:2]) > 0.05
    np.testing.assert_allclose(mesh("listed").vertices, offset, atol=1e-6)
    assert np.ptp(mesh("turned").vertices[:, 2]) < 1.9  # the tall bar is twisted about a horizontal axis


def test_simple_deform_rejects_bad_arguments():
    bar([0.1, 0.1, 1])
    with pytest.raises(ValueError, match=r"add_simple_deform_modifier\(\).*'mode'"):
        add_simple_deform_modifier("bar", "SQUASH")
    with pytest.raises(ValueError, match="'axis'"):
        add_simple_deform_modifier("bar", "BEND", axis="W")
    with pytest.raises(ValueError, match="'origin'"):
        add_simple_deform_modifier("bar", "BEND", origin=[0, 0])
    with pytest.raises(KeyError, match="ghost"):
        add_simple_deform_modifier("ghost", "BEND")


def rail(name: str = "rail") -> None:
    create_curve(name=name, control_points=[[0, 0, 0], [0, 1.5, 0], [0, 3, 0]], handle_type=[1] * 6)


def test_curve_modifier_lays_the_axis_along_the_curve_and_deletes_it():
    bar([1, 0.1, 0.1])
    rail()
    add_curve_modifier_to_object("bar", "rail")
    assert names() == {"bar"}
    v = mesh("bar").vertices
    np.testing.assert_allclose([np.ptp(v[:, 0]), np.ptp(v[:, 1]), np.ptp(v[:, 2])], [0.2, 2.0, 0.2], atol=1e-5)


def test_curve_modifier_frame_origin_shifts_the_distance_along_the_curve():
    bar([1, 0.1, 0.1], "a")
    bar([1, 0.1, 0.1], "b")
    rail("rail_a")
    rail("rail_b")
    add_curve_modifier_to_object("a", "rail_a")
    add_curve_modifier_to_object("b", "rail_b", origin=[0.5, 0, 0])
    np.testing.assert_allclose(mesh("b").vertices[:, 1], mesh("a").vertices[:, 1] - 0.5, atol=1e-5)


def test_curve_modifier_wraps_a_bar_onto_a_circle():
    bar([1, 0.05, 0.05])
    create_circle(name="ring", radius=1.0)
    add_curve_modifier_to_object("bar", "ring", axis="POS_X")
    v = mesh("bar").vertices
    radius = np.linalg.norm(v[:, :2], axis=1)
    assert np.all(np.abs(radius - 1) < 0.06)
    angles = np.arctan2(v[:, 1], v[:, 0])
    assert np.ptp(angles) == pytest.approx(2.0, rel=0.1)  # arc length 2 on the unit circle


def test_curve_modifier_rejects_a_mesh_as_curve_and_bad_axis():
    bar([1, 0.1, 0.1])
    bar([1, 0.1, 0.1], "not_a_curve")
    with pytest.raises(ValueError, match="curve_name"):
        add_curve_modifier_to_object("bar", "not_a_curve")
    rail()
    with pytest.raises(ValueError, match="'axis'"):
        add_curve_modifier_to_object("bar", "rail", axis="X")
    assert bpy.data.objects["rail"].type == "CURVE"
