"""Plates: a flat, rimmed or soup plate of revolution (with an optional foot ring and rolled edge), a square
plate (a grid-filled rounded square with a swept rim frame), a divided plate with ribs, or an oval platter on a
foot."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import L, N, P, PartCalls, call
from inference.synthesis.objects import kit
from inference.synthesis.objects.vessels import profile
from inference.synthesis.sampling import upright

NAME = "plate"
PAPER_NAME = "Plate"
STYLES = ("flat", "rimmed", "soup", "square", "divided", "oval")


def _round(rng: np.random.Generator, style: str, r: float, y0: float) -> PartCalls:
    well = r * rng.uniform(0.55, 0.7)
    if style == "flat":
        pts = [[0.0, 0.0], [well, 0.0], [r, r * rng.uniform(0.06, 0.1)]]
    elif style == "rimmed":
        lip = r * rng.uniform(0.06, 0.1)
        pts = [[0.0, 0.0], [well, 0.0], [well * 1.08, lip * 0.8], [r, lip]]
    else:
        depth = r * rng.uniform(0.2, 0.3)
        well *= 0.8
        pts = [[0.0, 0.0], [well, 0.0], [well * 1.2, depth * 0.85], [r * 0.97, depth], [r, depth * 1.08]]
    outline, codes = profile(pts, 2)
    return kit.revolve("plate", [0.0, y0, 0.0], outline, codes, rng.uniform(0.003, 0.005))


def _rim_frame(side: float, y: float, tube: float, corner: float) -> PartCalls:
    """A rounded-square rim: a round tube swept around a bevelled rectangle frame in the XZ plane."""
    helper = N("circle")
    return PartCalls("rim", [call("create_circle", name=helper, radius=L(tube), center="MEDIAN"),
                             call("create_rectangle", name=N(), profile_name=helper, width=L(side), length=L(side),
                                  location=P([0.0, y, 0.0]), rotation=upright().tolist(), thickness=0.0,
                                  bevel_width=L(corner))])


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = STYLES[rng.choice(len(STYLES), p=[0.2, 0.2, 0.2, 0.15, 0.1, 0.15])]
    r = rng.uniform(0.1, 0.15)
    parts: list[PartCalls] = []
    if style in ("flat", "rimmed", "soup", "divided"):
        foot = rng.random() < 0.5
        y0 = rng.uniform(0.004, 0.008) if foot else 0.0
        parts.append(_round(rng, "flat" if style == "divided" else style, r, y0))
        if foot:
            parts.append(kit.ring("foot", [0.0, y0 / 2, 0.0], r * rng.uniform(0.35, 0.5), y0 / 2))
        if style != "divided" and rng.random() < 0.35:
            top = parts[0].calls[0].args["control_points"].value[-1]
            parts.append(kit.ring("rim", [0.0, y0 + top[1], 0.0], top[0], 0.003))
        if style == "divided":
            ribs = int(rng.integers(2, 4))
            for k in range(ribs):
                a = 2 * np.pi * k / ribs + np.pi / 2
                end = [r * 0.62 * np.cos(a), y0 + 0.006, r * 0.62 * np.sin(a)]
                parts.append(kit.rod("divider", [[0.0, y0 + 0.006, 0.0], end], 0.004, "square"))
        return NAME, parts
    t = rng.uniform(0.004, 0.007)
    if style == "square":
        side, corner = 2 * r * 0.9, r * rng.uniform(0.1, 0.4)
        outline = kit.rounded_outline([0.0, 0.0, 0.0], side, side, rng.uniform(0.85, 1.0), knots=16)
        parts.append(kit.panel("plate", outline, t))
        parts.append(_rim_frame(side * 1.02, t + 0.004, rng.uniform(0.004, 0.007), corner))
        return NAME, parts
    y0 = rng.uniform(0.006, 0.012)
    ratio = rng.uniform(0.55, 0.75)
    outline = kit.rounded_outline([0.0, y0, 0.0], 2 * r * 1.3, 2 * r * 1.3 * ratio, rng.uniform(0.2, 0.5), knots=8)
    parts.append(kit.panel("plate", outline, t))
    foot = kit.rounded_outline([0.0, 0.0, 0.0], 2 * r * 0.7, 2 * r * 0.7 * ratio, 0.3, knots=8)
    parts.append(kit.panel("foot", foot, y0))
    if rng.random() < 0.5:
        for sx in (-1, 1):
            parts.append(kit.arc_rod("handle", [sx * r * 1.22, y0 + t, -0.025], [sx * r * 1.38, y0 + t, 0.0],
                                     [sx * r * 1.22, y0 + t, 0.025], 0.004))
    return NAME, parts
