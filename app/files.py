"""File kinds the studio opens, the recent-files list, and the studio's QSettings."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QSettings

from app.recovery import studio_home

POINT_SUFFIXES = (".ply", ".pcd", ".xyz", ".txt", ".npy", ".npz", ".obj", ".stl", ".off", ".glb")
POINT_FILTER = "Point clouds and meshes (" + " ".join(f"*{s}" for s in POINT_SUFFIXES) + ");;All files (*)"
SCRIPT_FILTER = "Python scripts (*.py);;All files (*)"
MAX_RECENT = 10


def settings() -> QSettings:
    """The studio's settings, an ini file in the studio home (so MESHCODER_STUDIO_HOME isolates tests)."""
    return QSettings(str(studio_home() / "studio.ini"), QSettings.Format.IniFormat)


def is_script(path: str | Path) -> bool:
    return Path(path).suffix.lower() == ".py"


def is_points(path: str | Path) -> bool:
    return Path(path).suffix.lower() in POINT_SUFFIXES


class RecentFiles:
    """Most-recent-first list of opened files of one kind, kept in the settings."""

    def __init__(self, store: QSettings, key: str) -> None:
        self.store, self.key = store, f"recent/{key}"

    def paths(self) -> list[str]:
        value = self.store.value(self.key, [])
        if isinstance(value, str):
            value = [value]
        return [p for p in (value or []) if p]

    def add(self, path: str | Path) -> None:
        text = str(Path(path).resolve())
        paths = [text] + [p for p in self.paths() if p != text]
        self.store.setValue(self.key, paths[:MAX_RECENT])
        self.store.sync()
