"""Parsing an edited script by re-parsing only the top-level statement the edit is in.

The studio's commonest edit changes one number: parsing and compiling the whole script again for it took 2.5 of
the host side's 4 ms per armchair edit (87 lines). When the lines that differ from the last script that parsed
and compiled lie inside one top-level statement (which shares none of its lines with another statement) and
the line count is the same, that statement's lines are parsed alone and put in place of the old statement: the
same tree as parsing the whole script, since the lines before it are unchanged and end where a statement may
start, and the lines after it are unchanged and start where one may. Anything else (a new or removed line, an
edit between statements or across two, a statement that no longer parses alone, a ``from __future__`` import
or a module-level ``global``/``nonlocal``, which tie statements together) is parsed whole by the caller.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass

from shape_api.executor.statements import source_lines


@dataclass(frozen=True)
class Reparsed:
    """The edited script's tree; ``index`` is the one statement parsed anew (compiling it alone suffices)."""

    tree: ast.Module
    index: int


def _binding(node: ast.stmt) -> bool:
    """A statement whose meaning or validity depends on the rest of the module."""
    return isinstance(node, ast.Global | ast.Nonlocal) or (isinstance(node, ast.ImportFrom)
                                                           and node.module == "__future__")


def reparse(old_source: str, old_tree: ast.Module, new_source: str, filename: str) -> Reparsed | None:
    """``new_source``'s tree from ``old_tree`` (the tree of ``old_source``) with the one statement the edit is in
    parsed again, or None when the edit is not inside one statement. A SyntaxError of the statement alone is
    not raised (None: the whole script's parse names the error)."""
    old_lines, new_lines = source_lines(old_source), source_lines(new_source)
    if len(old_lines) != len(new_lines) or old_source == new_source:
        return None
    first = next(i for i, (a, b) in enumerate(zip(old_lines, new_lines, strict=True)) if a != b) + 1
    last = len(old_lines) - next(i for i, (a, b) in enumerate(zip(reversed(old_lines), reversed(new_lines),
                                                                      strict=True)) if a != b)
    body = old_tree.body
    index = next((i for i, node in enumerate(body) if node.lineno <= first and last <= node.end_lineno), None)
    if index is None or any(_binding(node) for node in body):
        return None
    node = body[index]
    if node.col_offset != 0 or (index > 0 and body[index - 1].end_lineno >= node.lineno) or \
            (index + 1 < len(body) and body[index + 1].lineno <= node.end_lineno):
        return None  # it shares a line with another statement (``a(); b()``)
    text = "".join(new_lines[node.lineno - 1:node.end_lineno])
    try:
        alone = ast.parse(text, filename)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return None
    if len(alone.body) != 1 or _binding(alone.body[0]):
        return None
    statement = ast.increment_lineno(alone, node.lineno - 1).body[0]
    return Reparsed(ast.Module(body=[*body[:index], statement, *body[index + 1:]], type_ignores=[]), index)
