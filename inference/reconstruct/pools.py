"""The executor pool reconstruction runs on: the caller's, or one of its own for the duration of a call."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

from shape_api.executor import ExecutorPool
from shape_api.program import HEADER

DEFAULT_WORKERS = 2
RUN_TIMEOUT = 10.0  # seconds per candidate program (the paper's harness alarm)


def make_pool(workers: int = DEFAULT_WORKERS, wait: bool = True) -> ExecutorPool:
    """An untrusted (sandboxed) pool of full-run executors. Its Blender workers boot in the background;
    ``wait`` returns only once they are ready (so that a first run is not timed with the boot)."""
    pool = ExecutorPool(int(workers), timeout=RUN_TIMEOUT, trusted=False, incremental=False)
    if wait:
        pool.map([HEADER] * int(workers))
    return pool


@contextlib.contextmanager
def pool_or_own(pool: ExecutorPool | None, workers: int = DEFAULT_WORKERS,
                wait: bool = True) -> Iterator[ExecutorPool]:
    if pool is not None:
        yield pool
        return
    own = make_pool(workers, wait)
    try:
        yield own
    finally:
        own.close()
