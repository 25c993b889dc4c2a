"""Seeded edits of a script, like a user in the live editor: nudging one number, or restructuring statements."""

from __future__ import annotations

import ast
import random
import re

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


STRUCTURAL_EDITS = ("delete", "duplicate", "swap", "move", "rename", "insert")


def structural_edit(source: str, rng: random.Random, kind: str | None = None) -> str:
    """Change the statement list like a user restructuring a script: ``kind`` (drawn when None) is one of
    ``STRUCTURAL_EDITS``: delete / duplicate / move a scene statement, swap two neighbours, rename one
    object everywhere, or insert a new cube (named like an existing object half of the time)."""
    lines = source_lines(source)
    spans = [(n.lineno - 1, n.end_lineno) for n in ast.parse(source).body
             if isinstance(n, ast.Expr) and isinstance(n.value, ast.Call) and isinstance(n.value.func, ast.Name)
             and n.value.func.id != "delete_all"]
    if not spans:
        raise ValueError("structural_edit(): the script has no scene statement to edit")
    kind = kind or rng.choice(STRUCTURAL_EDITS)
    names = sorted(set(re.findall(r"name\w*\s*=\s*'([^']+)'", source)))
    pick = rng.choice(spans)
    chunk = [*lines[pick[0]:pick[1]]]
    chunk[-1] = chunk[-1] if chunk[-1].endswith(("\n", "\r")) else chunk[-1] + "\n"
    if kind == "delete":
        return "".join(lines[:pick[0]] + lines[pick[1]:])
    if kind == "duplicate":
        at = rng.choice(spans)[1]
        return "".join(lines[:at] + chunk + lines[at:])
    if kind == "move":
        rest = lines[:pick[0]] + lines[pick[1]:]
        at = rng.choice([s if s < pick[0] else s - (pick[1] - pick[0]) for s, _ in spans if s != pick[0]] or [0])
        return "".join(rest[:at] + chunk + rest[at:])
    if kind == "swap":
        if len(spans) < 2:
            return structural_edit(source, rng, "delete")
        i = rng.randrange(len(spans) - 1)
        (a1, b1), (a2, b2) = spans[i], spans[i + 1]
        return "".join(lines[:a1] + lines[a2:b2] + lines[b1:a2] + lines[a1:b1] + lines[b2:])
    if kind == "rename":
        if not names:
            raise ValueError("structural_edit(): the script names no object to rename")
        old = rng.choice(names)
        return source.replace(f"'{old}'", f"'{old}_renamed'")
    if kind == "insert":
        name = rng.choice(names) if names and rng.random() < 0.5 else "inserted"
        at = rng.choice(spans)[rng.choice((0, 1))]
        loc = [round(rng.uniform(-1, 1), 3) for _ in range(3)]
        cube = f"create_primitive(name={name!r}, primitive_type='cube', location={loc}, scale=[0.1, 0.1, 0.1])\n"
        return "".join(lines[:at] + [cube] + lines[at:])
    raise ValueError(f"structural_edit(): argument 'kind' must be one of {STRUCTURAL_EDITS}, got {kind!r}")
