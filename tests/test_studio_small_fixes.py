"""The smaller fixes of issue 24, each where a test can see it: the customizer follows an edit the caret did not
make, its slider follows the value's scale (typed values too) and shows units; Refit says whether it improved;
Fit as asks before a worse fit and relabels the block; the CD column outlives the overlay; the export dialog
remembers its folder and asks about existing files in plain words; the utensil family measures empty ends quietly."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from app.demo import DEMO_POINTS, DEMO_SCRIPT

RUN_TIMEOUT_MS = 120000


def _caret_in(window, qtbot, needle: bytes, func: str) -> None:
    editor = window.editor
    editor.gotoPos(editor.text().encode().index(needle) + 3)
    qtbot.waitUntil(lambda: window.customizer.site is not None and window.customizer.site.func == func)


@pytest.mark.gui
def test_customizer_follows_an_edit_the_caret_did_not_make(window, qtbot):
    editor = window.editor
    _caret_in(window, qtbot, b"create_primitive(name='seat_1'", "create_primitive")
    caret = editor.currentPos()
    data = editor.text().encode()
    call = data.index(b"create_primitive(name='seat_1'")
    start = data.index(b"scale=[", call) + len(b"scale=[")
    end = data.index(b",", start)
    old = float(data[start:end])
    editor.replace_range(start, end, f"{old * 1.5:.4f}")  # as a paste or an undo would, the caret stays
    assert editor.currentPos() == caret
    qtbot.waitUntil(lambda: abs(window.customizer.row("scale[0]").spin.value() - round(old * 1.5, 4)) < 1e-6)
    editor.undo()
    qtbot.waitUntil(lambda: abs(window.customizer.row("scale[0]").spin.value() - old) < 1e-6)


@pytest.mark.gui
def test_slider_follows_the_value_scale_typing_and_units(window, qtbot):
    from app.customizer_panel import SLIDER_SHARE

    editor = window.editor
    _caret_in(window, qtbot, b"create_primitive(name='seat_1'", "create_primitive")
    row = window.customizer.row("scale[0]")
    value = row.spin.value()
    assert row.hi - row.lo == pytest.approx(2 * SLIDER_SHARE * abs(value), rel=1e-6)  # ±half the value, not ±2x
    assert row.slider.width() >= 120 or not row.slider.isVisible()
    per_pixel = (row.hi - row.lo) / max(row.slider.width(), 120)
    assert 25 * per_pixel < 0.25 * abs(value)  # a 25 px drag changes a quarter of the value at most
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        row.spin.setValue(value * 4)  # typed (then Enter): far outside the slider's range
    assert row.lo < value * 4 < row.hi and f"{value * 4:.4f}".rstrip("0") in editor.text()
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        editor.undo()
    assert row.spin.suffix() == "" and "normalised units" in window.customizer.title.text()
    text = editor.text()
    window.load_script_text("# up: z\n# units: m\n" + text, None)
    window.editor.gotoPos(window.editor.text().encode().index(b"create_primitive(name='seat_1'") + 3)
    qtbot.waitUntil(lambda: window.customizer.row("scale[0]").spin.suffix() == " m")
    assert "lengths in m" in window.customizer.title.text()
    window.load_script_text(DEMO_SCRIPT.read_text(encoding="utf-8"), None)


@pytest.mark.gui
def test_overlay_off_keeps_the_cd_column(window, qtbot):
    assert window.open_points(DEMO_POINTS)
    with qtbot.waitSignal(window.overlay_updated, timeout=RUN_TIMEOUT_MS):
        window.overlay_action.setChecked(True)
    names = window.parts_panel.names
    shown = {n: window.parts_panel.chamfer_text(n) for n in names}
    assert all(shown.values())
    window.overlay_action.setChecked(False)
    assert {n: window.parts_panel.chamfer_text(n) for n in names} == shown
    assert "last distance overlay" in window.parts_panel._items[names[0]].toolTip(2)


@pytest.mark.gui
def test_export_remembers_its_folder_and_asks_in_plain_words(window, answers, tmp_path):
    from app.export_dialog import ExportDialog, ExportOptions, remembered_folder

    out = tmp_path / "exports"
    out.mkdir()
    dialog = ExportDialog(window, tmp_path / "chair_edited.glb")
    dialog.path.setText(str(out / "mine.glb"))
    dialog.accept()
    assert remembered_folder() == out.resolve()
    (out / "one.stl").write_text("x")
    answers.asked.clear()
    answers.reply = "no"
    assert not window.files._may_write(ExportOptions(out / "one.stl", merged=True))
    assert answers.asked[-1].text == f"{out / 'one.stl'} already exists. Replace it?"
    for k in range(3):
        (out / f"parts_{k}.stl").write_text("x")
    assert not window.files._may_write(ExportOptions(out / "parts.stl", merged=False))
    assert answers.asked[-1].text.startswith(f"3 files already exist in {out}: parts_0.stl, parts_1.stl, …")
    assert answers.asked[-1].text.endswith("Replace them?")


def _box_program(name: str, half: float) -> str:
    return (f"create_primitive(name='{name}', primitive_type='cube', location=[0.0, 0.0, 0.0], "
            f"scale=[{half}, {half}, {half}])")


@pytest.mark.gui
def test_fit_as_asks_before_a_worse_fit_and_relabels_refit_reports(window, answers, qtbot):
    from inference.reconstruct.result import Candidate, ReconstructedPart, Reconstruction

    code = ("from bpy_lib import *\n\ndelete_all()\n\n# part_1: ball\n"
            "create_primitive(name='ball_1', primitive_type='uv_sphere', location=[0.0, 0.0, 0.0], "
            "scale=[0.3, 0.3, 0.3])\n")
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        window.load_script_text(code, None)
        window.run_now()
    part = ReconstructedPart("ball_1", "ball", "sphere", 0.01, 0.9, 1.0, code, np.arange(10))
    window.session.reconstruction.result = Reconstruction(code, [part], 0.01, 0.9, 1.0)
    worse = Candidate("box", _box_program("part", 0.3), 0.05, 0.5, 1.0, "fit")
    answers.asked.clear()
    answers.reply = "no"
    window.reconstructor.use_candidates("ball_1", [worse], "fit_as")
    assert answers.asked and "worse" in answers.asked[-1].text and "0.01 now, 0.05 as box" in answers.asked[-1].text
    assert window.editor.text() == code  # kept
    answers.reply = "yes"
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        window.reconstructor.use_candidates("ball_1", [worse], "fit_as")
    assert "# part_1: box\ncreate_primitive(name='ball_1', primitive_type='cube'" in window.editor.text()
    assert "ball\n" not in window.editor.text()
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        window.editor.undo()  # one undo step puts the ball and its label back
    assert window.editor.text() == code
    window.session.reconstruction.chosen.clear()
    window.reconstructor.use_candidates("ball_1", [worse], "refit")
    assert "nothing better" in window.status_message.text() and "0.01" in window.status_message.text()
    better = Candidate("sphere", _box_program("part", 0.31), 0.004, 0.95, 1.0, "fit")
    with qtbot.waitSignal(window.scene_updated, timeout=RUN_TIMEOUT_MS):
        window.reconstructor.use_candidates("ball_1", [better], "refit")
    assert "Refit improved ball_1: CD 0.01 → 0.004" in window.status_message.text()
    window.session.reconstruction.result = None
    window.load_script_text(DEMO_SCRIPT.read_text(encoding="utf-8"), None)


def test_utensil_family_measures_empty_ends_without_warning():
    from inference.reconstruct.families import utensil

    rng = np.random.default_rng(0)
    # a long flat strip whose first 40 % is so sparse (one point a width bin) that no bin there can be measured
    dense = rng.uniform([-0.05, -0.04, -0.002], [0.5, 0.04, 0.002], size=(800, 3))
    sparse = np.stack([np.linspace(-0.5, -0.1, 20), rng.uniform(-0.04, 0.04, 20), np.zeros(20)], axis=1)
    points = np.concatenate([dense, sparse])
    normals = np.tile([0.0, 0.0, 1.0], (len(points), 1))
    normals[::2] *= -1
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        utensil.propose(points, normals, rng)
