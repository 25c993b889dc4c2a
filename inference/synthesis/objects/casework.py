"""Casework blocks of the furniture generators: a carcass of boards, rows of drawer fronts or doors with their
handles, four legs under a rectangle, and a repeat that only writes an array when there is something to repeat.
Same frame as ``kit`` (x = width, y = height, z = depth, front towards +z)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

HANDLES = ("bar", "knob", "none")
GAP = 0.003  # the reveal around a drawer front or door
FRONT = 0.02  # thickness of a drawer front or door


def repeat(part: PartCalls, count: int, offset: Sequence[float]) -> PartCalls:
    """``part`` as an array of ``count`` copies (a lone copy stays a plain part)."""
    return kit.array_line(part, count, offset) if count > 1 else part


def carcass(w: float, d: float, h: float, t: float, y0: float = 0.0, back: float = 0.0) -> list[PartCalls]:
    """Two side panels, a top and a bottom board between them, and a back panel of thickness ``back`` (0: open)."""
    parts = [kit.box("side panel", [sx * (w / 2 - t / 2), y0 + h / 2, 0.0], [t, h, d]) for sx in (-1, 1)]
    parts.append(kit.box("top board", [0.0, y0 + h - t / 2, 0.0], [w - 2 * t, t, d]))
    parts.append(kit.box("bottom board", [0.0, y0 + t / 2, 0.0], [w - 2 * t, t, d]))
    if back:
        parts.append(kit.box("back panel", [0.0, y0 + h / 2, -d / 2 + back / 2], [w - 2 * t, h - 2 * t, back]))
    return parts


def handle(style: str, centre: Sequence[float], length: float, vertical: bool = False) -> PartCalls:
    """A baked bar pull of ``length`` or a round knob standing out of a front whose face is at ``centre``."""
    c = np.asarray(centre, dtype=float)
    if style == "knob":
        return kit.cylinder("handle", c + [0.0, 0.0, 0.01], 0.012, 0.02, axis=[0.0, 0.0, 1.0], apply=True)
    size = [0.012, length, 0.02] if vertical else [length, 0.012, 0.02]
    return kit.box("handle", c + [0.0, 0.0, 0.01], size, apply=True)


def drawers(x: float, y0: float, w: float, h: float, count: int, z: float, style: str) -> list[PartCalls]:
    """``count`` drawer fronts stacked in the ``w`` x ``h`` opening from ``y0`` up, faces at ``z``, one handle each."""
    fh = (h - GAP * (count + 1)) / count
    pitch = [0.0, fh + GAP, 0.0]
    y = y0 + GAP + fh / 2
    parts = [repeat(kit.box("drawer", [x, y, z - FRONT / 2], [w - 2 * GAP, fh, FRONT], apply=True), count, pitch)]
    if style != "none":
        parts.append(repeat(handle(style, [x, y, z], round(min(0.3 * w, 0.16), 2)), count, pitch))
    return parts


def door(x: float, y0: float, w: float, h: float, z: float, style: str, hinge: int = -1) -> list[PartCalls]:
    """A door filling a ``w`` x ``h`` opening from ``y0``, face at ``z``, handle on the side away from ``hinge``."""
    parts = [kit.box("door", [x, y0 + h / 2, z - FRONT / 2], [w - 2 * GAP, h - 2 * GAP, FRONT])]
    if style != "none":
        hx = x - hinge * (w / 2 - 0.05)
        parts.append(handle(style, [hx, y0 + h / 2, z], round(min(0.4 * h, 0.14), 2), vertical=True))
    return parts


def legs(w: float, d: float, h: float, inset: float, r: float, section: str = "circle", sides: int = 4,
         taper: float = 1.0, splay: float = 0.0) -> list[PartCalls]:
    """Four legs from the floor up to height ``h`` at the corners of a ``w`` x ``d`` rectangle, ``inset`` in;
    ``taper`` is the foot's radius over the top's, ``splay`` how far the feet stand out."""
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            top = np.array([sx * (w / 2 - inset), h, sz * (d / 2 - inset)])
            foot = top + [sx * splay, -h, sz * splay]
            parts.append(kit.rod("leg", [foot, top], r, section, radii=[taper, 1.0], sides=sides))
    return parts
