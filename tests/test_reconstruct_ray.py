"""``meshcoder reconstruct --ray``: several inputs reconstructed on a local Ray instance."""

from __future__ import annotations

import json
import sys

import numpy as np
import pytest
import trimesh

from app.cli import main
from inference.pointcloud import PointCloud, sample_surface, save_points


def _cloud(path, mesh: trimesh.Trimesh) -> None:
    points, normals = sample_surface(np.asarray(mesh.vertices), np.asarray(mesh.faces), 2048, seed=3)
    save_points(path, PointCloud(points, normals))


def test_reconstruct_ray_without_ray_says_how_to_install(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)  # makes ``import ray`` fail as if it were not installed
    for name in ("a", "b"):
        _cloud(tmp_path / f"{name}.npz", trimesh.creation.box())
    code = main(["reconstruct", str(tmp_path / "a.npz"), str(tmp_path / "b.npz"), "-o", str(tmp_path / "out"),
                 "--ray", "local"])
    assert code == 2 and "needs the optional 'ray' package" in capsys.readouterr().err
    assert main(["reconstruct", str(tmp_path / "a.npz"), "--glb", str(tmp_path / "a.glb"), "--ray", "local"]) == 2
    assert "leave out --ray" in capsys.readouterr().err


@pytest.mark.slow
def test_reconstruct_many_inputs_on_a_local_ray_instance(tmp_path, capsys):
    pytest.importorskip("ray", reason="the optional 'ray' extra is not installed")
    _cloud(tmp_path / "slab.npz", trimesh.creation.box(extents=(2.0, 1.0, 0.3)))
    _cloud(tmp_path / "rod.npz", trimesh.creation.cylinder(radius=0.2, height=2.0))
    out = tmp_path / "out"
    args = ["reconstruct", str(tmp_path / "slab.npz"), str(tmp_path / "rod.npz"), "-o", str(out), "--single-part",
            "--budget", "2", "--json", "--ray", "local", "--workers", "2"]
    assert main(args) == 0
    summaries = json.loads(capsys.readouterr().out)
    assert [s["input"] for s in summaries] == [str(tmp_path / "slab.npz"), str(tmp_path / "rod.npz")]
    for s in summaries:
        code = (out / f"{tmp_path.joinpath(s['input']).stem}.py").read_text()
        assert code.startswith("import bpy") and s["iou"] > 0.5 and len(s["parts"]) == 1
    assert "primitive_type='cube'" in (out / "slab.py").read_text()
    (tmp_path / "bad.npz").write_bytes(b"not a cloud")
    assert main(["reconstruct", str(tmp_path / "slab.npz"), str(tmp_path / "bad.npz"), "-o", str(out),
                 "--ray", "local"]) == 2
    assert "bad.npz" in capsys.readouterr().err
