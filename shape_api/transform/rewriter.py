"""transform_code: rewrite a shape-API script so that it builds its shape moved by a similarity.

The rewriter walks the script's top-level calls in order and keeps, per scene object, its *local frame map*
G: the similarity from the object's local coordinates in the original script to its local coordinates in the
transformed one (identity when the object's own transform carries the similarity; the similarity itself, or
its linear part, when the geometry was baked into the data). Local-unit parameters (bevel widths, array
offsets, weld thresholds) are mapped through G, world-space ones (locations, control points, deform frames)
through the similarity. Each function's rule lives in :mod:`shape_api.transform.rules`; where a call's
parameters cannot express the transformed shape, the rule keeps the call as it is and places its result
with ``transform_object`` (and, for operations, undoes the similarity around the call), so the shape is
always exact.
"""

from __future__ import annotations

import ast
import math
from collections.abc import Sequence

import numpy as np

from shape_api.api import PURE_FUNCTIONS

from .context import Context, Statement
from .rotations import Similarity
from .rules import RULES, profile_roles, round_sweeps
from .source import SIGNATURES, TransformError, bind_call, evaluate, format_call

# Calls whose results are values the transform cannot follow (the header imports radians).
_VALUE_CALLS = PURE_FUNCTIONS | {"radians"}


def _parse(code: str) -> list[ast.stmt]:
    try:
        return ast.parse(code).body
    except SyntaxError as exc:
        raise TransformError(f"line {exc.lineno}: syntax error: {exc.msg}") from None


def _bind_all(body: list[ast.stmt]) -> list[Statement]:
    variables: dict[str, object] = {}
    objects: dict[str, str] = {}
    out = []
    for node in body:
        line = node.lineno
        call = None
        if isinstance(node, (ast.Import, ast.ImportFrom, ast.Pass)) or (
                isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)):
            pass
        elif isinstance(node, (ast.Expr, ast.Assign)) and isinstance(node.value, ast.Call):
            func = node.value.func
            fname = func.id if isinstance(func, ast.Name) else None
            if fname in _VALUE_CALLS:
                raise TransformError(f"line {line}: the result of {fname}() would not follow the transform; "
                                     "write its values out")
            if fname not in SIGNATURES:
                raise TransformError(f"line {line}: cannot transform a call to {ast.unparse(func)}() "
                                     "(not a shape-API function)")
            call = bind_call(node.value, variables, objects, line)
            if isinstance(node, ast.Assign):
                target = _single_target(node)
                created = call.args.get("name", call.args.get("obj"))
                if isinstance(created, str):
                    objects[target] = created
        elif isinstance(node, ast.Assign):
            variables[_single_target(node)] = evaluate(node.value, variables, line)
        else:
            raise TransformError(f"line {line}: cannot transform a {type(node).__name__} statement "
                                 "(scripts must be straight-line API calls)")
        out.append(Statement(node, call))
    return out


def _single_target(node: ast.Assign) -> str:
    if len(node.targets) != 1 or not isinstance(node.targets[0], ast.Name):
        raise TransformError(f"line {node.lineno}: only 'name = value' assignments can be transformed")
    return node.targets[0].id


def _splice(code: str, statements: list[Statement], digits: int) -> str:
    lines = code.splitlines()
    out: list[str] = []
    cursor = 0
    for st in statements:
        node = st.node
        start, end = node.lineno - 1, node.end_lineno  # type: ignore[operator]
        if start < cursor:
            raise TransformError(f"line {node.lineno}: one statement per line, please (found two on this line)")
        out.extend(lines[cursor:start])
        text = "\n".join(lines[start:end])
        if st.call is not None and st.call.changes:
            call_node = st.call.node
            head = lines[call_node.lineno - 1][:call_node.col_offset]
            tail = lines[call_node.end_lineno - 1][call_node.end_col_offset:]  # type: ignore[index]
            text = head + format_call(st.call, code, digits) + tail
        out.extend(st.before)
        out.append(text)
        out.extend(st.after)
        cursor = end
    out.extend(lines[cursor:])
    return "\n".join(out) + ("\n" if code.endswith("\n") else "")


def transform_code(code: str, R: np.ndarray, T: Sequence[float], s: float, digits: int = 10,
                   tolerance: float = 0.0) -> str:
    """A script building ``code``'s shape mapped by ``x ↦ s·R·x + T`` (R a proper rotation, s > 0).

    Numbers are written with ``digits`` significant digits. Comments and untouched calls keep their text.
    ``tolerance`` (a length in the output's units) is how far a call whose arguments express the transformed
    shape only approximately (a revolve under a scale) may move its surface to be rewritten rather than placed;
    0 keeps every call exact. A placed call gets a comment saying why.
    Raises TransformError naming the line for scripts that are not straight-line calls with literal values.
    """
    sim = Similarity(R, T, s)
    statements = _bind_all(_parse(code))
    round_at = round_sweeps(statements)
    ctx = Context(sim, digits, profile_roles(statements, sim, round_at, tolerance), round_at, tolerance)
    for index, st in enumerate(statements):
        if st.call is None:
            continue
        ctx.index, ctx.statement = index, st
        RULES[st.call.func](st.call, ctx)
    return _splice(code, statements, digits)


def length_arguments(code: str) -> set[tuple[int, str]]:
    """(line, parameter) of every argument of ``code``'s calls that is a length: it doubles when the shape is
    scaled by 2 (locations, sizes, radii, control points, thicknesses, offsets). Everything else (rotations,
    factors, angles, counts, arguments of calls that are placed rather than rewritten) is dimensionless.
    Raises TransformError as :func:`transform_code` does."""
    sim = Similarity(np.eye(3), np.zeros(3), 2.0)
    statements = _bind_all(_parse(code))
    round_at = round_sweeps(statements)
    ctx = Context(sim, 10, profile_roles(statements, sim, round_at, math.inf), round_at, math.inf)
    lengths = set()
    for index, st in enumerate(statements):
        if st.call is None:
            continue
        ctx.index, ctx.statement = index, st
        RULES[st.call.func](st.call, ctx)
        for param, new in st.call.changes.items():
            if param in st.call.args and _doubled(st.call.args[param], new):
                lengths.add((st.call.line, param))
    return lengths


def _doubled(old: object, new: object) -> bool:
    if isinstance(old, bool) or isinstance(new, bool):
        return False
    if isinstance(old, int | float) and isinstance(new, int | float):
        return math.isclose(float(new), 2.0 * float(old), rel_tol=1e-9, abs_tol=1e-300)
    if isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        return all(_doubled(a, b) for a, b in zip(old, new, strict=True))
    return False
