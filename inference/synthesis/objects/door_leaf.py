"""Frame-and-panel door building blocks shared by the glazed (lite) and louvered doors: a door frame (jambs, head,
optional casing and threshold), a stile-and-rail leaf whose rails leave openings, infills for those openings
(raised panels) and the fitted handle and hinges. Leaves stand on y = ``GAP`` in the plane z = 0, front +z."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import hardware, kit

GAP = 0.01


@dataclass(frozen=True)
class Opening:
    """A rectangle between stiles and rails: centre (x, y), width and height."""

    x: float
    y: float
    w: float
    h: float


def frame(rng: np.random.Generator, w: float, h: float, depth: float, x: float = 0.0) -> list[PartCalls]:
    """Two jambs and a head around an opening ``w`` x ``h`` centred on ``x`` (bottom at y = 0), with optional
    casing and sill."""
    j = rng.uniform(0.03, 0.06)
    parts = [kit.box("jamb", [x + s * (w / 2 + j / 2), (h + j) / 2, 0.0], [j, h + j, depth]) for s in (-1, 1)]
    parts.append(kit.box("head", [x, h + j / 2, 0.0], [w, j, depth]))
    if rng.random() < 0.6:
        c, ct = rng.uniform(0.06, 0.1), rng.uniform(0.01, 0.02)
        z = depth / 2 + ct / 2
        parts += [kit.box("casing", [x + s * (w / 2 + j + c / 2 - 0.01), (h + j + c) / 2, z], [c, h + j + c, ct])
                  for s in (-1, 1)]
        parts.append(kit.box("casing", [x, h + j + c / 2, z], [w + 2 * j - 0.02, c, ct],
                             bevel=rng.uniform(0.0, 0.2)))
    if rng.random() < 0.4:
        parts.append(kit.box("threshold", [x, 0.008, 0.0], [w + 2 * j, 0.016, depth * 1.2], bevel=0.2))
    return parts


def rails_for(rng: np.random.Generator, h: float, lock: bool, extra: int = 0) -> list[tuple[float, float]]:
    """Rail (centre y, height) pairs from the bottom rail to the top rail, with an optional lock rail at about
    hand height and ``extra`` evenly spaced intermediate rails."""
    bottom, top = rng.uniform(0.15, 0.25), rng.uniform(0.09, 0.14)
    rails = [(bottom / 2, bottom)]
    if lock:
        lh = rng.uniform(0.12, 0.2)
        rails.append((h * rng.uniform(0.4, 0.5), lh))
    if extra:
        rh = rng.uniform(0.05, 0.09)
        y0 = rails[-1][0] + rails[-1][1] / 2
        y1 = h - top
        pitch = (y1 - y0) / (extra + 1)
        rails += [(y0 + pitch * (k + 1), rh) for k in range(extra)]
    rails.append((h - top / 2, top))
    return rails


def leaf(rng: np.random.Generator, x: float, w: float, h: float, t: float, rails: Sequence[tuple[float, float]],
         stile: float | None = None) -> tuple[list[PartCalls], list[Opening]]:
    """Two stiles and the ``rails`` of a leaf centred on ``x`` (bottom at y = GAP), and the openings between."""
    sw = stile if stile is not None else min(rng.uniform(0.09, 0.14), w * 0.2)
    parts = [kit.box("stile", [x + s * (w / 2 - sw / 2), GAP + h / 2, 0.0], [sw, h, t]) for s in (-1, 1)]
    inner = w - 2 * sw
    parts += [kit.box("rail", [x, GAP + y, 0.0], [inner, rh, t]) for y, rh in rails]
    openings = []
    for (y0, h0), (y1, h1) in zip(rails[:-1], rails[1:], strict=True):
        lo, hi = y0 + h0 / 2, y1 - h1 / 2
        openings.append(Opening(x, GAP + (lo + hi) / 2, inner, hi - lo))
    return parts, openings


def panel(rng: np.random.Generator, o: Opening, t: float) -> list[PartCalls]:
    """A flat or raised panel filling an opening (its edges let into the stiles and rails)."""
    parts = [kit.box("panel", [o.x, o.y, 0.0], [o.w + 0.01, o.h + 0.01, t * 0.45])]
    if rng.random() < 0.6:
        m = min(o.w, o.h) * rng.uniform(0.12, 0.2)
        parts.append(kit.box("raised field", [o.x, o.y, t * 0.25], [o.w - 2 * m, o.h - 2 * m, t * 0.15],
                             bevel=rng.uniform(0.1, 0.3)))
    return parts


def fittings(rng: np.random.Generator, x: float, w: float, h: float, t: float, hinge_side: float,
             kinds: Sequence[str] = ("lever", "knob")) -> list[PartCalls]:
    """A handle of one of ``kinds`` (lever, knob, pull) near the free edge of a leaf (``hinge_side`` -1: hinges on
    its left) and 2-3 hinges."""
    kind = kinds[rng.integers(len(kinds))]
    free = x - hinge_side * (w / 2 - min(0.065, w * 0.2))
    at = [free, GAP + rng.uniform(0.9, 1.05) * min(1.0, h / 2.0), t / 2]
    if kind == "lever":
        parts = hardware.lever(rng, at, side=hinge_side)
    elif kind == "knob":
        parts = hardware.knob(rng, at)
    else:
        length = rng.uniform(0.2, 0.4) * min(1.0, h / 2.0)
        parts = hardware.bar_pull(rng, at, length, vertical=True)
    n = int(rng.integers(2, 4))
    hh = rng.uniform(0.08, 0.1)
    hinge_x = x + hinge_side * w / 2
    for k in range(n):
        y = GAP + 0.2 + k * (h - 0.4) / (n - 1)
        parts.append(hardware.hinge_barrel(rng, [hinge_x, y, 0.0], hh))
    return parts
