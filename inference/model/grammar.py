"""The language the constrained decoder keeps a program body in, checked character by character.

A body is lines of the form the training programs have (every one of them parses this way)::

    func(arg=value, arg=value, ...)

``func`` is a shape-API function (``shape_api.api.API``, ``delete_all`` excepted: the header calls it), each
``arg`` a parameter of it given once, every required parameter given; a value is a number, a single-quoted
string, ``True`` / ``False`` / ``None`` or a list of values (``, `` between items). A parameter that names an
existing scene object (``shape_api.api.SCENE_FUNCTIONS``; a creator's own ``name`` excepted) takes only the
names created by earlier lines (``None`` only where that is the default), so a first line calls a function that
needs no earlier object; a parameter the shape API checks as a vector of k numbers (``vector(func, "p", p, k)``
in its module) takes a flat list of k numbers, and one the module checks against a set of strings (``choice(...)``,
``if p not in ALLOWED``) one of those strings; a rotation has as many numbers as its ``rotation_mode`` needs, and a
spline's ``handle_type`` two codes 0-3 per knot, as ``splines.parse_knots`` counts them against its control
points. :class:`LineState` accepts a prefix exactly when it can still be
completed; each finished line is also compiled with ``ast``.
"""

from __future__ import annotations

import ast
import copy
import re
from dataclasses import dataclass

from shape_api.api import API, CREATORS, RESET_FUNCTION, SCENE_FUNCTIONS, value_checks

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_NUMBER = re.compile(r"-?(0|[1-9][0-9]*)(\.[0-9]*)?([eE][+-]?[0-9]+)?")
_NUMBER_PREFIX = re.compile(r"-?((0|[1-9][0-9]*)(\.[0-9]*)?([eE][+-]?[0-9]*)?)?")
_WORDS = ("True", "False", "None")


@dataclass(frozen=True)
class _Function:
    params: frozenset[str]
    required: frozenset[str]
    references: frozenset[str]  # parameters that name objects made by earlier lines
    nullable: frozenset[str]  # references whose default is None (None may be given)
    vectors: dict[str, int]  # parameters that take a list of exactly this many numbers
    choices: dict[str, frozenset[str]]  # parameters that take one of these strings
    spline: bool  # control_points / handle_type read as knots (``splines.parse_knots``)
    rotation_mode: str | None  # the default rotation_mode, when the rotation's length follows the mode


# ``geometry_math.rotation_matrix``: how many numbers a rotation is in each rotation_mode.
ROTATION_SIZES = {"QUATERNION": 4, "XYZ": 3, "MATRIX": 9}


def _functions() -> dict[str, _Function]:
    table = {}
    checks = value_checks()
    for name, sig in API.items():
        if name == RESET_FUNCTION:
            continue
        params = frozenset(p.name for p in sig.params)
        required = frozenset(p.name for p in sig.params if p.default is None)
        refs = SCENE_FUNCTIONS[name].names - ({"name"} if name in CREATORS else set()) \
            if name in SCENE_FUNCTIONS else frozenset()
        nullable = frozenset(p.name for p in sig.params if p.name in refs and p.default == "None")
        enums = {p: v for p, v in checks[name].choices.items() if p not in refs}
        mode = sig.param("rotation_mode")
        follows = "rotation" in params and mode is not None and enums.get("rotation_mode") == set(ROTATION_SIZES)
        table[name] = _Function(params, required, frozenset(refs), nullable, dict(checks[name].vectors), enums,
                                checks[name].knots, mode.value() if follows else None)
    return table


FUNCTIONS: dict[str, _Function] = _functions()
# What a first line may call: the functions that need no earlier object.
STARTERS = frozenset(f for f, spec in FUNCTIONS.items() if not spec.required & spec.references)


def _prefix_of_any(text: str, options) -> bool:
    return any(o.startswith(text) for o in options)


class LineState:
    """Where a body stands: the objects its finished lines created, and the state inside the open line.
    :meth:`feed` advances it over some text and says whether the result is still a viable prefix (a failed
    feed leaves the state unusable: feed a :meth:`copy`)."""

    __slots__ = ("objects", "lines", "mode", "buf", "func", "bound", "param", "depth", "items", "nest", "threes",
                 "facts", "line", "error")

    def __init__(self) -> None:
        self.objects: frozenset[str] = frozenset()
        self.lines = 0  # finished lines
        self.mode = "start"
        self.buf = ""  # the identifier / number / string being read
        self.func: _Function | None = None
        self.bound: frozenset[str] = frozenset()
        self.param = ""  # the parameter whose value is being read
        self.depth = 0  # list nesting inside the value
        self.items = 0  # commas so far at the value's first list level (-1: an empty list)
        self.nest = 0  # deepest list nesting of the value
        self.threes = 0  # FREE (3) handle codes so far
        self.facts: dict[str, object] = {}  # what earlier arguments of the line fix (points, codes, mode)
        self.line = ""  # the open line's text
        self.error = ""

    def copy(self) -> LineState:
        return copy.copy(self)

    @property
    def at_line_start(self) -> bool:
        return self.mode == "start"

    def feed(self, text: str) -> bool:
        for ch in text:
            if not self._char(ch):
                if not self.error:
                    self.error = f"{self.line!r}: no program line continues like this"
                return False
        return True

    def _fail(self, why: str) -> bool:
        self.error = why
        return False

    def _char(self, ch: str) -> bool:
        mode = self.mode
        if ch == "\n":
            return self._end_line()
        self.line += ch
        if mode == "start" or mode == "func":
            callable_now = FUNCTIONS if self.objects else STARTERS
            if ch == "(" and mode == "func":
                if self.buf not in callable_now:
                    return self._fail(f"{self.buf}() is not a shape-API function callable here")
                self.func, self.bound, self.mode = FUNCTIONS[self.buf], frozenset(), "args"
                return True
            self.buf = self.buf + ch if mode == "func" else ch
            self.mode = "func"
            return bool(_IDENT.fullmatch(self.buf)) and _prefix_of_any(self.buf, callable_now)
        if mode in ("args", "next_arg", "kw"):
            if ch == ")" and mode == "args":
                return self._close()
            self.buf = self.buf + ch if mode == "kw" else ch
            if mode != "kw" and not _IDENT.fullmatch(ch):
                return False
            if ch == "=" and mode == "kw":
                name = self.buf[:-1]
                if name not in self.func.params or name in self.bound:
                    return self._fail(f"{name!r} is no free parameter here")
                self.param, self.bound, self.mode = name, self.bound | {name}, "value"
                self.depth = self.items = self.nest = self.threes = 0
                return True
            self.mode = "kw"
            return bool(_IDENT.fullmatch(self.buf)) and _prefix_of_any(self.buf, self.func.params - self.bound)
        if mode == "value" or mode == "list_first":
            if ch == "]" and mode == "list_first":
                if self._vector():
                    return False
                if self.depth == 1:
                    self.items = -1
                self.depth -= 1
                self.mode = "after"
                return True
            return self._start_value(ch)
        if mode == "string":
            allowed = self._strings()
            if ch == "'":
                if allowed is not None and self.buf not in allowed:
                    return self._fail(f"{self.buf!r} is not one of the names or values {self.param!r} takes here")
                self.mode = "after"
                return True
            if ch == "\\":
                return False
            self.buf += ch
            return allowed is None or _prefix_of_any(self.buf, allowed)
        if mode == "number" or mode == "word":
            grown = self.buf + ch
            if self._codes() and mode == "number" and ch.isdigit():
                return False  # one digit
            if (_NUMBER_PREFIX.fullmatch(grown) if mode == "number" else _prefix_of_any(grown, _WORDS)):
                self.buf = grown
                return True
            if not (_NUMBER.fullmatch(self.buf) if mode == "number" else self.buf in _WORDS):
                return False
            self.mode = "after"
            return self._char_after(ch)
        if mode == "after":
            return self._char_after(ch)
        if mode == "comma":
            self.mode = "value" if self.depth else "next_arg"
            return ch == " "
        return False  # "closed": only the line end may follow the call

    def _reference(self) -> bool:
        return self.param in self.func.references

    def _strings(self) -> frozenset[str] | None:
        """The strings the current parameter takes (None: any)."""
        return self.objects if self._reference() else self.func.choices.get(self.param)

    def _vector(self) -> int:
        if self.param == "rotation" and self.func.rotation_mode:
            return ROTATION_SIZES[self.facts.get("rotation_mode", self.func.rotation_mode)]
        return self.func.vectors.get(self.param, 0)

    def _codes(self) -> bool:
        return self.func.spline and self.param == "handle_type"

    def _start_value(self, ch: str) -> bool:
        self.buf = ch
        if self.param in self.func.choices and ch != "'":
            return False  # one of its strings
        if self._vector() and (ch == "[") != (self.depth == 0):
            return False  # a vector: one flat list of numbers
        if self._vector() and ch != "[" and not (ch == "-" or ch.isdigit()):
            return False
        if ch == "[":
            self.depth += 1
            self.nest = max(self.nest, self.depth)
            self.mode = "list_first"
            return not self._codes() or self.depth == 1
        if self._codes():
            self.mode = "number"
            return ch in "0123" and self.depth == 1  # a handle code
        if ch == "'":
            self.buf, self.mode = "", "string"
            return self._strings() is None or bool(self._strings())
        if self._reference():
            self.mode = "word"
            return ch == "N" and self.depth == 0 and self.param in self.func.nullable
        if ch == "-" or ch.isdigit():
            self.mode = "number"
            return True
        self.mode = "word"
        return _prefix_of_any(ch, _WORDS)

    def _char_after(self, ch: str) -> bool:
        size = self._vector()
        if self.depth == 1 and ch in ",]" and self._codes():
            self.threes += self.buf == "3"
            if ch == "," and "points" in self.facts and self.items + 1 >= 2 * self.facts["points"]:
                return False  # more codes than two per point
        if ch == ",":
            self.mode = "comma"
            if self.depth == 1:
                self.items += 1
                return not size or self.items < size
            return bool(self.depth) or self._value_done()
        if ch == "]" and self.depth:
            self.depth -= 1
            return not size or self.items == size - 1
        if ch == ")" and not self.depth:
            return self._value_done() and self._close()
        return False

    def _value_done(self) -> bool:
        """Record what a finished argument fixes for the line's others; False when it contradicts them."""
        facts, count = self.facts, self.items + 1
        if self.func.spline and self.param == "control_points" and self.nest == 2:
            facts["points"] = count
        elif self._codes() and count:
            facts["codes"] = (count, self.threes)
        elif self.param == "rotation_mode" and self.func.rotation_mode:
            facts["rotation_mode"] = self.buf
            if "rotation" in facts and facts["rotation"] != ROTATION_SIZES[self.buf]:
                return self._fail(f"rotation_mode {self.buf!r} needs {ROTATION_SIZES[self.buf]} rotation numbers")
        elif self.param == "rotation" and self.func.rotation_mode:
            facts["rotation"] = count
        if "points" in facts and "codes" in facts:
            codes, threes = facts["codes"]
            if codes % 2 or codes // 2 + threes != facts["points"]:
                return self._fail(f"{codes} handle codes ({threes} FREE) do not fit {facts['points']} control points")
        return True

    def _close(self) -> bool:
        missing = self.func.required - self.bound
        if missing:
            return self._fail(f"missing argument {sorted(missing)[0]!r}")
        self.mode = "closed"
        return True

    def _end_line(self) -> bool:
        if self.mode != "closed":
            return self._fail(f"{self.line!r}: the line ends before its call does")
        try:
            tree = ast.parse(self.line)
        except SyntaxError as exc:  # the character rules should make this unreachable; ast has the last word
            return self._fail(f"{self.line!r}: {exc.msg}")
        call = tree.body[0].value
        func = call.func.id
        if func in CREATORS:
            given = {k.arg: ast.literal_eval(k.value) for k in call.keywords}
            self.objects = self.objects | {given.get("name", SCENE_FUNCTIONS[func].defaults.get("name"))}
        self.lines += 1
        self.mode, self.buf, self.line, self.func, self.facts = "start", "", "", None, {}
        return True

