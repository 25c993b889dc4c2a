"""Vases: an amphora, urn, cylinder or bud body of revolution, with optional side handles and a base plinth."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.vessels import profile

NAME = "vase"
PAPER_NAME = "Vase"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("amphora", "urn", "cylinder", "bud")[rng.integers(4)]
    r, h = rng.uniform(0.06, 0.12), rng.uniform(0.2, 0.45)
    plinth = rng.uniform(0.015, 0.03) if rng.random() < 0.35 else 0.0
    if style == "amphora":
        pts = [[0.0, 0.0], [r * 0.5, 0.0], [r * 1.3, h * 0.35], [r * 0.45, h * 0.8], [r * 0.7, h]]
    elif style == "urn":
        pts = [[0.0, 0.0], [r * 0.7, 0.0], [r * 1.2, h * 0.5], [r * 0.9, h * 0.85], [r * 1.1, h]]
    elif style == "cylinder":
        pts = [[0.0, 0.0], [r, 0.0], [r * rng.uniform(0.9, 1.2), h]]
    else:
        pts = [[0.0, 0.0], [r * 0.6, 0.0], [r, h * 0.25], [r * 0.2, h * 0.75], [r * 0.35, h]]
    outline, codes = profile(pts, 2)
    parts = [kit.revolve("vase body", [0.0, plinth, 0.0], outline, codes, rng.uniform(0.003, 0.006))]
    if plinth:
        parts.append(kit.cylinder("base", [0.0, plinth / 2, 0.0], r * rng.uniform(0.6, 0.9), plinth))
    if style in ("amphora", "urn") and rng.random() < 0.6:
        top, low = plinth + h * 0.9, plinth + h * 0.55
        neck_x = pts[3][0]
        for sx in (-1, 1):
            parts.append(kit.arc_rod("handle", [sx * neck_x * 0.95, top, 0.0],
                                     [sx * (neck_x + r * 0.6), (top + low) / 2 + h * 0.05, 0.0],
                                     [sx * pts[2][0] * 0.95, low, 0.0], rng.uniform(0.005, 0.01)))
    return NAME, parts
