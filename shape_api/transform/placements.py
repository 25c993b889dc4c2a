"""Consecutive placements of one object written as one.

``transform_object(X, A)`` followed by ``transform_object(X, B)`` leaves X's matrix at ``B @ A @ M``, which is
``transform_object(X, B·A)``: a sweep placed in the caller's frame and then moved onto a congruent part (or
the other way round) carries one placement instead of two, with one "placed, not rewritten" comment. Only
adjacent statements are merged, each a ``transform_object`` of the same single name given as a string, with
``location`` / ``rotation`` / ``scale`` literals (a ``matrix`` form or a computed argument is left alone).
"""

from __future__ import annotations

import ast

import numpy as np

from .rotations import Similarity, quat_to_matrix
from .source import format_statement

_KEYS = ("location", "rotation", "scale")


def _placement(statement: ast.stmt) -> tuple[str, Similarity] | None:
    """(name, similarity) of a ``transform_object`` statement in the mergeable form, else None."""
    if not isinstance(statement, ast.Expr) or not isinstance(statement.value, ast.Call):
        return None
    call = statement.value
    if not isinstance(call.func, ast.Name) or call.func.id != "transform_object" or len(call.args) > 1:
        return None
    given = {k.arg: k.value for k in call.keywords}
    if call.args:
        if "name" in given:
            return None
        given["name"] = call.args[0]
    if set(given) - {"name", *_KEYS}:
        return None
    try:
        values = {k: ast.literal_eval(v) for k, v in given.items()}
        name = values.pop("name")
        rotation = values.get("rotation")
        R = np.eye(3) if rotation is None else quat_to_matrix(rotation)
        location = values.get("location") or [0.0, 0.0, 0.0]
        scale = 1.0 if values.get("scale") is None else values["scale"]
        return (name, Similarity(R, location, scale)) if isinstance(name, str) else None
    except (ValueError, TypeError, SyntaxError):
        return None


def merged_placements(code: str, digits: int = 6) -> str:
    """``code`` with each run of adjacent ``transform_object`` calls on one object written as one call (the
    comment lines inside the run dropped with its later calls); ``digits`` significant digits per number."""
    tree = ast.parse(code)
    lines = code.splitlines(keepends=True)
    edits: list[tuple[int, int, str]] = []  # (first line, last line, replacement), 1-based, inclusive
    body = tree.body
    i = 0
    while i < len(body):
        first = _placement(body[i])
        j = i + 1
        if first is not None:
            name, composed = first
            while j < len(body) and (nxt := _placement(body[j])) is not None and nxt[0] == name:
                composed = Similarity.from_matrix(nxt[1].matrix @ composed.matrix)
                j += 1
            if j > i + 1:
                indent = lines[body[i].lineno - 1][:body[i].col_offset]
                call = format_statement("transform_object", digits, name, **composed.placement())
                edits.append((body[i].lineno, body[j - 1].end_lineno, f"{indent}{call}\n"))
        i = j
    for start, end, text in reversed(edits):
        lines[start - 1:end] = [text]
    return "".join(lines)
