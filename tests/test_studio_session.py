"""The studio's document model and overlay maths without a display: session state, export names, the up-axis
suggestion, error wording, the cached surface comparison and the similarity alignment."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from app.session import ReconstructOptions, Session, error_status
from inference.comparison import SurfaceCache, align_similarity, compare
from inference.metrics import point_to_mesh_distance
from inference.pointcloud import sample_surface
from viewer.colors import part_color

SCRIPT = """from bpy_lib import *

delete_all()

# part_1: seat
create_primitive(name='seat_1', primitive_type='cube', location=[0.0, 0.0, 0.0], scale=[0.3, 0.02, 0.3])

# part_2: leg
create_primitive(name='leg_2', primitive_type='cylinder', location=[0.2, -0.3, 0.2], scale=[0.02, 0.3, 0.02])
"""


def _box(low, high) -> tuple[np.ndarray, np.ndarray]:
    low, high = np.asarray(low, float), np.asarray(high, float)
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    vertices = low + corners * (high - low)
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return vertices.astype(np.float32), faces


def _part(vertices, faces):
    return SimpleNamespace(vertices=vertices, faces=faces)


def test_session_tracks_runs_parts_colours_and_code_order():
    session = Session(palette=part_color)
    session.load(SCRIPT, Path("/tmp/chair.py"))
    assert [b.label for b in session.blocks] == ["seat", "leg"]
    meshes = {"leg_2": _part(*_box([0, 0, 0], [1, 1, 1])), "seat_1": _part(*_box([0, 2, 0], [1, 3, 1]))}
    assert session.take_result(SimpleNamespace(ok=True, parts=meshes), SCRIPT)
    assert session.code_order(list(session.parts)) == ["seat_1", "leg_2"]
    assert set(session.colors) == {"leg_2", "seat_1"} and session.good_script == SCRIPT
    colours = dict(session.colors)
    failed = SimpleNamespace(ok=False, error=SimpleNamespace(line=7, type="NameError", message="x\n" * 200,
                                                             kind="runtime"))
    assert not session.take_result(failed, SCRIPT + "x")
    assert session.parts.keys() == meshes.keys() and session.colors == colours  # the last good parts stay
    summary, full = error_status(failed)
    assert "\n" not in summary and len(summary) < 320 and "at line 7" in summary and full.count("\n") == 200
    assert session.parts_at_line(9)[1] == ["leg_2"] and session.parts_at_line(2) == (None, [])
    assert session.block_body(SCRIPT, "leg_2") == (9, 9)
    with pytest.raises(ValueError, match="'table_9'"):
        session.block_body(SCRIPT, "table_9")
    assert not session.parse("def (")  # a syntax error keeps the previous blocks
    assert len(session.blocks) == 2
    assert session.title(True, "Studio") == "chair.py* — Studio"


def test_export_default_is_never_an_input(tmp_path):
    session = Session(palette=part_color)
    session.load(SCRIPT, tmp_path / "chair.py")
    session.set_points(np.zeros((4, 3)), tmp_path / "chair_edited.glb")  # a mesh named like the default
    assert session.export_default(tmp_path) == tmp_path / "chair_edited_2.glb"
    assert session.export_default(tmp_path, "stl") == tmp_path / "chair_edited.stl"
    fresh = Session(palette=part_color)
    fresh.set_points(np.zeros((4, 3)), tmp_path / "airplane.ply")
    assert fresh.export_default(tmp_path) == tmp_path / "airplane_edited.glb"


def test_reconstruct_options_are_checked():  # the up-axis suggestion: tests/test_up_axis.py
    with pytest.raises(ValueError, match="up axis"):
        ReconstructOptions(up="w")
    with pytest.raises(ValueError, match="method"):
        ReconstructOptions(method="magic")


def test_cached_comparison_matches_exact_distances_and_resamples_only_changed_parts():
    parts = {"a": _box([0, 0, 0], [1, 0.05, 1]), "b": _box([0.45, -1, 0.45], [0.55, 0, 0.55])}
    points = np.concatenate([sample_surface(*parts["a"], 3000, seed=1, normals=False)[0],
                             sample_surface(*parts["b"], 1000, seed=2, normals=False)[0]])
    points = points + np.random.default_rng(3).normal(scale=0.01, size=points.shape).astype(np.float32)
    cache = SurfaceCache(samples=20000)
    result = cache.compare(points, parts)
    exact = np.minimum(point_to_mesh_distance(points, *parts["a"]), point_to_mesh_distance(points, *parts["b"]))
    error = np.abs(result.distances - exact)
    assert error.mean() < 1e-5 and np.percentile(error, 99.5) < 1e-4 and error.max() < 2e-3
    assert np.all(result.distances >= exact - 1e-6)  # never nearer than the true surface
    assert result.nearest[:3000].count("a") > 2900 and set(result.chamfer) == {"a", "b"}
    assert cache.resampled == 2
    moved = dict(parts, b=(parts["b"][0] + np.float32([0.1, 0, 0]), parts["b"][1]))
    cache.compare(points, moved)
    assert cache.resampled == 1  # only the edited part
    cache.compare(points, moved)
    assert cache.resampled == 0
    # Any units: the same scene 1,000 times larger gives distances 1,000 times larger.
    big = compare(points * 1000, {n: (v * 1000, f) for n, (v, f) in parts.items()}, samples=20000)
    assert np.allclose(big.distances, result.distances * 1000, rtol=1e-3, atol=0.1)
    with pytest.raises(ValueError, match="no part with surface area"):
        SurfaceCache().compare(points, {"flat": (np.zeros((3, 3), np.float32), np.zeros((0, 3), int))})


def test_alignment_recovers_a_z_up_scan_in_other_units():
    vertices, faces = _box([-0.3, -0.5, -0.2], [0.3, 0.5, 0.2])
    surface = sample_surface(vertices, faces, 6000, seed=0, normals=False)[0]
    z_up = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], float)  # Y-up -> Z-up
    scan = (1500 * surface @ z_up.T + [40, -7, 900]).astype(np.float32)
    fit = align_similarity(scan, surface)
    assert fit.s == pytest.approx(1 / 1500, rel=0.02)
    assert np.abs(fit.apply(scan) - surface).max() < 0.02 and fit.residual < 0.01 < fit.residual_before


def test_a_number_edit_keeps_the_blocks_without_a_parse():
    from app.session import number_edit

    assert number_edit("f(1.5)\n", "f(1.25)\n") and number_edit("a = [1,\n 2]\n", "a = [1,\n 3e-2]\n")
    # a name, a part comment, a string, a sign, a merged token: the blocks may change, so the script is parsed
    for old, new in (("x = leg_2\n", "x = leg_3\n"), ("# part_1: a\n", "# part_2: a\n"),
                     ("f(name='a1')\n", "f(name='a2')\n"), ("f(1)\n", "f(-1)\n"), ("f(1, 2)\n", "f(12)\n"),
                     ("f(1)\n", "f(1)\n")):
        assert not number_edit(old, new), (old, new)
    session = Session(palette=part_color)
    session.load(SCRIPT, None)
    blocks = session.blocks
    assert session.parse(SCRIPT.replace("scale=[0.3,", "scale=[0.35,"))
    assert session.blocks is blocks  # kept, not parsed again
    renamed = SCRIPT.replace("'leg_2'", "'foot_2'")
    assert session.parse(renamed) and session.blocks[1].names == ("foot_2",)
    assert not session.parse(renamed + "create_primitive(\n") and session.blocks[1].names == ("foot_2",)
    # after a text that did not parse, a number edit is still judged against the last text that did
    assert session.parse(renamed.replace("0.02]", "0.03]")) and session.blocks[1].names == ("foot_2",)
