"""Policy for untrusted scripts: a static (ast) check before execution and restricted builtins during it."""

from __future__ import annotations

import ast
import builtins
import functools
import operator
import re
import string
import sys
import types
from collections.abc import Callable

from shape_api.executor.statements import TextMemo, statement_texts

ALLOWED_MODULES = frozenset({"bpy", "bpy_lib", "shape_api", "math", "mathutils", "numpy", "random", "copy", "bmesh"})

FORBIDDEN_BUILTINS = frozenset({
    "open", "exec", "eval", "compile", "__import__", "getattr", "setattr", "delattr", "globals", "locals", "vars",
    "input", "breakpoint",
})
# Also withheld at run time, though not worth refusing statically.
_WITHHELD_BUILTINS = FORBIDDEN_BUILTINS | {"help", "exit", "quit", "copyright", "credits", "license", "memoryview"}

# Attributes that reach the file system, the interpreter or other processes through allowed modules
# (numpy file I/O and pickles, bpy.ops.wm / bpy.utils / text blocks / caches, modules re-exported by allowed
# ones such as random._os, shape_api.executor, which could start a trusted worker, and shape_api.api/.program).
FORBIDDEN_ATTRIBUTES = frozenset({
    "os", "sys", "subprocess", "builtins", "importlib", "ctypes", "ctypeslib", "shutil", "socket", "io", "types",
    "weakref", "gc", "inspect", "marshal", "pickle", "posix", "runpy", "threading", "multiprocessing", "signal",
    "pathlib", "tempfile", "glob", "executor",
    "api", "program", "script_limits",  # shape_api's host-side modules (they read source files, hold ast objects)
    "load", "loads", "loadtxt", "save", "savez", "savez_compressed", "savetxt", "genfromtxt", "fromfile", "tofile",
    "fromregex", "memmap", "DataSource", "dump", "dumps", "lib", "compat", "testing", "distutils", "f2py",
    "utils", "app", "path", "libraries", "texts", "text", "handlers", "msgbus", "as_module", "filepath",
    "filepath_raw", "directory", "cache_directory", "save_render", "save_as_mainfile", "save_mainfile", "pack",
    "unpack", "reload", "wm", "script", "preferences", "extensions", "file", "render", "image", "sound",
    "ptcache", "fluid", "bake", "bake_all", "export_scene", "export_mesh", "import_scene", "import_mesh",
    "import_curve",
    # String-keyed access that bypasses the attribute check (bpy.data.path_resolve('libraries').write(...)).
    "path_resolve", "format_map",
    # Python drivers run their expression with full builtins once auto-execution is on.
    "driver_add", "drivers", "driver", "expression", "use_scripts_auto_execute", "driver_namespace",
    # copy re-exports pickle's global reducer table; bpy.ops.console executes Python.
    "dispatch_table", "copyreg", "console",
    # Modules outside the allowed list that allowed ones re-export (np.emath.nx.operator.attrgetter reads any
    # attribute by string); tests/test_sandbox.py crawls the allowed modules to keep this list complete.
    # (collections stays: bpy.data.collections; the module holds nothing dangerous.)
    "operator", "attrgetter", "methodcaller", "functools", "warnings", "contextlib", "itertools", "textwrap",
    "enum", "abc", "numbers", "re", "bltns",
    # The refused builtins as attributes of modules that re-export them (enum.bltns.open, ...).
    *FORBIDDEN_BUILTINS,
})
# Modules outside ALLOWED_MODULES that attributes may still reach (judged harmless).
REACHABLE_MODULES = frozenset({"collections", "collections.abc"})
_FRAME_ATTRIBUTE = re.compile(r"^(gi|f|co|tb|cr|ag)_")


class SandboxViolation(Exception):
    """A script broke the untrusted-script policy; ``line`` is the 1-based script line (or None)."""

    def __init__(self, message: str, line: int | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.line = line


_MEMO = TextMemo()


def check_script(tree: ast.Module, source: str | None = None) -> None:
    """Raise SandboxViolation for the first (lowest line) construct the policy refuses.

    With ``source``, each statement's verdict is memoised by its text (fast re-checks while editing).
    """
    if source is None:
        found = _first_problem(tree, 0)
    else:
        found = None
        for node, text in zip(tree.body, statement_texts(tree, source), strict=True):
            relative = _MEMO.get(text, lambda node=node: _first_problem(node, node.lineno - 1))
            if relative is not None:
                found = (relative[0] + node.lineno - 1, relative[1])
                break
    if found is not None:
        raise SandboxViolation(found[1], found[0] or None)


def _first_problem(tree: ast.AST, line_offset: int) -> tuple[int, str] | None:
    """(line relative to ``line_offset``, message) of the first refused construct under ``tree``."""
    problems: list[tuple[int, int, int, str]] = []
    for node in ast.walk(tree):
        message = _problem(node)
        if message:
            problems.append((getattr(node, "lineno", 0), getattr(node, "col_offset", 0),
                             getattr(node, "end_col_offset", 0) or 0, message))
    if not problems:
        return None
    line, _, _, message = min(problems)
    return (line - line_offset if line else 0), message


def _problem(node: ast.AST) -> str | None:
    if isinstance(node, ast.Import):
        for alias in node.names:
            why = module_problem(alias.name) or (alias.asname and _binding_problem(alias.asname))
            if why:
                return why
    elif isinstance(node, ast.ImportFrom):
        if node.level:
            return "relative import is not allowed in untrusted scripts"
        why = module_problem(node.module or "")
        if why:
            return why
        for alias in node.names:
            if alias.name != "*":
                why = _attribute_problem(alias.name, f"import of {alias.name!r} from {node.module!r}")
                why = why or (alias.asname and _binding_problem(alias.asname))
                if why:
                    return why
    elif isinstance(node, ast.Name):
        if node.id in FORBIDDEN_BUILTINS:
            return f"use of builtin {node.id!r} is not allowed in untrusted scripts"
        return _binding_problem(node.id)
    elif isinstance(node, ast.Attribute):
        if node.attr == "format":
            return _format_problem(node.value)
        return _attribute_problem(node.attr, f"attribute {node.attr!r}")
    elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
        return _binding_problem(node.name)
    elif isinstance(node, ast.arg):
        return _binding_problem(node.arg)
    elif isinstance(node, ast.Global | ast.Nonlocal):
        for name in node.names:
            if _binding_problem(name):
                return _binding_problem(name)
    return None


def _format_problem(template: ast.expr) -> str | None:
    """``str.format`` reads attributes and items named in its template ('{0.__class__}'): only literal
    templates with plain fields are allowed."""
    if not (isinstance(template, ast.Constant) and isinstance(template.value, str)):
        return "str.format on a non-literal template is not allowed in untrusted scripts (use an f-string)"
    try:
        fields = _format_fields(template.value)
    except ValueError as exc:
        return f"malformed format template {template.value!r}: {exc}"
    for field in fields:
        if "." in field or "[" in field:
            return f"format template field {field!r} (attribute or item access) is not allowed in untrusted scripts"
    return None


def _format_fields(template: str) -> list[str]:
    """The field names of a format template, also those nested in format specs ('{:{width}}')."""
    fields = []
    for _, field, spec, _ in string.Formatter().parse(template):
        if field is not None:
            fields.append(field)
        if spec and "{" in spec:
            fields += _format_fields(spec)
    return fields


def _binding_problem(name: str) -> str | None:
    if name.startswith("__"):
        return f"dunder name {name!r} is not allowed in untrusted scripts"
    return None


def _attribute_problem(attr: str, what: str) -> str | None:
    if attr.startswith("__"):
        return f"dunder {what} is not allowed in untrusted scripts"
    if attr.startswith("_"):
        return f"private {what} is not allowed in untrusted scripts"
    if attr in FORBIDDEN_ATTRIBUTES or _FRAME_ATTRIBUTE.match(attr):
        return f"{what} is not allowed in untrusted scripts"
    return None


def module_problem(module: str) -> str | None:
    """Why importing ``module`` is refused, or None when the policy allows it."""
    parts = module.split(".")
    if parts[0] not in ALLOWED_MODULES:
        return f"import of module {module!r} is not allowed in untrusted scripts"
    for part in parts[1:]:
        if part.startswith("_") or part in FORBIDDEN_ATTRIBUTES:
            return f"import of module {module!r} is not allowed in untrusted scripts"
    return None


def restricted_builtins() -> dict[str, object]:
    """The builtins an untrusted script runs with: no file, eval or reflection access; guarded imports."""
    safe = {name: value for name, value in vars(builtins).items() if name not in _WITHHELD_BUILTINS}
    safe["__import__"] = _guarded_import(builtins.__import__)
    return safe


def _guarded_import(real_import: Callable[..., object]) -> Callable[..., object]:
    def guarded_import(name: str, globals=None, locals=None, fromlist=(), level: int = 0) -> object:
        why = "relative import is not allowed in untrusted scripts" if level else module_problem(name)
        for item in fromlist or ():
            why = why or (None if item == "*" else _attribute_problem(item, f"import of {item!r} from {name!r}"))
        if why:
            raise SandboxViolation(why)
        return real_import(name, globals, locals, fromlist, level)

    return guarded_import


class ModuleSnapshot:
    """The namespaces of every importable module, taken before a run, to undo what the run monkeypatched
    (``math.pi = 3`` must not leak into the worker's next script). Submodules imported meanwhile are kept.
    """

    def __init__(self) -> None:
        self._saved = [(module, dict(vars(module))) for name, module in list(sys.modules.items())
                       if isinstance(module, types.ModuleType) and _importable(name)]

    def restore(self) -> list[str]:
        """Put changed, added or deleted module attributes back; the names of the modules that needed it."""
        touched = []
        for module, saved in self._saved:
            current = vars(module)
            if _same_entries(current, saved):
                continue
            changed = [k for k, v in saved.items() if current.get(k, _MISSING) is not v]
            added = [k for k, v in current.items() if k not in saved and not isinstance(v, types.ModuleType)]
            if changed or added:
                touched.append(module.__name__)
                for key in added:
                    del current[key]
                for key in changed:
                    current[key] = saved[key]
        return touched


@functools.lru_cache(maxsize=8192)
def _importable(name: str) -> bool:
    return module_problem(name) is None


def _same_entries(current: dict, saved: dict) -> bool:
    """Whether ``current`` holds exactly ``saved``'s entries: the same key and value objects in the same order (a
    dict keeps its order when values are only replaced, so any change shows). Identity only: nothing a script
    put in a namespace is called (no ``__eq__``, no ``__hash__``). The check every untouched module takes, in C."""
    return (len(current) == len(saved) and all(map(operator.is_, current, saved))
            and all(map(operator.is_, current.values(), saved.values())))


_MISSING = object()
