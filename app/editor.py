"""The code editor: Scintilla with the Lexilla Python lexer, line numbers, folding, error markers and
annotations, part-block highlight, and shape_api autocompletion and call tips.

Positions are UTF-8 byte offsets, as Scintilla counts them; lines given to and from this class are 1-based.
"""

from __future__ import annotations

import keyword

from lexilla import Language, create_lexer
from lexilla.pyside6_scintilla import set_lexer
from PySide6.QtCore import QTimer, Signal
from PySide6.QtGui import QAction, QFontDatabase, QKeySequence
from pyside6_scintilla import Scintilla, ScintillaEdit

from app import completion
from app.completion import Signature

M = Scintilla.Message
MOD = Scintilla.ModificationFlags

ERROR_MARKER = 1
BLOCK_MARKER = 2
FOLD_MARGIN, NUMBER_MARGIN, MARKER_MARGIN = 2, 0, 1
_MASK_FOLDERS = -0x2000000  # SC_MASK_FOLDERS (0xFE000000) as the signed 32-bit int the binding takes
ERROR_STYLE = 40  # style number for the error annotation text (above the lexer's styles)


def _bgr(hex_rgb: str) -> int:
    """Scintilla colours are 0xBBGGRR."""
    r, g, b = (int(hex_rgb[i:i + 2], 16) for i in (1, 3, 5))
    return r | (g << 8) | (b << 16)


_THEME = {  # lexer style -> foreground; the background is shared
    0: "#d8dee9", 1: "#7f8c98", 2: "#d19a66", 3: "#98c379", 4: "#98c379", 5: "#c678dd", 6: "#98c379",
    7: "#98c379", 8: "#e5c07b", 9: "#61afef", 10: "#abb2bf", 11: "#d8dee9", 12: "#7f8c98", 13: "#e06c75",
    14: "#56b6c2", 15: "#e5c07b", 16: "#98c379", 17: "#98c379", 18: "#98c379", 19: "#98c379", 20: "#d8dee9",
}
_BACK = "#1e2127"


class CodeEditor(ScintillaEdit):
    """``text_edited`` fires on every change of the text (``programmatic`` is True while the change is the
    studio's own: a loaded file, a customizer value, not the user's typing); ``cursor_moved(line)`` when the caret
    or selection moves; ``files_dropped(paths)`` when files are dropped on it."""

    text_edited = Signal()
    cursor_moved = Signal(int)
    files_dropped = Signal(list)

    def __init__(self, parent=None, signatures: dict[str, Signature] | None = None) -> None:
        super().__init__(parent)
        self.signatures = signatures if signatures is not None else completion.api_signatures()
        self._last_line = -1
        self.programmatic = False
        self._error_line: int | None = None
        self._tip_call: str | None = None  # the function whose call tip is showing
        self.tip_anchor = -1  # where it is shown
        self._setup_view()
        self._setup_lexer()
        self._setup_margins()
        self.modified.connect(self._on_modified)
        self.updateUi.connect(self._on_update_ui)
        self.charAdded.connect(self._on_char_added)
        self.marginClicked.connect(self._on_margin_clicked)
        # Opening the completion list cancels the call tip: bring it back once the list is gone.
        self.autoCompleteSelection.connect(lambda *_: QTimer.singleShot(0, self._restore_call_tip))
        self.autoCompleteCancelled.connect(lambda: QTimer.singleShot(0, self._restore_call_tip))

    # set-up
    def _setup_view(self) -> None:
        self.setCodePage(65001)  # SC_CP_UTF8
        font = QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont).family()
        self.styleSetFont(32, font)
        self.styleSetSize(32, 10)
        self.styleSetBack(32, _bgr(_BACK))
        self.styleSetFore(32, _bgr("#d8dee9"))
        self.styleClearAll()
        self.setTabWidth(4)
        self.setUseTabs(False)
        self.setIndent(4)
        self.setCaretFore(_bgr("#ffffff"))
        self.setCaretLineVisible(True)
        self.setCaretLineVisibleAlways(True)
        self.setCaretLineBack(_bgr("#2c313c"))
        self.setElementColour(int(Scintilla.Element.SelectionBack), 0xFF000000 | _bgr("#3e4451"))
        # Selecting a part from the 3D view or the list leaves the focus there: the inactive selection
        # must stay readable on the dark theme too (Scintilla's default is light grey).
        self.setElementColour(int(Scintilla.Element.SelectionInactiveBack), 0xFF000000 | _bgr("#353b45"))
        self.setScrollWidthTracking(True)
        self.autoCSetIgnoreCase(True)
        self.autoCSetMaxHeight(12)
        self.autoCSetSeparator(ord("\n"))
        self.annotationSetVisible(int(Scintilla.AnnotationVisible.Boxed))
        self.styleSetFore(ERROR_STYLE, _bgr("#ffb4b4"))
        self.styleSetBack(ERROR_STYLE, _bgr("#4a1f24"))
        self.styleSetFont(ERROR_STYLE, font)
        self.styleSetSize(ERROR_STYLE, 9)
        self.callTipSetBack(_bgr("#2c313c"))
        self.callTipSetFore(_bgr("#d8dee9"))
        self.callTipSetForeHlt(_bgr("#e5c07b"))

    def _setup_lexer(self) -> None:
        lexer = create_lexer(Language.PYTHON)
        set_lexer(self, lexer)
        self.setKeyWords(0, " ".join(keyword.kwlist + ["True", "False", "None"]))
        self.setKeyWords(1, " ".join(sorted(self.signatures)))
        self.setProperty("fold", "1")
        self.setProperty("fold.compact", "0")
        self.setProperty("fold.quotes.python", "1")
        for style, fore in _THEME.items():
            self.styleSetFore(style, _bgr(fore))
            self.styleSetBack(style, _bgr(_BACK))
        self.styleSetBold(5, True)
        self.styleSetItalic(1, True)

    def _setup_margins(self) -> None:
        self.setMarginTypeN(NUMBER_MARGIN, int(Scintilla.MarginType.Number))
        self.setMarginWidthN(NUMBER_MARGIN, 44)
        self.styleSetBack(33, _bgr("#252931"))  # STYLE_LINENUMBER
        self.styleSetFore(33, _bgr("#6b7280"))
        self.setMarginTypeN(MARKER_MARGIN, int(Scintilla.MarginType.Symbol))
        self.setMarginWidthN(MARKER_MARGIN, 14)
        self.setMarginMaskN(MARKER_MARGIN, (1 << ERROR_MARKER))
        self.markerDefine(ERROR_MARKER, int(Scintilla.MarkerSymbol.Circle))
        self.markerSetFore(ERROR_MARKER, _bgr("#ffffff"))
        self.markerSetBack(ERROR_MARKER, _bgr("#e5484d"))
        self.markerDefine(BLOCK_MARKER, int(Scintilla.MarkerSymbol.Background))
        self.markerSetBack(BLOCK_MARKER, _bgr("#27384a"))
        self.setMarginTypeN(FOLD_MARGIN, int(Scintilla.MarginType.Symbol))
        self.setMarginMaskN(FOLD_MARGIN, _MASK_FOLDERS)
        self.setMarginWidthN(FOLD_MARGIN, 14)
        self.setMarginSensitiveN(FOLD_MARGIN, True)
        folds = {
            Scintilla.MarkerOutline.FolderOpen: Scintilla.MarkerSymbol.BoxMinus,
            Scintilla.MarkerOutline.Folder: Scintilla.MarkerSymbol.BoxPlus,
            Scintilla.MarkerOutline.FolderSub: Scintilla.MarkerSymbol.VLine,
            Scintilla.MarkerOutline.FolderTail: Scintilla.MarkerSymbol.LCorner,
            Scintilla.MarkerOutline.FolderEnd: Scintilla.MarkerSymbol.BoxPlusConnected,
            Scintilla.MarkerOutline.FolderOpenMid: Scintilla.MarkerSymbol.BoxMinusConnected,
            Scintilla.MarkerOutline.FolderMidTail: Scintilla.MarkerSymbol.TCorner,
        }
        for number, symbol in folds.items():
            self.markerDefine(int(number), int(symbol))
            self.markerSetFore(int(number), _bgr("#252931"))
            self.markerSetBack(int(number), _bgr("#8b93a1"))
        self.setFoldMarginColour(True, _bgr("#252931"))
        self.setFoldMarginHiColour(True, _bgr("#252931"))
        self.setAutomaticFold(int(Scintilla.AutomaticFold.Show | Scintilla.AutomaticFold.Change))

    def view_actions(self, owner) -> list[QAction]:
        """The editor's View menu entries: Word wrap (checkable)."""
        self.wrap_action = QAction("&Word wrap", owner, checkable=True)
        self.wrap_action.setShortcut(QKeySequence("Alt+Z"))
        self.wrap_action.toggled.connect(self.set_word_wrap)
        return [self.wrap_action]

    def edit_actions(self, owner, find_bar) -> list[QAction]:
        """The Edit menu: undo/redo of the script, find/replace in ``find_bar``, completion."""
        # With the shortcut on the action, Ctrl+Z undoes the script's last change wherever the focus is
        # (after a slider drag it is on the slider); text fields such as spin boxes keep their own undo.
        entries = (("&Undo", self.undo, QKeySequence.StandardKey.Undo),
                   ("&Redo", self.redo, QKeySequence.StandardKey.Redo),
                   ("&Find…", lambda: find_bar.open(False), QKeySequence.StandardKey.Find),
                   ("&Replace…", lambda: find_bar.open(True), "Ctrl+H"),
                   ("Find &next", find_bar.find, QKeySequence.StandardKey.FindNext),
                   ("&Complete", self.show_completions, None))
        actions = []
        for text, slot, shortcut in entries:
            action = QAction(text, owner)
            if shortcut is not None:
                action.setShortcut(QKeySequence(shortcut))
            action.triggered.connect(lambda _=False, slot=slot: slot())
            actions.append(action)
        return actions

    def set_word_wrap(self, on: bool) -> None:
        self.setWrapMode(1 if on else 0)  # SC_WRAP_WORD / SC_WRAP_NONE
        self.setWrapIndentMode(1)  # continuation lines indented like their line (SC_WRAPINDENT_SAME)

    # text
    def text(self) -> str:
        return bytes(self.textRange(0, self.length())).decode("utf-8")

    def set_text(self, text: str) -> None:
        """Replace the buffer (not undoable, a programmatic change) and mark it unmodified."""
        self.programmatic = True
        try:
            self.setText(text)
        finally:
            self.programmatic = False
        self.emptyUndoBuffer()
        self.setSavePoint()
        self.gotoPos(0)

    def replace_range(self, start: int, end: int, text: str, programmatic: bool = False) -> None:
        """Replace bytes ``start:end`` by ``text`` as one undo step, keeping the caret where it was."""
        caret = self.currentPos()
        self.beginUndoAction()
        self.setTargetRange(start, end)
        self.programmatic = programmatic
        try:
            self.replaceTarget(len(text.encode("utf-8")), text)
        finally:
            self.programmatic = False
        self.endUndoAction()
        delta = len(text.encode("utf-8")) - (end - start)
        self.gotoPos(caret + delta if caret > end else min(caret, start + len(text.encode("utf-8"))))

    def is_modified(self) -> bool:
        return bool(self.modify())

    def current_line(self) -> int:
        return self.lineFromPosition(self.currentPos()) + 1

    def go_to_line(self, line: int) -> None:
        pos = self.positionFromLine(max(0, line - 1))
        self.gotoPos(pos)
        self.ensureVisible(max(0, line - 1))

    def select_lines(self, first: int, last: int) -> None:
        """Select lines ``first..last`` (caret at the start) and mark them as the current block."""
        start = self.positionFromLine(first - 1)
        end = self.lineEndPosition(last - 1)
        self.setSel(end, start)
        self.ensureVisible(first - 1)
        # Scroll to the block's line starts, not to its end: long lines would scroll the code out of view sideways.
        self.scrollRange(self.positionFromLine(last - 1), start)
        self.setXOffset(0)
        self.mark_block(first, last)

    def mark_block(self, first: int | None, last: int | None = None) -> None:
        self.markerDeleteAll(BLOCK_MARKER)
        if first is not None and last is not None:
            for line in range(first - 1, last):
                self.markerAdd(line, BLOCK_MARKER)

    def block_lines(self) -> list[int]:
        return self._marked_lines(BLOCK_MARKER)

    # errors
    def show_error(self, line: int | None, message: str) -> None:
        """Margin marker and inline annotation on ``line`` (or on line 1 when the line is unknown)."""
        self.clear_error()
        target = max(1, min(line or 1, self.lineCount()))
        self.markerAdd(target - 1, ERROR_MARKER)
        self.annotationSetText(target - 1, message)
        self.annotationSetStyle(target - 1, ERROR_STYLE)
        self._error_line = target

    def clear_error(self) -> None:
        self.markerDeleteAll(ERROR_MARKER)
        self.annotationClearAll()
        self._error_line = None

    def error_lines(self) -> list[int]:
        return self._marked_lines(ERROR_MARKER)

    def annotation(self, line: int) -> str:
        return bytes(self.annotationText(line - 1)).decode("utf-8")

    def _marked_lines(self, marker: int) -> list[int]:
        lines, line = [], self.markerNext(0, 1 << marker)
        while line >= 0:
            lines.append(line + 1)
            line = self.markerNext(line + 1, 1 << marker)
        return lines

    # notifications
    def _on_modified(self, flags, *_args) -> None:
        if int(flags) & (int(MOD.InsertText) | int(MOD.DeleteText)):
            self.text_edited.emit()

    def _on_update_ui(self, updated) -> None:
        line = self.current_line()
        if line != self._last_line:
            self._last_line = line
            self.cursor_moved.emit(line)
        elif int(updated) & int(Scintilla.Update.Selection):
            self.cursor_moved.emit(line)
        if self.callTipActive():
            self._update_call_tip()

    def _on_margin_clicked(self, position, _modifiers, margin) -> None:
        if margin == FOLD_MARGIN:
            self.toggleFold(self.lineFromPosition(position))

    def _text_before_caret(self, limit: int = 4000) -> str:
        pos = self.currentPos()
        return bytes(self.textRange(max(0, pos - limit), pos)).decode("utf-8", errors="ignore")

    def _on_char_added(self, ch: int) -> None:
        char = chr(ch) if 0 < ch < 0x110000 else ""
        if char in "(,)":
            self._update_call_tip(show=char != ")")
        elif char.isalnum() or char == "_":
            prefix = self._word_before_caret()
            if len(prefix) >= 2 and not self.autoCActive():
                self.show_completions()
        # The list may just have hidden itself (no match left), which Scintilla does not notify.
        QTimer.singleShot(0, self._restore_call_tip)

    def _word_before_caret(self) -> str:
        before = self._text_before_caret(200)
        i = len(before)
        while i > 0 and (before[i - 1].isalnum() or before[i - 1] == "_"):
            i -= 1
        return before[i:]

    def show_completions(self) -> bool:
        """Open the completion list for the word before the caret (Ctrl+Space); False when nothing fits."""
        prefix = self._word_before_caret()
        ctx = completion.call_context(self._text_before_caret())
        words = completion.completions(prefix, self.signatures, ctx[0] if ctx else None)
        if not words:
            return False
        self.autoCShow(len(prefix.encode("utf-8")), "\n".join(words))
        return True

    def _update_call_tip(self, show: bool = False) -> None:
        ctx = completion.call_context(self._text_before_caret())
        sig = self.signatures.get(ctx[0]) if ctx else None
        if sig is None:
            self.callTipCancel()
            return
        if show and self.callTipActive() and self._tip_call == sig.name:
            show = False  # another argument of the same call: the tip stays where it is
        if show or not self.callTipActive():
            # Anchored at the call's name, so it does not drift right as arguments are typed.
            before = self._text_before_caret()
            start = completion.call_name_start(before)
            anchor = self.currentPos() - len(before[start:].encode("utf-8")) if start is not None else None
            self.tip_anchor = anchor if anchor is not None else self.currentPos()
            self.callTipShow(self.tip_anchor, sig.call_tip())
            self._tip_call = sig.name
        span = sig.param_span(completion.argument_index(sig, ctx[1], ctx[2]))
        if span is None:
            self.callTipSetHlt(0, 0)
        else:
            head = sig.head()
            self.callTipSetHlt(len(head[:span[0]].encode()), len(head[:span[1]].encode()))

    def _restore_call_tip(self) -> None:
        if not self.autoCActive() and not self.callTipActive():
            self._update_call_tip()

    def call_tip_text(self) -> str | None:
        """The signature shown for the call at the caret (what the call tip displays), for tests and menus."""
        ctx = completion.call_context(self._text_before_caret())
        sig = self.signatures.get(ctx[0]) if ctx else None
        return sig.call_tip() if sig else None

    def dropEvent(self, event) -> None:  # noqa: N802 (Qt override)
        """Dropped files open (as a script or a point cloud); dropped text is inserted as usual."""
        paths = [u.toLocalFile() for u in event.mimeData().urls() if u.isLocalFile()]
        if paths:
            event.acceptProposedAction()
            self.files_dropped.emit(paths)
            return
        super().dropEvent(event)

    def keyPressEvent(self, event) -> None:  # noqa: N802 (Qt override)
        from PySide6.QtCore import Qt

        if event.key() == Qt.Key.Key_Space and event.modifiers() & Qt.KeyboardModifier.ControlModifier:
            self.show_completions()
            return
        if event.key() == Qt.Key.Key_Escape and self.callTipActive():
            self.callTipCancel()
        super().keyPressEvent(event)
