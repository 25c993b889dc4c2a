"""Pot and pan lids, rim down on the table: a flat disc or a dome (shallow, high, or stepped), a rolled rim or
flange, and a knob (ball, mushroom or cylinder), a loop handle over the top, or two side handles; optional steam
vent; or a screw cap (a shell with its inner thread)."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.jar import thread
from inference.synthesis.objects.vessels import profile

NAME = "lid"
PAPER_NAME = "Lid"
SHAPES = ("flat", "shallow dome", "high dome", "stepped", "screw cap")
GRIPS = ("ball knob", "mushroom knob", "cylinder knob", "loop handle", "side handles")


def _grip(rng: np.random.Generator, grip: str, r: float, top: float) -> list[PartCalls]:
    if grip == "side handles":
        out, w = [], rng.uniform(0.02, 0.04)
        for sx in (-1, 1):
            out.append(kit.arc_rod("handle", [sx * r * 0.9, top * 0.25, -w], [sx * (r + w * 0.6), top * 0.3, 0.0],
                                   [sx * r * 0.9, top * 0.25, w], rng.uniform(0.004, 0.007)))
        return out
    if grip == "loop handle":
        span, rise = r * rng.uniform(0.35, 0.6), r * rng.uniform(0.12, 0.25)
        return [kit.arc_rod("handle", [-span, top - 0.002, 0.0], [0.0, top + rise, 0.0], [span, top - 0.002, 0.0],
                            rng.uniform(0.005, 0.008))]
    k = r * rng.uniform(0.1, 0.18)
    if grip == "ball knob":
        return [kit.cylinder("knob", [0.0, top + k * 0.3, 0.0], k * 0.5, k * 0.7),
                kit.sphere("knob", [0.0, top + k * 1.3, 0.0], [k, k * 0.8, k])]
    if grip == "mushroom knob":
        outline, codes = profile([[0.0, 0.0], [k * 0.45, 0.0], [k * 0.5, k * 0.9], [k * 1.2, k * 1.1],
                                  [k * 0.8, k * 1.6], [0.0, k * 1.7]], 3)
        return [kit.revolve("knob", [0.0, top - 0.001, 0.0], outline, codes, 0.0)]
    return [kit.cylinder("knob", [0.0, top + k * 0.5, 0.0], k, k * rng.uniform(0.8, 1.4))]


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    shape = SHAPES[rng.choice(len(SHAPES), p=[0.25, 0.25, 0.2, 0.2, 0.1])]
    r = rng.uniform(0.06, 0.15)
    t = rng.uniform(0.003, 0.006)
    if shape == "screw cap":
        r *= 0.4
        h = r * rng.uniform(0.4, 0.8)
        cap = kit.cylinder("lid", [0.0, h / 2, 0.0], r, h)
        kit.cut(cap, kit.cylinder("hollow", [0.0, h / 2 - t, 0.0], r - t, h))
        turns = int(rng.integers(2, 4))
        return NAME, [cap, thread([0.0, h * 0.45, 0.0], r - t * 1.2, t * 0.35, h * 0.6 / turns, turns)]
    parts: list[PartCalls] = []
    if shape == "flat":
        top = t
        disc = kit.cylinder("lid", [0.0, t / 2, 0.0], r, t)
        if rng.random() < 0.4:
            kit.cut(disc, kit.cylinder("vent", [r * 0.6, t / 2, 0.0], r * 0.04, t * 4))
        parts.append(disc)
    else:
        dome = r * {"shallow dome": rng.uniform(0.1, 0.2), "high dome": rng.uniform(0.3, 0.5),
                    "stepped": rng.uniform(0.2, 0.3)}[shape]
        if shape == "stepped":
            pts = [[0.0, dome], [r * 0.55, dome * 0.95], [r * 0.6, dome * 0.5], [r * 0.95, dome * 0.35], [r, 0.0]]
            outline, codes = profile(pts, 5)
        else:
            outline, codes = profile([[0.0, dome], [r * 0.7, dome * 0.7], [r, 0.0]], 1)
        parts.append(kit.revolve("lid", [0.0, 0.0, 0.0], outline, codes, t))
        top = dome
    if rng.random() < 0.6:
        parts.append(kit.ring("rim", [0.0, t * 0.8, 0.0], r, t * rng.uniform(0.8, 1.4)))
    if shape != "flat" and rng.random() < 0.3:
        parts.append(kit.cylinder("flange", [0.0, -0.004, 0.0], r * 0.93, 0.008))
    grip = GRIPS[rng.integers(len(GRIPS))]
    parts += _grip(rng, grip, r, top)
    return NAME, parts
