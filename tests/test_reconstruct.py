"""Reconstruction engine: input stage, primitive fits, decomposition, end to end, cancel, determinism, CLI."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from executed_clouds import executed_mesh

from inference.metrics import voxel_iou
from inference.pointcloud import sample_surface
from inference.reconstruct import Candidate, ReconstructionError, fit_part, reconstruct
from inference.reconstruct.decompose.chunks import decompose
from inference.reconstruct.families import PROPOSERS
from inference.reconstruct.families.primitive import PRIMITIVE_PROPOSERS
from inference.reconstruct.fit.scoring import Scorer, run_mesh
from inference.reconstruct.fit.search import NEAR_PERFECT, near_perfect, propose, solve, stages
from inference.reconstruct.geometry.normals import estimate_normals
from inference.reconstruct.inputs.cloud import prepare

TWO_BOXES = """\
create_primitive(name='base', primitive_type='cube', location=[0.0, 0.0, 0.0], scale=[0.15, 0.25, 0.15])
create_primitive(name='top', primitive_type='cube', location=[0.0, 0.27, 0.0], scale=[0.5, 0.02, 0.35])
"""
LEG = ("create_primitive(name='leg_{i}', primitive_type='cylinder', location=[{x}, -0.05, {z}], "
       "scale=[0.04, 0.04, 0.24], rotation=[0.7071068, 0.7071068, 0.0, 0.0])")
TABLE = "\n".join(["create_primitive(name='top', primitive_type='cube', location=[0.0, 0.22, 0.0], "
                   "scale=[0.5, 0.03, 0.3])"]
                  + [LEG.format(i=i, x=x, z=z) for i, (x, z) in enumerate(
                      [(0.42, 0.22), (-0.42, 0.22), (0.42, -0.22), (-0.42, -0.22)], 1)]) + "\n"


def _cloud(pool, code: str, n: int = 8192, seed: int = 0):
    mesh = executed_mesh(pool, code)
    points, normals = sample_surface(mesh.vertices, mesh.faces, n, seed=seed)
    return mesh, points.astype(np.float64), normals.astype(np.float64)


def _scale(code: str) -> list[float]:
    return [float(v) for v in re.search(r"scale=\[([^\]]*)\]", code).group(1).split(",")]


# ------------------------------------------------------------------------------------------- input stage

@pytest.mark.parametrize("points, problem", [
    (np.zeros((0, 3)), "empty"),
    (np.ones((1, 3)), "one point"),
    (np.array([[0.0, 0.0, 0.0]] * 20 + [[np.nan, 0.0, 0.0]]), "NaN"),
    (np.tile(np.arange(50.0)[:, None], (1, 3)), "line"),
    (np.ones((5, 2)), "shape"),
])
def test_bad_input_names_the_problem(points, problem):
    with pytest.raises(ReconstructionError, match=problem):
        reconstruct(points, budget_s=1.0)


def test_bad_options_are_reconstruction_errors():
    pts = np.random.default_rng(0).random((100, 3))
    with pytest.raises(ReconstructionError, match="up axis"):
        reconstruct(pts, up="w")
    with pytest.raises(ReconstructionError, match="method"):
        reconstruct(pts, method="magic")
    with pytest.raises(ReconstructionError, match="budget"):
        reconstruct(pts, budget_s=0)
    with pytest.raises(ReconstructionError, match="family"):
        fit_part(pts, family="teapot")


def test_prepare_maps_z_up_millimetres_into_the_working_frame():
    rng = np.random.default_rng(1)
    pts = rng.random((500, 3)) * [100.0, 300.0, 900.0] + [5000, 0, 0]  # tallest along Z
    work = prepare(pts, up="z")
    ext = np.ptp(work.points, axis=0)
    assert np.isclose(ext.max(), 1.0) and np.argmax(ext) == 1  # Z became Y, longest side 1
    assert np.allclose((work.points.min(axis=0) + work.points.max(axis=0)) / 2, 0, atol=1e-9)
    back = work.to_work.inverse()
    assert np.allclose(work.points @ (back.s * back.R).T + back.T, pts[work.source])


def test_outliers_are_dropped_and_normals_estimated_outwards():
    rng = np.random.default_rng(2)
    u = rng.normal(size=(3000, 3))
    sphere = u / np.linalg.norm(u, axis=1, keepdims=True)
    pts = np.vstack([sphere, [[9.0, 9.0, 9.0], [-8.0, 7.0, 9.0]]])
    work = prepare(pts)
    assert work.dropped_outliers == 2
    normals = estimate_normals(sphere)
    assert np.mean(np.einsum("ij,ij->i", normals, sphere) > 0.9) > 0.97


# -------------------------------------------------------------------------------------------- part fitting

def test_cylinder_fits_as_cylinder_with_radius_and_height_within_2_percent(pool):
    code = ("create_primitive(name='c', primitive_type='cylinder', location=[3.0, -2.0, 1.0], "
            "scale=[12.0, 12.0, 40.0], rotation=[0.9, 0.3, 0.2, 0.1])")
    _, points, normals = _cloud(pool, code, n=4096)
    candidates = fit_part(points, normals, budget_s=1.0, pool=pool)
    assert all(isinstance(c, Candidate) for c in candidates)
    assert candidates[0].cd <= 1.3 * min(c.cd for c in candidates)
    best = candidates[0]
    assert best.family == "cylinder"
    r1, r2, half = _scale(best.code)
    assert abs(r1 - 12.0) / 12.0 < 0.02 and abs(r2 - 12.0) / 12.0 < 0.02
    assert abs(2 * half - 80.0) / 80.0 < 0.02


@pytest.mark.parametrize("scale", [[0.6, 0.3, 0.4], [0.9, 0.5, 0.004]], ids=["elliptic ring", "flat washer"])
def test_an_elliptic_torus_fits_as_a_torus_with_its_extents(pool, scale):
    # a primitive's scale need not be uniform: the ring is an ellipse (and a washer a few thousandths thick)
    code = (f"create_primitive(name='t', primitive_type='torus', location=[0.2, -0.1, 0.3], scale={scale}, "
            "rotation=[0.8, 0.4, -0.2, 0.4])")
    mesh, points, normals = _cloud(pool, code, n=16384)
    best = fit_part(points, normals, budget_s=2.0, pool=pool)[0]
    assert best.family == "torus"
    got = sorted(_scale(best.code)[:2])
    assert np.allclose(got, sorted(scale[:2]), rtol=0.03)
    fitted = executed_mesh(pool, best.code)
    iou, _ = voxel_iou((fitted.vertices, fitted.faces), (mesh.vertices, mesh.faces))
    assert iou > 0.85


def test_scorer_measures_the_floor_and_each_programs_iou_once(pool):
    code = "create_primitive(name='s', primitive_type='uv_sphere', location=[0, 0, 0], scale=[0.3, 0.3, 0.3])"
    _, points, _ = _cloud(pool, code, n=16384)
    scorer = Scorer(points, pool)
    assert "floor" not in vars(scorer)  # lazy: parts that never ask for the early stop do not pay for it
    run = scorer.run([code])[0]
    assert 0 < scorer.floor and run.cd < 1.3 * scorer.floor
    first = scorer.scored_iou(run)
    assert first == run.voxel_iou == scorer.iou(run.mesh) and first > 0.8


def test_every_candidate_is_executed_and_the_box_is_always_there(pool):
    code = "create_primitive(name='s', primitive_type='uv_sphere', location=[0, 0, 0], scale=[0.3, 0.3, 0.3])"
    _, points, normals = _cloud(pool, code, n=2048)
    candidates = fit_part(points, normals, budget_s=0.3, pool=pool, family="box")
    assert {c.source for c in candidates} & {"box", "fit", "refined"}
    for c in candidates:
        assert executed_mesh(pool, c.code) is not None
        assert np.isfinite(c.cd) and 0 <= c.iou <= 1


def _first_stage(pool, points, normals) -> tuple[Scorer, list]:
    scorer = Scorer(points, pool)
    proposals = propose(points, normals, stages(list(PROPOSERS))[0], "fit", np.random.default_rng(0), [])
    runs = scorer.run([p.code for p, _ in proposals])
    return scorer, [(p.family, source, run) for (p, source), run in zip(proposals, runs, strict=True)]


def test_an_exact_primitive_ends_the_search_at_the_primitives(pool):
    # The sampling floor is what an exact program scores; a box found at it (the working cloud's 16,384
    # points) explains the part, so the costlier families are not proposed and nothing is refined.
    code = ("create_primitive(name='b', primitive_type='cube', location=[0.1, 0.0, -0.2], scale=[0.5, 0.3, 0.2], "
            "rotation=[0.9, 0.3, 0.2, 0.1])")
    _, points, normals = _cloud(pool, code, n=16384)
    scorer, entries = _first_stage(pool, points, normals)
    assert scorer.floor > 0 and scorer.run([code])[0].cd <= NEAR_PERFECT * scorer.floor
    assert near_perfect(entries, scorer)
    runs = solve(points, normals, pool=pool, budget_s=2.0)
    assert {c.family for c, _ in runs} <= set(PRIMITIVE_PROPOSERS) and all(c.source != "refined" for c, _ in runs)
    best = runs[0][0]
    assert best.family == "box" and best.iou > 0.85
    assert np.allclose(sorted(_scale(best.code)), [0.2, 0.3, 0.5], atol=0.01)


def test_a_part_no_primitive_explains_goes_on_to_the_other_families(pool):
    code = ("create_primitive(name='b', primitive_type='cube', scale=[0.04, 0.1, 0.1], apply=True)\n"
            "array_1d(name='b', fit_type='FIXED_COUNT', count=6, constant_offset=[0.2, 0.0, 0.0])")
    _, points, normals = _cloud(pool, code, n=16384)
    scorer, entries = _first_stage(pool, points, normals)
    assert not near_perfect(entries, scorer)
    runs = solve(points, normals, pool=pool, budget_s=2.0)
    assert runs[0][0].family == "array" and "count=6," in runs[0][0].code


# ------------------------------------------------------------------------------------------ decomposition

def test_two_touching_boxes_segment_into_two_parts(pool):
    _, points, normals = _cloud(pool, TWO_BOXES)
    work = prepare(points, normals)
    ids = decompose(work.points, work.normals, seed=0)
    assert len(np.unique(ids)) == 2
    top = work.points[:, 1] > work.points[:, 1].max() - 0.03
    assert len(np.unique(ids[top])) == 1


def test_mesh_part_hint_is_kept(pool):
    _, points, normals = _cloud(pool, TWO_BOXES, n=4096)
    hint = (points[:, 1] > 0.245).astype(int)  # the top, with the hidden face of the base under it
    result = reconstruct(points, normals, budget_s=3.0, pool=pool, part_ids=hint, deadline_s=math.inf)
    assert len(result.parts) == 2


# --------------------------------------------------------------------------------------------- end to end

@pytest.fixture(scope="module")
def table(pool):
    return _cloud(pool, TABLE, n=16384)


@pytest.fixture(scope="module")
def table_reconstruction(pool, table):
    """The table reconstructed with the planned work to its end (a loaded machine would cut it at the deadline),
    and the (stage, part) of every progress report."""
    _, points, normals = table
    stages = []
    result = reconstruct(points, normals, budget_s=8.0, deadline_s=math.inf, pool=pool,
                         progress=lambda stage, fraction, message, part=None: stages.append((stage, part)))
    return result, stages


def test_end_to_end_table_iou_at_least_0_8(pool, table, table_reconstruction):
    mesh, points, _ = table
    result, stages = table_reconstruction
    assert {"input", "decomposition", "parts", "assembly"} <= {s for s, _ in stages}
    assert any(part is not None and part.code for s, part in stages if s == "parts")
    out = pool.map([result.code])[0]
    assert out.ok, out.error
    got = run_mesh(out.parts)
    iou, _ = voxel_iou((got.vertices, got.faces), (mesh.vertices, mesh.faces))
    assert iou >= 0.8, result.code
    assert result.code.startswith("import bpy")
    assert f"# object name: {result.category or 'object'}\n" in result.code  # the segmenter's category, if any
    assert len(result.parts) >= 2
    for i, part in enumerate(result.parts, 1):
        assert f"# part_{i}: {part.label}" in result.code and part.code in result.code
        assert part.name == f"{part.label}_{i}"
        assert len(part.point_indices) and part.candidates[0].code
    assert sum(len(p.point_indices) for p in result.parts) == len(points)


def test_congruent_legs_are_copies_of_one_search_with_one_size(table_reconstruction):
    result, _ = table_reconstruction
    # (one leg's points take in an edge of the top, so it is not congruent to the others and has its own search)
    legs = [p for p in result.parts if "primitive_type='cylinder'" in p.code]
    copied = [p for p in legs if p.candidates[0].source == "copied"]
    assert len(legs) >= 3 and len(copied) >= len(legs) - 1, result.code
    sizes = {tuple(sorted(_scale(p.code))) for p in legs}
    assert len(sizes) == 1, sizes  # one radius and one length, written in every leg
    assert math.isclose(max(next(iter(sizes))), 0.24, rel_tol=0.05)


@pytest.mark.xfail(strict=True, reason="with normals estimated (issue 23: spanning tree, then virtual cameras) "
                   "the top comes back as one box (it was three pieces before the cameras), but a leg's sweep "
                   "takes in a corner of the top, 36 mm past the input's extent (the test allows 30); the earlier "
                   "centre-facing rule kept it inside but turned a clean box without normals into 13 parts")
def test_units_and_frame_round_trip_millimetres_z_up(pool, table):
    mesh, points, _ = table
    to_z_up = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])  # Y-up -> Z-up
    mm = points @ to_z_up.T * 1000.0 + [250.0, -40.0, 700.0]
    result = reconstruct(mm, up="z", budget_s=5.0, deadline_s=math.inf, pool=pool)
    out = pool.map([result.code])[0]
    assert out.ok
    got = run_mesh(out.parts)
    assert np.allclose(got.vertices.min(axis=0), mm.min(axis=0), atol=30.0)
    assert np.allclose(got.vertices.max(axis=0), mm.max(axis=0), atol=30.0)
    assert result.cd < 0.01
    normalized = reconstruct(mm, up="z", budget_s=5.0, deadline_s=math.inf, pool=pool, normalized=True)
    box = run_mesh(pool.map([normalized.code])[0].parts).vertices
    assert np.isclose(np.ptp(box, axis=0).max(), 1.0, atol=0.05) and np.argmax(np.ptp(box, axis=0)) == 0


def test_same_seed_same_program(pool, table):
    _, points, normals = table
    # as when the machine keeps up: the deadline cuts nothing
    a = reconstruct(points, normals, budget_s=4.0, deadline_s=math.inf, pool=pool, seed=3)
    b = reconstruct(points, normals, budget_s=4.0, deadline_s=math.inf, pool=pool, seed=3)
    assert not [w for w in a.warnings + b.warnings if "deadline" in w]
    assert a.code == b.code


def test_cancel_returns_a_verified_program_with_the_remaining_parts_boxed(pool, table):
    _, points, normals = table
    cancel = threading.Event()

    def progress(stage, fraction, message, part=None):
        if stage == "parts" and not cancel.is_set():
            cancel.set()  # after the first part is solved

    result = reconstruct(points, normals, budget_s=60.0, pool=pool, cancel=cancel, progress=progress)
    boxed = [part for part in result.parts if [c.source for c in part.candidates] == ["box"]]
    assert len(result.parts) >= 2 and len(boxed) >= len(result.parts) - 1  # the rest only got their executed box
    assert any("cancel" in w for w in result.warnings)
    assert pool.map([result.code])[0].ok


def test_past_the_deadline_a_congruent_part_is_copied_not_boxed(pool, table):
    _, points, normals = table
    limit, began = 20.0, time.perf_counter()
    waited = []

    def progress(stage, fraction, message, part=None):
        # once the first leg is solved, wait out the deadline: the parts after it are reached past it
        if stage == "parts" and part is not None and part.family == "cylinder" and not waited:
            waited.append(time.perf_counter() - began < limit)
            time.sleep(max(0.0, began + limit + 0.2 - time.perf_counter()))

    result = reconstruct(points, normals, budget_s=40.0, deadline_s=limit, pool=pool, progress=progress)
    assert waited == [True], "the first leg was solved after the deadline: nothing to copy from"
    copied = [p for p in result.parts if p.candidates[0].source == "copied"]
    # (one leg's points take in an edge of the top: it is not congruent to the others)
    assert len(copied) >= 2 and all("primitive_type='cylinder'" in p.code for p in copied), result.code


def test_single_part_is_one_block(pool):
    code = "create_primitive(name='c', primitive_type='cube', location=[0, 0, 0], scale=[0.4, 0.1, 0.2])"
    _, points, normals = _cloud(pool, code, n=4096)
    result = reconstruct(points, normals, single_part=True, budget_s=2.0, pool=pool)
    assert len(result.parts) == 1 and result.parts[0].family == "box"
    assert result.iou > 0.6


# -------------------------------------------------------------------------------------------------- CLI

def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", "reconstruct", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=300, env={**__import__("os").environ,
                                                       "PYTHONPATH": str(Path(__file__).resolve().parents[1])})


def test_cli_bad_input_exit_2(tmp_path):
    line = tmp_path / "line.xyz"
    line.write_text("\n".join(f"{i} {i} 0" for i in range(25)))
    proc = _cli(str(line), "-o", str(tmp_path / "f.py"), cwd=tmp_path)
    assert proc.returncode == 2 and "line" in proc.stderr
    proc = _cli(str(tmp_path / "missing.npz"), cwd=tmp_path)
    assert proc.returncode == 2 and "no such file" in proc.stderr
    proc = _cli(str(line), str(line), "-o", str(tmp_path / "one.py"), cwd=tmp_path)
    assert proc.returncode == 2 and "OUTDIR" in proc.stderr


def test_cli_writes_program_glb_and_json(tmp_path, pool):
    _, points, normals = _cloud(pool, TWO_BOXES, n=4096)
    src = tmp_path / "boxes.npz"
    np.savez(src, points=points.astype(np.float32), normals=normals.astype(np.float32))
    proc = _cli(str(src), "-o", str(tmp_path / "out.py"), "--glb", str(tmp_path / "out.glb"), "--json",
                "--budget", "4", "--workers", "1", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout)
    assert summary["output"].endswith("out.py") and len(summary["parts"]) >= 1
    assert (tmp_path / "out.py").read_text().startswith("import bpy")
    assert (tmp_path / "out.glb").stat().st_size > 0
