"""Atomic file writes: every file the project writes goes to a temporary file beside it, renamed into place whole.

On any failure (a full disk, a writer that raises, an interrupt) the temporary file is removed and an existing
file at the target is left byte-identical.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path

_UMASK = os.umask(0o022)
os.umask(_UMASK)


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """A temporary path in ``path``'s folder that becomes ``path`` when the block ends without an exception; the
    writer must have closed the file by then. The name is hidden and ends in ``.tmp`` (never the target's suffix,
    so globs like ``*.parquet`` never see a half-written file): writers that go by the suffix need the format."""
    with atomic_paths([path]) as (temp,):
        yield temp


@contextlib.contextmanager
def atomic_paths(paths: Sequence[str | os.PathLike]) -> Iterator[list[Path]]:
    """``atomic_path`` for several files written together: one temporary path per target, all renamed into place
    only when the block ends without an exception, after every one is complete and synced. On a failure none is
    renamed, so no target is replaced while another could not be written."""
    targets = [Path(p) for p in paths]
    if len(set(map(os.path.abspath, targets))) != len(targets):
        raise ValueError(f"atomic_paths(): a target is named twice in {[str(t) for t in targets]}")
    temps: list[Path] = []
    try:
        for target in targets:
            fd, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
            os.close(fd)
            temps.append(Path(name))
        yield temps
        for temp, target in zip(temps, targets, strict=True):
            _sync(temp)
            os.chmod(temp, _mode(target))
        for temp, target in zip(temps, targets, strict=True):
            os.replace(temp, target)
    except BaseException:
        for temp in temps:
            with contextlib.suppress(OSError):
                temp.unlink()
        raise


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "wb", **open_kwargs) -> Iterator:
    """``open(path, mode)`` for writing ("w" or "wb" and friends), atomic: see ``atomic_path``."""
    with atomic_path(path) as temp, open(temp, mode, **open_kwargs) as handle:
        yield handle


def write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    with atomic_open(path, "wb") as handle:
        handle.write(data)
    return Path(path)


def write_text(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> Path:
    with atomic_open(path, "w", encoding=encoding, newline="") as handle:
        handle.write(text)
    return Path(path)


def _sync(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _mode(target: Path) -> int:
    try:
        return target.stat().st_mode & 0o7777  # keep an existing file's permissions
    except OSError:
        return 0o666 & ~_UMASK
