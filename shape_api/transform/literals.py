"""Regular literals: a program's numbers written to the precision the data supports, and rotations within a
couple of degrees of an axis-aligned one written as that rotation exactly.

Lengths (the arguments :func:`shape_api.transform.rewriter.length_arguments` finds: they scale with the shape) are
rounded to a multiple of ``step``, a power of ten in the program's units (``shape_api.program.format_step``: fixed
decimals, scientific notation for tiny or huge units). Dimensionless numbers (quaternion components, factors,
angles) keep three decimals, or three significant digits below 0.1. Integers are left as they are, and so are the
calls of objects the program places afterwards (``transform_object``/``rebase_object``): their numbers are in
another frame than the program's. Quaternions
(4-value ``rotation`` arguments) within ``snap_degrees`` of one of the 24 axis-aligned rotations become that
rotation written with components 0 and ±1 (Blender normalises quaternions, so ``[1.0, 1.0, 0.0, 0.0]`` is exactly
90° about X). A cube turned by an axis-aligned rotation is the same cube with its sizes swapped and no turn
(``scale=[0.6, 0.015, 0.3]`` turned 90° about X is ``scale=[0.6, 0.3, 0.015]``), written so when nothing after it
but ``bevel`` (as symmetric as the cube) reads its local frame.
"""

from __future__ import annotations

import ast
import itertools
import math

import numpy as np

from shape_api.api import API
from shape_api.program import NumericLiteral, call_sites, format_number, format_step

from .rewriter import length_arguments
from .rotations import quat_to_matrix

SNAP_DEGREES = 2.0

# The 24 rotations that map axes onto axes, as quaternions up to sign: 1, 2 or 4 components ±1, the rest 0.
AXIS_QUATERNIONS = np.array([v for v in itertools.product((-1.0, 0.0, 1.0), repeat=4)
                             if sum(x != 0 for x in v) in (1, 2, 4)
                             and next(x for x in v if x != 0) > 0])


def snap_quaternion(q: list[float], degrees: float = SNAP_DEGREES) -> list[float] | None:
    """The axis-aligned rotation (components 0 and ±1, same sign as ``q``) within ``degrees`` of the rotation
    ``q`` (w, x, y, z), None when there is none or ``q`` is (near) zero."""
    v = np.asarray(q, dtype=float)
    norm = float(np.linalg.norm(v))
    if norm < 1e-9:
        return None
    units = AXIS_QUATERNIONS / np.linalg.norm(AXIS_QUATERNIONS, axis=1, keepdims=True)
    dots = units @ (v / norm)
    best = int(np.argmax(np.abs(dots)))
    if 2.0 * math.degrees(math.acos(min(1.0, abs(float(dots[best]))))) > degrees:
        return None
    return (AXIS_QUATERNIONS[best] * math.copysign(1.0, dots[best])).tolist()


def _placed_objects(code: str) -> set[str]:
    """The names a ``transform_object``/``rebase_object`` call of ``code`` moves."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(code)):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
                and node.func.id in ("transform_object", "rebase_object"):
            target = node.args[0] if node.args else next((k.value for k in node.keywords if k.arg == "name"), None)
            value = ast.literal_eval(target) if target is not None else None
            names.update([value] if isinstance(value, str) else list(value or []))
    return names


def _made_names(code: str) -> dict[int, set[str]]:
    """Line -> the object names its top-level call gives (``name=``, or a first positional string)."""
    made: dict[int, set[str]] = {}
    for stmt in ast.parse(code).body:
        call = stmt.value if isinstance(stmt, ast.Expr | ast.Assign) else None
        if not isinstance(call, ast.Call):
            continue
        given = [k.value for k in call.keywords if k.arg == "name"] or call.args[:1]
        for node in given:
            try:
                value = ast.literal_eval(node)
            except ValueError:
                continue
            made.setdefault(stmt.lineno, set()).update([value] if isinstance(value, str) else
                                                       [v for v in value if isinstance(v, str)]
                                                       if isinstance(value, list | tuple) else [])
    return made


def _plain_cubes(code: str) -> set[int]:
    """Lines of ``create_primitive`` cubes (quaternion turn, positive sizes) whose object no later call but
    ``bevel`` names: their local frame can change without changing the shape."""
    params = API["create_primitive"].positional_names()
    body = ast.parse(code).body
    found = set()
    for k, stmt in enumerate(body):
        call = stmt.value if isinstance(stmt, ast.Expr | ast.Assign) else None
        if not (isinstance(call, ast.Call) and isinstance(call.func, ast.Name) and call.func.id == "create_primitive"):
            continue
        bound = {params[i]: a for i, a in enumerate(call.args) if i < len(params)}
        bound.update({kw.arg: kw.value for kw in call.keywords if kw.arg})
        try:
            args = {key: ast.literal_eval(value) for key, value in bound.items()}
        except ValueError:
            continue
        scale = args.get("scale")
        if args.get("primitive_type") != "cube" or args.get("rotation_mode", "QUATERNION") != "QUATERNION" \
                or not (isinstance(scale, list) and len(scale) == 3 and all(v > 0 for v in scale)):
            continue
        later = [node.value for other in body[k + 1:] for node in ast.walk(other)
                 if isinstance(node, ast.Constant) and node.value == args.get("name")
                 and not (isinstance(other, ast.Expr) and isinstance(other.value, ast.Call)
                          and isinstance(other.value.func, ast.Name) and other.value.func.id == "bevel")]
        if not later:
            found.add(stmt.lineno)
    return found


def _cube_sizes(literals: list[NumericLiteral], turn: list[float]) -> dict[int, float]:
    """literal start -> the size a cube turned by ``turn`` (axis-aligned) has along each axis unturned."""
    sizes = {lit.index: lit for lit in literals if lit.arg == "scale" and len(lit.index) == 1}
    if sorted(sizes) != [(0,), (1,), (2,)]:
        return {}
    R = np.abs(quat_to_matrix(turn))
    return {sizes[(i,)].start: float(sizes[(int(np.argmax(R[i])),)].value) for i in range(3)}


def regular_literals(code: str, step: float, degrees: float = SNAP_DEGREES) -> str:
    """``code`` with its lengths rounded to ``step``, its dimensionless numbers to three decimals and its near
    axis-aligned quaternions snapped (see the module docstring). Comments and layout are kept. Raises
    TransformError for a script transform_code cannot read (its lengths are unknown)."""
    lengths = length_arguments(code)
    placed, made, cubes = _placed_objects(code), _made_names(code), _plain_cubes(code)
    edits: list[tuple[NumericLiteral, str]] = []
    for site in call_sites(code, API):
        if made.get(site.line, set()) & placed and site.func not in ("transform_object", "rebase_object"):
            continue
        quaternions: dict[tuple[str, tuple[int, ...]], list[NumericLiteral]] = {}
        for lit in site.literals:
            if lit.arg == "rotation":
                quaternions.setdefault((lit.arg, lit.index[:-1]), []).append(lit)
        snapped: dict[int, str] = {}
        sizes: dict[int, float] = {}
        for group in quaternions.values():
            exact = snap_quaternion([lit.value for lit in group], degrees) if len(group) == 4 else None
            if exact is not None and site.line in cubes and group[0].index == (0,):
                sizes = _cube_sizes(list(site.literals), exact)
                exact = [1.0, 0.0, 0.0, 0.0] if sizes else exact
            for lit, value in zip(group, exact or [], strict=False):
                snapped[lit.start] = format_number(value, 1, "significant")
        for lit in site.literals:
            value = sizes.get(lit.start, lit.value)
            if lit.start in snapped:
                text = snapped[lit.start]
            elif lit.integer or not any(c in lit.text for c in ".eE"):
                continue  # counts, and numbers written as integers, stay as they are
            elif (site.line, lit.arg) in lengths:
                text = format_step(value, step)
            else:
                text = format_number(value, 3, "short")
            if text != lit.text:
                edits.append((lit, text))
    data = code.encode("utf-8")
    for lit, text in sorted(edits, key=lambda edit: edit[0].start, reverse=True):
        data = data[:lit.start] + text.encode("utf-8") + data[lit.end:]
    return data.decode("utf-8")
