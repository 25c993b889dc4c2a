"""Scans in the evaluation and the fitting: ``meshcoder eval meshes --scan`` compares a program built from a
simulated scan with the whole mesh, and noise at 0.5 % of the diagonal does not add parts."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import trimesh

from app.cli import main
from inference.evaluate.results import RUN, read_results
from inference.evaluate.samples import mesh_samples
from inference.pointcloud import PointCloud, sample_surface, save_points
from inference.reconstruct import reconstruct
from inference.scan import ScanSettings


def test_scanned_mesh_samples_are_partial_without_normals_and_keep_the_whole_mesh(tmp_path):
    box = trimesh.creation.box(extents=(2.0, 1.0, 0.5))
    box.export(tmp_path / "box.stl")
    sphere = trimesh.creation.icosphere(subdivisions=3)
    points, normals = sample_surface(sphere.vertices, sphere.faces, 20000)
    save_points(tmp_path / "ball.npz", PointCloud(points, normals))
    settings = ScanSettings(views=2, noise=0.0, up="z")
    samples = {s.id: s for s in mesh_samples([tmp_path], n_points=4000, scan=settings)}
    scanned = samples["box.stl"]
    assert scanned.normals is None and scanned.part_ids is None
    p = scanned.points
    assert 1000 < len(p) <= 4000
    assert not np.any((p[:, 2] < -0.2499) & (np.abs(p[:, 0]) < 0.99) & (np.abs(p[:, 1]) < 0.49))  # Z up: no bottom
    assert len(scanned.reference[1]) == len(box.faces)  # compared with the whole mesh
    assert scanned.scan == {"views": 2, "elevation_deg": 30.0, "noise": 0.0, "up": "z", "normals": False}
    ball = samples["ball.npz"]
    assert len(ball.reference[0]) == 20000 and ball.reference[1] is None  # all the file's points
    assert ball.points[:, 2].min() > -0.85  # its normals culled the back faces


def test_eval_meshes_scan_records_the_settings_and_scores_against_the_whole_sphere(tmp_path, capsys):
    sphere = trimesh.creation.icosphere(subdivisions=3)
    sphere.export(tmp_path / "ball.obj")
    whole, scanned = tmp_path / "whole", tmp_path / "scanned"
    common = ["--method", "box", "--cd-points", "20000"]
    assert main(["eval", "meshes", str(tmp_path / "ball.obj"), *common, "-o", str(whole)]) == 0
    assert main(["eval", "meshes", str(tmp_path / "ball.obj"), *common, "--scan", "1", "--elevation", "60",
                 "--noise", "0.002", "-o", str(scanned)]) == 0
    row = read_results(scanned)[0]
    assert row["ok"] and row["scan"] == {"views": 1, "elevation_deg": 60.0, "noise": 0.002, "up": "y",
                                         "normals": False}
    assert "scan" not in read_results(whole)[0]
    run = json.loads((scanned / RUN).read_text())
    assert run["scan"]["views"] == 1 and "--scan 1 --elevation 60 --noise 0.002" in run["command"]
    # the box around one view's cap misses most of the ball: the whole ball is what it is judged against
    assert row["iou"] < read_results(whole)[0]["iou"] - 0.2
    # another scan's folder: the settings are part of an evaluation's identity, so it is not resumed into
    assert main(["eval", "meshes", str(tmp_path / "ball.obj"), *common, "--scan", "2", "-o", str(scanned)]) == 2
    assert "scan was" in capsys.readouterr().err


def test_eval_scan_refuses_a_bad_setting(tmp_path, capsys):
    trimesh.creation.box().export(tmp_path / "box.stl")
    assert main(["eval", "meshes", str(tmp_path / "box.stl"), "--method", "box", "--scan", "2", "--elevation", "95",
                 "-o", str(tmp_path / "r")]) == 2
    assert "elevation" in capsys.readouterr().err


@pytest.mark.worker
@pytest.mark.parametrize("shape", ["box", "cylinder"])
def test_noise_of_half_a_percent_does_not_add_parts(pool, shape):
    mesh = trimesh.creation.box((0.6, 0.3, 0.2)) if shape == "box" else trimesh.creation.cylinder(0.15, 0.5)
    points, _ = sample_surface(mesh.vertices, mesh.faces, 8000, seed=0)
    diagonal = float(np.linalg.norm(np.ptp(points, axis=0)))
    noisy = points + np.random.default_rng(1).normal(size=points.shape) * 0.005 * diagonal
    parts = [len(reconstruct(cloud, None, budget_s=4.0, deadline_s=math.inf, seed=0, pool=pool).parts)
             for cloud in (points, noisy)]
    assert parts[0] == parts[1] == 1
