"""Reproduce the reference MeshCoder examples (bowl, lamp, table) and compare with their exported GLB meshes.

Each GLB (Blender glTF exporter, +Y up) holds one node per part, named like the script's objects. Its world
coordinates are the script's Blender world coordinates moved by one small rigid transform per file (about
0.1-2° and a few tenths of a unit; inspected node by node), so the comparison first registers the two with the
rotation and translation that best map our part centroids onto the GLB's, then measures the normalized
L2 Chamfer distance (longest bbox side of the reference scaled to 1) per part and for the whole object.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest
import trimesh

import shape_api.bpy_lib as bpy_lib
from inference.metrics import chamfer_distance, point_to_mesh_distance, surface_area
from inference.pointcloud import sample_surface
from shape_api.bpy_lib._scene import mesh_arrays

EXAMPLES = ("bowl", "lamp", "table")
TARGET_CD = 1e-4
# Two independent area-uniform samplings of one surface of area A (n points each) already score about
# 2A/(πn); n is chosen so that this sampling floor stays at a fifth of the target.
NOISE_FLOOR = TARGET_CD / 5
MAX_SAMPLES = 400_000
MAX_REGISTRATION_DEG = 3.0
MAX_DEVIATION = TARGET_CD / 100  # float32 round-off is ~1e-13; the bowl's unfitted 0.12° turn gives ~2e-7

Meshes = dict[str, tuple[np.ndarray, np.ndarray]]


def run_example(script: str) -> Meshes:
    """Execute a reference script against our bpy_lib; world-space triangles of every MESH object by name."""
    import bpy

    exec(compile(script, "<reference script>", "exec"), {"__name__": "__reference__"})
    meshes = {o.name: mesh_arrays(o) for o in bpy.data.objects if o.type == "MESH"}
    return {name: (v.astype(np.float64), f.astype(np.int64)) for name, (v, f) in meshes.items()}


def load_glb_parts(path) -> Meshes:
    scene = trimesh.load(path, force="scene")
    parts = {}
    for node in scene.graph.nodes_geometry:
        transform, geometry = scene.graph[node]
        mesh = scene.geometry[geometry]
        parts[node] = (trimesh.transform_points(mesh.vertices, transform), np.asarray(mesh.faces))
    return parts


def surface_centroid(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    tri = vertices[faces]
    area = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    return (area[:, None] * tri.mean(axis=1)).sum(axis=0) / area.sum()


def rigid_registration(ours: Meshes, ref: Meshes) -> tuple[np.ndarray, np.ndarray]:
    """Rotation R and translation t minimising |R·c_ours + t - c_ref| over part centroids (Kabsch).

    With fewer than three parts only the translation is fitted.
    """
    names = sorted(ref)
    a = np.array([surface_centroid(*ours[n]) for n in names])
    b = np.array([surface_centroid(*ref[n]) for n in names])
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    if len(names) < 3:
        return np.eye(3), cb - ca
    u, _, vt = np.linalg.svd((a - ca).T @ (b - cb))
    d = np.sign(np.linalg.det(vt.T @ u.T))
    rot = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return rot, cb - rot @ ca


def normalized_cd(ours: tuple[np.ndarray, np.ndarray], ref: tuple[np.ndarray, np.ndarray]) -> tuple[float, int]:
    """L2 Chamfer distance after mapping both by the reference bbox (centre 0, longest side 1), and the sample size."""
    low, high = ref[0].min(axis=0), ref[0].max(axis=0)
    centre, scale = (low + high) / 2.0, 1.0 / float(np.max(high - low))
    normalized_area = surface_area(*ref) * scale ** 2
    n = int(min(MAX_SAMPLES, max(10_000, 2 * normalized_area / (np.pi * NOISE_FLOOR))))
    a, _ = sample_surface(*ours, n, seed=1, normals=False)
    b, _ = sample_surface(*ref, n, seed=2, normals=False)
    return chamfer_distance((a - centre) * scale, (b - centre) * scale), n


def surface_deviation(ours: tuple[np.ndarray, np.ndarray], ref: tuple[np.ndarray, np.ndarray], n: int = 2000) -> float:
    """Sampling-noise-free counterpart of the CD: mean squared exact point-to-surface distance, both ways,
    in the same normalized frame."""
    low, high = ref[0].min(axis=0), ref[0].max(axis=0)
    scale = 1.0 / float(np.max(high - low))
    a, _ = sample_surface(*ours, n, seed=3, normals=False)
    b, _ = sample_surface(*ref, n, seed=4, normals=False)
    d_ab = point_to_mesh_distance(a, *ref) * scale
    d_ba = point_to_mesh_distance(b, *ours) * scale
    return float(np.mean(d_ab ** 2) + np.mean(d_ba ** 2))


def merged(parts: Meshes) -> tuple[np.ndarray, np.ndarray]:
    verts, faces, offset = [], [], 0
    for name in sorted(parts):
        v, f = parts[name]
        verts.append(v)
        faces.append(f + offset)
        offset += len(v)
    return np.vstack(verts), np.vstack(faces)


@pytest.mark.parametrize("example", EXAMPLES)
def test_reference_example_reproduces_glb(example, shared_dir, blender_scene, monkeypatch):
    folder = shared_dir / "reference" / "meshcoder_examples"
    script_path, glb_path = folder / f"{example}.py", folder / f"{example}.glb"
    if not (script_path.is_file() and glb_path.is_file()):
        pytest.skip(f"{folder} lacks {example}.py/.glb")
    monkeypatch.setitem(sys.modules, "bpy_lib", bpy_lib)
    ours = run_example(script_path.read_text())
    ref = load_glb_parts(glb_path)
    assert sorted(ours) == sorted(ref), "part names differ from the GLB's nodes"

    import bpy
    leftovers = [o.name for o in bpy.data.objects if o.type != "MESH"]
    assert leftovers == [], f"helper curves/profiles leaked into the result: {leftovers}"
    for name in ref:
        # Same resolutions, segment rules, caps and shells give the same triangulation size.
        assert len(ours[name][1]) == len(ref[name][1]), f"{example}/{name}: triangle count"

    rot, shift = rigid_registration(ours, ref)
    angle = np.degrees(np.arccos(np.clip((np.trace(rot) - 1) / 2, -1, 1)))
    assert angle < MAX_REGISTRATION_DEG, f"registration needs a {angle:.2f}° turn: parts are misplaced"
    ours = {n: (v @ rot.T + shift, f) for n, (v, f) in ours.items()}

    scores = {name: normalized_cd(ours[name], ref[name]) for name in sorted(ref)}
    whole, n_whole = normalized_cd(merged(ours), merged(ref))
    print(f"\n{example}: registration turn {angle:.3f}°, whole-object CD {whole:.2e} ({n_whole} samples)")
    deviations = {name: surface_deviation(ours[name], ref[name]) for name in sorted(ref)}
    for name, (score, n) in scores.items():
        print(f"  {name:20s} CD {score:.2e} ({n} samples)  surface deviation {deviations[name]:.2e}")
    scores = {name: score for name, (score, _) in scores.items()}
    off = {n: d for n, d in deviations.items() if d > MAX_DEVIATION}
    assert not off, f"{example}: parts whose surfaces deviate from the GLB's: {off}"
    assert whole <= TARGET_CD, f"{example}: whole-object normalized CD {whole:.2e}"
    bad = {n: s for n, s in scores.items() if s > TARGET_CD}
    assert not bad, f"{example}: parts above {TARGET_CD}: {bad}"


def test_blender_addon_offers_bpy_lib(blender_scene, monkeypatch, tmp_path):
    from shape_api import blender_addon

    monkeypatch.delitem(sys.modules, "bpy_lib", raising=False)
    blender_addon.register()
    try:
        assert sys.modules["bpy_lib"] is bpy_lib
        script = "from bpy_lib import *\ndelete_all()\ncreate_primitive('box', 'cube', scale=[0.5, 0.5, 0.5])\n"
        assert list(run_example(script)) == ["box"]
    finally:
        blender_addon.unregister()
    assert "bpy_lib" not in sys.modules
    with pytest.raises(ImportError, match="no shape_api/bpy_lib"):
        blender_addon.install(tmp_path)
