"""Louvered doors: stile-and-rail leaves whose openings hold arrays of tilted slats (4-20 per opening): full louver,
two louver sections, louvers over a panel, closet pairs, bifolds (two or four leaves on a track) and plantation
shutters with a tilt rod; with or without a frame; levers or knobs and hinges, or knobs and pivots on a bifold."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import door_leaf, kit
from inference.synthesis.objects.door_leaf import GAP, Opening
from inference.synthesis.sampling import axis_angle

NAME = "louver door"
PAPER_NAME = "LouverDoor"


def louvers(rng: np.random.Generator, o: Opening, t: float, tilt: float, pitch: float,
            tilt_rod: bool = False) -> list[PartCalls]:
    """Slats across an opening, each turned ``tilt`` radians about x, repeated upwards (4-20 of them)."""
    n = int(np.clip(round(o.h / pitch), 4, 20))
    step = o.h / n
    # The slat's chord overlaps the next slat's when seen from the front and stays inside the leaf's thickness.
    chord = min(step * rng.uniform(1.1, 1.4) / np.sin(tilt), t * 0.95 / np.cos(tilt))
    slat = kit.box("louver", [o.x, o.y - o.h / 2 + step / 2, 0.0], [o.w + 0.01, rng.uniform(0.006, 0.01), chord],
                   rotation=axis_angle([1.0, 0.0, 0.0], tilt), apply=True)
    parts = [kit.array_line(slat, n, [0.0, step, 0.0])]
    if tilt_rod:
        parts.append(kit.box("tilt rod", [o.x, o.y, t * 0.5 + 0.006], [0.012, o.h * 0.95, 0.01], bevel=0.3))
    return parts


def _leaf(rng: np.random.Generator, x: float, w: float, h: float, t: float, style: str, tilt: float,
          pitch: float) -> list[PartCalls]:
    rails = door_leaf.rails_for(rng, h, lock=style != "full")
    parts, openings = door_leaf.leaf(rng, x, w, h, t, rails, stile=min(rng.uniform(0.06, 0.12), w * 0.18))
    if style == "over panel":
        parts += door_leaf.panel(rng, openings[0], t)
        openings = openings[1:]
    for o in openings:
        parts += louvers(rng, o, t, tilt, pitch, tilt_rod=style == "shutter")
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    layout = ("single", "pair", "bifold")[rng.integers(3)]
    style = ("full", "two sections", "over panel", "shutter")[rng.integers(4)]
    t = rng.uniform(0.03, 0.045)
    h = rng.uniform(1.2, 2.1) if layout != "single" else rng.uniform(1.9, 2.1)
    tilt, pitch = rng.uniform(0.5, 0.9), rng.uniform(0.04, 0.12)
    parts: list[PartCalls] = []
    if layout == "single":
        w = rng.uniform(0.6, 0.9)
        parts += _leaf(rng, 0.0, w - 0.004, h, t, style, tilt, pitch)
        parts += door_leaf.fittings(rng, 0.0, w, h, t, hinge_side=-1)
        total = w
    else:
        leaves = 2 if layout == "pair" else int(rng.choice([2, 4]))
        lw = rng.uniform(0.3, 0.45) if layout == "bifold" else rng.uniform(0.4, 0.6)
        total = leaves * lw
        for k in range(leaves):
            x = -total / 2 + lw * (k + 0.5)
            parts += _leaf(rng, x, lw - 0.004, h, t, style, tilt, pitch)
            if layout == "pair":
                parts += door_leaf.fittings(rng, x, lw, h, t, hinge_side=-1 if k == 0 else 1, kinds=("knob",))
        if layout == "bifold":
            parts.append(kit.box("track", [0.0, GAP + h + 0.02, 0.0], [total, 0.03, t * 1.2]))
            for k in range(leaves):
                edge = -total / 2 + lw * k + (0.03 if k % 2 == 0 else lw - 0.03)
                parts.append(kit.cylinder("pivot", [edge, GAP + h + 0.005, 0.0], 0.006, 0.02))
            for side in (-1, 1) if leaves == 4 else (1,):
                x = side * (total / 2 - lw) if leaves == 4 else total / 2 - lw * 0.5
                parts.append(kit.sphere("knob", [x - side * 0.04, GAP + h * 0.5, t / 2 + 0.015],
                                        [0.015, 0.015, 0.013]))
    if rng.random() < 0.65:
        parts += door_leaf.frame(rng, total + 0.01, h + GAP + (0.04 if layout == "bifold" else 0.0),
                                 rng.uniform(0.08, 0.13))
    return NAME, parts
