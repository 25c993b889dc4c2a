"""Dining tables: rectangular, rounded or round tops on four legs (straight, tapered, splayed), a pedestal
with a foot, or trestles; optional apron rails."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "dining table"
PAPER_NAME = "TableDining"


def top(rng: np.random.Generator, w: float, d: float, h: float, t: float, shape: str) -> PartCalls:
    if shape == "round":
        return kit.cylinder("table top", [0.0, h - t / 2, 0.0], w / 2, t)
    if shape == "rounded":
        return kit.panel("table top", kit.rounded_outline([0.0, h - t, 0.0], w, d, rng.uniform(0.6, 1.0)), t)
    return kit.box("table top", [0.0, h - t / 2, 0.0], [w, t, d], bevel=rng.uniform(0.0, 0.3))


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    shape = ("rect", "rounded", "round")[rng.integers(3)]
    w = rng.uniform(1.2, 2.0) if shape != "round" else rng.uniform(0.9, 1.3)
    d = rng.uniform(0.8, 1.0) if shape != "round" else w
    h, t = rng.uniform(0.72, 0.78), rng.uniform(0.03, 0.06)
    base = ("legs", "pedestal", "trestle")[rng.integers(3)] if shape != "round" else ("legs", "pedestal")[
        rng.integers(2)]
    parts: list[PartCalls] = []
    if base == "legs":
        r = rng.uniform(0.025, 0.045)
        inset = rng.uniform(0.05, 0.12) + (w / 2 * (1 - 1 / np.sqrt(2)) if shape == "round" else 0.0)
        splay = rng.uniform(0.0, 0.08) if rng.random() < 0.4 else 0.0
        section, sides = ("circle", "square", "polygon")[rng.integers(3)], int(rng.integers(4, 9))
        radii = [rng.uniform(0.5, 1.0), 1.0]
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (w / 2 - inset), sz * (d / 2 - inset)
                parts.append(kit.rod("leg", [[x + sx * splay, 0.0, z + sz * splay], [x, h - t, z]], r, section,
                                     radii=radii, sides=sides))
        if rng.random() < 0.5:
            ah = rng.uniform(0.06, 0.1)
            for sz in (-1, 1):
                parts.append(kit.box("apron", [0.0, h - t - ah / 2, sz * (d / 2 - inset)], [w - 2 * inset, ah, 0.02]))
            for sx in (-1, 1):
                parts.append(kit.box("apron", [sx * (w / 2 - inset), h - t - ah / 2, 0.0], [0.02, ah, d - 2 * inset]))
    elif base == "pedestal":
        r = rng.uniform(0.05, 0.1)
        parts.append(kit.rod("pedestal", [[0.0, 0.05, 0.0], [0.0, h - t, 0.0]], r,
                             radii=[rng.uniform(0.6, 1.4), 1.0]))
        foot = min(w, d) * rng.uniform(0.25, 0.4)
        parts.append(kit.cylinder("foot", [0.0, 0.025, 0.0], foot, 0.05, kind=("cylinder", "cone")[rng.integers(2)]))
    else:
        for sx in (-1, 1):
            x = sx * (w / 2 - rng.uniform(0.15, 0.3))
            parts.append(kit.box("trestle leg", [x, (h - t) / 2, 0.0], [0.06, h - t, 0.08]))
            parts.append(kit.box("trestle foot", [x, 0.03, 0.0], [0.08, 0.06, d * 0.8], bevel=0.2))
        parts.append(kit.box("stretcher", [0.0, (h - t) * 0.3, 0.0], [w * 0.6, 0.05, 0.04]))
    parts.append(top(rng, w, d, h, t, shape))
    return NAME, parts
