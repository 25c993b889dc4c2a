"""Office chairs: a star base of 4-6 spokes with caster wheels, a gas-lift column, a seat pan, a backrest on
a spine (or directly on the seat), and optional armrests on posts."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "office chair"
PAPER_NAME = "OfficeChair"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    spokes = int(rng.integers(4, 7))
    reach = rng.uniform(0.28, 0.36)
    wheel = rng.uniform(0.025, 0.04)
    hub_y = 2 * wheel + 0.04
    parts: list[PartCalls] = []
    phase = rng.uniform(0, 2 * np.pi)
    spoke_r = rng.uniform(0.015, 0.025)
    for k in range(spokes):
        a = phase + 2 * np.pi * k / spokes
        tip = np.array([reach * np.cos(a), 2 * wheel + 0.01, reach * np.sin(a)])
        parts.append(kit.rod("base spoke", [[0.0, hub_y, 0.0], tip], spoke_r, radii=[1.3, 0.8]))
        parts.append(kit.sphere("caster wheel", tip - np.array([0.0, wheel + 0.005, 0.0]),
                                [wheel, wheel, wheel * 0.6]))
    seat_y = rng.uniform(0.42, 0.52)
    col_r = rng.uniform(0.02, 0.03)
    parts.append(kit.cylinder("gas lift", [0.0, (hub_y + seat_y) / 2, 0.0], col_r, seat_y - hub_y))
    w, d, t = rng.uniform(0.45, 0.55), rng.uniform(0.42, 0.5), rng.uniform(0.05, 0.09)
    if rng.random() < 0.5:
        parts.append(kit.box("seat", [0.0, seat_y + t / 2, 0.0], [w, t, d], bevel=rng.uniform(0.1, 0.35)))
    else:
        parts.append(kit.panel("seat", kit.rounded_outline([0.0, seat_y, 0.0], w, d, rng.uniform(0.4, 0.9)), t))
    back_h, back_w = rng.uniform(0.35, 0.6), w * rng.uniform(0.8, 1.0)
    back_y = seat_y + t + rng.uniform(0.06, 0.15)
    z = -d / 2 - 0.02
    if rng.random() < 0.6:
        parts.append(kit.rod("back spine", [[0.0, seat_y, -d / 4], [0.0, seat_y + t / 2, z - 0.03],
                                           [0.0, back_y + back_h / 3, z - 0.03]], 0.015,
                             "square"))
    parts.append(kit.box("backrest", [0.0, back_y + back_h / 2, z], [back_w, back_h, rng.uniform(0.03, 0.07)],
                         bevel=rng.uniform(0.1, 0.4)))
    if rng.random() < 0.6:
        arm_y = seat_y + t + rng.uniform(0.18, 0.25)
        for sx in (-1, 1):
            x = sx * (w / 2 + 0.02)
            parts.append(kit.rod("armrest post", [[x, seat_y + t / 2, 0.0], [x, arm_y, 0.0]], 0.012))
            parts.append(kit.box("armrest", [x, arm_y + 0.015, 0.0], [0.06, 0.03, d * 0.6], bevel=0.3))
    return NAME, parts
