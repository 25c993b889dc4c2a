"""The customizer's view of a script (no Qt): the numeric literals of the call under the cursor, and writing a
slider's value back into exactly one of them. The literal scan itself is :mod:`shape_api.program`'s.

Offsets are UTF-8 byte offsets into the script, which is what both ``ast`` column offsets and
Scintilla positions count.
"""

from __future__ import annotations

from shape_api.program import CallSite, NumericLiteral, call_at, is_integer_arg, parse_frame, replace_literal
from shape_api.program import format_number as _format

__all__ = ["CallSite", "NumericLiteral", "call_at", "is_integer_arg", "format_number", "rewrite", "DECIMALS",
           "program_units"]

DECIMALS = 4  # a slider writes at most this many decimals


def program_units(source: str) -> str | None:
    """The program's length unit from its header (``# units: mm``), or None (the published convention:
    normalised)."""
    try:
        return parse_frame(source).units
    except ValueError:  # a header line the run reports; the sliders just show no unit
        return None


def format_number(value: float, integer: bool) -> str:
    """Literal text for a slider value: an int, or a float with at most :data:`DECIMALS` decimals and at least one."""
    return str(int(round(value))) if integer else _format(value, DECIMALS, style="decimals")


def rewrite(source: str, literal: NumericLiteral, value: float) -> tuple[str, int, int, str]:
    """``source`` with only ``literal`` replaced by ``value``; also returns the byte range and the new text."""
    text = format_number(value, literal.integer)
    return replace_literal(source, literal, text), literal.start, literal.end, text
