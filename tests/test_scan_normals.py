"""Normals from noisy, partial clouds (inference.reconstruct.geometry.normals) and the noise the input stage
measures (inference.reconstruct.inputs.cloud)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from inference.reconstruct.geometry.normals import estimate_normals, measure_noise
from inference.reconstruct.inputs.cloud import prepare
from inference.reconstruct.result import ReconstructionError
from inference.scan import ScanSettings, mesh_scan


def _hemisphere(n: int, noise: float, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """A unit upper hemisphere's points with Gaussian noise of ``noise`` times its diagonal, and the true normals."""
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(2 * n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    u = u[u[:, 1] > 0][:n]
    diagonal = 3.0  # the box 2 x 1 x 2
    return u + rng.normal(size=u.shape) * noise * diagonal, u


def _angles(estimated: np.ndarray, true: np.ndarray) -> tuple[float, float]:
    """Mean unsigned angle in degrees, and the share pointing the wrong way."""
    dot = np.einsum("ij,ij->i", estimated, true)
    return float(np.degrees(np.arccos(np.clip(np.abs(dot), 0.0, 1.0))).mean()), float(np.mean(dot < 0))


def test_normals_of_a_noisy_hemisphere_point_outward():
    points, true = _hemisphere(6000, 0.005)
    normals = estimate_normals(points)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-9)
    mean, flipped = _angles(normals, true)
    assert flipped < 0.005
    assert mean < 6.0  # a 16-neighbour PCA at this noise is off by about 8 degrees


def test_the_noise_measure_follows_the_noise():
    clean, _ = _hemisphere(6000, 0.0)
    noisy, _ = _hemisphere(6000, 0.005)
    quiet, loud = measure_noise(clean), measure_noise(noisy)
    assert quiet.noise < 0.2 * loud.noise
    assert 0.5 * 0.015 < loud.noise < 1.5 * 0.015  # the normal component of a 0.015 deviation
    assert quiet.spacing > 0


def test_a_scan_gets_normals_facing_its_viewpoints_or_out_of_its_hull():
    box = trimesh.creation.box((0.4, 0.3, 0.2))
    scan = mesh_scan(box.vertices, box.faces, 8000, ScanSettings(views=3, noise=0.005, up="z", keep_normals=True),
                     seed=1)
    points = scan.cloud.points.astype(np.float64)
    for viewpoints in (None, scan.viewpoints):
        mean, flipped = _angles(estimate_normals(points, viewpoints=viewpoints), scan.cloud.normals)
        assert flipped < 0.01 and mean < 10.0


def test_the_input_stage_measures_noise_and_orients_toward_the_viewpoints():
    box = trimesh.creation.box((4.0, 3.0, 2.0))
    scan = mesh_scan(box.vertices, box.faces, 6000, ScanSettings(views=2, noise=0.005, up="z", keep_normals=True),
                     seed=2)
    work = prepare(scan.cloud.points, up="z", viewpoints=scan.viewpoints)
    true = scan.cloud.normals[work.source] @ np.asarray(work.to_work.R).T
    assert _angles(work.normals, true)[1] < 0.01
    assert 0.0 < work.noise.noise < 0.01  # working units: the longest side is 1
    clean = prepare(mesh_scan(box.vertices, box.faces, 6000, ScanSettings(views=2, noise=0.0, up="z"), seed=2)
                    .cloud.points, up="z")
    assert clean.noise.noise < 0.3 * work.noise.noise


@pytest.mark.parametrize("viewpoints, match", [(np.zeros((5, 3)), "shape"), (np.array([0.0, np.nan, 1.0]), "NaN"),
                                               ("here", "numbers")])
def test_bad_viewpoints_name_the_problem(viewpoints, match):
    points = np.random.default_rng(0).normal(size=(100, 3))
    with pytest.raises(ReconstructionError, match=match):
        prepare(points, viewpoints=viewpoints)


def _table() -> trimesh.Trimesh:
    """A table: a 1 x 0.04 x 0.6 top on four round legs (separate meshes, as a model's parts are)."""
    top = trimesh.creation.box((1.0, 0.04, 0.6))
    top.apply_translation((0.0, 0.5, 0.0))
    parts = [top]
    for x, z in [(0.42, 0.24), (-0.42, 0.24), (0.42, -0.24), (-0.42, -0.24)]:
        leg = trimesh.creation.cylinder(0.03, 0.48, sections=32)
        leg.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, (1, 0, 0)))
        leg.apply_translation((x, 0.24, z))
        parts.append(leg)
    return trimesh.util.concatenate(parts)


def test_a_whole_table_without_normals_has_its_top_facing_down_underneath():
    """Inside the convex hull (under the top, between the legs) only the virtual cameras below tell which way
    a face looks: before them 5.9 % of the underside (2.1 % of all points) faced up; now 0.1 % (0.7 %)."""
    mesh = _table()
    points, faces = trimesh.sample.sample_surface(mesh, 16000, seed=0)
    true = mesh.face_normals[faces]
    dot = np.einsum("ij,ij->i", estimate_normals(np.asarray(points, dtype=np.float64)), true)
    underside = (true[:, 1] < -0.9) & (points[:, 1] > 0.4)
    assert np.mean(dot[underside] < 0) < 0.01
    assert np.mean(dot < 0) < 0.015
