"""Armchairs: a deep padded seat cushion on a box or legged base, a thick back cushion, and solid box or
rolled arms; legs short straight, tapered or absent."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "armchair"
PAPER_NAME = "ArmChair"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    w, d = rng.uniform(0.7, 0.95), rng.uniform(0.7, 0.9)
    leg_h = rng.uniform(0.08, 0.2) if rng.random() < 0.7 else 0.0
    base_h = rng.uniform(0.15, 0.25)
    cushion = rng.uniform(0.08, 0.14)
    arm_w = rng.uniform(0.1, 0.2)
    arm_h = rng.uniform(0.2, 0.3)
    back_t = rng.uniform(0.12, 0.2)
    parts: list[PartCalls] = []
    if leg_h:
        r = rng.uniform(0.015, 0.03)
        taper = [rng.uniform(0.5, 1.0), 1.0]
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (w / 2 - 0.05), sz * (d / 2 - 0.05)
                parts.append(kit.rod("leg", [[x, 0.0, z], [x, leg_h, z]], r, radii=taper))
    y = leg_h
    parts.append(kit.box("base", [0.0, y + base_h / 2, 0.0], [w, base_h, d], bevel=rng.uniform(0.02, 0.1)))
    inner = w - 2 * arm_w
    parts.append(kit.box("seat cushion", [0.0, y + base_h + cushion / 2, back_t / 2],
                         [inner, cushion, d - back_t], bevel=rng.uniform(0.15, 0.35)))
    back_h = rng.uniform(0.35, 0.55)
    parts.append(kit.box("back cushion", [0.0, y + base_h + back_h / 2, -d / 2 + back_t / 2],
                         [inner if rng.random() < 0.5 else w, back_h, back_t], bevel=rng.uniform(0.1, 0.3)))
    rolled = rng.random() < 0.4
    for sx in (-1, 1):
        x = sx * (w / 2 - arm_w / 2)
        if rolled:
            top = y + base_h + arm_h
            parts.append(kit.box("armrest", [x, y + base_h + arm_h / 2, 0.0], [arm_w, arm_h, d]))
            parts.append(kit.cylinder("arm roll", [x + sx * arm_w * 0.1, top, 0.0], arm_w * 0.6, d,
                                      axis=[0.0, 0.0, 1.0]))
        else:
            parts.append(kit.box("armrest", [x, y + base_h + arm_h / 2, 0.0], [arm_w, arm_h, d],
                                 bevel=rng.uniform(0.05, 0.25)))
    return NAME, parts
