"""The evaluation harness: the paper's metrics on analytic cases, the box baseline, reports, resume, failures."""

from __future__ import annotations

import json
import sys
import threading

import numpy as np
import pytest
import trimesh

from app.cli import main
from inference.evaluate import (
    EvaluationError,
    Program,
    WarmPools,
    evaluate,
    mesh_samples,
    resolve_method,
    write_report,
)
from inference.evaluate.results import RESULTS, read_results, start_run
from inference.oriented_box import oriented_box, oriented_box_code
from inference.pointcloud import PointCloud, sample_surface, save_points
from shape_api.program import program_stats
from shape_api.transform.rotations import quat_to_matrix

CONTRACT_FIELDS = {"id", "iou", "cd", "seconds", "parts", "ok", "program"}


# --------------------------------------------------------------------------------------- the box baseline

def test_oriented_box_recovers_a_turned_box_and_its_code_is_in_the_points_frame():
    rotation = quat_to_matrix(np.array([0.8, 0.2, -0.4, 0.3]) / np.linalg.norm([0.8, 0.2, -0.4, 0.3]))
    box = trimesh.creation.box(extents=(3.0, 1.0, 0.4))
    points = sample_surface(box.vertices, box.faces, 4000, seed=3)[0] @ rotation.T + [10.0, -2.0, 5.0]
    centre, half, axes = oriented_box(points)
    np.testing.assert_allclose(centre, [10.0, -2.0, 5.0], atol=0.02)
    np.testing.assert_allclose(np.sort(half), [0.2, 0.5, 1.5], atol=0.02)
    assert np.linalg.det(axes) == pytest.approx(1.0)
    code = oriented_box_code(points, name="part")
    assert code.startswith("create_primitive(name='part', primitive_type='cube', location=[10")
    with pytest.raises(ValueError, match="non-finite"):
        oriented_box(np.full((4, 3), np.nan))


def test_eval_meshes_box_rebuilds_a_turned_cube_and_scores_a_point_file(tmp_path, capsys):
    inputs = tmp_path / "in"
    (inputs / "sub").mkdir(parents=True)
    box = trimesh.creation.box(extents=(2.0, 1.0, 0.5))
    box.apply_transform(trimesh.transformations.rotation_matrix(0.7, [1, 1, 0]))
    box.export(inputs / "sub" / "box.obj")
    sphere = trimesh.creation.icosphere(subdivisions=3)
    save_points(inputs / "ball.npz", PointCloud(sample_surface(sphere.vertices, sphere.faces, 5000)[0]))
    out = tmp_path / "report"
    assert main(["eval", "meshes", str(inputs), "--method", "box", "--cd-points", "20000", "-o", str(out)]) == 0
    rows = {r["id"]: r for r in read_results(out)}
    assert set(rows) == {"sub/box.obj", "ball.npz"}
    assert rows["sub/box.obj"]["ok"] and rows["sub/box.obj"]["iou_mode"] == "solid"
    assert rows["sub/box.obj"]["iou"] > 0.9 and rows["sub/box.obj"]["cd"] < 1e-3
    assert rows["ball.npz"]["ok"] and rows["ball.npz"]["iou_mode"] == "surface"
    assert rows["ball.npz"]["file"] == "ball.npz"
    program = (out / rows["sub/box.obj"]["program"]).read_text()
    assert program.startswith("import bpy") and "# part_1: box" in program and "delete_all()" in program
    report = (out / "report.md").read_text()
    assert "sub/box.obj" in report and "ball.npz" in report
    assert "2 samples, IoU" in capsys.readouterr().out


# ---------------------------------------------------------------------------------------- datasets, reports

@pytest.fixture(scope="module")
def three_parts(tmp_path_factory):
    """A part dataset of three samples, one each of three families (synthesised here, small clouds)."""
    folder = tmp_path_factory.mktemp("parts")
    for family in ("primitive", "translation", "array"):
        assert main(["dataset", "parts", "--family", family, "-n", "1", "-o", str(folder), "--points", "512"]) == 0
    return folder


def _eval_parts(data, out, *extra):
    return main(["eval", "parts", "--data", str(data), "--split", "all", "--method", "box", "--cd-points", "20000",
                 "-o", str(out), *extra])


def test_parts_report_has_every_family_and_the_contract_outputs(three_parts, tmp_path):
    out = tmp_path / "report"
    assert _eval_parts(three_parts, out) == 0
    rows = read_results(out)
    assert len(rows) == 3 and all(CONTRACT_FIELDS <= set(r) for r in rows)
    assert {r["family"] for r in rows} == {"primitive", "translation", "array"}
    assert all(r["ok"] and 0 < r["iou"] <= 1 and r["cd"] > 0 and r["parts"] == 1 for r in rows)
    assert all((out / r["program"]).read_text().startswith("import bpy") for r in rows)
    report = (out / "report.md").read_text()
    table = report.split("## Part reconstruction")[1].split("###")[0]
    for title in ("Primitive", "Translation", "Array", "All", "IoU %", "CD ×10⁻²"):
        assert title in table
    assert "Boolean" not in table  # only families present
    assert "published, on their own test set" in report.lower() and "94.81" in report
    assert "n/a offline" in report and "## Failures: 0 of 3" in report and "median" in report
    for png in ("by_group.png", "cd_histogram.png", "time_per_sample.png", "gallery_worst.png"):
        assert (out / png).read_bytes()[:4] == b"\x89PNG"


def test_resume_skips_done_samples_and_refuses_another_evaluation(three_parts, tmp_path, capsys):
    out = tmp_path / "report"
    assert _eval_parts(three_parts, out) == 0
    lines = (out / RESULTS).read_text().splitlines()
    kept = lines[:2]
    (out / RESULTS).write_text("\n".join(kept) + "\n" + lines[2][:20])  # the last record cut off mid-write
    assert _eval_parts(three_parts, out) == 0
    again = (out / RESULTS).read_text().splitlines()
    assert again[:2] == kept and len(again) == 3  # the two done samples untouched, only the third redone
    assert json.loads(again[2])["id"] == json.loads(lines[2])["id"]
    assert _eval_parts(three_parts, out) == 0
    assert (out / RESULTS).read_text().splitlines() == again  # nothing left to do
    capsys.readouterr()
    assert _eval_parts(three_parts, out, "--seed", "7") == 2
    assert "holds results of another evaluation (seed" in capsys.readouterr().err


def test_objects_report_uses_the_table_1_layout(tmp_path):
    data = tmp_path / "objects"
    assert main(["dataset", "objects", "--category", "bowl", "-n", "1", "-o", str(data), "--points", "512"]) == 0
    out = tmp_path / "report"
    assert main(["eval", "objects", "--data", str(data), "--split", "all", "--method", "box", "--cd-points",
                 "20000", "-o", str(out)]) == 0
    (row,) = read_results(out)
    assert row["category"] == "bowl" and row["ok"] and row["parts"] == 1
    report = (out / "report.md").read_text()
    table = report.split("## Object reconstruction (the paper's Table 1 layout)")[1].split("###")[0]
    assert "| | bowl | All |" in table
    assert table.index("CD ×10⁻²") < table.index("IoU %")
    assert "86.75" in report and "0.063" in report


# ------------------------------------------------------------------------------------------------ failures

def test_failing_programs_and_methods_are_counted_not_crashes(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    for name in ("a", "b", "c"):
        save_points(folder / f"{name}.npz", PointCloud(np.random.default_rng(0).normal(size=(500, 3))))

    calls = []

    # a: a program that does not run; b: the method raises; c: the box baseline
    def method(points, normals, part_ids=None):
        calls.append(len(points))
        if len(calls) == 1:
            return Program("from bpy_lib import *\ndelete_all()\ncreate_primitive(name='part', scale=[1, 1])\n", 1)
        if len(calls) == 2:
            raise RuntimeError("no idea what this is")
        return resolve_method("box", "meshes", 1.0)(points, normals)

    out = tmp_path / "report"
    start_run(out, {"level": "meshes", "method": "test", "data": None, "split": None, "seed": 0, "budget_s": 1.0,
                    "cd_points": 5000, "voxels": 32, "limit": None, "workers": 1, "command": "(test)"})
    assert evaluate(mesh_samples([folder]), method, out, cd_points=5000) == 3
    rows = {r["id"]: r for r in read_results(out)}
    assert not rows["a.npz"]["ok"] and rows["a.npz"]["iou"] == 0.0 and rows["a.npz"]["cd"] is None
    assert rows["a.npz"]["error"].startswith("program failed: script error at line 3")
    assert (out / rows["a.npz"]["program"]).exists()
    assert not rows["b.npz"]["ok"] and rows["b.npz"]["program"] is None
    assert rows["b.npz"]["error"] == "reconstruction failed: RuntimeError: no idea what this is"
    assert rows["c.npz"]["ok"]
    report = write_report(out).read_text()
    assert "## Failures: 2 of 3" in report and "no idea what this is" in report


def test_unknown_method_and_bad_inputs_are_clear_errors(tmp_path, capsys):
    with pytest.raises(EvaluationError, match="unknown method 'magic'"):
        resolve_method("magic", "parts", 1.0)
    assert main(["eval", "meshes", str(tmp_path / "missing.obj"), "--method", "box", "-o", str(tmp_path / "r")]) == 2
    assert "missing.obj: no such file or folder" in capsys.readouterr().err
    assert main(["eval", "parts", "--data", str(tmp_path), "--method", "box", "-o", str(tmp_path / "r")]) == 2
    assert str(tmp_path) in capsys.readouterr().err


def test_engine_methods_say_when_the_engine_is_missing(tmp_path, capsys):
    try:
        from inference.reconstruct import reconstruct  # noqa: F401
    except ImportError:
        pass
    else:
        pytest.skip("the reconstruction engine is installed")
    assert main(["eval", "meshes", str(tmp_path), "--method", "fit", "-o", str(tmp_path / "r")]) == 2
    assert "needs the reconstruction engine" in capsys.readouterr().err


def test_dataset_samples_match_the_stored_rows_and_limit_per_family(three_parts):
    from inference.evaluate.samples import dataset_ids, dataset_samples
    from inference.synthesis.dataset import iter_rows

    stored = {r["id"]: r for r in iter_rows(three_parts, kind="part")}
    samples = list(dataset_samples(three_parts, "parts", "all", limit=1, skip=frozenset({"array-00000000"})))
    assert {s.id for s in samples} == set(stored) - {"array-00000000"}
    for s in samples:
        np.testing.assert_array_equal(s.points, stored[s.id]["points"])
        np.testing.assert_array_equal(s.normals, stored[s.id]["normals"])
        assert s.reference_code == stored[s.id]["code"] and s.group == stored[s.id]["family"]
    assert dataset_ids(three_parts, "parts", "all", limit=1) == sorted(stored)


@pytest.mark.worker
def test_the_engine_runs_every_sample_of_a_thread_on_one_warm_pool():
    # Booting the Blender workers is not part of a sample's reconstruction: a thread's samples share a pool
    # (its workers keep their process ids), another thread gets its own, and close() ends them all.
    box = trimesh.creation.box(extents=(1.0, 0.5, 0.25))
    points, normals = sample_surface(np.asarray(box.vertices), np.asarray(box.faces), 4096, seed=1)
    pools = WarmPools()
    try:
        method = resolve_method("fit", "parts", 1.0, pools=pools)
        programs = [method(points, normals) for _ in range(2)]
        pool = pools.get()
        pids = [e.worker_pid for e in pool.executors]
        method(points, normals)
        assert pools.get() is pool and [e.worker_pid for e in pool.executors] == pids
        other = []
        thread = threading.Thread(target=lambda: other.append(pools.get()))
        thread.start()
        thread.join()
        assert other[0] is not pool
    finally:
        pools.close()
    with pytest.raises(RuntimeError):
        pool.map(["pass"])
    with pytest.raises(RuntimeError):
        other[0].map(["pass"])
    assert programs[0].code == programs[1].code and programs[0].parts == 1
    assert "primitive_type='cube'" in programs[0].code


# ------------------------------------------------------------------------- program size in the records

def test_mesh_records_have_the_new_columns_and_the_published_program_ratio(tmp_path):
    inputs = tmp_path / "in"
    inputs.mkdir()
    trimesh.creation.box(extents=(2.0, 1.0, 0.5)).export(inputs / "slab.obj")
    trimesh.creation.icosphere(subdivisions=2).export(inputs / "ball.obj")
    published = "from bpy_lib import *\n\n# part_1: a\nf(location=[1.5, -2, 0.25])\n\n# part_2: b\ng(2)\n"
    (inputs / "slab.py").write_text(published)  # a program published for slab.obj
    out = tmp_path / "report"
    assert main(["eval", "meshes", str(inputs), "--method", "box", "--cd-points", "20000", "-o", str(out)]) == 0
    rows = {r["id"]: r for r in read_results(out)}
    slab, ball = rows["slab.obj"], rows["ball.obj"]
    for row in (slab, ball):
        assert 0 <= row["precision"] <= 1 and 0 <= row["recall"] <= 1 and 0 < row["fscore"] <= 1
        assert 0 < row["normal_consistency"] <= 1
    assert slab["fscore"] > 0.9 > ball["fscore"]  # the box baseline fits the slab, not the ball
    stats = program_stats((out / slab["program"]).read_text())
    assert (slab["literals"], slab["characters"], slab["calls"]) == (stats.literals, stats.characters, stats.calls)
    assert slab["literals_ratio"] == pytest.approx(stats.literals / 4)  # 1.5, -2, 0.25 and 2
    assert slab["parts_ratio"] == pytest.approx(stats.parts / 2)
    assert slab["calls_ratio"] == pytest.approx(stats.calls / 2)
    assert ball["literals"] > 0 and ball["literals_ratio"] is None
    report = (out / "report.md").read_text()
    assert "| file | IoU % | F-score@1% % | normal cons. |" in report
    assert f"| {100 * slab['fscore']:.2f} |" in report and f"| {slab['literals_ratio']:.2f} |" in report
    worst_by_f = report.split("## The 8 worst samples by F-score at 1 %")[1].split("##")[0]
    assert worst_by_f.index("ball.obj") < worst_by_f.index("slab.obj")
    assert (out / "gallery_worst_fscore.png").read_bytes()[:4] == b"\x89PNG"


def test_worst_ranks_failures_first_then_by_the_chosen_figure():
    from inference.evaluate.summary import worst

    rows = [{"id": "a", "ok": True, "iou": 0.9, "fscore": 0.2, "cd": 1e-3},
            {"id": "b", "ok": True, "iou": 0.5, "fscore": 0.8, "cd": 1e-3},
            {"id": "c", "ok": False, "iou": 0.0, "fscore": 0.0, "cd": None}]
    assert [r["id"] for r in worst(rows)] == ["c", "b", "a"]
    assert [r["id"] for r in worst(rows, by="fscore")] == ["c", "a", "b"]
    with pytest.raises(ValueError, match="'by' must be one of"):
        worst(rows, by="cd")


# ------------------------------------------------------------------------------------------------- --ray

def test_eval_ray_without_ray_says_how_to_install(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)  # makes ``import ray`` fail as if it were not installed
    trimesh.creation.box().export(tmp_path / "box.obj")
    code = main(["eval", "meshes", str(tmp_path / "box.obj"), "--method", "box", "--ray", "local",
                 "-o", str(tmp_path / "r")])
    assert code == 2 and "needs the optional 'ray' package" in capsys.readouterr().err


@pytest.mark.slow
def test_eval_on_a_local_ray_instance_matches_the_local_loop(tmp_path):
    pytest.importorskip("ray", reason="the optional 'ray' extra is not installed")
    inputs = tmp_path / "in"
    inputs.mkdir()
    trimesh.creation.box(extents=(2.0, 1.0, 0.5)).export(inputs / "slab.obj")
    trimesh.creation.cylinder(radius=0.5, height=2.0).export(inputs / "rod.obj")
    common = ["eval", "meshes", str(inputs), "--method", "box", "--cd-points", "5000"]
    assert main([*common, "-o", str(tmp_path / "local")]) == 0
    assert main([*common, "--ray", "local", "--workers", "2", "-o", str(tmp_path / "ray")]) == 0
    local = {r["id"]: r for r in read_results(tmp_path / "local")}
    on_ray = {r["id"]: r for r in read_results(tmp_path / "ray")}
    assert set(on_ray) == {"slab.obj", "rod.obj"}
    for key, row in on_ray.items():
        assert row["ok"] and (tmp_path / "ray" / row["program"]).read_text() == \
            (tmp_path / "local" / local[key]["program"]).read_text()
        for figure in ("iou", "cd", "fscore", "normal_consistency", "literals"):
            assert row[figure] == local[key][figure]
    assert (tmp_path / "ray" / "previews" / "slab.obj.npz").exists()
    assert "--ray local" in json.loads((tmp_path / "ray" / "run.json").read_text())["command"]


def _ring_sweep_program(corners: list[list[float]]) -> Program:
    return Program("from bpy_lib import *\ndelete_all()\n"
                   "create_circle(name='ring_section', radius=0.03, center='MEDIAN')\n"
                   f"create_curve(name='ring', profile_name='ring_section', control_points={corners}, "
                   "handle_type=[0, 0, 0, 0, 0, 0, 0, 0], closed=True, thickness=0.0, fill_caps='both')\n", 1)


def test_records_name_the_parts_whose_mesh_crosses_itself(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    counts = {"eight": 500, "ring": 600}  # the method tells the inputs apart by their point counts
    for name, count in counts.items():
        save_points(folder / f"{name}.npz", PointCloud(np.random.default_rng(0).normal(size=(count, 3))))
    corners = [[-0.4, -0.2, 0.0], [0.4, -0.2, 0.0], [0.4, 0.2, 0.0], [-0.4, 0.2, 0.0]]

    def method(points, normals, part_ids=None):
        # the same four corners: around the rectangle, or in a figure eight's order (its sides cross)
        order = [0, 2, 1, 3] if len(points) == counts["eight"] else [0, 1, 2, 3]
        return _ring_sweep_program([corners[k] for k in order])

    out = tmp_path / "report"
    start_run(out, {"level": "meshes", "method": "test", "data": None, "split": None, "seed": 0, "budget_s": 1.0,
                    "cd_points": 5000, "voxels": 32, "limit": None, "workers": 1, "command": "(test)"})
    assert evaluate(mesh_samples([folder]), method, out, cd_points=5000) == 2
    rows = {r["id"]: r for r in read_results(out)}
    assert rows["eight.npz"]["implausible"] == ["ring: crosses itself"]
    assert rows["ring.npz"]["implausible"] == []
    report = write_report(out).read_text()
    assert "| 1 (ring: crosses itself) |" in report and "| 0 |" in report
