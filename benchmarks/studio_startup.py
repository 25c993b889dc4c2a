"""The demo's first minute: how long ``./scripts/run`` (``meshcoder-studio app/demo/chair_points.npz --reconstruct``)
takes to put a window on the display, the studio's own window, and the reconstructed program in the editor.

    python benchmarks/studio_startup.py [--rounds N] [--against CHECKOUT] [--no-busy]

Each round starts the real command's ``app.main.main`` with the demo's arguments in a fresh Python process on a
virtual display of its own (Xvfb), with a fresh studio home (no recovery offer), while one other process keeps a
core busy (``--no-busy``: not). The clock starts just before the process does. The process is watched from inside
by an application event filter installed before ``main`` runs (it only records when each window is first exposed)
and by the studio window's ``reconstruction_finished`` (the program is in the editor). Printed per round and as
medians: time to the first window (``window``), to the studio's main window (``studio``) and to the code (``code``);
``--against`` runs another checkout's studio (e.g. main's) in alternating rounds and prints the ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import select
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEMO_ARGS = ["app/demo/chair_points.npz", "--reconstruct"]  # what scripts/run passes with no arguments
MILESTONES = ("window", "studio", "code")
LIMIT_S = 600.0

DRIVER = r"""
import json, sys, time
start = float(sys.argv[1])
from PySide6.QtCore import QEvent, QObject, QTimer
from PySide6.QtWidgets import QApplication

app = QApplication(sys.argv[:1])
seen = set()

def stamp(what):
    if what not in seen:
        seen.add(what)
        print(json.dumps({what: time.time() - start}), flush=True)

class Watch(QObject):
    def eventFilter(self, obj, event):
        if event.type() == QEvent.Type.Expose and hasattr(obj, "isTopLevel") and obj.isTopLevel() and obj.isExposed():
            stamp("window")
            if obj.title().endswith("\u2014 MeshCoder Studio"):
                stamp("studio")
        return False

watch = Watch()
app.installEventFilter(watch)

def hook():
    windows = [w for w in app.topLevelWidgets() if type(w).__name__ == "StudioWindow"]
    if windows:
        finder.stop()
        windows[0].reconstruction_finished.connect(lambda result: stamp("code"))

finder = QTimer()
finder.timeout.connect(hook)
finder.start(50)
from app.main import main
main(sys.argv[2:])
"""


def _xvfb() -> tuple[subprocess.Popen, str]:
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1920x1080x24", "-nolisten", "tcp"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    number = b""
    while not number.endswith(b"\n"):
        chunk = os.read(read, 16)
        if not chunk:
            raise RuntimeError("Xvfb did not start")
        number += chunk
    os.close(read)
    return server, f":{number.decode().strip()}"


def one_round(checkout: Path, display: str) -> dict[str, float]:
    home = Path(tempfile.mkdtemp(prefix="studio_startup_"))
    env = dict(os.environ, DISPLAY=display, PYTHONPATH=str(checkout), MESHCODER_STUDIO_HOME=str(home))
    env.pop("WAYLAND_DISPLAY", None)
    start = time.time()
    proc = subprocess.Popen([sys.executable, "-c", DRIVER, repr(start), *DEMO_ARGS], cwd=checkout, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, start_new_session=True)
    times: dict[str, float] = {}
    try:
        while "code" not in times and time.time() - start < LIMIT_S:
            ready, _, _ = select.select([proc.stdout], [], [], 5.0)
            if ready:
                line = proc.stdout.readline()
                if not line:
                    break  # the studio exited
                times.update(json.loads(line))
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the benchmark's own child (and its workers): no questions
        proc.wait(30)
        shutil.rmtree(home, ignore_errors=True)
    return times


def _median(rounds: list[dict[str, float]], what: str) -> float:
    values = [r[what] for r in rounds if what in r]
    return statistics.median(values) if values else float("nan")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=1)
    parser.add_argument("--against", type=Path, help="another checkout to measure in alternating rounds")
    parser.add_argument("--no-busy", action="store_true", help="no extra busy core")
    args = parser.parse_args()
    checkouts = [("this", ROOT)] + ([("against", args.against.resolve())] if args.against else [])
    server, display = _xvfb()
    busy = None if args.no_busy else subprocess.Popen([sys.executable, "-c", "while True: pass"])
    results: dict[str, list[dict[str, float]]] = {name: [] for name, _ in checkouts}
    try:
        for k in range(args.rounds):
            for name, checkout in (checkouts if k % 2 == 0 else checkouts[::-1]):
                load = os.getloadavg()[0]
                times = one_round(checkout, display)
                results[name].append(times)
                print(f"round {k + 1} {name:8} load {load:5.1f}  " + "  ".join(
                    f"{m} {times[m]:6.2f} s" if m in times else f"{m}   none" for m in MILESTONES), flush=True)
    finally:
        if busy is not None:
            busy.kill()
            busy.wait()
        server.terminate()
        server.wait(10)
    for name, _ in checkouts:
        print(f"median {name:8} " + "  ".join(f"{m} {_median(results[name], m):6.2f} s" for m in MILESTONES))
    if args.against:
        print("ratio this/against " + "  ".join(
            f"{m} {_median(results['this'], m) / _median(results['against'], m):.2f}" for m in MILESTONES))


if __name__ == "__main__":
    main()
