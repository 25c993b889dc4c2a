"""Incremental re-execution: which top-level statements of an edited script must run again.

A script is *analysable* when, after its imports and ``delete_all()``, every top-level statement is a
call to a known bpy_lib function whose object-name arguments are literal strings and whose other
arguments are pure expressions. Each such statement touches a set of object names (created, consumed,
modified or deleted: the role does not matter). Statements that share a name form one lineage; an edit
rebuilds every lineage it touches, in both the old and the new script, and leaves the others in the scene.
Anything else (assignments, loops, unknown calls, ``print``) makes the caller fall back to a full run.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from difflib import SequenceMatcher

from shape_api.api import PURE_FUNCTIONS, RESET_FUNCTION, SCENE_FUNCTIONS, ObjectArgs
from shape_api.executor.statements import TextMemo, statement_texts
from shape_api.program import base_name  # Blender's ``name.001`` duplicates share the lineage of ``name``

_PURE_CALLS = frozenset({"radians", "degrees", "Vector", "Quaternion"})
_PURE_MODULES = frozenset({"math"})


@dataclass(frozen=True)
class StatementFootprint:
    """One top-level statement as incremental execution sees it: its source key and the objects it names."""
    index: int
    key: str
    prelude: bool
    names: frozenset[str]


@dataclass(frozen=True)
class Analysis:
    statements: tuple[StatementFootprint, ...]
    reason: str | None = None

    @property
    def analysable(self) -> bool:
        return self.reason is None

    @property
    def prelude_key(self) -> tuple[str, ...]:
        return tuple(s.key for s in self.statements if s.prelude)

    @property
    def body(self) -> tuple[StatementFootprint, ...]:
        return tuple(s for s in self.statements if not s.prelude)


class _Unanalysable(Exception):
    pass


_MEMO = TextMemo()


def analyse(tree: ast.Module, source: str | None = None) -> Analysis:
    """Split a parsed script into statements with the object names each touches.

    With ``source``, statements are keyed by their text and their analysis is memoised (fast re-analysis
    while editing); without it, by their AST dump.
    """
    keys = statement_texts(tree, source) if source is not None else [ast.dump(node) for node in tree.body]
    statements: list[StatementFootprint] = []
    seen_body = False
    for index, (node, key) in enumerate(zip(tree.body, keys, strict=True)):
        outcome = _MEMO.get(key, lambda node=node: _classify_or_reason(node)) if source is not None \
            else _classify_or_reason(node)
        if isinstance(outcome, str):
            return Analysis(tuple(statements), f"line {node.lineno}: {outcome}")
        prelude, names = outcome
        if prelude and seen_body and not isinstance(node, ast.Import | ast.ImportFrom):
            return Analysis(tuple(statements), f"line {node.lineno}: {RESET_FUNCTION}() after scene statements")
        seen_body = seen_body or not prelude
        statements.append(StatementFootprint(index, key, prelude, names))
    return Analysis(tuple(statements))


def _classify_or_reason(node: ast.stmt) -> tuple[bool, frozenset[str]] | str:
    try:
        return _classify(node)
    except _Unanalysable as exc:
        return str(exc)


def _classify(node: ast.stmt) -> tuple[bool, frozenset[str]]:
    if isinstance(node, ast.Import | ast.ImportFrom):
        if isinstance(node, ast.ImportFrom) and node.module == "__future__":
            raise _Unanalysable("__future__ import")
        return True, frozenset()
    if isinstance(node, ast.Pass) or (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)):
        return False, frozenset()
    if not (isinstance(node, ast.Expr) and isinstance(node.value, ast.Call)
            and isinstance(node.value.func, ast.Name)):
        raise _Unanalysable(f"{type(node).__name__} statement")
    call = node.value
    func = call.func.id
    if func == RESET_FUNCTION and not call.args and not call.keywords:
        return True, frozenset()
    if func in PURE_FUNCTIONS:
        _check_pure_args(call.args, call.keywords)
        return False, frozenset()
    signature = SCENE_FUNCTIONS.get(func)
    if signature is None:
        raise _Unanalysable(f"call to {func}() is not a known scene function")
    return False, frozenset(base_name(n) for n in _call_names(func, signature, call))


def _call_names(func: str, signature: ObjectArgs, call: ast.Call) -> set[str]:
    bound: dict[str, ast.expr] = {}
    other: list[ast.expr] = []
    for position, arg in enumerate(call.args):
        if isinstance(arg, ast.Starred):
            raise _Unanalysable(f"{func}(*...)")
        if position < len(signature.order):
            bound[signature.order[position]] = arg
        else:
            other.append(arg)
    for keyword in call.keywords:
        if keyword.arg is None:
            raise _Unanalysable(f"{func}(**...)")
        if keyword.arg in bound:
            raise _Unanalysable(f"{func}() got {keyword.arg!r} twice")
        bound[keyword.arg] = keyword.value
    names: set[str] = set()
    for param in signature.names:
        if param in bound:
            names.update(_literal_names(func, param, bound[param]))
        elif param in signature.defaults:
            names.add(signature.defaults[param])
    _check_pure_args(other + [v for k, v in bound.items() if k not in signature.names], [])
    return names


def _literal_names(func: str, param: str, node: ast.expr) -> list[str]:
    try:
        value = ast.literal_eval(node)
    except ValueError:
        raise _Unanalysable(f"{func}({param}=...) is not a literal") from None
    found: list[str] = []

    def collect(item: object) -> None:
        if item is None:
            return
        if isinstance(item, str):
            found.append(item)
        elif isinstance(item, list | tuple):
            for sub in item:
                collect(sub)
        else:
            raise _Unanalysable(f"{func}({param}={value!r}) is not a name or list of names")

    collect(value)
    return found


def _check_pure_args(args: Iterable[ast.expr], keywords: Iterable[ast.keyword]) -> None:
    for expr in [*args, *(k.value for k in keywords)]:
        for node in ast.walk(expr):
            if isinstance(node, ast.Call) and not _pure_callee(node.func):
                raise _Unanalysable(f"argument calls {ast.unparse(node.func)}()")
            if isinstance(node, ast.Lambda | ast.NamedExpr | ast.Yield | ast.YieldFrom | ast.Await
                          | ast.ListComp | ast.SetComp | ast.DictComp | ast.GeneratorExp | ast.Starred):
                raise _Unanalysable(f"argument {ast.unparse(expr)} is not a plain value")


def _pure_callee(func: ast.expr) -> bool:
    if isinstance(func, ast.Name):
        return func.id in _PURE_CALLS
    return isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name) and func.value.id in _PURE_MODULES


@dataclass
class Baseline:
    """What the worker's scene holds: the analysed script last run and the objects each statement created."""

    analysis: Analysis
    created: dict[int, frozenset[str]] = field(default_factory=dict)


@dataclass(frozen=True)
class Plan:
    """Delete every object whose base name is in ``teardown``, then run the statements ``indices`` in order.

    ``reused`` maps kept new statement indices to their index in the old script.
    """

    indices: tuple[int, ...]
    teardown: tuple[str, ...]
    reused: dict[int, int]


def plan_update(baseline: Baseline, new: Analysis) -> Plan | None:
    """The statements of ``new`` to re-run on top of ``baseline``'s scene, or None when a full run is needed."""
    old = baseline.analysis
    if not (old.analysable and new.analysable) or old.prelude_key != new.prelude_key:
        return None
    old_body, new_body = old.body, new.body
    matcher = SequenceMatcher(None, [s.key for s in old_body], [s.key for s in new_body], autojunk=False)
    pairs = {}
    for block in matcher.get_matching_blocks():
        for k in range(block.size):
            pairs[new_body[block.b + k].index] = old_body[block.a + k].index
    matched_old = set(pairs.values())

    def old_names(s: StatementFootprint) -> set[str]:
        return set(s.names) | {base_name(n) for n in baseline.created.get(s.index, ())}

    stale = {s.index for s in old_body if s.index not in matched_old}
    rerun = {s.index for s in new_body if s.index not in pairs}
    names: set[str] = set()
    for s in old_body:
        if s.index in stale:
            names |= old_names(s)
    for s in new_body:
        if s.index in rerun:
            names |= s.names
    grown = True
    while grown:
        grown = False
        for s in new_body:
            if s.index not in rerun and s.names & names:
                rerun.add(s.index)
                names |= s.names
                grown = True
        for s in old_body:
            if s.index not in stale and old_names(s) & names:
                stale.add(s.index)
                names |= old_names(s)
                grown = True
    if new_body and len(rerun) == len(new_body):
        return None
    reused = {new_i: old_i for new_i, old_i in pairs.items() if new_i not in rerun}
    return Plan(tuple(sorted(rerun)), tuple(sorted(names)), reused)


def next_baseline(analysis: Analysis, records: Mapping[int, tuple[list[str], list[str]]],
                  previous: Baseline | None = None, plan: Plan | None = None) -> Baseline | None:
    """The baseline after a successful run, or None when the run touched objects the analysis did not predict.

    ``records`` maps each executed statement index to the object names it (created, deleted).
    """
    if not analysis.analysable:
        return None
    by_index = {s.index: s for s in analysis.statements}
    created: dict[int, frozenset[str]] = {}
    if plan is not None and previous is not None:
        for new_i, old_i in plan.reused.items():
            created[new_i] = previous.created.get(old_i, frozenset())
    for index, (made, removed) in records.items():
        statement = by_index.get(index)
        if statement is None:
            return None
        touched = {base_name(n) for n in (*made, *removed)}
        if not statement.prelude and not touched <= statement.names:
            return None
        created[index] = frozenset(made)
    return Baseline(analysis, created)
