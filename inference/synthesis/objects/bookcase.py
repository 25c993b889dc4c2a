"""Bookcases: two side panels, top and bottom boards, 2-6 shelves, an optional back panel, plinth and doors,
and optional rows of books (arrays) on some shelves."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "bookcase"
PAPER_NAME = "SimpleBookcase"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    w, d, h = rng.uniform(0.6, 1.2), rng.uniform(0.25, 0.4), rng.uniform(1.0, 2.0)
    t = rng.uniform(0.015, 0.03)
    plinth = rng.uniform(0.05, 0.1) if rng.random() < 0.5 else 0.0
    parts: list[PartCalls] = []
    for sx in (-1, 1):
        parts.append(kit.box("side panel", [sx * (w / 2 - t / 2), h / 2, 0.0], [t, h, d]))
    inner = w - 2 * t
    parts.append(kit.box("top board", [0.0, h - t / 2, 0.0], [inner, t, d]))
    parts.append(kit.box("bottom board", [0.0, plinth + t / 2, 0.0], [inner, t, d]))
    if plinth:
        parts.append(kit.box("plinth", [0.0, plinth / 2, d / 2 - t], [inner, plinth, t]))
    if rng.random() < 0.7:
        parts.append(kit.box("back panel", [0.0, h / 2, -d / 2 + 0.005], [inner, h - 2 * t, 0.01]))
    shelves = int(rng.integers(2, 7))
    pitch = (h - plinth - t) / (shelves + 1)
    for k in range(shelves):
        parts.append(kit.box("shelf", [0.0, plinth + t + pitch * (k + 1), 0.0], [inner, t, d * 0.95]))
    for k in range(shelves + 1):
        if rng.random() < 0.4:
            bh = pitch * rng.uniform(0.55, 0.85)
            bw = rng.uniform(0.02, 0.04)
            count = int(rng.integers(4, max(5, int(inner * 0.8 / bw))))
            y = plinth + t + pitch * k + bh / 2 + (t / 2 if k else 0.0)
            book = kit.box("books", [-inner / 2 + bw, y, 0.0], [bw * 0.9, bh, d * 0.7], apply=True)
            parts.append(kit.array_line(book, count, [bw, 0.0, 0.0]))
    if rng.random() < 0.25:
        dh = pitch + t
        for sx in (-1, 1):
            parts.append(kit.box("door", [sx * inner / 4, plinth + dh / 2, d / 2 + 0.01],
                                 [inner / 2 - 0.004, dh, 0.02]))
    return NAME, parts
