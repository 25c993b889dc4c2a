"""SIGTERM to the real studio process after a reconstruction: it asks nothing (nobody watches the display), keeps
the program and its input in the recovery store and exits 143 at once; the next start offers both back."""

from __future__ import annotations

import hashlib
import os
import select
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from app import dialogs
from app.recovery import HOME_ENV, RecoveryStore
from tests.household_meshes import mug

pytestmark = pytest.mark.gui

ROOT = Path(__file__).resolve().parents[1]
EXIT_WITHIN_S = 5.0  # the contract: a signal's exit never waits on a dialog
# The real command (app.main.main) with one hook: it prints the program's digest once the program is in the editor.
STUDIO = textwrap.dedent("""
    import hashlib, sys
    from PySide6.QtCore import QTimer
    from PySide6.QtWidgets import QApplication
    app = QApplication(sys.argv[:1])
    from app.main import main
    from app.window import StudioWindow

    def hook():  # once the studio's window exists (the splash comes first)
        windows = [w for w in app.topLevelWidgets() if isinstance(w, StudioWindow)]
        if windows:
            finder.stop()
            windows[0].reconstruction_finished.connect(lambda result: print(
                "RECONSTRUCTED", hashlib.sha256(windows[0].editor.text().encode()).hexdigest(), flush=True))

    finder = QTimer()
    finder.timeout.connect(hook)
    finder.start(20)
    sys.exit(main(sys.argv[1:]))
""")


@pytest.fixture
def home(tmp_path, monkeypatch):
    monkeypatch.setenv(HOME_ENV, str(tmp_path / "home"))
    (tmp_path / "home").mkdir()
    return tmp_path / "home"


def test_sigterm_after_reconstruction_keeps_program_and_input_and_exits_143(home, tmp_path, qtbot):
    from PySide6.QtCore import QSettings


    settings = QSettings(str(home / "studio.ini"), QSettings.Format.IniFormat)
    settings.setValue("reconstruct/budget_s", 2.0)  # a small budget: the test is about the exit, not the fit
    settings.setValue("reconstruct/method", "fit")
    settings.sync()
    points = tmp_path / "mug.stl"
    mug().export(points)
    log = tmp_path / "studio.log"
    with open(log, "w") as err:
        proc = subprocess.Popen([sys.executable, "-c", STUDIO, str(points), "--reconstruct"], cwd=ROOT,
                                env=os.environ.copy(), stdout=subprocess.PIPE, stderr=err, text=True,
                                start_new_session=True)
    try:
        ready, _, _ = select.select([proc.stdout], [], [], 400)
        words = (proc.stdout.readline() if ready else "").split()
        assert words[:1] == ["RECONSTRUCTED"], f"no reconstruction: {log.read_text()[-3000:]}"
        sent = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        try:
            code = proc.wait(EXIT_WITHIN_S)
        except subprocess.TimeoutExpired:
            pytest.fail(f"still running {EXIT_WITHIN_S} s after SIGTERM: {log.read_text()[-3000:]}")
        assert code == 128 + signal.SIGTERM, log.read_text()[-3000:]
        assert time.monotonic() - sent < EXIT_WITHIN_S
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(30)
    kept = RecoveryStore(home).pending_recovery()
    assert kept is not None, "nothing in the recovery store"
    assert hashlib.sha256(kept.text.encode()).hexdigest() == words[1]  # the program as it was in the editor
    assert kept.points_path == points.resolve()

    # The next start (the bundled demo, as ./scripts/run does) offers the program back beside its own input.
    asked = []
    dialogs.handler = lambda kind, title, text, buttons: asked.append((title, text)) or "yes"
    from app.window import StudioWindow

    window = StudioWindow()
    try:
        window.start(demo=True)
        assert asked and asked[0][0] == "Recover unsaved script" and str(points.resolve()) in asked[0][1]
        assert hashlib.sha256(window.editor.text().encode()).hexdigest() == words[1]
        assert window.points_path == points.resolve() and window.safe_mode
        assert window.session.points is not None and len(window.session.points) > 1000
    finally:
        dialogs.handler = lambda *_: "discard"
        window.close()
        dialogs.handler = None
