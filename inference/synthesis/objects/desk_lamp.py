"""Desk lamps: a round or square base, a straight, jointed (two arms with ball joints) or gooseneck stem, and
a conical, bell or cylindrical shade with a bulb."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "desk lamp"
PAPER_NAME = "DeskLamp"


def shade_outline(rng: np.random.Generator, kind: str, r: float, h: float) -> tuple[np.ndarray, list[int]]:
    """Open shade outline from the top opening (small radius) down to the rim (X = radius, Y = height)."""
    top = r * rng.uniform(0.25, 0.5)
    if kind == "cone":
        pts, codes = [[top, h], [r, 0.0]], [1, 1, 1, 1]
    elif kind == "bell":
        pts, codes = [[top, h], [r * 0.7, h * 0.6], [r, 0.0]], [0] * 6
    else:
        pts, codes = [[r * 0.95, h], [r, 0.0]], [1, 1, 1, 1]
    return np.array([[x, y, 0.0] for x, y in pts]), codes


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    parts: list[PartCalls] = []
    base_r, base_h = rng.uniform(0.07, 0.12), rng.uniform(0.015, 0.04)
    if rng.random() < 0.7:
        parts.append(kit.cylinder("lamp base", [0.0, base_h / 2, 0.0], base_r, base_h))
    else:
        parts.append(kit.box("lamp base", [0.0, base_h / 2, 0.0], [2 * base_r, base_h, 1.6 * base_r], bevel=0.2))
    stem = ("straight", "jointed", "gooseneck")[rng.integers(3)]
    r = rng.uniform(0.006, 0.012)
    y0 = base_h
    if stem == "straight":
        top = np.array([0.0, y0 + rng.uniform(0.3, 0.45), 0.0])
        parts.append(kit.rod("lamp post", [[0.0, y0, 0.0], top], r))
        head = top
    elif stem == "jointed":
        elbow = np.array([0.0, y0 + rng.uniform(0.2, 0.3), -rng.uniform(0.0, 0.1)])
        head = elbow + np.array([0.0, rng.uniform(0.05, 0.15), rng.uniform(0.15, 0.3)])
        parts.append(kit.rod("lower arm", [[0.0, y0, 0.0], elbow], r))
        parts.append(kit.sphere("joint", elbow, [r * 2, r * 2, r * 2]))
        parts.append(kit.rod("upper arm", [elbow, head], r))
    else:
        mid = np.array([0.0, y0 + rng.uniform(0.2, 0.3), rng.uniform(-0.05, 0.05)])
        head = np.array([0.0, mid[1] + rng.uniform(0.05, 0.1), rng.uniform(0.1, 0.2)])
        parts.append(kit.rod("gooseneck", [[0.0, y0, 0.0], mid, head], r * 1.2, smooth=True))
    shade_r, shade_h = rng.uniform(0.06, 0.12), rng.uniform(0.06, 0.14)
    kind = ("cone", "bell", "cylinder")[rng.integers(3)]
    outline, codes = shade_outline(rng, kind, shade_r, shade_h)
    rim = head - np.array([0.0, shade_h * 0.8, 0.0])
    parts.append(kit.revolve("lamp shade", rim, outline, codes, rng.uniform(0.002, 0.005)))
    parts.append(kit.sphere("bulb", rim + np.array([0.0, shade_h * 0.4, 0.0]), [shade_r * 0.35] * 3))
    return NAME, parts
