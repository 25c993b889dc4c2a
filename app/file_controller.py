"""The File menu and what it does: new/open/save scripts (with the unsaved-changes question), open points or
meshes, recent files, autosave to the recovery store and the crash-recovery offer, export of the meshes (never
replacing a file without asking) and screenshots. Dialogs go through :mod:`app.dialogs`."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QObject, QSettings, QTimer, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QMenu, QWidget

from app import dialogs, files
from app.editor import CodeEditor
from app.export_dialog import ExportDialog, ExportOptions, export_job, program_up_of, remembered_folder
from app.recovery import Recovered, RecoveryStore
from app.runner import Runner
from app.session import NEW_SCRIPT, Session
from app.views import ViewPair
from shape_api import atomic

AUTOSAVE_MS = 3000


class FileController(QObject):
    """``message(text)`` for the status bar; ``script_loaded`` once a script's text is in the editor (and the
    session); ``points_loaded`` once a cloud is in the session; ``run_requested`` when an opened script should run;
    ``opened`` after a script or points were opened (the empty state may change); ``title_changed``."""

    message = Signal(str)
    script_loaded = Signal()
    points_loaded = Signal()
    run_requested = Signal()
    opened = Signal()
    title_changed = Signal()

    def __init__(self, host: QWidget, session: Session, editor: CodeEditor, store: RecoveryStore,
                 settings: QSettings, runner: Runner, views: ViewPair) -> None:
        super().__init__(host)
        self.host, self.session, self.editor, self.store, self.runner, self.views = (host, session, editor, store,
                                                                                     runner, views)
        self.recent_scripts = files.RecentFiles(settings, "scripts")
        self.recent_points = files.RecentFiles(settings, "points")
        self._autosave_timer = QTimer(self, interval=AUTOSAVE_MS)
        self._autosave_timer.timeout.connect(lambda: self.autosave(background=True))
        self._autosave_timer.start()
        # After each run, once its frame is on the display: a write (and its fsyncs) beside the run took the GIL and a
        # core from the edit's path (1-2 ms of the armchair's 26-30 ms), and the timer catches a run that never ends.
        runner.jobs.finished.connect(lambda job: job.name == "run" and self.autosave(background=True))
        self.open_points_action = self._action("Open &points or mesh…", self.open_points, "Ctrl+Shift+O")

    def _action(self, text: str, slot: Callable[[], object], shortcut: QKeySequence | str | None = None) -> QAction:
        action = QAction(text, self)
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
        action.triggered.connect(lambda _=False: slot())
        return action

    def fill_menu(self, menu: QMenu) -> None:
        """The File menu's entries (Quit is the window's)."""
        menu.addAction(self._action("&New script", self.new_script, QKeySequence.StandardKey.New))
        menu.addAction(self._action("&Open script…", self.open_script, QKeySequence.StandardKey.Open))
        menu.addAction(self.open_points_action)
        self.recent_scripts_menu = menu.addMenu("Recent scripts")
        self.recent_points_menu = menu.addMenu("Recent point clouds")
        menu.aboutToShow.connect(self._fill_recent_menus)
        menu.addSeparator()
        menu.addAction(self._action("&Save", self.save_script, QKeySequence.StandardKey.Save))
        menu.addAction(self._action("Save &as…", self.save_script_as, QKeySequence.StandardKey.SaveAs))
        menu.addSeparator()
        menu.addAction(self._action("&Export meshes…", self.export_dialog, "Ctrl+E"))
        menu.addAction(self._action("Screens&hot of the 3D view…", self.screenshot_dialog, "Ctrl+Shift+P"))

    # state
    def is_modified(self) -> bool:
        return self.session.dirty or self.editor.is_modified()

    def title(self, app_name: str) -> str:
        return self.session.title(self.is_modified(), app_name)

    # scripts
    def load_script_text(self, text: str, path: Path | None) -> None:
        """Put ``text`` in the editor as the document's script (not run, not undoable)."""
        self.editor.set_text(text)
        self.session.load(text, path)
        self.views.frame_parts = True  # another object: frame its first meshes
        self.script_loaded.emit()
        self.title_changed.emit()

    def maybe_save(self) -> bool:
        """Ask about unsaved changes; False when the user cancels."""
        if not self.is_modified():
            return True
        answer = dialogs.ask(self.host, "question", "Unsaved changes",
                             f"Save the changes to {self.session.script_path or 'the untitled script'}?",
                             ("save", "discard", "cancel"))
        if answer == "save":
            return self.save_script()
        return answer == "discard"

    def new_script(self) -> None:
        if self.maybe_save():
            self.load_script_text(NEW_SCRIPT, None)
            self.run_requested.emit()
            self.opened.emit()

    def _chosen_path(self, path: str | Path | None, title: str, file_filter: str) -> Path | None:
        """``path``, or the file the user picks in an open dialog (None when they cancel)."""
        if path is None:
            path = dialogs.choose_file(self.host, "open", title, self.last_dir(), file_filter)
        return Path(path) if path else None

    def open_script(self, path: str | Path | None = None, run: bool = True) -> bool:
        if not self.maybe_save():
            return False
        path = self._chosen_path(path, "Open script", files.SCRIPT_FILTER)
        if path is None:
            return False
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            dialogs.tell(self.host, "error", "Cannot open script", f"{path}: {exc}")
            return False
        self.load_script_text(text, path)
        self.recent_scripts.add(path)
        self.message.emit(f"Opened {path}")
        if run:
            self.run_requested.emit()
        self.opened.emit()
        return True

    def save_script(self) -> bool:
        path = self.session.script_path
        if path is None:
            return self.save_script_as()
        try:
            atomic.write_text(path, self.editor.text())
        except OSError as exc:
            dialogs.tell(self.host, "error", "Cannot save script", f"{path}: {exc}")
            return False
        self.editor.setSavePoint()
        self.session.dirty = False
        self.recent_scripts.add(path)
        self.title_changed.emit()
        self.message.emit(f"Saved {path}")
        return True

    def save_script_as(self) -> bool:
        path = dialogs.choose_file(self.host, "save", "Save script", str(self.session.script_path or self.last_dir()),
                                   files.SCRIPT_FILTER)
        if not path:
            return False
        self.session.script_path = Path(path)
        return self.save_script()

    def recover(self, app_name: str) -> Recovered | None:
        """Start the session's lock; when the last session did not shut down cleanly, offer its autosaved script
        and load it (not run, marked unsaved) if taken; returns it then (its ``points_path`` is the input the
        script was made for, for the caller to open)."""
        recovered = self.store.pending_recovery()
        self.store.begin_session()
        if recovered is None:
            return None
        when = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(recovered.saved_at))
        answer = dialogs.ask(self.host, "question", "Recover unsaved script",
                             f"{app_name} did not shut down cleanly. Recover the script autosaved at {when}"
                             + (f" (from {recovered.script_path})" if recovered.script_path else "")
                             + (f" with its input {recovered.points_path}" if recovered.points_path else "") + "?\n\n"
                             "It will not run until you press F5.", ("yes", "no"))
        if answer != "yes":
            self.store.discard()
            return None
        self.load_script_text(recovered.text, recovered.script_path)
        self.session.dirty = True
        self.title_changed.emit()
        return recovered

    def autosave(self, background: bool = False) -> None:
        """Keep unsaved edits in the recovery file; with none, drop it so a crash offers nothing stale.
        ``background``: the file is written on another thread (the GUI does not wait for the disk's fsyncs)."""
        session = self.session
        if not self.is_modified():
            self.store.discard()
        elif background:
            self.store.save_soon(self.editor.text(), session.script_path, session.points_path,
                                 on_error=lambda exc: self.message.emit(f"Autosave failed: {exc}"))  # from the
            # writing thread: queued to the GUI's
        else:
            self.store.save(self.editor.text(), session.script_path, session.points_path)

    # points
    def open_points(self, path: str | Path | None = None) -> bool:
        from inference.loading import load_input
        from inference.pointcloud import PointCloudError

        path = self._chosen_path(path, "Open point cloud or mesh", files.POINT_FILTER)
        if path is None:
            return False
        try:
            cloud = load_input(path)
        except (PointCloudError, OSError, ValueError) as exc:
            text = str(exc) if str(path) in str(exc) else f"{path}: {exc}"
            dialogs.tell(self.host, "error", "Cannot open point cloud", text)
            return False
        self.session.set_points(cloud.points, path, cloud.normals, cloud.part_ids)
        self.session.reconstruction = type(self.session.reconstruction)()
        self.recent_points.add(path)
        self.message.emit(f"Loaded {len(cloud.points):,} points from {path.name}")
        self.points_loaded.emit()
        self.opened.emit()
        return True

    def open_files(self, paths: list[str]) -> None:
        """Open dropped files: ``.py`` as the script, anything else as points."""
        for path in paths:
            if files.is_script(path):
                self.open_script(path)
            else:
                self.open_points(path)

    # folders
    def last_dir(self) -> str:
        """Folder of the newest recent file, never the bundled demo's (it lives inside the installed package)."""
        from app.demo import DEMO_DIR

        for recent in (self.recent_scripts.paths(), self.recent_points.paths()):
            folders = [Path(p).parent for p in recent if Path(p).parent.resolve() != DEMO_DIR]
            if folders:
                return str(folders[0])
        return str(Path.cwd() if Path.cwd().resolve() != DEMO_DIR else Path.home())

    def _fill_recent_menus(self) -> None:
        for menu, recent, opener in ((self.recent_scripts_menu, self.recent_scripts, self.open_script),
                                     (self.recent_points_menu, self.recent_points, self.open_points)):
            menu.clear()
            for path in recent.paths():
                menu.addAction(path, lambda p=path, o=opener: o(p))
            menu.setEnabled(bool(recent.paths()))

    # export / screenshot
    def _may_write(self, options: ExportOptions) -> bool:
        """Ask before replacing files; an input of this session is named as such."""
        path = options.path
        if options.merged or options.format == "blend":
            existing = [path] if path.exists() else []
        else:
            existing = sorted(path.parent.glob(f"{path.stem}_*{path.suffix}"))
        if not existing:
            return True
        inputs = [p for p in existing if p.resolve() in self.session.inputs()]
        if inputs:
            kind = "script" if files.is_script(inputs[0]) else "points"
            what = f"{inputs[0]} is an input of this session (the {kind} you opened). Replace it?"
        elif len(existing) == 1:
            what = f"{existing[0]} already exists. Replace it?"
        else:
            what = (f"{len(existing)} files already exist in {existing[0].parent}: {existing[0].name}, "
                    f"{existing[1].name}{', …' if len(existing) > 2 else ''}. Replace them?")
        return dialogs.ask(self.host, "warning", "Replace files?", what, ("yes", "no")) == "yes"

    def export(self, options: ExportOptions, done: Callable[[list[Path] | None, str | None], None] | None = None
               ) -> None:
        """Export in the worker thread (progress in the status bar); never replaces a file without asking;
        ``done(paths, error)`` afterwards (``error`` "cancelled" when the user kept the existing files)."""
        if not self.session.parts:
            dialogs.tell(self.host, "warning", "Nothing to export", "There are no part meshes yet.")
            return
        try:
            job = export_job(options, self.session.parts, self.session.hidden,
                             program_up_of(self.session.good_script))
        except ValueError as exc:
            dialogs.tell(self.host, "error", "Cannot export", str(exc))
            return
        if not self._may_write(options):
            self.message.emit(f"Export cancelled: {options.path.name} was left as it is.")
            if done is not None:
                done(None, "cancelled")
            return

        def finished(paths: list[Path] | None, error: BaseException | None) -> None:
            if error is not None:
                dialogs.tell(self.host, "error", "Export failed", f"{options.path}: {error}")
            else:
                self.message.emit(f"Exported {len(paths)} file(s): " + ", ".join(p.name for p in paths[:4]))
            if done is not None:
                done(paths, None if error is None else str(error))

        self.runner.call(job, finished, name=f"Exporting {options.path.name}")

    def export_dialog(self) -> None:
        try:
            program_up = program_up_of(self.session.good_script)
        except ValueError as exc:
            dialogs.tell(self.host, "error", "Cannot export", str(exc))
            return
        default = self.session.export_default(remembered_folder() or Path(self.last_dir()))
        dialog = ExportDialog(self.host, default, program_up)
        if dialog.exec():
            self.export(dialog.options())

    def screenshot(self, path: str | Path, view: str = "parts") -> Path:
        target = self.views.part_view if view == "parts" else self.views.point_view
        target.save_png(str(path))
        self.message.emit(f"Saved screenshot {path}")
        return Path(path)

    def screenshot_dialog(self) -> None:
        path = dialogs.choose_file(self.host, "save", "Save screenshot", str(Path(self.last_dir()) / "view.png"),
                                   "PNG image (*.png)")
        if path:
            self.screenshot(path)

    def close(self) -> None:
        self._autosave_timer.stop()
