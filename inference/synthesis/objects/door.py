"""Doors: a frame (two jambs and a head), a flush, panelled (boolean recesses) or glazed leaf, a lever or
knob handle with a rosette, and hinges."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "door"
PAPER_NAME = "PanelDoor"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    w, h, t = rng.uniform(0.75, 0.95), rng.uniform(1.9, 2.2), rng.uniform(0.035, 0.05)
    jamb, depth = rng.uniform(0.04, 0.08), rng.uniform(0.08, 0.14)
    parts: list[PartCalls] = []
    for sx in (-1, 1):
        parts.append(kit.box("door jamb", [sx * (w / 2 + jamb / 2), (h + jamb) / 2, 0.0], [jamb, h + jamb, depth]))
    parts.append(kit.box("door head", [0.0, h + jamb / 2, 0.0], [w, jamb, depth]))
    style = ("flush", "panelled", "glazed")[rng.integers(3)]
    leaf = kit.box("door leaf", [0.0, h / 2, 0.0], [w - 0.006, h - 0.006, t])
    if style == "panelled":
        rows, cols = int(rng.integers(1, 4)), int(rng.integers(1, 3))
        margin = rng.uniform(0.08, 0.14)
        pw, ph = (w - margin * (cols + 1)) / cols, (h - margin * (rows + 1)) / rows
        for i in range(rows):
            for j in range(cols):
                centre = [-w / 2 + margin + pw / 2 + j * (pw + margin), margin + ph / 2 + i * (ph + margin),
                          t / 2]
                kit.cut(leaf, kit.box(f"recess{i * cols + j + 1}", centre, [pw, ph, t * 0.4]))
    parts.append(leaf)
    if style == "glazed":
        gw, gh = w * rng.uniform(0.4, 0.7), h * rng.uniform(0.25, 0.5)
        glass = kit.box("glass", [0.0, h * 0.7, 0.0], [gw, gh, t * 0.3])
        kit.cut(leaf, kit.box("opening", [0.0, h * 0.7, 0.0], [gw, gh, t * 2]))
        parts.append(glass)
    hx, hy, hz = w / 2 - rng.uniform(0.06, 0.09), rng.uniform(0.95, 1.05), t / 2
    parts.append(kit.cylinder("rosette", [hx, hy, hz + 0.004], 0.025, 0.008, axis=[0.0, 0.0, 1.0]))
    if rng.random() < 0.6:
        parts.append(kit.rod("door handle", [[hx, hy, hz + 0.008], [hx, hy, hz + 0.06], [hx - 0.12, hy, hz + 0.06]],
                             0.009, smooth=rng.random() < 0.5))
    else:
        parts.append(kit.sphere("door knob", [hx, hy, hz + 0.05], [0.028, 0.028, 0.022]))
    for k in range(int(rng.integers(2, 4))):
        y = 0.2 + k * (h - 0.4) / max(1, int(rng.integers(1, 3)))
        parts.append(kit.cylinder("hinge", [-w / 2, min(y, h - 0.2), 0.0], 0.008, 0.09))
    return NAME, parts
