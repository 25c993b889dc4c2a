import json

import numpy as np
import pytest

from inference.meshcoder_dataset import DatasetError, read_records

SCRIPT = "from bpy_lib import *\ndelete_all()\ncreate_primitive(name='a_1', primitive_type='cube')\n"


def write_dataset(tmp_path, rows, extra_lines=()):
    path = tmp_path / "train.jsonl"
    lines = [json.dumps(r) for r in rows] + list(extra_lines)
    path.write_text("\n".join(lines) + "\n")
    return path


def row(i, cd, pcd):
    return {"id": i, "name": f"obj{i}", "category": "chair", "script": SCRIPT, "cd_loss": cd, "pcd_path": pcd}


def test_reads_records_filters_and_resolves_paths(tmp_path):
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(500, 3)).astype(np.float32)
    nrm = pts / np.linalg.norm(pts, axis=1, keepdims=True)
    (tmp_path / "pcd").mkdir()
    np.savez(tmp_path / "pcd" / "0.npz", points=pts, normals=nrm)
    path = write_dataset(tmp_path, [row(0, 0.001, "pcd/0.npz"), row("b", 0.02, "pcd/1.npz"), row(2, 0.005, "x.npz")])
    records = list(read_records(path))
    assert [r.id for r in records] == ["0", "b", "2"]
    assert records[0].pcd_path == tmp_path / "pcd" / "0.npz"
    assert records[1].line == 2 and records[1].cd_loss == pytest.approx(0.02)
    kept = list(read_records(path, max_cd_loss=0.005))
    assert [r.id for r in kept] == ["0", "2"]
    assert kept[0].script == SCRIPT and kept[0].category == "chair"


def test_record_point_cloud(tmp_path):
    rng = np.random.default_rng(2)
    pts = rng.normal(size=(300, 3)).astype(np.float32)
    np.savez(tmp_path / "p.npz", points=pts, normals=np.tile([0, 1, 0], (300, 1)).astype(np.float32))
    rec = next(read_records(write_dataset(tmp_path, [row(0, 0.0, str(tmp_path / "p.npz"))])))
    cloud = rec.load_points()
    assert cloud.points.shape == (300, 3)
    np.testing.assert_allclose(np.sort(cloud.points, axis=0), np.sort(pts, axis=0), atol=1e-6)
    missing = next(read_records(write_dataset(tmp_path, [row(0, 0.0, "nope.npz")])))
    with pytest.raises(DatasetError, match=r"train.jsonl:1: pcd_path"):
        missing.load_points()


@pytest.mark.parametrize("bad, message", [
    ("{not json", "invalid JSON"),
    ("[1, 2]", "expected a JSON object"),
    (json.dumps({k: v for k, v in row(0, 0.1, "a.npz").items() if k != "script"}), "missing field 'script'"),
    (json.dumps(row(0, "high", "a.npz")), "field 'cd_loss' has the wrong type"),
    (json.dumps(row(0, -1.0, "a.npz")), "finite non-negative"),
])
def test_malformed_line_names_file_and_line(tmp_path, bad, message):
    path = write_dataset(tmp_path, [row(0, 0.0, "a.npz")], extra_lines=["", bad])
    with pytest.raises(DatasetError, match=message) as info:
        list(read_records(path))
    assert f"{path}:3:" in str(info.value)


def test_missing_file_and_folders(tmp_path):
    with pytest.raises(DatasetError, match="cannot open"):
        list(read_records(tmp_path / "absent.jsonl"))
    with pytest.raises(DatasetError, match="no .jsonl files"):
        list(read_records(tmp_path))
    (tmp_path / "b.jsonl").write_text(json.dumps(row("b0", 0.1, "x.npz")) + "\n")
    rows = [row("a0", 0.001, "x.npz"), row("a1", 0.0, "x.npz")]
    (tmp_path / "a.jsonl").write_text("\n".join(json.dumps(r) for r in rows))
    assert [r.id for r in read_records(tmp_path)] == ["a0", "a1", "b0"]
    assert [r.id for r in read_records(tmp_path, max_cd_loss=0.005)] == ["a0", "a1"]
