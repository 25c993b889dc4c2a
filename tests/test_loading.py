"""The one input loader (inference.loading.load_input): a mesh's pieces become proposed part ids, the CLI, the
evaluation and (tests/test_studio_reconstruct.py) the studio read a file alike, and the engine verifies the
proposal instead of keeping it (the desk of issue 20)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

from inference.loading import load_input
from inference.pointcloud import PointCloud, save_points

ROOT = Path(__file__).resolve().parent.parent


def two_boxes_glb(path: Path) -> Path:
    """A GLB of two named nodes: a slab and a block beside it (metres, Y up)."""
    scene = trimesh.Scene()
    slab = trimesh.creation.box(extents=(0.8, 0.05, 0.4))
    block = trimesh.creation.box(extents=(0.2, 0.3, 0.2))
    block.apply_translation((0.0, -0.3, 0.0))
    scene.add_geometry(slab, node_name="slab", geom_name="slab")
    scene.add_geometry(block, node_name="block", geom_name="block")
    scene.export(path)
    return path


def _plate(ys, zs, cells, x0, x1) -> trimesh.Trimesh:
    """One closed mesh: the union of grid cells (i along ``ys``, j along ``zs``) extruded from x0 to x1."""
    index: dict[tuple, int] = {}
    vertices, faces = [], []

    def v(x, i, j) -> int:
        if (x, i, j) not in index:
            index[(x, i, j)] = len(vertices)
            vertices.append((x, ys[i], zs[j]))
        return index[(x, i, j)]

    def quad(a, b, c, d) -> None:
        faces.extend([(a, b, c), (a, c, d)])

    for i, j in cells:
        quad(v(x0, i, j), v(x0, i, j + 1), v(x0, i + 1, j + 1), v(x0, i + 1, j))
        quad(v(x1, i, j), v(x1, i + 1, j), v(x1, i + 1, j + 1), v(x1, i, j + 1))
        if (i - 1, j) not in cells:
            quad(v(x0, i, j), v(x1, i, j), v(x1, i, j + 1), v(x0, i, j + 1))
        if (i + 1, j) not in cells:
            quad(v(x0, i + 1, j), v(x0, i + 1, j + 1), v(x1, i + 1, j + 1), v(x1, i + 1, j))
        if (i, j - 1) not in cells:
            quad(v(x0, i, j), v(x0, i + 1, j), v(x1, i + 1, j), v(x1, i, j))
        if (i, j + 1) not in cells:
            quad(v(x0, i, j + 1), v(x1, i, j + 1), v(x1, i + 1, j + 1), v(x0, i + 1, j + 1))
    return trimesh.Trimesh(np.array(vertices, float), np.array(faces), process=False)


def desk_obj(path: Path) -> Path:
    """Issue 20's desk: Z up, metres, a wooden top and two H-shaped metal leg frames (legs and a stretcher each,
    one closed mesh per frame), the metal in one OBJ group, so the file's pieces are the top and both frames."""
    h_cells = {(0, 0), (0, 1), (0, 2), (2, 0), (2, 1), (2, 2), (1, 1)}
    frames = [_plate([-0.27, -0.23, 0.23, 0.27], [0.0, 0.10, 0.14, 0.72], h_cells, x - 0.02, x + 0.02)
              for x in (-0.55, 0.55)]
    top = _plate([-0.3, 0.3], [0.72, 0.75], {(0, 0)}, -0.6, 0.6)
    lines, base = [], 1
    for name, mesh in (("wood", top), ("metal", trimesh.util.concatenate(frames))):
        lines += [f"o {name}", f"usemtl {name}"]
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in mesh.vertices]
        lines += [f"f {a + base} {b + base} {c + base}" for a, b, c in mesh.faces]
        base += len(mesh.vertices)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def test_mesh_pieces_are_proposed_part_ids_and_point_files_have_none(tmp_path):
    glb = load_input(two_boxes_glb(tmp_path / "two.glb"), n=3000, seed=2)
    assert glb.points.shape == (3000, 3) and glb.normals.shape == (3000, 3) and glb.units == "m"
    assert len(np.unique(glb.part_ids)) == 2
    below = glb.points[:, 1] < -0.1  # the block's points, apart from the slab's
    assert len(np.unique(glb.part_ids[below])) == 1 and len(np.unique(glb.part_ids[~below])) == 1
    again = load_input(tmp_path / "two.glb", n=3000, seed=2)
    np.testing.assert_array_equal(again.points, glb.points)
    np.testing.assert_array_equal(again.part_ids, glb.part_ids)
    cloud = tmp_path / "cloud.npz"
    save_points(cloud, PointCloud(glb.points[:500]))
    points = load_input(cloud)
    assert points.part_ids is None and points.normals is None and points.units is None and len(points.points) == 500
    desk = load_input(desk_obj(tmp_path / "desk.obj"))
    assert desk.units is None and len(np.unique(desk.part_ids)) == 2  # the top, and both frames as one piece


def test_evaluation_samples_a_mesh_as_the_loader_does(tmp_path):
    from inference.evaluate.samples import mesh_samples

    path = two_boxes_glb(tmp_path / "two.glb")
    [sample] = list(mesh_samples([path], n_points=4000, seed=5))
    loaded = load_input(path, n=4000, seed=5)
    np.testing.assert_array_equal(sample.points, loaded.points)
    np.testing.assert_array_equal(sample.normals, loaded.normals)
    np.testing.assert_array_equal(sample.part_ids, loaded.part_ids)
    assert sample.reference[1] is not None  # compared with the mesh itself


@pytest.mark.worker
@pytest.mark.slow
def test_the_cli_and_the_evaluation_reconstruct_a_glb_into_the_same_program(tmp_path):
    from inference.evaluate.methods import WarmPools, resolve_method
    from inference.evaluate.samples import mesh_samples

    path = two_boxes_glb(tmp_path / "two.glb")
    cli = subprocess.run([sys.executable, "-m", "app.cli", "reconstruct", str(path), "--json", "--budget", "20"],
                         capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert cli.returncode == 0, cli.stderr
    [sample] = list(mesh_samples([path]))
    pools = WarmPools()
    try:
        program = resolve_method("hybrid", "meshes", 20.0, pools=pools)(sample.points, sample.normals,
                                                                         sample.part_ids)
    finally:
        pools.close()
    assert program.code == json.loads(cli.stdout)["code"]
    assert program.parts == 2


@pytest.mark.worker
@pytest.mark.slow
def test_a_desk_with_both_leg_frames_in_one_piece_is_not_one_block(tmp_path):
    """Issue 20: the pieces were kept as parts, so both frames became one solid block (2 parts, CD 1.0e-2, IoU
    0.46 by ``meshcoder metrics``); verified like any split they are legs and stretchers (7 parts, CD 7.9e-5)."""
    from inference.metrics import chamfer_distance
    from inference.reconstruct import reconstruct
    from inference.reconstruct.pools import make_pool
    from shape_api.executor.result import merge_parts

    path = desk_obj(tmp_path / "desk.obj")
    loaded = load_input(path)
    pool = make_pool(2)
    try:
        # no deadline: what is tested is the verification of the pieces, which a loaded machine must not cut
        result = reconstruct(loaded.points, loaded.normals, up="z", budget_s=20.0, pool=pool,
                             part_ids=loaded.part_ids, deadline_s=math.inf)
        run = pool.map([result.code])[0]
    finally:
        pool.close()
    for part in result.parts:  # no frame part holds points of both frames (the top spans both: it rests on them)
        mine = loaded.points[part.point_indices]
        if np.median(mine[:, 2]) < 0.7:
            assert not (np.mean(mine[:, 0] < -0.3) > 0.1 and np.mean(mine[:, 0] > 0.3) > 0.1), part.name
    assert len(result.parts) >= 5  # the top, and at least two legs per frame
    vertices, faces = merge_parts(run.parts)
    surface = trimesh.Trimesh(vertices, faces, process=False).sample(20000)
    scale = 2.0 / np.ptp(loaded.points, axis=0).max()  # the paper's normalisation: longest side 2
    assert chamfer_distance(surface * scale, loaded.points * scale) < 1e-3  # the block scored 1.0e-2


def test_the_decomposition_verifies_proposed_parts_instead_of_keeping_them():
    from inference.pointcloud import sample_surface
    from inference.reconstruct.decompose.chunks import decompose
    from inference.reconstruct.inputs.cloud import prepare

    left, right = trimesh.creation.box(extents=(0.2, 1.0, 0.2)), trimesh.creation.box(extents=(0.2, 1.0, 0.2))
    left.apply_translation((-0.6, 0.0, 0.0))
    right.apply_translation((0.6, 0.0, 0.0))
    both = trimesh.util.concatenate([left, right])
    points, normals = sample_surface(np.asarray(both.vertices), np.asarray(both.faces), 4000, seed=0)
    work = prepare(points, normals)
    x = work.points[:, 0]
    one_piece = decompose(work.points, work.normals, hint=np.zeros(len(x), int))  # both posts as one piece
    assert len(np.unique(one_piece)) == 2 and not set(one_piece[x < 0]) & set(one_piece[x > 0])
    halves = decompose(work.points, work.normals, hint=(work.points[:, 1] > 0).astype(int))  # cut across each post
    assert len(np.unique(halves)) == 2  # each post is one box again
