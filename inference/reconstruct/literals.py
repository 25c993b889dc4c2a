"""The numeric literals the engine's proposers write: :func:`shape_api.program.format_number`'s short style with
4 digits (4 decimals, 4 significant digits below 0.1); the closed-form primitives' placements with at most 4
decimals (``decimals``)."""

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


def decimals(v: object) -> str:
    """A flat list literal of the numbers of ``v``, each a float with at most DIGITS decimals (and at least one)."""
    return format_value(np.ravel(np.asarray(v, dtype=float)), DIGITS, "decimals")
