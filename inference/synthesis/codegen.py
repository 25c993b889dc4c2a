"""Shape-API code as data: calls whose arguments are tagged positions, lengths and names, rendered in the
original scripts' style (single-quoted strings, short decimals, ``name='leg_3'``).

Tagging is what makes a program re-placeable: rendering under a similarity ``(s, t)`` maps every :class:`P`
(world position) to ``s*p + t`` and every :class:`L` (length or size) to ``s*l``; untagged numbers (angles,
counts, ratios, quaternions, local-unit widths) are left alone. :class:`N` names are completed with the part
number at render time, so one program can be numbered after part ordering.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

HEADER = "import bpy\nfrom math import radians, pi\nfrom bpy_lib import *\n\ndelete_all()\n"
DIGITS = 3


@dataclass(frozen=True)
class P:
    """World position(s): an array of shape (3,) or (..., 3)."""

    value: object


@dataclass(frozen=True)
class L:
    """Length(s) or size(s): scaled by the similarity, never offset."""

    value: object


@dataclass(frozen=True)
class N:
    """An object name: ``N()`` is the part itself (``<label>_<i>``), ``N('circle')`` a helper (``circle_<i>``)."""

    base: str | None = None


@dataclass(frozen=True)
class Similarity:
    """``x -> scale * x + offset`` applied to tagged values."""

    scale: float = 1.0
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)


IDENTITY = Similarity()


@dataclass(frozen=True)
class Call:
    func: str
    args: dict = field(default_factory=dict)


def call(func: str, **args: object) -> Call:
    return Call(func, args)


@dataclass
class Part:
    """One part: its label (semantic name, or the shape kind for a lone part) and the calls that build it."""

    label: str
    calls: list[Call]

    def name(self, index: int) -> str:
        return f"{self.label}_{index}"


def fmt_number(x: float, digits: int = DIGITS) -> str:
    """A float in the scripts' style: ``digits`` decimals, or ``digits`` significant digits below 0.1."""
    x = float(x)
    if not np.isfinite(x):
        raise ValueError(f"fmt_number(): cannot write non-finite value {x!r} into a script")
    value = round(x, digits) if abs(x) >= 0.1 else float(f"{x:.{digits}g}")
    if value == 0:
        value = 0.0
    return repr(value)


def fmt_value(value: object, digits: int = DIGITS) -> str:
    """Python source for a plain value: str, bool, None, int, float or (nested) sequences / arrays of them."""
    if isinstance(value, str):
        return repr(value)
    if value is None or isinstance(value, bool):
        return repr(value)
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        return fmt_number(value, digits)
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, Sequence):
        return "[" + ", ".join(fmt_value(v, digits) for v in value) + "]"
    raise TypeError(f"fmt_value(): cannot write a {type(value).__name__} into a script: {value!r}")


def resolve(value: object, sim: Similarity, part_name: str, index: int) -> object:
    """``value`` with tags replaced by plain values under ``sim`` and names completed for part ``index``."""
    if isinstance(value, P):
        arr = np.asarray(value.value, dtype=float)
        if arr.shape[-1:] != (3,):
            raise ValueError(f"P(): a position must have 3 coordinates, got shape {arr.shape}")
        return arr * sim.scale + np.asarray(sim.offset)
    if isinstance(value, L):
        if np.ndim(value.value) == 0:
            return float(value.value) * sim.scale
        return np.asarray(value.value, dtype=float) * sim.scale
    if isinstance(value, N):
        return part_name if value.base is None else f"{value.base}_{index}"
    if isinstance(value, list | tuple):
        return [resolve(v, sim, part_name, index) for v in value]
    return value


def render_call(c: Call, sim: Similarity, part_name: str, index: int, digits: int = DIGITS) -> str:
    args = ", ".join(f"{k}={fmt_value(resolve(v, sim, part_name, index), digits)}" for k, v in c.args.items())
    return f"{c.func}({args})"


def render_part(part: Part, index: int, sim: Similarity = IDENTITY, digits: int = DIGITS) -> list[str]:
    name = part.name(index)
    return [render_call(c, sim, name, index, digits) for c in part.calls]


def render_script(parts: Iterable[Part], sim: Similarity = IDENTITY, object_name: str | None = None,
                  digits: int = DIGITS) -> str:
    """A full runnable script: the header, then (for objects) ``# object name:`` and one commented block per part.

    Parts are numbered 1.. in the given order. Without ``object_name`` (a lone part) no comments are written.
    """
    parts = list(parts)
    if object_name is None:
        lines = [line for i, p in enumerate(parts, 1) for line in render_part(p, i, sim, digits)]
        return HEADER + "\n" + "\n".join(lines) + "\n"
    blocks = [f"# part_{i}: {p.label}\n" + "\n".join(render_part(p, i, sim, digits)) for i, p in enumerate(parts, 1)]
    return HEADER + f"\n# object name: {object_name}\n" + "\n\n".join(blocks) + "\n"


def part_names(parts: Sequence[Part]) -> list[str]:
    return [p.name(i) for i, p in enumerate(parts, 1)]
