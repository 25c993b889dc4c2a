"""Shared command-line plumbing: error types, argument types, input and output checks, the worker cap and the
stage progress bar."""

from __future__ import annotations

import argparse
import contextlib
import errno
import os
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

from tqdm import tqdm

from shape_api.script_limits import MAX_SCRIPT_CHARS


class InputError(Exception):
    """Bad input (missing, unreadable or unsupported file): exit code 2, message names file and problem."""


class ScriptFailed(Exception):
    """The shape program raised or was stopped: exit code 1, message is ``file: line N: problem``."""


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    return value


def positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text}")
    return value


def add_execution_options(parser: argparse.ArgumentParser) -> None:
    """--timeout, --max-script-size and --trusted, for every subcommand that may execute a shape program."""
    parser.add_argument("--timeout", type=positive_float, default=60.0, metavar="S",
                        help="time limit for each shape program, seconds (default: 60)")
    parser.add_argument("--max-script-size", type=positive_int, default=MAX_SCRIPT_CHARS, metavar="N",
                        help=f"refuse shape programs longer than N characters before parsing them "
                             f"(default: {MAX_SCRIPT_CHARS:,})")
    parser.add_argument("--trusted", action="store_true",
                        help="run shape programs without the sandbox's import and file restrictions "
                             "(your own scripts only)")


def input_file(path: Path, suffixes: frozenset[str] | set[str], what: str) -> Path:
    """``path`` if it is an existing file with one of ``suffixes``; InputError naming the problem otherwise."""
    if path.suffix.lower() not in suffixes:
        raise InputError(f"{path}: unknown {what} suffix {path.suffix or '(none)'!r}; "
                         f"expected one of {', '.join(sorted(suffixes))}")
    if not path.exists():
        raise InputError(f"{path}: {_missing(path)}")
    if not path.is_file():
        raise InputError(f"{path}: not a file")
    return path


def _missing(path: Path) -> str:
    """Why an existing-looking name does not resolve: a symbolic link loop, a dangling link, or nothing there."""
    try:
        os.stat(path)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            return "symbolic link loop"
        if path.is_symlink():
            return f"symbolic link to {os.readlink(path)!r}, which does not exist"
    return "no such file"


def output_file(path: Path, suffixes: frozenset[str] | set[str] | tuple[str, ...], what: str) -> Path:
    """``path`` if its suffix is supported and its folder takes files, with the folder created when missing
    (checked before any work, so a command never computes what it cannot write)."""
    if path.suffix.lower() not in suffixes:
        raise InputError(f"{path}: unknown {what} suffix {path.suffix or '(none)'!r}; "
                         f"expected one of {', '.join(sorted(suffixes))}")
    if path.is_dir():
        raise InputError(f"{path}: is a folder, not a file name")
    try:
        _make_folder(path.parent)
    except OSError as exc:
        raise InputError(f"{path}: cannot create its folder ({exc.strerror})") from None
    _check_writable(path.parent, path)
    return path


def output_folder(path: Path) -> Path:
    """``path`` as a folder that exists (created when missing) and takes files; InputError naming it otherwise."""
    if path.exists() and not path.is_dir():
        raise InputError(f"{path}: is a file, not a folder")
    try:
        _make_folder(path)
    except OSError as exc:
        raise cannot_write(path, exc) from None
    _check_writable(path, path)
    return path


def cannot_write(path: Path, exc: OSError) -> InputError:
    """The one message for a failed write: the file, the system's reason and its errno name (ENOSPC...)."""
    code = errno.errorcode.get(exc.errno, "") if exc.errno else ""
    reason = exc.strerror or str(exc)
    return InputError(f"{path}: cannot be written ({reason}{', ' + code if code else ''})")


def _check_writable(folder: Path, named: Path) -> None:
    """Create and remove a hidden file in ``folder``: the only test of writability that holds for every user
    (root ignores permission bits) and file system (read-only mounts, /proc)."""
    try:
        fd, probe = tempfile.mkstemp(prefix=".meshcoder-write-test-", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise cannot_write(named, exc) from None


_made: list[Path] | None = None  # folders this command created, while ``folders_removed_on_failure`` is active


def _make_folder(folder: Path) -> None:
    missing = folder
    while not missing.parent.exists() and missing.parent != missing:
        missing = missing.parent
    existed = folder.exists()
    folder.mkdir(parents=True, exist_ok=True)
    if not existed and _made is not None:
        _made.append(missing)


@contextlib.contextmanager
def folders_removed_on_failure() -> Iterator[None]:
    """Folders an output check created are removed again (what of them is still empty) when the block fails:
    a failed command leaves no empty output folder, and never removes one it did not create."""
    global _made
    outer, _made = _made, []
    try:
        yield
    except BaseException:
        for top in reversed(_made):
            for folder, _, _ in os.walk(top, topdown=False):
                with contextlib.suppress(OSError):
                    os.rmdir(folder)  # only empty folders go
        raise
    finally:
        _made = outer


MAX_BUDGET_S = 3600.0


def budget_seconds(text: str) -> float:
    """A reconstruction budget: a positive number of seconds, at most MAX_BUDGET_S."""
    value = positive_float(text)
    if value > MAX_BUDGET_S:
        raise argparse.ArgumentTypeError(f"at most {MAX_BUDGET_S:g} seconds per object, got {text}")
    return value


WORKER_MB = 600  # memory of one Blender worker after start-up (about 0.5 GB) plus what a shape program takes


def worker_count(args: argparse.Namespace) -> int:
    """``args.workers``, capped at the CPU cores this process may use and the workers available memory holds;
    a warning on stderr says so when it is capped."""
    import psutil

    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    fits = max(1, int(psutil.virtual_memory().available // (WORKER_MB * 1024 * 1024)))
    workers = min(args.workers, cores, fits)
    if workers < args.workers:
        limit = f"{cores} CPU cores" if workers == cores else \
            f"available memory holds {fits} workers of about {WORKER_MB} MB"
        print(f"meshcoder {args.command}: warning: --workers {args.workers}: using {workers} ({limit})",
              file=sys.stderr)
    return workers


class Stages:
    """A progress bar over named stages on stderr; silent when stderr is not a terminal."""

    def __init__(self, stages: list[str]) -> None:
        self._bar = tqdm(total=len(stages), desc=stages[0] if stages else "", file=sys.stderr, disable=None,
                         leave=False, bar_format="{desc} [{n_fmt}/{total_fmt}] {elapsed}")
        self._started = False

    def next(self, label: str) -> None:
        if self._started:
            self._bar.update(1)
        self._started = True
        self._bar.set_description_str(label)

    def close(self) -> None:
        self._bar.close()

    def __enter__(self) -> Stages:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
