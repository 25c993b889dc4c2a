"""Cabinets: a box carcass on legs or a plinth, with one or two doors or a column of drawers, handles
(bars, knobs or recessed), and an optional overhanging top."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "cabinet"
PAPER_NAME = None


def handle(rng: np.random.Generator, style: str, centre: np.ndarray, vertical: bool) -> PartCalls:
    if style == "knob":
        return kit.sphere("handle", centre + [0.0, 0.0, 0.015], [0.015, 0.015, 0.012])
    size = [0.012, 0.1, 0.02] if vertical else [0.1, 0.012, 0.02]
    return kit.box("handle", centre + [0.0, 0.0, 0.01], size, bevel=0.3)


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    w, d, h = rng.uniform(0.5, 1.2), rng.uniform(0.35, 0.6), rng.uniform(0.5, 1.2)
    legs = rng.uniform(0.08, 0.2) if rng.random() < 0.5 else 0.0
    parts: list[PartCalls] = []
    if legs:
        r = rng.uniform(0.012, 0.025)
        for sx in (-1, 1):
            for sz in (-1, 1):
                parts.append(kit.rod("leg", [[sx * (w / 2 - 0.04), 0.0, sz * (d / 2 - 0.04)],
                                             [sx * (w / 2 - 0.04), legs, sz * (d / 2 - 0.04)]], r,
                                     radii=[rng.uniform(0.5, 1.0), 1.0]))
    body_y = legs + h / 2
    parts.append(kit.box("cabinet body", [0.0, body_y, 0.0], [w, h, d]))
    if rng.random() < 0.5:
        parts.append(kit.box("cabinet top", [0.0, legs + h + 0.0125, 0.01], [w + 0.03, 0.025, d + 0.03],
                             bevel=rng.uniform(0.0, 0.3)))
    front = d / 2 + 0.01
    style = ("bar", "knob")[rng.integers(2)]
    layout = ("one door", "two doors", "drawers")[rng.integers(3)]
    if layout == "drawers":
        n = int(rng.integers(2, 6))
        fh = h / n - 0.01
        drawer = kit.box("drawer", [0.0, legs + 0.005 + fh / 2, front], [w - 0.02, fh, 0.02], apply=True)
        parts.append(kit.array_line(drawer, n, [0.0, fh + 0.01, 0.0]))
        for k in range(n):
            parts.append(handle(rng, style, np.array([0.0, legs + 0.005 + fh * 0.5 + k * (fh + 0.01), front]),
                                False))
        return NAME, parts
    doors = 1 if layout == "one door" else 2
    dw = (w - 0.02) / doors
    for k in range(doors):
        x = -w / 2 + 0.01 + dw * (k + 0.5)
        parts.append(kit.box("door", [x, body_y, front], [dw - 0.006, h - 0.02, 0.02]))
        hx = x + (dw / 2 - 0.05) * (1 if (doors == 1 or k == 0) else -1)
        parts.append(handle(rng, style, np.array([hx, body_y, front]), True))
    return NAME, parts
