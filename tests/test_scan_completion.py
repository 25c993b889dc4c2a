"""Completion by structure (issue 23): scans seen from one side come back as whole, closed solids, and each part
says how much of it is inferred. Real engine, real bpy; scans from ``inference.scan``, seeded."""

from __future__ import annotations

import math

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from inference.pointcloud import sample_surface
from inference.reconstruct.completion import coverage, mirror_planes
from inference.reconstruct.engine import reconstruct
from inference.reconstruct.fit.scoring import run_mesh, signed_volume
from inference.scan import ScanSettings, camera_positions, scan_mesh

BUDGET = 10.0


def _cylinder() -> trimesh.Trimesh:
    """Radius 0.3, height 1, axis +Y."""
    mesh = trimesh.creation.cylinder(radius=0.3, height=1.0, sections=128)
    mesh.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    return mesh


def _table() -> trimesh.Trimesh:
    """Two legs under a top: mirror-symmetric across x = 0."""
    parts = []
    for extents, centre in (((0.3, 0.8, 0.3), (-0.5, 0.4, 0.0)), ((0.3, 0.8, 0.3), (0.5, 0.4, 0.0)),
                            ((1.3, 0.15, 0.5), (0.0, 0.875, 0.0))):
        box = trimesh.creation.box(extents)
        box.apply_translation(centre)
        parts.append(box)
    return trimesh.util.concatenate(parts)


def _reconstructed(pool, mesh: trimesh.Trimesh, settings: ScanSettings, seed: int = 0, single_part: bool = False,
                   n: int = 4000):
    """The scan of ``mesh`` and its reconstruction (no deadline: the machine's load must not cut the search)."""
    cloud = scan_mesh(mesh.vertices, mesh.faces, n, settings, seed=seed)
    result = reconstruct(cloud.points, cloud.normals, up="y", budget_s=BUDGET, pool=pool, seed=0,
                         single_part=single_part, deadline_s=math.inf)
    assert result.run is not None and result.run.ok
    return cloud, result, run_mesh(result.run.parts)


def test_a_scan_leaves_the_directions_it_did_not_see_and_a_full_cloud_none():
    cylinder = _cylinder()
    _, normals = sample_surface(cylinder.vertices, cylinder.faces, 8000)
    assert not coverage(normals).partial
    cloud = scan_mesh(cylinder.vertices, cylinder.faces, 4000,
                      ScanSettings(views=1, elevation_deg=0.0, noise=0.005, keep_normals=True), seed=1)
    seen = coverage(cloud.normals)
    toward = cloud.normals.mean(axis=0)
    toward /= np.linalg.norm(toward)
    assert seen.unseen(-toward[None])[0] and not seen.unseen(toward[None])[0]


def test_a_cylinder_seen_from_one_side_comes_back_whole(pool):
    cloud, result, mesh = _reconstructed(pool, _cylinder(), ScanSettings(views=1, elevation_deg=0.0, noise=0.005,
                                                                        keep_normals=True), seed=1,
                                      single_part=True)
    low, high = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    seen_depth = np.ptp(cloud.points, axis=0)
    assert min(seen_depth[0], seen_depth[2]) < 0.4  # the scan saw about half of the round section
    diameter = high[[0, 2]] - low[[0, 2]]
    assert np.all(np.abs(diameter / 0.6 - 1.0) < 0.03), diameter  # the whole section, radius within 3 %
    assert abs((high[1] - low[1]) - 1.0) < 0.05
    assert abs(signed_volume(mesh) / (np.pi * 0.09) - 1.0) < 0.1  # a closed solid of the cylinder's volume
    assert max(p.inferred_share for p in result.parts) > 0.2  # the back is said to be inferred


def test_a_box_seen_from_above_comes_back_whole_on_its_support_plane(pool):
    box = trimesh.creation.box((1.0, 0.4, 0.6))
    box.apply_translation([0.0, 0.2, 0.0])
    cloud, result, mesh = _reconstructed(pool, box, ScanSettings(views=1, elevation_deg=50.0, noise=0.005,
                                                                 keep_normals=True), seed=2,
                                      single_part=True)
    assert cloud.points[:, 1].min() < 0.02  # the support plane: the lowest seen points
    assert np.allclose(mesh.vertices.min(axis=0), [-0.5, 0.0, -0.3], atol=0.03)
    assert np.allclose(mesh.vertices.max(axis=0), [0.5, 0.4, 0.3], atol=0.03)
    assert abs(signed_volume(mesh) / 0.24 - 1.0) < 0.1


def test_a_long_plate_has_its_two_mirror_planes_and_no_others():
    """A long flat face matches much of its reflection across planes turned 20-40 degrees from its true ones
    (0.46-0.70 of the points here, before the relative bar): such planes mirrored a scanned tray's rim into
    the air. Only the two that match as well as the best are the object's."""
    for size in ((1.0, 0.06, 0.38), (1.0, 0.04, 0.3), (1.0, 0.1, 0.5)):
        slab = trimesh.creation.box(size)
        points, _ = sample_surface(slab.vertices, slab.faces, 8000, seed=0)
        planes = mirror_planes(points.astype(np.float64), np.array([0.0, 1.0, 0.0]), 0.01)
        assert len(planes) == 2
        assert sorted(np.round(np.abs(p.normal), 3).tolist() for p in planes) == [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]


def test_a_mirror_symmetric_object_seen_from_one_side_comes_back_symmetric(pool):
    settings = ScanSettings(views=1, elevation_deg=20.0, noise=0.005, keep_normals=True)
    table = _table()
    # turn the table so that the camera looks nearly along its legs' row: the near leg hides most of the far one
    camera = camera_positions(np.zeros(3), 1.0, settings, seed=3)[0]
    azimuth = np.arctan2(-camera[2], camera[0]) + np.radians(25.0)
    table.apply_transform(trimesh.transformations.rotation_matrix(azimuth, [0, 1, 0]))
    normal = trimesh.transformations.rotation_matrix(azimuth, [0, 1, 0])[:3, :3] @ [1.0, 0.0, 0.0]
    cloud, result, mesh = _reconstructed(pool, table, settings, seed=3, n=2500)
    planes = mirror_planes(cloud.points.astype(np.float64), np.array([0.0, 1.0, 0.0]), 0.01)
    assert any(abs(plane.normal @ normal) > 0.98 for plane in planes)  # the plane across the legs' row
    samples, _ = sample_surface(mesh.vertices, mesh.faces, 4000, seed=0)
    reflected = samples - 2.0 * (samples @ normal)[:, None] * normal
    distance, _ = cKDTree(samples).query(reflected)
    # the program's solid is (mostly) its own mirror image: 82 % of its surface within 0.05 of its reflection,
    # 61 % before the mirrored completion (the unseen leg left out); the rest is the decomposition's split top
    assert np.mean(distance < 0.05) > 0.75
    assert any(c.source == "mirrored" for p in result.parts for c in p.candidates[:1])
    assert any(p.inferred_share > 0.9 and len(p.point_indices) == 0 for p in result.parts)
