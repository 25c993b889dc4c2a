"""Chairs: four straight, tapered or splayed legs (or a sled frame), a box or rounded seat, a solid, slatted,
spindled or ladder back, optional stretchers and arms."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "chair"
PAPER_NAME = "Chair"


def legs(rng: np.random.Generator, w: float, d: float, h: float, style: str) -> list[PartCalls]:
    """Four legs under a seat of width ``w``, depth ``d``, at height ``h`` (style straight/tapered/splayed)."""
    inset = rng.uniform(0.02, 0.08)
    r = rng.uniform(0.015, 0.03)
    section, sides = ("circle", "polygon", "square")[rng.integers(3)], int(rng.integers(4, 9))
    splay = rng.uniform(0.03, 0.08) if style == "splayed" else 0.0
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            top = np.array([sx * (w / 2 - inset), h, sz * (d / 2 - inset)])
            foot = top + np.array([sx * splay, -h, sz * splay])
            radii = [1.0, 1.0] if style == "straight" else [rng.uniform(0.5, 0.8), 1.0]
            parts.append(kit.rod("leg", [foot, top], r, section, radii=radii, sides=sides))
    return parts


def sled(rng: np.random.Generator, w: float, d: float, h: float) -> list[PartCalls]:
    """Two U-shaped runners, one per side, from the floor up to the seat."""
    r = rng.uniform(0.01, 0.02)
    parts = []
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.03)
        pts = [[x, h, -d / 2 + 0.04], [x, 0.0, -d / 2], [x, 0.0, d / 2], [x, h, d / 2 - 0.04]]
        parts.append(kit.rod("leg", pts, r))
    return parts


def seat(rng: np.random.Generator, w: float, d: float, h: float, t: float) -> PartCalls:
    if rng.random() < 0.6:
        return kit.box("seat", [0.0, h + t / 2, 0.0], [w, t, d], bevel=rng.uniform(0.0, 0.2))
    outline = kit.rounded_outline([0.0, h, 0.0], w, d, rng.uniform(0.5, 1.0))
    return kit.panel("seat", outline, t)


def back(rng: np.random.Generator, w: float, d: float, y0: float, height: float) -> list[PartCalls]:
    """The backrest at the rear edge (z = -d/2): posts plus a solid panel, slats, spindles or ladder rails."""
    style = ("solid", "slats", "spindles", "ladder")[rng.integers(4)]
    t = rng.uniform(0.02, 0.04)
    z = -d / 2 + t / 2
    tilt = rng.uniform(0.0, 0.12)
    if style == "solid":
        top = [0.0, y0 + height / 2, z - tilt / 2]
        return [kit.box("backrest", top, [w, height, t], bevel=rng.uniform(0.0, 0.3))]
    post_r = rng.uniform(0.015, 0.025)
    parts = [kit.rod("back post", [[sx * (w / 2 - post_r), y0, z], [sx * (w / 2 - post_r), y0 + height, z - tilt]],
                     post_r) for sx in (-1, 1)]
    parts.append(kit.box("top rail", [0.0, y0 + height - 0.03, z - tilt], [w - 2 * post_r, 0.06, t]))
    inner = w - 4 * post_r
    if style == "slats":
        n = int(rng.integers(2, 6))
        sw = inner / (2 * n)
        slat = kit.box("slat", [-inner / 2 + sw / 2 + sw / 2, y0 + (height - 0.06) / 2, z - tilt / 2],
                       [sw, height - 0.06, t * 0.6], apply=True)
        parts.append(kit.array_line(slat, n, [(inner - sw) / max(n - 1, 1), 0.0, 0.0]))
    elif style == "spindles":
        n = int(rng.integers(3, 8))
        rs = rng.uniform(0.006, 0.012)
        spindle = kit.cylinder("spindle", [-inner / 2 + rs, y0 + (height - 0.06) / 2, z - tilt / 2], rs,
                               height - 0.06, apply=True)
        parts.append(kit.array_line(spindle, n, [(inner - 2 * rs) / (n - 1), 0.0, 0.0]))
    else:
        n = int(rng.integers(2, 4))
        for k in range(n):
            y = y0 + (k + 1) * (height - 0.06) / (n + 1)
            parts.append(kit.box("back rail", [0.0, y, z - tilt * (y - y0) / height], [inner, 0.04, t * 0.7]))
    return parts


def stretchers(rng: np.random.Generator, w: float, d: float, h: float) -> list[PartCalls]:
    y = h * rng.uniform(0.2, 0.35)
    r = rng.uniform(0.008, 0.015)
    x, z = w / 2 - 0.05, d / 2 - 0.05
    if rng.random() < 0.5:  # H-stretcher
        return [kit.rod("stretcher", [[sx * x, y, -z], [sx * x, y, z]], r) for sx in (-1, 1)] + \
            [kit.rod("stretcher", [[-x, y, 0.0], [x, y, 0.0]], r)]
    return [kit.rod("stretcher", [[-x, y, sz * z], [x, y, sz * z]], r) for sz in (-1, 1)] + \
        [kit.rod("stretcher", [[sx * x, y, -z], [sx * x, y, z]], r) for sx in (-1, 1)]


def arms(rng: np.random.Generator, w: float, d: float, h: float, t: float) -> list[PartCalls]:
    y = h + t + rng.uniform(0.18, 0.26)
    r = rng.uniform(0.012, 0.02)
    parts = []
    for sx in (-1, 1):
        x = sx * (w / 2 - r)
        parts.append(kit.rod("armrest", [[x, y, -d / 2], [x, y, d / 2 - 0.02]], r * 1.3))
        parts.append(kit.rod("arm support", [[x, h + t, d / 2 - 0.05], [x, y, d / 2 - 0.05]], r))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    w, d = rng.uniform(0.38, 0.55), rng.uniform(0.38, 0.52)
    h, t = rng.uniform(0.40, 0.48), rng.uniform(0.03, 0.06)
    base = ("straight", "tapered", "splayed", "sled")[rng.integers(4)]
    parts = sled(rng, w, d, h) if base == "sled" else legs(rng, w, d, h, base)
    parts.append(seat(rng, w, d, h, t))
    parts += back(rng, w, d, h + t, rng.uniform(0.35, 0.5))
    if base != "sled" and rng.random() < 0.5:
        parts += stretchers(rng, w, d, h)
    if rng.random() < 0.25:
        parts += arms(rng, w, d, h, t)
    return NAME, parts
