"""The shape API as data: each bpy_lib function's signature, read from its source with ``ast`` (Blender is never
imported), and the one table of what tools need beyond signatures (which arguments name scene objects, which
functions create objects, which only compute values, and which values a function's own checks accept).

The executor's incremental analysis, the code transform, the studio's completion, the tokenizer and the model's
grammar read this module; ``tests/test_api_table.py`` checks it against the real, imported bpy_lib.
"""

from __future__ import annotations

import ast
import functools
import re
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

BPY_LIB_DIR = Path(__file__).resolve().parent / "bpy_lib"
TIP_WIDTH = 80  # characters per line of a rendered signature


@dataclass(frozen=True)
class Param:
    name: str
    default: str | None  # source text of the default value, None when required
    kind: str  # "positional", "vararg", "keyword_only", "varkw"

    def render(self) -> str:
        prefix = {"vararg": "*", "varkw": "**"}.get(self.kind, "")
        return f"{prefix}{self.name}" + ("" if self.default is None else f"={self.default}")

    def value(self) -> object:
        """The default as a Python value (None when required)."""
        return None if self.default is None else ast.literal_eval(self.default)


@dataclass(frozen=True)
class Signature:
    name: str
    params: tuple[Param, ...]
    doc: str
    module: str

    def param(self, name: str) -> Param | None:
        return next((p for p in self.params if p.name == name), None)

    def positional_names(self) -> list[str]:
        return [p.name for p in self.params if p.kind == "positional"]

    def _layout(self) -> tuple[str, list[tuple[int, int]]]:
        """The signature wrapped at :data:`TIP_WIDTH` (a one-line tip of a long signature runs off the
        screen, current argument included), and each parameter's character range in it."""
        text, line_start, spans = f"{self.name}(", 0, []
        for i, param in enumerate(self.params):
            piece = param.render()
            if i:
                text += ","
                if len(text) - line_start + 1 + len(piece) > TIP_WIDTH:
                    text += "\n"
                    line_start = len(text)
                    text += "    "
                else:
                    text += " "
            spans.append((len(text), len(text) + len(piece)))
            text += piece
        return text + ")", spans

    def head(self) -> str:
        return self._layout()[0]

    def call_tip(self) -> str:
        summary = self.doc.strip().split("\n\n")[0].strip() if self.doc else ""
        summary = textwrap.fill(" ".join(summary.split()), TIP_WIDTH)
        return self.head() + (f"\n{summary}" if summary else "")

    def param_span(self, index: int) -> tuple[int, int] | None:
        """Character range of parameter ``index`` inside :meth:`head` (for call-tip highlighting)."""
        if not 0 <= index < len(self.params):
            return None
        return self._layout()[1][index]


def _exported_names(tree: ast.Module) -> set[str] | None:
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets):
            try:
                return set(ast.literal_eval(node.value))
            except ValueError:
                return None
    return None


def _params(args: ast.arguments) -> tuple[Param, ...]:
    out: list[Param] = []
    positional = args.posonlyargs + args.args
    defaults: list[ast.expr | None] = [None] * (len(positional) - len(args.defaults)) + list(args.defaults)
    for a, d in zip(positional, defaults, strict=True):
        out.append(Param(a.arg, None if d is None else ast.unparse(d), "positional"))
    if args.vararg:
        out.append(Param(args.vararg.arg, None, "vararg"))
    for a, d in zip(args.kwonlyargs, args.kw_defaults, strict=True):
        out.append(Param(a.arg, None if d is None else ast.unparse(d), "keyword_only"))
    if args.kwarg:
        out.append(Param(args.kwarg.arg, None, "varkw"))
    return tuple(out)


def parse_module(path: Path) -> list[Signature]:
    """Public functions of one bpy_lib source file (its ``__all__`` when it has one)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    exported = _exported_names(tree)
    sigs = []
    for node in tree.body:
        if not isinstance(node, ast.FunctionDef):
            continue
        if (exported is not None and node.name not in exported) or (exported is None and node.name.startswith("_")):
            continue
        sigs.append(Signature(node.name, _params(node.args), ast.get_docstring(node) or "", path.stem))
    return sigs


def load_signatures(directory: Path | None = None) -> dict[str, Signature]:
    """Every public function by name, from the non-private modules of ``directory`` (default: bpy_lib's).

    A module that does not parse (being written right now) is skipped; the others still load.
    """
    directory = directory or BPY_LIB_DIR
    sigs: dict[str, Signature] = {}
    for path in sorted(directory.glob("*.py")):
        if path.name.startswith("_"):
            continue
        try:
            for sig in parse_module(path):
                sigs[sig.name] = sig
        except SyntaxError:
            continue
    return sigs


def _star_exported_modules(directory: Path) -> list[str]:
    """The modules bpy_lib's ``__init__`` star-imports, i.e. what ``from bpy_lib import *`` offers a script."""
    tree = ast.parse((directory / "__init__.py").read_text(encoding="utf-8"))
    return [node.module for node in tree.body if isinstance(node, ast.ImportFrom) and node.level == 1
            and node.module and [a.name for a in node.names] == ["*"]]


def _api_signatures() -> dict[str, Signature]:
    sigs: dict[str, Signature] = {}
    for module in _star_exported_modules(BPY_LIB_DIR):
        for sig in parse_module(BPY_LIB_DIR / f"{module}.py"):
            sigs[sig.name] = sig
    return dict(sorted(sigs.items()))


# Every function a program can call (``from bpy_lib import *``), by name.
API: dict[str, Signature] = _api_signatures()


@dataclass(frozen=True)
class ObjectArgs:
    """Where a scene function's object names are: ``order``, its leading positional parameters up to the last
    name-carrying one (later ones carry no names); ``names``, the parameters that carry object names;
    ``defaults``, name parameters with a default name."""

    order: tuple[str, ...]
    names: frozenset[str]
    defaults: dict[str, str] = field(default_factory=dict)


_PROFILE = ("name", "profile_name")
_ARRAY = ("fit_curve", "offset_object", "start_cap", "end_cap")
_ARRAY_ND = ("name", "start_cap", "end_cap", *(f"{p}_{k}" for k in (1, 2, 3) for p in ("fit_curve", "offset_object")))

# The parameters naming scene objects, per function that reads or changes the scene (beyond delete_all).
_OBJECT_PARAMS: dict[str, tuple[str, ...]] = {
    "create_primitive": ("name",), "create_curve": _PROFILE, "create_circle": _PROFILE,
    "create_polygon": _PROFILE, "create_rectangle": _PROFILE, "create_square": _PROFILE, "create_oval": ("name",),
    "create_quad": ("name",), "create_arc_by_3Dpoints": _PROFILE, "create_arc_points": ("name",),
    "create_star": ("name",), "create_spiral": _PROFILE, "create_wave": ("name",), "bezier_rotation": _PROFILE,
    "star_curve_rotation": _PROFILE, "create_trapezoid_body": ("name",), "create_fork": ("name",),
    "create_spoon": ("name",), "bridge_edge_loops": _PROFILE, "fill_grid": ("name",), "solidify": ("name",),
    "bevel": ("name",), "corrective_smooth": ("name",), "subsurf": ("name",), "weld": ("name",),
    "curve2meshgrid": ("name",), "zoom_upper_face": ("name",), "change_origin": ("name",),
    "recalculate_normals": ("name",), "make_caps": ("name",), "curve2mesh": ("obj",),
    "boolean_operation": ("name1", "name2"), "add_simple_deform_modifier": ("name",),
    "add_curve_modifier_to_object": ("name", "curve_name"), "array_1d": ("name", *_ARRAY), "array": ("obj", *_ARRAY),
    "array_2d": tuple(n for n in _ARRAY_ND if not n.endswith("_3")), "array_3d": _ARRAY_ND,
    "array_rotate": ("name",), "join_obj": ("name", "seq_name"), "transform_object": ("name",),
    "rebase_object": ("name",),
}

# Functions that create the objects their ``name`` argument names (the others modify existing objects).
CREATORS = frozenset({"create_primitive", "create_curve", "create_circle", "create_polygon", "create_rectangle",
                      "create_square", "create_oval", "create_quad", "create_arc_by_3Dpoints", "create_arc_points",
                      "create_star", "create_spiral", "create_wave", "bezier_rotation", "star_curve_rotation",
                      "create_trapezoid_body", "create_fork", "create_spoon", "bridge_edge_loops"})

# Functions that never touch the scene (math helpers returning values).
PURE_FUNCTIONS = frozenset({"find_circle", "calculate_angle", "arc2bezier", "get_bezier_points_by_angles"})

# Clears the scene: allowed only in a program's prelude, before any scene function.
RESET_FUNCTION = "delete_all"


def _object_args(func: str, names: tuple[str, ...]) -> ObjectArgs:
    params = API[func].positional_names()
    last = max(params.index(n) for n in names)
    defaults = {n: v for n in names if isinstance(v := API[func].param(n).value(), str)}  # type: ignore[union-attr]
    return ObjectArgs(tuple(params[:last + 1]), frozenset(names), defaults)


# The scene functions (those whose object names the incremental analysis can follow), by name.
SCENE_FUNCTIONS: dict[str, ObjectArgs] = {f: _object_args(f, names) for f, names in _OBJECT_PARAMS.items()}


# --- the values a function's own checks accept -------------------------------------------------------------

@dataclass(frozen=True)
class ValueChecks:
    """What a function's module checks its arguments against beyond the signature: ``vectors``, parameters
    taking a list of exactly k numbers; ``choices``, parameters taking one of a set of strings; ``knots``,
    whether ``control_points`` / ``handle_type`` are counted as knots (``splines.parse_knots``)."""

    vectors: dict[str, int]
    choices: dict[str, frozenset[str]]
    knots: bool


_KNOTS = re.compile(r"\bparse_knots\(func, control_points, handle_type\b")


def _vector_sizes(tree: ast.Module) -> dict[str, int]:
    """Parameters a bpy_lib module checks only with ``vector(func, "p", p, size)``, every such check of ``p``
    naming the same literal size (any other check of ``"p"``, such as a quaternion's, leaves ``p`` free)."""
    sizes: dict[str, set[object]] = {}
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Call) and len(node.args) >= 3 and isinstance(node.args[1], ast.Constant)
                and isinstance(node.args[1].value, str)):
            continue
        name, value = node.args[1].value, node.args[2]
        size = node.args[3] if len(node.args) >= 4 else None
        plain = isinstance(node.func, ast.Name) and node.func.id == "vector" and isinstance(value, ast.Name) \
            and value.id == name and isinstance(size, ast.Constant)
        sizes.setdefault(name, set()).add(size.value if plain else None)
    return {p: next(iter(v)) for p, v in sizes.items() if len(v) == 1 and isinstance(next(iter(v)), int)}


def _choices(tree: ast.Module) -> dict[tuple[str | None, str], frozenset[str]]:
    """The strings a bpy_lib module allows a parameter, from ``choice(f, "p", p, ALLOWED)`` and
    ``if p not in ALLOWED: raise ...``, keyed by (function, parameter): the function is None where the check
    serves every function of the module (then the sets of all its checks are joined)."""
    constants = {}
    for node in tree.body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
            try:
                value = ast.literal_eval(node.value)
            except ValueError:
                continue
            if isinstance(value, tuple | list | set | frozenset) and value and all(isinstance(v, str) for v in value):
                constants[node.targets[0].id] = frozenset(value)

    def allowed(node: ast.expr) -> frozenset[str] | None:
        if isinstance(node, ast.Name):
            return constants.get(node.id)
        try:
            value = ast.literal_eval(node)
        except ValueError:
            return None
        return frozenset(value) if isinstance(value, tuple | list) and all(isinstance(v, str) for v in value) else None

    found: dict[tuple[str | None, str], frozenset[str]] = {}
    for node in ast.walk(tree):
        key, values = None, None
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "choice" \
                and len(node.args) == 4 and isinstance(node.args[1], ast.Constant):
            owner = node.args[0].value if isinstance(node.args[0], ast.Constant) else None
            key, values = (owner, node.args[1].value), allowed(node.args[3])
        elif isinstance(node, ast.Compare) and isinstance(node.left, ast.Name) and len(node.ops) == 1 \
                and isinstance(node.ops[0], ast.NotIn):
            key, values = (None, node.left.id), allowed(node.comparators[0])
        if key is not None and values is not None:
            found[key] = found.get(key, frozenset()) | values
    return found


@functools.cache
def value_checks() -> dict[str, ValueChecks]:
    """:class:`ValueChecks` of every :data:`API` function, read from the bpy_lib sources (once, on first use)."""
    modules: dict[str, tuple[dict[str, int], dict[tuple[str | None, str], frozenset[str]], bool]] = {}
    checks = {}
    for name, sig in API.items():
        if sig.module not in modules:
            source = (BPY_LIB_DIR / f"{sig.module}.py").read_text(encoding="utf-8")
            tree = ast.parse(source)
            modules[sig.module] = (_vector_sizes(tree), _choices(tree), bool(_KNOTS.search(source)))
        vectors, choices, knots = modules[sig.module]
        params = {p.name for p in sig.params}
        allowed = {p: choices.get((name, p), choices.get((None, p))) for p in params}
        checks[name] = ValueChecks({p: k for p, k in vectors.items() if p in params},
                                   {p: v for p, v in allowed.items() if v},
                                   knots and {"control_points", "handle_type"} <= params)
    return checks
