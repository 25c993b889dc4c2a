"""One BLAS thread while a reconstruction runs.

The engine's least-squares fits solve thousands of tiny systems (15-20 unknowns). OpenBLAS hands each to its
thread pool, and on two cores shared with the executor's Blender workers the hand-over costs far more than the
arithmetic: ``numpy.linalg.solve`` of a 17 x 17 system took 284 us with 2 threads and 8 us with one (16
December 2026, load 1.8), a 900 x 17 Gram matrix 81 us against 30 us. The loaded OpenBLAS libraries (numpy's,
scipy's) are found in the process's memory map and set to one thread for the duration, then restored; where
there is no such library (another BLAS, another OS) nothing changes.
"""

from __future__ import annotations

import ctypes
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

_SUFFIXES = ("", "64_")  # the plain and the 64-bit-integer builds' symbol names
_lock = threading.Lock()
_depth = 0
_saved: list[tuple[object, int]] = []


def _openblas() -> list[tuple[object, object]]:
    """(set_num_threads, get_num_threads) of every OpenBLAS library this process has loaded."""
    maps = Path("/proc/self/maps")
    if not maps.is_file():
        return []
    paths = sorted({line.split()[-1] for line in maps.read_text().splitlines()
                    if "openblas" in line.lower() and line.split()[-1].startswith("/")})
    out = []
    for path in paths:
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        for suffix in _SUFFIXES:
            setter = getattr(lib, f"openblas_set_num_threads{suffix}", None)
            getter = getattr(lib, f"openblas_get_num_threads{suffix}", None)
            if setter is not None and getter is not None:
                out.append((setter, getter))
                break
    return out


@contextmanager
def single_blas_thread() -> Iterator[None]:
    """Run the block with one OpenBLAS thread; nested and concurrent uses restore the threads once, at the end
    of the outermost."""
    global _depth
    with _lock:
        if _depth == 0:
            _saved[:] = [(setter, int(getter())) for setter, getter in _openblas()]
            for setter, _ in _saved:
                setter(1)
        _depth += 1
    try:
        yield
    finally:
        with _lock:
            _depth -= 1
            if _depth == 0:
                for setter, threads in _saved:
                    setter(threads)
                _saved.clear()
