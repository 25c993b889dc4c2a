"""What a MeshCoder program looks like (no bpy, no Qt): the script header and the frame it records,
``# object name:`` / ``# part_i: label`` blocks (parsed and rendered), part and object names, number formatting, and
the numeric literals of its calls.

A program::

    import bpy
    from math import radians, pi
    from bpy_lib import *
    # up: z
    # units: m

    delete_all()

    # object name: chair
    # part_1: seat
    create_primitive(name='seat_1', ...)

    # part_2: leg
    ...

The ``# up:`` / ``# units:`` lines record the frame the numbers are written in: the up axis (one of
``UP_AXES``) and the length unit (free text, ``input`` for the input file's own units). Without them a program
is in the published convention: Y up, normalised (longest side about 1).

The part object of block ``i`` is named ``<label>_<i>``, its helper objects ``<stem>_<i>``; Blender names
duplicates ``<name>.001``. Literal offsets are UTF-8 byte offsets into the script (what ``ast`` column offsets
and Scintilla positions count). Lines are 1-based.
"""

from __future__ import annotations

import ast
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import Protocol

import numpy as np

from shape_api.api import RESET_FUNCTION
from shape_api.script_limits import parse_script

_IMPORTS = "import bpy\nfrom math import radians, pi\nfrom bpy_lib import *\n"
UP_AXES = ("y", "-y", "z", "-z", "x", "-x")
PUBLISHED_UP = "y"

_PART_COMMENT = re.compile(r"^\s*#\s*part_(\d+)\s*:\s*(.*?)\s*$")
_DUPLICATE_SUFFIX = re.compile(r"\.\d{3,}$")
_PART_NUMBER = re.compile(r"^(.*?)_\d+$")
_IMPORT_LINE = re.compile(r"\s*(import |from \S+ import )")
_FRAME_COMMENT = re.compile(r"^\s*#\s*(up|units)\s*:\s*(.*?)\s*$")


# --- the header --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ProgramFrame:
    """The frame a program's numbers are written in: its up axis and length unit (None: normalised)."""

    up: str = PUBLISHED_UP
    units: str | None = None

    @property
    def published(self) -> bool:
        """Whether this is the published convention (Y up, normalised), which the header leaves unsaid."""
        return self.up == PUBLISHED_UP and self.units is None


def check_up(up: str) -> str:
    """``up`` as one of UP_AXES (``+z`` and ``Z`` read as ``z``); ValueError naming the value otherwise."""
    key = str(up).strip().lower().lstrip("+")
    if key not in UP_AXES:
        raise ValueError(f"up axis {up!r} is not one of {', '.join(UP_AXES)}")
    return key


def render_header(frame: ProgramFrame | None = None) -> str:
    """The script header: the imports, the frame lines (none for the published convention), ``delete_all()``."""
    frame = frame or ProgramFrame()
    lines = [] if frame.up == PUBLISHED_UP else [f"# up: {check_up(frame.up)}"]
    if frame.units is not None:
        if not str(frame.units).strip() or "\n" in str(frame.units):
            raise ValueError(f"units must be one line of text, got {frame.units!r}")
        lines.append(f"# units: {str(frame.units).strip()}")
    return _IMPORTS + "".join(line + "\n" for line in lines) + f"\n{RESET_FUNCTION}()\n"


HEADER = render_header()  # the published convention's header


def parse_frame(source: str) -> ProgramFrame:
    """The frame recorded in ``source``'s header (the comments before its first call); ValueError naming the line
    for an up axis that is not one of UP_AXES."""
    up, units = PUBLISHED_UP, None
    for number, line in enumerate(source.splitlines(), 1):
        stripped = line.strip()
        if stripped.startswith(f"{RESET_FUNCTION}(") or stripped.startswith("# part_") \
                or (stripped and not stripped.startswith("#") and not _IMPORT_LINE.match(line)):
            break
        match = _FRAME_COMMENT.match(line)
        if match and match.group(1) == "up":
            try:
                up = check_up(match.group(2))
            except ValueError as exc:
                raise ValueError(f"line {number}: {exc}") from None
        elif match:
            units = match.group(2) or None
    return ProgramFrame(up, units)


# --- names -------------------------------------------------------------------------------------------------

def part_name(label: str, index: int) -> str:
    """The object name of part ``index`` (1-based) labelled ``label``: ``leg``, 3 -> ``leg_3``."""
    return f"{label}_{index}"


def base_name(name: str) -> str:
    """``name`` without Blender's duplicate suffix (``leg_3.001`` -> ``leg_3``)."""
    return _DUPLICATE_SUFFIX.sub("", name)


def name_stem(name: str) -> str:
    """``name`` without its part number (``circle_3`` -> ``circle``; a name without one is its own stem)."""
    match = _PART_NUMBER.match(name)
    return match.group(1) if match else name


# --- blocks ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class CodeBlock:
    index: int
    label: str
    start_line: int
    end_line: int
    names: tuple[str, ...]  # the object names its calls give (``name=`` literals, or first positional strings)

    def contains(self, line: int) -> bool:
        return self.start_line <= line <= self.end_line


def _call_names(call: ast.Call) -> list[str]:
    values: list[ast.expr] = [kw.value for kw in call.keywords if kw.arg == "name"]
    if not values and call.args:
        values = [call.args[0]]
    names: list[str] = []
    for value in values:
        try:
            lit = ast.literal_eval(value)
        except ValueError:
            continue
        if isinstance(lit, str):
            names.append(lit)
        elif isinstance(lit, list | tuple):
            names += [n for n in lit if isinstance(n, str)]
    return names


def _statement_names(stmt: ast.stmt) -> list[str]:
    return [n for node in ast.walk(stmt) if isinstance(node, ast.Call) for n in _call_names(node)]


def parse_blocks(source: str) -> list[CodeBlock]:
    """The part blocks of ``source``: each runs from its ``# part_`` comment to the line before the next one
    (trailing blank lines excluded). A script without part comments gets one block per naming statement.

    Raises SyntaxError when the script does not parse.
    """
    tree = parse_script(source)
    lines = source.splitlines()
    heads = [(i + 1, m) for i, line in enumerate(lines) if (m := _PART_COMMENT.match(line))]
    stmts = [(s.lineno, s.end_lineno or s.lineno, _statement_names(s)) for s in tree.body]
    if not heads:
        return [CodeBlock(k + 1, names[-1], first, last, tuple(names))
                for k, (first, last, names) in enumerate(s for s in stmts if s[2])]
    blocks = []
    for k, (line, match) in enumerate(heads):
        stop = heads[k + 1][0] - 1 if k + 1 < len(heads) else len(lines)
        while stop > line and not lines[stop - 1].strip():
            stop -= 1
        names = [n for first, _, ns in stmts if line <= first <= stop for n in ns]
        blocks.append(CodeBlock(int(match.group(1)), match.group(2), line, stop, tuple(names)))
    return blocks


def block_code(source: str, block: CodeBlock) -> str:
    """The calls of ``block`` (its lines after the ``# part_`` comment)."""
    return "\n".join(source.splitlines()[block.start_line:block.end_line])


def script_body(code: str) -> str:
    """The calls of a script: what follows its ``delete_all()`` line (all but import lines and the header's frame
    lines if it has none)."""
    lines = code.splitlines()
    for i, line in enumerate(lines):
        if line.strip() == f"{RESET_FUNCTION}()":
            return "\n".join(lines[i + 1:]).strip("\n")
    return "\n".join(line for line in lines
                     if not _IMPORT_LINE.match(line) and not _FRAME_COMMENT.match(line)).strip("\n")


def render_program(blocks: Sequence[tuple[str, str]], object_name: str | None = None,
                   frame: ProgramFrame | None = None) -> str:
    """A runnable program from ``(label, code)`` blocks numbered 1.. in order: the header (recording ``frame``),
    then (for an object) ``# object name:`` and one ``# part_i: label`` block each. Without ``object_name`` (a lone
    part) the code follows the header with no comments."""
    header = render_header(frame)
    if object_name is None:
        return header + "\n" + "\n".join(code for _, code in blocks) + "\n"
    parts = [f"# part_{i}: {label}\n{code}" for i, (label, code) in enumerate(blocks, 1)]
    return header + f"\n# object name: {object_name}\n" + "\n\n".join(parts) + "\n"


def with_frame(code: str, frame: ProgramFrame) -> str:
    """``code`` with its header replaced by the one recording ``frame`` (the calls and comments after it kept)."""
    return render_header(frame) + "\n" + script_body(code) + "\n"


# --- numbers -----------------------------------------------------------------------------------------------

def format_number(value: float, digits: int = 3, style: str = "short") -> str:
    """Literal text of a float, -0 written as ``0.0``; ValueError for a non-finite value.

    ``style``: ``"short"`` (the synthesised scripts): ``digits`` decimals, or ``digits`` significant digits below
    0.1; ``"significant"`` (transformed code): ``digits`` significant digits; ``"decimals"`` (the studio's
    sliders): at most ``digits`` decimals and at least one.
    """
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"cannot write non-finite value {value!r} into the script")
    if style == "short":
        text = repr(round(x, digits) if abs(x) >= 0.1 else float(f"{x:.{digits}g}"))
    elif style == "significant":
        text = f"{x:.{digits}g}"
        text = text if "e" in text or "." in text else text + ".0"
    elif style == "decimals":
        text = f"{round(x, digits):.{digits}f}".rstrip("0")
        text = text + "0" if text.endswith(".") else text
    else:
        raise ValueError(f"format_number(): style must be 'short', 'significant' or 'decimals', got {style!r}")
    return "0.0" if float(text) == 0 else text


def format_step(value: float, step: float) -> str:
    """Literal text of ``value`` rounded to a multiple of the power of ten at or below ``step`` (the precision the
    data supports): fixed decimals (``0.735`` for a step of 0.001, ``740.0`` for 10), scientific notation where
    fixed decimals would be long (``7.35e-10``); -0 written as ``0.0``. ValueError for a non-finite value or a
    step that is not positive."""
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"cannot write non-finite value {value!r} into the script")
    if not (math.isfinite(step) and step > 0):
        raise ValueError(f"format_step(): step must be a positive number, got {step!r}")
    decimals = -math.floor(math.log10(step) + 1e-9)
    rounded = round(x, decimals)
    return "0.0" if rounded == 0 else repr(rounded)  # repr: the shortest text that reads back the same float


def format_value(value: object, digits: int = 3, style: str = "short") -> str:
    """Python source for a plain value: str, bool, None, int, float or (nested) sequences / arrays of them."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, str) or value is None or isinstance(value, bool):
        return repr(value)
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        return format_number(value, digits, style)
    if isinstance(value, Sequence):
        return "[" + ", ".join(format_value(v, digits, style) for v in value) + "]"
    raise TypeError(f"cannot write a {type(value).__name__} into a script: {value!r}")


# --- numeric literals --------------------------------------------------------------------------------------

# Arguments that count things: integer literals (a trailing ``_<k>`` as in ``count_2`` is ignored).
INTEGER_ARGS = frozenset({
    "segments", "vertices", "number_cuts", "resolution", "sides", "count", "turns", "bevel_segments", "segs",
    "x_subdivisions", "y_subdivisions", "num_points", "n_cuts", "repeat", "levels", "handle_type",
})


class PositionalNames(Protocol):
    def positional_names(self) -> list[str]: ...


@dataclass(frozen=True)
class NumericLiteral:
    arg: str  # keyword name, or the parameter name a positional argument binds to (``arg<i>`` when unknown)
    index: tuple[int, ...]  # position inside nested lists: location[1] -> (1,)
    value: float
    integer: bool
    start: int  # byte range of the literal (a leading minus sign included)
    end: int
    text: str

    @property
    def label(self) -> str:
        return self.arg + "".join(f"[{i}]" for i in self.index)

    @property
    def written_as_float(self) -> bool:
        """Written as a float (``2.0``, ``-1e-3``), not as an integer (``2``)."""
        return isinstance(ast.literal_eval(self.text), float)


@dataclass(frozen=True)
class CallSite:
    func: str
    start: int
    end: int
    line: int
    literals: tuple[NumericLiteral, ...]


def is_integer_arg(name: str) -> bool:
    return re.sub(r"_\d+$", "", name) in INTEGER_ARGS


def line_starts(data: bytes) -> list[int]:
    """Byte offset of each line's start."""
    return [0] + [i + 1 for i, b in enumerate(data) if b == 0x0A]


def _to_bytes(source: str | bytes) -> bytes:
    return source.encode("utf-8") if isinstance(source, str) else source


def _func_name(node: ast.Call) -> str | None:
    if isinstance(node.func, ast.Name):
        return node.func.id
    if isinstance(node.func, ast.Attribute):
        return node.func.attr
    return None


def _number(node: ast.expr) -> float | int | None:
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        return node.value
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.UAdd):
        inner = _number(node.operand)
        if inner is not None:
            return -inner if isinstance(node.op, ast.USub) else inner
    return None


def _span(node: ast.expr, starts: list[int]) -> tuple[int, int]:
    return (starts[node.lineno - 1] + node.col_offset,
            starts[node.end_lineno - 1] + node.end_col_offset)  # type: ignore[index, operator]


def _literals(node: ast.expr, arg: str, index: tuple[int, ...], starts: list[int], data: bytes) -> list[NumericLiteral]:
    value = _number(node)
    if value is not None:
        start, end = _span(node, starts)
        return [NumericLiteral(arg, index, float(value), is_integer_arg(arg), start, end,
                               data[start:end].decode("utf-8"))]
    if isinstance(node, ast.List | ast.Tuple):
        out: list[NumericLiteral] = []
        for i, elt in enumerate(node.elts):
            out += _literals(elt, arg, (*index, i), starts, data)
        return out
    return []


def _site(node: ast.Call, starts: list[int], data: bytes, sig: PositionalNames | None) -> CallSite:
    names = sig.positional_names() if sig else []
    literals: list[NumericLiteral] = []
    for i, arg in enumerate(node.args):
        literals += _literals(arg, names[i] if i < len(names) else f"arg{i}", (), starts, data)
    for kw in node.keywords:
        if kw.arg is not None:
            literals += _literals(kw.value, kw.arg, (), starts, data)
    start, end = _span(node, starts)
    return CallSite(_func_name(node) or "?", start, end, node.lineno, tuple(literals))


def _named_calls(source: str | bytes) -> tuple[list[ast.Call], list[int], bytes] | None:
    data = _to_bytes(source)
    try:
        tree = parse_script(data)
    except (SyntaxError, ValueError):
        return None
    calls = [n for n in ast.walk(tree) if isinstance(n, ast.Call) and _func_name(n) is not None]
    return sorted(calls, key=lambda n: (n.lineno, n.col_offset)), line_starts(data), data


def call_sites(source: str | bytes, signatures: dict[str, PositionalNames] | None = None) -> list[CallSite]:
    """Every named call of ``source`` in source order, with its numeric literals; [] if the code does not parse.

    ``signatures`` (e.g. :data:`shape_api.api.API`) name the parameters positional literals bind to.
    """
    found = _named_calls(source)
    if found is None:
        return []
    calls, starts, data = found
    return [_site(c, starts, data, (signatures or {}).get(_func_name(c) or "")) for c in calls]


def call_at(source: str | bytes, offset: int,
            signatures: dict[str, PositionalNames] | None = None) -> CallSite | None:
    """The innermost named call whose source range holds byte ``offset``; None if none or the code does not parse."""
    found = _named_calls(source)
    if found is None:
        return None
    calls, starts, data = found
    best: ast.Call | None = None
    best_len = math.inf
    for node in calls:
        start, end = _span(node, starts)
        if start <= offset <= end and end - start < best_len:
            best, best_len = node, end - start
    if best is None:
        return None
    return _site(best, starts, data, (signatures or {}).get(_func_name(best) or ""))


def replace_literal(source: str, literal: NumericLiteral, text: str) -> str:
    """``source`` with only ``literal`` replaced by ``text``; ValueError when the script no longer holds it there."""
    return replace_literals(source, [(literal, text)])


def replace_literals(source: str, edits: Sequence[tuple[NumericLiteral, str]]) -> str:
    """``source`` with each (literal, text) of ``edits`` (literals of this source, none overlapping) replaced;
    ValueError when the script no longer holds one of them there."""
    data = _to_bytes(source)
    out, cursor = [], 0
    for literal, text in sorted(edits, key=lambda edit: edit[0].start):
        current = data[literal.start:literal.end].decode("utf-8", errors="replace")
        if current != literal.text:
            raise ValueError(f"the script changed: expected {literal.text!r} for {literal.label} at byte "
                             f"{literal.start}, found {current!r}")
        out += [data[cursor:literal.start], text.encode("utf-8")]
        cursor = literal.end
    out.append(data[cursor:])
    return b"".join(out).decode("utf-8")


# --- program size ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ProgramStats:
    literals: int  # numeric constants anywhere in the script (``-0.5`` is one)
    characters: int
    parts: int  # ``# part_i:`` blocks (naming statements in a script without them)
    calls: int  # named calls, header's reset call included

    def ratios(self, reference: ProgramStats) -> dict[str, float | None]:
        """Each figure over the reference program's (None where the reference has none)."""
        return {f.name: (getattr(self, f.name) / getattr(reference, f.name) if getattr(reference, f.name) else None)
                for f in fields(self)}


def program_stats(code: str) -> ProgramStats:
    """How big a program is for the designer who edits it. Raises SyntaxError when it does not parse."""
    tree = parse_script(code)
    numbers = [n for n in ast.walk(tree) if isinstance(n, ast.UnaryOp | ast.Constant) and _number(n) is not None]
    signs_taken = {id(n.operand) for n in numbers if isinstance(n, ast.UnaryOp)}  # ``-0.5`` counts once
    found = _named_calls(code)
    return ProgramStats(literals=sum(id(n) not in signs_taken for n in numbers), characters=len(code),
                        parts=len(parse_blocks(code)),
                        calls=len(found[0]) if found else 0)
