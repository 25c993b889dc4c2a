"""Table lamps: a disc, square, ball, vase or column base, a plain or knopped stem (or none above a tall vase
base), a drum, cone or bell shade on a wire harp with a finial or on a spider fitting, a bulb, and an optional
switch."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.desk_lamp import shade_outline
from inference.synthesis.objects.vessels import profile

NAME = "lamp"
PAPER_NAME = "Lamp"
BASES = ("disc", "square", "ball", "vase", "column")
SHADES = ("drum", "cone", "bell")


def _base(rng: np.random.Generator, kind: str) -> tuple[list[PartCalls], float, float]:
    """The base parts, their top height and their half width."""
    if kind == "disc":
        r, h = rng.uniform(0.07, 0.11), rng.uniform(0.02, 0.04)
        return [kit.cylinder("base", [0.0, h / 2, 0.0], r, h)], h, r
    if kind == "square":
        w, h = rng.uniform(0.12, 0.18), rng.uniform(0.02, 0.05)
        return [kit.box("base", [0.0, h / 2, 0.0], [w, h, w], bevel=0.15)], h, w / 2
    if kind == "ball":
        r = rng.uniform(0.06, 0.1)
        foot = kit.cylinder("base", [0.0, 0.01, 0.0], r * 0.5, 0.02)
        return [foot, kit.sphere("base", [0.0, 0.015 + r * 0.95, 0.0], [r] * 3)], 0.015 + r * 1.9, r
    if kind == "vase":
        r, h = rng.uniform(0.06, 0.1), rng.uniform(0.18, 0.3)
        outline, codes = profile([[0.0, 0.0], [r * 0.6, 0.0], [r, h * 0.4], [r * 0.35, h * 0.9], [r * 0.3, h]], 2)
        return [kit.revolve("base", [0.0, 0.0, 0.0], outline, codes, 0.004)], h, r
    w, h = rng.uniform(0.06, 0.1), rng.uniform(0.2, 0.35)
    plinth = kit.box("base", [0.0, 0.01, 0.0], [w * 1.6, 0.02, w * 1.6], bevel=0.1)
    return [plinth, kit.box("base", [0.0, 0.02 + h / 2, 0.0], [w, h, w], bevel=0.05)], 0.02 + h, w * 0.8


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    base_kind = BASES[rng.integers(len(BASES))]
    parts, y, half = _base(rng, base_kind)
    sr = rng.uniform(0.006, 0.012)
    stem_h = rng.uniform(0.04, 0.1) if base_kind in ("vase", "column") else rng.uniform(0.2, 0.35)
    parts.append(kit.rod("stem", [[0.0, y - 0.002, 0.0], [0.0, y + stem_h, 0.0]], sr))
    if base_kind in ("disc", "square") and rng.random() < 0.5:
        knops = int(rng.integers(1, 4))
        for k in range(knops):
            parts.append(kit.sphere("knob", [0.0, y + stem_h * (k + 1) / (knops + 1), 0.0], [sr * 2.2] * 3))
    y += stem_h
    parts.append(kit.cylinder("socket", [0.0, y + 0.015, 0.0], sr * 1.8, 0.03))
    bulb_r = rng.uniform(0.025, 0.035)
    parts.append(kit.sphere("bulb", [0.0, y + 0.03 + bulb_r * 0.9, 0.0], [bulb_r, bulb_r * 1.2, bulb_r]))
    shade = SHADES[rng.integers(len(SHADES))]
    shade_r = max(half * rng.uniform(1.1, 1.7), 0.1)
    shade_h = shade_r * rng.uniform(0.7, 1.1)
    rim = y + 0.03 - shade_h * rng.uniform(0.15, 0.3)
    outline, codes = shade_outline(rng, "cylinder" if shade == "drum" else shade, shade_r, shade_h)
    parts.append(kit.revolve("shade", [0.0, rim, 0.0], outline, codes, rng.uniform(0.002, 0.004)))
    top = rim + shade_h
    if rng.random() < 0.5:
        wire = 0.002
        for sx in (-1, 1):
            parts.append(kit.rod("harp", [[sx * sr * 2, y + 0.02, 0.0], [sx * outline[0][0] * 0.5, top - 0.02, 0.0],
                                          [0.0, top + 0.01, 0.0]], wire, smooth=True))
        parts.append(kit.sphere("finial", [0.0, top + 0.02, 0.0], [0.012] * 3))
    if rng.random() < 0.4:
        if base_kind in ("disc", "square"):  # on the base, else a turn knob on the socket
            parts.append(kit.box("switch", [half * 0.6, y - stem_h + 0.006, half * 0.4], [0.02, 0.012, 0.012]))
        else:
            parts.append(kit.cylinder("switch", [0.0, y + 0.015, sr * 2], 0.006, 0.012, axis=[0.0, 0.0, 1.0]))
    return NAME, parts
