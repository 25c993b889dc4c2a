"""Forks lying flat: a one-piece slotted sheet, a sheet head in a thick grip, a two-tined carving fork with
bolster and riveted handle, a wire fork (an array of tines on a head plate), or a flat blank slotted by boolean
cuts; 2-5 tines."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.parts import utensil

NAME = "fork"
PAPER_NAME = "Fork"
STYLES = ("sheet", "grip", "carving", "wire", "slotted")


def _handle(rng: np.random.Generator, x0: float, x1: float, y: float, r: float) -> PartCalls:
    """A grip from x0 back to x1, round or square, slightly tapered, straight or gently bowed."""
    kind = ("circle", "square", "polygon")[rng.integers(3)]
    mid = [(x0 + x1) / 2, y + r * rng.uniform(0.0, 0.8), 0.0]
    return kit.rod("handle", [[x0, y, 0.0], mid, [x1, y, 0.0]], r, kind, radii=[1.0, 1.1, rng.uniform(0.6, 0.9)],
                   smooth=True, sides=8)


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = STYLES[rng.integers(len(STYLES))]
    length = rng.uniform(0.17, 0.23)
    parts: list[PartCalls] = []
    if style == "sheet":
        parts.append(utensil.fork(rng, kit.lying([length / 2, 0.008, 0.0], length)))
        return NAME, parts
    if style == "grip":
        head = length * rng.uniform(0.6, 0.75)
        r = rng.uniform(0.005, 0.008)
        parts.append(utensil.fork(rng, kit.lying([length - head / 2, r, 0.0], head)))
        parts[-1].label = "head"
        parts.append(_handle(rng, length - head * 0.7, 0.0, r, r))
        return NAME, parts
    if style == "carving":
        tine_l, gap, r = length * rng.uniform(0.3, 0.4), rng.uniform(0.012, 0.02), rng.uniform(0.0018, 0.003)
        y = rng.uniform(0.008, 0.012)
        x0 = length - tine_l
        tine = kit.rod("tines", [[x0, y, -gap / 2], [x0 + tine_l * 0.6, y, -gap / 2],
                                 [length, y + tine_l * rng.uniform(0.0, 0.2), -gap / 2]], r, radii=[1.0, 0.9, 0.3],
                       smooth=True)
        parts.append(kit.array_line(tine, 2, [0.0, 0.0, gap]))
        parts.append(kit.box("neck", [x0, y, 0.0], [0.008, 2.5 * r, gap + 2 * r], bevel=0.3))
        bolster = length * rng.uniform(0.08, 0.12)
        parts.append(kit.cylinder("bolster", [x0 - bolster / 2, y, 0.0], y * 0.7, bolster, axis=[1.0, 0.0, 0.0]))
        grip = x0 - bolster
        parts.append(kit.box("handle", [grip / 2, y, 0.0], [grip, y * 1.6, y * 1.2], bevel=0.2))
        rivets = int(rng.integers(2, 4))
        step = grip * 0.6 / (rivets - 1)
        rivet = kit.cylinder("rivet", [grip * 0.2, y, 0.0], y * 0.15, y * 1.65, apply=True)
        parts.append(kit.array_line(rivet, rivets, [step, 0.0, 0.0]))
        return NAME, parts
    tines = int(rng.integers(2, 6))
    width = rng.uniform(0.018, 0.03) * (0.7 + 0.1 * tines)
    tine_l = length * rng.uniform(0.18, 0.3)
    neck_x = length - tine_l
    y = rng.uniform(0.004, 0.008)
    if style == "wire":
        r = min(width / tines * 0.3, 0.0018)
        step = width / (tines - 1) if tines > 1 else 0.0
        tine = kit.rod("tines", [[neck_x - 0.004, y, -width / 2], [length, y + tine_l * 0.1, -width / 2]], r,
                       radii=[1.0, 0.5])
        parts.append(kit.array_line(tine, tines, [0.0, 0.0, step]))
        head = kit.rounded_outline([neck_x - 0.012, y, 0.0], 0.03, width + 4 * r, rng.uniform(0.2, 0.6))
        parts.append(kit.panel("head", head, 2 * r))
        parts.append(_handle(rng, neck_x - 0.024, 0.0, y, rng.uniform(0.003, 0.005)))
        return NAME, parts
    # slotted: a flat blank with (tines - 1) slots cut by an array of boxes
    t = rng.uniform(0.002, 0.003)
    blank = kit.box("head", [neck_x + tine_l * 0.3, y, 0.0], [tine_l * 1.6, t, width], bevel=0.1)
    slot_w = width / tines * rng.uniform(0.35, 0.55)
    slot = kit.box("slot", [length - tine_l * 0.45, y, -width / 2 + width / tines], [tine_l * 1.1, 4 * t, slot_w],
                   apply=True)
    parts.append(kit.cut(blank, kit.array_line(slot, tines - 1, [0.0, 0.0, width / tines])))
    parts.append(_handle(rng, neck_x - tine_l * 0.5, 0.0, y, rng.uniform(0.0035, 0.006)))
    return NAME, parts
