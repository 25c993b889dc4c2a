"""Spoons: a one-piece dented sheet lying flat, a sheet bowl in a thick grip, a ladle (a hemispherical bowl
with a long rising handle and hook), a soup spoon (a deep flat-bottomed bowl with a short raised handle), or a
measuring spoon (a round bowl with a flat, holed handle)."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.vessels import profile
from inference.synthesis.parts import utensil

NAME = "spoon"
PAPER_NAME = "Spoon"
STYLES = ("sheet", "grip", "ladle", "soup", "measuring")


def _round_bowl(rng: np.random.Generator, r: float, depth: float, flat: float) -> PartCalls:
    outline, codes = profile([[0.0, 0.0], [r * flat, 0.0], [r * 0.8, depth * 0.5], [r, depth]], 2)
    return kit.revolve("bowl", [0.0, 0.0, 0.0], outline, codes, rng.uniform(0.0015, 0.003))


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = STYLES[rng.integers(len(STYLES))]
    parts: list[PartCalls] = []
    if style == "sheet":
        length = rng.uniform(0.14, 0.21)
        parts.append(utensil.spoon(rng, kit.lying([length / 2, 0.008, 0.0], length)))
    elif style == "grip":
        length = rng.uniform(0.16, 0.22)
        head = length * rng.uniform(0.55, 0.7)
        r = rng.uniform(0.005, 0.008)
        parts.append(utensil.spoon(rng, kit.lying([length - head / 2, r, 0.0], head)))
        parts[-1].label = "bowl"
        kind = ("circle", "square", "polygon")[rng.integers(3)]
        parts.append(kit.rod("handle", [[length - head * 0.7, r, 0.0], [0.0, r, 0.0]], r, kind,
                             radii=[0.8, 1.1], sides=6))
    elif style == "ladle":
        r, depth = rng.uniform(0.035, 0.05), rng.uniform(0.03, 0.045)
        parts.append(_round_bowl(rng, r, depth, rng.uniform(0.1, 0.4)))
        reach, rise = rng.uniform(0.2, 0.3), rng.uniform(0.15, 0.25)
        hr = rng.uniform(0.0035, 0.005)
        kind = ("circle", "square")[rng.integers(2)]
        end = [-r - reach, depth + rise, 0.0]
        parts.append(kit.rod("handle", [[-r * 0.95, depth, 0.0], [-r - reach * 0.3, depth + rise * 0.6, 0.0], end],
                             hr, kind, smooth=True))
        if rng.random() < 0.6:
            hook = rng.uniform(0.01, 0.018)
            parts.append(kit.arc_rod("hook", end, [end[0] - hook, end[1] + hook, 0.0], [end[0] - 2 * hook, end[1], 0.0],
                                     hr * 0.8))
    elif style == "soup":
        r, depth = rng.uniform(0.022, 0.03), rng.uniform(0.015, 0.022)
        foot = rng.random() < 0.5
        y0 = 0.004 if foot else 0.0
        outline, codes = profile([[0.0, 0.0], [r * 0.5, 0.0], [r * 0.95, depth * 0.4], [r, depth]], 2)
        parts.append(kit.revolve("bowl", [0.0, y0, 0.0], outline, codes, 0.002))
        if foot:
            parts.append(kit.ring("foot", [0.0, y0 / 2, 0.0], r * 0.45, y0 / 2))
        hl = rng.uniform(0.06, 0.09)
        kind = ("square", "circle")[rng.integers(2)]
        parts.append(kit.rod("handle", [[-r * 0.9, y0 + depth * 0.8, 0.0], [-r - hl, y0 + depth + hl * 0.45, 0.0]],
                             rng.uniform(0.004, 0.006), kind, radii=[1.0, rng.uniform(0.7, 1.3)]))
    else:
        r, depth = rng.uniform(0.015, 0.03), rng.uniform(0.01, 0.018)
        parts.append(_round_bowl(rng, r, depth, rng.uniform(0.0, 0.3)))
        hl, hw, t = rng.uniform(0.06, 0.1), rng.uniform(0.01, 0.016), rng.uniform(0.002, 0.003)
        handle = kit.box("handle", [-r - hl / 2 + 0.002, depth - t / 2, 0.0], [hl, t, hw], bevel=0.1)
        if rng.random() < 0.7:
            kit.cut(handle, kit.cylinder("hole", [-r - hl + hw * 0.6, depth - t / 2, 0.0], hw * 0.22, t * 4))
        parts.append(handle)
    return NAME, parts
