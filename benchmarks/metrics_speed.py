"""Speed of inference.metrics: Chamfer on 2 x 100k points, voxel IoU at 32^3, point-to-mesh distance.

Each figure comes with a baseline measured in the same run: brute-force chunked numpy nearest
neighbours (timed on a subsample and scaled up by the pair count) for Chamfer and point-to-mesh.
Run: .venv/bin/python benchmarks/metrics_speed.py [--points 100000]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import trimesh

from inference.metrics import _point_triangle_distance, chamfer_distance, point_to_mesh_distance, voxel_iou
from inference.pointcloud import sample_surface


def timed(func, repeat: int = 3) -> tuple[float, object]:
    best, value = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        value = func()
        best = min(best, time.perf_counter() - start)
    return best, value


def brute_nn_sq(a: np.ndarray, b: np.ndarray, chunk: int = 256) -> np.ndarray:
    """Squared distance from each row of a to its nearest row of b, all pairs in chunks."""
    b_sq = (b ** 2).sum(axis=1)
    out = np.empty(len(a))
    for start in range(0, len(a), chunk):
        block = a[start:start + chunk]
        d2 = (block ** 2).sum(axis=1)[:, None] - 2 * block @ b.T + b_sq[None]
        out[start:start + chunk] = np.maximum(d2.min(axis=1), 0)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=100_000, help="points per cloud (default 100000)")
    parser.add_argument("--subsample", type=int, default=2_000, help="baseline query points (default 2000)")
    args = parser.parse_args()

    sphere = trimesh.creation.icosphere(subdivisions=5, radius=0.5)  # 20480 triangles
    cube = trimesh.creation.box(extents=[0.9, 0.9, 0.9])
    a, _ = sample_surface(sphere.vertices, sphere.faces, args.points, seed=0, normals=False)
    b, _ = sample_surface(cube.vertices, cube.faces, args.points, seed=1, normals=False)
    a, b = a.astype(np.float64), b.astype(np.float64)

    t_cd, cd = timed(lambda: chamfer_distance(a, b))
    sub = args.subsample
    t_brute, brute_sq = timed(lambda: brute_nn_sq(a[:sub], b), repeat=1)
    t_brute_full = t_brute * 2 * len(a) / sub  # both directions, every query point
    check = brute_sq.mean()
    print(f"chamfer 2 x {args.points} points (cKDTree): {t_cd * 1e3:8.1f} ms   cd={cd:.6g}")
    print(f"  brute-force numpy NN, extrapolated from {sub} queries: {t_brute_full * 1e3:8.1f} ms"
          f"   speed-up x{t_brute_full / t_cd:.1f}   (subsample mean a->b {check:.6g})")

    for name, (x, y) in {"solid (sphere vs cube meshes)": (sphere, cube),
                         "surface (sphere points vs cube mesh)": (a, cube)}.items():
        t_iou, (iou, mode) = timed(lambda x=x, y=y: voxel_iou(x, y, resolution=32))
        print(f"voxel IoU 32^3, {name}: {t_iou * 1e3:8.1f} ms   iou={iou:.4f} mode={mode}")

    # Scan-like queries: surface samples with noise, as when measuring a point cloud against a mesh.
    queries = a[:20_000] + np.random.default_rng(2).normal(scale=0.01, size=(20_000, 3))
    t_pm, dist = timed(lambda: point_to_mesh_distance(queries, sphere.vertices, sphere.faces), repeat=1)
    tri = sphere.vertices[sphere.faces]
    few = 200
    start = time.perf_counter()
    brute = np.array([_point_triangle_distance(np.repeat(p[None], len(tri), 0), tri).min() for p in queries[:few]])
    t_pm_brute = (time.perf_counter() - start) * len(queries) / few
    print(f"point-to-mesh, 20000 near-surface points x {len(tri)} triangles: {t_pm * 1e3:8.1f} ms   "
          f"brute force (extrapolated from {few}): {t_pm_brute * 1e3:8.1f} ms   speed-up x{t_pm_brute / t_pm:.1f}"
          f"   max |diff| {np.abs(dist[:few] - brute).max():.2g}")


if __name__ == "__main__":
    main()
