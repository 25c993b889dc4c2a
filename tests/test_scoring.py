"""The one scorer (inference.scoring.score): the paper's figures on analytic cases, F-score and normal
consistency from the same samples, both normalisations, every kind of prediction and reference."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from inference.metrics import chamfer_distance, f_score, normal_consistency
from inference.pointcloud import sample_surface
from inference.scoring import ShapeScore, score, surface_points
from shape_api.executor.result import Part


def _mesh(m: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    return np.asarray(m.vertices), np.asarray(m.faces)


def test_cube_shifted_by_d_has_the_analytic_chamfer_distance_and_iou():
    # Unit cubes A and A + d·x: per unit area of A's surface, the x=0 face is d away, the x=1 face (inside B)
    # min(d, distance to its border), the four side faces (d - x) for x < d. Summed both ways and scaled by
    # A's box (longest side 1 -> 2, so distances double): CD = (4/3)·(2d² - (4/3)d³ + 2d⁴). Solid IoU (1-d)/(1+d).
    d = 0.25
    cube = trimesh.creation.box(extents=(1, 1, 1))
    shifted = cube.copy()
    shifted.apply_translation((d, 0, 0))
    result = score(_mesh(shifted), _mesh(cube))
    expected = 4 / 3 * (2 * d**2 - 4 / 3 * d**3 + 2 * d**4)
    assert result.cd == pytest.approx(expected, rel=0.01)
    assert result.iou_mode == "solid"
    assert result.iou == pytest.approx((1 - d) / (1 + d), abs=0.03)
    # Scaled by 2 the shift is 0.5 against tau 0.02: of each cube's surface only the four side faces' 1.5 of 2
    # shared (+ tau) lie near the other, 4/6 x 0.76 = 0.51, plus a tau-wide rim of the inner x face.
    assert result.precision == pytest.approx(result.recall, abs=0.02)
    assert result.fscore == pytest.approx(0.51, abs=0.02)


def test_concentric_spheres():
    # Every point of one sphere is |r2 - r1| from the other: CD = 2·(r2 - r1)² (GT radius 1 fits [-1,1]³ as is).
    inner = trimesh.creation.icosphere(subdivisions=5, radius=1.0)
    outer = trimesh.creation.icosphere(subdivisions=5, radius=1.1)
    result = score(_mesh(outer), _mesh(inner))
    assert result.cd == pytest.approx(2 * 0.1**2, rel=0.03)
    assert result.iou == pytest.approx(1 / 1.1**3, abs=0.03)
    assert result.fscore == 0.0  # 0.1 apart everywhere, tau 0.02
    assert result.normal_consistency == pytest.approx(1.0, abs=2e-3)  # the same radial normals


def test_identical_meshes_score_iou_1_and_cd_at_the_sampling_floor():
    cube = _mesh(trimesh.creation.box(extents=(2, 1, 0.5)))
    result = score(cube, cube)
    assert result.iou == 1.0 and result.iou_mode == "solid"
    assert 0 < result.cd < 3e-4  # two independent 100k samplings of one surface (scaled to [-1,1]³)
    assert result.fscore > 0.99 and result.normal_consistency > 0.99


def test_a_point_cloud_reference_uses_surface_occupancy_and_its_normals_when_given():
    cube = trimesh.creation.box(extents=(1, 1, 1))
    points, normals = sample_surface(cube.vertices, cube.faces, 20000, seed=1)
    result = score(_mesh(cube), (points, None))
    assert result.iou_mode == "surface" and result.iou > 0.8 and result.cd < 1e-3
    assert result.normal_consistency is None
    with_normals = score(_mesh(cube), points, normals)
    assert with_normals.cd == result.cd and with_normals.normal_consistency > 0.99
    crossed = score(_mesh(cube), points, np.roll(normals, 1, axis=1))  # every normal turned onto another axis
    assert crossed.normal_consistency < 0.1


def test_the_figures_are_the_metrics_of_the_same_samples():
    box = trimesh.creation.box(extents=(1.0, 0.6, 0.3))
    ball = trimesh.creation.icosphere(subdivisions=3, radius=0.45)
    result = score(_mesh(ball), _mesh(box), n_points=3000, seed=4, normalize="none", tau=0.05)
    ours, our_normals = sample_surface(ball.vertices, ball.faces, 3000, seed=4)
    theirs, their_normals = sample_surface(box.vertices, box.faces, 3000, seed=5)
    assert result.cd == pytest.approx(chamfer_distance(ours, theirs), rel=1e-9)
    assert (result.fscore, result.precision, result.recall) == pytest.approx(f_score(ours, theirs, 0.05))
    assert result.normal_consistency == pytest.approx(normal_consistency(ours, our_normals, theirs, their_normals))


def test_bbox_normalisation_makes_the_figures_independent_of_units_and_place():
    box = _mesh(trimesh.creation.box(extents=(1.0, 0.6, 0.3)))
    ball = _mesh(trimesh.creation.icosphere(subdivisions=3, radius=0.45))
    metres = score(ball, box, n_points=5000)
    moved = [(v * 1000.0 + [5.0, -3.0, 2.0], f) for v, f in (ball, box)]
    millimetres = score(*moved, n_points=5000)
    assert millimetres.cd == pytest.approx(metres.cd, rel=1e-4)
    assert millimetres.fscore == pytest.approx(metres.fscore, abs=1e-3) and millimetres.iou == metres.iou
    # Without normalisation the CD is in the caller's units: 1000² times the metres' (box longest side 1 -> 2: /4).
    raw = score(*moved, n_points=5000, normalize="none")
    assert raw.cd == pytest.approx(metres.cd / 4 * 1000.0**2, rel=1e-3)


def test_an_executed_runs_parts_are_merged_in_name_order():
    a = trimesh.creation.box(extents=(1, 1, 1))
    b = trimesh.creation.box(extents=(1, 1, 1))
    b.apply_translation((2.0, 0, 0))
    parts = {name: Part(m.vertices, m.faces) for name, m in (("b", b), ("a", a))}
    both = trimesh.util.concatenate([a, b])
    from_parts = score(parts, _mesh(both), n_points=4000, tau=0.1)  # 4000 samples lie ~0.04 apart here
    assert from_parts.iou == 1.0 and from_parts.fscore > 0.95
    assert score(parts, _mesh(both), n_points=4000, tau=0.1) == from_parts  # the same samples every time


def test_bad_input_is_named():
    cube = _mesh(trimesh.creation.box(extents=(1, 1, 1)))
    with pytest.raises(ValueError, match="normalize"):
        score(cube, cube, normalize="each")
    with pytest.raises(ValueError, match="tau"):
        score(cube, cube, tau=0.0)
    with pytest.raises(ValueError, match="no faces"):
        score((cube[0], np.zeros((0, 3), int)), cube)
    with pytest.raises(ValueError, match="points"):
        score(cube, np.zeros((0, 3)))
    with pytest.raises(ValueError, match="mesh_or_parts"):
        score("cube.obj", cube)
    with pytest.raises(ValueError, match="normals"):
        score(cube, cube[0], np.ones((3, 3)))


def test_as_dict_uses_the_report_names():
    cube = _mesh(trimesh.creation.box(extents=(1, 1, 1)))
    row = score(cube, cube, n_points=2000).as_dict()
    assert set(row) == {"cd", "iou", "iou_mode", "fscore", "precision", "recall", "normal_consistency"}
    assert isinstance(score(cube, cube, n_points=2000), ShapeScore)


def test_surface_points_of_a_cloud_is_a_sorted_subset_and_of_a_mesh_area_samples():
    cloud = np.random.default_rng(0).normal(size=(500, 3))
    picked = surface_points((cloud, None), 100, seed=3)
    assert len(picked) == 100 and np.all(np.isin(picked, cloud))
    assert surface_points((cloud, None), 1000) is not None and len(surface_points((cloud, None), 1000)) == 500
    cube = _mesh(trimesh.creation.box(extents=(1, 1, 1)))
    assert surface_points(cube, 64).shape == (64, 3)


def test_fscore_counts_surface_within_one_percent_of_the_longest_side():
    # Concentric spheres, ground truth radius 1 (already in [-1,1]³): every point of the 1.05 sphere is 0.05 > τ
    # from the truth, so its F-score at τ = 0.02 is 0; the same sphere sampled again (100,000 points, spacing
    # about 0.01) is within τ almost everywhere, and its normals agree with the truth's.
    truth = _mesh(trimesh.creation.icosphere(subdivisions=5, radius=1.0))
    same = score(truth, truth)
    far = score(_mesh(trimesh.creation.icosphere(subdivisions=5, radius=1.05)), truth)
    assert same.fscore > 0.99 and same.precision > 0.99 and same.recall > 0.99
    assert far.fscore == 0.0 and far.precision == far.recall == 0.0
    assert same.normal_consistency == pytest.approx(1.0, abs=0.01)
    assert far.normal_consistency == pytest.approx(1.0, abs=0.01)  # parallel surfaces: F-score sees the gap


def test_spurious_surface_lowers_precision_not_recall():
    # The program adds a plate far from the ground truth, a quarter of its area: those points are not within τ
    # of the reference (precision about 0.75), while all of the reference is still covered.
    cube = trimesh.creation.box(extents=(1, 1, 1))
    plate = trimesh.creation.box(extents=(1, 1, 0.01))
    plate.apply_translation((0, 0, 3.0))
    result = score(_mesh(trimesh.util.concatenate([cube, plate])), _mesh(cube))
    assert result.recall > 0.95 and result.precision < 0.8
    assert result.fscore == pytest.approx(2 * result.precision * result.recall / (result.precision + result.recall))
    assert score(_mesh(cube), (sample_surface(cube.vertices, cube.faces, 5000)[0], None)).normal_consistency is None
