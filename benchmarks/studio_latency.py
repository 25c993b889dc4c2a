"""Edit -> mesh-updated latency of the studio for a one-number edit (p50/p95 over 50 edits).

Measured from the editor change to the updated pixels (the part view rendered with the new meshes), for
the bundled demo (14 parts) and the 22-part armchair of the published size (benchmarks/armchair.py: 87
lines up to 576 characters, sweeps, bridge loops, revolutions), with the debounce at 0 ms (add the
debounce, 200 ms by default, for what a typing user sees). Baselines, measured in the same run: the same
edits executed directly by a non-incremental Executor (a full run), and by an incremental one as the studio's
worker runs them (the floor: what is left above it is the studio's own work — the thread hops, the meshes into
VTK, the part list, one render).

    .venv/bin/python benchmarks/studio_latency.py [--edits 50]

Needs a display; without one it re-runs itself under xvfb-run.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np


def edits(script: str, count: int) -> list[tuple[str, int, int, str]]:
    """``count`` one-number edits of the first ``scale=[`` x component: (new script, start, end, text)."""
    from app.customizer import call_at, rewrite

    offset = script.encode().index(b"scale=[")
    out = []
    current = script
    for k in range(count):
        site = call_at(current, offset)
        literal = next(lit for lit in site.literals if lit.label == "scale[0]")
        new, start, end, text = rewrite(current, literal, 0.05 + 0.01 * (k % 10 + 1))
        out.append((new, start, end, text))
        current = new
    return out


def studio_latencies(script: str, count: int) -> tuple[list[float], list[float]]:
    """Per edit: wall seconds from the edit to the updated pixels, and the CPU seconds the studio's process
    spent on it (every thread: GUI, job thread, the software renderer's; not the Blender worker) — the CPU
    figure is what a loaded machine cannot inflate."""
    from PySide6.QtCore import QEventLoop, QTimer

    from app.window import StudioWindow

    win = StudioWindow()
    win.show()
    loop = QEventLoop()
    win.scene_updated.connect(loop.quit)
    win.load_script_text(script, None)
    win.run_now()
    QTimer.singleShot(60000, loop.quit)
    loop.exec()
    win.runner.debounce_ms = 0
    times, cpu = [], []
    for _new, start, end, text in edits(script, count):
        t0, c0 = time.perf_counter(), time.process_time()
        win.editor.replace_range(start, end, text)
        loop.exec()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    win.session.dirty = False
    win.editor.setSavePoint()
    win.close()
    return times, cpu


def baseline_latencies(script: str, count: int, incremental: bool = False) -> list[float]:
    from shape_api.executor import Executor

    with Executor(incremental=incremental) as executor:
        executor.run(script)
        times = []
        for new, *_ in edits(script, count):
            t0 = time.perf_counter()
            result = executor.run(new)
            times.append(time.perf_counter() - t0)
            assert result.ok, result.error
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description="studio edit-to-mesh latency")
    parser.add_argument("--edits", type=int, default=50)
    args = parser.parse_args()
    if not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        sys.exit(subprocess.call(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24", sys.executable, *sys.argv]))
    os.environ.setdefault("MESHCODER_STUDIO_HOME", tempfile.mkdtemp(prefix="studio_bench_"))
    from armchair import armchair_script  # run as a script: this folder is on sys.path
    from PySide6.QtWidgets import QApplication

    from app.demo import DEMO_SCRIPT

    app = QApplication.instance() or QApplication([])
    scripts = {"demo chair (14 parts)": DEMO_SCRIPT.read_text(), "armchair (22 parts)": armchair_script()}
    print(f"load average {os.getloadavg()[0]:.1f} at the start")
    print(f"{'script':24s} {'studio p50':>11s} {'p95':>8s} {'CPU/edit':>9s} {'incremental p50':>16s} {'p95':>8s} "
          f"{'full run p50':>13s} {'p95':>8s}")
    for label, script in scripts.items():
        studio, cpu = (np.array(v) * 1000 for v in studio_latencies(script, args.edits))
        floor = np.array(baseline_latencies(script, args.edits, incremental=True)) * 1000
        base = np.array(baseline_latencies(script, args.edits)) * 1000
        p50, p95 = np.percentile(studio, [50, 95])
        f50, f95 = np.percentile(floor, [50, 95])
        b50, b95 = np.percentile(base, [50, 95])
        print(f"{label:24s} {p50:9.1f}ms {p95:6.1f}ms {np.median(cpu):7.1f}ms {f50:14.1f}ms {f95:6.1f}ms "
              f"{b50:11.1f}ms {b95:6.1f}ms", flush=True)
    print(f"load average {os.getloadavg()[0]:.1f} at the end")
    del app


if __name__ == "__main__":
    main()
