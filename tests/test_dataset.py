"""Dataset files: sharded Parquet with the contract columns, deterministic splits, resume, index, stats report,
galleries, the ``meshcoder dataset`` command and the Ray path."""

from __future__ import annotations

import json
import sys
from collections import Counter

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from app.cli import main
from inference.metrics import chamfer_distance
from inference.pointcloud import sample_surface
from inference.synthesis import dataset, stats
from inference.synthesis.gallery import render_grid
from inference.synthesis.pipeline import executor_runner, local_synth
from inference.synthesis.ray_synth import SynthesisWorker
from shape_api.executor.result import merge_parts

POINTS = 256


class Counting:
    """The real synth, counting the jobs it is given (to see what a resumed run redoes)."""

    def __init__(self, executor) -> None:
        self.synth = local_synth(executor_runner(executor))
        self.jobs: list = []

    def __call__(self, kind, jobs, n_points):
        self.jobs += list(jobs)
        return self.synth(kind, jobs, n_points)


@pytest.fixture(scope="module")
def parts_dir(tmp_path_factory, executor):
    out = tmp_path_factory.mktemp("parts")
    shards = dataset.plan("part", ["primitive", "fork"], 3, seed=100, shard_size=2)
    dataset.generate("part", shards, out, local_synth(executor_runner(executor)), POINTS)
    return out


def test_split_is_deterministic_and_70_15_15():
    splits = [dataset.split_of(s) for s in range(20000)]
    assert splits == [dataset.split_of(s) for s in range(20000)]
    share = Counter(splits)
    assert abs(share["train"] / 20000 - 0.70) < 0.015
    assert abs(share["val"] / 20000 - 0.15) < 0.015
    assert abs(share["test"] / 20000 - 0.15) < 0.015


def test_shards_hold_the_contract_columns(parts_dir):
    files = sorted(p.name for p in parts_dir.glob("*.parquet"))
    assert files == ["parts-fork-00000.parquet", "parts-fork-00001.parquet", "parts-primitive-00000.parquet",
                     "parts-primitive-00001.parquet"]
    sch = pq.read_schema(parts_dir / files[0])
    assert sch.names == ["id", "split", "kind", "family", "seed", "code", "part_names", "points", "normals",
                         "part_ids"]
    assert sch.field("points").type == pa.list_(pa.list_(pa.float32(), 3))
    assert sch.field("part_ids").type == pa.list_(pa.int32())
    rows = list(dataset.iter_rows(parts_dir))
    assert [r["id"] for r in rows] == ["fork-00000100", "fork-00000101", "fork-00000102", "primitive-00000100",
                                       "primitive-00000101", "primitive-00000102"]
    for r in rows:
        assert r["kind"] == "part" and r["split"] == dataset.split_of(r["seed"])
        assert r["points"].shape == (POINTS, 3) and r["normals"].shape == (POINTS, 3)
        assert r["part_ids"].shape == (POINTS,) and r["part_ids"].dtype == np.int32 and not r["part_ids"].any()
        assert len(r["part_names"]) == 1 and f"name='{r['part_names'][0]}'" in r["code"]


def test_index_counts_and_version(parts_dir):
    index = json.loads((parts_dir / "index.json").read_text())
    assert index["generator_version"] == dataset.GENERATOR_VERSION
    assert index["samples"] == 6
    assert sum(index["counts"]["part"]["fork"].values()) == 3
    assert [s["rows"] for s in index["shards"]] == [2, 1, 2, 1]


def test_stored_code_rebuilds_the_stored_cloud(parts_dir, executor):
    row = next(dataset.iter_rows(parts_dir))
    res = executor.run(row["code"])
    assert res.ok, res.error
    verts, faces = merge_parts(res.parts, row["part_names"], canonical=True)
    again, _ = sample_surface(verts, faces, POINTS, seed=row["seed"])
    assert chamfer_distance(again, row["points"]) < 1e-10


def test_object_part_ids_name_the_part_each_point_lies_on(tmp_path, executor):
    dataset.generate("object", dataset.plan("object", ["chair"], 1, seed=3), tmp_path,
                     local_synth(executor_runner(executor)), POINTS)
    row = next(dataset.iter_rows(tmp_path))
    ids, names = row["part_ids"], row["part_names"]
    assert ids.shape == (POINTS,) and len(names) > 2
    assert ids.min() >= 0 and ids.max() < len(names) and len(np.unique(ids)) > 2
    res = executor.run(row["code"])
    for k, name in enumerate(names):  # every point labelled k lies on part k's surface, not on another part
        mine = row["points"][ids == k]
        if len(mine) == 0:
            continue
        own, _ = sample_surface(res.parts[name].vertices, res.parts[name].faces, 20000, seed=0)
        near = np.min(np.linalg.norm(mine[:, None] - own[None], axis=2), axis=1)
        assert near.max() < 0.02, (name, float(near.max()))


def test_resume_skips_written_ids_and_extends_shards(tmp_path, executor):
    synth = Counting(executor)
    shards = dataset.plan("part", ["primitive"], 2, seed=0, shard_size=4)
    dataset.generate("part", shards, tmp_path, synth, POINTS)
    assert len(synth.jobs) == 2
    before = pq.read_table(tmp_path / "parts-primitive-00000.parquet")
    dataset.generate("part", shards, tmp_path, synth, POINTS)
    assert len(synth.jobs) == 2  # nothing redone
    more = dataset.plan("part", ["primitive"], 4, seed=0, shard_size=4)
    index = dataset.generate("part", more, tmp_path, synth, POINTS)
    assert synth.jobs[2:] == [("primitive", 2), ("primitive", 3)]
    after = pq.read_table(tmp_path / "parts-primitive-00000.parquet")
    assert after.column("seed").to_pylist() == [0, 1, 2, 3]
    assert after.slice(0, 2).column("code").to_pylist() == before.column("code").to_pylist()
    assert index["samples"] == 4


def test_foreign_generator_version_is_refused(tmp_path, parts_dir):
    table = pq.read_table(parts_dir / "parts-fork-00000.parquet")
    table = table.replace_schema_metadata({"generator_version": "0.1"})
    pq.write_table(table, tmp_path / "parts-fork-00000.parquet")
    with pytest.raises(dataset.DatasetError, match="generator version 0.1"):
        dataset.read_table(tmp_path)


def test_version_1_0_shards_are_read_but_not_appended_to(tmp_path, parts_dir):
    table = pq.read_table(parts_dir / "parts-fork-00000.parquet").drop_columns(["part_ids"])
    pq.write_table(table.replace_schema_metadata({"generator_version": "1.0"}),
                   tmp_path / "parts-fork-00000.parquet")
    rows = list(dataset.iter_rows(tmp_path))
    assert len(rows) == table.num_rows and rows[0]["part_ids"].shape == (0,)
    with pytest.raises(dataset.DatasetError, match="version 1.0.*write into a new folder"):
        dataset.shard_ids(tmp_path / "parts-fork-00000.parquet")


def test_bad_requests_name_the_problem():
    with pytest.raises(dataset.DatasetError, match="unknown family 'teapot'"):
        dataset.resolve_names("part", "teapot")
    assert "chair" in dataset.resolve_names("object", "all")
    with pytest.raises(dataset.DatasetError, match="n and shard_size must be positive"):
        dataset.plan("part", ["fork"], 0)


def test_stats_report(parts_dir, tmp_path):
    report = stats.write_report(parts_dir, tmp_path / "report")
    text = report.read_text()
    assert "| part | fork | 3 |" in text and "tokens" in text
    for png in ("samples_per_name.png", "code_length.png", "bbox_extent.png"):
        assert (tmp_path / "report" / png).stat().st_size > 1000
        assert f"]({png})" in text


def test_count_tokens():
    assert stats.count_tokens("create_primitive(name='a', scale=[0.1, 0.2])\n") == 14
    with pytest.raises(ValueError, match="does not tokenize"):
        stats.count_tokens("f(\n")


def test_gallery_grid(tmp_path):
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
    f = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]], np.int32)
    path = render_grid([("a", v, f), ("b", v * 2, f)], tmp_path / "g.png", "test")
    assert path.stat().st_size > 1000
    with pytest.raises(ValueError, match="no meshes"):
        render_grid([], tmp_path / "e.png")


@pytest.mark.worker
def test_cli_objects_then_stats_then_run(tmp_path, capsys):
    out = tmp_path / "objects"
    assert main(["dataset", "objects", "--category", "bowl", "-n", "2", "-o", str(out), "--points", "128",
                 "--workers", "2"]) == 0
    assert "2 samples in 1 shards" in capsys.readouterr().out
    row = next(dataset.iter_rows(out))
    assert row["category"] == "bowl" and row["kind"] == "object"
    script = tmp_path / "bowl.py"
    script.write_text(row["code"])
    assert main(["run", str(script)]) == 0
    assert main(["dataset", "stats", str(out)]) == 0
    assert (out / "stats" / "report.md").exists()
    assert main(["dataset", "parts", "--family", "teapot", "-n", "1", "-o", str(out)]) == 2
    assert "unknown family 'teapot'" in capsys.readouterr().err


@pytest.mark.worker
def test_worker_task_runs_without_ray():
    worker = SynthesisWorker(timeout=30.0)
    try:
        out = worker.run("part", [("spoon", 4)], 64)
    finally:
        worker.close()
    assert out[0].code and out[0].points.shape == (64, 3)


def test_ray_option_without_ray_says_how_to_install(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)  # makes ``import ray`` fail as if it were not installed
    code = main(["dataset", "parts", "--family", "fork", "-n", "1", "-o", str(tmp_path), "--ray", "local"])
    assert code == 2
    assert "needs the optional 'ray' package" in capsys.readouterr().err


def test_ray_path_matches_local(tmp_path, parts_dir):
    pytest.importorskip("ray", reason="the optional 'ray' extra is not installed")
    from inference.synthesis.ray_synth import RaySynth

    synth = RaySynth("local", 1, timeout=30.0)
    try:
        shards = dataset.plan("part", ["fork"], 2, seed=100, shard_size=2)
        dataset.generate("part", shards, tmp_path, synth, POINTS)
    finally:
        synth.close()
    ray_rows = pq.read_table(tmp_path / "parts-fork-00000.parquet").column("code").to_pylist()
    local_rows = pq.read_table(parts_dir / "parts-fork-00000.parquet").column("code").to_pylist()
    assert ray_rows == local_rows
