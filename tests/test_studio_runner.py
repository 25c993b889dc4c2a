"""Live execution plumbing with the real executor, the command line, and the bundled demo."""

from __future__ import annotations

import ast
import threading
import time

import numpy as np
import pytest
from PySide6.QtCore import QCoreApplication

from app.demo import DEMO_POINTS, DEMO_SCRIPT
from app.main import parse_args
from app.runner import Runner, default_executor_factory

BOX = "from bpy_lib import *\n\ndelete_all()\ncreate_primitive(name='box_1', scale=[{s}, 0.1, 0.1])\n"


@pytest.fixture
def runner(qapp):
    r = Runner(default_executor_factory(timeout=20.0), debounce_ms=150)
    yield r
    r.close()


def _width(result) -> float:
    v = result.parts["box_1"].vertices
    return float(v[:, 0].max() - v[:, 0].min())


def test_busy_worker_coalesces_to_the_newest_script(runner, qtbot):
    results = []
    runner.result_ready.connect(lambda res, script: results.append((res, script)))
    for i in range(1, 6):
        runner.run_now(BOX.format(s=i / 10))
    qtbot.waitUntil(lambda: bool(results) and runner.idle, timeout=60000)  # nothing left to run
    # The first script was already running; 2..4 were replaced in the pending slot; only 5's result shows.
    assert runner.runs_started == 2
    assert len(results) == 1 and results[0][1] == BOX.format(s=0.5)
    assert _width(results[0][0]) == pytest.approx(1.0, abs=1e-4)
    assert runner.results_dropped == 4


def test_a_single_edit_runs_at_once_and_a_burst_once_more_after_its_last_edit(runner, qtbot, qapp):
    # A debounce far longer than any stall of a busy machine: the burst below stays one burst, and a run that
    # waited for the timer could not start within one pass of the event loop.
    runner.debounce_ms = 3000
    results = []
    runner.result_ready.connect(lambda res, script: results.append((res, script)))
    runner.schedule(BOX.format(s=0.1))
    runner.schedule(BOX.format(s=0.1))  # the same edit's second notification (delete + insert): one run
    qapp.processEvents()  # one pass of the event loop, no debounce wait
    assert runner.runs_started == 1
    for i in range(2, 5):
        runner.schedule(BOX.format(s=i / 10))
    last_edit = time.monotonic()
    assert runner.runs_started == 1  # the rest of the burst waits until it ends
    qtbot.waitUntil(lambda: bool(results) and results[-1][1] == BOX.format(s=0.4) and runner.idle, timeout=60000)
    assert runner.runs_started == 2 and _width(results[-1][0]) == pytest.approx(0.8, abs=1e-4)
    # Quiet again (a coarse timer may fire a little early, so wait for the interval itself): the next is single.
    qtbot.waitUntil(lambda: time.monotonic() - last_edit >= runner.debounce_ms / 1000, timeout=60000)
    runner.schedule(BOX.format(s=0.45))
    qapp.processEvents()
    assert runner.runs_started == 3
    qtbot.waitUntil(lambda: runner.idle, timeout=60000)
    runner.auto = False
    runner.schedule(BOX.format(s=0.9))
    assert runner.idle and runner.runs_started == 3  # nothing posted, no timer: it never runs


def test_a_run_still_queued_when_the_runner_closes_reports_nothing(runner, qapp):
    results, failures = [], []
    runner.result_ready.connect(lambda res, script: results.append(res))
    runner.run_failed.connect(failures.append)
    release = threading.Event()
    runner.jobs.submit(lambda _job: release.wait(60), name="gate")  # holds the worker thread
    runner.run_now(BOX.format(s=0.2))
    queued = runner.jobs.pending[-1]
    threading.Thread(target=lambda: (queued.cancelled.wait(60), release.set()), daemon=True).start()
    runner.close()  # cancels the queued run (which lets the gate go), then waits for the thread to stop
    # The thread stops after its queue, so the cancelled run has ended there (without Blender), and its end is
    # posted to this thread but not delivered yet: the runner is closed when it arrives.
    QCoreApplication.sendPostedEvents()
    assert queued.finished and queued.started is None  # its end reached the runner; it never ran
    assert results == [] and failures == []  # no result, no failure


def test_closing_while_the_worker_is_busy_still_closes_the_executor(runner, qtbot):
    results = []
    runner.result_ready.connect(lambda res, script: results.append(res))
    runner.run_now(BOX.format(s=0.2))
    qtbot.waitUntil(lambda: bool(results) and runner.idle, timeout=60000)
    blender = runner.executor
    release = threading.Event()
    gate = runner.jobs.submit(lambda _job: release.wait(60), name="gate")
    threading.Thread(target=lambda: (gate.cancelled.wait(60), release.set()), daemon=True).start()
    runner.close()
    assert runner.executor is None  # the runner's last job ran after the one that was going: Blender is stopped
    with pytest.raises(RuntimeError, match="closed"):
        blender.run(BOX.format(s=0.3))


def test_jobs_run_on_the_worker_thread_with_the_executor(runner, qtbot, tmp_path):
    got = []
    runner.run_now(BOX.format(s=0.2))
    runner.call(lambda ex: ex.save_blend(tmp_path / "box.blend"), lambda value, error: got.append((value, error)))
    qtbot.waitUntil(lambda: bool(got), timeout=60000)
    assert got[0][1] is None and (tmp_path / "box.blend").read_bytes()[:7] == b"BLENDER"
    runner.call(lambda ex: 1 / 0, lambda value, error: got.append((value, error)))
    qtbot.waitUntil(lambda: len(got) == 2, timeout=60000)
    assert isinstance(got[1][1], ZeroDivisionError)


def test_command_line_arguments(tmp_path):
    assert parse_args([]).files == []
    args = parse_args([str(tmp_path / "chair.py"), str(tmp_path / "scan.ply")])
    assert args.script.name == "chair.py" and args.points.name == "scan.ply"
    assert parse_args([str(tmp_path / "scan.npz")]).script is None
    with pytest.raises(SystemExit):
        parse_args([str(tmp_path / "notes.docx")])
    with pytest.raises(SystemExit):
        parse_args(["a.py", "b.py"])


def test_demo_is_a_rich_part_by_part_program_with_its_sampled_cloud():
    tree = ast.parse(DEMO_SCRIPT.read_text())
    calls = [n.func.id for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)]
    for needed in ("create_primitive", "create_curve", "create_circle", "bezier_rotation", "bridge_edge_loops"):
        assert needed in calls
    sweeps = [n for n in ast.walk(tree) if isinstance(n, ast.Call) and getattr(n.func, "id", "") == "create_curve"
              and any(k.arg == "profile_name" for k in n.keywords)]
    assert len(sweeps) >= 4
    from app.code_blocks import parse_blocks

    assert len(parse_blocks(DEMO_SCRIPT.read_text())) >= 10
    with np.load(DEMO_POINTS) as data:
        points, normals = data["points"], data["normals"]
    assert points.shape == (16384, 3) and normals.shape == (16384, 3)
    assert np.abs(points).max() < 0.6 and points[:, 1].min() < -0.45  # Y-up: the feet are at the bottom
