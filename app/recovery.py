"""Autosave of the editor buffer to a recovery file, and crash detection on the next start (no Qt widgets).

The studio home is ``$MESHCODER_STUDIO_HOME`` when set (tests), else Qt's app-data location. A
``session.lock`` holding the owner's pid marks a running session; finding a lock whose process is
gone means the last session ended without a clean shutdown.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from shape_api import atomic

HOME_ENV = "MESHCODER_STUDIO_HOME"


def studio_home() -> Path:
    env = os.environ.get(HOME_ENV)
    if env:
        home = Path(env)
    else:
        from PySide6.QtCore import QStandardPaths

        home = Path(QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation))
    home.mkdir(parents=True, exist_ok=True)
    return home


@dataclass(frozen=True)
class Recovered:
    """An autosaved buffer, the script file it was edited from and the input points it was made for."""

    text: str
    script_path: Path | None
    saved_at: float
    points_path: Path | None = None


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class RecoveryStore:
    """The recovery buffer and session lock inside ``home``."""

    def __init__(self, home: Path | None = None) -> None:
        self.home = Path(home) if home is not None else studio_home()
        self.home.mkdir(parents=True, exist_ok=True)
        self.buffer_path = self.home / "recovery.py"
        self.meta_path = self.home / "recovery.json"
        self.lock_path = self.home / "session.lock"
        self._last_saved: tuple | None = None  # (text, script_path, points_path) last written
        self._writer: ThreadPoolExecutor | None = None  # the background saves, one at a time, in order
        self._queued: Future | None = None
        self._queued_key: tuple | None = None  # (text, script_path, points_path) of the queued save

    def previous_session_crashed(self) -> bool:
        """True when a lock from a process that is gone is present (read before :meth:`begin_session`)."""
        if not self.lock_path.exists():
            return False
        try:
            pid = int(self.lock_path.read_text().strip() or "0")
        except (OSError, ValueError):
            return True
        return pid != os.getpid() and not _pid_alive(pid)

    def pending_recovery(self) -> Recovered | None:
        """The autosaved buffer of a crashed session, or None."""
        if not self.previous_session_crashed() or not self.buffer_path.exists():
            return None
        script_path = points_path = None
        saved_at = self.buffer_path.stat().st_mtime
        try:
            meta = json.loads(self.meta_path.read_text(encoding="utf-8"))
            script_path = Path(meta["script_path"]) if meta.get("script_path") else None
            points_path = Path(meta["points_path"]) if meta.get("points_path") else None
            saved_at = float(meta.get("saved_at", saved_at))
        except (OSError, ValueError, KeyError, TypeError):
            pass
        return Recovered(self.buffer_path.read_text(encoding="utf-8"), script_path, saved_at, points_path)

    def begin_session(self) -> None:
        atomic.write_text(self.lock_path, str(os.getpid()))

    def save(self, text: str, script_path: Path | None = None, points_path: Path | None = None) -> bool:
        """Write ``text`` (edited from ``script_path``, for the input ``points_path``) to the recovery file;
        returns False when it was already saved unchanged."""
        self.wait()
        return self._write(text, script_path, points_path)

    def save_soon(self, text: str, script_path: Path | None = None, points_path: Path | None = None,
                  on_error: Callable[[OSError], None] | None = None) -> None:
        """Write ``text`` to the recovery file on a background thread: the caller (the GUI, as a run is handed to
        the worker) does not wait for the disk. Writes happen in the order asked; :meth:`save`, :meth:`discard`
        and :meth:`end_session` wait for them first. A write that fails calls ``on_error`` (from the writing
        thread) instead of raising at the next wait."""
        if (text, script_path, points_path) == (self._queued_key if self._queued is not None else self._last_saved):
            return
        if self._writer is None:
            self._writer = ThreadPoolExecutor(max_workers=1, thread_name_prefix="autosave")
        self._queued = self._writer.submit(self._write_reporting, text, script_path, points_path, on_error)
        self._queued_key = (text, script_path, points_path)

    def _write_reporting(self, text: str, script_path: Path | None, points_path: Path | None,
                         on_error: Callable[[OSError], None] | None) -> bool:
        try:
            return self._write(text, script_path, points_path)
        except OSError as exc:
            if on_error is None:
                raise
            on_error(exc)
            return False

    def wait(self) -> None:
        """Wait for the background saves (an error of one is raised here)."""
        queued, self._queued = self._queued, None
        if queued is not None:
            queued.result()

    def _write(self, text: str, script_path: Path | None, points_path: Path | None) -> bool:
        if (text, script_path, points_path) == self._last_saved:
            return False
        atomic.write_text(self.buffer_path, text)
        meta = {"script_path": str(script_path) if script_path else None,
                "points_path": str(Path(points_path).resolve()) if points_path else None, "saved_at": time.time()}
        atomic.write_text(self.meta_path, json.dumps(meta))
        self._last_saved = (text, script_path, points_path)
        return True

    def discard(self) -> None:
        self.wait()
        for path in (self.buffer_path, self.meta_path):
            path.unlink(missing_ok=True)
        self._last_saved = None

    def end_session(self) -> None:
        """Clean shutdown: nothing to recover next time."""
        self.discard()
        self.lock_path.unlink(missing_ok=True)
