"""TV stands: a long low carcass split by dividers (an array) into 2-4 compartments, each open (with or
without a shelf), behind a door or filled with one or two drawers; on tapered legs, a plinth or the floor,
with an optional overhanging top; or an open frame of four posts carrying two or three boards."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import casework, kit

NAME = "tv stand"
PAPER_NAME = "TVStand"


def open_frame(rng: np.random.Generator, w: float, d: float, h: float) -> list[PartCalls]:
    """Four square posts and two or three boards, the top one flush with the posts' tops."""
    r, t = kit.dim(rng, 0.012, 0.025, 0.002), kit.dim(rng, 0.02, 0.04)
    inset = kit.dim(rng, 0.0, 0.06)
    parts = casework.legs(w, d, h, inset + r, r, ("square", "circle")[rng.integers(2)])
    boards = int(rng.integers(2, 4))
    low = kit.dim(rng, 0.04, 0.12)
    pitch = (h - t - low) / (boards - 1)
    board = kit.box("shelf", [0.0, low + t / 2, 0.0], [w, t, d], apply=True)
    parts.append(kit.array_line(board, boards, [0.0, pitch, 0.0]))
    return parts


def compartment(rng: np.random.Generator, x: float, y0: float, cw: float, ch: float, d: float, t: float,
                style: str, hinge: int) -> list[PartCalls]:
    kind = ("open", "door", "drawers", "drawers")[rng.integers(4)]
    if kind == "door":
        return casework.door(x, y0, cw, ch, d / 2, style, hinge)
    if kind == "drawers":
        return casework.drawers(x, y0, cw, ch, int(rng.integers(1, 3)), d / 2, style)
    if rng.random() < 0.5:
        return [kit.box("shelf", [x, y0 + ch / 2, -0.005], [cw, t, d - 0.03])]
    return []


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    w, d, h = kit.dim(rng, 1.2, 2.0), kit.dim(rng, 0.35, 0.5), kit.dim(rng, 0.4, 0.6)
    if rng.random() < 0.2:
        return NAME, open_frame(rng, w, d, h)
    t = kit.dim(rng, 0.015, 0.03, 0.005)
    base = ("legs", "plinth", "floor")[rng.integers(3)]
    lift = {"legs": kit.dim(rng, 0.08, 0.2), "plinth": kit.dim(rng, 0.04, 0.08), "floor": 0.0}[base]
    overhang = kit.dim(rng, 0.02, 0.05) if rng.random() < 0.4 else 0.0
    body_h = h - lift - (0.03 if overhang else 0.0)
    parts = casework.carcass(w, d, body_h, t, lift, back=0.01)
    if base == "legs":
        parts += casework.legs(w, d, lift, 0.05, kit.dim(rng, 0.012, 0.025, 0.002), "circle",
                               taper=kit.dim(rng, 0.5, 0.9, 0.1), splay=kit.dim(rng, 0.0, 0.04))
    elif base == "plinth":
        parts.append(kit.box("plinth", [0.0, lift / 2, -0.02], [w - 0.06, lift, d - 0.06]))
    if overhang:
        parts.append(kit.box("top", [0.0, h - 0.015, 0.0], [w + 2 * overhang, 0.03, d + overhang],
                             bevel=kit.dim(rng, 0.0, 0.2, 0.1)))
    n = int(rng.integers(2, 5))
    inner, ch = w - 2 * t, body_h - 2 * t
    cw = (inner - (n - 1) * t) / n
    divider = kit.box("divider", [-inner / 2 + cw + t / 2, lift + body_h / 2, -0.005], [t, ch, d - 0.03],
                      apply=True)
    parts.append(kit.array_line(divider, n - 1, [cw + t, 0.0, 0.0]))
    style = casework.HANDLES[rng.integers(len(casework.HANDLES))]
    for k in range(n):
        x = -inner / 2 + cw / 2 + k * (cw + t)
        parts += compartment(rng, x, lift + t, cw, ch, d, t, style, -1 if k < n / 2 else 1)
    return NAME, parts
