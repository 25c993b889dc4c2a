"""Reconstruction in the studio: runs ``inference.reconstruct`` on the session's points in a background job
(progress, cancel keeping the best verified program), lists parts as they are solved, puts the program in the
editor as one undo step, and fits single parts again (Refit, Alternatives…, Fit as) replacing only their block.

The engine talks to its own Blender workers through the executor; nothing here imports bpy.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from PySide6.QtCore import QObject, QSettings, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QWidget

from app import alternatives, code_blocks, dialogs
from app.editor import CodeEditor
from app.parts_panel import PartsPanel
from app.reconstruct_panel import ReconstructPanel
from app.runner import Runner
from app.session import Session
from app.views import ViewPair
from app.workers import Job, JobThread
from inference.assembly import AssemblyError, rename_part
from inference.up_axis import axis_label
from shape_api.program import HEADER, name_stem, script_body

REFIT_FACTOR = 4.0  # Refit gives a part this many times its share of the budget


class ReconstructController(QObject):
    """Runs reconstructions and part fits (``action`` and :meth:`reconstruct` guard unsaved edits first).

    ``started`` once a reconstruction job is queued; ``part_solved(part)`` as parts arrive; ``finished(result)``
    once the Reconstruction's program (also after a cancel: the best verified program so far) is in the editor and
    the session; ``failed(message)``; ``candidates_ready(part_name, candidates, mode)`` after a part fit (``refit``
    or ``fit_as``); ``message(text)``."""

    started = Signal()
    part_solved = Signal(object)
    finished = Signal(object)
    failed = Signal(str)
    candidates_ready = Signal(str, object, str)
    message = Signal(str)

    def __init__(self, host: QWidget, session: Session, settings: QSettings, editor: CodeEditor,
                 parts_panel: PartsPanel, views: ViewPair, runner: Runner, maybe_save: Callable[[], bool]) -> None:
        super().__init__(host)
        self.host, self.session, self.editor, self.parts_panel = host, session, editor, parts_panel
        self.views, self.runner, self._maybe_save = views, runner, maybe_save
        self.jobs = JobThread("reconstruct", self)
        self.panel = ReconstructPanel(settings)
        self.action = QAction("Reconstruct from &points", self)
        self.action.setShortcut(QKeySequence("Ctrl+R"))
        self.action.setToolTip("Turn the input points into a part-by-part program (Ctrl+R)")
        self.action.triggered.connect(lambda _=False: self.reconstruct())
        self.job: Job | None = None
        self.notice = ""  # what the last part fit did, for the status line of the run it starts (take_notice)
        self.part_solved.connect(self._on_part_solved)
        self.candidates_ready.connect(self.use_candidates)
        parts_panel.refit_requested.connect(lambda name: self.fit(name, budget_factor=REFIT_FACTOR))
        parts_panel.alternatives_requested.connect(self.show_alternatives)
        parts_panel.fit_as_requested.connect(lambda name, family: self.fit(name, family))

    @property
    def running(self) -> bool:
        return self.job is not None

    # whole object
    def reconstruct(self) -> bool:
        """Run ▸ Reconstruct from points: asks about unsaved edits first (the program replaces the script)."""
        if self.running:
            self.message.emit("A reconstruction is already running (Cancel it in the status bar).")
            return False
        if self.editor.text().strip() and not self._maybe_save():
            return False
        if not self.start():
            return False
        self.parts_panel.set_parts([], {}, set())
        self.views.refresh_segmentation()
        return True

    def start(self) -> bool:
        """Reconstruct the session's points in the background; False when it cannot start."""
        points = self.session.points
        if points is None:
            self.message.emit("Open a point cloud or mesh first (File ▸ Open points or mesh…).")
            return False
        if self.running:
            self.message.emit("A reconstruction is already running.")
            return False
        options = self.panel.options()
        normals, part_ids = self.session.normals, self.session.part_ids
        self.session.reconstruction.begin()

        def work(job: Job) -> Any:
            def progress(stage: str, fraction: float, message: str, part: Any = None) -> None:
                job.report(stage, fraction, message, part)

            job.report("loading the engine", 0.0, "")
            from inference.reconstruct import reconstruct  # imported here, off the GUI thread (seconds under load)

            return reconstruct(points, normals, up=options.up, budget_s=options.budget_s, method=options.method,
                               normalized=options.normalized, progress=progress, cancel=job.cancelled,
                               part_ids=part_ids)

        self.job = self.jobs.submit(work, self._done, self._progress, name="Reconstruct")
        self.started.emit()
        self.message.emit(f"Reconstructing {len(points):,} points (up {axis_label(options.up)}, "
                          f"{options.budget_s:.0f} s budget, {options.method})…")
        return True

    def cancel(self) -> None:
        if self.job is not None:
            self.job.cancel()

    def _progress(self, job: Job, stage: str, fraction: float, message: str, part: Any) -> None:
        state = self.session.reconstruction
        known = len(state.solved)
        state.progress(stage, fraction, part)
        if len(state.solved) > known:
            self.part_solved.emit(part)

    def _on_part_solved(self, part: Any) -> None:
        """A part arrived: list it (family, CD) and colour its points in the segmentation view."""
        session = self.session
        session.color_part(part.name)
        solved = session.reconstruction.solved
        self.parts_panel.set_parts([p.name for p in solved], session.colors, set())
        self.parts_panel.set_families({p.name: p.family for p in solved})
        self.parts_panel.set_chamfer({p.name: p.cd for p in solved})
        self.views.refresh_segmentation()
        self.message.emit(f"Reconstructing: {session.reconstruction.status()}")

    def _done(self, result: Any, error: BaseException | None) -> None:
        cancelled = self.job is not None and self.job.cancelled.is_set()
        self.job = None
        self.session.reconstruction.finish(result)
        if error is not None:
            self.failed.emit(f"{type(error).__name__}: {error}" if not isinstance(error, ValueError)
                             else str(error))
            return
        self.message.emit(("Cancelled: kept the best verified program so far" if cancelled else "Reconstructed")
                          + f" — {len(result.parts)} parts, CD {result.cd:.3g}, {result.seconds:.1f} s.")
        # The program goes into the editor as one undo step; the window runs it.
        self.editor.replace_range(0, self.editor.length(), result.code)
        self.session.parse(result.code)
        self.views.frame_parts = True
        self.finished.emit(result)

    def show_fit_columns(self) -> None:
        """Family and (before any overlay) CD per part from the reconstruction, and whether parts can be refit."""
        state = self.session.reconstruction
        fitted = {n: state.fit_of(n) for n in self.parts_panel.names}
        fitted = {n: fit for n, fit in fitted.items() if fit is not None}
        self.parts_panel.set_families({n: family for n, (family, _cd) in fitted.items()})
        if not self.session.chamfer:
            self.parts_panel.set_chamfer({n: cd for n, (_family, cd) in fitted.items()})
        self.parts_panel.fit_enabled = bool(fitted)

    # one part
    def fit(self, part_name: str, family: str | None = None, budget_factor: float = 1.0) -> bool:
        """Fit ``part_name``'s points again (optionally forcing ``family``); ``candidates_ready`` follows."""
        from inference.reconstruct import fit_part

        points = self.session.points
        part = self.session.reconstruction.part(part_name)
        if points is None or part is None:
            self.message.emit(f"{part_name} has no points assigned by a reconstruction to fit again.")
            return False
        mine = points[np.asarray(part.point_indices, dtype=np.int64)]
        normals = None if self.session.normals is None else self.session.normals[part.point_indices]
        options = self.panel.options()
        count = max(1, len(self.session.reconstruction.result.parts) if self.session.reconstruction.result else 1)
        budget = max(1.0, options.budget_s / count) * budget_factor

        def work(job: Job) -> Any:
            return fit_part(mine, normals, family=family, budget_s=budget, method=options.method,
                            cancel=job.cancelled)

        what = f"Fit {part_name} as {family}" if family else f"Refit {part_name}"
        mode = "fit_as" if family else "refit"
        self.jobs.submit(work, lambda value, error: self._fitted(part_name, mode, value, error), name=what)
        return True

    def _fitted(self, part_name: str, mode: str, candidates: Any, error: BaseException | None) -> None:
        if error is not None:
            self.message.emit(f"Fitting {part_name} failed: {error}")
            return
        if not candidates:
            self.message.emit(f"No candidate fits {part_name}.")
            return
        self.candidates_ready.emit(part_name, list(candidates), mode)

    def show_alternatives(self, name: str) -> None:
        """Part ▸ Alternatives…: the engine's candidates for ``name`` with thumbnails; the chosen one replaces
        only that part's block (one undo step)."""
        part = self.session.reconstruction.part(name)
        if part is None or not part.candidates:
            self.message.emit(f"{name} has no alternatives (it did not come from a reconstruction).")
            return
        self.use_candidates(name, list(part.candidates), "choose")

    def use_candidates(self, name: str, candidates: list[Any], mode: str) -> None:
        """``fit_as``: use the best candidate of the forced family; ``refit``: use it when it beats the part's
        current fit; ``choose``: let the user pick in the Alternatives dialog."""
        current = self.session.reconstruction.fit_of(name)
        best = candidates[0]
        if mode == "refit":
            if current is not None and best.cd >= current[1]:
                self.message.emit(f"Refit: nothing better for {name} (CD stays {current[1]:.3g}; the best new fit "
                                  f"has {best.cd:.3g}).")
                return
            self.replace_part(name, best)
            self.notice = (f"Refit improved {name}: CD {current[1]:.3g} → {best.cd:.3g} ({best.family})."
                           if current is not None else f"Refit {name}: now {best.family} (CD {best.cd:.3g}).")
            self.message.emit(self.notice)
            return
        if mode == "fit_as":
            if current is not None and best.cd > current[1] and dialogs.ask(
                    self.host, "warning", f"Fit {name} as {best.family}?",
                    f"The best {best.family} fits {name}'s points worse than its {current[0]} does: CD "
                    f"{current[1]:.3g} now, {best.cd:.3g} as {best.family}.\n\nUse the {best.family} anyway?",
                    ("yes", "no")) != "yes":
                self.message.emit(f"Kept {name} as {current[0]} (CD {current[1]:.3g}).")
                return
            self.replace_part(name, best, relabel=True)
            return

        def meshes(executor: Any) -> list[list[tuple[np.ndarray, np.ndarray]]]:
            out = []
            for candidate in candidates:
                result = executor.run(HEADER + candidate.code)  # a candidate is a part body
                out.append([(p.vertices, p.faces) for p in result.parts.values()] if result.ok else [])
            executor.run(self.session.good_script or "")  # the worker's scene is the document's again
            return out

        def show(rendered: Any, error: BaseException | None) -> None:
            chosen = alternatives.choose(self.host, name, candidates, rendered if error is None else [])
            if chosen is not None:
                self.replace_part(name, chosen, relabel=current is None or chosen.family != current[0])

        self.runner.call(meshes, show, name=f"Rendering alternatives for {name}")

    def replace_part(self, name: str, candidate: Any, relabel: bool = False) -> None:
        """Replace ``name``'s block body by ``candidate``'s program (one undo step); the edit runs it. ``relabel``:
        its ``# part_i:`` comment takes the candidate's family as the label (a ball fitted as a box is a box)."""
        text = self.editor.text()
        try:
            first, last = self.session.block_body(text, name)
        except ValueError as exc:
            self.message.emit(str(exc))
            return
        name = code_blocks.base_name(name)
        label = name_stem(name)
        try:  # the candidate's object 'part' becomes this part's name (leg_3), its helpers numbered alike
            body, _ = rename_part(script_body(candidate.code), label, int(name[len(label) + 1:]))
        except (ValueError, AssemblyError) as exc:
            self.message.emit(f"{name}: the candidate cannot take the part's name ({exc})")
            return
        start = self.editor.positionFromLine(first - 1)
        end = self.editor.lineEndPosition(last - 1) if last >= first else start
        if relabel:
            block = code_blocks.block_for_part(self.session.blocks, name)
            start = self.editor.positionFromLine(block.start_line - 1)
            body = f"# part_{block.index}: {candidate.family.replace('_', ' ')}\n" + body
        self.editor.replace_range(start, end, body if last >= first else body + "\n")
        part = self.session.reconstruction.part(name)
        if part is not None:
            self.session.reconstruction.chosen[part.name] = candidate
        self.notice = f"{name}: now {candidate.family} (CD {candidate.cd:.3g}). Ctrl+Z puts the previous one back."
        self.message.emit(self.notice)

    def take_notice(self) -> str:
        """What the last part fit did (once), so that the run it started does not hide it."""
        notice, self.notice = self.notice, ""
        return notice

    def close(self) -> None:
        self.cancel()
        self.jobs.close()
