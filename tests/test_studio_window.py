"""The studio window on the bundled demo, with the real executor, real Scintilla and real VTK under Xvfb."""

from __future__ import annotations

import ast
import os
import signal
import sys
from pathlib import Path

import numpy as np
import psutil
import pytest
from PySide6.QtWidgets import QWidget
from vtk_frames import last_frame

from app import dialogs
from app.demo import DEMO_SCRIPT
from viewer.colors import BACKGROUND, HIGHLIGHT_EDGE

pytestmark = pytest.mark.gui

RUN_TIMEOUT_MS = 60000


EXECUTOR_TIMEOUT = 3.0  # the window fixture's executor (conftest.py)


def _restore_demo(win, qtbot) -> None:
    text = DEMO_SCRIPT.read_text(encoding="utf-8")
    if win.editor.text() != text or win.last_result is None or not win.last_result.ok:
        with qtbot.waitSignal(win.scene_updated, timeout=RUN_TIMEOUT_MS):
            win.load_script_text(text, None)
            win.run_now()


def _non_background_fraction(image: np.ndarray) -> float:
    background = np.array(BACKGROUND) * 255
    return float((np.abs(image[..., :3].astype(float) - background).max(axis=2) > 30).mean())


def _bounds(part) -> np.ndarray:
    return np.stack([part.vertices.min(axis=0), part.vertices.max(axis=0)])


def _on_screen(view, points: np.ndarray) -> bool:
    """Whether every one of ``points`` projects inside ``view``'s viewport."""
    renderer = view.renderer
    width, height = renderer.GetSize()
    for point in np.asarray(points, dtype=float):
        renderer.SetWorldPoint(*point, 1.0)
        renderer.WorldToDisplay()
        x, y, _ = renderer.GetDisplayPoint()
        if not (0 <= x <= width and 0 <= y <= height):
            return False
    return True


def _corners(points: np.ndarray) -> np.ndarray:
    low, high = np.min(points, axis=0), np.max(points, axis=0)
    return np.array([[(low, high)[i][0], (low, high)[j][1], (low, high)[k][2]]
                     for i in (0, 1) for j in (0, 1) for k in (0, 1)])


def _all_vertices(window) -> np.ndarray:
    return np.concatenate([p.vertices for p in window.parts.values()])


def test_demo_opens_with_three_panes_showing_content(window, qtbot):
    _restore_demo(window, qtbot)
    assert len(window.parts) >= 10
    assert window.parts_panel.names and set(window.parts_panel.names) == set(window.parts)
    assert window.point_view.points is not None and len(window.point_view.points) == 16384
    points_img, parts_img = window.point_view.grab_image(), window.part_view.grab_image()
    assert _non_background_fraction(points_img) > 0.02
    assert _non_background_fraction(parts_img) > 0.02
    assert "create_primitive(name='seat_1'" in window.editor.text()
    assert window.windowTitle().startswith("chair.py (demo) — ")
    assert window.status_parts.text() == f"{len(window.parts)} parts"
    assert window.status_time.text().endswith(" ms") and "triangles" in window.status_triangles.text()
    # +Y is up in both views, and they share one camera while linked.
    assert window.part_view.camera.up == pytest.approx((0, 1, 0), abs=0.35)
    assert window.part_view.renderer.GetActiveCamera() is window.point_view.renderer.GetActiveCamera()
    for view in (window.point_view, window.part_view):  # pyvista's camera is the one VTK renders with
        assert view.renderer.camera is view.renderer.GetActiveCamera()
        assert view.camera.up == pytest.approx((0, 1, 0), abs=0.35)
    window.link_action.setChecked(False)
    assert window.part_view.renderer.GetActiveCamera() is not window.point_view.renderer.GetActiveCamera()
    assert window.point_view.renderer.camera is window.point_view.renderer.GetActiveCamera()
    window.link_action.setChecked(True)
    assert window.part_view.renderer.GetActiveCamera() is window.point_view.renderer.GetActiveCamera()
    assert window.point_view.renderer.camera is window.point_view.renderer.GetActiveCamera()


def test_dropping_files_opens_them(window, qtbot, tmp_path):
    from PySide6.QtCore import QMimeData, QPointF, Qt, QUrl
    from PySide6.QtGui import QDropEvent

    from inference.pointcloud import PointCloud, save_points

    cloud = tmp_path / "dropped.npz"
    far = np.random.default_rng(0).random((500, 3), dtype=np.float32) * 10 + 50  # far away and large
    save_points(cloud, PointCloud(far))
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(cloud))])
    event = QDropEvent(QPointF(10, 10), Qt.DropAction.CopyAction, mime, Qt.MouseButton.LeftButton,
                       Qt.KeyboardModifier.NoModifier)
    window.editor.dropEvent(event)  # files dropped on the editor open instead of being pasted as text
    assert window.points_path == cloud and len(window.point_view.points) == 500
    # The new cloud is framed together with the parts (one camera, one framing): the offset is in sight.
    assert window.part_view.renderer.GetActiveCamera() is window.point_view.renderer.GetActiveCamera()
    both = np.concatenate([far, _all_vertices(window)])
    assert np.allclose(window.point_view.camera.focal_point, both.min(0) / 2 + both.max(0) / 2, atol=0.5)
    for view in (window.point_view, window.part_view):
        assert _on_screen(view, _corners(far)) and _on_screen(view, _corners(_all_vertices(window)))
    assert window.editor.text() == DEMO_SCRIPT.read_text(encoding="utf-8")
    assert window.open_points(window.recent_points.paths()[1])  # back to the demo cloud, from the recent list
    assert len(window.point_view.points) == 16384
    assert np.allclose(window.point_view.camera.focal_point, window.point_view.points.mean(0), atol=0.3)


def test_both_views_frame_points_and_parts_together_so_an_offset_shows(window, qtbot, tmp_path):
    from app.demo import DEMO_POINTS
    from inference.pointcloud import PointCloud, load_points, save_points

    _restore_demo(window, qtbot)
    shifted = tmp_path / "shifted.npz"
    points = load_points(DEMO_POINTS).points + np.array([1.5, 0.0, 4.0], dtype=np.float32)
    save_points(shifted, PointCloud(points))
    assert window.open_points(shifted)
    assert window.point_view.renderer.GetActiveCamera() is window.part_view.renderer.GetActiveCamera()
    for view in (window.point_view, window.part_view):  # the input beside the program, in both views
        assert _on_screen(view, _corners(points)) and _on_screen(view, _corners(_all_vertices(window)))
    # An interaction in the input view fits the near/far planes to its points alone; the next frame of either
    # view takes in both datasets again, so the parts are not clipped away.
    camera = window.point_view.camera
    window.point_view.renderer.ResetCameraClippingRange()
    window.part_view.render()
    eye, ahead = np.array(camera.position), np.array(camera.direction)
    depths = (_corners(np.concatenate([points, _all_vertices(window)])) - eye) @ ahead
    near, far = camera.clipping_range
    assert near <= depths.min() and depths.max() <= far
    # Unlinked cameras still get one framing: Reset views puts both on the bounds of both datasets.
    window.link_action.setChecked(False)
    window.point_view.camera.zoom(3.0)
    window.views.reset_action.trigger()
    first, second = window.point_view.camera, window.part_view.camera
    assert first is not second
    for attribute in ("position", "focal_point", "up", "view_angle"):
        assert np.allclose(getattr(first, attribute), getattr(second, attribute), atol=1e-6), attribute
    window.link_action.setChecked(True)
    assert window.open_points(DEMO_POINTS)


def test_typing_a_scale_number_reruns_once_and_resizes_the_part(window, qtbot):
    _restore_demo(window, qtbot)
    editor = window.editor
    before = _bounds(window.parts["seat_1"])
    literal = "scale=[0.25"
    start = editor.text().encode().index(literal.encode()) + len("scale=[")
    editor.setSel(start, start + len("0.25"))
    QWidget.setFocus(editor)  # ScintillaEdit.setFocus(bool) shadows the Qt one
    runs = window.runner.runs_started
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        qtbot.keyClicks(editor, "0.4")
    qtbot.waitUntil(lambda: window.runner.idle, timeout=RUN_TIMEOUT_MS)  # no other run going, waiting or due
    # A single edit runs at once, not after the debounce: the three keys came in one pass of the event loop,
    # before its posted run started, so that one run took the newest text.
    assert window.runner.runs_started == runs + 1
    assert "scale=[0.4, 0.025, 0.24]" in editor.text()
    after = _bounds(window.parts["seat_1"])
    assert after[1, 0] - after[0, 0] == pytest.approx(0.8, abs=1e-3)
    assert before[1, 0] - before[0, 0] == pytest.approx(0.5, abs=1e-3)
    assert after[:, 1] == pytest.approx(before[:, 1], abs=1e-4)
    # Only the edited part got new geometry in the scene; the other actors were kept as they were.
    x0, x1 = window.part_view.actor("seat_1").GetBounds()[:2]
    assert x1 - x0 == pytest.approx(0.8, abs=1e-3)
    assert window.part_view.updated_parts() == 1
    # The edit's frame came without anti-aliasing; the anti-aliased one follows once the scene is quiet.
    qtbot.waitUntil(lambda: window.part_view.renderer.GetUseFXAA(), timeout=RUN_TIMEOUT_MS)



def _screen_pixels(qapp, view) -> np.ndarray:
    """What the display shows where ``view`` is (read back from the X server), as (H, W, 3) ints."""
    image = qapp.primaryScreen().grabWindow(0).toImage()
    image = image.convertToFormat(image.Format.Format_RGB888)
    rows = np.frombuffer(image.constBits(), np.uint8).reshape(image.height(), image.bytesPerLine())
    screen = rows[:, :image.width() * 3].reshape(image.height(), image.width(), 3)
    corner = view.mapToGlobal(view.rect().topLeft())
    return screen[corner.y():corner.y() + view.height(), corner.x():corner.x() + view.width()].astype(int)


def test_an_edit_s_frame_is_on_screen_when_the_view_says_so(window, qapp, qtbot):
    """The views compose in native windows of their own: the frame of an edit reaches the display, whole and
    at once (``frameSwapped``, where the latency benchmark stops its clock), and the other view stays shown."""
    _restore_demo(window, qtbot)
    points_before = _screen_pixels(qapp, window.point_view)
    assert _non_background_fraction(points_before) > 0.02
    for view in (window.part_view, window.point_view):
        assert view.nativeParentWidget() is not window  # a window of its own: composed alone, not with the studio
    editor = window.editor
    start = editor.text().encode().index(b"scale=[0.25") + len("scale=[")
    before = _screen_pixels(qapp, window.part_view)
    seen: list = []

    def on_swapped() -> None:  # the first frame composed after the edit's render: what it put on the display
        if seen == ["rendered"]:
            seen.append((_screen_pixels(qapp, window.part_view), last_frame(window.part_view)))

    def on_rendered() -> None:
        seen.append("rendered")

    window.part_view.frame_rendered.connect(on_rendered)
    window.part_view.frameSwapped.connect(on_swapped)
    try:
        editor.replace_range(start, start + len("0.25"), "0.4")
        qtbot.waitUntil(lambda: len(seen) == 2, timeout=RUN_TIMEOUT_MS)
    finally:
        window.part_view.frame_rendered.disconnect(on_rendered)
        window.part_view.frameSwapped.disconnect(on_swapped)
    shown, frame = seen[1]
    rows, cols = shown.shape[:2]  # the part of the view inside the display
    assert rows > 100 and cols > 100
    # the new frame itself (up to the display's colour depth: pytest-xvfb's is 16 bits)
    assert (np.abs(shown - frame[:rows, :cols]).max(axis=2) > 16).mean() < 1e-3
    assert (np.abs(shown - before).max(axis=2) > 30).mean() > 0.005  # the wider seat changed what is shown
    assert (np.abs(_screen_pixels(qapp, window.point_view) - points_before).max(axis=2) > 16).mean() < 1e-3


def test_a_new_block_takes_its_place_in_the_part_list(window, qtbot):
    # The blocks are parsed off the edit's path to its pixels; the part list re-sorts once they are.
    _restore_demo(window, qtbot)
    editor = window.editor
    pos = editor.positionFromLine(editor.text().splitlines().index("# part_1: seat"))
    block = ("# part_0: cap\ncreate_primitive(name='cap_0', primitive_type='cube', location=[0.0, 1.2, 0.0], "
             "scale=[0.1, 0.1, 0.1])\n\n")
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        editor.insertText(pos, block)
    qtbot.waitUntil(lambda: window.parts_panel.names[:1] == ["cap_0"], timeout=RUN_TIMEOUT_MS)
    assert window.session.blocks[0].names == ("cap_0",)
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        editor.undo()
    qtbot.waitUntil(lambda: "cap_0" not in window.parts_panel.names, timeout=RUN_TIMEOUT_MS)


def test_syntax_error_marks_its_line_keeps_meshes_and_fix_clears(window, qtbot):
    _restore_demo(window, qtbot)
    editor = window.editor
    meshes = dict(window.parts)
    actors = window.part_view.part_names
    line = editor.text().splitlines().index("# part_8: backrest") + 2
    pos = editor.lineEndPosition(line - 1)
    with qtbot.waitSignal(window.run_finished, timeout=RUN_TIMEOUT_MS) as blocker:
        editor.insertText(pos, " +")
    assert not blocker.args[0].ok and blocker.args[0].error.kind == "syntax"
    assert editor.error_lines() == [line]
    assert "SyntaxError" in editor.annotation(line)
    assert f"line {line}" in window.status_message.text()
    assert window.parts.keys() == meshes.keys() and window.part_view.part_names == actors
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        editor.setTargetRange(pos, pos + 2)
        editor.replaceTarget(0, "")
    assert editor.error_lines() == [] and editor.annotation(line) == ""


def test_customizer_rewrites_exactly_one_literal_and_undo_restores(window, qtbot):
    _restore_demo(window, qtbot)
    editor = window.editor
    original = editor.text()
    call = original.encode().index(b"create_primitive(name='backrest_8'")
    editor.gotoPos(call + 5)
    qtbot.waitUntil(lambda: window.customizer.site is not None and window.customizer.site.func == "create_primitive")
    labels = [row.literal.label for row in window.customizer.rows]
    assert "scale[1]" in labels and "rotation[0]" in labels
    row = window.customizer.row("scale[1]")
    assert row.literal.value == pytest.approx(0.08)
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        row.spin.setValue(0.12)
    changed = editor.text()
    assert changed == original.replace("scale=[0.2, 0.08, 0.012]", "scale=[0.2, 0.12, 0.012]")
    constants = [(a.value, b.value) for a, b in zip(ast.walk(ast.parse(original)), ast.walk(ast.parse(changed)),
                                                    strict=True) if isinstance(a, ast.Constant) and a.value != b.value]
    assert constants == [(0.08, 0.12)]
    height = _bounds(window.parts["backrest_8"])[:, 1]
    assert height[1] - height[0] > 0.2
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        editor.undo()
    assert editor.text() == original
    # Integer arguments get integer controls.
    editor.gotoPos(original.encode().index(b"bridge_edge_loops(") + 3)
    qtbot.waitUntil(lambda: window.customizer.site.func == "bridge_edge_loops")
    assert window.customizer.row("number_cuts").literal.integer
    assert type(window.customizer.row("number_cuts").spin).__name__ == "QSpinBox"


def test_slider_drag_drops_values_while_busy(window, qtbot):
    _restore_demo(window, qtbot)
    editor = window.editor
    editor.gotoPos(editor.text().encode().index(b"create_primitive(name='seat_1'") + 5)
    qtbot.waitUntil(lambda: window.customizer.site is not None and window.customizer.site.func == "create_primitive")
    row = window.customizer.row("scale[0]")
    runs = window.runner.runs_started
    before = editor.text()
    row.slider.setSliderDown(True)
    for pos in range(row.slider.value(), row.slider.value() + 200, 10):
        row.slider.setSliderPosition(pos)  # emits sliderMoved, as a drag does
    row.slider.setSliderDown(False)  # sliderReleased: the final value always lands
    qtbot.waitUntil(lambda: window.runner.idle, timeout=RUN_TIMEOUT_MS)
    assert 1 <= window.runner.runs_started - runs < 20
    final = row.from_slider(row.slider.value())
    assert f"scale=[{final:.4f}".rstrip("0") in editor.text()
    assert window.last_result.ok
    # The whole drag is one undo step, and Ctrl+Z reaches the script though the slider has the focus.
    from PySide6.QtCore import Qt

    window.activateWindow()
    QWidget.setFocus(row.slider)
    qtbot.waitUntil(row.slider.hasFocus)
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        qtbot.keyClick(row.slider, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert editor.text() == before
    # In the editor, Ctrl+Z undoes exactly one step (the shortcut and Scintilla never both act).
    start = before.encode().index(b"scale=[") + len("scale=[")
    editor.replace_range(start, start + 4, "0.31")
    once = editor.text()
    editor.replace_range(start, start + 4, "0.32")
    QWidget.setFocus(editor)
    qtbot.waitUntil(editor.hasFocus)
    qtbot.keyClick(editor, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert editor.text() == once
    editor.undo()
    assert editor.text() == before


def test_part_selection_syncs_code_and_3d_both_ways(window, qtbot):
    _restore_demo(window, qtbot)
    editor, lines = window.editor, window.editor.text().splitlines()
    # Part list -> code block selected and part outlined.
    window.parts_panel.select_part("cushion_9", emit=True)
    first = lines.index("# part_9: cushion") + 1
    assert editor.lineFromPosition(editor.selectionStart()) + 1 == first
    assert editor.lineFromPosition(editor.selectionEnd()) + 1 == first + 4
    assert window.part_view.highlighted == {"cushion_9"}
    # Cursor into a block -> that part highlighted in 3D and in the list.
    editor.go_to_line(lines.index("# part_12: front stretcher") + 2)
    qtbot.waitUntil(lambda: window.part_view.highlighted == {"front stretcher_12"})
    assert window.parts_panel.selected_part() == "front stretcher_12"
    # Click on a part in 3D -> its code.
    view = window.part_view
    centre = window.parts["backrest_8"].vertices.mean(axis=0)
    renderer = view.renderer
    renderer.SetWorldPoint(*centre, 1.0)
    renderer.WorldToDisplay()
    x, y, _ = renderer.GetDisplayPoint()
    assert view.pick_at(int(x), int(y)) == "backrest_8"
    interactor = view.iren.interactor
    interactor.SetEventInformation(int(x), int(y))
    interactor.InvokeEvent("LeftButtonPressEvent")
    interactor.InvokeEvent("LeftButtonReleaseEvent")
    backrest = lines.index("# part_8: backrest") + 1
    assert editor.lineFromPosition(editor.selectionStart()) + 1 == backrest
    assert window.part_view.highlighted == {"backrest_8"}
    # ... and the customizer shows the call that makes the part, though the caret is on the comment.
    qtbot.waitUntil(lambda: window.customizer.site is not None and window.customizer.site.line == backrest + 1)
    # The highlight is an outline: the part keeps its own colour (no wireframe painted over it).
    assert not view.actor("backrest_8").prop.show_edges

    def outline_pixels() -> int:
        image = view.grab_image().astype(int)
        return int(np.all(np.abs(image - np.array(HIGHLIGHT_EDGE) * 255) < 40, axis=2).sum())

    lit = outline_pixels()
    view.highlight([])
    assert lit > outline_pixels() + 50
    view.highlight(["backrest_8"])
    # Hovering shows the part's name.
    with qtbot.waitSignal(view.actor_hovered, timeout=RUN_TIMEOUT_MS) as hovered:
        interactor.InvokeEvent("MouseMoveEvent")
    assert hovered.args == ["backrest_8"] and view.toolTip() == "backrest_8"
    from PySide6.QtWidgets import QToolTip

    assert QToolTip.isVisible() and QToolTip.text() == "backrest_8"  # shown at once, no second rest needed


def test_visibility_colour_and_overlay(window, qtbot):
    _restore_demo(window, qtbot)
    window.parts_panel.set_visible("seat_1", False)
    assert not window.part_view.actor("seat_1").GetVisibility() and "seat_1" in window.hidden
    window.parts_panel.set_visible("seat_1", True)
    assert window.part_view.actor("seat_1").GetVisibility()
    window.parts_panel.set_color("leg_2", (1.0, 0.0, 0.0))
    assert window.part_view.actor("leg_2").prop.color.float_rgb == pytest.approx((1.0, 0.0, 0.0))
    with qtbot.waitSignal(window.overlay_updated, timeout=RUN_TIMEOUT_MS):
        window.overlay_action.setChecked(True)
    assert window.part_view.has_overlay and window.part_view.scalar_bars
    # An exact fit reads as uniformly close: the colour range is not stretched over floating-point noise.
    extent = np.linalg.norm(np.ptp(window.point_view.points, axis=0))
    assert window.part_view._overlay.mapper.scalar_range[1] >= extent * 1e-3 * 0.999
    # The points were sampled from this very script: every part fits its points closely.
    assert set(window.chamfer) == set(window.parts)
    assert max(window.chamfer.values()) < 1e-3
    assert window.parts_panel.chamfer_text("seat_1") != ""
    window.overlay_action.setChecked(False)
    assert not window.part_view.has_overlay and window.parts_panel.chamfer_text("seat_1") != ""  # the CD stays


def test_killing_the_worker_mid_run_recovers(window, qtbot):
    _restore_demo(window, qtbot)
    editor = window.editor
    text = editor.text()
    slow = text + "\nwhile True:\n    pass\n"  # killed long before its 3 s time limit
    window.load_script_text(slow, None)
    window.run_now()
    qtbot.waitUntil(lambda: window.runner.busy)
    worker = psutil.Process(window.runner.executor.worker_pid)
    spent = sum(worker.cpu_times()[:2])
    qtbot.waitUntil(lambda: sum(worker.cpu_times()[:2]) > spent + 0.05, timeout=RUN_TIMEOUT_MS)  # it runs
    os.kill(worker.pid, signal.SIGKILL)
    with qtbot.waitSignal(window.run_finished, timeout=RUN_TIMEOUT_MS) as blocker:
        pass
    result = blocker.args[0]
    assert not result.ok and result.error.kind == "crash"
    assert editor.text() == slow and len(window.part_view.part_names) >= 10
    assert "restarted" in window.status_message.text()
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        window.load_script_text(text, None)
        window.run_now()
    assert window.last_result.ok


def test_a_multi_line_worker_error_stays_one_status_line(window, qtbot):
    from shape_api.executor.result import Result, ScriptError

    log_tail = "executor worker failed to start (pipe closed); its log ends:\n" + "Traceback line\n" * 40
    window._on_result(Result(ok=False, error=ScriptError("crash", "WorkerStartError", log_tail)), window.editor.text())
    shown = window.status_message.text()
    assert "\n" not in shown and len(shown) < 320 and "restarted" in shown
    assert window.status_message.toolTip().endswith("Traceback line\n")  # the whole text is one hover away
    assert " at unknown line" not in shown and len(window.part_view.part_names) >= 10
    window.message("ok")
    assert window.status_message.toolTip() == ""
    _restore_demo(window, qtbot)


def test_endless_loop_times_out_and_ui_stays_responsive(window, qtbot):
    from PySide6.QtCore import QTimer

    _restore_demo(window, qtbot)
    text = window.editor.text()
    ticks: list[bool] = []  # per tick of a 20 ms timer: whether the run was still going
    timer = QTimer(interval=20)
    timer.timeout.connect(lambda: ticks.append(window.runner.busy))
    typed: list[bool] = []
    announced: list[bool] = []

    def type_while_running() -> None:
        window.editor.insertText(0, "# typed while running\n")
        typed.append(window.runner.busy)

    def announcement_seen() -> bool:
        if window.status_message.text().startswith("Running the script"):  # a slow run is announced
            announced.append(window.runner.busy)
        return bool(announced)

    window.auto_action.setChecked(False)  # the typing below must not queue a second endless run
    try:
        window.load_script_text(text + "\nwhile True:\n    pass\n", None)
        timer.start()
        with qtbot.waitSignal(window.run_finished, timeout=RUN_TIMEOUT_MS) as blocker:
            window.run_now()
            qtbot.waitUntil(announcement_seen, timeout=RUN_TIMEOUT_MS)
            QTimer.singleShot(0, type_while_running)
            qtbot.waitUntil(lambda: bool(typed) and ticks.count(True) >= 5, timeout=RUN_TIMEOUT_MS)
        timer.stop()
    finally:
        window.auto_action.setChecked(True)
    assert blocker.args[0].error.kind == "timeout"
    # The event loop kept running (timers fired, an edit went in, the run was announced) while Blender was stuck.
    assert typed == [True] and announced[0] and ticks.count(True) >= 5
    assert window.editor.text().startswith("# typed while running")
    assert window.editor.error_lines() and "timeout" in window.status_message.text()
    assert len(window.part_view.part_names) >= 10


def test_export_every_format_round_trips(window, qtbot, tmp_path):
    import trimesh

    from app.export_dialog import ExportOptions

    _restore_demo(window, qtbot)
    parts = window.parts

    def export(options: ExportOptions) -> list:
        got = []
        window.files.export(options, lambda paths, error: got.append((paths, error)))
        qtbot.waitUntil(lambda: bool(got), timeout=RUN_TIMEOUT_MS)
        assert got[0][1] is None, got[0][1]
        return got[0][0]

    all_v = np.concatenate([p.vertices for p in parts.values()])
    low, high = all_v.min(axis=0), all_v.max(axis=0)
    (glb,) = export(ExportOptions(tmp_path / "chair.glb"))
    scene = trimesh.load(glb, force="scene")
    node_names = set(scene.graph.nodes_geometry)
    assert set(parts) <= node_names | set(scene.geometry)
    assert scene.bounds == pytest.approx(np.stack([low, high]), abs=1e-4)
    (obj,) = export(ExportOptions(tmp_path / "chair.obj"))
    assert trimesh.load(obj, force="mesh").bounds == pytest.approx(np.stack([low, high]), abs=1e-4)
    objects = [line[2:].strip() for line in obj.read_text().splitlines() if line.startswith("o ")]
    assert sorted(objects) == sorted(parts)  # trimesh merges OBJ objects on load, so read the names directly
    z_up = np.stack([[low[0], -high[2], low[1]], [high[0], -low[2], high[1]]])  # program +Y -> file +Z
    for suffix in ("stl", "ply"):
        (path,) = export(ExportOptions(tmp_path / f"chair.{suffix}"))  # Z-up by default, as slicers expect
        mesh = trimesh.load(path, force="mesh")
        assert mesh.bounds == pytest.approx(z_up, abs=1e-4)
    (obj,) = export(ExportOptions(tmp_path / "chair_z.obj", up="z"))
    assert trimesh.load(obj, force="mesh").bounds == pytest.approx(z_up, abs=1e-4)
    per_part = export(ExportOptions(tmp_path / "each" / "chair.stl", merged=False))
    assert len(per_part) == len(parts)
    seat = trimesh.load(tmp_path / "each" / "chair_seat_1.stl", force="mesh")
    assert seat.bounds[:, 0] == pytest.approx(_bounds(parts["seat_1"])[:, 0], abs=1e-4)
    assert seat.bounds[:, 2] == pytest.approx(_bounds(parts["seat_1"])[:, 1], abs=1e-4)  # Z-up
    window.parts_panel.set_visible("cushion_9", False)
    try:
        (visible,) = export(ExportOptions(tmp_path / "visible.glb", only_visible=True))
    finally:
        window.parts_panel.set_visible("cushion_9", True)
    names = set(trimesh.load(visible, force="scene").graph.nodes_geometry)
    assert "cushion_9" not in names and "seat_1" in names
    (blend,) = export(ExportOptions(tmp_path / "chair.blend"))
    assert blend.read_bytes()[:7] == b"BLENDER"
    shot = window.files.screenshot(tmp_path / "view.png")
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_point_file_gives_a_dialog_naming_it(window, answers, tmp_path):
    bad = tmp_path / "broken.ply"
    bad.write_text("this is not a ply file\n")
    answers.asked.clear()
    assert not window.open_points(bad)
    kind, title, text = answers.asked[-1]
    assert kind == "error" and str(bad) in text
    assert window.point_view.points is not None  # the previous cloud stays


def test_open_save_and_unsaved_prompt(window, answers, qtbot, tmp_path):
    _restore_demo(window, qtbot)
    path = tmp_path / "mine.py"
    dialogs.file_handler = lambda mode, title, directory, filters: str(path)
    try:
        assert window.files.save_script_as()
    finally:
        dialogs.file_handler = None
    assert path.read_text() == window.editor.text() and not window.is_modified()
    assert window.recent_scripts.paths()[0] == str(path.resolve())
    window.editor.insertText(0, "# edited\n")
    assert window.is_modified() and window.windowTitle().startswith("mine.py*")
    answers.replies[:] = ["cancel"]
    assert not window.open_script(DEMO_SCRIPT)
    assert window.editor.text().startswith("# edited")
    answers.replies[:] = ["discard"]
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        assert window.open_script(path)
    assert window.editor.text() == path.read_text()


def test_opening_another_script_frames_its_meshes(window, answers, qtbot, tmp_path):
    _restore_demo(window, qtbot)
    far = tmp_path / "far.py"
    far.write_text("from bpy_lib import *\n\ndelete_all()\n\n# part_1: box\ncreate_primitive(name='box_1', "
                   "primitive_type='cube', location=[5.0, 5.0, 5.0], scale=[0.1, 0.1, 0.1])\n")
    answers.replies[:] = ["discard"]
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        assert window.open_script(far)
    assert window.status_parts.text() == "1 part"
    # Framed again, on the box and the chair's points together (one framing for both views): the box is in sight
    # though it sits far from the points, and the framing is no longer the chair's alone.
    both = np.concatenate([window.point_view.points, _all_vertices(window)])
    assert np.allclose(window.part_view.camera.focal_point, both.min(0) / 2 + both.max(0) / 2, atol=0.05)
    for view in (window.point_view, window.part_view):
        assert _on_screen(view, _corners(_all_vertices(window)))
        assert _on_screen(view, _corners(window.point_view.points))
    answers.replies[:] = ["discard"]
    _restore_demo(window, qtbot)


def test_export_dialog_options(window, tmp_path):
    from app.export_dialog import ExportDialog

    dialog = ExportDialog(window, tmp_path / "chair.glb")
    assert dialog.options().path == tmp_path / "chair.glb" and dialog.options().merged
    dialog.format.setCurrentIndex(dialog.format.findData("stl"))
    dialog.per_part.setChecked(True)
    dialog.only_visible.setChecked(True)
    options = dialog.options()
    assert options.path == tmp_path / "chair.stl" and options.format == "stl"
    assert not options.merged and options.only_visible
    assert options.up == "z" and dialog.up.isEnabled() and "+Z" in dialog.up_note.text()
    dialog.up.setCurrentIndex(dialog.up.findData("y"))
    dialog.accept()  # remembered per format
    dialog.format.setCurrentIndex(dialog.format.findData("glb"))
    assert dialog.options().up == "y" and not dialog.up.isEnabled() and "Y-up" in dialog.up_note.text()
    dialog.format.setCurrentIndex(dialog.format.findData("obj"))
    assert dialog.options().up == "y"  # OBJ's default
    dialog.format.setCurrentIndex(dialog.format.findData("blend"))
    assert dialog.options().format == "blend" and not dialog.per_part.isEnabled()
    assert dialog.options().up == "z" and "upright in Blender" in dialog.up_note.text()
    again = ExportDialog(window, tmp_path / "chair.stl")
    assert again.options().up == "y"  # the STL choice made above
    again.deleteLater()
    # Exports and saves never default into the installed package's demo folder.
    from app.demo import DEMO_POINTS

    saved = window.recent_scripts.paths()
    window.settings.setValue("recent/scripts", [])
    try:
        window.recent_points.add(DEMO_POINTS)
        assert Path(window.files.last_dir()).resolve() != DEMO_POINTS.parent
    finally:
        window.settings.setValue("recent/scripts", saved)
    dialog.deleteLater()


def test_export_never_overwrites_silently_and_defaults_to_an_edited_name(window, answers, qtbot, tmp_path):
    from app.export_dialog import ExportOptions

    _restore_demo(window, qtbot)
    default = window.session.export_default(tmp_path)
    assert default.name.endswith("_edited.glb") and default.resolve() not in window.session.inputs()
    target = tmp_path / "input.glb"
    target.write_bytes(b"precious")
    got = []
    answers.asked.clear()
    answers.replies[:] = []  # the default answer is the last button: "no"
    window.files.export(ExportOptions(target), lambda paths, error: got.append((paths, error)))
    assert got == [(None, "cancelled")] and target.read_bytes() == b"precious"
    assert answers.asked[-1].title == "Replace files?" and str(target) in answers.asked[-1].text
    answers.replies[:] = ["yes"]
    window.files.export(ExportOptions(target), lambda paths, error: got.append((paths, error)))
    qtbot.waitUntil(lambda: len(got) == 2, timeout=RUN_TIMEOUT_MS)
    assert got[1] == ([target], None) and target.read_bytes()[:4] == b"glTF"


def test_code_pane_wrap_outline_and_help(window, answers, qtbot):
    _restore_demo(window, qtbot)
    sizes = window.splitter.sizes()
    assert sizes[3] >= sum(sizes) / 2 - 2  # the code pane is at least half the window by default
    window.editor.wrap_action.setChecked(True)
    assert window.editor.wrapMode() == 1
    window.editor.wrap_action.setChecked(False)
    assert window.editor.wrapMode() == 0
    labels = [window.outline.itemText(i) for i in range(window.outline.count())]
    assert labels[0] == "part_1: seat" and "part_13: finial" in labels and len(labels) == 14
    line = window.editor.text().splitlines().index("# part_9: cushion") + 1
    window.outline.setCurrentIndex(labels.index("part_9: cushion"))
    window.edits.on_outline(labels.index("part_9: cushion"))
    assert window.editor.current_line() == line
    from app import help_menu

    shortcuts = {(menu, action): key for menu, action, key in help_menu.shortcuts(window.menuBar())}
    assert shortcuts[("Run", "Reconstruct from points")] == "Ctrl+R" and shortcuts[("Run", "Run now")] == "F5"
    answers.asked.clear()
    bpy_loaded = "bpy" in sys.modules  # other tests of the suite may have imported it into this process
    window.about()
    qtbot.waitUntil(lambda: bool(answers.asked), timeout=RUN_TIMEOUT_MS)
    about = answers.asked[-1].text
    assert "Blender" in about and "unknown" not in about.split("Blender")[1][:60]
    assert "VTK" in about and "Qt" in about and "torch" in about
    assert ("bpy" in sys.modules) == bpy_loaded  # asked from the worker, not imported here


def test_long_work_shows_progress_and_cancels(window, qtbot):
    def slow(job):
        job.report("counting", 0.25, "a quarter")
        while not job.cancelled.wait(0.02):
            pass
        return "stopped"

    got = []
    job = window.overlay.jobs.submit(slow, lambda value, error: got.append(value), name="Slow work")
    qtbot.waitUntil(lambda: window.job_status.isVisible(), timeout=RUN_TIMEOUT_MS)
    assert job.elapsed >= 0.29 and "Slow work: counting — a quarter" in window.job_status.label.text()
    assert window.job_status.bar.value() == 250
    window.job_status.cancel_button.click()
    qtbot.waitUntil(lambda: got == ["stopped"], timeout=RUN_TIMEOUT_MS)
    qtbot.waitUntil(lambda: not window.job_status.isVisible(), timeout=RUN_TIMEOUT_MS)


def test_overlay_after_an_edit_resamples_one_part(window, qtbot):
    _restore_demo(window, qtbot)
    with qtbot.waitSignal(window.overlay_updated, timeout=RUN_TIMEOUT_MS):
        window.overlay_action.setChecked(True)
    try:
        editor = window.editor
        start = editor.text().encode().index(b"scale=[0.25") + len("scale=[")
        with qtbot.waitSignal(window.overlay_updated, timeout=RUN_TIMEOUT_MS):
            editor.replace_range(start, start + 4, "0.27")
        assert window.overlay.cache.resampled == 1  # its time: benchmarks/overlay_speed.py
        assert "seat_1" in window.chamfer
    finally:
        window.overlay_action.setChecked(False)
    _restore_demo(window, qtbot)


def test_z_up_cloud_in_big_units_aligns_to_the_program(window, qtbot, tmp_path):
    from app.demo import DEMO_POINTS
    from inference.pointcloud import PointCloud, load_points, save_points

    _restore_demo(window, qtbot)
    demo = load_points(DEMO_POINTS).points
    z_up = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], np.float32)
    big = tmp_path / "big_z_up.npz"
    save_points(big, PointCloud(demo @ z_up.T * 1500 + np.float32([300, -200, 50])))
    assert window.open_points(big)
    assert window.point_view.up_axis == "z" and "+Z" in window.point_view.up_label
    assert window.point_view.camera.up == pytest.approx((0, 0, 1), abs=0.35)
    with qtbot.waitSignal(window.overlay.aligned, timeout=RUN_TIMEOUT_MS):
        window.overlay.align_action.trigger()
    fit = window.session.alignment
    assert fit.s == pytest.approx(1 / 1500, rel=0.03) and fit.residual < 0.01
    assert np.abs(window.point_view.points.mean(0) - demo.mean(0)).max() < 0.01
    assert "residual" in window.status_message.text()
    window.overlay.unalign_action.trigger()
    assert np.abs(window.point_view.points.max(0) - (demo @ z_up.T * 1500 + [300, -200, 50]).max(0)).max() < 1
    window.reconstructor.panel.up.setCurrentIndex(window.reconstructor.panel.up.findData("y"))
    assert window.open_points(DEMO_POINTS) and window.point_view.up_axis == "y"


def test_points_without_a_script_show_the_reconstruct_button(window, answers, qtbot):
    from app.demo import DEMO_POINTS

    _restore_demo(window, qtbot)
    window.load_script_text("", None)
    assert window.open_points(DEMO_POINTS)
    assert window.part_stack.currentWidget() is window.empty_state
    assert window.reconstruct_button.isVisible() and "Reconstruct" in window.reconstruct_button.text()
    assert "create_primitive" not in window.editor.text()  # no placeholder cube
    _restore_demo(window, qtbot)
    assert window.part_stack.currentWidget() is window.part_view
