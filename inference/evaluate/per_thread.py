"""One resource per worker thread (an executor, a pool), made on the thread's first use, all closed together."""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any


class PerThread:
    """``get()`` returns the calling thread's object, made by ``factory()`` the first time; :meth:`close`
    closes every object made so far."""

    def __init__(self, factory: Callable[[], Any]) -> None:
        self._factory = factory
        self._local = threading.local()
        self._all: list = []
        self._lock = threading.Lock()

    def get(self) -> Any:
        item = getattr(self._local, "item", None)
        if item is None:
            item = self._local.item = self._factory()
            with self._lock:
                self._all.append(item)
        return item

    def close(self) -> None:
        with self._lock:
            items, self._all = self._all, []
        for item in items:
            item.close()
