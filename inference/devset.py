"""The development set of objects the generator never made: its manifest format and its val/test split.

``manifest.json`` (written by ``benchmarks/devset/build.py``) is ``{"version": 1, "objects": [entry, ...]}``;
each entry names one mesh: ``name``, ``source`` (``package``, ``cad`` or ``reference``), ``package`` and
``version`` (what made or shipped it), ``licence``, ``category``, ``units``, ``up`` (the axis that is up in the
file's own frame: y -y z -z x -x), ``split``, ``path`` (relative to the manifest's folder; for a ``reference``
original relative to the shared folder ``../shared``, where it is read in place), ``program`` (a
published program, or null), ``notes``, for a rotated/scaled copy ``copy_of``, ``rotation`` (3×3, applied
to the original's vertices) and ``scale``; and ``parts`` where the true parts are known (the CAD models): an
``.npz`` (relative to the manifest's folder) of dense surface samples of the original, ``points`` (M,3) in the
original's frame, ``part`` (M,) each sample's part instance and ``labels`` (one per instance).

The split is a stated hash rule, so anyone can recompute it: an object is in ``val`` when the first byte of
SHA-256 of its *original's* UTF-8 name is below 128, else in ``test``; a copy shares its original's half, so a
rotated copy of a val object never leaks into test. Only stdlib here: the build script imports it from a separate venv.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, fields
from pathlib import Path

MANIFEST = "manifest.json"
VERSION = 1
SPLITS = ("val", "test")
SOURCES = ("package", "cad", "reference")
UP_AXES = ("y", "-y", "z", "-z", "x", "-x")


class DevsetError(ValueError):
    """A manifest that cannot be read; the message names the file, the entry and the field."""


@dataclass(frozen=True)
class Entry:
    name: str
    source: str
    package: str
    version: str
    licence: str
    category: str
    units: str
    up: str
    split: str
    path: str
    program: str | None = None
    copy_of: str | None = None
    rotation: list[list[float]] | None = None
    scale: float | None = None
    notes: str = ""
    parts: str | None = None


def split_of(original_name: str) -> str:
    """'val' or 'test' for an original object's name (its copies pass their original's name)."""
    return "val" if hashlib.sha256(original_name.encode("utf-8")).digest()[0] < 128 else "test"


def write_manifest(folder: str | Path, entries: list[Entry]) -> Path:
    """Write ``folder``/manifest.json (entries sorted by name; names must be unique)."""
    names = [e.name for e in entries]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise DevsetError(f"manifest: the name {twice[0]!r} is used twice")
    path = Path(folder) / MANIFEST
    body = {"version": VERSION, "objects": [asdict(e) for e in sorted(entries, key=lambda e: e.name)]}
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(body, indent=1) + "\n", encoding="utf-8")
    tmp.replace(path)
    return path


def read_manifest(folder: str | Path) -> list[Entry]:
    """Every entry of ``folder``/manifest.json, checked (DevsetError naming the entry and field otherwise)."""
    path = Path(folder) / MANIFEST
    try:
        body = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DevsetError(f"{path}: no such file; build the dev set with benchmarks/devset/build.py") from None
    except json.JSONDecodeError as exc:
        raise DevsetError(f"{path}: line {exc.lineno}: not JSON ({exc.msg})") from None
    if not isinstance(body, dict) or body.get("version") != VERSION or not isinstance(body.get("objects"), list):
        raise DevsetError(f"{path}: not a version {VERSION} dev-set manifest")
    known = {f.name for f in fields(Entry)}
    entries = []
    for i, raw in enumerate(body["objects"]):
        where = f"{path}: object {i}" + (f" ({raw.get('name')!r})" if isinstance(raw, dict) else "")
        if not isinstance(raw, dict):
            raise DevsetError(f"{where}: not a JSON object")
        unknown = sorted(set(raw) - known)
        if unknown:
            raise DevsetError(f"{where}: unknown field {unknown[0]!r}")
        try:
            entry = Entry(**raw)
        except TypeError as exc:
            raise DevsetError(f"{where}: {exc}") from None
        _check(entry, where)
        entries.append(entry)
    return entries


def _check(entry: Entry, where: str) -> None:
    for name, allowed in (("source", SOURCES), ("split", SPLITS), ("up", UP_AXES)):
        if getattr(entry, name) not in allowed:
            raise DevsetError(f"{where}: {name} {getattr(entry, name)!r} is not one of {', '.join(allowed)}")
    if (entry.copy_of is None) != (entry.rotation is None):
        raise DevsetError(f"{where}: a copy names both copy_of and rotation, an original neither")
    expected = split_of(entry.copy_of or entry.name)
    if entry.split != expected:
        raise DevsetError(f"{where}: split {entry.split!r} breaks the hash rule (expected {expected!r})")


def mesh_path(folder: str | Path, entry: Entry, shared: str | Path | None) -> Path:
    """Where ``entry``'s mesh is: in the dev-set folder, or for a reference (not a copy) in place under ``shared``."""
    if entry.source != "reference" or entry.copy_of is not None:
        return Path(folder) / entry.path
    if shared is None:
        raise DevsetError(f"{entry.name}: a reference object, read from the shared folder, which is not available")
    return Path(shared) / entry.path


def select(entries: list[Entry], split: str = "test", copies: bool = True) -> list[Entry]:
    """The entries of ``split`` ('val', 'test' or 'all'), with or without the rotated/scaled copies."""
    if split not in (*SPLITS, "all"):
        raise DevsetError(f"dev set: split must be val, test or all, got {split!r}")
    return [e for e in entries if split in ("all", e.split) and (copies or e.copy_of is None)]
