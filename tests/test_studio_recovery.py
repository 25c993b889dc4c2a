"""Autosave and crash recovery: a studio process killed with unsaved edits offers them back, without running."""

from __future__ import annotations

import os
import select
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from app.recovery import HOME_ENV

pytestmark = pytest.mark.gui

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ("from bpy_lib import *\n\ndelete_all()\n\n# part_1: box\n"
          "create_primitive(name='box_1', scale=[0.3, 0.2, 0.1])\n")

CRASHING_STUDIO = textwrap.dedent("""
    import sys
    from PySide6.QtWidgets import QApplication
    app = QApplication([])
    from app.window import StudioWindow
    w = StudioWindow()
    w.show()
    w.start(sys.argv[1])
    w.editor.insertText(0, "# unsaved edit\\n")
    w.files.autosave()
    print("AUTOSAVED", flush=True)
    app.exec()
""")


@pytest.fixture
def home(tmp_path, monkeypatch):
    monkeypatch.setenv(HOME_ENV, str(tmp_path / "home"))
    return tmp_path / "home"


@pytest.fixture
def crashed_session(home, tmp_path):
    """Run a real studio process on a script, edit it, let it autosave, then SIGKILL it (and its worker)."""
    script = tmp_path / "box.py"
    script.write_text(SCRIPT)
    log = tmp_path / "studio.log"
    with open(log, "w") as err:
        proc = subprocess.Popen([sys.executable, "-c", CRASHING_STUDIO, str(script)], cwd=ROOT, env=os.environ.copy(),
                                stdout=subprocess.PIPE, stderr=err, text=True, start_new_session=True)
    try:
        ready, _, _ = select.select([proc.stdout], [], [], 90)
        line = proc.stdout.readline() if ready else ""
        assert line.strip() == "AUTOSAVED", f"the studio did not autosave: {log.read_text()[-2000:]}"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(30)
    return script


@pytest.fixture
def studio(answers):
    from app.window import StudioWindow

    windows = []

    def make():
        windows.append(StudioWindow())
        return windows[-1]

    yield make
    answers.reply = "discard"
    for win in windows:
        win.close()


def test_recovery_after_crash_is_offered_and_not_run(crashed_session, home, qtbot, qapp, answers, studio):
    from app.recovery import RecoveryStore

    answers.reply = "yes"
    win = studio()
    win.start()
    assert answers.asked and answers.asked[0].title == "Recover unsaved script"
    assert str(crashed_session) in answers.asked[0].text
    assert win.editor.text() == "# unsaved edit\n" + SCRIPT
    assert win.script_path == crashed_session and win.is_modified()
    qapp.processEvents()
    assert win.runner.idle and win.runner.runs_started == 0  # nothing ran, nothing is due
    assert win.safe_mode and "F5" in win.status_message.text()
    win.editor.insertText(0, "# more\n")  # editing still does not run in safe mode
    qapp.processEvents()
    assert win.runner.idle and win.runner.runs_started == 0
    with qtbot.waitSignal(win.scene_updated, timeout=60000):
        win.run_now()  # F5
    assert list(win.parts) == ["box_1"] and not win.safe_mode
    answers.asked.clear()
    answers.reply = "discard"
    assert win.close()
    assert answers.asked and answers.asked[0].title == "Unsaved changes"
    # A clean shutdown leaves nothing to recover.
    assert RecoveryStore(home).pending_recovery() is None and not RecoveryStore(home).lock_path.exists()


def test_declining_recovery_discards_it(crashed_session, home, qtbot, answers, studio):
    from app.recovery import RecoveryStore

    answers.reply = "no"
    win = studio()
    with qtbot.waitSignal(win.scene_updated, timeout=60000):
        win.start(crashed_session)
    assert answers.asked and win.editor.text() == SCRIPT and not win.safe_mode
    qtbot.waitUntil(lambda: win.runner.idle, timeout=60000)
    assert win.runner.runs_started == 1  # opening the script on start runs it once
    assert RecoveryStore(home).pending_recovery() is None  # our live session owns the lock now


def test_layout_toggles_and_recent_files_persist_between_runs(home, answers, studio, tmp_path):
    first = studio()
    first.resize(1400, 800)
    first.splitter.setSizes([200, 300, 500, 400])
    sizes = first.splitter.sizes()
    first.auto_action.setChecked(False)
    first.runner.debounce_ms = 350
    first.recent_points.add(tmp_path / "scan.ply")
    assert first.close()
    second = studio()
    second.resize(1400, 800)
    assert second.splitter.sizes() == sizes
    assert not second.runner.auto and not second.auto_action.isChecked() and second.runner.debounce_ms == 350
    assert second.recent_points.paths() == [str((tmp_path / "scan.ply").resolve())]
    assert (home / "studio.ini").is_file()


def test_autosave_keeps_only_unsaved_edits(home, studio):
    win = studio()
    win.load_script_text(SCRIPT, None)
    win.files.autosave()
    assert not win.store.buffer_path.exists()  # nothing unsaved: a crash now offers nothing
    win.editor.insertText(0, "# edit\n")
    win.files.autosave()
    assert win.store.buffer_path.read_text(encoding="utf-8") == "# edit\n" + SCRIPT
    win.editor.undo()  # back at the save point
    win.files.autosave()
    assert not win.store.buffer_path.exists()
