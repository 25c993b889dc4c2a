"""Bathtubs: a tub shell (an oval or a rounded box with its basin cut out by a boolean difference) built in
behind an apron, standing on four claw feet, on an oval plinth, on the floor, or on four legs; a deck-mounted
or floor-standing faucet with two handles, a drain, and an optional glass shower screen."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "bathtub"
PAPER_NAME = "Bathtub"


def oval_tub(length: float, width: float, y0: float, rim: float, wall: float) -> PartCalls:
    """An elliptical shell from ``y0`` up to ``rim``: the outer cylinder minus a half ellipsoid basin."""
    tub = kit.oval_cylinder("tub", [0.0, (y0 + rim) / 2, 0.0], length / 2, width / 2, rim - y0)
    depth = rim - y0 - wall
    return kit.cut(tub, kit.sphere("basin", [0.0, rim + 0.02, 0.0],
                                   [length / 2 - wall, width / 2 - wall, depth + 0.02]))


def box_tub(rng: np.random.Generator, length: float, width: float, y0: float, rim: float,
            wall: float) -> PartCalls:
    """A rounded box shell: a bevelled box minus a bevelled basin box reaching down to ``wall`` above its floor."""
    tub = kit.box("tub", [0.0, (y0 + rim) / 2, 0.0], [length, rim - y0, width], bevel=kit.dim(rng, 0.0, 0.05, 0.01))
    depth = rim - y0 - wall
    return kit.cut(tub, kit.box("basin", [0.0, rim, 0.0], [length - 2 * wall, 2 * depth, width - 2 * wall],
                                bevel=kit.dim(rng, 0.2, 0.5, 0.1)))


def faucet(rng: np.random.Generator, length: float, width: float, rim: float, wall: float, oval: bool,
           floor_standing: bool) -> list[PartCalls]:
    """A spout bent over the basin at the -x end, on a column from the floor against the tub's end (handles on
    the column) or mounted on the rim (handles on the rim to either side)."""
    r, reach = kit.dim(rng, 0.01, 0.018, 0.002), kit.dim(rng, 0.1, 0.18)
    top = rim + kit.dim(rng, 0.12, 0.25)

    def rim_x(z: float) -> float:  # the middle of the end rim at depth z
        end = length / 2 * np.sqrt(1 - (z / (width / 2)) ** 2) if oval else length / 2
        return -end + wall / 2

    if floor_standing:
        x = -length / 2 - r + 0.005  # standing against the tub's end
        reach += r + wall
        handles = [kit.cylinder("handle", [x, top - 0.1, sz * (r + 0.02)], 0.015, 0.04, axis=[0.0, 0.0, 1.0])
                   for sz in (-1, 1)]
    else:
        x = rim_x(0.0)
        handles = [kit.cylinder("handle", [rim_x(sz * 0.09), rim + 0.01, sz * 0.09], 0.02, 0.06) for sz in (-1, 1)]
    foot = 0.0 if floor_standing else rim - 0.02
    spout = kit.rod("faucet", [[x, foot, 0.0], [x, top, 0.0], [x + reach, top, 0.0], [x + reach, top - 0.05, 0.0]],
                    r)
    return [spout] + handles


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("built-in", "clawfoot", "plinth", "freestanding", "legs")[rng.integers(5)]
    length, width = kit.dim(rng, 1.5, 1.8), kit.dim(rng, 0.7, 0.85)
    rim, wall = kit.dim(rng, 0.5, 0.62), kit.dim(rng, 0.04, 0.08)
    y0 = {"clawfoot": kit.dim(rng, 0.1, 0.18), "plinth": kit.dim(rng, 0.06, 0.12), "legs": kit.dim(rng, 0.1, 0.2)
          }.get(style, 0.0)
    oval = style in ("clawfoot", "plinth") or (style == "freestanding" and rng.random() < 0.7)
    parts = [oval_tub(length, width, y0, rim, wall) if oval else box_tub(rng, length, width, y0, rim, wall)]
    if style == "built-in":
        parts.append(kit.box("apron", [0.0, rim / 2, width / 2 + 0.015], [length, rim, 0.03]))
    elif style == "clawfoot":
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (length / 2 - 0.25), sz * (width / 2 - 0.15)
                parts.append(kit.rod("foot", [[x + sx * 0.03, 0.0, z + sz * 0.02], [x, y0 + 0.02, z]], 0.03,
                                     radii=[1.3, 0.7]))
    elif style == "plinth":
        scale = kit.dim(rng, 0.6, 0.8, 0.05)
        parts.append(kit.oval_cylinder("plinth", [0.0, y0 / 2 + 0.01, 0.0], length / 2 * scale, width / 2 * scale,
                                       y0 + 0.02))
    elif style == "legs":
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (length / 2 - 0.08), sz * (width / 2 - 0.08)
                parts.append(kit.rod("leg", [[x, 0.0, z], [x, y0 + 0.02, z]], kit.dim(rng, 0.02, 0.03, 0.005)))
    if rng.random() < 0.8:
        parts += faucet(rng, length, width, rim, wall, oval,
                        floor_standing=style in ("clawfoot", "freestanding", "plinth") and rng.random() < 0.5)
    if rng.random() < 0.5:
        parts.append(kit.cylinder("drain", [0.0 if oval else length / 4, y0 + wall, 0.0], 0.03, 0.01))
    if style == "built-in" and rng.random() < 0.5:
        sw, sh = kit.dim(rng, 0.6, 0.9), kit.dim(rng, 1.2, 1.5)
        parts.append(kit.box("glass panel", [-length / 2 + sw / 2 + 0.05, rim + sh / 2, width / 2 - wall / 2],
                             [sw, sh, 0.01]))
    return NAME, parts
