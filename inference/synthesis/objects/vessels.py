"""Outlines shared by the vessel categories: closed-bottom revolution profiles (X = radius, Y = height)."""

from __future__ import annotations

import numpy as np


def profile(points: list[list[float]], corners: int) -> tuple[np.ndarray, list[int]]:
    """Outline knots and handle codes: the first ``corners`` knots are VECTOR corners, the rest AUTO-smooth."""
    codes = [1] * (2 * corners) + [0] * (2 * (len(points) - corners))
    return np.array([[x, y, 0.0] for x, y in points]), codes


def cup(rng: np.random.Generator, r: float, h: float, flare: float) -> tuple[np.ndarray, list[int]]:
    """A flat-bottomed cup wall from the axis out to ``r``, up to ``h``, the rim ``flare`` times wider."""
    return profile([[0.0, 0.0], [r, 0.0], [r * (1 + flare) / 2 * rng.uniform(0.98, 1.02), h / 2],
                    [r * flare, h]], 2)
