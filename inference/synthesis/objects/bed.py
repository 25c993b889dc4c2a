"""Beds: a frame box on four legs (or a platform), a bevelled mattress, a solid, slatted or padded headboard,
an optional footboard and one to four pillows."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "bed"
PAPER_NAME = None


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    w, length = rng.choice([0.9, 1.4, 1.6, 1.8]) * rng.uniform(0.95, 1.05), rng.uniform(1.9, 2.1)
    legs = rng.uniform(0.1, 0.25) if rng.random() < 0.7 else 0.0
    frame_h, mat_h = rng.uniform(0.12, 0.25), rng.uniform(0.15, 0.25)
    parts: list[PartCalls] = []
    if legs:
        r = rng.uniform(0.02, 0.035)
        for sx in (-1, 1):
            for sz in (-1, 1):
                parts.append(kit.cylinder("leg", [sx * (w / 2 - 0.05), legs / 2, sz * (length / 2 - 0.05)], r, legs))
    y = legs
    parts.append(kit.box("bed frame", [0.0, y + frame_h / 2, 0.0], [w, frame_h, length]))
    parts.append(kit.box("mattress", [0.0, y + frame_h + mat_h / 2, 0.02], [w * 0.97, mat_h, length * 0.96],
                         bevel=rng.uniform(0.1, 0.3)))
    head_h = rng.uniform(0.5, 0.9)
    style = ("solid", "slatted", "padded")[rng.integers(3)]
    z = -length / 2 - 0.025
    if style == "slatted":
        for sx in (-1, 1):
            parts.append(kit.box("headboard post", [sx * (w / 2 - 0.03), (y + head_h + frame_h) / 2, z],
                                 [0.06, y + head_h + frame_h, 0.05]))
        n = int(rng.integers(4, 10))
        inner = w - 0.12
        slat = kit.box("headboard slat", [-inner / 2 + inner / (2 * n), y + frame_h + head_h / 2, z],
                       [inner / (2 * n), head_h * 0.8, 0.02], apply=True)
        parts.append(kit.array_line(slat, n, [inner / n, 0.0, 0.0]))
    else:
        parts.append(kit.box("headboard", [0.0, (y + frame_h + head_h) / 2, z], [w + 0.04, y + frame_h + head_h,
                                                                                  0.05 if style == "solid" else 0.1],
                             bevel=0.0 if style == "solid" else 0.3))
    if rng.random() < 0.4:
        fh = rng.uniform(0.1, 0.3)
        parts.append(kit.box("footboard", [0.0, (y + frame_h + fh) / 2, length / 2 + 0.02],
                             [w + 0.04, y + frame_h + fh, 0.04]))
    pillows = int(rng.integers(1, 3)) * (2 if w > 1.2 else 1)
    pw = (w * 0.9) / pillows
    for k in range(pillows):
        parts.append(kit.box("pillow", [-w * 0.45 + pw * (k + 0.5), y + frame_h + mat_h + 0.05, -length / 2 + 0.25],
                             [pw * 0.92, 0.1, 0.35], bevel=0.45))
    return NAME, parts
