"""The distance overlay and *Align input to program*: their actions, and their maths (inference.comparison)
run as background jobs with progress and cancel. Part surfaces are sampled once per mesh and kept."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QAction

from app.session import Session
from app.workers import Job, JobThread
from inference.comparison import Cancelled, SurfaceCache, align_similarity


class OverlayController(QObject):
    """``updated`` after a new overlay is shown; ``aligned`` after the input points were aligned;
    ``message(text)`` for the status bar."""

    updated = Signal()
    aligned = Signal()
    message = Signal(str)

    def __init__(self, session: Session, part_view, parts_panel, show_points: Callable[[], None],
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.session, self.part_view, self.parts_panel = session, part_view, parts_panel
        self._show_points = show_points
        self.jobs = JobThread("overlay", self)
        self.cache = SurfaceCache()
        self._job: Job | None = None
        self.action = QAction("Distance &overlay", self, checkable=True, shortcut="Ctrl+D")
        self.action.toggled.connect(self.set_enabled)
        self.align_action = QAction("&Align input to program", self)
        self.align_action.triggered.connect(lambda _=False: self.align())
        self.unalign_action = QAction("Show input as &loaded", self)
        self.unalign_action.triggered.connect(lambda _=False: self.unalign())
        self.seconds = 0.0  # how long the last overlay took in its thread

    @property
    def enabled(self) -> bool:
        return self.action.isChecked()

    def set_enabled(self, on: bool) -> None:
        if on:
            self.refresh()
        else:
            self._cancel()
            self.part_view.clear_overlay()
            # The CD column keeps the last overlay's values (said so on hover): the colours go, the numbers stay.
            self.parts_panel.set_chamfer(self.session.chamfer, note="as of the last distance overlay (Ctrl+D "
                                                                    "updates it)")
            self.message.emit("Overlay off (the CD column keeps its last values).")

    def _cancel(self) -> None:
        if self._job is not None:
            self._job.cancel()
            self._job = None

    def refresh(self) -> None:
        """Recompute distances and per-part Chamfer in the overlay thread (parts whose mesh is unchanged keep
        their sampled surface); a newer refresh cancels an older one."""
        points = self.session.shown_points()
        if points is None or not self.session.parts:
            self.message.emit("The overlay needs both input points and part meshes.")
            return
        self._cancel()
        meshes = self.session.meshes()

        def work(job: Job):
            return self.cache.compare(points, meshes, cancel=job.cancelled,
                                      progress=lambda f, m: job.report("distance overlay", f, m))

        self._job = job = self.jobs.submit(work, lambda value, error: self._done(job, points, value, error),
                                           name="Overlay")

    def _done(self, job: Job, points: np.ndarray, comparison, error: BaseException | None) -> None:
        if job is not self._job or not self.enabled:
            return
        self._job = None
        self.seconds = job.elapsed
        if isinstance(error, Cancelled) or job.cancelled.is_set():
            self.message.emit("Overlay cancelled.")
            return
        if error is not None:
            self.message.emit(f"Overlay failed: {error}")
            return
        # The colour range never goes below 0.1 % of the cloud's size: a near-perfect fit then reads as
        # uniformly "close" instead of magnifying floating-point noise into a rainbow.
        extent = float(np.linalg.norm(np.ptp(points, axis=0)))
        high = max(float(np.percentile(comparison.distances, 99)), extent * 1e-3, 1e-12)
        self.part_view.set_overlay(points, comparison.distances, (0.0, high))
        self.session.chamfer = comparison.chamfer
        self.parts_panel.set_chamfer(comparison.chamfer)
        mean = float(np.mean(comparison.distances))
        self.message.emit(f"Overlay: mean distance {mean:.3g}, 99th percentile {high:.3g} "
                          f"({job.elapsed:.1f} s).")
        self.updated.emit()

    # alignment
    def align(self) -> None:
        """Fit a similarity taking the loaded points onto the program's surface, and show them moved by it."""
        points = self.session.points
        if points is None or not self.session.parts:
            self.message.emit("Aligning needs both input points and part meshes.")
            return
        meshes = self.session.meshes()

        def work(job: Job):
            job.report("sampling the program's surface", -1)
            surfaces = self.cache.update(meshes, cancel=job.cancelled)
            job.report("fitting a similarity", -1)
            return align_similarity(points, np.concatenate([s.samples for s in surfaces.values()]),
                                    cancel=job.cancelled)

        self.jobs.submit(work, self._aligned, name="Align input to program")

    def _aligned(self, alignment, error: BaseException | None) -> None:
        if isinstance(error, Cancelled):
            self.message.emit("Alignment cancelled.")
            return
        if error is not None:
            self.message.emit(f"Alignment failed: {error}")
            return
        self.session.alignment = alignment
        self._show_points()
        self.message.emit(f"Aligned the input to the program: scale {alignment.s:.4g}, residual (RMS) "
                          f"{alignment.residual:.3g} (was {alignment.residual_before:.3g}). "
                          "View ▸ Show input as loaded undoes it.")
        if self.enabled:
            self.refresh()
        self.aligned.emit()

    def unalign(self) -> None:
        if self.session.alignment is not None:
            self.session.alignment = None
            self._show_points()
            if self.enabled:
                self.refresh()
            self.message.emit("Showing the input points as loaded.")

    def close(self) -> None:
        self.jobs.close()
