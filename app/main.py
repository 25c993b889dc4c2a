"""``meshcoder-studio [SCRIPT.py] [POINTS] [--reconstruct]``: open the studio (the bundled demo when no file is
given); ``--reconstruct`` starts reconstructing the points on launch."""

from __future__ import annotations

import argparse
import os
import signal
import sys
import time
from pathlib import Path

from app import files

APP_NAME = "MeshCoder Studio"
LEAVE_WAIT_MS = 1500  # how long a signal's exit lets the executor's thread finish


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="meshcoder-studio", description="Edit MeshCoder object scripts live.")
    parser.add_argument("files", nargs="*", type=Path, metavar="FILE",
                        help="an object script (.py) and/or a point cloud or mesh "
                             f"({', '.join(files.POINT_SUFFIXES)}); none opens the demo")
    parser.add_argument("--reconstruct", action="store_true",
                        help="reconstruct the point cloud into a program as soon as the window is open")
    args = parser.parse_args(argv)
    args.script = next((f for f in args.files if files.is_script(f)), None)
    args.points = next((f for f in args.files if not files.is_script(f)), None)
    unknown = [f for f in args.files if not files.is_script(f) and not files.is_points(f)]
    if unknown:
        parser.error(f"{unknown[0]}: not a script (.py) or a point cloud/mesh ({', '.join(files.POINT_SUFFIXES)})")
    if len(args.files) > 2 or sum(files.is_script(f) for f in args.files) > 1:
        parser.error("give at most one script and one point cloud")
    if args.reconstruct and args.points is None:
        parser.error("--reconstruct needs a point cloud or mesh to reconstruct")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setApplicationName(APP_NAME)
    app.setOrganizationName("MeshCoder")
    splash = _splash(app, args)  # on screen before the seconds of importing VTK, pyvista and the editor
    from app.window import StudioWindow

    window = StudioWindow()
    window.show()
    _wait_until_exposed(app, window)
    splash.close()
    _leave_on_signals(app, window)
    window.start(args.script, args.points, demo=not args.files, reconstruct=args.reconstruct)
    return app.exec()


def _splash(app, args: argparse.Namespace):
    from app.demo import DEMO_POINTS
    from app.splash import Splash

    points = args.points if args.files else DEMO_POINTS
    splash = Splash(APP_NAME, "Loading the 3D views and the editor…"
                    + (f" Then reconstructing {points.name}." if args.reconstruct else ""))
    splash.show()
    _wait_until_exposed(app, splash)
    if points is not None:
        splash.show_points(points)
        app.processEvents()
    return splash


def _wait_until_exposed(app, window, limit_s: float = 3.0) -> None:
    """Let ``window`` get on the display and paint (its first expose), at most ``limit_s``."""
    from PySide6.QtCore import QEventLoop

    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline and not (window.windowHandle() and window.windowHandle().isExposed()):
        app.processEvents(QEventLoop.ProcessEventsFlag.WaitForMoreEvents, 50)
    app.processEvents()


def _leave_on_signals(app, window) -> None:
    """SIGTERM and SIGHUP end the studio without asking anything (nobody may be watching the display): the unsaved
    script goes to the recovery store with its input, and the process exits with 128 + the signal's number. The
    session lock stays, so the next start offers the script back; the executor's workers end with this process
    (their reapers).

    The handler only records the signal: Python runs it wherever the main thread is (inside a VTK render callback,
    say), where leaving crashed the process; a timer slot, a safe point of the event loop (also of a modal dialog's),
    does the leaving.
    """
    from PySide6.QtCore import QTimer

    stopped: list[int] = []

    def stop(signum: int, frame: object) -> None:
        stopped.append(signum)

    def check() -> None:  # also lets Python run signal handlers at all while Qt waits for events
        if stopped:
            ticker.stop()
            _leave(window, 128 + stopped[0])

    for signum in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, stop)
    ticker = QTimer(app)
    ticker.timeout.connect(check)
    ticker.start(100)


def _leave(window, code: int) -> None:
    try:
        window.keep_for_recovery()
    except OSError as exc:
        print(f"meshcoder-studio: the unsaved script could not be kept for recovery: {exc}", file=sys.stderr)
    window.runner.close(wait_ms=LEAVE_WAIT_MS)  # a run in progress gets this long; the worker's reaper does the rest
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)  # no close events (they ask), no waiting for the background threads' jobs


if __name__ == "__main__":
    sys.exit(main())
