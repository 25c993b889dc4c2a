"""Windows: a frame cut from a board (boolean difference), one to three sashes with glass, optional muntin
grids (arrays), a sill and an optional arched fanlight."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "window"
PAPER_NAME = "Window"


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    sashes = int(rng.integers(1, 4))
    w, h = rng.uniform(0.5, 0.8) * sashes, rng.uniform(0.8, 1.5)
    f, depth = rng.uniform(0.04, 0.07), rng.uniform(0.08, 0.12)
    frame = kit.box("window frame", [0.0, h / 2, 0.0], [w, h, depth])
    kit.cut(frame, kit.box("opening", [0.0, h / 2, 0.0], [w - 2 * f, h - 2 * f, depth * 2]))
    parts = [frame]
    sw = (w - 2 * f) / sashes
    bar = f * 0.6
    grid = rng.random() < 0.4
    for k in range(sashes):
        x = -w / 2 + f + sw * (k + 0.5)
        sash = kit.box("sash", [x, h / 2, 0.0], [sw, h - 2 * f, depth * 0.5])
        kit.cut(sash, kit.box("pane", [x, h / 2, 0.0], [sw - 2 * bar, h - 2 * f - 2 * bar, depth]))
        parts.append(sash)
        parts.append(kit.box("glass", [x, h / 2, 0.0], [sw - 2 * bar, h - 2 * f - 2 * bar, 0.006]))
        if grid:
            gw, gh = sw - 2 * bar, h - 2 * f - 2 * bar
            nx, ny = int(rng.integers(1, 3)), int(rng.integers(1, 4))
            muntin = kit.box("muntin", [x - gw / 2 + gw / (nx + 1), h / 2, 0.0], [0.012, gh, 0.02], apply=True)
            parts.append(kit.array_line(muntin, nx, [gw / (nx + 1), 0.0, 0.0]))
            rail = kit.box("muntin", [x, f + bar + gh / (ny + 1), 0.0], [gw, 0.012, 0.02], apply=True)
            parts.append(kit.array_line(rail, ny, [0.0, gh / (ny + 1), 0.0]))
    parts.append(kit.box("window sill", [0.0, -0.02, depth * 0.3], [w + 0.08, 0.04, depth * 1.6], bevel=0.1))
    if rng.random() < 0.3:
        # A fanlight: a half ring (disc minus its lower half minus an inner disc) holding a half-disc of glass.
        top = kit.cylinder("arched head", [0.0, h, 0.0], w / 2, depth, axis=[0.0, 0.0, 1.0])
        kit.cut(top, kit.box("lower half", [0.0, h - w / 4, 0.0], [w * 1.1, w / 2, depth * 2]))
        kit.cut(top, kit.cylinder("inner", [0.0, h, 0.0], w / 2 - f, depth * 2, axis=[0.0, 0.0, 1.0]))
        fan = kit.cylinder("fanlight glass", [0.0, h, 0.0], w / 2 - f, 0.006, axis=[0.0, 0.0, 1.0])
        kit.cut(fan, kit.box("lower half", [0.0, h - w / 4, 0.0], [w * 1.1, w / 2, depth * 2]))
        parts += [top, fan]
    return NAME, parts
