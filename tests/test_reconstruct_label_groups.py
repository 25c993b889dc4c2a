"""Adjacent parts of one label that one executed program explains become one part (a lamp's shade, a box's faces)."""

from __future__ import annotations

import numpy as np
from executed_clouds import executed_cloud
from scipy.spatial import cKDTree

from inference.reconstruct.decompose.label_groups import join_label_groups, label_groups
from inference.reconstruct.fit.scoring import run_mesh
from inference.reconstruct.inputs.cloud import prepare
from shape_api.program import HEADER

POLE = """\
create_circle(name='circle_1', radius=0.012, center='MEDIAN')
create_curve(name='pole', profile_name='circle_1', control_points=[[0.0, -0.5, 0.0], [0.0, 0.25, 0.0]], \
handle_type=[1, 1, 1, 1], thickness=0.0, fill_caps='both')
"""
SHADE = """\
create_curve(name='curve_2', control_points=[[0.3, 0.0, 0.0], [0.14, 0.3, 0.0]], handle_type=[1, 1, 1, 1])
bezier_rotation(name='shade', profile_name='curve_2', location=[0.0, 0.2, 0.0], rotation=[0.707, -0.707, 0.0, 0.0], \
thickness=0.006)
"""
BOXES = """\
create_primitive(name='a', primitive_type='cube', location=[0.0, 0.0, 0.0], scale=[0.3, 0.05, 0.2])
create_primitive(name='b', primitive_type='cube', location=[0.0, 0.2, -0.18], scale=[0.3, 0.15, 0.02])
"""


def _closed(mesh) -> bool:
    _, inverse = np.unique(mesh.vertices.astype(np.float32), axis=0, return_inverse=True)
    welded = inverse.reshape(-1)[mesh.faces]
    edges = np.sort(welded[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    _, counts = np.unique(edges[edges[:, 0] != edges[:, 1]], axis=0, return_counts=True)
    return len(counts) > 0 and bool(np.all(counts == 2))


def _spacing(points: np.ndarray) -> float:
    return float(np.median(cKDTree(points).query(points, k=2)[0][:, 1]))


def test_a_shade_cut_into_patches_comes_back_as_one_closed_revolution(pool):
    shade, shade_n = executed_cloud(pool, SHADE, 10000)
    pole, pole_n = executed_cloud(pool, POLE, 3000, seed=1)
    work = prepare(np.vstack([shade, pole]), np.vstack([shade_n, pole_n]))
    from_shade = work.source < len(shade)
    angle = np.arctan2(work.points[:, 2], work.points[:, 0])
    ids = np.where(from_shade, np.floor((angle + np.pi) / (2 * np.pi) * 7).astype(int) % 7, 7)
    labels = {k: "lamp shade" for k in range(7)} | {7: "lamp pole"}
    assert label_groups(work.points, ids, labels, 0) == [("lamp shade", list(range(7)))]
    out = join_label_groups(work.points, work.normals, ids, labels, pool, 0, _spacing(work.points))
    assert len(out.verified) == 1
    (new, (family, code)), = out.verified.items()
    assert family == "revolution"
    assert out.labels_of[new] == "lamp shade"
    assert np.mean(out.ids[from_shade] == new) >= 0.95  # the patches are one part
    assert np.all(out.ids[~from_shade] == 7)  # the pole is left alone
    run = pool.map([HEADER + code])[0]
    assert run.ok, run.error
    mesh = run_mesh(run.parts)
    assert _closed(mesh)  # one closed wall, not open strips
    dist, _ = cKDTree(mesh.vertices).query(work.points[from_shade])
    assert np.percentile(dist, 90) < 0.02


def test_faces_of_one_box_come_back_as_the_box(pool):
    """A box's points cut into its six faces, all labelled alike (a body behind its drawers): one box."""
    box = "create_primitive(name='a', primitive_type='cube', scale=[0.3, 0.12, 0.2])\n"
    points, normals = executed_cloud(pool, box, 8000)
    work = prepare(points, normals)
    axis = np.argmax(np.abs(work.normals), axis=1)
    ids = 2 * axis + (work.normals[np.arange(len(axis)), axis] > 0)
    labels = {k: "body" for k in range(6)}
    out = join_label_groups(work.points, work.normals, ids, labels, pool, 0, _spacing(work.points))
    assert len(out.verified) == 1
    (new, (family, code)), = out.verified.items()
    assert family == "box" and np.mean(out.ids == new) >= 0.98
    mesh = run_mesh(pool.map([HEADER + code])[0].parts)
    extent = np.ptp(mesh.vertices, axis=0)
    assert np.allclose(np.sort(extent), np.sort(np.ptp(work.points, axis=0)), rtol=0.03)


def test_a_row_of_cushions_is_not_read_as_one_slab(pool):
    """Three cushions side by side with narrow gaps: one box around the row lies near the points, but their
    inner faces (about a fifth of the points) are far from it, so the row stays three parts."""
    code = "".join(f"create_primitive(name='c{i}', primitive_type='cube', location=[{0.42 * i}, 0.0, 0.0], "
                   f"scale=[0.2, 0.12, 0.3])\n" for i in (-1, 0, 1))
    points, normals = executed_cloud(pool, code, 9000)
    work = prepare(points, normals)
    ids = np.digitize(work.points[:, 0], np.quantile(work.points[:, 0], [1 / 3, 2 / 3]))
    labels = {k: "seat cushion" for k in range(3)}
    assert label_groups(work.points, ids, labels, 0) == [("seat cushion", [0, 1, 2])]
    out = join_label_groups(work.points, work.normals, ids, labels, pool, 0, _spacing(work.points))
    assert out.verified == {} and np.array_equal(out.ids, ids)


def test_an_l_of_two_boxes_of_one_label_stays_two_parts(pool):
    points, normals = executed_cloud(pool, BOXES, 8000)
    work = prepare(points, normals)
    ids = (work.points[:, 1] > work.points[:, 1].mean() + 0.05).astype(int)
    labels = {0: "panel", 1: "panel"}
    assert label_groups(work.points, ids, labels, 0) == [("panel", [0, 1])]  # proposed, then refused
    out = join_label_groups(work.points, work.normals, ids, labels, pool, 0, _spacing(work.points))
    assert out.verified == {} and np.array_equal(out.ids, ids)
