"""Live execution: a debounced, coalescing front end (GUI thread) for an Executor living in a worker thread.

Only the newest submitted script's result is delivered; while the worker is busy, newer scripts
replace one another in a single pending slot. The GUI thread never waits on Blender.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QObject, QTimer, Signal

from app.workers import Job, JobThread


def default_executor_factory(**kwargs: Any) -> Callable[[], Any]:
    def make() -> Any:
        from shape_api.executor import Executor

        options = {"timeout": 10.0, "memory_limit_mb": 4096, "trusted": False, "incremental": True}
        options.update(kwargs)
        return Executor(**options)

    return make


class Runner(QObject):
    """``result_ready(result, script)`` for the newest script; ``run_failed(message)`` when the executor itself
    broke; ``jobs.finished(job)`` after each run's (``job.name == "run"``) result was handled."""

    result_ready = Signal(object, str)
    run_failed = Signal(str)
    busy_changed = Signal(bool)

    def __init__(self, executor_factory: Callable[[], Any] | None = None, debounce_ms: int = 200,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.auto = True
        self.jobs = JobThread("executor-worker", self)
        self._factory = executor_factory or default_executor_factory()
        self._executor: Any = None  # created and used only in the worker thread
        self._timer = QTimer(self, singleShot=True, interval=debounce_ms)
        self._timer.timeout.connect(self._on_debounce)
        self._scheduled: str | None = None
        self._last_edit: float | None = None  # time.monotonic() of the last scheduled edit
        self._posted = False  # a single edit's run is posted and has not started yet
        self._generation = 0
        self._busy = False
        self._pending: tuple[int, str] | None = None
        self._closed = False
        self.runs_started = 0
        self.results_dropped = 0

    @property
    def debounce_ms(self) -> int:
        return self._timer.interval()

    @debounce_ms.setter
    def debounce_ms(self, value: int) -> None:
        self._timer.setInterval(max(0, int(value)))

    @property
    def busy(self) -> bool:
        return self._busy

    @property
    def idle(self) -> bool:
        """No run going or waiting for the worker, and none scheduled (posted or on the debounce timer)."""
        return (not self._busy and self._pending is None and self._scheduled is None and not self._posted
                and not self._timer.isActive())

    @property
    def executor(self) -> Any:
        """The worker's Executor (created on first use); touch it only from jobs, except to read pids."""
        return self._executor

    def _ensure_executor(self) -> Any:
        if self._executor is None:
            self._executor = self._factory()
        return self._executor

    def schedule(self, script: str) -> None:
        """Run ``script`` for an edit (no-op when auto is off): at once when it is a single edit — the first after
        the debounce interval passed without one —, else once the edits stop for that interval (a burst of typing
        runs its first keystroke and then its last version, not every one in between)."""
        if not self.auto:
            return
        self._scheduled = script
        now = time.monotonic()
        quiet = self._last_edit is None or (now - self._last_edit) * 1000 >= self._timer.interval()
        self._last_edit = now
        if self._posted:
            return  # the same edit's second notification (a replace is a delete and an insert): it runs the newest
        if quiet and not self._timer.isActive():
            # A posted call, not a zero timer: it runs before the pending repaint (a low-priority event), so
            # Blender starts while the editor paints instead of after it.
            self._posted = True
            QTimer.singleShot(0, self._on_debounce)
        else:
            self._timer.start()

    def run_now(self, script: str) -> None:
        self._timer.stop()
        self._scheduled = None
        self._submit(script)

    def cancel_scheduled(self) -> None:
        self._timer.stop()
        self._scheduled = None

    def _on_debounce(self) -> None:
        self._posted = False
        if self._scheduled is not None:
            script, self._scheduled = self._scheduled, None
            self._submit(script)

    def _submit(self, script: str) -> None:
        self._generation += 1
        if self._busy:
            if self._pending is not None:
                self.results_dropped += 1
            self._pending = (self._generation, script)
        else:
            self._start(self._generation, script)

    def _start(self, generation: int, script: str) -> None:
        self._set_busy(True)
        self.runs_started += 1
        self.jobs.submit(lambda _job: self._ensure_executor().run(script),
                         lambda result, error: self._on_done(generation, script, result, error), name="run",
                         cancellable=False)

    def _set_busy(self, busy: bool) -> None:
        if busy != self._busy:
            self._busy = busy
            self.busy_changed.emit(busy)

    def _on_done(self, generation: int, script: str, result: Any, error: BaseException | None) -> None:
        if self._closed:
            return  # a run that close() cancelled before it started (no result), or one that ended meanwhile
        if self._pending is not None:
            pending, self._pending = self._pending, None
            self.results_dropped += 1  # superseded: a newer script is already waiting
            self._start(*pending)
            return
        self._set_busy(False)
        if generation != self._generation:
            self.results_dropped += 1
            return
        if error is not None:
            self.run_failed.emit(f"{type(error).__name__}: {error}")
        else:
            self.result_ready.emit(result, script)

    def call(self, fn: Callable[[Any], Any], callback: Callable[[Any, BaseException | None], None],
             name: str = "job") -> Job:
        """Run ``fn(executor)`` in the worker thread, after what is queued; ``callback(value, error)`` in this one."""
        return self.jobs.submit(lambda _job: fn(self._ensure_executor()), callback, name=name, cancellable=False)

    def close(self, wait_ms: int = 30000) -> None:
        self._closed = True
        self._timer.stop()
        self._pending = None
        self.jobs.close(wait_ms, last=self._shutdown)

    def _shutdown(self) -> None:
        if self._executor is not None:
            self._executor.close()
            self._executor = None
