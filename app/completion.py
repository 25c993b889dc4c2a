"""Autocompletion and call-tip data for the shape_api functions, read from the bpy_lib sources with ``ast``.

The studio must never import Blender, so the signatures come from parsing ``shape_api/bpy_lib/*.py``
rather than from introspecting the module.
"""

from __future__ import annotations

import ast
import textwrap
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import shape_api

TIP_WIDTH = 80  # characters per call-tip line


@dataclass(frozen=True)
class Param:
    name: str
    default: str | None  # source text of the default value, None when required
    kind: str  # "positional", "vararg", "keyword_only", "varkw"

    def render(self) -> str:
        prefix = {"vararg": "*", "varkw": "**"}.get(self.kind, "")
        return f"{prefix}{self.name}" + ("" if self.default is None else f"={self.default}")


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


def bpy_lib_dir() -> Path:
    return Path(shape_api.__file__).resolve().parent / "bpy_lib"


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
    """Every public shape_api function by name, from the non-private modules of ``directory``."""
    directory = directory or bpy_lib_dir()
    sigs: dict[str, Signature] = {}
    for path in sorted(directory.glob("*.py")):
        if path.name.startswith("_"):
            continue
        try:
            for sig in parse_module(path):
                sigs[sig.name] = sig
        except SyntaxError:
            continue  # a module being written right now; the others still complete
    return sigs


@lru_cache(maxsize=1)
def api_signatures() -> dict[str, Signature]:
    return load_signatures()


def completions(prefix: str, signatures: dict[str, Signature], call: str | None = None) -> list[str]:
    """Sorted candidates for ``prefix``: keyword arguments (``name=``) of ``call`` first, then function names."""
    words: list[str] = []
    sig = signatures.get(call) if call else None
    if sig is not None:
        words += sorted(f"{p.name}=" for p in sig.params if p.kind in ("positional", "keyword_only")
                        if p.name.startswith(prefix))
    words += sorted(n for n in signatures if n.startswith(prefix))
    return words


_OPEN, _CLOSE = "([{", ")]}"


def call_context(before: str) -> tuple[str, int, str | None] | None:
    """For the text before the caret, the enclosing call: (function name, argument index, keyword or None).

    ``create_primitive(name='a', scale=[1, 2`` -> ("create_primitive", 1, "scale"). Strings are skipped,
    so commas and brackets inside them do not count. None outside any call. The index is -1 for a bare
    argument after keyword ones: Python allows only another keyword there.
    """
    found = _enclosing_call(before)
    return None if found is None else found[:3]


def call_name_start(before: str) -> int | None:
    """Character index in ``before`` where the enclosing call's function name starts (None outside a call)."""
    found = _enclosing_call(before)
    return None if found is None else found[3]


def _enclosing_call(before: str) -> tuple[str, int, str | None, int] | None:
    depth: list[tuple[str, int]] = []  # (bracket, position) of unclosed brackets
    commas: list[int] = [0]
    quote: str | None = None
    i = 0
    while i < len(before):
        ch = before[i]
        if quote:
            if ch == "\\":
                i += 1
            elif ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#":
            while i < len(before) and before[i] != "\n":
                i += 1
        elif ch in _OPEN:
            depth.append((ch, i))
            commas.append(0)
        elif ch in _CLOSE and depth:
            depth.pop()
            commas.pop()
        elif ch == ",":
            commas[-1] += 1
        i += 1
    for level in range(len(depth) - 1, -1, -1):
        bracket, pos = depth[level]
        if bracket != "(":
            continue
        head = before[:pos].rstrip()
        name_start = len(head)
        while name_start > 0 and (head[name_start - 1].isalnum() or head[name_start - 1] == "_"):
            name_start -= 1
        name = head[name_start:]
        if not name or not (name[0].isalpha() or name[0] == "_"):
            return None
        arg_start = pos + 1
        inner = before[arg_start:]
        starts = [0] + [c + 1 for c in _top_level_commas(inner)]
        keywords = [_keyword_of(inner[a:b]) for a, b in zip(starts, starts[1:] + [len(inner)], strict=True)]
        position = commas[level + 1]
        if keywords[-1] is None and any(k is not None for k in keywords[:-1]):
            position = -1
        return name, position, keywords[-1], name_start
    return None


def _keyword_of(argument: str) -> str | None:
    eq = argument.find("=")
    if eq > 0 and argument[:eq].strip().isidentifier() and not argument[eq:].startswith("=="):
        return argument[:eq].strip()
    return None


def _top_level_commas(text: str) -> list[int]:
    out, level, quote = [], 0, None
    for i, ch in enumerate(text):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch in _OPEN:
            level += 1
        elif ch in _CLOSE:
            level -= 1
        elif ch == "," and level == 0:
            out.append(i)
    return out


def argument_index(sig: Signature, position: int, keyword: str | None) -> int:
    """Index into ``sig.params`` of the argument being typed (keyword wins over position)."""
    if keyword is not None:
        return next((i for i, p in enumerate(sig.params) if p.name == keyword), -1)
    return position if 0 <= position < len(sig.params) else -1
