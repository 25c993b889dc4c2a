"""Whole-object candidates: a vessel is one solid of revolution, a handle stays out of its revolved core."""

from __future__ import annotations

import math

import numpy as np
from executed_clouds import executed_cloud
from scipy.spatial import cKDTree

from inference.reconstruct import reconstruct
from inference.reconstruct.decompose import whole
from inference.reconstruct.decompose.whole import revolved_core, whole_revolution
from inference.reconstruct.fit.scoring import run_mesh
from inference.reconstruct.inputs.cloud import prepare
from shape_api.program import HEADER

VASE = """\
create_curve(name='profile', control_points=[[0.0, 0.0, 0.0], [0.16, 0.0, 0.0], [0.3, 0.3, 0.0], [0.1, 0.7, 0.0], \
[0.14, 0.95, 0.0]], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 1, 1])
bezier_rotation(name='vase', profile_name='profile', location=[0.0, -0.48, 0.0], rotation=[0.707, -0.707, 0.0, 0.0], \
thickness=0.02)
"""
BODY = """\
create_curve(name='curve_1', control_points=[[0.0, 0.0, 0.0], [0.313, 0.0, 0.0], [0.313, 0.266, 0.0], \
[0.313, 0.532, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 0, 0])
bezier_rotation(name='body', profile_name='curve_1', location=[-0.137, -0.241, 0.0], rotation=[0.707, -0.707, 0.0, \
0.0], thickness=0.0492)
"""
BELLIED = """\
create_curve(name='curve_1', control_points=[[0.0, 0.0, 0.0], [0.26, 0.0, 0.0], [0.35, 0.25, 0.0], \
[0.3, 0.532, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 1, 1])
bezier_rotation(name='body', profile_name='curve_1', location=[-0.137, -0.241, 0.0], rotation=[0.707, -0.707, 0.0, \
0.0], thickness=0.0492)
"""
HANDLE = """\
create_circle(name='circle_2', radius=0.0694, center='MEDIAN')
create_curve(name='handle', profile_name='circle_2', control_points=[[0.16, 0.202, 0.0], [0.451, 0.202, 0.0], \
[0.451, -0.132, 0.0], [0.16, -0.132, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], thickness=0.0, fill_caps='both')
"""
BOXES = """\
create_primitive(name='base', primitive_type='cube', location=[0.0, 0.0, 0.0], scale=[0.15, 0.25, 0.15])
create_primitive(name='top', primitive_type='cube', location=[0.0, 0.27, 0.0], scale=[0.5, 0.02, 0.35])
"""


def _spacing(points: np.ndarray) -> float:
    return float(np.median(cKDTree(points).query(points, k=2)[0][:, 1]))


def test_vase_in_millimetres_tilted_comes_back_as_one_revolution(pool):
    points, normals = executed_cloud(pool, VASE, 16384)
    angle = np.radians(35)  # tilted off the up axis and in millimetres: the core's axis comes from the points
    R = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(angle), -np.sin(angle)], [0.0, np.sin(angle), np.cos(angle)]])
    result = reconstruct(1000.0 * points @ R.T, normals @ R.T, budget_s=6.0, deadline_s=math.inf, pool=pool)
    assert len(result.parts) == 1
    assert result.parts[0].family == "revolution"
    assert result.iou >= 0.6


def test_handle_stays_out_of_the_revolved_core(pool):
    body, body_n = executed_cloud(pool, BODY, 12000)
    handle, handle_n = executed_cloud(pool, HANDLE, 12000, seed=1)
    inside = np.hypot(handle[:, 0] + 0.137, handle[:, 2]) < 0.313 + 0.0492  # handle ends hidden in the wall
    handle, handle_n = handle[~inside], handle_n[~inside]
    points, normals = np.vstack([body, handle[:3000]]), np.vstack([body_n, handle_n[:3000]])
    work = prepare(points, normals)
    core = revolved_core(work.points, work.normals, _spacing(work.points))
    assert core is not None
    from_body = np.isin(work.source[core], np.arange(len(body)))
    assert np.count_nonzero(from_body) >= 0.9 * np.count_nonzero(work.source < len(body))
    assert np.count_nonzero(~from_body) <= 0.1 * np.count_nonzero(work.source >= len(body))


def test_boxes_have_no_revolved_core(pool):
    points, normals = executed_cloud(pool, BOXES, 8192)
    work = prepare(points, normals)
    assert revolved_core(work.points, work.normals, _spacing(work.points)) is None


def _mug(pool) -> tuple[np.ndarray, np.ndarray, int]:
    """A bellied mug's body with its handle (about a tenth of the points; the handle's ends hidden in the wall
    dropped), and the body's point count."""
    body, body_n = executed_cloud(pool, BELLIED, 12000)
    handle, handle_n = executed_cloud(pool, HANDLE, 2000, seed=1)
    inside = np.hypot(handle[:, 0] + 0.137, handle[:, 2]) < 0.35 + 0.0492
    return np.vstack([body, handle[~inside]]), np.vstack([body_n, handle_n[~inside]]), len(body)


def test_mug_is_a_revolved_body_and_a_handle(pool):
    """The body comes back as one revolution about the body's own axis (the handle does not pull it off),
    the handle as a part of its own, not a dozen primitives."""
    points, normals, _ = _mug(pool)
    result = reconstruct(points, normals, budget_s=8.0, deadline_s=math.inf, pool=pool)
    assert result.parts[0].family == "revolution"
    assert 2 <= len(result.parts) <= 3
    body = result.parts[0]
    radius = np.hypot(points[:, 0] + 0.137, points[:, 2])
    handle = np.flatnonzero(radius > 0.35 + 0.0492 + 0.03)  # clear of the wall
    assert np.isin(handle, body.point_indices).mean() < 0.1
    assert result.iou >= 0.7
    run = pool.map([HEADER + body.code])[0]
    assert run.ok, run.error
    vertices = run_mesh(run.parts).vertices
    centre = (vertices.min(axis=0) + vertices.max(axis=0)) / 2
    assert abs(centre[0] + 0.137) < 0.01 and abs(centre[2]) < 0.01  # about the body's own axis


LAMP = """\
create_primitive(name='base', primitive_type='cylinder', location=[0.0, -0.491, 0.0], scale=[0.0691, 0.0691, 0.00857], \
rotation=[0.707, -0.707, 0.0, 0.0])
create_circle(name='circle_2', radius=0.00694, center='MEDIAN')
create_curve(name='pole', profile_name='circle_2', control_points=[[0.0, -0.483, 0.0], [0.0, 0.445, 0.0]], \
handle_type=[1, 1, 1, 1], thickness=0.0, fill_caps='both')
create_curve(name='curve_3', control_points=[[0.131, 0.138, 0.0], [0.138, 0.0, 0.0]], handle_type=[1, 1, 1, 1])
bezier_rotation(name='shade', profile_name='curve_3', location=[0.0, 0.362, 0.0], rotation=[0.707, -0.707, 0.0, 0.0], \
thickness=0.00264)
"""


def test_a_floor_lamp_is_not_one_revolution(pool):
    """A base, a pole and a shade about one axis: a profile traced through all three spans surface where
    there are no points (under SURFACE_SHARE of it near them), so no whole revolution is kept; a vase's is."""
    for code, kept in ((LAMP, False), (VASE, True)):
        points, normals = executed_cloud(pool, code, 16384)
        work = prepare(points, normals)
        found = whole_revolution(work.points, work.normals, pool, 0, _spacing(work.points))
        assert (found is not None) == kept
        if kept:
            assert found.share > 0.95


def test_a_clean_revolution_may_leave_a_fifth_of_the_points_to_other_parts(pool):
    """A revolution whose executed surface lies on the points (CLEAN_SURFACE of it) is kept explaining
    LOOSE_SHARE of them (a wheel whose tread lugs are the rest); one whose surface strays needs EXPLAINED_SHARE."""
    run = pool.map([HEADER + VASE])[0]
    mesh = run_mesh(run.parts)
    on, _ = executed_cloud(pool, VASE, 8000)
    spacing = _spacing(on)
    rng = np.random.default_rng(0)
    lugs = on[rng.choice(len(on), 1800)] + np.array([1.0, 0.0, 0.0])  # 18 % of the points, off the surface
    points = np.concatenate([on, lugs])
    assert whole.explained_by(mesh, points, spacing, 0) is None
    explained = whole.explained_by(mesh, points, spacing, 0, loose=True)
    assert explained is not None and len(explained) < whole.EXPLAINED_SHARE * len(points)
    # with its foot unseen (measured: 94.6 % of the surface near the points, under CLEAN_SURFACE) the same
    # share is not enough, though EXPLAINED_SHARE still is
    footless = on[on[:, 1] > np.quantile(on[:, 1], 0.08)]
    assert whole.explained_by(mesh, np.concatenate([footless, lugs[:1600]]), spacing, 0, loose=True) is None
    assert whole.explained_by(mesh, np.concatenate([footless, lugs[:1000]]), spacing, 0, loose=True) is not None
