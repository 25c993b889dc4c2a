"""Normals the input stage estimates, against the true ones: on simulated scans and on whole clouds.

For every object (the dev set's half, scanned by ``inference.scan`` from its mesh; the synthetic object test
set, scanned from its dense clouds), the cloud goes through the engine's input stage
(``inference.reconstruct.inputs.cloud.prepare``, no normals given) and its estimated normals are compared with
the true normals of the points it kept: the mean unsigned angle (how well the plane is found) and the share
pointing the wrong way (how well it is oriented). Rows: the scan (VIEWS views, ELEVATION, NOISE), the same scan
with its viewpoints handed over (where the tree's ``prepare`` takes them), and the whole clean cloud. The file
is self-contained, so the same script measures an older tree (``PYTHONPATH=/work/wt/base``)::

    PYTHONPATH=. python benchmarks/scan_normals.py
    PYTHONPATH=/work/wt/base python benchmarks/scan_normals.py
"""

from __future__ import annotations

import argparse
import inspect
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from inference.devset import mesh_path, read_manifest, select
from inference.evaluate.samples import dataset_samples
from inference.pointcloud import load_mesh, sample_surface
from inference.reconstruct.inputs.cloud import prepare
from inference.scan import ScanSettings, scan_mesh, scan_points

DEVSET = Path("/work/data/devset")
SYNTHETIC = Path("/work/data/eval/objects")
POINTS = 16384


def errors(points: np.ndarray, true: np.ndarray, up: str, viewpoints: np.ndarray | None = None
           ) -> tuple[float, float, float]:
    """Mean unsigned angle (degrees), share flipped, seconds of the input stage."""
    start = time.perf_counter()
    work = prepare(points, None, up=up) if viewpoints is None else prepare(points, None, up=up, viewpoints=viewpoints)
    seconds = time.perf_counter() - start
    rotation = np.asarray(work.to_work.R)
    expected = true[work.source] @ rotation.T
    expected /= np.maximum(np.linalg.norm(expected, axis=1, keepdims=True), 1e-12)
    dot = np.einsum("ij,ij->i", work.normals, expected)
    return float(np.degrees(np.arccos(np.clip(np.abs(dot), 0, 1))).mean()), float(np.mean(dot < 0)), seconds


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--split", default="test", choices=("val", "test"))
    parser.add_argument("--views", type=int, default=3)
    parser.add_argument("--elevation", type=float, default=30.0)
    parser.add_argument("--noise", type=float, default=0.005)
    parser.add_argument("--synthetic", type=int, default=1, help="synthetic test objects per category (default 1)")
    args = parser.parse_args()
    takes_viewpoints = "viewpoints" in inspect.signature(prepare).parameters
    try:
        from inference.scan import mesh_scan, surface_scan
    except ImportError:  # an older tree: scans without their viewpoints
        mesh_scan = surface_scan = None
    rows: dict[str, list[tuple[float, float, float]]] = {}

    def measure(kind: str, name: str, cloud_points, true, up, viewpoints=None) -> None:
        result = errors(np.asarray(cloud_points, dtype=np.float64), np.asarray(true, dtype=np.float64), up,
                        viewpoints)
        rows.setdefault(kind, []).append(result)
        print(f"  {kind:26} {name:32} {result[0]:6.2f}° {100 * result[1]:6.2f} % flipped {result[2]:5.2f} s",
              file=sys.stderr)

    entries = [e for e in select(read_manifest(DEVSET), args.split, False) if e.source != "reference"]
    for e in entries:
        settings = ScanSettings(views=args.views, elevation_deg=args.elevation, noise=args.noise, up=e.up,
                                keep_normals=True)
        vertices, faces = load_mesh(mesh_path(DEVSET, e, None))
        scan = mesh_scan(vertices, faces, POINTS, settings) if mesh_scan else None
        cloud = scan.cloud if scan else scan_mesh(vertices, faces, POINTS, settings)
        measure("dev set scan", e.name, cloud.points, cloud.normals, e.up)
        if scan is not None and takes_viewpoints:
            measure("dev set scan + viewpoints", e.name, cloud.points, cloud.normals, e.up, scan.viewpoints)
        points, normals = sample_surface(vertices, faces, POINTS, seed=0)
        measure("dev set whole, clean", e.name, points, normals, e.up)
    for sample in dataset_samples(SYNTHETIC, "objects", "test", args.synthetic):
        settings = ScanSettings(views=args.views, elevation_deg=args.elevation, noise=args.noise, keep_normals=True)
        n = len(sample.points) // 4
        scan = surface_scan(sample.points, sample.normals, n, settings) if surface_scan else None
        cloud = scan.cloud if scan else scan_points(sample.points, sample.normals, n, settings)
        measure("synthetic scan", sample.id, cloud.points, cloud.normals, "y")
        if scan is not None and takes_viewpoints:
            measure("synthetic scan + viewpoints", sample.id, cloud.points, cloud.normals, "y", scan.viewpoints)
        measure("synthetic whole, clean", sample.id, sample.points, sample.normals, "y")
    print(f"\nnormals estimated by the input stage against the true ones ({args.views} views at "
          f"{args.elevation:g}°, noise {args.noise:g} of the diagonal; dev set {args.split} half, "
          f"{len(entries)} objects; synthetic objects, {args.synthetic} per category)")
    print(f"{'cloud':28} {'objects':>7} {'mean angle':>10} {'flipped':>8} {'s/object':>8}")
    for kind, results in rows.items():
        angle, flipped, seconds = (statistics.mean(r[i] for r in results) for i in range(3))
        print(f"{kind:28} {len(results):7d} {angle:9.2f}° {100 * flipped:7.2f} % {seconds:8.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
