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
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from .rotations import IDENTITY, Similarity
from .rules import RULES, profile_roles
from .signatures import PURE_HELPERS, SIGNATURES
from .source import Call, TransformError, bind_call, evaluate, format_call, format_statement


@dataclass
class Statement:
    node: ast.stmt
    call: Call | None
    before: list[str] = field(default_factory=list)
    after: list[str] = field(default_factory=list)


class Context:
    """What a rule sees: the similarity, the frame map of every object, and emitters for helper calls."""

    def __init__(self, sim: Similarity, digits: int, profile_roles: dict[tuple[int, str], bool]) -> None:
        self.sim = sim
        self.digits = digits
        self.frames: dict[str, np.ndarray] = {}
        self.profile_roles = profile_roles
        self.index = 0  # statement being rewritten
        self.statement: Statement | None = None

    # --- objects ---------------------------------------------------------------------------------------
    def frame(self, name: str, call: Call) -> np.ndarray:
        if not isinstance(name, str):
            raise TransformError(f"line {call.line}: {call.func}() needs an object name here, got {name!r}")
        if name not in self.frames:
            raise TransformError(f"line {call.line}: {call.func}() uses object {name!r}, which the script has "
                                 "not created at that point")
        return self.frames[name]

    def local_scale(self, name: str, call: Call) -> float:
        """How much local-unit lengths of ``name`` grow in the transformed script."""
        return float(np.cbrt(np.linalg.det(self.frame(name, call)[:3, :3])))

    def local_rotation_free(self, name: str, call: Call) -> bool:
        g = self.frame(name, call)[:3, :3]
        return bool(np.allclose(g / np.cbrt(np.linalg.det(g)), np.eye(3), atol=1e-12))

    def set_frame(self, names: str | Iterable[str], frame: np.ndarray) -> None:
        for n in [names] if isinstance(names, str) else names:
            self.frames[n] = frame

    def delete(self, names: str | Iterable[str]) -> None:
        for n in [names] if isinstance(names, str) else names:
            self.frames.pop(n, None)

    def profile_scaled(self, name: str) -> bool | None:
        """For a curve created by the current statement: True if a rewritten sweep uses it as its profile
        (scale it by s), False if a kept sweep does (leave it), None if it is not a profile (a path)."""
        return self.profile_roles.get((self.index, name))

    def curve_sim(self, name: str) -> Similarity | None:
        """The map a profile-less curve's data must go through (None: leave the call as it is)."""
        role = self.profile_scaled(name)
        if role is None:
            return self.sim
        return Similarity(np.eye(3), np.zeros(3), self.sim.s) if role else None

    def solidified(self, name: str, call: Call) -> np.ndarray:
        """Frame map after solidify baked rotation and scale: M when data sat at the world origin, else M's
        linear part (the origins correspond)."""
        g = self.frame(name, call)
        return g if np.linalg.norm(g[:3, 3]) > 1e-12 else self.sim.linear.matrix

    # --- emitters --------------------------------------------------------------------------------------
    def emit(self, where: str, func: str, *args: object, **kwargs: object) -> None:
        assert self.statement is not None
        getattr(self.statement, where).append(format_statement(func, self.digits, *args, **kwargs))

    def place(self, names: Sequence[str], sim: Similarity, where: str = "after") -> None:
        if names and not sim.identity:
            self.emit(where, "transform_object", _one_or_list(names), **sim.placement())

    def keep_and_place(self, call: Call, names: Sequence[str]) -> None:
        """Fallback for a creating call: run it unchanged, then move what it made by the similarity."""
        call.changes.clear()
        self.place(names, self.sim)
        self.set_frame(names, IDENTITY)

    def rebase_to_identity(self, name: str, call: Call) -> None:
        """Emit a rebase so that ``name``'s local data equals the original script's again (frame map I)."""
        g = self.frame(name, call)
        if not np.allclose(g, IDENTITY, atol=1e-12):
            self.emit("before", "rebase_object", name, **Similarity.from_matrix(g).placement())
            self.frames[name] = IDENTITY

    def unwrap(self, call: Call, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        """Fallback for an operation: bring its inputs back to the original frame, run the call unchanged,
        and move the results by the similarity again."""
        call.changes.clear()
        for n in inputs:
            self.rebase_to_identity(n, call)
        self.place(inputs, self.sim.inverse(), where="before")
        self.delete(inputs)
        self.place(outputs, self.sim)
        self.set_frame(outputs, IDENTITY)


def _one_or_list(names: Sequence[str]) -> str | list[str]:
    return names[0] if len(names) == 1 else list(names)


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
            if fname in PURE_HELPERS:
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


def transform_code(code: str, R: np.ndarray, T: Sequence[float], s: float, digits: int = 10) -> str:
    """A script building ``code``'s shape mapped by ``x ↦ s·R·x + T`` (R a proper rotation, s > 0).

    Numbers are written with ``digits`` significant digits. Comments and untouched calls keep their text.
    Raises TransformError naming the line for scripts that are not straight-line calls with literal values.
    """
    sim = Similarity(R, T, s)
    statements = _bind_all(_parse(code))
    ctx = Context(sim, digits, profile_roles(statements, sim))
    for index, st in enumerate(statements):
        if st.call is None:
            continue
        ctx.index, ctx.statement = index, st
        RULES[st.call.func](st.call, ctx)
    return _splice(code, statements, digits)
