"""Background jobs for the studio: a QThread that runs callables one after another, each with progress and cancel.

A job is ``fn(job)``; it may call ``job.report(stage, fraction, message, part)`` from its thread and should poll
``job.cancelled`` (a ``threading.Event``). Its value or exception, and every report, arrive in the GUI thread
through the given callbacks. The live runs (the executor's Blender worker), the overlay and reconstruction all
use it.
"""

from __future__ import annotations

import itertools
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from PySide6.QtCore import QObject, QThread, Signal, Slot

Done = Callable[[Any, BaseException | None], None]
Report = Callable[["Job", str, float, str, Any], None]


@dataclass(eq=False)
class Job:
    """One submitted callable: ``cancelled`` asks it to stop early; ``report`` sends progress to the GUI."""

    name: str
    fn: Callable[[Job], Any]
    on_done: Done | None = None
    on_progress: Report | None = None
    id: int = 0
    cancelled: threading.Event = field(default_factory=threading.Event)
    cancellable: bool = True
    started: float | None = None  # time.monotonic() when it began running
    finished: bool = False
    stage: str = ""  # the last report
    fraction: float = -1.0
    message: str = ""
    _thread: JobThread | None = None

    def cancel(self) -> None:
        self.cancelled.set()

    def report(self, stage: str, fraction: float, message: str = "", part: Any = None) -> None:
        """Progress from the job's thread (``fraction`` in 0..1, or a negative value when unknown)."""
        if self._thread is not None:
            self._thread._progress.emit(self, stage, float(fraction), message, part)

    @property
    def elapsed(self) -> float:
        return 0.0 if self.started is None else time.monotonic() - self.started


class _Worker(QObject):
    done = Signal(object, object, object)  # job, value, exception

    @Slot(object)
    def run(self, job: Job) -> None:
        if job.cancelled.is_set():
            self.done.emit(job, None, None)
            return
        job.started = time.monotonic()
        try:
            self.done.emit(job, job.fn(job), None)
        except Exception as exc:  # noqa: BLE001 (handed to the job's callback in the GUI thread)
            self.done.emit(job, None, exc)


class JobThread(QObject):
    """A named worker thread; ``started(job)``, ``progressed(job, stage, fraction, message, part)`` and
    ``finished(job)`` let a status bar follow every job it runs."""

    started = Signal(object)
    progressed = Signal(object, str, float, str, object)
    finished = Signal(object)
    _request = Signal(object)
    _progress = Signal(object, str, float, str, object)
    _ids = itertools.count(1)

    def __init__(self, name: str, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._thread = QThread()
        self._thread.setObjectName(name)
        self._worker = _Worker()
        self._worker.moveToThread(self._thread)
        self._request.connect(self._worker.run)
        self._worker.done.connect(self._on_done)
        self._progress.connect(self._on_progress)
        self._thread.start()
        self.pending: list[Job] = []

    def submit(self, fn: Callable[[Job], Any], on_done: Done | None = None, on_progress: Report | None = None,
               name: str = "", cancellable: bool = True) -> Job:
        """Queue ``fn(job)`` after what is already queued; returns the job (cancel it, read its elapsed time)."""
        job = Job(name or getattr(fn, "__name__", "job"), fn, on_done, on_progress, next(self._ids),
                  cancellable=cancellable, _thread=self)
        self.pending.append(job)
        self.started.emit(job)
        self._request.emit(job)
        return job

    @property
    def busy(self) -> bool:
        return bool(self.pending)

    @Slot(object, str, float, str, object)
    def _on_progress(self, job: Job, stage: str, fraction: float, message: str, part: Any) -> None:
        if job.finished:
            return
        job.stage, job.fraction, job.message = stage, fraction, message
        if job.on_progress is not None:
            job.on_progress(job, stage, fraction, message, part)
        self.progressed.emit(job, stage, fraction, message, part)

    @Slot(object, object, object)
    def _on_done(self, job: Job, value: Any, error: BaseException | None) -> None:
        job.finished = True
        if job in self.pending:
            self.pending.remove(job)
        if job.on_done is not None:
            job.on_done(value, error)
        self.finished.emit(job)

    def cancel_all(self) -> None:
        for job in self.pending:
            job.cancel()

    def close(self, wait_ms: int = 30000, last: Callable[[], Any] | None = None) -> None:
        """Cancel what is queued, run ``last()`` in the thread (e.g. closing what the jobs opened), and stop.

        The thread stops itself after its queue: every cancelled job still reports its end, and ``last`` runs
        even when a job was going (a thread told to quit from outside drops the requests still queued)."""
        self.cancel_all()
        self._request.emit(Job("close", lambda _job: self._stop(last)))
        self._thread.wait(wait_ms)

    def _stop(self, last: Callable[[], Any] | None) -> None:
        try:
            if last is not None:
                last()
        finally:
            self._thread.quit()
