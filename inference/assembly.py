"""Object programs from part programs: undo each part's canonical frame, order, rename, concatenate; write the
object program in its input's frame and units with regular literals (:func:`write_in_frame`).

The assembled script follows the published template::

    import bpy
    from math import radians, pi
    from bpy_lib import *

    delete_all()

    # object name: <object>
    # part_1: <label>
    <calls, objects renamed: the part object '<label>_1', helpers '<stem>_1'>

Parts are numbered in :func:`inference.part_order.part_order` order (bottom to top, Y up) when every part has
points (or an Executor is given to build them), in input order otherwise.
"""

from __future__ import annotations

import ast
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from inference.part_order import part_order
from shape_api.api import SCENE_FUNCTIONS
from shape_api.executor.result import merge_parts
from shape_api.program import HEADER, ProgramFrame, name_stem, part_name, render_program, script_body, with_frame
from shape_api.transform import Similarity, TransformError, invert_similarity, transform_code
from shape_api.transform.literals import SNAP_DEGREES, regular_literals
from shape_api.transform.placements import merged_placements
from shape_api.transform.rotations import up_of

LITERAL_PRECISION = 1e-3  # lengths are written to this share of the object's size (3 digits in the normalised frame)
MAX_ROUNDING_CD_CHANGE = 0.05  # a rounded program is kept when its CD is within 5 % of the exact program's
MAX_ROUNDING_IOU_DROP = 0.005  # ... and its IoU at most this much below it
EXACT_DIGITS = 10
_PRIMARY = ("name", "name1", "obj")  # the parameter naming the object a call makes or changes


class AssemblyError(ValueError):
    """A part program that cannot be assembled; the message names the part."""


@dataclass
class PartCode:
    """One part: its semantic label and code, with what placed it.

    ``frame`` is the (R, T, s) of ``x' = s·R·x + T`` that took the part from object coordinates into the frame
    ``code`` is written in (its canonical frame); None when ``code`` is already in object coordinates.
    ``points`` are the part's ground-truth points in object coordinates (for ordering).
    """

    label: str
    code: str
    frame: tuple[np.ndarray, np.ndarray, float] | None = None
    points: np.ndarray | None = None


@dataclass
class AssemblyResult:
    code: str
    order: list[int]  # input indices of the parts, in script order
    names: list[str]  # the part objects' names, in script order
    part_codes: list[str] = field(default_factory=list)  # each part's renamed object-frame calls


def object_frame_code(part: PartCode, digits: int = 6) -> str:
    """The part's calls in object coordinates (its canonical frame undone)."""
    body = script_body(part.code)
    if part.frame is None:
        return body
    R, T, s = part.frame
    return transform_code(body, *invert_similarity(R, T, s), digits=digits)


def _name_nodes(tree: ast.Module) -> list[tuple[ast.Constant, bool]]:
    """String constants naming objects, each with whether it is the statement's primary object."""
    found = []
    for stmt in tree.body:
        call = stmt.value if isinstance(stmt, ast.Expr | ast.Assign) else None
        if not isinstance(call, ast.Call) or not isinstance(call.func, ast.Name):
            continue
        sig = SCENE_FUNCTIONS.get(call.func.id)
        if sig is None:
            continue
        bound = {sig.order[i]: a for i, a in enumerate(call.args[:len(sig.order)])}
        bound.update({k.arg: k.value for k in call.keywords if k.arg})
        for param in sig.names:
            for node in ast.walk(bound[param]) if param in bound else []:
                if isinstance(node, ast.Constant) and isinstance(node.value, str):
                    found.append((node, param in _PRIMARY))
    return found


def rename_part(body: str, label: str, index: int) -> tuple[str, str]:
    """``body`` with its objects renamed for part ``index``: the part object (the last primary name) becomes
    ``<label>_<index>``, every other object ``<stem>_<index>``. Returns (code, part object name)."""
    try:
        tree = ast.parse(body)
    except SyntaxError as exc:
        raise AssemblyError(f"part {index} ({label!r}): syntax error on line {exc.lineno}: {exc.msg}") from None
    nodes = _name_nodes(tree)
    if not nodes:
        raise AssemblyError(f"part {index} ({label!r}): the code creates no named object")
    main = [n for n, primary in nodes if primary][-1].value
    mapping = {main: part_name(label, index)}
    used = set(mapping.values())
    for node, _ in nodes:
        if node.value in mapping:
            continue
        stem = name_stem(node.value)
        new, k = part_name(stem, index), 2
        while new in used:
            new, k = part_name(f"{stem}{k}", index), k + 1
        mapping[node.value] = new
        used.add(new)
    lines = body.splitlines()
    for node, _ in sorted(nodes, key=lambda item: (item[0].lineno, item[0].col_offset), reverse=True):
        row = node.lineno - 1
        if node.end_lineno != node.lineno:
            raise AssemblyError(f"part {index} ({label!r}): a name string spans lines (line {node.lineno})")
        text = lines[row]
        lines[row] = text[:node.col_offset] + repr(mapping[node.value]) + text[node.end_col_offset:]
    return "\n".join(lines), mapping[main]


def _mesh_points(executor, code: str, what: str) -> np.ndarray:
    result = executor.run(HEADER + code)
    if not result.ok:
        raise AssemblyError(f"{what}: the code fails: {result.error}")
    if not result.parts:
        raise AssemblyError(f"{what}: the code makes no mesh")
    return merge_parts(result.parts)[0]


def assemble(parts: Sequence[PartCode], object_name: str, executor=None, digits: int = 6) -> AssemblyResult:
    """The object script of ``parts`` (see the module docstring). ``executor`` (a shape_api Executor) is only
    used to build points for ordering when some part has none; rewritten numbers keep ``digits`` significant
    digits (6 keeps a part within a normalized CD of about 1e-7 of its canonical-frame shape)."""
    if not parts:
        raise AssemblyError("assemble(): no parts given")
    bodies = []
    for i, part in enumerate(parts):
        try:
            bodies.append(object_frame_code(part, digits))
        except ValueError as exc:
            raise AssemblyError(f"part {i} ({part.label!r}): {exc}") from None
    if all(p.points is not None for p in parts):
        order = part_order([p.points for p in parts])
    elif executor is not None:
        order = part_order([p.points if p.points is not None else _mesh_points(executor, b, f"part {i}")
                            for i, (p, b) in enumerate(zip(parts, bodies, strict=True))])
    else:
        order = list(range(len(parts)))
    names, part_codes = [], []
    for number, i in enumerate(order, start=1):
        code, name = rename_part(bodies[i], parts[i].label, number)
        names.append(name)
        part_codes.append(code)
    program = render_program([(parts[i].label, code) for i, code in zip(order, part_codes, strict=True)], object_name)
    return AssemblyResult(program, order, names, part_codes)


# --- the program in its input's frame ----------------------------------------------------------------------

@dataclass
class WrittenProgram:
    code: str
    result: object  # the executor's result of running ``code`` exactly as written
    step: float | None  # the precision its lengths were rounded to (None: unrounded)
    cd: float
    iou: float


def write_in_frame(code: str, to_caller: Similarity | None, size: float, pool,
                   score: Callable[[object], tuple[float, float]], tolerance: float = 0.0, units: str = "input",
                   digits: int = EXACT_DIGITS) -> WrittenProgram:
    """The object program ``code`` (written in the working frame: Y up, longest side 1) rewritten in the caller's
    frame and units (``to_caller``, None to stay normalised): every call's arguments transformed rather than
    wrapped (``transform_code``; ``tolerance`` in the caller's units is how far an approximate rewrite may move a
    surface), its header recording the up axis and ``units``, its lengths rounded to LITERAL_PRECISION × ``size``
    (the object's longest side in the caller's units) and its near axis-aligned rotations snapped
    (``regular_literals``). Rounded programs (that step and a tenth of it, each with and without snapping) run
    next to the exact one (``digits`` significant digits) on ``pool``; the coarsest whose ``score`` (CD and IoU
    against the input) keeps the CD within MAX_ROUNDING_CD_CHANGE of the exact program's and the IoU within
    MAX_ROUNDING_IOU_DROP of it is kept, else the exact program. What is returned was run in the form returned."""
    body = script_body(code)
    if to_caller is None:
        frame, exact, direct = ProgramFrame(), body, body
    else:
        frame = ProgramFrame(up_of(to_caller.inverse().R) or "y", units)
        exact = transform_code(body, to_caller.R, to_caller.T, to_caller.s, digits=digits)
        try:
            direct = transform_code(body, to_caller.R, to_caller.T, to_caller.s, digits=EXACT_DIGITS,
                                    tolerance=tolerance)
        except TransformError:
            direct = exact
    # a part moved twice (a copy's or mirror's motion, then the caller's frame) is placed once
    exact, direct = merged_placements(exact, digits), merged_placements(direct, EXACT_DIGITS)
    exact, direct = with_frame(exact, frame), with_frame(direct, frame)
    step = LITERAL_PRECISION * size
    tries = [(step, SNAP_DEGREES), (step, 0.0), (step / 10, SNAP_DEGREES), (step / 10, 0.0)]
    rounded = []
    for each, degrees in tries:
        try:
            rounded.append(regular_literals(direct, each, degrees))
        except TransformError:
            rounded.append(direct)
    results = pool.map([exact, *rounded])
    scores = [score(result) if result.ok else (math.inf, 0.0) for result in results]
    (exact_cd, exact_iou) = scores[0]
    for k, (each, _) in enumerate(tries):
        cd, iou = scores[k + 1]
        if cd <= exact_cd * (1 + MAX_ROUNDING_CD_CHANGE) and iou >= exact_iou - MAX_ROUNDING_IOU_DROP:
            return WrittenProgram(rounded[k], results[k + 1], each, cd, iou)
    return WrittenProgram(exact, results[0], None, exact_cd, exact_iou)
