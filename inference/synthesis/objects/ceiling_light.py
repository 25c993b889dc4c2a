"""Ceiling lights, hanging from a ceiling plate (canopy) whose top is the object's top: flush domes with a finial,
drums with a diffuser, semi-flush bowls on a down rod, corded pendants (cone, bell, drum or globe shades), rows of
pendants on a long canopy, track lights with tilted spot heads, suspended LED panels and rings on wires."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.desk_lamp import shade_outline
from inference.synthesis.parts.primitive import primitive_call
from inference.synthesis.sampling import align

NAME = "ceiling light"
PAPER_NAME = "CeilingLight"


def canopy(rng: np.random.Generator, top: float, radius: float, square: bool = False) -> tuple[PartCalls, float]:
    """The ceiling plate, its top at y = ``top``; returns it and the y of its underside."""
    t = rng.uniform(0.015, 0.04)
    if square:
        return kit.box("canopy", [0.0, top - t / 2, 0.0], [2 * radius, t, 2 * radius], bevel=0.1), top - t
    return kit.cylinder("canopy", [0.0, top - t / 2, 0.0], radius, t), top - t


def pendant(rng: np.random.Generator, x: float, z: float, top: float, drop: float) -> list[PartCalls]:
    """A cord of length ``drop`` from ``top`` at (x, z), a socket, a shade and a bulb."""
    r = rng.uniform(0.0025, 0.005)
    parts = [kit.cylinder("cord", [x, top - drop / 2, z], r, drop)]
    sr = rng.uniform(0.015, 0.025)
    low = top - drop
    parts.append(kit.cylinder("socket", [x, low - 0.025, z], sr, 0.05))
    kind = ("cone", "bell", "cylinder", "globe")[rng.integers(4)]
    if kind == "globe":
        g = rng.uniform(0.08, 0.16)
        parts.append(kit.sphere("shade", [x, low - 0.04 - g, z], [g, g, g]))
        return parts
    shade_r, shade_h = rng.uniform(0.08, 0.22), rng.uniform(0.1, 0.25)
    outline, codes = shade_outline(rng, kind, shade_r, shade_h)
    parts.append(kit.revolve("shade", [x, low - 0.03 - shade_h, z], outline, codes, rng.uniform(0.003, 0.006)))
    parts.append(kit.sphere("bulb", [x, low - 0.03 - shade_h * 0.45, z], [min(shade_r * 0.35, 0.05)] * 3))
    return parts


def _bowl(rng: np.random.Generator, rim_y: float, r: float, h: float, label: str = "shade") -> PartCalls:
    """A bowl opening upwards with its rim at ``rim_y`` (closed at the bottom on the axis)."""
    outline = np.array([[0.0, 0.0, 0.0], [r * rng.uniform(0.5, 0.8), h * rng.uniform(0.1, 0.3), 0.0], [r, h, 0.0]])
    return kit.revolve(label, [0.0, rim_y - h, 0.0], outline, [0] * 6, rng.uniform(0.003, 0.006))


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("dome", "drum", "semi-flush", "pendant", "pendant row", "track", "panel", "ring")[rng.integers(8)]
    parts: list[PartCalls] = []
    top = 1.5
    if style in ("dome", "drum"):
        r = rng.uniform(0.15, 0.3)
        plate, y = canopy(rng, top, r * rng.uniform(0.9, 1.05))
        parts.append(plate)
        h = r * rng.uniform(0.3, 0.6)
        if style == "dome":
            parts.append(_bowl(rng, y, r * 0.95, h))
            parts.append(kit.sphere("finial", [0.0, y - h - 0.01, 0.0], [0.015] * 3))
        else:
            outline = np.array([[r * 0.95, 0.0, 0.0], [r * 0.95, h, 0.0]])
            parts.append(kit.revolve("shade", [0.0, y - h, 0.0], outline, [1] * 4, rng.uniform(0.003, 0.006)))
            parts.append(kit.cylinder("diffuser", [0.0, y - h * 0.9, 0.0], r * 0.94, 0.006))
            if rng.random() < 0.5:
                parts.append(kit.ring("trim ring", [0.0, y - h, 0.0], r * 0.95, 0.006))
    elif style == "semi-flush":
        plate, y = canopy(rng, top, rng.uniform(0.05, 0.09))
        rod = rng.uniform(0.08, 0.3)
        r, h = rng.uniform(0.15, 0.3), rng.uniform(0.08, 0.16)
        parts += [plate, kit.cylinder("rod", [0.0, y - rod / 2, 0.0], 0.008, rod), _bowl(rng, y - rod, r, h)]
        bulbs = int(rng.integers(1, 4))
        for k in range(bulbs):
            a = 2 * np.pi * k / bulbs
            off = 0.0 if bulbs == 1 else r * 0.35
            parts.append(kit.sphere("bulb", [off * np.cos(a), y - rod - h * 0.45, off * np.sin(a)], [0.03] * 3))
        parts.append(kit.sphere("finial", [0.0, y - rod - h - 0.012, 0.0], [0.014] * 3))
    elif style == "pendant":
        plate, y = canopy(rng, top, rng.uniform(0.04, 0.07))
        parts += [plate] + pendant(rng, 0.0, 0.0, y, rng.uniform(0.3, 1.0))
    elif style == "pendant row":
        n = int(rng.integers(2, 6))
        pitch = rng.uniform(0.25, 0.4)
        length = pitch * n
        t = rng.uniform(0.02, 0.035)
        parts.append(kit.box("canopy", [0.0, top - t / 2, 0.0], [length, t, rng.uniform(0.06, 0.12)], bevel=0.1))
        stagger = rng.random() < 0.5
        drop = rng.uniform(0.3, 0.8)
        for k in range(n):
            parts += pendant(rng, -length / 2 + pitch * (k + 0.5), 0.0, top - t,
                             drop * (rng.uniform(0.6, 1.0) if stagger else 1.0))
    elif style == "track":
        n = int(rng.integers(2, 6))
        length = rng.uniform(0.6, 1.4)
        plate, y = canopy(rng, top, rng.uniform(0.04, 0.06), square=True)
        tw = rng.uniform(0.025, 0.04)
        parts += [plate, kit.box("track", [0.0, y - tw / 2, 0.0], [length, tw, tw])]
        for k in range(n):
            x = -length / 2 + length * (k + 0.5) / n
            stem = rng.uniform(0.04, 0.1)
            parts.append(kit.cylinder("stem", [x, y - tw - stem / 2, 0.0], 0.006, stem))
            aim = np.array([rng.uniform(-0.6, 0.6), -1.0, rng.uniform(-0.6, 0.6)])
            aim /= np.linalg.norm(aim)
            sl, sr = rng.uniform(0.08, 0.15), rng.uniform(0.03, 0.05)
            centre = np.array([x, y - tw - stem, 0.0]) + aim * sl * 0.4
            kind = "cone" if rng.random() < 0.4 else "cylinder"
            q = align([0.0, 0.0, 1.0], -aim if kind == "cone" else aim)
            parts.append(PartCalls("spot", [primitive_call(kind, centre, [sr, sr, sl / 2], q)]))
    elif style == "panel":
        pw, pd = rng.uniform(0.5, 1.2), rng.uniform(0.3, 0.6)
        drop = rng.uniform(0.2, 0.8)
        t = rng.uniform(0.015, 0.04)
        low = top - 0.02 - drop
        parts.append(kit.box("panel", [0.0, low - t / 2, 0.0], [pw, t, pd], bevel=rng.uniform(0.0, 0.1)))
        parts.append(kit.box("diffuser", [0.0, low - t - 0.002, 0.0], [pw * 0.94, 0.004, pd * 0.92]))
        wires = 2 if rng.random() < 0.5 else 4
        for k in range(wires):
            sx = -1 if k % 2 == 0 else 1
            sz = 0.0 if wires == 2 else (-1 if k < 2 else 1) * pd * 0.35
            at = [sx * pw * 0.4, top, sz]
            parts.append(kit.cylinder("canopy", [at[0], top - 0.01, at[2]], 0.03, 0.02))
            parts.append(kit.cylinder("wire", [at[0], low + drop / 2, at[2]], 0.0015, drop))
    else:
        rings = int(rng.integers(1, 3))
        r = rng.uniform(0.2, 0.5)
        drop = rng.uniform(0.3, 0.9)
        plate, y = canopy(rng, top, rng.uniform(0.05, 0.08))
        parts.append(plate)
        tube = rng.uniform(0.012, 0.025)
        for k in range(rings):
            rr = r * (1.0 - 0.4 * k)
            ry = y - drop - k * rng.uniform(0.0, 0.2)
            parts.append(kit.ring("ring", [0.0, ry, 0.0], rr, tube))
            for j in range(3):
                a = 2 * np.pi * j / 3 + k * 0.5
                end = np.array([rr * np.cos(a), ry + tube, rr * np.sin(a)])
                parts.append(kit.rod("wire", [[0.0, y, 0.0], end], 0.0015))
    return NAME, parts
