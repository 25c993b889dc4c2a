"""The numeric literals the engine's proposers write: :func:`shape_api.program.format_number`'s short style with
4 digits (4 decimals, 4 significant digits below 0.1)."""

from __future__ import annotations

import numpy as np

from shape_api.program import format_number, format_value

DIGITS = 4


def num(x: float) -> str:
    """A float literal."""
    return format_number(x, DIGITS)


def vec(v: object) -> str:
    """A (nested) list literal of numbers, each written as a float."""
    return format_value(np.asarray(v, dtype=float), DIGITS)
