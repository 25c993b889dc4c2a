"""The demo's first minute: the splash draws the input points up as suggested before the studio has loaded, and the
parts pane says a reconstruction is running (no Reconstruct button) until its program arrives."""

from __future__ import annotations

import numpy as np
import pytest

from app import dialogs
from tests.household_meshes import desk

pytestmark = pytest.mark.gui


def test_splash_draws_the_points_up_as_suggested(qtbot, tmp_path):
    from app.splash import Splash

    path = tmp_path / "desk.stl"
    desk().export(path)  # Z-up
    splash = Splash("MeshCoder Studio", "Loading…")
    qtbot.addWidget(splash)
    splash.show()
    qtbot.waitExposed(splash)
    splash.show_points(path)
    assert splash.points2d is not None and len(splash.points2d) > 1000
    from inference.pointcloud import load_points

    z = load_points(path, n=len(splash.points2d)).points[:, 2]
    assert np.corrcoef(splash.points2d[:, 1], z)[0, 1] > 0.99  # drawn upwards = +Z
    image = splash.grab().toImage()
    assert image.pixelColor(splash.width() // 2, splash.height() - 60) != image.pixelColor(5, 5) or any(
        image.pixelColor(x, y) != image.pixelColor(5, 5) for x in range(0, splash.width(), 7)
        for y in range(100, splash.height(), 7))  # points on the canvas
    unreadable = tmp_path / "broken.stl"
    unreadable.write_text("solid nothing\n")
    Splash("MeshCoder Studio", "").show_points(unreadable)  # says nothing: the studio reports it once it is up


@pytest.fixture
def window(qapp, tmp_path, monkeypatch):
    from app.window import StudioWindow

    monkeypatch.setenv("MESHCODER_STUDIO_HOME", str(tmp_path / "home"))
    dialogs.handler = lambda kind, title, text, buttons: "discard" if "discard" in buttons else buttons[-1]
    win = StudioWindow()
    win.show()
    yield win
    win.reconstructor.cancel()
    win.editor.setSavePoint()
    win.close()
    dialogs.handler = None


def test_parts_pane_is_busy_while_reconstructing(window, qtbot, tmp_path):
    path = tmp_path / "desk.stl"
    desk().export(path)
    window.start(points=path)
    panel = window.reconstructor.panel
    panel.budget.setValue(2)
    panel.method.setCurrentIndex(panel.method.findData("fit"))
    assert window.part_stack.currentWidget() is window.empty_state and window.reconstruct_button.isVisible()
    with qtbot.waitSignal(window.reconstructor.jobs.progressed, timeout=120000):
        assert window.reconstruct()
    assert window.part_stack.currentWidget() is window.empty_state
    assert not window.reconstruct_button.isVisible() and window.empty_progress.isVisible()
    assert "Reconstructing" in window.empty_text.text() and "no program yet" not in window.empty_text.text()
    with qtbot.waitSignal(window.reconstruction_finished, timeout=300000):
        pass
    assert window.part_stack.currentWidget() is window.part_view and not window.empty_progress.isVisible()
