"""Chopsticks: a pair of tapered sticks (round, square, polygonal, or a flat metal bar with a round tip),
parallel (one array) or crossed, optionally with ring bands, a chopstick rest, or a hinged trainer top."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "chopsticks"
PAPER_NAME = "Chopsticks"
STYLES = ("round", "square", "polygon", "flat", "crossed", "trainer")


def _pair(part: PartCalls, gap: float) -> PartCalls:
    return kit.array_line(part, 2, [0.0, 0.0, gap])


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = STYLES[rng.integers(len(STYLES))]
    length, r = rng.uniform(0.21, 0.27), rng.uniform(0.0035, 0.0055)
    taper = rng.uniform(0.35, 0.6)
    gap = rng.uniform(0.015, 0.04)
    parts: list[PartCalls] = []
    rest = style not in ("trainer", "crossed") and rng.random() < 0.4
    lift = 0.0
    if rest:
        rest_h, rest_x = rng.uniform(0.008, 0.015), length * rng.uniform(0.7, 0.8)
        if rng.random() < 0.5:
            parts.append(kit.box("rest", [rest_x, rest_h / 2, gap / 2], [0.02, rest_h, gap + 0.03], bevel=0.3))
        else:
            parts.append(kit.cylinder("rest", [rest_x, rest_h / 2, gap / 2], rest_h / 2, gap + 0.03,
                                      axis=[0.0, 0.0, 1.0]))
        lift = rest_h
    y = lift + r
    if style in ("round", "polygon"):
        kind = "circle" if style == "round" else "polygon"
        stick = kit.rod("chopstick", [[0.0, y, 0.0], [length, y, 0.0]], r, kind, radii=[1.0, taper],
                        sides=int(rng.choice([6, 8])))
        parts.append(_pair(stick, gap))
        if style == "polygon" or rng.random() < 0.4:
            bands = int(rng.integers(1, 4))
            for k in range(bands):
                band = kit.cylinder("band", [length * (0.04 + 0.05 * k), y, 0.0], r * 1.15, length * 0.015,
                                    axis=[1.0, 0.0, 0.0], apply=True)
                parts.append(_pair(band, gap))
    elif style == "square":
        split = length * rng.uniform(0.5, 0.7)
        handle = kit.rod("handle", [[0.0, y, 0.0], [split, y, 0.0]], r, "square", radii=[1.0, 0.85])
        tip = kit.rod("tip", [[split, y, 0.0], [length, y, 0.0]], r * 0.85, radii=[1.0, taper])
        parts += [_pair(handle, gap), _pair(tip, gap)]
    elif style == "flat":
        split = length * rng.uniform(0.55, 0.7)
        handle = kit.box("handle", [split / 2, y - r * 0.5, 0.0], [split, r, r * 2.4], apply=True)
        tip = kit.rod("tip", [[split, y - r * 0.5, 0.0], [length, y - r * 0.5, 0.0]], r * 0.5, radii=[1.0, taper])
        parts += [_pair(handle, gap), _pair(tip, gap)]
    elif style == "crossed":  # one lying across the other, in an X
        half = length / 2 * np.sin(rng.uniform(0.15, 0.4))
        reach = np.sqrt(length ** 2 - 4 * half ** 2)
        for k, side in enumerate((-1, 1)):
            yk = y + 2 * r * k
            parts.append(kit.rod("chopstick", [[0.0, yk, side * half], [reach, yk, -side * half]], r,
                                 radii=[1.0, taper]))
    else:
        hinge_w = rng.uniform(0.02, 0.035)
        top = [[hinge_w, y, 0.0], [length, y, 0.0]]
        parts.append(_pair(kit.rod("chopstick", top, r, radii=[1.0, taper]), gap))
        parts.append(kit.box("hinge", [hinge_w / 2, y, gap / 2], [hinge_w + 0.002, 2.4 * r, gap + 2.4 * r],
                             bevel=0.2))
        if rng.random() < 0.6:
            loop = rng.uniform(0.008, 0.012)
            parts.append(kit.ring("finger ring", [length * 0.3, y + r + loop, 0.0], loop, r * 0.4,
                                  axis=[1.0, 0.0, 0.0]))
    return NAME, parts
