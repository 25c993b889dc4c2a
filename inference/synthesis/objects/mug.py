"""Mugs and cups: a straight, tapered or bellied body of revolution, a C, D or ring handle, and an optional
saucer."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.vessels import cup, profile

NAME = "mug"
PAPER_NAME = "Cup"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    saucer = rng.random() < 0.3
    y0 = 0.012 if saucer else 0.0
    r, h = rng.uniform(0.035, 0.05), rng.uniform(0.06, 0.11)
    style = ("straight", "tapered", "bellied")[rng.integers(3)]
    if style == "bellied":
        outline, codes = profile([[0.0, 0.0], [r * 0.8, 0.0], [r * 1.1, h * 0.45], [r, h]], 2)
    else:
        outline, codes = cup(rng, r, h, 1.0 if style == "straight" else rng.uniform(1.1, 1.3))
    t = rng.uniform(0.003, 0.006)
    parts = [kit.revolve("mug body", [0.0, y0, 0.0], outline, codes, t)]
    grip = rng.uniform(0.005, 0.009)
    shape = ("C", "D", "ring")[rng.integers(3)]
    x = r * (1.0 if style == "straight" else 1.05)
    top, bottom = y0 + h * rng.uniform(0.75, 0.85), y0 + h * rng.uniform(0.2, 0.3)
    reach = rng.uniform(0.025, 0.04)
    if shape == "C":
        parts.append(kit.arc_rod("handle", [x - 0.002, top, 0.0], [x + reach, (top + bottom) / 2, 0.0],
                                 [x - 0.002, bottom, 0.0], grip))
    elif shape == "D":
        pts = [[x - 0.002, top, 0.0], [x + reach, top, 0.0], [x + reach, bottom, 0.0], [x - 0.002, bottom, 0.0]]
        parts.append(kit.rod("handle", pts, grip, smooth=rng.random() < 0.5))
    else:
        hr = (top - bottom) / 2 * rng.uniform(0.5, 0.8)
        parts.append(kit.ring("handle", [x + hr * 0.8, (top + bottom) / 2, 0.0], hr, grip, axis=[0.0, 0.0, 1.0]))
    if saucer:
        sr = r * rng.uniform(1.8, 2.4)
        plate, pcodes = profile([[0.0, 0.0], [sr * 0.5, 0.0], [sr, 0.012]], 2)
        parts.append(kit.revolve("saucer", [0.0, 0.0, 0.0], plate, pcodes, 0.004))
    return NAME, parts
