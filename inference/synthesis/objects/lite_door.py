"""Glazed (lite) doors: stile-and-rail leaves whose openings hold glass lites, with muntin grids (arrays of bars):
full-lite, French (divided lites), half-lite over raised panels, stacked horizontal lites, French pairs with an
astragal, and doors flanked by sidelites and a transom; in a frame with optional casing, a lever, knob or pull
and hinges."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import door_leaf, kit
from inference.synthesis.objects.door_leaf import GAP, Opening

NAME = "lite door"
PAPER_NAME = "LiteDoor"


def lite(rng: np.random.Generator, o: Opening, t: float, grid: tuple[int, int] = (1, 1)) -> list[PartCalls]:
    """A glass lite filling an opening, divided by ``grid`` (columns, rows) with muntin arrays."""
    parts = [kit.box("lite", [o.x, o.y, 0.0], [o.w + 0.01, o.h + 0.01, 0.006])]
    cols, rows = grid
    bar, depth = rng.uniform(0.015, 0.03), t * rng.uniform(0.5, 0.8)
    if cols > 1:
        m = kit.box("muntin", [o.x - o.w / 2 + o.w / cols, o.y, 0.0], [bar, o.h, depth], apply=True)
        parts.append(kit.array_line(m, cols - 1, [o.w / cols, 0.0, 0.0]))
    if rows > 1:
        m = kit.box("muntin", [o.x, o.y - o.h / 2 + o.h / rows, 0.0], [o.w, bar, depth], apply=True)
        parts.append(kit.array_line(m, rows - 1, [0.0, o.h / rows, 0.0]))
    return parts


def _glazed_leaf(rng: np.random.Generator, x: float, w: float, h: float, t: float, style: str) -> list[PartCalls]:
    if style == "half lite":
        rails = door_leaf.rails_for(rng, h, lock=True)
    elif style == "horizontal lites":
        rails = door_leaf.rails_for(rng, h, lock=False, extra=int(rng.integers(2, 5)))
    else:
        rails = door_leaf.rails_for(rng, h, lock=False)
    parts, openings = door_leaf.leaf(rng, x, w, h, t, rails)
    if style == "half lite":
        low, high = openings
        if rng.random() < 0.5:  # two panels side by side, split by a mullion
            parts.append(kit.box("mullion", [low.x, low.y, 0.0], [0.08, low.h, t]))
            for s in (-1, 1):
                parts += door_leaf.panel(rng, Opening(low.x + s * (low.w / 4 + 0.02), low.y, low.w / 2 - 0.04,
                                                      low.h), t)
        else:
            parts += door_leaf.panel(rng, low, t)
        grid = (int(rng.integers(1, 4)), int(rng.integers(1, 4)))
        parts += lite(rng, high, t, grid)
    elif style == "horizontal lites":
        for o in openings:
            parts += lite(rng, o, t)
    elif style == "full lite":
        parts += lite(rng, openings[0], t)
    else:  # divided lites
        parts += lite(rng, openings[0], t, (int(rng.integers(2, 4)), int(rng.integers(3, 6))))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("full lite", "french", "half lite", "horizontal lites", "french pair", "sidelites")[rng.integers(6)]
    t = rng.uniform(0.035, 0.05)
    h = rng.uniform(1.95, 2.2)
    depth = rng.uniform(0.1, 0.15)
    parts: list[PartCalls] = []
    if style == "french pair":
        lw = rng.uniform(0.55, 0.8)
        leaf_style = ("french", "full lite", "half lite")[rng.integers(3)]
        for s in (-1, 1):
            parts += _glazed_leaf(rng, s * lw / 2, lw - 0.004, h, t, leaf_style)
            parts += door_leaf.fittings(rng, s * lw / 2, lw, h, t, hinge_side=s, kinds=("lever",))
        parts.append(kit.box("astragal", [0.0, GAP + h / 2, t / 2 + 0.005], [0.04, h, 0.01]))
        opening_w, centre = 2 * lw, 0.0
    else:
        w = rng.uniform(0.75, 0.95)
        leaf_style = style if style != "sidelites" else ("full lite", "french", "half lite")[rng.integers(3)]
        parts += _glazed_leaf(rng, 0.0, w - 0.004, h, t, leaf_style)
        parts += door_leaf.fittings(rng, 0.0, w, h, t, hinge_side=-1, kinds=("lever", "knob", "pull"))
        opening_w, centre = w, 0.0
        if style == "sidelites":
            sw = rng.uniform(0.25, 0.4)
            sides = (-1, 1) if rng.random() < 0.6 else (1,)
            for s in sides:
                x = s * (w / 2 + 0.05 + sw / 2)
                parts.append(kit.box("mullion", [s * (w / 2 + 0.025), (h + GAP) / 2, 0.0], [0.05, h + GAP, depth]))
                stile_parts, openings = door_leaf.leaf(rng, x, sw, h, t, door_leaf.rails_for(rng, h, lock=False),
                                                       stile=0.06)
                parts += stile_parts + lite(rng, openings[0], t, (1, int(rng.integers(1, 6))))
            opening_w = w + len(sides) * (0.05 + sw)
            centre = 0.0 if len(sides) == 2 else (0.05 + sw) / 2
    if rng.random() < 0.35:  # a transom light over the head
        th = rng.uniform(0.3, 0.5)
        parts.append(kit.box("transom bar", [centre, h + GAP + 0.03, 0.0], [opening_w, 0.06, depth]))
        o = Opening(centre, h + GAP + 0.06 + th / 2, opening_w - 0.02, th)
        parts += lite(rng, o, t, (int(rng.integers(1, 5)), 1))
        h += 0.06 + th
    parts += door_leaf.frame(rng, opening_w, h + GAP, depth, centre)
    return NAME, parts
