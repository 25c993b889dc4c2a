"""Cyclic garbage collection on the GUI thread only, while a studio window lives.

Python collects reference cycles on whichever thread happens to allocate when a threshold is crossed. With
runs, the overlay, reconstruction and autosave on background threads, that can be one of them, and a cycle
holding a Qt or VTK object is then destroyed off the GUI thread, which crashes the process (seen as a segfault
in "Garbage-collecting" on an export job's thread). While a window holds a ``MainThreadCollector``, automatic
collection is off and a GUI-thread timer collects instead, by the interpreter's own thresholds.
"""

from __future__ import annotations

import gc

from PySide6.QtCore import QObject, QTimer

_holders = 0  # live holds; automatic collection is restored when the last one is released
_was_enabled = True


class _Hold:
    """One collector's claim on the collector switch, released once (by ``stop`` or by the owner's deletion)."""

    def __init__(self) -> None:
        global _holders, _was_enabled
        if _holders == 0:
            _was_enabled = gc.isenabled()
            gc.disable()
        _holders += 1
        self.held = True

    def release(self, *_args: object) -> None:
        global _holders
        if not self.held:
            return
        self.held = False
        _holders -= 1
        if _holders == 0:
            gc.collect()
            if _was_enabled:
                gc.enable()


class MainThreadCollector(QObject):
    """Turns automatic collection off until ``stop`` (or the parent's destruction) and collects from a timer."""

    def __init__(self, parent: QObject, interval_ms: int = 500) -> None:
        super().__init__(parent)
        self._hold = _Hold()
        self._timer = QTimer(self)
        self._timer.timeout.connect(collect_due)
        self._timer.start(interval_ms)
        self.destroyed.connect(self._hold.release)

    def stop(self) -> None:
        """Stop collecting here and give automatic collection back (when no other window still holds it)."""
        if self._hold.held:
            self._timer.stop()
            self._hold.release()


def collect_due() -> int:
    """Collect the oldest generation whose count is past its threshold, as the interpreter would have."""
    counts, thresholds = gc.get_count(), gc.get_threshold()
    due = [g for g in range(3) if thresholds[g] and counts[g] > thresholds[g]]
    return gc.collect(max(due)) if due else 0
