"""Televisions: a flat panel (a screen set in a bezel frame or edge-to-edge in front of it, a back cover) on two
blade or V feet, a pedestal (neck and a round, oval or plank base), or a wall bracket with arms; with side
speakers or a sound bar; and deep CRT sets (a bulged screen, a tapering rear housing, a button row) on a swivel
base or legs. Screens are 16:9, 21:9 or 4:3."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import appliance, kit

NAME = "tv"
PAPER_NAME = "TV"
Z = [0.0, 0.0, 1.0]


def _panel(rng: np.random.Generator, w: float, h: float, y: float) -> tuple[list[PartCalls], float]:
    """The flat panel centred at height ``y`` in the plane z = 0; returns its parts and the z of its back."""
    depth = rng.uniform(0.02, 0.05)
    border = rng.uniform(0.008, 0.04)
    centre = np.array([0.0, y, 0.0])
    if rng.random() < 0.5:  # a frame around a recessed screen
        bezel = kit.cut(kit.box("bezel", centre, [w + 2 * border, h + 2 * border, depth]),
                        kit.box("opening", centre + [0.0, 0.0, depth / 2], [w, h, depth * 0.4]))
        parts = [bezel, kit.box("screen", centre + [0.0, 0.0, depth * 0.3 - 0.002], [w, h, 0.004])]
    else:  # edge to edge glass in front of the panel
        parts = [kit.box("bezel", centre, [w + 2 * border, h + 2 * border, depth]),
                 kit.box("screen", centre + [0.0, 0.0, depth / 2 + 0.002], [w + border, h + border, 0.004])]
    if rng.random() < 0.7:
        bw, bh = w * rng.uniform(0.5, 0.8), h * rng.uniform(0.4, 0.7)
        bd = rng.uniform(0.02, 0.06)
        parts.append(kit.box("back cover", [0.0, y - h * 0.05, -depth / 2 - bd / 2], [bw, bh, bd],
                             bevel=rng.uniform(0.0, 0.2)))
        return parts, -depth / 2 - bd
    return parts, -depth / 2


def _crt(rng: np.random.Generator) -> list[PartCalls]:
    w = rng.uniform(0.4, 0.7)
    h, d = w * rng.uniform(0.8, 0.9), w * rng.uniform(0.8, 1.0)
    parts: list[PartCalls] = []
    stand = ("swivel", "legs", "none")[rng.integers(3)]
    y0 = 0.0
    if stand == "swivel":
        y0 = rng.uniform(0.03, 0.06)
        parts.append(kit.cylinder("stand", [0.0, y0 / 2, 0.0], w * 0.3, y0))
    elif stand == "legs":
        y0 = rng.uniform(0.2, 0.45)
        spread = w * 0.4
        for sx in (-1, 1):
            for sz in (-1, 1):
                parts.append(kit.rod("leg", [[sx * spread * 1.1, 0.0, sz * d * 0.35],
                                             [sx * spread, y0, sz * d * 0.3]], 0.012))
        parts.append(kit.box("stand", [0.0, y0 - 0.01, 0.0], [w * 0.9, 0.02, d * 0.7]))
    front_d = d * rng.uniform(0.35, 0.5)
    parts.append(kit.box("body", [0.0, y0 + h / 2, d / 2 - front_d / 2], [w, h, front_d], bevel=rng.uniform(0.0, 0.1)))
    rear = d - front_d
    parts.append(kit.box("rear housing", [0.0, y0 + h * 0.52, d / 2 - front_d - rear / 2],
                         [w * 0.7, h * 0.7, rear], bevel=rng.uniform(0.1, 0.3)))
    sw, sh = w * rng.uniform(0.72, 0.82), h * rng.uniform(0.7, 0.8)
    parts.append(kit.box("screen", [0.0, y0 + h * 0.56, d / 2], [sw, sh, 0.04], bevel=rng.uniform(0.2, 0.4)))
    n = int(rng.integers(2, 7))
    parts.append(appliance.button_pad([w * 0.2, y0 + h * 0.1, d / 2 + 0.003], n, 1, [0.03, 0.0],
                                      [0.02, 0.012, 0.008]))
    if rng.random() < 0.5:
        parts.append(kit.cylinder("knob", [-w * 0.35, y0 + h * 0.1, d / 2 + 0.008], 0.015, 0.016, axis=Z))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    mount = ("feet", "pedestal", "wall", "crt", "speakers")[rng.integers(5)]
    if mount == "crt":
        return NAME, _crt(rng)
    aspect = rng.choice([16 / 9, 16 / 9, 21 / 9, 4 / 3])
    w = rng.uniform(0.8, 1.6)
    h = w / aspect
    parts: list[PartCalls] = []
    if mount == "wall":
        y = h / 2 + 0.02
        panel, rear = _panel(rng, w, h, y)
        wall = rear - rng.uniform(0.05, 0.12)
        parts.append(kit.box("wall plate", [0.0, y, wall - 0.005], [w * rng.uniform(0.3, 0.6), h * 0.5, 0.01]))
        parts.append(kit.box("bracket", [0.0, y, rear - 0.005], [w * 0.35, h * 0.35, 0.01]))
        for s in (-1, 1):
            parts.append(kit.rod("arm", [[s * w * 0.12, y + h * 0.1, wall], [s * w * 0.08, y, (wall + rear) / 2],
                                         [s * w * 0.12, y - h * 0.1, rear - 0.01]], 0.01, section_kind="square"))
        return NAME, parts + panel
    lift = rng.uniform(0.06, 0.15)
    y = lift + h / 2
    panel, rear = _panel(rng, w, h, y)
    depth = 2 * abs(rear)
    parts += panel
    if mount == "pedestal" or (mount == "speakers" and rng.random() < 0.5):
        neck_h = lift + h * 0.25
        parts.append(kit.box("neck", [0.0, neck_h / 2, rear - 0.015], [rng.uniform(0.05, 0.12), neck_h, 0.03]))
        base = ("round", "oval", "plank")[rng.integers(3)]
        bt = rng.uniform(0.01, 0.03)
        if base == "plank":
            parts.append(kit.box("base", [0.0, bt / 2, 0.0], [w * rng.uniform(0.3, 0.6), bt, rng.uniform(0.2, 0.3)],
                                 bevel=0.2))
        else:
            bw = rng.uniform(0.15, 0.25) if base == "round" else w * rng.uniform(0.3, 0.5)
            bd = bw if base == "round" else rng.uniform(0.18, 0.28)
            parts.append(kit.panel("base", kit.rounded_outline([0.0, 0.0, 0.0], 2 * bw, bd, 0.6), bt))
    else:
        style = ("blade", "v")[rng.integers(2)]
        reach = rng.uniform(0.1, 0.2)
        x = w * rng.uniform(0.3, 0.45)
        for s in (-1, 1):
            if style == "blade":
                parts.append(kit.box("foot", [s * x, lift / 2 + 0.01, 0.0], [0.02, lift + 0.02, reach * 2], bevel=0.1))
            else:
                parts.append(kit.rod("foot", [[s * (x + 0.06), 0.0, reach], [s * x, lift + 0.03, 0.0],
                                              [s * (x + 0.06), 0.0, -reach]], 0.008))
    if mount == "speakers":
        sh = h * rng.uniform(0.8, 1.0)
        sw = rng.uniform(0.08, 0.15)
        for s in (-1, 1):
            parts.append(kit.box("speaker", [s * (w / 2 + 0.05 + sw / 2), y, 0.0], [sw, sh, depth], bevel=0.05))
    elif rng.random() < 0.3:
        parts.append(kit.box("sound bar", [0.0, 0.04, 0.15], [w * 0.8, 0.07, 0.09], bevel=0.2))
    return NAME, parts
