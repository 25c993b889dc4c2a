"""Desks: a work top on legs or side panels, with zero to two drawer pedestals (drawer fronts as an array),
an optional modesty panel and keyboard tray."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "desk"
PAPER_NAME = "SimpleDesk"


def pedestal(rng: np.random.Generator, x: float, pw: float, d: float, h: float) -> list[PartCalls]:
    drawers = int(rng.integers(2, 5))
    gap = 0.01
    fh = (h - 0.05) / drawers - gap
    body = kit.box("drawer cabinet", [x, h / 2, 0.0], [pw, h, d * 0.95])
    front = kit.box("drawer front", [x, 0.05 + fh / 2, d * 0.475 + 0.01], [pw * 0.94, fh, 0.02], apply=True)
    parts = [body, kit.array_line(front, drawers, [0.0, fh + gap, 0.0])]
    if rng.random() < 0.7:
        handle = kit.box("drawer handle", [x, 0.05 + fh * 0.75, d * 0.475 + 0.03], [pw * 0.4, 0.015, 0.02],
                         apply=True)
        parts.append(kit.array_line(handle, drawers, [0.0, fh + gap, 0.0]))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    w, d = rng.uniform(1.0, 1.6), rng.uniform(0.55, 0.8)
    h, t = rng.uniform(0.72, 0.76), rng.uniform(0.025, 0.05)
    support = ("legs", "panels")[rng.integers(2)]
    n_ped = int(rng.integers(0, 3))
    pw = rng.uniform(0.35, 0.45)
    parts: list[PartCalls] = []
    ped_x = [w / 2 - pw / 2, -(w / 2 - pw / 2)][:n_ped]
    for x in ped_x:
        parts += pedestal(rng, x, pw, d, h - t)
    for sx in (-1, 1):
        if any(np.sign(x) == sx for x in ped_x):
            continue
        if support == "panels":
            parts.append(kit.box("side panel", [sx * (w / 2 - 0.015), (h - t) / 2, 0.0], [0.03, h - t, d]))
        else:
            r, section = rng.uniform(0.02, 0.035), ("circle", "square", "polygon")[rng.integers(3)]
            sides = int(rng.integers(4, 9))
            for sz in (-1, 1):
                x, z = sx * (w / 2 - 0.05), sz * (d / 2 - 0.05)
                parts.append(kit.rod("leg", [[x, 0.0, z], [x, h - t, z]], r, section, sides=sides))
    if rng.random() < 0.6:
        parts.append(kit.box("modesty panel", [0.0, h - t - 0.2, -d / 2 + 0.03], [w - 0.1, 0.35, 0.02]))
    if rng.random() < 0.3:
        parts.append(kit.box("keyboard tray", [0.0, h - t - 0.08, d * 0.1], [w * 0.4, 0.02, d * 0.6]))
    parts.append(kit.box("desk top", [0.0, h - t / 2, 0.0], [w, t, d], bevel=rng.uniform(0.0, 0.2)))
    return NAME, parts
