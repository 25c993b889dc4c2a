"""The Scintilla code editor: lexer, margins, folding, completion and call tips from the real API, find/replace."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QWidget

from app import completion
from app.editor import BLOCK_MARKER, CodeEditor
from app.find_bar import FindBar

pytestmark = pytest.mark.gui

TEXT = """from bpy_lib import *

def helper(x):
    return x * 2

create_primitive(name='box_1', scale=[0.5, 0.5, 0.5])
create_primitive(name='box_2', scale=[0.5, 0.5, 0.5])
"""


@pytest.fixture
def editor(qtbot):
    ed = CodeEditor()
    qtbot.addWidget(ed)
    ed.resize(700, 400)
    ed.show()
    ed.set_text(TEXT)
    ed.colourise(0, -1)
    QWidget.setFocus(ed)
    return ed


def test_python_lexer_margins_and_caret_line(editor):
    assert bytes(editor.lexerLanguage()) == b"python"
    assert editor.styleAt(TEXT.encode().index(b"def")) == 5  # SCE_P_WORD: a keyword
    assert editor.styleAt(TEXT.encode().index(b"create_primitive")) == 14  # SCE_P_WORD2: an API function
    assert editor.styleAt(TEXT.encode().index(b"0.5")) == 2  # SCE_P_NUMBER
    assert editor.marginWidthN(0) > 0 and editor.caretLineVisible()
    assert editor.text() == TEXT and not editor.is_modified()


def test_folding_hides_a_function_body(editor):
    header = TEXT.splitlines().index("def helper(x):")
    assert editor.foldLevel(header) & 0x2000  # SC_FOLDLEVELHEADERFLAG
    assert editor.lineVisible(header + 1)
    editor.toggleFold(header)
    assert not editor.lineVisible(header + 1)


def test_autocompletion_offers_api_functions_and_their_keywords(editor, qtbot):
    assert "create_primitive" in editor.signatures  # parsed from shape_api/bpy_lib sources, not hard-coded
    editor.gotoPos(editor.length())
    qtbot.keyClicks(editor, "create_pr")
    assert editor.autoCActive()
    assert bytes(editor.autoCCurrentText()) == b"create_primitive"
    editor.autoCComplete()
    qtbot.keyClicks(editor, "(")
    assert editor.text().endswith("create_primitive(")
    assert editor.callTipActive()
    sig = editor.signatures["create_primitive"]
    assert editor.call_tip_text() == sig.call_tip()
    assert editor.call_tip_text().startswith("create_primitive(name, primitive_type='cube'")
    qtbot.keyClicks(editor, "name='b', sc")
    assert editor.autoCActive()
    assert bytes(editor.autoCCurrentText()) == b"scale="
    # The completion list cancels the call tip; it comes back once a keyword is chosen (or the list is dismissed).
    editor.autoCComplete()
    qtbot.waitUntil(editor.callTipActive, timeout=30000)
    qtbot.keyClicks(editor, "[1, 1, 1], loc")
    assert editor.autoCActive()
    qtbot.keyClick(editor, Qt.Key.Key_Escape)
    qtbot.waitUntil(editor.callTipActive, timeout=30000)
    # The tip is anchored at the call, not at the caret, so typing arguments does not push it sideways.
    call_start = editor.text().encode().rindex(b"create_primitive(")
    assert editor.tip_anchor == call_start
    qtbot.keyClicks(editor, ", sc")
    assert editor.autoCActive() and not editor.callTipActive()
    qtbot.keyClicks(editor, "qq")  # no keyword matches: the list hides itself
    qtbot.waitUntil(lambda: editor.callTipActive() and not editor.autoCActive(), timeout=30000)


def test_ctrl_space_completion_and_nothing_to_complete(editor, qtbot):
    editor.gotoPos(editor.length())
    qtbot.keyClicks(editor, "zzzq")
    editor.autoCCancel()
    assert not editor.show_completions()
    editor.insertText(editor.length(), "\nbev")
    editor.gotoPos(editor.length())
    assert editor.show_completions() == bool(completion.completions("bev", editor.signatures))


def test_error_marker_annotation_and_block_marker(editor):
    editor.show_error(3, "SyntaxError: invalid syntax")
    assert editor.error_lines() == [3] and editor.annotation(3) == "SyntaxError: invalid syntax"
    editor.show_error(99, "far away")
    assert editor.error_lines() == [editor.lineCount()]
    editor.clear_error()
    assert editor.error_lines() == [] and editor.annotation(3) == ""
    editor.select_lines(6, 7)
    assert editor.block_lines() == [6, 7]
    assert editor.lineFromPosition(editor.selectionStart()) == 5
    assert editor.markerGet(5) & (1 << BLOCK_MARKER)


def test_selecting_a_block_of_long_lines_keeps_the_line_starts_in_view(editor):
    long_line = "create_primitive(name='long', location=[" + ", ".join(["0.5"] * 80) + "])"
    editor.set_text(TEXT + long_line + "\n" + long_line.replace("'long'", "'longer'") + "\n")
    editor.setXOffset(200)
    editor.select_lines(8, 9)
    assert editor.xOffset() == 0  # scrolled to the block's start, not sideways to the end of its last line
    assert editor.lineFromPosition(editor.currentPos()) == 7


def test_replace_range_is_one_undo_step(editor):
    start = TEXT.encode().index(b"0.5")
    editor.replace_range(start, start + 3, "0.75")
    assert editor.text() == TEXT.replace("0.5", "0.75", 1)
    editor.undo()
    assert editor.text() == TEXT


def test_find_and_replace(editor, qtbot):
    bar = FindBar(editor)
    qtbot.addWidget(bar)
    bar.open(replace=True)
    bar.find_edit.setText("box_")
    editor.gotoPos(0)
    assert bar.find()
    assert bytes(editor.textRange(editor.selectionStart(), editor.selectionEnd())) == b"box_"
    first = editor.selectionStart()
    assert bar.find() and editor.selectionStart() > first
    assert bar.find() and editor.selectionStart() == first  # wraps around
    assert bar.find_edit.minimumWidth() >= 100 and bar.replace_edit.minimumWidth() >= 100
    bar.find_edit.setText("BOX_")
    bar.case.setChecked(True)
    assert not bar.find()
    bar.case.setChecked(False)
    bar.replace_edit.setText("crate_")
    assert bar.replace_all() == 2
    assert editor.text() == TEXT.replace("box_", "crate_")
    editor.undo()
    assert editor.text() == TEXT
