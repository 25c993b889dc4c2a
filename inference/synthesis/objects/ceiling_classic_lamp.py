"""Classic ceiling lamps (chandeliers), hanging from a ceiling plate whose top is the object's top: a chain (two
arrays of interlocking links) or a down rod, a turned central column, 1-8 arms per tier (S-curved, upswept or
drooping; one or two tiers), each ending in a cup (bobeche) with a candle and flame bulb or a small shade (the
arm and its pieces repeated about the column by radial arrays), an optional hoop joining the arms and a finial
below."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.objects.ceiling_light import canopy
from inference.synthesis.objects.desk_lamp import shade_outline
from inference.synthesis.parts.primitive import primitive_call

NAME = "ceiling classic lamp"
PAPER_NAME = "CeilingClassicLamp"
# Torus orientations for chain links elongated along Y: ring in the YZ plane, and in the XY plane.
LINK_YZ = [0.5, 0.5, 0.5, 0.5]
LINK_XY = [0.7071, 0.0, 0.0, 0.7071]


def chain(rng: np.random.Generator, top: float, length: float) -> list[PartCalls]:
    """Interlocking oval links from ``top`` down ``length``: alternate links turned a quarter turn (two arrays)."""
    link = rng.uniform(0.03, 0.05)
    width, wire = link * rng.uniform(0.5, 0.7), link * rng.uniform(0.1, 0.16)
    pitch = link * 0.8
    n = max(2, int(length / pitch / 2))
    scale = [link / 2 / 1.25, width / 2 / 1.25, wire / 0.25 / 2]
    parts = []
    for k, q in enumerate((LINK_YZ, LINK_XY)):
        centre = [0.0, top - link / 2 - k * pitch, 0.0]
        element = PartCalls("chain", [primitive_call("torus", centre, scale, q, apply=True)])
        parts.append(kit.array_line(element, n, [0.0, -2 * pitch, 0.0]))
    return parts


def column(rng: np.random.Generator, top: float, h: float, r: float) -> PartCalls:
    """A turned body from ``top`` down ``h``: neck, one or two bulges and a foot, closed on the axis at both ends."""
    bulge = r * rng.uniform(0.8, 1.0)
    knots = [[0.0, 0.0], [r * 0.5, h * 0.05], [bulge, h * rng.uniform(0.25, 0.4)], [r * 0.35, h * 0.65]]
    if rng.random() < 0.5:
        knots.append([r * rng.uniform(0.6, 0.8), h * 0.82])
    knots.append([0.0, h])
    outline = np.array([[x, y, 0.0] for x, y in knots])
    return kit.revolve("column", [0.0, top - h, 0.0], outline, [0] * (2 * len(knots)), 0.0)


def _arm_path(style: str, a: float, root: np.ndarray, reach: float, rise: float) -> list[np.ndarray]:
    out = np.array([np.cos(a), 0.0, np.sin(a)])
    up = np.array([0.0, 1.0, 0.0])
    if style == "s-curve":
        return [root, root + out * reach * 0.45 - up * rise * 0.6, root + out * reach * 0.9 - up * rise * 0.2,
                root + out * reach + up * rise]
    if style == "upswept":
        return [root, root + out * reach * 0.8, root + out * reach + up * rise]
    return [root, root + out * reach * 0.6 + up * rise * 0.3, root + out * reach - up * rise * 0.5,
            root + out * reach - up * rise * 0.2]


def _light(rng: np.random.Generator, tip: np.ndarray, ends: str, cup_r: float, candle_h: float) -> list[PartCalls]:
    cup_h = cup_r * 0.6
    outline = np.array([[cup_r * 0.3, 0.0, 0.0], [cup_r, cup_h, 0.0]])
    parts = [kit.revolve("cup", tip - [0.0, cup_h * 0.3, 0.0], outline, [1] * 4, 0.002)]
    if ends == "candle":
        cr = cup_r * 0.35
        parts.append(kit.cylinder("candle", tip + [0.0, candle_h / 2, 0.0], cr, candle_h))
        parts.append(kit.sphere("bulb", tip + [0.0, candle_h + cr * 1.2, 0.0], [cr * 0.9, cr * 0.9, cr * 1.6]))
    else:
        shade_r, shade_h = cup_r * rng.uniform(1.8, 2.6), cup_r * rng.uniform(2.0, 3.0)
        out, codes = shade_outline(rng, "cone" if ends == "shade" else "bell", shade_r, shade_h)
        parts.append(kit.revolve("shade", tip + [0.0, cup_h * 0.5, 0.0], out, codes, 0.003))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    parts: list[PartCalls] = []
    top = 1.5
    plate, y = canopy(rng, top, rng.uniform(0.05, 0.09))
    parts.append(plate)
    hang = rng.uniform(0.15, 0.5)
    if rng.random() < 0.6:
        parts += chain(rng, y, hang)
    else:
        parts.append(kit.cylinder("down rod", [0.0, y - hang / 2, 0.0], rng.uniform(0.008, 0.014), hang))
    y -= hang
    col_h, col_r = rng.uniform(0.2, 0.45), rng.uniform(0.04, 0.08)
    parts.append(column(rng, y, col_h, col_r))
    tiers = 2 if rng.random() < 0.3 else 1
    arm_style = ("s-curve", "upswept", "drooping")[rng.integers(3)]
    ends = ("candle", "candle", "shade", "bell")[rng.integers(4)]
    arm_r = rng.uniform(0.006, 0.012)
    cup_r, candle_h = rng.uniform(0.025, 0.04), rng.uniform(0.06, 0.12)
    for tier in range(tiers):
        count = int(rng.integers(1, 9)) if tiers == 1 else int(rng.integers(3, 7))
        reach = rng.uniform(0.2, 0.45) * (1.0 - 0.4 * tier)
        rise = rng.uniform(0.06, 0.15)
        root = np.array([0.0, y - col_h * (0.6 - 0.35 * tier), 0.0])
        # One arm and its light, repeated in equal turns about the column (array_rotate).
        path = _arm_path(arm_style, rng.uniform(0.0, np.pi), root, reach, rise)
        pieces = [kit.rod("arm", path, arm_r, smooth=True)] + _light(rng, path[-1], ends, cup_r, candle_h)
        parts += [kit.array_radial(p, count, root) if count > 1 else p for p in pieces]
        if tier == 0 and count >= 3 and rng.random() < 0.4:
            ring_y = root[1] + {"s-curve": -0.45, "upswept": 0.0, "drooping": 0.1}[arm_style] * rise
            parts.append(kit.ring("hoop", [0.0, ring_y, 0.0], reach * 0.7, arm_r * 0.8))
    if rng.random() < 0.7:
        parts.append(kit.sphere("finial", [0.0, y - col_h - 0.02, 0.0], [0.02, 0.02, 0.03]))
    return NAME, parts
