"""Large shelves: a tall open frame of 1-3 bays, square or round uprights (rows of posts as arrays), 3-6 levels
of boards on front and back beams or of wire shelves (bars as arrays), optional X-bracing at the ends or the
back, and feet or casters under the posts."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import casework, kit

NAME = "large shelf"
PAPER_NAME = "LargeShelf"


def brace(a: np.ndarray, b: np.ndarray, c: np.ndarray, e: np.ndarray, r: float) -> list[PartCalls]:
    """An X of two rods: from ``a`` to ``b`` and from ``c`` to ``e``."""
    return [kit.rod("brace", [a, b], r), kit.rod("brace", [c, e], r)]


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    bays, levels = int(rng.integers(1, 4)), int(rng.integers(3, 7))
    bw, d, h = kit.dim(rng, 0.6, 1.0), kit.dim(rng, 0.35, 0.6), kit.dim(rng, 1.5, 2.2)
    w = bays * bw
    section = ("square", "circle")[rng.integers(2)]
    r = kit.dim(rng, 0.015, 0.025, 0.005)
    base = ("feet", "casters", "floor")[rng.integers(3)]
    lift = {"feet": 0.01, "casters": kit.dim(rng, 0.08, 0.12), "floor": 0.0}[base]
    parts: list[PartCalls] = []
    x0, z = -w / 2 + r, d / 2 - r
    for sz in (-1, 1):
        post = kit.rod("upright", [[x0, lift, sz * z], [x0, h, sz * z]], r, section)
        parts.append(casework.repeat(post, bays + 1, [(w - 2 * r) / bays, 0.0, 0.0]))
        if base == "feet":
            foot = kit.box("foot", [x0, 0.005, sz * z], [4 * r, 0.01, 4 * r], apply=True)
            parts.append(casework.repeat(foot, bays + 1, [(w - 2 * r) / bays, 0.0, 0.0]))
        elif base == "casters":
            wheel = lift / 2 - 0.005
            fork = kit.rod("caster fork", [[x0, wheel, sz * z], [x0, lift, sz * z]], r * 0.6)
            parts.append(casework.repeat(fork, bays + 1, [(w - 2 * r) / bays, 0.0, 0.0]))
            tyre = kit.cylinder("caster wheel", [x0, wheel, sz * z], wheel, 0.02, axis=[1.0, 0.0, 0.0], apply=True)
            parts.append(casework.repeat(tyre, bays + 1, [(w - 2 * r) / bays, 0.0, 0.0]))
    bottom = lift + kit.dim(rng, 0.08, 0.2)
    pitch = round((h - bottom - 0.02) / (levels - 1), 3)
    inner_w = (w - 2 * r) / bays - 2 * r
    rise = [0.0, pitch, 0.0]
    if rng.random() < 0.35:  # wire shelves: bars from front to back over the whole width, on front and back rails
        for sz in (-1, 1):
            rail = kit.rod("rail", [[x0, bottom - 0.008, sz * (z - r)], [-x0, bottom - 0.008, sz * (z - r)]], 0.006)
            parts.append(kit.array_line(rail, levels, rise))
        bars = int(rng.integers(8, 16)) * bays
        for k in range(levels):
            bar = kit.rod("wire shelf", [[x0 + r, bottom + k * pitch, -z], [x0 + r, bottom + k * pitch, z]], 0.004)
            parts.append(kit.array_line(bar, bars, [(w - 4 * r) / (bars - 1), 0.0, 0.0]))
    else:  # boards on a front and a back beam at every level
        beam_h = kit.dim(rng, 0.03, 0.06)
        for sz in (-1, 1):
            beam = kit.box("beam", [0.0, bottom - beam_h / 2, sz * z], [w - 2 * r, beam_h, 0.01], apply=True)
            parts.append(kit.array_line(beam, levels, rise))
        for k in range(levels):
            board = kit.box("shelf", [x0 + (w - 2 * r) / bays / 2, bottom + k * pitch + 0.01, 0.0],
                            [inner_w, 0.02, 2 * z], apply=True)
            parts.append(casework.repeat(board, bays, [(w - 2 * r) / bays, 0.0, 0.0]))
    where = ("none", "ends", "back", "both")[rng.integers(4)]
    low, high = lift + 0.05, h - 0.05
    br = 0.005
    if where in ("ends", "both"):
        for x in (x0, -x0):
            parts += brace(np.array([x, low, -z]), np.array([x, high, z]), np.array([x, low, z]),
                           np.array([x, high, -z]), br)
    if where in ("back", "both"):
        for k in range(bays):
            xa, xb = x0 + k * (w - 2 * r) / bays, x0 + (k + 1) * (w - 2 * r) / bays
            parts += brace(np.array([xa, low, -z]), np.array([xb, high, -z]), np.array([xb, low, -z]),
                           np.array([xa, high, -z]), br)
    return NAME, parts
