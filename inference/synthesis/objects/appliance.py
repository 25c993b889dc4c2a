"""Building blocks shared by the appliance generators (beverage fridge, dishwasher, microwave): an open-fronted
carcass, wire racks, feet, vent slots and button pads."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit


def shell(label: str, centre: Sequence[float], size: Sequence[float], wall: float) -> PartCalls:
    """A box hollowed out from the front (+z): walls of ``wall`` on every side but the open front."""
    c, s = np.asarray(centre, dtype=float), np.asarray(size, dtype=float)
    inner = s - [2 * wall, 2 * wall, wall]
    return kit.cut(kit.box(label, c, s), kit.box("cavity", c + [0.0, 0.0, wall / 2 + 0.001], inner + [0, 0, 0.002]))


def wire_rack(rng: np.random.Generator, centre: Sequence[float], w: float, d: float,
              label: str = "rack") -> list[PartCalls]:
    """A rectangular wire rack: a closed rod frame and an array of wires running front to back."""
    c = np.asarray(centre, dtype=float)
    r = rng.uniform(0.003, 0.005)
    hw, hd = w / 2 - r, d / 2 - r
    loop = [c + [-hw, 0.0, -hd], c + [hw, 0.0, -hd], c + [hw, 0.0, hd], c + [-hw, 0.0, hd], c + [-hw, 0.0, -hd]]
    n = int(np.clip(round(w / rng.uniform(0.025, 0.05)), 4, 30))
    pitch = 2 * hw / (n + 1)
    wire = kit.cylinder(label, c + [-hw + pitch, 0.0, 0.0], r * 0.7, 2 * hd, axis=[0.0, 0.0, 1.0], apply=True)
    return [kit.rod(label, loop, r), kit.array_line(wire, n, [pitch, 0.0, 0.0])]


def feet(rng: np.random.Generator, w: float, d: float, height: float, inset: float = 0.04) -> list[PartCalls]:
    """Four round or square feet under the corners, from y = 0 to ``height``."""
    r = rng.uniform(0.01, 0.025)
    square = rng.random() < 0.4
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            at = [sx * (w / 2 - inset), height / 2, sz * (d / 2 - inset)]
            parts.append(kit.box("foot", at, [2 * r, height, 2 * r]) if square
                         else kit.cylinder("foot", at, r, height))
    return parts


def vents(rng: np.random.Generator, centre: Sequence[float], w: float, h: float, label: str = "vent") -> PartCalls:
    """A row of vertical slots across ``w`` (raised slats on a face facing +z)."""
    n = int(np.clip(round(w / rng.uniform(0.015, 0.04)), 4, 40))
    pitch = w / n
    slot = kit.box(label, np.asarray(centre, dtype=float) - [w / 2 - pitch / 2, 0.0, 0.0],
                   [pitch * 0.5, h, 0.004], apply=True)
    return kit.array_line(slot, n, [pitch, 0.0, 0.0])


def button_pad(centre: Sequence[float], cols: int, rows: int, pitch: Sequence[float], size: Sequence[float],
               label: str = "button") -> PartCalls:
    """A ``cols`` x ``rows`` grid of buttons centred on ``centre`` on a face facing +z."""
    c = np.asarray(centre, dtype=float)
    first = c - [(cols - 1) * pitch[0] / 2, -(rows - 1) * pitch[1] / 2, 0.0]
    key = kit.box(label, first, size, apply=True)
    return kit.array_grid(key, (cols, rows), ([pitch[0], 0.0, 0.0], [0.0, -pitch[1], 0.0]))
