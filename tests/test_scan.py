"""The scan simulator: what views on a ring see of a surface, with range noise, seeded."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

from inference.scan import ScanSettings, camera_positions, scan_mesh

ROOT = Path(__file__).resolve().parents[1]


def _sphere() -> trimesh.Trimesh:
    return trimesh.creation.icosphere(subdivisions=4, radius=1.0)


def test_views_above_the_horizon_never_see_the_underside():
    sphere = _sphere()
    cloud = scan_mesh(sphere.vertices, sphere.faces, 8000, ScanSettings(views=3, noise=0.0), seed=0)
    y = cloud.points[:, 1]
    assert cloud.normals is None
    assert y.min() > -0.85  # the bottom cap faces away from every camera
    assert y.max() > 0.99  # the top is seen
    assert np.abs(np.linalg.norm(cloud.points, axis=1) - 1.0).max() < 2e-3  # on the surface without noise


def test_the_up_axis_turns_the_ring():
    sphere = _sphere()
    cloud = scan_mesh(sphere.vertices, sphere.faces, 8000, ScanSettings(views=3, noise=0.0, up="z"), seed=0)
    assert cloud.points[:, 2].min() > -0.85 and cloud.points[:, 1].min() < -0.95
    cameras = camera_positions(np.zeros(3), 1.0, ScanSettings(views=4, elevation_deg=30.0, up="-z"))
    assert np.allclose(cameras[:, 2], -2.5 * np.sin(np.radians(30.0)))


def test_a_box_behind_a_wall_is_hidden_from_one_view():
    wall = trimesh.creation.box((4.0, 4.0, 0.2))
    hidden = trimesh.creation.box((0.5, 0.5, 0.5), transform=trimesh.transformations.translation_matrix([0, 0, -1]))
    scene = trimesh.util.concatenate([wall, hidden])
    # One view straight on from +Z (elevation 90 would sit on the pole; turn the up axis to Y and look along it
    # instead: a ring view at elevation 89 degrees above the horizon of +Z looks down -Z).
    settings = ScanSettings(views=1, elevation_deg=89.0, noise=0.0, up="z")
    cloud = scan_mesh(scene.vertices, scene.faces, 20000, settings, seed=0)
    assert np.sum(cloud.points[:, 2] < -0.5) == 0
    assert np.sum(cloud.points[:, 2] > 0.09) > 1000


def test_noise_grows_with_the_setting_and_is_seeded():
    sphere = _sphere()
    radial = {}
    for noise in (0.0025, 0.01):
        cloud = scan_mesh(sphere.vertices, sphere.faces, 8000, ScanSettings(noise=noise), seed=3)
        radial[noise] = np.std(np.linalg.norm(cloud.points, axis=1) - 1.0)
    assert 3.0 < radial[0.01] / radial[0.0025] < 5.0
    diagonal = 2.0 * np.sqrt(3.0)
    assert radial[0.01] < 0.01 * diagonal  # along the rays, so at most the full sigma on the surface normal
    first = scan_mesh(sphere.vertices, sphere.faces, 4000, ScanSettings(), seed=7).points
    again = scan_mesh(sphere.vertices, sphere.faces, 4000, ScanSettings(), seed=7).points
    other = scan_mesh(sphere.vertices, sphere.faces, 4000, ScanSettings(), seed=8).points
    assert np.array_equal(first, again) and not np.array_equal(first, other)


def test_normals_are_kept_only_when_asked():
    sphere = _sphere()
    cloud = scan_mesh(sphere.vertices, sphere.faces, 2000, ScanSettings(noise=0.0, keep_normals=True), seed=0)
    outward = np.einsum("ij,ij->i", cloud.normals, cloud.points / np.linalg.norm(cloud.points, axis=1)[:, None])
    assert outward.min() > 0.95


@pytest.mark.parametrize("bad, match", [(dict(views=0), "views"), (dict(elevation_deg=90.0), "elevation"),
                                        (dict(noise=-0.1), "noise"), (dict(up="w"), "up axis")])
def test_bad_settings_name_the_value(bad, match):
    with pytest.raises(Exception, match=match):
        ScanSettings(**bad)


def test_sample_scan_writes_a_partial_cloud_without_normals(tmp_path):
    mesh = tmp_path / "box.stl"
    trimesh.creation.box((0.4, 0.3, 0.2)).export(mesh)
    out = tmp_path / "scan.npz"
    done = subprocess.run([sys.executable, "-m", "app.cli", "sample", str(mesh), "-n", "4000", "--scan", "2",
                           "--up", "z", "--noise", "0", "-o", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    with np.load(out) as data:
        assert "normals" not in data.files
        points = data["points"]
    assert 1000 < len(points) <= 4000
    underside = (points[:, 2] < -0.0999) & (np.abs(points[:, 0]) < 0.19) & (np.abs(points[:, 1]) < 0.14)
    assert not underside.any()  # Z is up: no view sees the bottom face
