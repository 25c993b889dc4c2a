"""Beverage fridges: an open-fronted cabinet (under-counter or tall merchandiser) on feet or a vented kick plate,
2-6 wire racks or glass shelves (some stocked with rows of cans or bottles), one glass or solid door, a pair of
side-by-side doors or two stacked solid doors, bar or edge handles, hinges, and an optional control strip or
lit header."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import appliance, hardware, kit

NAME = "beverage fridge"
PAPER_NAME = "BeverageFridge"


def _door(rng: np.random.Generator, x: float, y: float, w: float, h: float, z: float, glass: bool,
          hinge_side: float) -> list[PartCalls]:
    t = rng.uniform(0.03, 0.05)
    centre = np.array([x, y, z + t / 2])
    if glass:
        rim = min(rng.uniform(0.04, 0.08), w * 0.15)
        door = kit.cut(kit.box("door frame", centre, [w, h, t]),
                       kit.box("opening", centre, [w - 2 * rim, h - 2 * rim, t * 2]))
        parts = [door, kit.box("glass door", centre, [w - 2 * rim + 0.01, h - 2 * rim + 0.01, 0.008])]
    else:
        parts = [kit.box("door", centre, [w, h, t], bevel=rng.uniform(0.0, 0.05))]
    edge = x - hinge_side * (w / 2 - 0.04)
    if rng.random() < 0.6:
        length = min(h * rng.uniform(0.3, 0.7), 0.9)
        parts += hardware.bar_pull(rng, [edge, y + (h / 2 - length / 2 - 0.05) * rng.uniform(0.0, 1.0), z + t],
                                   length, vertical=True)
    else:  # a handle strip along the door's free edge
        parts.append(kit.box("handle", [x - hinge_side * (w / 2 - 0.01), y, z + t + 0.01],
                             [0.02, h * rng.uniform(0.3, 0.9), 0.02], bevel=0.3))
    for s in (-1, 1):
        parts.append(kit.box("hinge", [x + hinge_side * (w / 2 - 0.02), y + s * (h / 2 - 0.01), z + t / 2],
                             [0.04, 0.02, t + 0.01]))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    tall = rng.random() < 0.4
    w = rng.uniform(0.6, 1.2) if tall else rng.uniform(0.45, 0.65)
    h = rng.uniform(1.7, 2.0) if tall else rng.uniform(0.75, 0.9)
    d = rng.uniform(0.5, 0.7)
    wall = rng.uniform(0.03, 0.05)
    parts: list[PartCalls] = []
    if rng.random() < 0.5:
        base = rng.uniform(0.02, 0.05)
        parts += appliance.feet(rng, w, d, base)
    else:
        base = rng.uniform(0.06, 0.12)
        parts.append(kit.box("kick plate", [0.0, base / 2, 0.0], [w - 0.02, base, d - 0.04]))
        parts.append(appliance.vents(rng, [0.0, base / 2, d / 2 - 0.02], w * 0.7, base * 0.6))
    parts.append(appliance.shell("body", [0.0, base + h / 2, 0.0], [w, h, d], wall))
    inner_w, inner_d = w - 2 * wall, d - wall
    header = rng.uniform(0.06, 0.15) if rng.random() < 0.5 else 0.0
    if header:  # a control strip or lit sign across the top, inside the door line
        parts.append(kit.box("control panel", [0.0, base + h - wall - header / 2, d / 2 - 0.02],
                             [inner_w, header, 0.04]))
        if rng.random() < 0.6:
            parts.append(kit.box("display", [w * 0.25, base + h - wall - header / 2, d / 2 + 0.001],
                                 [0.06, header * 0.4, 0.004]))
            parts.append(kit.cylinder("knob", [-w * 0.25, base + h - wall - header / 2, d / 2 + 0.005],
                                      header * 0.25, 0.01, axis=[0.0, 0.0, 1.0]))
    cavity_lo, cavity_hi = base + wall, base + h - wall - header
    shelves = int(rng.integers(2, 7))
    pitch = (cavity_hi - cavity_lo) / (shelves + 1)
    wire = rng.random() < 0.6
    stock = rng.random() < 0.5
    for k in range(shelves):
        y = cavity_lo + pitch * (k + 1)
        centre = [0.0, y, -wall / 2 - 0.01]
        if wire:
            parts += appliance.wire_rack(rng, centre, inner_w - 0.01, inner_d - 0.04)
        else:
            parts.append(kit.box("shelf", centre, [inner_w - 0.01, 0.008, inner_d - 0.04]))
        if stock and rng.random() < 0.6:
            r = rng.uniform(0.03, 0.04)
            tall_item = min(pitch * rng.uniform(0.5, 0.85), 0.3)
            n = max(2, int((inner_w - 0.04) / (2.2 * r)))
            label = "can" if tall_item < 0.16 else "bottle"
            item = kit.cylinder(label, [-inner_w / 2 + 0.02 + r, y + 0.006 + tall_item / 2, 0.0], r, tall_item,
                                apply=True)
            parts.append(kit.array_line(item, n, [2.2 * r, 0.0, 0.0]))
    front = d / 2
    door_h = h - header
    door_y = base + door_h / 2
    layouts = ("single", "side by side", "stacked") if w > 0.55 else ("single", "stacked")
    layout = layouts[rng.integers(len(layouts))]
    glass = rng.random() < 0.65 and layout != "stacked"
    if layout == "single":
        parts += _door(rng, 0.0, door_y, w, door_h, front, glass, hinge_side=float(rng.choice([-1, 1])))
    elif layout == "side by side":
        for s in (-1, 1):
            parts += _door(rng, s * w / 4, door_y, w / 2 - 0.004, door_h, front, glass, hinge_side=s)
    else:
        split = door_h * rng.uniform(0.3, 0.45)
        parts += _door(rng, 0.0, base + door_h - split / 2, w, split - 0.004, front, False, -1.0)
        parts += _door(rng, 0.0, base + (door_h - split) / 2, w, door_h - split - 0.004, front, glass, -1.0)
    return NAME, parts
