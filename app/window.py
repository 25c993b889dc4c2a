"""The studio main window: input points | part meshes | code editor, with the part list, the customizer and the
reconstruction panel beside them. It composes the controllers and wires them together:

* :class:`app.file_controller.FileController` — File menu, recent files, autosave, export, screenshots;
* :class:`app.edit_controller.EditController` — edits → runs, part ↔ code selection, outline, customizer;
* :class:`app.reconstruct_controller.ReconstructController` — reconstruction, Refit, Alternatives, Fit as;
* :class:`app.overlay.OverlayController` — distance overlay and alignment;
* :class:`app.views.ViewPair` — the two 3D views, one camera and one framing.

The document lives in :class:`app.session.Session`; background work goes through :mod:`app.workers`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QByteArray, Qt, QTimer, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import (
    QInputDialog,
    QLabel,
    QMainWindow,
    QProgressBar,
    QPushButton,
    QSizePolicy,
    QSplitter,
    QStackedWidget,
    QVBoxLayout,
    QWidget,
)

from app import completion, dialogs, files, help_menu
from app.customizer_panel import CustomizerPanel
from app.edit_controller import EditController
from app.editor import CodeEditor
from app.file_controller import FileController
from app.find_bar import FindBar
from app.main_thread_gc import MainThreadCollector
from app.overlay import OverlayController
from app.parts_panel import PartsPanel
from app.progress import JobStatus
from app.reconstruct_controller import ReconstructController
from app.reconstruct_panel import FAMILIES
from app.recovery import RecoveryStore
from app.runner import Runner
from app.session import NEW_SCRIPT, Session, error_status
from app.views import ViewPair
from inference.up_axis import axis_label, suggest_up
from viewer.colors import part_color
from viewer.view import own_window

APP_NAME = "MeshCoder Studio"
EMPTY_TEXT = ("<h3>Points, but no program yet</h3><p>Reconstruct turns the input points into an editable part-by-part "
              "program. Options are under <i>Reconstruct</i> on the left.</p>")
SPLITTER_SHARES = (0.16, 0.17, 0.17, 0.5)  # side | points | parts | code: the code pane gets half the width


def _titled(title: str, widget: QWidget, extra: QWidget | None = None) -> QWidget:
    box = QWidget()
    layout = QVBoxLayout(box)
    layout.setContentsMargins(0, 0, 0, 0)
    layout.setSpacing(2)
    label = QLabel(f"<b>{title}</b>")
    label.setContentsMargins(4, 2, 4, 0)
    layout.addWidget(label)
    if extra is not None:
        layout.addWidget(extra)
    layout.addWidget(widget, 1)
    return box


class StudioWindow(QMainWindow):
    """``scene_updated`` fires once new part actors are in the scene; ``run_finished(result)`` after any run;
    ``overlay_updated`` after a new overlay; ``reconstruction_finished(result)`` once a reconstruction's program
    is in the editor."""

    scene_updated = Signal()
    run_finished = Signal(object)
    overlay_updated = Signal()
    reconstruction_finished = Signal(object)

    def __init__(self, executor_factory: Callable[[], Any] | None = None, store: RecoveryStore | None = None) -> None:
        super().__init__()
        self.collector = MainThreadCollector(self)
        self.settings = files.settings()
        self.store = store or RecoveryStore()
        self.session = Session(palette=part_color)
        self.signatures = completion.api_signatures()
        self.blender_version: str | None = None
        debounce = int(self.settings.value("run/debounce_ms", 200))
        self.runner = Runner(executor_factory, debounce_ms=debounce, parent=self)
        self.runner.auto = self.settings.value("run/auto", "true") in (True, "true")
        self.views = ViewPair(self.session, self.settings, self)
        self.point_view, self.part_view = self.views.point_view, self.views.part_view
        self.parts_panel = PartsPanel(families=FAMILIES)
        self.customizer = CustomizerPanel()
        self.editor = CodeEditor(signatures=self.signatures)
        self.edits = EditController(self.session, self.editor, self.runner, self.customizer, self.parts_panel,
                                    self.part_view, self.signatures, self)
        self.files = FileController(self, self.session, self.editor, self.store, self.settings, self.runner,
                                    self.views)
        self.overlay = OverlayController(self.session, self.part_view, self.parts_panel, self.views.show_points,
                                         self)
        self.reconstructor = ReconstructController(self, self.session, self.settings, self.editor,
                                                   self.parts_panel, self.views, self.runner, self.files.maybe_save)
        self._build_widgets()
        self._build_actions()
        self._connect()
        self._restore_layout()
        self._update_title()

    # the document and the window's actions, as main, the tests and the benchmarks use them
    parts = property(lambda self: self.session.parts)
    hidden = property(lambda self: self.session.hidden)
    colors = property(lambda self: self.session.colors)
    chamfer = property(lambda self: self.session.chamfer)
    last_result = property(lambda self: self.session.last_result)
    blocks = property(lambda self: self.session.blocks)
    script_path = property(lambda self: self.session.script_path)
    points_path = property(lambda self: self.session.points_path)
    overlay_action = property(lambda self: self.overlay.action)
    outline = property(lambda self: self.edits.outline)
    recent_scripts = property(lambda self: self.files.recent_scripts)
    recent_points = property(lambda self: self.files.recent_points)
    safe_mode = property(lambda self: self.edits.safe_mode)

    def run_now(self) -> None:
        self.edits.run_now()

    def load_script_text(self, text: str, path: Path | None) -> None:
        self.files.load_script_text(text, path)

    def open_script(self, path: str | Path | None = None, run: bool = True) -> bool:
        return self.files.open_script(path, run)

    def open_points(self, path: str | Path | None = None) -> bool:
        return self.files.open_points(path)

    def is_modified(self) -> bool:
        return self.files.is_modified()

    def reconstruct(self) -> bool:
        return self.reconstructor.reconstruct()

    # construction
    def _build_widgets(self) -> None:
        side = QSplitter(Qt.Orientation.Vertical)
        side.addWidget(_titled("Parts", self.parts_panel))
        side.addWidget(_titled("Parameters", self.customizer))
        side.addWidget(_titled("Reconstruct", self.reconstructor.panel))
        side.setSizes([380, 280, 200])
        self.side_splitter = side
        self.empty_state = self._build_empty_state()
        self.part_stack = QStackedWidget()
        self.part_stack.addWidget(self.part_view)
        self.part_stack.addWidget(self.empty_state)
        self.find_bar = FindBar(self.editor)
        code = QWidget()
        layout = QVBoxLayout(code)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.editor, 1)
        layout.addWidget(self.find_bar)
        self.splitter = QSplitter(Qt.Orientation.Horizontal)
        self.splitter.addWidget(side)
        for title, view in (("Input points", self.point_view), ("Parts from code", self.part_stack)):
            self.splitter.addWidget(own_window(_titled(title, view)))
        self.splitter.addWidget(_titled("Code", code, self.edits.outline))
        self._default_split = True  # until a saved layout is restored: applied at the first show
        self.setCentralWidget(self.splitter)
        self.status_message = QLabel()
        self.status_time = QLabel()
        self.status_parts = QLabel()
        self.status_triangles = QLabel()
        self.job_status = JobStatus()
        self.job_status.watch(self.runner.jobs, skip=("run",))
        self.job_status.watch(self.overlay.jobs)
        self.job_status.watch(self.reconstructor.jobs)
        bar = self.statusBar()
        bar.addWidget(self.status_message, 1)
        bar.addPermanentWidget(self.job_status)
        for label in (self.status_time, self.status_parts, self.status_triangles):
            label.setMinimumWidth(90)
            bar.addPermanentWidget(label)
        self.setAcceptDrops(True)
        self.resize(1600, 900)

    def _build_empty_state(self) -> QWidget:
        page = QWidget()
        # it must not widen the 3D pane beyond the code pane's share
        page.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Ignored)
        layout = QVBoxLayout(page)
        layout.addStretch(1)
        self.empty_text = QLabel(EMPTY_TEXT)
        self.empty_text.setWordWrap(True)
        self.empty_text.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.reconstruct_button = QPushButton("Reconstruct  (Ctrl+R)")
        self.reconstruct_button.setMinimumHeight(48)
        self.reconstruct_button.setStyleSheet("font-size: 15px; font-weight: bold; padding: 8px 18px;")
        self.reconstruct_button.clicked.connect(lambda: self.reconstructor.reconstruct())
        self.empty_progress = QProgressBar()  # while a reconstruction runs, in place of the button
        self.empty_progress.setVisible(False)
        layout.addWidget(self.empty_text)
        layout.addWidget(self.reconstruct_button, 0, Qt.AlignmentFlag.AlignCenter)
        layout.addWidget(self.empty_progress)
        layout.addStretch(2)
        return page

    def _action(self, text: str, slot: Callable[..., Any], shortcut: QKeySequence | str | None = None,
                checked: bool | None = None) -> QAction:
        action = QAction(text, self, checkable=checked is not None, checked=bool(checked))
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
        if checked is None:
            action.triggered.connect(lambda _=False: slot())
        else:
            action.toggled.connect(slot)
        return action

    def _build_actions(self) -> None:
        bar = self.menuBar()
        file_menu = bar.addMenu("&File")
        self.files.fill_menu(file_menu)
        file_menu.addSeparator()
        file_menu.addAction(self._action("&Quit", self.close, QKeySequence.StandardKey.Quit))
        bar.addMenu("&Edit").addActions(self.editor.edit_actions(self, self.find_bar))
        run = bar.addMenu("&Run")
        self.run_action = self._action("&Run now", self.edits.run_now, "F5")
        self.auto_action = self._action("&Auto-run on edit", self.edits.set_auto, checked=self.runner.auto)
        run.addActions([self.run_action, self.auto_action, self._action("&Debounce delay…", self._ask_debounce)])
        run.addSeparator()
        run.addActions([self.reconstructor.action,
                        self._action("&Cancel background work", self.job_status.cancel, "Ctrl+.")])
        view = bar.addMenu("&View")
        self.link_action, self.segmentation_action, reset = self.views.actions()
        view.addActions([self.link_action, self.overlay.action, self.segmentation_action, self.overlay.align_action,
                         self.overlay.unalign_action, reset])
        view.addSeparator()
        view.addActions(self.editor.view_actions(self))
        self.editor.wrap_action.setChecked(self.settings.value("view/wrap", "false") in (True, "true"))
        help_menu.fill_menu(bar.addMenu("&Help"), bar, self._show_help, self.about)
        tools = self.addToolBar("Main")
        tools.setObjectName("main-toolbar")
        tools.addActions([self.files.open_points_action, self.reconstructor.action, self.run_action,
                          self.overlay.action])

    def _connect(self) -> None:
        self.editor.files_dropped.connect(self.files.open_files)
        self.runner.result_ready.connect(self._on_result)
        self.runner.run_failed.connect(lambda text: self.message(
            f"The executor failed: {text}. The worker will be restarted on the next run."))
        self.parts_panel.visibility_changed.connect(self._on_visibility)
        self.parts_panel.color_changed.connect(self._on_color)
        for source in (self.edits, self.files, self.overlay, self.reconstructor, self.views):
            source.message.connect(self.message)
        self.edits.title_changed.connect(self._update_title)
        self.edits.blocks_changed.connect(lambda: self._list_parts(render=True))
        self.files.title_changed.connect(self._update_title)
        self.files.script_loaded.connect(self.edits.refresh_outline)
        self.files.points_loaded.connect(self._on_points_loaded)
        self.files.run_requested.connect(self.edits.run_now)
        self.files.opened.connect(self._update_empty_state)
        self.overlay.updated.connect(self.overlay_updated)
        self.reconstructor.finished.connect(self._on_reconstructed)
        self.reconstructor.failed.connect(lambda text: dialogs.tell(self, "error", "Reconstruction failed", text))
        self.reconstructor.started.connect(self._update_empty_state)
        self.reconstructor.jobs.progressed.connect(self._show_reconstruct_progress)
        self.reconstructor.jobs.finished.connect(lambda job: job.name == "Reconstruct" and self._update_empty_state())
        self.reconstructor.panel.up.currentIndexChanged.connect(lambda *_: self._on_up_changed())

    # layout persistence
    def _restore_layout(self) -> None:
        for key, restore in (("window/geometry", self.restoreGeometry), ("window/splitter", self.splitter.restoreState),
                             ("window/side", self.side_splitter.restoreState)):
            value = self.settings.value(key)
            if isinstance(value, QByteArray) and restore(value) and key == "window/splitter":
                self._default_split = False

    def showEvent(self, event) -> None:  # noqa: N802 (Qt override)
        super().showEvent(event)
        if self._default_split:
            self._default_split = False
            QTimer.singleShot(0, self._split_default)

    def _split_default(self) -> None:
        """Half the width for the code; the side panel its share (at least what it needs); the views the rest."""
        total = self.splitter.width() - self.splitter.handleWidth() * 3
        code = total - total // 2
        side = max(int(total * SPLITTER_SHARES[0]), self.side_splitter.minimumSizeHint().width())
        view = max(0, (total - code - side) // 2)
        self.splitter.setSizes([side, view, total - code - side - view, code])

    def _save_layout(self) -> None:
        for key, value in (("window/geometry", self.saveGeometry()), ("window/splitter", self.splitter.saveState()),
                           ("window/side", self.side_splitter.saveState()),
                           ("run/auto", "true" if self.runner.auto else "false"),
                           ("run/debounce_ms", self.runner.debounce_ms),
                           ("view/link", "true" if self.link_action.isChecked() else "false"),
                           ("view/wrap", "true" if self.editor.wrap_action.isChecked() else "false")):
            self.settings.setValue(key, value)
        self.settings.sync()

    # start-up
    def start(self, script: Path | None = None, points: Path | None = None, demo: bool = False,
              reconstruct: bool = False) -> None:
        """Offer crash recovery, then open ``script``/``points`` (or the bundled demo) and run; points without a
        script show the empty state (and start reconstructing when ``reconstruct``)."""
        if demo:
            from app.demo import DEMO_POINTS, DEMO_SCRIPT

            script, points = DEMO_SCRIPT, DEMO_POINTS
        recovered = self.files.recover(APP_NAME)
        if recovered is not None:
            self.edits.safe_mode = True  # a recovered script does not run until F5
            if recovered.points_path is not None and (demo or points is None):  # the input it was made for
                points = recovered.points_path
            if points is not None:
                self.open_points(points)
            self._update_empty_state()
            self.message("Recovered the autosaved script. Safe start: press F5 to run it.")
            return
        if demo:
            self.load_script_text(script.read_text(encoding="utf-8"), None)
            self.session.untitled = f"{script.name} (demo)"  # not saved anywhere yet: Save asks where
            self._update_title()
            self.message("Demo: a dining chair written with shape_api; edit the code to change it.")
        elif script is not None:
            self.open_script(script, run=False)
        elif points is None:
            self.load_script_text(NEW_SCRIPT, None)
        else:
            self.load_script_text("", None)  # points without a program: the empty state, no placeholder cube
        if points is not None:
            self.open_points(points)
        if self.editor.text().strip():
            self.run_now()
        self._update_empty_state()
        if reconstruct:
            self.reconstruct()

    # messages
    def message(self, text: str) -> None:
        self.status_message.setText(text)
        self.status_message.setToolTip("")

    def _update_title(self) -> None:
        self.setWindowTitle(self.files.title(APP_NAME))

    def _show_help(self, title: str, html: str) -> None:
        dialogs.tell(self, "info", title, html)

    def about(self) -> None:
        """Help ▸ About, with Blender's version asked from the executor's worker (never by importing bpy)."""
        def show(value: Any, error: BaseException | None) -> None:
            if error is None:
                self.blender_version = value
            self._show_help(f"About {APP_NAME}", help_menu.about_html(APP_NAME, self.blender_version))

        if self.blender_version is None:
            self.runner.call(lambda ex: ex.stats().get("blender"), show, name="Asking Blender its version")
        else:
            show(self.blender_version, None)

    def _update_empty_state(self) -> None:
        """Points without a program: the Reconstruct button, or, while a reconstruction runs, its progress."""
        empty = self.session.points is not None and not self.editor.text().strip()
        self.part_stack.setCurrentWidget(self.empty_state if empty else self.part_view)
        running = self.reconstructor.running
        self.reconstruct_button.setVisible(not running)
        self.empty_progress.setVisible(running)
        if running:
            self._show_reconstruct_progress()
        else:
            self.empty_text.setText(EMPTY_TEXT)

    def _show_reconstruct_progress(self, *_: Any) -> None:
        if not self.reconstructor.running:
            return
        state = self.session.reconstruction
        self.empty_text.setText(f"<h3>Reconstructing…</h3><p>{state.status()}</p><p>Solved parts appear in the "
                                "part list as they come; <b>Cancel</b> in the status bar keeps the best program so "
                                "far.</p>")
        known = 0.0 <= state.fraction <= 1.0 and state.fraction > 0.0
        self.empty_progress.setRange(0, 100 if known else 0)  # 0..0: busy, no fraction yet
        if known:
            self.empty_progress.setValue(int(100 * state.fraction))

    def _ask_debounce(self) -> None:
        value, ok = QInputDialog.getInt(self, "Debounce", "Run this many ms after the last edit:",
                                        self.runner.debounce_ms, 0, 5000, 50)
        if ok:
            self.runner.debounce_ms = value

    # results
    def _on_result(self, result: Any, script: str) -> None:
        # The part blocks are not parsed here: a parse still pending runs a moment later (blocks_changed), off the
        # path from an edit to its pixels; a number edit leaves the blocks as they are. The new frame goes to the
        # display before any other widget changes: a frame is composed with whatever else waits to be painted.
        if self.session.take_result(result, script):
            self._show_parts()
            self.editor.clear_error()
            tris = sum(len(p.faces) for p in result.parts.values())
            self.status_parts.setText(f"{len(result.parts)} part{'' if len(result.parts) == 1 else 's'}")
            self.status_triangles.setText(f"{tris:,} triangles")
            self.message(f"Ran OK ({result.mode} run). {self.reconstructor.take_notice()}".rstrip())
        else:
            summary, text = error_status(result)
            self.editor.show_error(result.error.line, text)
            self.message(summary)
            self.status_message.setToolTip(text)
        self.status_time.setText(f"{result.seconds * 1000:.0f} ms")
        self.run_finished.emit(result)

    def _show_parts(self) -> None:
        session = self.session
        if session.parts:
            self.part_stack.setCurrentWidget(self.part_view)
        self.views.show_parts(session.meshes(), session.colors, session.hidden)
        self.part_view.highlight(session.parts_at_line(self.editor.current_line())[1], render=False)
        self.part_view.render_quick()
        self._list_parts()
        if self.overlay.enabled:
            self.overlay.refresh()
        self.views.refresh_segmentation()
        self.scene_updated.emit()

    def _list_parts(self, render: bool = False) -> None:
        """The part list in code order with the reconstruction's columns, and the parts of the caret's block
        outlined."""
        session = self.session
        self.parts_panel.set_parts(session.code_order(list(session.parts)), session.colors, session.hidden)
        self.reconstructor.show_fit_columns()
        self.edits.highlight_line(self.editor.current_line(), render=render)

    def _on_reconstructed(self, result: Any) -> None:
        """The program is in the editor: show its outline and run it."""
        self.edits.refresh_outline()
        self.part_stack.setCurrentWidget(self.part_view)
        self.run_now()
        self.reconstruction_finished.emit(result)

    # points and parts
    def _on_points_loaded(self) -> None:
        """New input points: take the up axis they suggest, show and frame them, refresh the overlay."""
        session = self.session
        suggestion = suggest_up(session.points, session.normals, session.points_path)
        panel = self.reconstructor.panel
        panel.up.blockSignals(True)
        panel.suggest_up(suggestion)
        panel.up.blockSignals(False)
        self.views.set_up(suggestion.axis, f"up: {suggestion.label} (suggested, {suggestion.confidence:.0%} sure: "
                          f"{suggestion.evidence[0]})")
        if self.overlay.enabled:
            self.overlay.refresh()

    def _on_up_changed(self) -> None:
        axis = self.reconstructor.panel.options().up
        self.views.set_up(axis, f"up: {axis_label(axis)}")

    def _on_visibility(self, name: str, visible: bool) -> None:
        (self.session.hidden.discard if visible else self.session.hidden.add)(name)
        self.part_view.set_visible(name, visible)

    def _on_color(self, name: str, rgb: tuple) -> None:
        self.session.colors[name] = rgb
        self.part_view.set_color(name, rgb)
        self.views.refresh_segmentation()

    # drag and drop
    def dragEnterEvent(self, event) -> None:  # noqa: N802 (Qt override)
        if event.mimeData().hasUrls():
            event.acceptProposedAction()

    def dropEvent(self, event) -> None:  # noqa: N802
        paths = [u.toLocalFile() for u in event.mimeData().urls() if u.isLocalFile()]
        if paths:
            event.acceptProposedAction()
            self.files.open_files(paths)

    # shutdown
    def keep_for_recovery(self) -> None:
        """Write the unsaved script (with its input) to the recovery store now, and leave the session lock: the
        next start offers it back. What a signal's exit does instead of the unsaved-changes question."""
        self.files.autosave()

    def closeEvent(self, event) -> None:  # noqa: N802
        if not self.files.maybe_save():
            event.ignore()
            return
        self._save_layout()
        self.files.close()
        self.reconstructor.close()
        self.overlay.close()
        self.runner.close()
        self.store.end_session()
        self.views.close()
        self.collector.stop()
        event.accept()
