"""Live execution: a debounced, coalescing front end (GUI thread) for an Executor living in a QThread.

Only the newest submitted script's result is delivered; while the worker is busy, newer scripts
replace one another in a single pending slot. The GUI thread never waits on Blender.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QObject, QThread, QTimer, Signal, Slot


class _Worker(QObject):
    """Owns the Executor; every slot runs in the worker thread."""

    done = Signal(int, object, object)  # generation, Result or None, exception or None
    job_done = Signal(int, object, object)  # job id, value, exception

    def __init__(self, executor_factory: Callable[[], Any]) -> None:
        super().__init__()
        self._factory = executor_factory
        self.executor: Any = None

    def _executor(self) -> Any:
        if self.executor is None:
            self.executor = self._factory()
        return self.executor

    @Slot(int, str)
    def run(self, generation: int, script: str) -> None:
        try:
            self.done.emit(generation, self._executor().run(script), None)
        except Exception as exc:  # noqa: BLE001 (reported to the GUI, never raised in the thread)
            self.done.emit(generation, None, exc)

    @Slot(int, object)
    def job(self, job_id: int, fn: Callable[[Any], Any]) -> None:
        try:
            self.job_done.emit(job_id, fn(self._executor()), None)
        except Exception as exc:  # noqa: BLE001
            self.job_done.emit(job_id, None, exc)

    @Slot()
    def shutdown(self) -> None:
        if self.executor is not None:
            self.executor.close()
            self.executor = None


def default_executor_factory(**kwargs: Any) -> Callable[[], Any]:
    def make() -> Any:
        from shape_api.executor import Executor

        options = {"timeout": 10.0, "memory_limit_mb": 4096, "trusted": False, "incremental": True}
        options.update(kwargs)
        return Executor(**options)

    return make


class Runner(QObject):
    """``result_ready(result, script)`` for the newest script; ``run_failed(message)`` when the executor itself
    broke; ``about_to_run(script)`` just before a script is handed to the worker."""

    result_ready = Signal(object, str)
    run_failed = Signal(str)
    about_to_run = Signal(str)
    busy_changed = Signal(bool)
    _run_request = Signal(int, str)
    _job_request = Signal(int, object)
    _shutdown_request = Signal()

    def __init__(self, executor_factory: Callable[[], Any] | None = None, debounce_ms: int = 200,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.auto = True
        self._thread = QThread()
        self._thread.setObjectName("executor-worker")
        self._worker = _Worker(executor_factory or default_executor_factory())
        self._worker.moveToThread(self._thread)
        self._run_request.connect(self._worker.run)
        self._job_request.connect(self._worker.job)
        self._shutdown_request.connect(self._worker.shutdown)
        self._worker.done.connect(self._on_done)
        self._worker.job_done.connect(self._on_job_done)
        self._thread.start()
        self._timer = QTimer(self, singleShot=True, interval=debounce_ms)
        self._timer.timeout.connect(self._on_debounce)
        self._scheduled: str | None = None
        self._generation = 0
        self._busy = False
        self._pending: tuple[int, str] | None = None
        self._running_script = ""
        self._jobs: dict[int, Callable[[Any, BaseException | None], None]] = {}
        self._job_ids = 0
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
    def executor(self) -> Any:
        """The worker's Executor (created on first use); touch it only from jobs, except to read pids."""
        return self._worker.executor

    def schedule(self, script: str) -> None:
        """Run ``script`` after the debounce interval unless another edit comes first (no-op when auto is off)."""
        if not self.auto:
            return
        self._scheduled = script
        self._timer.start()

    def run_now(self, script: str) -> None:
        self._timer.stop()
        self._scheduled = None
        self._submit(script)

    def cancel_scheduled(self) -> None:
        self._timer.stop()
        self._scheduled = None

    def _on_debounce(self) -> None:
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
        self._running_script = script
        self.about_to_run.emit(script)
        self._run_request.emit(generation, script)

    def _set_busy(self, busy: bool) -> None:
        if busy != self._busy:
            self._busy = busy
            self.busy_changed.emit(busy)

    @Slot(int, object, object)
    def _on_done(self, generation: int, result: Any, error: BaseException | None) -> None:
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
            self.result_ready.emit(result, self._running_script)

    def call(self, fn: Callable[[Any], Any], callback: Callable[[Any, BaseException | None], None]) -> None:
        """Run ``fn(executor)`` in the worker thread, after what is queued; ``callback(value, error)`` in this one."""
        self._job_ids += 1
        self._jobs[self._job_ids] = callback
        self._job_request.emit(self._job_ids, fn)

    @Slot(int, object, object)
    def _on_job_done(self, job_id: int, value: Any, error: BaseException | None) -> None:
        callback = self._jobs.pop(job_id, None)
        if callback is not None:
            callback(value, error)

    def close(self, wait_ms: int = 30000) -> None:
        self._timer.stop()
        self._pending = None
        self._shutdown_request.emit()
        self._thread.quit()
        self._thread.wait(wait_ms)
