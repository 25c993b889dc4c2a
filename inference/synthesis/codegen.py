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

from shape_api.program import HEADER, format_value, part_name, render_program

__all__ = ["HEADER", "DIGITS", "P", "L", "N", "Placement", "IDENTITY", "Call", "call", "PartCalls", "resolve",
           "render_call", "render_part", "render_script", "part_names"]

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
class Placement:
    """``x -> scale * x + offset`` applied to tagged values (a similarity without rotation)."""

    scale: float = 1.0
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)


IDENTITY = Placement()


@dataclass(frozen=True)
class Call:
    func: str
    args: dict = field(default_factory=dict)


def call(func: str, **args: object) -> Call:
    return Call(func, args)


@dataclass
class PartCalls:
    """One part: its label (semantic name, or the shape kind for a lone part) and the calls that build it."""

    label: str
    calls: list[Call]

    def name(self, index: int) -> str:
        return part_name(self.label, index)


def resolve(value: object, sim: Placement, name: str, index: int) -> object:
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
        return name if value.base is None else part_name(value.base, index)
    if isinstance(value, list | tuple):
        return [resolve(v, sim, name, index) for v in value]
    return value


def render_call(c: Call, sim: Placement, name: str, index: int, digits: int = DIGITS) -> str:
    args = ", ".join(f"{k}={format_value(resolve(v, sim, name, index), digits)}" for k, v in c.args.items())
    return f"{c.func}({args})"


def render_part(part: PartCalls, index: int, sim: Placement = IDENTITY, digits: int = DIGITS) -> list[str]:
    name = part.name(index)
    return [render_call(c, sim, name, index, digits) for c in part.calls]


def render_script(parts: Iterable[PartCalls], sim: Placement = IDENTITY, object_name: str | None = None,
                  digits: int = DIGITS) -> str:
    """A full runnable script: the header, then (for objects) ``# object name:`` and one commented block per part.

    Parts are numbered 1.. in the given order. Without ``object_name`` (a lone part) no comments are written.
    """
    blocks = [(p.label, "\n".join(render_part(p, i, sim, digits))) for i, p in enumerate(parts, 1)]
    return render_program(blocks, object_name)


def part_names(parts: Sequence[PartCalls]) -> list[str]:
    return [p.name(i) for i, p in enumerate(parts, 1)]
