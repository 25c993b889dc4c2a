"""shape_api.export: parts written as GLB/OBJ/STL/PLY, re-read with trimesh; names, bounds, up axis and scale."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from shape_api.executor.result import Part
from shape_api.export import DEFAULT_UP, check_options, describe_up, export_parts, file_turn


def _box_part(low, high) -> Part:
    low, high = np.asarray(low, float), np.asarray(high, float)
    box = trimesh.creation.box(extents=high - low)
    box.apply_translation((low + high) / 2)
    return Part(box.vertices, box.faces)


PARTS = {
    "leg_1": _box_part([-0.05, -0.5, -0.05], [0.05, 0.4, 0.05]),  # tall in Y, as a Y-up script writes a leg
    "table top_2": _box_part([-0.3, 0.4, -0.3], [0.3, 0.45, 0.3]),
}
BOUNDS = np.array([[-0.3, -0.5, -0.3], [0.3, 0.45, 0.3]])


def test_glb_one_named_node_per_part_and_y_up(tmp_path):
    [path] = export_parts(PARTS, tmp_path / "table.glb")
    scene = trimesh.load(path)
    assert isinstance(scene, trimesh.Scene)
    assert sorted(scene.graph.nodes_geometry) == ["leg_1", "table top_2"]
    np.testing.assert_allclose(scene.bounds, BOUNDS, atol=1e-6)
    transform, geometry = scene.graph["leg_1"]
    leg = scene.geometry[geometry].copy()
    leg.apply_transform(transform)
    extents = leg.extents
    assert extents[1] == pytest.approx(0.9) and extents[1] > 5 * max(extents[0], extents[2])
    np.testing.assert_allclose(leg.bounds, [[-0.05, -0.5, -0.05], [0.05, 0.4, 0.05]], atol=1e-6)


def test_obj_keeps_part_objects(tmp_path):
    [path] = export_parts(PARTS, tmp_path / "table.obj")
    objects = [line[2:].strip() for line in path.read_text().splitlines() if line.startswith("o ")]
    assert objects == ["leg_1", "table top_2"]
    mesh = trimesh.load(path, force="mesh")
    np.testing.assert_allclose(mesh.bounds, BOUNDS, atol=1e-6)
    assert len(mesh.faces) == 24


# The program's (x, y, z) written Z-up is (x, -z, y): the table, taller (0.95) than deep (0.6), stands along +Z.
BOUNDS_Z_UP = np.array([[-0.3, -0.3, -0.5], [0.3, 0.3, 0.45]])


@pytest.mark.parametrize("suffix", [".stl", ".ply"])
def test_merged_stl_ply(tmp_path, suffix):
    [path] = export_parts(PARTS, tmp_path / f"Table{suffix.upper()}", up="y")
    mesh = trimesh.load(path)
    assert len(mesh.faces) == 24
    np.testing.assert_allclose(mesh.bounds, BOUNDS, atol=1e-6)


@pytest.mark.parametrize("suffix", [".obj", ".stl", ".ply"])
def test_up_axis_maps_program_y_to_file_z(tmp_path, suffix):
    default = export_parts(PARTS, tmp_path / f"default{suffix}")[0]
    turned = export_parts(PARTS, tmp_path / f"z{suffix}", up="z")[0]
    mesh = trimesh.load(turned, force="mesh")
    np.testing.assert_allclose(mesh.bounds, BOUNDS_Z_UP, atol=1e-6)
    assert mesh.extents[2] > mesh.extents[0] and mesh.extents[2] > mesh.extents[1]  # tallest along Z
    assert mesh.is_volume or suffix == ".obj"  # a rotation: closed boxes stay outward-facing (positive volume)
    assert mesh.volume == pytest.approx(0.1 * 0.9 * 0.1 + 0.6 * 0.05 * 0.6, rel=1e-6)
    expected = BOUNDS if DEFAULT_UP[suffix] == "y" else BOUNDS_Z_UP
    np.testing.assert_allclose(trimesh.load(default, force="mesh").bounds, expected, atol=1e-6)
    if suffix == ".obj":
        objects = [line[2:].strip() for line in turned.read_text().splitlines() if line.startswith("o ")]
        assert objects == ["leg_1", "table top_2"]


@pytest.mark.parametrize("suffix", [".stl", ".ply"])
def test_scale_for_slicers(tmp_path, suffix):
    [path] = export_parts(PARTS, tmp_path / f"mm{suffix}", up="z", scale=1000)
    np.testing.assert_allclose(trimesh.load(path).bounds, BOUNDS_Z_UP * 1000, atol=1e-3)


def test_up_and_scale_refused_where_the_format_has_no_such_thing(tmp_path):
    assert check_options("a.glb") == "y" and check_options("a.stl") == "z" and check_options("a.obj", "z") == "z"
    with pytest.raises(ValueError, match=r"a\.glb: glTF \(\.glb\) is always Y-up"):
        export_parts(PARTS, tmp_path / "a.glb", up="z")
    with pytest.raises(ValueError, match=r"a\.obj: scale applies to STL and PLY only"):
        export_parts(PARTS, tmp_path / "a.obj", scale=10)
    with pytest.raises(ValueError, match=r"up axis must be 'y' or 'z', got 'x'"):
        export_parts(PARTS, tmp_path / "a.stl", up="x")
    with pytest.raises(ValueError, match=r"scale must be a positive number, got -1"):
        export_parts(PARTS, tmp_path / "a.stl", scale=-1)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("suffix", [".glb", ".obj", ".stl", ".ply"])
def test_one_file_per_part(tmp_path, suffix):
    parts = {**PARTS, "odd/name:3": _box_part([1, 1, 1], [2, 2, 2])}
    paths = export_parts(parts, tmp_path / f"chair{suffix}", merged=False)
    assert [p.name for p in paths] == [f"chair_{name}{suffix}" for name in ("leg_1", "table top_2", "odd_name_3")]
    mesh = trimesh.load(paths[2], force="mesh")
    low, high = ([1, 1, 1], [2, 2, 2]) if DEFAULT_UP[suffix] == "y" else ([1, -2, 1], [2, -1, 2])
    np.testing.assert_allclose(mesh.bounds, [low, high], atol=1e-6)
    assert len(mesh.faces) == 12


def test_errors_name_the_problem(tmp_path):
    with pytest.raises(ValueError, match=r"\.blend files come from Executor\.save_blend"):
        export_parts(PARTS, tmp_path / "a.blend")
    with pytest.raises(ValueError, match=r"a\.fbx: suffix must be one of \.glb, \.obj, \.stl, \.ply"):
        export_parts(PARTS, tmp_path / "a.fbx")
    with pytest.raises(ValueError, match="no parts"):
        export_parts({}, tmp_path / "a.glb")
    with pytest.raises(ValueError, match=r"folder .*missing does not exist"):
        export_parts(PARTS, tmp_path / "missing" / "a.glb")
    bad = {"broken": Part(np.zeros((3, 3)), np.array([[0, 1, 7]]))}
    with pytest.raises(ValueError, match=r"part 'broken' has face indices outside 0\.\.2"):
        export_parts(bad, tmp_path / "a.stl")
    clash = {"a/b": PARTS["leg_1"], "a:b": PARTS["leg_1"]}
    with pytest.raises(ValueError, match="parts 'a/b' and 'a:b' both map to file x_a_b.stl"):
        export_parts(clash, tmp_path / "x.stl", merged=False)
    assert not list(tmp_path.glob("x*"))  # checked before anything is written


# The same table written by a Z-up program (a header '# up: z'): (x, y, z) -> (x, -z, y), tall along +Z.
Z_UP_PARTS = {name: Part(np.asarray(part.vertices) @ np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]]).T,
                         part.faces) for name, part in PARTS.items()}


@pytest.mark.parametrize("suffix", [".glb", ".obj", ".stl", ".ply"])
def test_z_up_program_opens_upright_in_each_format(tmp_path, suffix):
    [path] = export_parts(Z_UP_PARTS, tmp_path / f"table{suffix}", program_up="z")
    mesh = trimesh.load(path, force="mesh")
    expected = BOUNDS if DEFAULT_UP[suffix] == "y" else BOUNDS_Z_UP  # the file's own convention
    np.testing.assert_allclose(mesh.bounds, expected, atol=1e-6)
    tall = 1 if DEFAULT_UP[suffix] == "y" else 2
    assert mesh.extents[tall] == pytest.approx(0.95) and mesh.extents[tall] == max(mesh.extents)
    assert mesh.is_volume or suffix == ".obj"  # turned, never mirrored
    # a Z-up program's STL/PLY are written as the program is; asking for a Y-up file turns it back
    if DEFAULT_UP[suffix] == "z":
        written = np.unique(np.round(mesh.vertices, 6), axis=0)
        program = np.unique(np.round(np.concatenate([p.vertices for p in Z_UP_PARTS.values()]), 6), axis=0)
        np.testing.assert_allclose(written, program, atol=1e-6)
        [back] = export_parts(Z_UP_PARTS, tmp_path / f"y{suffix}", up="y", program_up="z")
        np.testing.assert_allclose(trimesh.load(back, force="mesh").bounds, BOUNDS, atol=1e-6)


def test_turns_between_any_program_up_axis_and_the_file():
    assert describe_up("z", "z") == "Z-up, as the program"
    assert describe_up("y", "z") == "Z-up, turned from the program's Y-up"
    for axis, vector in {"x": [1, 0, 0], "-x": [-1, 0, 0], "y": [0, 1, 0], "-y": [0, -1, 0], "z": [0, 0, 1],
                         "-z": [0, 0, -1]}.items():
        for file_up, target in (("y", [0, 1, 0]), ("z", [0, 0, 1])):
            turn = file_turn(axis, file_up)
            np.testing.assert_allclose(turn @ vector, target, atol=1e-12)
            assert np.linalg.det(turn) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="up axis 'w' is not one of"):
        export_parts(PARTS, "/tmp/never.stl", program_up="w")


# The table of test_cli's program written Z-up in millimetres, as a reconstruction of a Z-up input writes it.
Z_UP_TABLE = """\
import bpy
from math import radians, pi
from bpy_lib import *
# up: z
# units: mm

delete_all()

# part_1: leg
create_primitive(name='leg_1', primitive_type='cube', location=[0.0, 0.0, 500.0], scale=[50.0, 50.0, 500.0])

# part_2: table top
create_primitive(name='table top_2', primitive_type='cube', location=[0.0, 0.0, 1025.0], scale=[300.0, 300.0, 25.0])
"""
Z_UP_TABLE_BOUNDS = np.array([[-300.0, -300.0, 0.0], [300.0, 300.0, 1050.0]])


@pytest.mark.worker
def test_run_exports_a_z_up_program_upright_in_every_format(tmp_path):
    from test_cli import _open_blend, meshcoder

    (tmp_path / "desk.py").write_text(Z_UP_TABLE)
    y_up = Z_UP_TABLE_BOUNDS[:, [0, 2, 1]] * [1, 1, -1]  # (x, y, z) -> (x, z, -y): glTF's Y-up
    y_up = np.sort(y_up, axis=0)
    for suffix, expected, said in ((".stl", Z_UP_TABLE_BOUNDS, "Z-up, as the program"),
                                   (".ply", Z_UP_TABLE_BOUNDS, "Z-up, as the program"),
                                   (".glb", y_up, "Y-up, turned from the program's Z-up"),
                                   (".obj", y_up, "Y-up, turned from the program's Z-up")):
        done = meshcoder("run", "desk.py", "-o", f"desk{suffix}", cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        assert f"written to desk{suffix} ({said})" in done.stdout and "(Y-up)" not in done.stdout
        np.testing.assert_allclose(trimesh.load(tmp_path / f"desk{suffix}", force="mesh").bounds, expected, atol=1e-3)
    done = meshcoder("run", "desk.py", "-o", "desk.blend", cwd=tmp_path)
    assert done.returncode == 0 and "(Z-up, as the program)" in done.stdout, done.stderr
    objects = _open_blend(tmp_path / "desk.blend")
    assert sorted(objects) == ["leg_1", "table top_2"]  # Blender is Z-up: no parent empty turns it
    np.testing.assert_allclose(objects["leg_1"]["world"], [[-50, -50, 0], [50, 50, 1000]], atol=1e-3)
    turned = meshcoder("run", "desk.py", "-o", "y.blend", "--up", "y", cwd=tmp_path)
    assert turned.returncode == 0 and "(Y-up, turned from the program's Z-up)" in turned.stdout, turned.stderr
    objects = _open_blend(tmp_path / "y.blend")
    assert objects["Y_up"]["type"] == "EMPTY" and objects["leg_1"]["parent"] == "Y_up"
    np.testing.assert_allclose(objects["leg_1"]["world"], [[-50, 0, -50], [50, 1000, 50]], atol=1e-3)
