"""Cell shelves: a frame of thick boards divided into square cells, 1-5 rows of 2-6 cells (every row alike, or
rows divided differently), row dividers as arrays; open or closed back, no base, a plinth or legs; some cells
filled with a door, two drawers or a storage box."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import casework, kit

NAME = "cell shelf"
PAPER_NAME = "CellShelf"


def insert(rng: np.random.Generator, x: float, y0: float, cw: float, ch: float, d: float, style: str,
           kind: str) -> list[PartCalls]:
    """What fills one cell of width ``cw`` and height ``ch`` whose floor is at ``y0``: fronts flush with the frame."""
    if kind == "door":
        return casework.door(x, y0, cw, ch, d / 2, style, hinge=int(rng.choice([-1, 1])))
    if kind == "drawers":
        return casework.drawers(x, y0, cw, ch, 2, d / 2, style)
    bw, bh = cw - 0.03, round(ch * kit.dim(rng, 0.6, 0.9, 0.05), 2)
    return [kit.box("storage box", [x, y0 + bh / 2, 0.02], [bw, bh, d - 0.06], bevel=0.1)]


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    cols, rows = int(rng.integers(2, 7)), int(rng.integers(1, 6))
    cell, t, d = kit.dim(rng, 0.3, 0.4), kit.dim(rng, 0.015, 0.05, 0.005), kit.dim(rng, 0.3, 0.4)
    w, ch = cols * cell + (cols + 1) * t, cell
    base = ("none", "plinth", "legs")[rng.integers(3)]
    y0 = {"none": 0.0, "plinth": kit.dim(rng, 0.04, 0.1), "legs": kit.dim(rng, 0.1, 0.2)}[base]
    h = rows * ch + (rows + 1) * t
    parts = casework.carcass(w, d, h, t, y0, back=0.01 if rng.random() < 0.5 else 0.0)
    if base == "plinth":
        parts.append(kit.box("plinth", [0.0, y0 / 2, 0.0], [w - 0.04, y0, d - 0.04]))
    elif base == "legs":
        parts += casework.legs(w, d, y0, 0.04, kit.dim(rng, 0.012, 0.025, 0.002),
                               ("circle", "square")[rng.integers(2)], taper=kit.dim(rng, 0.5, 1.0, 0.1))
    inner = w - 2 * t
    if rows > 1:
        shelf = kit.box("shelf", [0.0, y0 + t + ch + t / 2, 0.0], [inner, t, d], apply=True)
        parts.append(kit.array_line(shelf, rows - 1, [0.0, ch + t, 0.0]))
    mixed = rng.random() < 0.35
    style = casework.HANDLES[rng.integers(len(casework.HANDLES))]
    fill = kit.dim(rng, 0.0, 0.5, 0.1) if rng.random() < 0.7 else 0.0
    kinds = ("door", "drawers", "box")[: int(rng.integers(1, 4))]
    for row in range(rows):
        n = int(rng.integers(1, cols + 1)) if mixed else cols
        cw = (inner - (n - 1) * t) / n
        floor = y0 + t + row * (ch + t)
        if n > 1:
            divider = kit.box("divider", [-inner / 2 + cw + t / 2, floor + ch / 2, 0.0], [t, ch, d], apply=True)
            parts.append(kit.array_line(divider, n - 1, [cw + t, 0.0, 0.0]))
        for k in range(n):
            if rng.random() < fill:
                x = -inner / 2 + cw / 2 + k * (cw + t)
                parts += insert(rng, x, floor, cw, ch, d, style, kinds[rng.integers(len(kinds))])
    return NAME, parts
