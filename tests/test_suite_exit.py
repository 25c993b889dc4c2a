"""The suite's own exit path (tests/conftest.py): a session with GUI tests, in-process bpy and torch leaves nothing.

It runs a small pytest session in a subprocess with this suite's conftest, so the ``os._exit`` that dodges bpy's
teardown hang runs for real, and checks that its virtual display and its Blender worker are gone afterwards.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

ROOT = Path(__file__).resolve().parents[1]

INNER_TEST = '''
import json, os
from pathlib import Path

import psutil
import pytest

pytestmark = pytest.mark.gui
LEFT_OPEN = []


def test_gui_bpy_torch_and_an_unclosed_worker(qtbot, blender_scene):
    import torch  # noqa: F401  (bpy + torch in one process is what makes bpy's own exit hang)
    from PySide6.QtWidgets import QLabel

    from shape_api.executor import Executor

    label = QLabel("exit path")
    qtbot.addWidget(label)
    label.show()
    qtbot.waitExposed(label)
    LEFT_OPEN.append(Executor(timeout=30.0, incremental=False))  # never closed: the exit path must end it
    assert LEFT_OPEN[0].run("from bpy_lib import *\\ncreate_primitive(name='box_1')\\n").ok
    procs = [{"pid": p.pid, "created": p.create_time(), "cmdline": " ".join(p.cmdline())}
             for p in psutil.Process().children(recursive=True)]
    Path(os.environ["EXIT_PATH_RECORD"]).write_text(json.dumps(procs))
'''


def _survivors(record: list[dict]) -> list[str]:
    alive = []
    for entry in record:
        try:
            proc = psutil.Process(entry["pid"])
            if abs(proc.create_time() - entry["created"]) < 0.01 and proc.status() != psutil.STATUS_ZOMBIE:
                alive.append(entry["cmdline"])
        except psutil.NoSuchProcess:
            pass
    return alive


@pytest.mark.slow
def test_exit_path_stops_xvfb_and_workers(tmp_path):
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (the suite's GUI tests need it; .ci/run installs it)")
    shutil.copy(ROOT / "tests" / "conftest.py", tmp_path / "conftest.py")
    (tmp_path / "pytest.ini").write_text("[pytest]\nmarkers =\n    gui: needs a display\n")
    (tmp_path / "test_inner.py").write_text(INNER_TEST)
    record_path = tmp_path / "record.json"
    env = dict(os.environ, PYTHONPATH=str(ROOT), EXIT_PATH_RECORD=str(record_path))
    env.pop("DISPLAY", None)
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(tmp_path)],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "1 passed" in done.stdout
    record = json.loads(record_path.read_text())
    assert any("Xvfb" in p["cmdline"] for p in record), record  # the session did have a display...
    assert any("shape_api.executor.worker" in p["cmdline"] for p in record), record  # ...and a worker
    deadline = time.monotonic() + 60.0  # only bounds a hang: a survivor would stay for good
    while _survivors(record) and time.monotonic() < deadline:
        time.sleep(0.05)
    survivors = _survivors(record)
    for entry in record:  # do not leave them behind when the check fails
        if entry["cmdline"] in survivors:
            psutil.Process(entry["pid"]).kill()
    assert survivors == []
