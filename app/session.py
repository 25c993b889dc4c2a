"""The studio's document, without Qt: the script and its files, the input points, the last good run and its
parts, the selection, the reconstruction's options and state, and the wording of what went wrong."""

from __future__ import annotations

import io
import time
import tokenize
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from app import code_blocks
from inference.registry import METHODS
from inference.up_axis import AXES as UP_AXES
from shape_api.program import render_header

if TYPE_CHECKING:  # the engine's result types; the studio imports the engine itself only to run it
    from inference.reconstruct import Candidate, ReconstructedPart, Reconstruction

Color = tuple[float, float, float]

NEW_SCRIPT = render_header() + "\n# part_1: box\ncreate_primitive(name='box_1', " \
             "primitive_type='cube', location=[0.0, 0.0, 0.0], scale=[0.5, 0.5, 0.5])\n"
_ERROR_EXTRA = {"timeout": " — the script ran too long; the worker was restarted, your code is intact.",
                "memory": " — the script used too much memory; the worker was restarted, your code is intact.",
                "crash": " — Blender crashed; the worker was restarted, your code is intact."}


_NUMBER_CHARS = frozenset("0123456789.eE+-_jJxXoObBaAcCdDfF")


def _common_prefix(a: str, b: str, limit: int) -> int:
    """Length of the longest common prefix of ``a`` and ``b``, at most ``limit`` (binary search over slices)."""
    low, high = 0, limit
    while low < high:
        mid = (low + high + 1) // 2
        if a[:mid] == b[:mid]:
            low = mid
        else:
            high = mid - 1
    return low


def _common_suffix(a: str, b: str, limit: int) -> int:
    low, high = 0, limit
    while low < high:
        mid = (low + high + 1) // 2
        if a[len(a) - mid:] == b[len(b) - mid:]:
            low = mid
        else:
            high = mid - 1
    return low


def _number_token_at(text: str, start: int, end: int) -> bool:
    """Whether characters ``start:end`` of ``text`` lie inside one NUMBER token of their line (a ``# part_i:``
    comment, a string or a name is another token)."""
    line_start = text.rfind("\n", 0, start) + 1
    line_end = text.find("\n", end)
    line = text[line_start:len(text) if line_end < 0 else line_end]
    first, last = start - line_start, end - line_start
    try:
        for token in tokenize.generate_tokens(io.StringIO(line).readline):
            if token.start[0] != 1 or token.start[1] > last:
                break
            if token.type == tokenize.NUMBER and token.start[1] <= first and last <= token.end[1]:
                return True
    except (tokenize.TokenError, SyntaxError):
        return False
    return False


def number_edit(old: str, new: str) -> bool:
    """Whether ``new`` differs from ``old`` only inside one number literal — the part blocks are then the same (the
    studio's commonest edit: a customizer value, a typed digit), so the script need not be parsed again."""
    limit = min(len(old), len(new))
    head = _common_prefix(old, new, limit)
    tail = _common_suffix(old, new, limit - head)
    removed, added = old[head:len(old) - tail], new[head:len(new) - tail]
    if old == new or not set(removed) | set(added) <= _NUMBER_CHARS:
        return False
    return _number_token_at(old, head, len(old) - tail) and _number_token_at(new, head, len(new) - tail)


def error_status(result: Any) -> tuple[str, str]:
    """One status line for a failed run (at most ~320 characters) and the whole text for its tool tip."""
    err = result.error
    where = f" at line {err.line}" if err.line else ""
    text = f"{err.type}: {err.message}"
    summary = " ".join(text.split())  # one line: a worker log tail must not grow the status bar
    if len(summary) > 160:
        summary = summary[:157] + "…"
    return (f"✗ {err.kind} error{where}: {summary.rstrip('.')}.{_ERROR_EXTRA.get(err.kind, '')} "
            "Showing the last good meshes.", text)


@dataclass
class ReconstructOptions:
    up: str = "y"
    budget_s: float = 20.0
    method: str = "hybrid"
    normalized: bool = False  # write the program in the normalised frame instead of the input's units

    def __post_init__(self) -> None:
        if self.up not in UP_AXES:
            raise ValueError(f"up axis must be one of {', '.join(UP_AXES)}, got {self.up!r}")
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {', '.join(METHODS)}, got {self.method!r}")
        if not self.budget_s > 0:
            raise ValueError(f"time budget must be a positive number of seconds, got {self.budget_s!r}")


@dataclass
class ReconstructionState:
    """The state of the last or running reconstruction of the session's points (the engine's result is an
    ``inference.reconstruct.Reconstruction``)."""

    running: bool = False
    started: float = 0.0
    stage: str = ""
    fraction: float = 0.0
    solved: list[ReconstructedPart] = field(default_factory=list)  # in the order they arrived
    result: Reconstruction | None = None
    chosen: dict[str, Candidate] = field(default_factory=dict)  # part name -> the Candidate that replaced its fit

    def begin(self) -> None:
        self.running, self.started, self.stage, self.fraction = True, time.monotonic(), "starting", 0.0
        self.solved, self.result, self.chosen = [], None, {}

    def progress(self, stage: str, fraction: float, part: ReconstructedPart | None = None) -> None:
        self.stage, self.fraction = stage, fraction
        if part is not None and all(p.name != part.name for p in self.solved):
            self.solved.append(part)

    def finish(self, result: Reconstruction | None) -> None:
        self.running = False
        if result is not None:
            self.result = result

    def status(self) -> str:
        """``stage — part i of n — 12 s`` for the status bar."""
        text = self.stage or "reconstructing"
        if self.solved:
            text += f" — {len(self.solved)} part{'s' if len(self.solved) != 1 else ''} solved"
        return f"{text} — {time.monotonic() - self.started:.0f} s"

    def fit_of(self, name: str) -> tuple[str, float] | None:
        """(family, CD) of part ``name`` as it stands: the chosen candidate's, else the engine's; None if unknown."""
        part = self.part(name)
        if part is None:
            return None
        used = self.chosen.get(part.name, part)
        return used.family, float(used.cd)

    def part(self, name: str) -> ReconstructedPart | None:
        """The ReconstructedPart called ``name`` (also matching Blender's ``.001`` duplicates), or None."""
        parts = self.result.parts if self.result is not None else self.solved
        base = code_blocks.base_name(name)
        return next((p for p in parts if p.name in (name, base)), None)


class Session:
    """One document: everything the window shows, minus the widgets. ``palette(i)`` is the colour of the i-th
    part the document meets (the window passes the viewer's)."""

    def __init__(self, palette: Callable[[int], Color]) -> None:
        self.palette = palette
        self.script_path: Path | None = None
        self.points_path: Path | None = None
        self.untitled = "untitled"
        self.dirty = False  # modified outside the editor's undo history (recovered text)
        self.points: np.ndarray | None = None
        self.normals: np.ndarray | None = None
        self.part_ids: np.ndarray | None = None  # the input's proposed parts (a mesh's pieces), or None
        self.last_result: Any = None
        self.good_script: str | None = None
        self.parts: dict[str, Any] = {}  # name -> Part of the last successful run
        self.colors: dict[str, Color] = {}
        self.hidden: set[str] = set()
        self.blocks: list[code_blocks.CodeBlock] = []
        self._parsed: str | None = None  # the text the blocks were parsed from
        self.selection: str | None = None
        self.chamfer: dict[str, float] = {}
        self.alignment: Any = None  # inference.comparison.Alignment applied to the shown points, or None
        self.reconstruction = ReconstructionState()

    # script
    def load(self, text: str, path: Path | None) -> None:
        self.script_path, self.untitled, self.dirty = path, "untitled", False
        self.parse(text)

    def parse(self, text: str) -> bool:
        """Refresh the part blocks; a script that does not parse keeps the previous ones (False). A text that
        differs from the last parsed one only inside a number keeps its blocks without a parse."""
        if text == self._parsed or (self._parsed is not None and number_edit(self._parsed, text)):
            self._parsed = text
            return True
        try:
            self.blocks = code_blocks.parse_blocks(text)
        except SyntaxError:
            return False
        self._parsed = text
        return True

    def title(self, modified: bool, app_name: str) -> str:
        name = self.script_path.name if self.script_path else self.untitled
        return f"{name}{'*' if modified else ''} — {app_name}"

    # points
    def set_points(self, points: np.ndarray, path: Path | None, normals: np.ndarray | None = None,
                   part_ids: np.ndarray | None = None) -> None:
        self.points = np.asarray(points, dtype=np.float32)
        self.normals = None if normals is None else np.asarray(normals, dtype=np.float32)
        self.part_ids = part_ids
        self.points_path, self.alignment = path, None

    def shown_points(self) -> np.ndarray | None:
        """The input points as drawn: aligned to the program when an alignment was fitted."""
        if self.points is None or self.alignment is None:
            return self.points
        return self.alignment.apply(self.points)

    # runs
    def take_result(self, result: Any, script: str) -> bool:
        """Record a run; True when it succeeded and its parts replace the shown ones."""
        self.last_result = result
        if not result.ok:
            return False
        self.good_script = script
        self.parts = dict(result.parts)
        for name in self.parts:
            self.color_part(name)
        self.hidden &= set(self.parts)
        return True

    def color_part(self, name: str) -> Color:
        """``name``'s colour, the palette's next one when the part is new."""
        if name not in self.colors:
            self.colors[name] = self.palette(len(self.colors))
        return self.colors[name]

    def meshes(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        return {n: (p.vertices, p.faces) for n, p in self.parts.items()}

    def code_order(self, names: list[str]) -> list[str]:
        """``names`` in the order their blocks appear in the code (unmatched ones last)."""
        def key(name: str) -> tuple[int, str]:
            block = code_blocks.block_for_part(self.blocks, name)
            return (block.start_line if block else 1 << 30, name)

        return sorted(names, key=key)

    def parts_at_line(self, line: int) -> tuple[code_blocks.CodeBlock | None, list[str]]:
        block = code_blocks.block_at_line(self.blocks, line)
        return block, code_blocks.parts_of_block(block, list(self.parts)) if block else []

    def block_body(self, text: str, part: str) -> tuple[int, int]:
        """The 1-based first and last line of ``part``'s block body (after its ``# part_i:`` comment; last <
        first when the block is only its comment). ValueError when no block makes the part."""
        self.parse(text)
        block = code_blocks.block_for_part(self.blocks, part)
        if block is None:
            raise ValueError(f"no '# part_i:' block in the script makes {part!r}")
        return block.start_line + 1, block.end_line

    # export
    def inputs(self) -> set[Path]:
        """The files this session read: an export must never default to one of them."""
        return {p.resolve() for p in (self.script_path, self.points_path) if p is not None}

    def export_default(self, folder: Path, suffix: str = "glb") -> Path:
        """``<name>_edited.<suffix>`` in ``folder`` (numbered when that is an input of the session)."""
        stem = (self.script_path or self.points_path or Path("object")).stem
        inputs = self.inputs()
        for k in range(1, 1000):
            name = f"{stem}_edited.{suffix}" if k == 1 else f"{stem}_edited_{k}.{suffix}"
            if (folder / name).resolve() not in inputs:
                return folder / name
        raise ValueError(f"no free export name for {stem!r} in {folder}")

