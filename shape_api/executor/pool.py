"""``ExecutorPool``: N executors driven by threads, for batch runs that keep the input order."""

from __future__ import annotations

import queue
from collections.abc import Iterable
from concurrent.futures import ThreadPoolExecutor

from shape_api.executor.executor import Executor
from shape_api.executor.result import Result


class ExecutorPool:
    """``n`` workers; ``map`` runs scripts on all of them at once. Runs are full unless ``incremental=True``."""

    def __init__(self, n: int, **executor_kwargs: object) -> None:
        if not isinstance(n, int) or isinstance(n, bool) or n < 1:
            raise ValueError(f"ExecutorPool(): argument 'n' must be an int >= 1, got {n!r}")
        executor_kwargs.setdefault("incremental", False)
        self.executors: list[Executor] = []
        try:
            for _ in range(n):
                self.executors.append(Executor(**executor_kwargs))
        except BaseException:  # interrupted while starting them: stop those already started
            for executor in self.executors:
                executor.close()
            raise
        self._free: queue.Queue[Executor] = queue.Queue()
        for executor in self.executors:
            self._free.put(executor)
        self._threads = ThreadPoolExecutor(max_workers=n, thread_name_prefix="executor-pool")

    def map(self, scripts: Iterable[str]) -> list[Result]:
        """Run every script; the i-th result belongs to the i-th script."""
        return list(self._threads.map(self._run_one, list(scripts)))

    def _run_one(self, script: str) -> Result:
        executor = self._free.get()
        try:
            return executor.run(script)
        finally:
            self._free.put(executor)

    def close(self) -> None:
        """Stop every worker; runs in flight (the caller was interrupted) are cut short, queued ones dropped."""
        self._threads.shutdown(wait=False, cancel_futures=True)
        for executor in self.executors:
            executor.close()
        self._threads.shutdown(wait=True)

    def __enter__(self) -> ExecutorPool:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()
