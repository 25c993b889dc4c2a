"""Find / replace bar for the code editor (Ctrl+F, Ctrl+H)."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtGui import QKeySequence, QShortcut
from PySide6.QtWidgets import QCheckBox, QHBoxLayout, QLineEdit, QToolButton, QWidget
from pyside6_scintilla import Scintilla

from app.editor import CodeEditor


class FindBar(QWidget):
    def __init__(self, editor: CodeEditor, parent=None) -> None:
        super().__init__(parent)
        self.editor = editor
        self.find_edit = QLineEdit(placeholderText="Find")
        self.replace_edit = QLineEdit(placeholderText="Replace with")
        self.case = QCheckBox("Aa")
        self.case.setToolTip("Match case")
        buttons = [("◀", lambda: self.find(backwards=True)), ("▶", self.find), ("Replace", self.replace),
                   ("All", self.replace_all), ("✕", self.close_bar)]
        layout = QHBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.setSpacing(3)
        for edit in (self.find_edit, self.replace_edit):
            edit.setMinimumWidth(110)  # the code pane is narrow: buttons shrink, the fields stay usable
            layout.addWidget(edit, 1)
        layout.addWidget(self.case)
        for label, slot in buttons:
            button = QToolButton(text=label)
            button.clicked.connect(slot)
            layout.addWidget(button)
        self.find_edit.returnPressed.connect(self.find)
        self.replace_edit.returnPressed.connect(self.replace)
        escape = QShortcut(QKeySequence(Qt.Key.Key_Escape), self, self.close_bar)
        escape.setContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        self.hide()

    def close_bar(self) -> None:
        """Hide the bar and give the keyboard back to the editor."""
        self.hide()
        QWidget.setFocus(self.editor)  # ScintillaEdit.setFocus(bool) shadows the Qt one

    def open(self, replace: bool = False) -> None:
        self.replace_edit.setVisible(replace)
        self.show()
        ed = self.editor
        selected = bytes(ed.textRange(ed.selectionStart(), ed.selectionEnd())).decode("utf-8")
        if selected and "\n" not in selected:
            self.find_edit.setText(selected)
        self.find_edit.setFocus()
        self.find_edit.selectAll()

    def _flags(self) -> int:
        return int(Scintilla.FindOption.MatchCase) if self.case.isChecked() else 0

    def find(self, backwards: bool = False) -> bool:
        """Select the next (or previous) match, wrapping around; False when there is none."""
        needle = self.find_edit.text()
        if not needle:
            return False
        ed = self.editor
        length = ed.length()
        if backwards:
            ranges = [(ed.selectionStart(), 0), (length, 0)]
        else:
            ranges = [(ed.selectionEnd(), length), (0, length)]
        for start, end in ranges:
            found = ed.findText(self._flags(), needle, start, end)
            if found[0] >= 0:
                ed.setSel(found[0], found[1])
                ed.scrollRange(found[0], found[1])
                return True
        return False

    def replace(self) -> bool:
        """Replace the selected match, then find the next one."""
        ed = self.editor
        needle = self.find_edit.text()
        selected = bytes(ed.textRange(ed.selectionStart(), ed.selectionEnd())).decode("utf-8")
        matches = selected == needle if self.case.isChecked() else selected.lower() == needle.lower()
        if needle and matches:
            ed.replaceSel(self.replace_edit.text())
        return self.find()

    def replace_all(self) -> int:
        """Replace every match as one undo step; returns how many were replaced."""
        ed = self.editor
        needle, new = self.find_edit.text(), self.replace_edit.text()
        if not needle:
            return 0
        count, pos = 0, 0
        ed.beginUndoAction()
        while True:
            start, end = ed.findText(self._flags(), needle, pos, ed.length())
            if start < 0:
                break
            ed.setTargetRange(start, end)
            ed.replaceTarget(len(new.encode("utf-8")), new)
            pos = start + len(new.encode("utf-8"))
            count += 1
        ed.endUndoAction()
        return count
