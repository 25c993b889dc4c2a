"""Argument checks that raise ValueError naming the API function and the argument."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def fail(func: str, arg: str, value: object, expected: str) -> ValueError:
    return ValueError(f"{func}(): argument {arg!r} must be {expected}, got {value!r}")


def vector(func: str, arg: str, value: object, size: int, default: Sequence[float] | None = None) -> np.ndarray:
    """``value`` as a float vector of length ``size`` (``default`` when None)."""
    if value is None:
        if default is None:
            raise fail(func, arg, value, f"a list of {size} numbers")
        value = default
    try:
        arr = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise fail(func, arg, value, f"a list of {size} numbers") from None
    if arr.size != size or not np.all(np.isfinite(arr)):
        raise fail(func, arg, value, f"a list of {size} finite numbers")
    return arr


def choice(func: str, arg: str, value: object, allowed: Sequence[str]) -> str:
    if value not in allowed:
        raise fail(func, arg, value, "one of " + ", ".join(repr(a) for a in allowed))
    return value  # type: ignore[return-value]


def positive(func: str, arg: str, value: object, allow_zero: bool = False) -> float:
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise fail(func, arg, value, "a number") from None
    if not np.isfinite(number) or number < 0 or (number == 0 and not allow_zero):
        raise fail(func, arg, value, "a non-negative number" if allow_zero else "a positive number")
    return number


def number(func: str, arg: str, value: object) -> float:
    try:
        out = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise fail(func, arg, value, "a number") from None
    if not np.isfinite(out):
        raise fail(func, arg, value, "a finite number")
    return out


def count(func: str, arg: str, value: object, minimum: int = 0) -> int:
    """An integer >= ``minimum`` (integer-valued floats accepted)."""
    out = number(func, arg, value)
    if out != int(out) or out < minimum:
        raise fail(func, arg, value, f"an integer >= {minimum}")
    return int(out)
