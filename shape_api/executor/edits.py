"""Seeded single-number edits of a script, like a user nudging one value in the live editor."""

from __future__ import annotations

import ast
import random

from shape_api.executor.statements import source_lines


def single_number_edit(source: str, rng: random.Random) -> str:
    """Change one numeric literal in a call argument: ints by ±1, floats by up to ±30 % (zero becomes 0.01)."""
    calls = [n for n in ast.parse(source).body
             if isinstance(n, ast.Expr) and isinstance(n.value, ast.Call) and (n.value.args or n.value.keywords)]
    constants = [c for stmt in calls for c in ast.walk(stmt)
                 if isinstance(c, ast.Constant) and type(c.value) in (int, float) and c.lineno == c.end_lineno]
    if not constants:
        raise ValueError("single_number_edit(): the script has no numeric call argument to edit")
    node = rng.choice(constants)
    if isinstance(node.value, int):
        new = repr(node.value + rng.choice((-1, 1)))
    else:
        new = repr(round(node.value * (1 + rng.uniform(-0.3, 0.3)) + (0.01 if node.value == 0 else 0), 4))
    lines = [line.encode("utf-8") for line in source_lines(source)]
    line = lines[node.lineno - 1]  # col offsets count UTF-8 bytes
    lines[node.lineno - 1] = line[:node.col_offset] + new.encode() + line[node.end_col_offset:]
    return b"".join(lines).decode("utf-8")
