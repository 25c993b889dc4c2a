"""Reconstruct in the studio vs on the command line: the overhead of the studio's reconstruct workflow.

The same input, budget, seed (0), method and up axis, three ways, interleaved per input:

* ``engine``: ``inference.reconstruct.reconstruct`` in a subprocess, its own Blender pool, as the studio calls it
  (points and normals from the file, no pool given), timing the call — the reference;
* ``cli``: ``meshcoder reconstruct INPUT --json`` in a subprocess, wall time from start to exit (Python start,
  imports and writing included) and the engine's own ``seconds`` from its JSON;
* ``studio``: the real StudioWindow under Xvfb: Reconstruct pressed → the program in the editor
  (``reconstruction_finished``), and → its parts drawn (``scene_updated``).

Overhead = studio (program in the editor) / engine − 1 (target ≤ 10 %). Inputs: the bundled demo cloud
(app/demo/chair_points.npz, 16,384 points) and a synthetic 3-part table sampled to 4,096 points.

    .venv/bin/python benchmarks/studio_reconstruct_overhead.py [--budget 10] [--method fit] [--repeats 1]

Needs a display; without one it re-runs itself under xvfb-run.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TABLE = """from bpy_lib import *

delete_all()

# part_1: top
create_primitive(name='top_1', primitive_type='cube', location=[0.0, 0.4, 0.0], scale=[0.5, 0.04, 0.3])

# part_2: leg
create_primitive(name='leg_2', primitive_type='cylinder', location=[-0.4, 0.0, 0.0], scale=[0.04, 0.36, 0.04])

# part_3: leg
create_primitive(name='leg_3', primitive_type='cylinder', location=[0.4, 0.0, 0.0], scale=[0.04, 0.36, 0.04])
"""


def synthetic_table(folder: Path) -> Path:
    """The 3-part table above, executed and sampled to 4,096 points with normals (seed 0)."""
    from inference.pointcloud import PointCloud, sample_surface, save_points
    from shape_api.executor import Executor

    with Executor(incremental=False) as executor:
        result = executor.run(TABLE)
    if not result.ok:
        raise RuntimeError(f"the synthetic table did not run: {result.error}")
    parts = list(result.parts.values())
    offsets = np.cumsum([0] + [len(p.vertices) for p in parts])[:-1]
    vertices = np.concatenate([p.vertices for p in parts])
    faces = np.concatenate([p.faces + o for p, o in zip(parts, offsets, strict=True)])
    points, normals = sample_surface(vertices, faces, 4096, seed=0)
    path = folder / "table.npz"
    save_points(path, PointCloud(points, normals))
    return path


def _child_env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]).rstrip(
        os.pathsep)}


def engine_child(path: Path, budget: float, method: str, up: str) -> None:
    """(In the subprocess) time ``reconstruct`` on the file's points as the studio calls it; print JSON."""
    from inference.pointcloud import load_points
    from inference.reconstruct import reconstruct

    cloud = load_points(path)
    start = time.perf_counter()
    result = reconstruct(cloud.points, cloud.normals, up=up, budget_s=budget, method=method, seed=0)
    seconds = time.perf_counter() - start
    print(json.dumps({"seconds": seconds, "parts": len(result.parts), "cd": float(result.cd)}))


def run_engine(path: Path, budget: float, method: str, up: str) -> dict:
    out = subprocess.run([sys.executable, __file__, "--engine-child", str(path), "--budget", str(budget),
                          "--method", method, "--up", up], capture_output=True, text=True, env=_child_env(),
                         check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def run_cli(path: Path, budget: float, method: str, up: str, folder: Path) -> dict:
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-m", "app.cli", "reconstruct", str(path), "--budget", str(budget),
                          "--method", method, "--up", up, "--seed", "0", "--json", "-o",
                          str(folder / f"{path.stem}_cli.py")], capture_output=True, text=True, env=_child_env(),
                         check=True, cwd=ROOT)
    wall = time.perf_counter() - start
    summary = json.loads(out.stdout)
    return {"wall": wall, "seconds": float(summary["seconds"]), "parts": len(summary["parts"]),
            "cd": float(summary["cd"])}


def run_studio(path: Path, budget: float, method: str, up: str) -> dict:
    from PySide6.QtCore import QEventLoop, QTimer

    from app.window import StudioWindow

    window = StudioWindow()
    window.resize(1600, 900)
    window.show()
    window.start(points=path)
    panel = window.reconstructor.panel
    panel.up.setCurrentIndex(panel.up.findData(up))
    panel.budget.setValue(budget)
    panel.method.setCurrentIndex(panel.method.findData(method))
    panel.normalized.setChecked(False)
    loop = QEventLoop()
    QTimer.singleShot(200, loop.quit)  # let the window settle (first paint) before the clock starts
    loop.exec()
    stamps: dict[str, float] = {}
    got: list = []
    window.reconstruction_finished.connect(lambda r: (stamps.setdefault("program", time.perf_counter()),
                                                      got.append(r)))
    window.scene_updated.connect(lambda: "program" in stamps and (stamps.setdefault("drawn", time.perf_counter()),
                                                                  loop.quit()))
    QTimer.singleShot(int(budget * 1000) * 6 + 120000, loop.quit)
    start = time.perf_counter()
    if not window.reconstruct():
        raise RuntimeError(f"the studio did not start reconstructing: {window.status_message.text()}")
    loop.exec()
    if "drawn" not in stamps:
        raise RuntimeError("the studio's reconstruction did not finish in time")
    result = got[0]
    # the program's box against the input's: the two views frame both, so a different frame or scale shows
    drawn = np.concatenate([p.vertices for p in window.parts.values()])
    points = window.session.points
    size = float(np.linalg.norm(np.ptp(points, axis=0)))
    offset = float(np.linalg.norm(drawn.min(0) + drawn.max(0) - points.min(0) - points.max(0)) / 2) / size
    scale = float(np.linalg.norm(np.ptp(drawn, axis=0))) / size
    window.session.dirty = False
    window.editor.setSavePoint()
    window.close()
    return {"program": stamps["program"] - start, "drawn": stamps["drawn"] - start, "parts": len(result.parts),
            "cd": float(result.cd), "engine": float(result.seconds), "scale": scale, "offset": offset}


def main() -> None:
    parser = argparse.ArgumentParser(description="studio reconstruct overhead vs the command line")
    parser.add_argument("--budget", type=float, default=10.0)
    parser.add_argument("--method", default="fit", choices=("hybrid", "fit", "model"))
    parser.add_argument("--up", default="y", choices=("y", "z", "x"))
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--inputs", nargs="*", default=["chair", "table"], choices=("chair", "table"))
    parser.add_argument("--engine-child", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.engine_child is not None:
        engine_child(args.engine_child, args.budget, args.method, args.up)
        return
    if not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        sys.exit(subprocess.call(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24", sys.executable, *sys.argv]))
    folder = Path(tempfile.mkdtemp(prefix="studio_overhead_"))
    os.environ.setdefault("MESHCODER_STUDIO_HOME", str(folder / "home"))
    from PySide6.QtWidgets import QApplication

    from app.demo import DEMO_POINTS

    app = QApplication.instance() or QApplication([])
    inputs = {"chair": DEMO_POINTS, "table": synthetic_table(folder) if "table" in args.inputs else None}
    print(f"budget {args.budget:g} s, method {args.method}, up +{args.up.upper()}, seed 0; load average "
          f"{os.getloadavg()[0]:.1f} at the start")
    print(f"{'input':7s} {'engine':>8s} {'cli wall':>9s} {'cli eng':>8s} {'studio':>8s} {'drawn':>8s} "
          f"{'overhead':>9s}  parts e/c/s   CD engine / studio   program box vs input (size ratio, offset)")
    for name in args.inputs:
        path = inputs[name]
        for _ in range(args.repeats):
            engine = run_engine(path, args.budget, args.method, args.up)
            studio = run_studio(path, args.budget, args.method, args.up)
            cli = run_cli(path, args.budget, args.method, args.up, folder)
            overhead = studio["program"] / engine["seconds"] - 1
            print(f"{name:7s} {engine['seconds']:7.2f}s {cli['wall']:8.2f}s {cli['seconds']:7.2f}s "
                  f"{studio['program']:7.2f}s {studio['drawn']:7.2f}s {overhead * 100:8.1f}%  "
                  f"{engine['parts']}/{cli['parts']}/{studio['parts']}   {engine['cd']:.3g} / {studio['cd']:.3g}   "
                  f"{studio['scale']:.3f}, {studio['offset']:.3f}", flush=True)
    print(f"load average {os.getloadavg()[0]:.1f} at the end")
    del app


if __name__ == "__main__":
    main()
