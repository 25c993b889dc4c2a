"""Reconstruction in the studio, end to end with the real engine (inference.reconstruct), the real executor and
real Qt under Xvfb. Skipped until the engine provides ``reconstruct``."""

from __future__ import annotations

import os
import time

import numpy as np
import pytest

from app import dialogs
from app.main import parse_args

pytestmark = pytest.mark.gui

RUN_TIMEOUT_MS = 120000
PROGRAM = """from bpy_lib import *

delete_all()

# part_1: top
create_primitive(name='top_1', primitive_type='cube', location=[0.0, 0.4, 0.0], scale=[0.5, 0.04, 0.3])

# part_2: leg
create_primitive(name='leg_2', primitive_type='cylinder', location=[-0.4, 0.0, 0.0], scale=[0.04, 0.36, 0.04])

# part_3: leg
create_primitive(name='leg_3', primitive_type='cylinder', location=[0.4, 0.0, 0.0], scale=[0.04, 0.36, 0.04])
"""


def test_command_line_reconstruct_flag():
    args = parse_args(["scan.ply", "--reconstruct"])
    assert args.reconstruct and args.points.name == "scan.ply" and args.script is None
    with pytest.raises(SystemExit):
        parse_args(["--reconstruct"])


def test_fit_as_offers_only_families_the_engine_fits():
    from app.reconstruct_panel import FAMILIES
    from inference.reconstruct.fit.search import families_for

    for family in FAMILIES:
        assert families_for(family), family


@pytest.fixture(scope="module")
def engine():
    module = pytest.importorskip("inference.reconstruct")
    if not hasattr(module, "reconstruct"):
        pytest.skip("inference.reconstruct has no reconstruct() yet (the engine is not merged)")
    return module


@pytest.fixture(scope="module")
def cloud(engine, tmp_path_factory):
    from inference.pointcloud import PointCloud, sample_surface, save_points
    from shape_api.executor import Executor

    with Executor(incremental=False) as executor:
        result = executor.run(PROGRAM)
    assert result.ok, result.error
    parts = list(result.parts.values())
    offsets = np.cumsum([0] + [len(p.vertices) for p in parts])[:-1]
    vertices = np.concatenate([p.vertices for p in parts])
    faces = np.concatenate([p.faces + o for p, o in zip(parts, offsets, strict=True)])
    points, normals = sample_surface(vertices, faces, 4096, seed=0)
    path = tmp_path_factory.mktemp("cloud") / "table.npz"
    save_points(path, PointCloud(points, normals))
    return path


@pytest.fixture(scope="module")
def window(qapp, engine, cloud, tmp_path_factory):
    from app.runner import default_executor_factory
    from app.window import StudioWindow

    old = os.environ.get("MESHCODER_STUDIO_HOME")
    os.environ["MESHCODER_STUDIO_HOME"] = str(tmp_path_factory.mktemp("studio_home"))
    dialogs.handler = lambda kind, title, text, buttons: "discard" if "discard" in buttons else buttons[-1]
    win = StudioWindow(executor_factory=default_executor_factory(timeout=30.0))
    win.resize(1500, 850)
    win.show()
    win.start(points=cloud)
    win.reconstructor.panel.budget.setValue(10)
    win.reconstructor.panel.method.setCurrentIndex(win.reconstructor.panel.method.findData("fit"))
    yield win
    win.reconstructor.cancel()
    deadline = time.monotonic() + 60
    while (win.reconstructor.running or win.runner.busy) and time.monotonic() < deadline:
        qapp.processEvents()
        time.sleep(0.02)
    win.editor.setSavePoint()
    win.session.dirty = False
    win.close()
    dialogs.handler = None
    if old is None:
        os.environ.pop("MESHCODER_STUDIO_HOME", None)
    else:
        os.environ["MESHCODER_STUDIO_HOME"] = old


def _reconstruct(window, qtbot):
    solved = []
    window.reconstructor.part_solved.connect(solved.append)
    with qtbot.waitSignal(window.reconstruction_finished, timeout=RUN_TIMEOUT_MS) as finished:
        assert window.reconstruct()
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        pass
    return finished.args[0], solved


def test_empty_state_then_reconstruct_end_to_end(window, qtbot):
    assert window.part_stack.currentWidget() is window.empty_state and window.reconstruct_button.isEnabled()
    assert window.editor.text() == ""
    result, solved = _reconstruct(window, qtbot)
    # parts appeared as solved (numbered provisionally: the final program orders and renumbers them)
    assert solved and {p.label for p in solved} <= {p.label for p in result.parts}
    assert window.editor.text() == result.code and window.last_result.ok
    assert len(window.parts) >= 2 and window.part_stack.currentWidget() is window.part_view
    families = [window.parts_panel.topLevelItem(i).text(3) for i in range(window.parts_panel.topLevelItemCount())]
    assert any(families)
    # The program arrived as one undo step.
    window.editor.undo()
    assert window.editor.text() == ""
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        window.editor.redo()
    assert window.editor.text() == result.code and len(window.parts) >= 2
    # Segmentation view: each part's points in its list colour.
    window.segmentation_action.setChecked(True)
    part = result.parts[0]
    name = next(n for n in window.colors if n.startswith(part.name))
    assert np.allclose(window.point_view.colors[part.point_indices], window.colors[name], atol=1e-6)
    window.segmentation_action.setChecked(False)


def test_alternative_swaps_exactly_one_block_and_undo_restores(window, qtbot):
    if window.session.reconstruction.result is None:
        _reconstruct(window, qtbot)
    result = window.session.reconstruction.result
    part = next((p for p in result.parts if len(p.candidates) > 1), None)
    if part is None:
        pytest.skip("the engine returned a single candidate for every part")
    before = window.editor.text()
    first, last = window.session.block_body(before, part.name)
    from app import alternatives

    offered = []

    def pick_second(parent, name, candidates, meshes):
        offered.append((name, candidates, meshes))
        dialog = alternatives.AlternativesDialog(parent, name, candidates, meshes)
        offered.append(dialog.list.count())
        return candidates[1]

    alternatives.chooser = pick_second
    try:
        with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
            window.reconstructor.show_alternatives(next(n for n in window.parts if n.startswith(part.name)))
    finally:
        alternatives.chooser = None
    (name, candidates, meshes), rows = offered
    assert rows == len(candidates) == len(part.candidates) and all(meshes)  # every candidate got a thumbnail
    assert not alternatives.thumbnail(meshes[1]).toImage().isNull()
    after = window.editor.text().split("\n")
    old = before.split("\n")
    assert after[:first - 1] == old[:first - 1]  # everything above the block is unchanged
    tail = len(old) - last
    assert after[len(after) - tail:] == old[last:]  # and everything below it
    assert window.last_result.ok
    window.editor.undo()
    assert window.editor.text() == before


def test_fit_as_forces_a_family(window, qtbot):
    if window.session.reconstruction.result is None:
        _reconstruct(window, qtbot)
    part = window.session.reconstruction.result.parts[0]
    with qtbot.waitSignal(window.reconstructor.candidates_ready, timeout=RUN_TIMEOUT_MS) as ready:
        assert window.reconstructor.fit(part.name, family="box")
    assert {c.family for c in ready.args[1]} == {"box"}
    # the block is replaced and run (a scene update of an earlier run may still be on its way: wait for this one)
    qtbot.waitUntil(lambda: window.session.reconstruction.fit_of(part.name)[0] == "box", timeout=RUN_TIMEOUT_MS)
    qtbot.waitUntil(lambda: not window.runner.busy and window.last_result is not None and window.last_result.ok
                    and "primitive_type='cube'" in window.editor.text(), timeout=RUN_TIMEOUT_MS)


def test_cancel_midway_keeps_a_valid_program(window, qtbot):
    window.reconstructor.panel.budget.setValue(60)
    try:
        started = []
        window.reconstructor.jobs.progressed.connect(lambda *args: started.append(time.monotonic()))
        with qtbot.waitSignal(window.reconstruction_finished, timeout=RUN_TIMEOUT_MS) as finished:
            assert window.reconstruct()
            qtbot.waitUntil(lambda: bool(started), timeout=RUN_TIMEOUT_MS)
            window.reconstructor.cancel()
        with qtbot.waitSignal(window.run_finished, timeout=RUN_TIMEOUT_MS) as ran:
            pass
        assert ran.args[0].ok and window.editor.text() == finished.args[0].code
        assert "Cancelled" in window.status_message.text() or window.last_result.ok
    finally:
        window.reconstructor.panel.budget.setValue(10)


def test_a_mesh_opened_in_the_studio_gives_the_evaluations_input_and_program(window, qtbot, tmp_path):
    from test_loading import two_boxes_glb

    from inference.evaluate.methods import resolve_method
    from inference.evaluate.samples import mesh_samples
    from inference.loading import load_input

    path = two_boxes_glb(tmp_path / "two.glb")
    assert window.open_points(path)
    loaded = load_input(path)  # what meshcoder reconstruct reads (tests/test_loading.py: the CLI's program)
    np.testing.assert_array_equal(window.session.points, loaded.points)
    np.testing.assert_array_equal(window.session.normals, loaded.normals)
    np.testing.assert_array_equal(window.session.part_ids, loaded.part_ids)
    panel = window.reconstructor.panel
    panel.up.setCurrentIndex(panel.up.findData("y"))
    panel.method.setCurrentIndex(panel.method.findData("hybrid"))
    panel.budget.setValue(20)
    try:
        with qtbot.waitSignal(window.reconstruction_finished, timeout=RUN_TIMEOUT_MS) as finished:
            assert window.reconstruct()
    finally:
        panel.budget.setValue(10)
    [sample] = list(mesh_samples([path]))
    program = resolve_method("hybrid", "meshes", 20.0)(sample.points, sample.normals, sample.part_ids)
    assert finished.args[0].code == program.code and program.parts == 2
