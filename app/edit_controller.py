"""The designer's loop between the code and the parts: edits run the script (debounced, or at once for a
customizer change), the part blocks and the call under the caret are parsed once per burst of edits, a part
selected anywhere selects its block and its outline in 3D, and the part outline above the code follows the
scrolling. Safe start (after a crash recovery) holds every run until *Run now*."""

from __future__ import annotations

from PySide6.QtCore import QObject, QTimer, Signal
from PySide6.QtWidgets import QComboBox

from app import code_blocks, customizer
from app.customizer_panel import CustomizerPanel
from app.editor import CodeEditor
from app.parts_panel import PartsPanel
from app.runner import Runner
from app.session import Session
from viewer.part_scene import PartScene

DEFER_MS = 30
SLOW_RUN_MS = 600


class EditController(QObject):
    """``message(text)`` for the status bar; ``title_changed`` after an edit (the title shows unsaved changes);
    ``blocks_changed`` when a parse found other part blocks than before (the part list's order may change)."""

    message = Signal(str)
    title_changed = Signal()
    blocks_changed = Signal()

    def __init__(self, session: Session, editor: CodeEditor, runner: Runner, customizer_panel: CustomizerPanel,
                 parts_panel: PartsPanel, part_view: PartScene, signatures: dict, parent: QObject | None = None
                 ) -> None:
        super().__init__(parent)
        self.session, self.editor, self.runner = session, editor, runner
        self.customizer, self.parts_panel, self.part_view = customizer_panel, parts_panel, part_view
        self.signatures = signatures
        self.safe_mode = False  # a recovered script does not run until Run now
        self._pending_slider: tuple[customizer.NumericLiteral, float] | None = None
        self._drag_undo_open = False
        self._block_selection: tuple[int, int, int] | None = None  # (anchor, caret, naming offset) of select_part
        self.outline = QComboBox()
        self.outline.setToolTip("Part outline: the block under the top of the code; pick one to jump to it")
        self.outline.activated.connect(self.on_outline)
        # The text's part blocks and the call under the caret are worked out once per burst of edits or caret
        # moves, a moment after the last one: by then a run with a short debounce is with the worker, so
        # parsing overlaps Blender's work instead of delaying it.
        self._parse_timer = QTimer(self, singleShot=True, interval=DEFER_MS)
        self._parse_timer.timeout.connect(self._parse_now)
        self._cursor_timer = QTimer(self, singleShot=True, interval=DEFER_MS)
        self._cursor_timer.timeout.connect(self._cursor_now)
        # Only a run that takes a while is announced: quick edits would make the status bar flicker.
        self._slow_run_timer = QTimer(self, singleShot=True, interval=SLOW_RUN_MS)
        self._slow_run_timer.timeout.connect(lambda: self.message.emit(
            "Running the script… (you can keep editing; only the newest version will be shown)"))
        editor.text_edited.connect(self._on_text_edited)
        editor.cursor_moved.connect(lambda _line: self._cursor_timer.start())
        editor.updateUi.connect(lambda *_: self._sync_outline())
        runner.busy_changed.connect(self._on_busy_changed)
        parts_panel.part_selected.connect(self.select_part)
        part_view.actor_clicked.connect(self.select_part)
        customizer_panel.value_changed.connect(self._on_customizer)

    # running
    def run_now(self) -> None:
        self.safe_mode = False
        self.runner.run_now(self.editor.text())

    def set_auto(self, on: bool) -> None:
        self.runner.auto = on
        if not on:
            self.runner.cancel_scheduled()

    def _on_text_edited(self) -> None:
        self.title_changed.emit()
        if not self.editor.programmatic and not self.safe_mode:
            self.runner.schedule(self.editor.text())
        self._parse_timer.start()  # an edit is a delete and an insert: two notifications, one parse

    def _on_busy_changed(self, busy: bool) -> None:
        if busy:
            self._slow_run_timer.start()
        else:
            self._slow_run_timer.stop()
        if not busy and self._pending_slider is not None:
            literal, value = self._pending_slider
            self._pending_slider = None
            self._apply_literal(literal, value)

    # parsing
    def flush_parse(self) -> None:
        """Bring the part blocks up to date with the text now (when an edit's parse is still pending)."""
        if self._parse_timer.isActive():
            self._parse_timer.stop()
            self._parse_now()

    def _parse_now(self) -> None:
        before = self.session.blocks
        if self.session.parse(self.editor.text()):
            self.refresh_outline()
            if self.session.blocks != before:
                self.blocks_changed.emit()
        self._show_customizer()  # an edit that leaves the caret where it was (undo, Delete) changes values too

    # part <-> code
    def select_part(self, name: str) -> None:
        """Select ``name`` everywhere: its code block in the editor, its row, its outline in 3D."""
        self.session.selection = name
        self.flush_parse()
        block = code_blocks.block_for_part(self.session.blocks, name)
        self.parts_panel.select_part(name)
        if block is not None:
            self.editor.select_lines(block.start_line, block.end_line)
            self._block_selection = (self.editor.anchor(), self.editor.currentPos(), self._naming_offset(block, name))
        self.part_view.highlight([name])

    def _naming_offset(self, block: code_blocks.CodeBlock, name: str) -> int:
        """Byte offset of the ``name`` literal that makes ``name`` inside ``block`` (the block start if none)."""
        start = self.editor.positionFromLine(block.start_line - 1)
        end = self.editor.lineEndPosition(block.end_line - 1)
        data = self.editor.text().encode("utf-8")
        base = code_blocks.base_name(name)
        found = [at for q in ("'", '"') if (at := data.rfind(f"{q}{base}{q}".encode(), start, end)) >= 0]
        return max(found) if found else start

    def _cursor_now(self) -> None:
        self.flush_parse()
        self.highlight_line(self.editor.current_line())
        self._show_customizer()

    def _show_customizer(self) -> None:
        """The customizer for the call at the caret (or the selected part's), with the text's values and units."""
        offset = self.editor.currentPos()
        if self._block_selection is not None:
            anchor, caret, naming = self._block_selection
            if (self.editor.anchor(), offset) == (anchor, caret):
                offset = naming  # a part's block is selected: edit the call that makes the part
            else:
                self._block_selection = None
        text = self.editor.text()
        self.customizer.units = customizer.program_units(text)
        self.customizer.show_call(customizer.call_at(text, offset, self.signatures))

    def highlight_line(self, line: int, render: bool = True) -> None:
        """Outline the parts of the block at ``line`` in 3D and select the first in the list."""
        block, names = self.session.parts_at_line(line)
        self.part_view.highlight(names, render=render)
        if block is not None:
            self.editor.mark_block(block.start_line, block.end_line)
        else:
            self.editor.mark_block(None)
        if names or block is None:
            self.parts_panel.select_part(names[0] if names else None)

    # part outline: the "# part_i:" labels stay in sight above the code
    def refresh_outline(self) -> None:
        labels = [f"part_{b.index}: {b.label}" for b in self.session.blocks]
        if [self.outline.itemText(i) for i in range(self.outline.count())] != labels:
            self.outline.clear()
            for block, label in zip(self.session.blocks, labels, strict=True):
                self.outline.addItem(label, block.start_line)
        self._sync_outline()

    def _sync_outline(self) -> None:
        top = self.editor.docLineFromVisible(self.editor.firstVisibleLine()) + 1
        blocks = self.session.blocks
        index = max((i for i, b in enumerate(blocks) if b.start_line <= max(top, 1)), default=0)
        if blocks and self.outline.currentIndex() != index:
            self.outline.setCurrentIndex(index)

    def on_outline(self, index: int) -> None:
        """Jump to the block picked in the outline."""
        line = self.outline.itemData(index)
        if line:
            self.editor.setFirstVisibleLine(self.editor.visibleFromDocLine(int(line) - 1))
            self.editor.go_to_line(int(line))

    # customizer
    def _on_customizer(self, literal: customizer.NumericLiteral, value: float, final: bool) -> None:
        if not final and not self._drag_undo_open:
            # A whole slider drag is one undo step: Scintilla groups every edit until endUndoAction.
            self.editor.beginUndoAction()
            self._drag_undo_open = True
        if not final and self.runner.busy:
            self._pending_slider = (literal, value)  # dropped if a newer value arrives first
            return
        self._pending_slider = None
        try:
            self._apply_literal(literal, value)
        finally:
            if final and self._drag_undo_open:
                self.editor.endUndoAction()
                self._drag_undo_open = False

    def _apply_literal(self, literal: customizer.NumericLiteral, value: float) -> None:
        text = self.editor.text()
        site = self.customizer.site
        fresh = next((lit for lit in site.literals if lit.label == literal.label), literal) if site else literal
        try:
            new_text, start, end, replacement = customizer.rewrite(text, fresh, value)
        except ValueError as exc:
            self.message.emit(str(exc))
            return
        if replacement == fresh.text:
            return
        self.editor.replace_range(start, end, replacement, programmatic=True)
        if not self.safe_mode:
            self.runner.run_now(new_text)  # first: the call's literals are scanned again while Blender works
        if site is not None:
            self.customizer.show_call(customizer.call_at(new_text, site.start, self.signatures))
