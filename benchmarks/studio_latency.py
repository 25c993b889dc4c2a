"""Edit -> updated-pixels latency of the studio for a one-number edit (p50/p95 over 50 edits).

Measured from the editor change to the updated pixels on screen: the part view's new frame composed into its
window and handed to the display (``QOpenGLWidget.frameSwapped`` after the render with the new meshes; the render
itself only fills VTK's framebuffer, the blit into the widget and the window's composition follow in Qt's next
paint). For the bundled demo (14 parts) and the 22-part armchair of the published size (benchmarks/armchair.py:
87 lines up to 576 characters, sweeps, bridge loops, revolutions), with the studio's default debounce (200 ms):
each edit comes after a pause of that length, as a single edit does, and runs at once (the edits of a burst of
typing that follow its first run once more when the burst ends), and the caret in the edited number, as when a user
types it (the customizer shows the call, the part is outlined in 3D). Baselines, measured in the same run: the same
edits executed directly by a non-incremental Executor (a full run), and by an incremental one as the studio's
worker runs them (the floor: what is left above it is the studio's own work — the thread hops, the meshes into
VTK, the part list, one render, one composed frame).

With ``--breakdown`` it also prints where an edit's time goes (medians): edit -> the job thread starts the run
(the GUI thread's work before the hand-over and the thread hop), ``Executor.run`` (parse, analysis, Blender
worker, mesh transfer), run end -> the render has finished (the hop back, meshes into VTK, part list, render),
render -> the frame is on screen (blit, composition, swap).

With ``--against CHECKOUT`` (e.g. main's worktree) it measures the studio of that checkout and this one's in
alternating rounds (``--rounds``, each in a fresh process of its own, the studio only), under the same load, and
prints each round, the medians over the rounds and their ratios (this / that).

    .venv/bin/python benchmarks/studio_latency.py [--edits 50] [--breakdown] [--against CHECKOUT [--rounds 3]]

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


STAGES = ("to job thread", "Executor.run", "to rendered", "to on screen")


def studio_latencies(script: str, count: int) -> tuple[list[float], list[float], list[tuple[float, ...]]]:
    """Per edit: wall seconds from the edit to the updated pixels on screen, the CPU seconds the studio's process
    spent on it (every thread: GUI, job thread, the software renderer's; not the Blender worker) — the CPU
    figure is what a loaded machine cannot inflate — and the seconds of each of ``STAGES``."""
    from PySide6.QtCore import QEventLoop, QTimer

    from app.window import StudioWindow

    win = StudioWindow()
    win.show()
    loop = QEventLoop()
    marks: dict[str, float] = {}

    def mark(name: str) -> None:
        marks.setdefault(name, time.monotonic())

    def on_swapped() -> None:
        if "rendered" in marks:  # the first frame composed after the render that drew the new meshes
            mark("shown")
            loop.quit()

    win.part_view.frame_rendered.connect(lambda: mark("rendered"))
    win.part_view.frameSwapped.connect(on_swapped)
    jobs: list = []
    win.runner.jobs.started.connect(jobs.append)
    guard = QTimer(singleShot=True)
    guard.timeout.connect(loop.quit)
    win.load_script_text(script, None)
    win.run_now()
    guard.start(60000)
    loop.exec()
    times, cpu, stages = [], [], []
    todo = edits(script, count)
    # The caret in the number, as when a user types it: the customizer shows its call and the part is outlined.
    win.editor.gotoPos(todo[0][1])
    for _new, start, end, text in todo:
        guard.start(win.runner.debounce_ms + 20)  # a pause before the edit (not timed): a single edit, not typing
        while guard.isActive():  # the whole pause, though a frame in it (the caret's outline) ends a loop
            loop.exec()
        marks.clear()
        jobs.clear()
        t0, c0 = time.monotonic(), time.process_time()
        win.editor.replace_range(start, end, text)
        guard.start(10000)
        loop.exec()
        if "shown" not in marks:
            raise RuntimeError("the edit's frame did not reach the screen within 10 s")
        times.append(marks["shown"] - t0)
        cpu.append(time.process_time() - c0)
        job, result = [j for j in jobs if j.name == "run"][-1], win.last_result
        run_end = job.started + result.seconds
        stages.append((job.started - t0, result.seconds, marks["rendered"] - run_end,
                       marks["shown"] - marks["rendered"]))
    guard.stop()
    win.session.dirty = False
    win.editor.setSavePoint()
    win.close()
    return times, cpu, stages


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


ROOT = Path(__file__).resolve().parents[1]


def studio_round(checkout: Path, count: int) -> dict[str, dict[str, float]]:
    """One round of this benchmark's studio measurement on ``checkout``'s code, in a process of its own."""
    with tempfile.TemporaryDirectory(prefix="studio_bench_") as folder:
        out = Path(folder) / "round.json"
        env = {**os.environ, "PYTHONPATH": str(checkout), "MESHCODER_STUDIO_HOME": folder}
        subprocess.run([sys.executable, __file__, "--edits", str(count), "--json", str(out)], env=env, check=True,
                       cwd=checkout, stdout=subprocess.DEVNULL)
        return json.loads(out.read_text())


def compare(against: Path, rounds: int, count: int) -> None:
    """Alternating rounds of ``against``'s studio and this one's; each round, the medians and the ratios."""
    if not (against / "app" / "window.py").is_file():
        raise SystemExit(f"--against {against}: not a checkout of this project (no app/window.py there)")
    figures: dict[str, list[dict]] = {"that": [], "this": []}
    print(f"load average {os.getloadavg()[0]:.1f} at the start; that = {against}, this = {ROOT}")
    for k in range(rounds):
        for side, checkout in (("that", against), ("this", ROOT)):
            figures[side].append(studio_round(checkout, count))
            row = "  ".join(f"{label}: {v['p50']:.1f}/{v['p95']:.1f} ms, CPU {v['cpu']:.1f} ms"
                            for label, v in figures[side][-1].items())
            print(f"round {k + 1} {side}: {row}  (load {os.getloadavg()[0]:.1f})", flush=True)
    print(f"\nmedians over {rounds} rounds of {count} edits (p50 / p95 / CPU per edit), this / that:")
    for label in figures["this"][0]:
        that, this = ([np.median([r[label][key] for r in figures[side]]) for key in ("p50", "p95", "cpu")]
                      for side in ("that", "this"))
        print(f"  {label:24s} that {that[0]:6.1f} / {that[1]:6.1f} / {that[2]:5.1f} ms   this {this[0]:6.1f} / "
              f"{this[1]:6.1f} / {this[2]:5.1f} ms   ratio {this[0] / that[0]:.2f} / {this[1] / that[1]:.2f} / "
              f"{this[2] / that[2]:.2f}")
        for side in ("that", "this"):
            stages = np.median([r[label]["stages"] for r in figures[side]], axis=0)
            print(f"    {side} median ms per stage: " + ", ".join(f"{s} {m:.1f}" for s, m in zip(STAGES, stages,
                                                                                                   strict=True)))
    print(f"load average {os.getloadavg()[0]:.1f} at the end")


def main() -> None:
    parser = argparse.ArgumentParser(description="studio edit-to-mesh latency")
    parser.add_argument("--edits", type=int, default=50)
    parser.add_argument("--breakdown", action="store_true", help="also print where an edit's time goes")
    parser.add_argument("--against", type=Path, metavar="CHECKOUT",
                        help="compare with another checkout's studio (e.g. main), in alternating rounds")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of each side with --against")
    parser.add_argument("--json", type=Path, help=argparse.SUPPRESS)  # one round's studio figures (for --against)
    args = parser.parse_args()
    if not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        sys.exit(subprocess.call(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24", sys.executable, *sys.argv]))
    if args.against is not None:
        compare(args.against.resolve(), args.rounds, args.edits)
        return
    os.environ.setdefault("MESHCODER_STUDIO_HOME", tempfile.mkdtemp(prefix="studio_bench_"))
    from armchair import armchair_script  # run as a script: this folder is on sys.path
    from PySide6.QtWidgets import QApplication

    from app.demo import DEMO_SCRIPT

    app = QApplication.instance() or QApplication([])
    scripts = {"demo chair (14 parts)": DEMO_SCRIPT.read_text(), "armchair (22 parts)": armchair_script()}
    if args.json is not None:
        rounds = {}
        for label, script in scripts.items():
            studio, cpu, stages = (np.array(v) * 1000 for v in studio_latencies(script, args.edits))
            rounds[label] = {"p50": float(np.percentile(studio, 50)), "p95": float(np.percentile(studio, 95)),
                             "cpu": float(np.median(cpu)), "stages": np.median(stages, axis=0).tolist()}
        args.json.write_text(json.dumps(rounds))
        del app
        return
    print(f"load average {os.getloadavg()[0]:.1f} at the start")
    print(f"{'script':24s} {'studio p50':>11s} {'p95':>8s} {'CPU/edit':>9s} {'incremental p50':>16s} {'p95':>8s} "
          f"{'full run p50':>13s} {'p95':>8s}")
    breakdowns = {}
    for label, script in scripts.items():
        studio, cpu, stages = (np.array(v) * 1000 for v in studio_latencies(script, args.edits))
        breakdowns[label] = np.median(stages, axis=0)
        floor = np.array(baseline_latencies(script, args.edits, incremental=True)) * 1000
        base = np.array(baseline_latencies(script, args.edits)) * 1000
        p50, p95 = np.percentile(studio, [50, 95])
        f50, f95 = np.percentile(floor, [50, 95])
        b50, b95 = np.percentile(base, [50, 95])
        print(f"{label:24s} {p50:9.1f}ms {p95:6.1f}ms {np.median(cpu):7.1f}ms {f50:14.1f}ms {f95:6.1f}ms "
              f"{b50:11.1f}ms {b95:6.1f}ms", flush=True)
    if args.breakdown:
        print(f"\nmedian ms per stage: {'script':24s}" + "".join(f"{s:>16s}" for s in STAGES))
        for label, medians in breakdowns.items():
            print(f"{'':21s}{label:24s}" + "".join(f"{m:16.1f}" for m in medians))
    print(f"load average {os.getloadavg()[0]:.1f} at the end")
    del app


if __name__ == "__main__":
    main()
