"""Side tables: small square or round tops on four legs with an apron (and a drawer, a lower shelf), a
nightstand carcass with 1-4 drawers or a drawer over an open niche on short legs or a plinth, a pedestal column
on a disc or on radiating feet with an optional lower tier, a C-frame that slides under a sofa, or a tray table
on three or four splayed legs with a rim."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import casework, kit

NAME = "sidetable desk"
PAPER_NAME = "SidetableDesk"


def top(rng: np.random.Generator, round_top: bool, w: float, d: float, h: float, t: float) -> PartCalls:
    if round_top:
        return kit.cylinder("table top", [0.0, h - t / 2, 0.0], w / 2, t)
    return kit.box("table top", [0.0, h - t / 2, 0.0], [w, t, d], bevel=kit.dim(rng, 0.0, 0.3, 0.1))


def legged(rng: np.random.Generator, w: float, d: float, h: float, t: float) -> list[PartCalls]:
    """Four legs under an apron; a drawer in the front apron and a shelf low between the legs, each optional."""
    inset, r = kit.dim(rng, 0.02, 0.05), kit.dim(rng, 0.015, 0.025, 0.005)
    ah = kit.dim(rng, 0.06, 0.14)
    parts = casework.legs(w, d, h - t, inset + r, r, ("square", "circle")[rng.integers(2)],
                          taper=kit.dim(rng, 0.5, 1.0, 0.1), splay=kit.dim(rng, 0.0, 0.03))
    x, z = w / 2 - inset - r, d / 2 - inset - r
    for sz in (-1, 1):
        parts.append(kit.box("apron", [0.0, h - t - ah / 2, sz * z], [2 * x, ah, 0.02]))
    for sx in (-1, 1):
        parts.append(kit.box("apron", [sx * x, h - t - ah / 2, 0.0], [0.02, ah, 2 * z - 0.02]))
    if rng.random() < 0.5:
        style = ("bar", "knob")[rng.integers(2)]
        parts += casework.drawers(0.0, h - t - ah, 2 * x - 0.1, ah, 1, z + 0.03, style)  # on the apron
    if rng.random() < 0.5:
        y = kit.dim(rng, 0.1, 0.2)
        parts.append(kit.box("shelf", [0.0, y, 0.0], [2 * x + 2 * r, 0.02, 2 * z + 2 * r]))
    return parts


def nightstand(rng: np.random.Generator, w: float, d: float, h: float) -> list[PartCalls]:
    """A carcass on short legs or a plinth, its front filled with drawers or a drawer over an open niche."""
    t = kit.dim(rng, 0.015, 0.025, 0.005)
    lift = kit.dim(rng, 0.06, 0.2) if rng.random() < 0.7 else kit.dim(rng, 0.03, 0.06)
    parts = casework.carcass(w, d, h - lift, t, lift, back=0.01)
    if lift > 0.06:
        parts += casework.legs(w, d, lift, 0.03, kit.dim(rng, 0.01, 0.02, 0.005), "circle",
                               taper=kit.dim(rng, 0.5, 1.0, 0.1), splay=kit.dim(rng, 0.0, 0.03))
    else:
        parts.append(kit.box("plinth", [0.0, lift / 2, 0.0], [w - 0.04, lift, d - 0.04]))
    style = casework.HANDLES[rng.integers(len(casework.HANDLES))]
    inner_h = h - lift - 2 * t
    if rng.random() < 0.5:
        return parts + casework.drawers(0.0, lift + t, w - 2 * t, inner_h, int(rng.integers(1, 5)), d / 2, style)
    dh = round(inner_h * kit.dim(rng, 0.3, 0.5, 0.05), 3)
    parts += casework.drawers(0.0, lift + t + inner_h - dh, w - 2 * t, dh, 1, d / 2, style)
    parts.append(kit.box("shelf", [0.0, lift + t + inner_h - dh - t / 2, 0.0], [w - 2 * t, t, d]))
    return parts


def pedestal(rng: np.random.Generator, w: float, h: float, t: float) -> list[PartCalls]:
    """A column on a disc base or on three or four radiating feet, with an optional round lower tier."""
    col_r = kit.dim(rng, 0.02, 0.05, 0.005)
    foot_t = kit.dim(rng, 0.02, 0.04)
    if rng.random() < 0.6:
        base_r = round(w * kit.dim(rng, 0.3, 0.45, 0.05), 2)
        parts = [kit.cylinder("base", [0.0, foot_t / 2, 0.0], base_r, foot_t)]
    else:
        n, reach = int(rng.integers(3, 5)), round(w * kit.dim(rng, 0.35, 0.45, 0.05), 2)
        parts = [kit.rod("foot", [[0.0, foot_t / 2, 0.0], [reach * np.cos(a), foot_t / 2, reach * np.sin(a)]],
                         foot_t / 2, "square") for a in np.pi / 2 + 2 * np.pi * np.arange(n) / n]
    parts.append(kit.rod("column", [[0.0, foot_t, 0.0], [0.0, h - t, 0.0]], col_r,
                         radii=[kit.dim(rng, 1.0, 1.6, 0.1), 1.0]))
    if rng.random() < 0.5:
        y = round((h - t) * kit.dim(rng, 0.35, 0.55, 0.05), 2)
        parts.append(kit.cylinder("shelf", [0.0, y, 0.0], round(w * 0.35, 2), 0.02))
    return parts


def c_frame(rng: np.random.Generator, w: float, d: float, h: float, t: float) -> list[PartCalls]:
    """Two C-shaped tubes (top arm, back upright, floor runner) and an optional base plate between runners."""
    r = kit.dim(rng, 0.01, 0.016, 0.002)
    runner = round(d * kit.dim(rng, 0.8, 1.0, 0.05), 2)
    parts = []
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.04)
        parts.append(kit.rod("frame", [[x, h - t - r, d / 2 - 0.04], [x, h - t - r, -d / 2 + r],
                                       [x, r, -d / 2 + r], [x, r, -d / 2 + runner]], r))
    if rng.random() < 0.5:
        parts.append(kit.box("base plate", [0.0, 2 * r + 0.01, -d / 2 + runner / 2], [w - 0.08, 0.02, runner - 0.04]))
    return parts


def tray(rng: np.random.Generator, w: float, h: float, t: float) -> list[PartCalls]:
    """Three or four splayed legs under a round tray, its rim a ring (or a plain top), an optional lower shelf."""
    r, splay = kit.dim(rng, 0.01, 0.018, 0.002), kit.dim(rng, 0.03, 0.1)
    n = int(rng.integers(3, 5))
    parts = []
    for k in range(n):
        a = np.pi / 2 + 2 * np.pi * k / n
        u = np.array([np.cos(a), 0.0, np.sin(a)])
        tip = u * (w / 2 - 0.06) + [0.0, h - t, 0.0]
        parts.append(kit.rod("leg", [tip + u * splay - [0.0, h - t, 0.0], tip], r, radii=[0.7, 1.0]))
    if rng.random() < 0.4:  # a round shelf between the legs, reaching their axes at its height
        y = round((h - t) * kit.dim(rng, 0.25, 0.45, 0.05), 2)
        reach = w / 2 - 0.06 + splay * (1 - y / (h - t))
        parts.append(kit.cylinder("shelf", [0.0, y, 0.0], round(reach, 3), 0.02))
    if rng.random() < 0.7:
        rim = kit.dim(rng, 0.01, 0.02, 0.005)
        parts.append(kit.ring("rim", [0.0, h + rim * 0.5, 0.0], w / 2 - rim, rim))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("legs", "nightstand", "pedestal", "c-frame", "tray")[rng.integers(5)]
    w = kit.dim(rng, 0.4, 0.6)
    round_top = style in ("pedestal", "tray") or (style == "legs" and rng.random() < 0.3)
    d = w if round_top else kit.dim(rng, 0.35, 0.5)
    h, t = kit.dim(rng, 0.45, 0.7), kit.dim(rng, 0.02, 0.04)
    if style == "nightstand":
        return NAME, nightstand(rng, w, d, h)
    if style == "legs":  # under a round top the leg frame is the square inscribed in it
        frame = round(w * 0.7, 2) if round_top else w
        parts = legged(rng, frame, frame if round_top else d, h, t)
    else:
        parts = {"pedestal": lambda: pedestal(rng, w, h, t), "c-frame": lambda: c_frame(rng, w, d, h, t),
                 "tray": lambda: tray(rng, w, h, t)}[style]()
    parts.append(top(rng, round_top, w, d, h, t))
    return NAME, parts
