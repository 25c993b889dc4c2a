"""Bottles: a wine, water, milk or flask body of revolution with a shoulder and neck, a screw or cork cap,
and an optional neck ring and label band."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.vessels import profile

NAME = "bottle"
PAPER_NAME = "Bottle"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("wine", "water", "milk", "flask")[rng.integers(4)]
    r, h = rng.uniform(0.035, 0.06), rng.uniform(0.2, 0.33)
    neck = r * rng.uniform(0.3, 0.45)
    shoulder = h * {"wine": 0.6, "water": 0.7, "milk": 0.75, "flask": 0.45}[style] * rng.uniform(0.9, 1.1)
    if style == "flask":
        pts = [[0.0, 0.0], [r * 0.7, 0.0], [r, shoulder * 0.5], [r * 0.8, shoulder], [neck, h * 0.8], [neck, h]]
    else:
        pts = [[0.0, 0.0], [r, 0.0], [r, shoulder], [neck * 1.1, shoulder + (h - shoulder) * 0.6], [neck, h]]
    outline, codes = profile(pts, 2)
    parts = [kit.revolve("bottle body", [0.0, 0.0, 0.0], outline, codes, rng.uniform(0.002, 0.004))]
    cap_h = rng.uniform(0.015, 0.03)
    cork = rng.random() < 0.35
    parts.append(kit.cylinder("bottle cap", [0.0, h + cap_h / 2 - (cap_h * 0.4 if cork else 0.0), 0.0],
                              neck * (0.9 if cork else 1.15), cap_h, kind="cone" if cork else "cylinder"))
    if rng.random() < 0.4:
        parts.append(kit.ring("neck ring", [0.0, h - cap_h * 1.2, 0.0], neck * 1.05, neck * 0.15))
    if style != "flask" and rng.random() < 0.5:
        lh = shoulder * rng.uniform(0.3, 0.5)
        parts.append(kit.revolve("label", [0.0, shoulder * 0.2, 0.0],
                                 np.array([[r * 1.01, 0.0, 0.0], [r * 1.01, lh, 0.0]]), [1, 1, 1, 1], 0.001))
    return NAME, parts
