"""Wine glasses: a tulip, balloon, flute, coupe or martini bowl of revolution on a plain, knopped or faceted
stem and a flat or domed foot; or a stemless tulip, balloon or flute tumbler."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.vessels import profile

NAME = "wineglass"
PAPER_NAME = "Wineglass"
BOWLS = ("tulip", "balloon", "flute", "coupe", "martini")
STEMS = ("plain", "knopped", "faceted", "stemless")


def _bowl(kind: str, r: float, h: float) -> list[list[float]]:
    """Outline knots of the bowl from its base on the axis (X = radius, Y = height)."""
    if kind == "tulip":
        return [[0.0, 0.0], [r * 0.35, 0.0], [r * 1.05, h * 0.45], [r * 0.85, h]]
    if kind == "balloon":
        return [[0.0, 0.0], [r * 0.3, 0.0], [r * 1.2, h * 0.4], [r * 0.75, h]]
    if kind == "flute":
        return [[0.0, 0.0], [r * 0.2, 0.0], [r * 0.6, h * 0.3], [r * 0.65, h]]
    if kind == "coupe":
        return [[0.0, 0.0], [r * 0.3, 0.0], [r * 0.9, h * 0.25], [r * 1.1, h * 0.35]]
    return [[0.0, 0.0], [r * 0.08, 0.0], [r * 1.15, h * 0.6]]


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    kind = BOWLS[rng.choice(len(BOWLS), p=[0.25, 0.25, 0.2, 0.15, 0.15])]
    stem = STEMS[rng.choice(len(STEMS), p=[0.35, 0.25, 0.2, 0.2])]
    if stem == "stemless" and kind in ("coupe", "martini"):  # without a stem these are bowls, not glasses
        stem = "plain"
    r, h = rng.uniform(0.035, 0.05), rng.uniform(0.07, 0.11)
    parts: list[PartCalls] = []
    if stem == "stemless":
        y0 = 0.0
        pts = [[0.0, 0.0], [r * 0.6, 0.0]] + _bowl(kind, r, h)[2:]
    else:
        foot_r, foot_t = r * rng.uniform(1.0, 1.5), rng.uniform(0.003, 0.005)
        if rng.random() < 0.5:
            parts.append(kit.cylinder("foot", [0.0, foot_t / 2, 0.0], foot_r, foot_t))
        else:
            foot, fcodes = profile([[0.0, foot_t * 3], [foot_r * 0.3, foot_t * 1.5], [foot_r, 0.0]], 1)
            parts.append(kit.revolve("foot", [0.0, 0.0, 0.0], foot, fcodes, foot_t))
        stem_h = rng.uniform(0.05, 0.09) * (1.3 if kind == "coupe" else 1.0)
        sr = rng.uniform(0.003, 0.005)
        base = [0.0, foot_t * 0.5, 0.0]
        y0 = foot_t + stem_h
        if stem == "faceted":
            parts.append(kit.rod("stem", [base, [0.0, y0 + 0.002, 0.0]], sr * 1.2, "polygon", radii=[1.3, 0.9],
                                 sides=int(rng.choice([6, 8]))))
        else:
            parts.append(kit.rod("stem", [base, [0.0, foot_t + stem_h * 0.5, 0.0], [0.0, y0 + 0.002, 0.0]], sr,
                                 radii=[1.6, 1.0, 1.3], smooth=True))
        if stem == "knopped":
            knops = int(rng.integers(1, 3))
            for k in range(knops):
                parts.append(kit.sphere("knob", [0.0, foot_t + stem_h * (0.4 + 0.3 * k), 0.0],
                                        [sr * 2.2, sr * 1.6, sr * 2.2]))
        pts = _bowl(kind, r, h)
    outline, codes = profile(pts, 2)
    parts.append(kit.revolve("bowl", [0.0, y0, 0.0], outline, codes, rng.uniform(0.0015, 0.003)))
    if rng.random() < 0.3:
        top = pts[-1]
        parts.append(kit.ring("rim", [0.0, y0 + top[1], 0.0], top[0], 0.0015))
    return NAME, parts
