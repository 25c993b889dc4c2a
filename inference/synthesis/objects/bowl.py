"""Bowls: a hemispherical, conical or flat-bottomed wall of revolution, with an optional foot ring and rim."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.vessels import profile

NAME = "bowl"
PAPER_NAME = "Bowl"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    r, h = rng.uniform(0.07, 0.15), rng.uniform(0.04, 0.09)
    style = ("round", "conical", "flat")[rng.integers(3)]
    foot = rng.random() < 0.5
    y0 = rng.uniform(0.006, 0.012) if foot else 0.0
    base = r * rng.uniform(0.25, 0.5)
    if style == "round":
        pts, corners = [[0.0, 0.0], [base, 0.0], [r * 0.85, h * 0.55], [r, h]], 1
    elif style == "conical":
        pts, corners = [[0.0, 0.0], [base, 0.0], [r, h]], 3
    else:
        pts, corners = [[0.0, 0.0], [base * 1.4, 0.0], [r * 0.95, h * 0.4], [r, h]], 2
    outline, codes = profile(pts, corners)
    parts = [kit.revolve("bowl", [0.0, y0, 0.0], outline, codes, rng.uniform(0.003, 0.007))]
    if foot:
        parts.append(kit.revolve("foot ring", [0.0, 0.0, 0.0],
                                 np.array([[base * 0.9, 0.0, 0.0], [base * 0.95, y0 * 1.2, 0.0]]), [1, 1, 1, 1],
                                 0.003))
    if rng.random() < 0.3:
        parts.append(kit.ring("rim", [0.0, y0 + h, 0.0], r, rng.uniform(0.003, 0.006)))
    return NAME, parts
