"""Sofas: two to four seat cushions side by side on a plinth, matching back cushions, box arms of varying
height (or none), and short legs (or a plinth to the floor)."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "sofa"
PAPER_NAME = "Sofa"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    seats = int(rng.integers(2, 5))
    seat_w = rng.uniform(0.5, 0.65)
    arm_w = rng.uniform(0.1, 0.25) if rng.random() < 0.85 else 0.0
    w = seats * seat_w + 2 * arm_w
    d = rng.uniform(0.8, 1.0)
    leg_h = rng.uniform(0.05, 0.15) if rng.random() < 0.7 else 0.0
    base_h, cushion, back_t = rng.uniform(0.15, 0.25), rng.uniform(0.1, 0.16), rng.uniform(0.15, 0.25)
    parts: list[PartCalls] = []
    if leg_h:
        r = rng.uniform(0.015, 0.03)
        xs = [-w / 2 + 0.06, w / 2 - 0.06] + ([0.0] if seats > 2 else [])
        for x in xs:
            for sz in (-1, 1):
                parts.append(kit.cylinder("leg", [x, leg_h / 2, sz * (d / 2 - 0.06)], r, leg_h,
                                          kind="cone" if rng.random() < 0.3 else "cylinder"))
    y = leg_h
    parts.append(kit.box("base", [0.0, y + base_h / 2, 0.0], [w, base_h, d], bevel=0.05))
    back_h = rng.uniform(0.3, 0.5)
    bevel = rng.uniform(0.15, 0.35)
    for k in range(seats):
        x = -w / 2 + arm_w + seat_w * (k + 0.5)
        parts.append(kit.box("seat cushion", [x, y + base_h + cushion / 2, back_t / 2],
                             [seat_w * 0.98, cushion, d - back_t], bevel=bevel))
        parts.append(kit.box("back cushion", [x, y + base_h + cushion + back_h / 2, -d / 2 + back_t * 0.75],
                             [seat_w * 0.98, back_h, back_t * 0.5], bevel=bevel))
    parts.append(kit.box("back frame", [0.0, y + base_h + back_h / 2, -d / 2 + back_t / 4],
                         [w, back_h + cushion, back_t / 2], bevel=0.05))
    if arm_w:
        arm_h = rng.uniform(0.15, 0.35)
        for sx in (-1, 1):
            parts.append(kit.box("armrest", [sx * (w / 2 - arm_w / 2), y + base_h + arm_h / 2, 0.0],
                                 [arm_w, arm_h, d], bevel=rng.uniform(0.05, 0.3)))
    return NAME, parts
