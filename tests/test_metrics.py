"""inference.metrics on analytic cases: Chamfer offsets, bbox normalisation, point-mesh distance, voxel IoU."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from inference.metrics import (
    bbox_frame,
    chamfer_distance,
    f_score,
    normal_consistency,
    normalize_by_bbox,
    point_to_mesh_distance,
    voxel_iou,
)
from inference.pointcloud import PointCloud, sample_surface


def _box(low, high) -> trimesh.Trimesh:
    low, high = np.asarray(low, float), np.asarray(high, float)
    box = trimesh.creation.box(extents=high - low)
    box.apply_translation((low + high) / 2)
    return box


def _grid_square(n: int, z: float = 0.0) -> np.ndarray:
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    return np.stack([u.ravel(), v.ravel(), np.full(u.size, z)], axis=1)


# ------------------------------------------------------------------------------------------- Chamfer

def test_chamfer_identical_is_zero():
    points = np.random.default_rng(0).normal(size=(5000, 3))
    assert chamfer_distance(points, points) == 0.0


def test_chamfer_parallel_offset_is_twice_offset_squared():
    a = _grid_square(200)
    for offset in (0.01, 0.05, 0.2):
        b = a + [0, 0, offset]
        assert chamfer_distance(a, b) == pytest.approx(2 * offset ** 2, rel=1e-9)


def test_chamfer_random_samples_of_offset_planes():
    # Independent dense random samples: the in-plane spacing adds a little on top of 2 * offset^2.
    rng = np.random.default_rng(1)
    a = np.column_stack([rng.random((100_000, 2)), np.zeros(100_000)])
    b = np.column_stack([rng.random((100_000, 2)), np.full(100_000, 0.1)])
    assert chamfer_distance(a, b) == pytest.approx(2 * 0.1 ** 2, rel=0.02)


def test_chamfer_matches_brute_force_and_is_symmetric():
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(300, 3)), rng.normal(size=(200, 3)) + 0.3
    d2 = ((a[:, None] - b[None]) ** 2).sum(axis=2)
    expected = d2.min(axis=1).mean() + d2.min(axis=0).mean()
    assert chamfer_distance(a, b) == pytest.approx(expected, rel=1e-12)
    assert chamfer_distance(b, a) == pytest.approx(expected, rel=1e-12)


def test_chamfer_bad_input_names_argument():
    with pytest.raises(ValueError, match=r"chamfer_distance\(\): argument 'b' must be a non-empty \(N,3\) array"):
        chamfer_distance(np.zeros((3, 3)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="argument 'a' has non-finite"):
        chamfer_distance(np.full((3, 3), np.nan), np.zeros((3, 3)))


# ------------------------------------------------------------------------------------ normalisation

def test_normalize_by_bbox():
    points = np.array([[1.0, 2.0, 3.0], [3.0, 3.0, 3.5], [2.0, 6.0, 4.0]])
    normalized = normalize_by_bbox(points)
    np.testing.assert_allclose(normalized.min(axis=0) + normalized.max(axis=0), 0, atol=1e-12)
    assert np.ptp(normalized, axis=0).max() == pytest.approx(2.0)
    np.testing.assert_allclose(normalized[2], [0.0, 1.0, 0.25])  # y spans 2..6 (longest): scale 1/2
    other = normalize_by_bbox(points + 1.0, reference=points)
    np.testing.assert_allclose(other - normalized, 0.5)  # moved by A's frame: the offset is scaled too
    centre, scale = bbox_frame(points)
    np.testing.assert_allclose(centre, [2.0, 4.0, 3.5])
    assert scale == pytest.approx(0.5)
    with pytest.raises(ValueError, match="zero-size bounding box"):
        normalize_by_bbox(np.ones((4, 3)))


def test_normalized_chamfer_is_scale_invariant():
    rng = np.random.default_rng(3)
    a, b = rng.random((2000, 3)), rng.random((2000, 3)) * 0.9
    cd = chamfer_distance(normalize_by_bbox(a), normalize_by_bbox(b, reference=a))
    cd_scaled = chamfer_distance(normalize_by_bbox(a * 7 + 3), normalize_by_bbox(b * 7 + 3, reference=a * 7 + 3))
    assert cd == pytest.approx(cd_scaled, rel=1e-9)


# --------------------------------------------------------------------------------- point to mesh

def test_point_to_mesh_distance_square_analytic():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    points = np.array([[0.5, 0.5, 0.3], [0.2, 0.9, -2.0], [2.0, 0.5, 0.0], [2.0, 2.0, 1.0], [0.5, -1.0, 1.0]])
    expected = [0.3, 2.0, 1.0, np.sqrt(3.0), np.sqrt(2.0)]
    np.testing.assert_allclose(point_to_mesh_distance(points, vertices, faces), expected, rtol=1e-12)


def test_point_to_mesh_distance_matches_brute_force():
    from inference.metrics import _point_triangle_distance

    # Mixed triangle sizes (a big ground quad plus a fine sphere) exercise the size groups.
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.3)
    ground = trimesh.Trimesh([[-5, -5, -1], [5, -5, -1], [5, 5, -1], [-5, 5, -1]], [[0, 1, 2], [0, 2, 3]])
    mesh = trimesh.util.concatenate([sphere, ground])
    points = np.random.default_rng(4).normal(size=(400, 3))
    tri = mesh.vertices[mesh.faces]
    brute = np.array([_point_triangle_distance(np.repeat(p[None], len(tri), 0), tri).min() for p in points])
    got = point_to_mesh_distance(points, mesh.vertices, mesh.faces, chunk=128)
    np.testing.assert_allclose(got, brute, rtol=1e-12, atol=1e-15)


def test_point_to_mesh_distance_surface_samples_are_on_it():
    box = _box([0, 0, 0], [1, 2, 3])
    points, _ = sample_surface(box.vertices, box.faces, 1000)
    assert point_to_mesh_distance(points, box.vertices, box.faces).max() < 1e-6


def test_point_to_mesh_distance_bad_faces():
    with pytest.raises(ValueError, match=r"point_to_mesh_distance\(\): argument 'faces' indexes vertices outside"):
        point_to_mesh_distance(np.zeros((1, 3)), np.eye(3), [[0, 1, 5]])


# ---------------------------------------------------------------------------------------- voxel IoU

def test_iou_cube_and_shifted_cube_exact():
    # The joint box is 1.5 long: cells of 1.5/32. Cube a spans cells 0..21 along x (its face at x = 1 lies
    # inside cell 21, a surface voxel; centres up to cell 20 are inside), cube b cells 10..31: 12 of 32.
    a = _box([0, 0, 0], [1, 1, 1])
    b = _box([0.5, 0, 0], [1.5, 1, 1])
    assert voxel_iou(a, b) == (12 / 32, "solid")
    # Cells of 1.5/64: a spans 0..42, b 21..63.
    assert voxel_iou((a.vertices, a.faces), (b.vertices, b.faces), resolution=64) == (22 / 64, "solid")
    assert voxel_iou(a, a) == (1.0, "solid")


def test_iou_disjoint_cubes_is_zero():
    assert voxel_iou(_box([0, 0, 0], [1, 1, 1]), _box([2, 0, 0], [3, 1, 1])) == (0.0, "solid")


def test_iou_sphere_in_cube_tends_to_pi_over_6():
    # A filled voxelisation holds the cells the surface touches: the sphere is about half a cell too big,
    # and the excess shrinks with the cell.
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=0.5)
    cube = _box([-0.5, -0.5, -0.5], [0.5, 0.5, 0.5])
    excess = []
    for resolution in (32, 64, 128):
        iou, mode = voxel_iou(sphere, cube, resolution=resolution)
        assert mode == "solid"
        excess.append(iou - np.pi / 6)
    assert 0 < excess[2] < excess[1] < excess[0] < 0.08
    assert excess[2] < 0.02


def test_iou_fills_overlapping_components_as_union():
    # Two overlapping closed boxes in one mesh: parity alone would hollow out their overlap.
    pair = trimesh.util.concatenate([_box([0, 0, 0], [1, 1, 1]), _box([0.5, 0, 0], [1.5, 1, 1])])
    assert voxel_iou(pair, _box([0, 0, 0], [1.5, 1, 1])) == (1.0, "solid")


def test_iou_unwelded_triangle_soup_is_still_watertight():
    box = _box([0, 0, 0], [1, 1, 1])
    soup = (box.vertices[box.faces].reshape(-1, 3), np.arange(36).reshape(12, 3))  # STL-style: no shared vertices
    assert voxel_iou(soup, box) == (1.0, "solid")


def test_iou_closed_parts_that_share_an_edge_stay_solid():
    # Welded, the shared edge borders four faces: still closed, so the pair is filled, not read as a surface.
    pair = trimesh.util.concatenate([_box([0, 0, 0], [1, 1, 1]), _box([1, 1, 0], [2, 2, 1])])
    iou, mode = voxel_iou(pair, _box([0, 0, 0], [1, 1, 1]))
    assert mode == "solid" and iou == pytest.approx(0.5, abs=0.03)
    open_pair = trimesh.Trimesh(pair.vertices, pair.faces[1:], process=False)  # one triangle gone: open edges
    assert voxel_iou(open_pair, pair)[1] == "surface"


def test_iou_fills_a_doubled_shell_once():
    # A zero-thickness solidify: every face twice, the copy reversed. Both copies cancel each ray's crossing.
    box = _box([0, 0, 0], [1, 1, 1])
    doubled = trimesh.Trimesh(np.concatenate([box.vertices, box.vertices]),
                              np.concatenate([box.faces, box.faces[:, ::-1] + len(box.vertices)]), process=False)
    assert voxel_iou(doubled, box) == (1.0, "solid")


def test_iou_boxes_that_share_a_face_are_never_filled_hollow():
    low, tall = _box([0, 0, 0], [1, 1, 1]), _box([0, 0, 0], [1, 1, 2])
    # The upper box mirrored from the lower through z = 1: the shared square's triangles coincide, one copy is
    # dropped as a doubled shell's would be, and its edges then border three faces: not read as closed.
    mirrored = trimesh.Trimesh(low.vertices * [1, 1, -1] + [0, 0, 2], low.faces[:, ::-1], process=False)
    assert voxel_iou(trimesh.util.concatenate([low, mirrored]), tall)[1] == "surface"
    # Shared squares triangulated crosswise (a moved copy) keep every edge even: closed, and filled through.
    moved = trimesh.Trimesh(low.vertices + [0, 0, 1], low.faces, process=False)
    assert voxel_iou(trimesh.util.concatenate([low, moved]), tall) == (1.0, "solid")


def test_iou_open_mesh_uses_surface_occupancy():
    box = _box([0, 0, 0], [1, 1, 1])
    open_box = trimesh.Trimesh(box.vertices, box.faces[2:], process=False)  # one side removed
    iou, mode = voxel_iou(open_box, box)
    assert mode == "surface"
    # Surface voxels of a 32-cell cube: 32^3 - 30^3 = 5768; the open box misses the 30x30 of one face.
    assert iou == pytest.approx((5768 - 900) / 5768, abs=0.01)


def test_iou_point_clouds_use_surface_occupancy():
    box = _box([0, 0, 0], [1, 1, 1])
    points, normals = sample_surface(box.vertices, box.faces, 200_000, seed=1)
    iou, mode = voxel_iou(PointCloud(points, normals), box)
    assert mode == "surface" and iou > 0.99
    half = points[points[:, 0] < 0.5]
    iou_half, _ = voxel_iou(half, box)
    assert 0.35 < iou_half < 0.65


def test_iou_thin_plate_counts_wherever_it_falls_on_the_grid():
    # A plate 0.01 thick (a fifth of a cell) holds no voxel centre here: it must still count, and moving it
    # by less than its thickness inside its layer of cells must not change the score.
    cube = _box([0, 0, 0], [1, 1, 1])
    plate = trimesh.util.concatenate([cube, _box([0, 1.5, 0], [1, 1.51, 1])])
    moved = trimesh.util.concatenate([cube, _box([0, 1.506, 0], [1, 1.516, 1])])
    assert voxel_iou(plate, moved) == (1.0, "solid")
    iou, mode = voxel_iou(plate, cube)
    assert mode == "solid" and iou == pytest.approx(22 ** 3 / (22 ** 3 + 22 * 22), abs=0.01)


def test_iou_bad_arguments():
    box = _box([0, 0, 0], [1, 1, 1])
    with pytest.raises(ValueError, match=r"voxel_iou\(\): argument 'resolution' must be a positive int"):
        voxel_iou(box, box, resolution=0)
    with pytest.raises(ValueError, match="argument 'b_mesh' must be a non-empty"):
        voxel_iou(box, np.zeros((0, 3)))
    with pytest.raises(ValueError, match="zero-size bounding box"):
        voxel_iou(np.zeros((3, 3)), np.zeros((2, 3)))


def test_f_score_counts_points_within_tau_both_ways():
    ref = np.random.default_rng(0).random((2000, 3))
    near = ref + np.array([0.005, 0.0, 0.0])
    assert f_score(near, ref, 0.02) == (1.0, 1.0, 1.0)
    # Half of the program's surface lies far from every reference point: precision halves, recall stays.
    spurious = np.vstack([ref, ref + 10.0])
    f, precision, recall = f_score(spurious, ref, 0.02)
    assert precision == 0.5 and recall == 1.0 and abs(f - 2 / 3) < 1e-12
    with pytest.raises(ValueError, match="tau"):
        f_score(ref, ref, 0.0)


def test_normal_consistency_is_unsigned_and_sees_crossed_normals():
    rng = np.random.default_rng(1)
    points = rng.random((500, 3))
    up = np.tile([0.0, 0.0, 1.0], (500, 1))
    assert normal_consistency(points, up, points, -up) == pytest.approx(1.0)
    sideways = np.tile([1.0, 0.0, 0.0], (500, 1))
    assert normal_consistency(points, up, points, sideways) == pytest.approx(0.0)
    with pytest.raises(ValueError, match="a_normals"):
        normal_consistency(points, up[:10], points, up)
