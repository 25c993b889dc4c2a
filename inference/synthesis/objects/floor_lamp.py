"""Floor lamps: a disc, cross or tripod base, a tall straight or arched pole, and a drum, cone or globe shade."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.desk_lamp import shade_outline

NAME = "floor lamp"
PAPER_NAME = "FloorLamp"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    parts: list[PartCalls] = []
    height = rng.uniform(1.4, 1.8)
    r = rng.uniform(0.01, 0.018)
    base = ("disc", "cross", "tripod")[rng.integers(3)]
    y0 = 0.03
    if base == "disc":
        parts.append(kit.cylinder("lamp base", [0.0, 0.015, 0.0], rng.uniform(0.12, 0.18), 0.03))
    elif base == "cross":
        reach = rng.uniform(0.15, 0.22)
        parts.append(kit.box("lamp base", [0.0, 0.015, 0.0], [2 * reach, 0.03, 0.04]))
        parts.append(kit.box("lamp base", [0.0, 0.015, 0.0], [0.04, 0.03, 2 * reach]))
    else:
        y0 = rng.uniform(0.3, 0.5)
        spread = rng.uniform(0.2, 0.3)
        for k in range(3):
            a = 2 * np.pi * k / 3 + np.pi / 2
            parts.append(kit.rod("tripod leg", [[spread * np.cos(a), 0.0, spread * np.sin(a)], [0.0, y0, 0.0]], r))
    arched = rng.random() < 0.35
    if arched:
        reach = rng.uniform(0.3, 0.5)
        pts = [[0.0, y0, 0.0], [0.0, height * 0.7, 0.0], [reach * 0.6, height, 0.0], [reach, height * 0.95, 0.0]]
        parts.append(kit.rod("lamp pole", pts, r, smooth=True))
        hang = np.array([reach, height * 0.95, 0.0])
    else:
        parts.append(kit.rod("lamp pole", [[0.0, y0, 0.0], [0.0, height, 0.0]], r))
        hang = np.array([0.0, height, 0.0])
    kind = ("drum", "cone", "globe")[rng.integers(3)]
    if kind == "globe":
        g = rng.uniform(0.1, 0.18)
        parts.append(kit.sphere("lamp shade", hang - np.array([0.0, g * (0.9 if arched else -0.9), 0.0]), [g] * 3))
        return NAME, parts
    shade_r, shade_h = rng.uniform(0.15, 0.25), rng.uniform(0.15, 0.3)
    outline, codes = shade_outline(rng, "cylinder" if kind == "drum" else "cone", shade_r, shade_h)
    rim = hang - np.array([0.0, shade_h * (1.0 if arched else 0.6), 0.0])
    parts.append(kit.revolve("lamp shade", rim, outline, codes, rng.uniform(0.003, 0.006)))
    return NAME, parts
