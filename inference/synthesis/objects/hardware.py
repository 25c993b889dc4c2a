"""Door and cabinet hardware: levers and knobs on roses or backplates (with keyholes, thumb turns), bar, arch
and ring pulls, butt hinges (knuckle arrays, screw arrays, open at an angle) and barrel bolts. The mounting
pieces (``lever``, ``knob``, ``bar_pull``, ``hinge``) are the ones the doors and appliances fit.

Mounting frame: the face a piece is fixed to is the plane z = ``at[2]``, the piece stands out towards +z."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit
from inference.synthesis.sampling import axis_angle

NAME = "hardware"
PAPER_NAME = "Hardware"
Z = np.array([0.0, 0.0, 1.0])
X = np.array([1.0, 0.0, 0.0])


def rose(centre: Sequence[float], radius: float, thickness: float, label: str = "rose") -> PartCalls:
    """A round plate on the face, ``thickness`` proud of it."""
    c = np.asarray(centre, dtype=float)
    return kit.cylinder(label, c + Z * thickness / 2, radius, thickness, axis=Z)


def lever(rng: np.random.Generator, at: Sequence[float], side: float = -1.0, plate: bool = False) -> list[PartCalls]:
    """A lever handle on a rose (or on ``plate``: a face already there), pointing along ``side`` * x."""
    at = np.asarray(at, dtype=float)
    parts = []
    t = rng.uniform(0.006, 0.012)
    if not plate:
        parts.append(rose(at, rng.uniform(0.022, 0.035), t))
    neck, length = rng.uniform(0.04, 0.07), rng.uniform(0.09, 0.14)
    r = rng.uniform(0.007, 0.011)
    root = at + Z * t
    pts = [root, root + Z * neck, root + Z * neck + X * side * length]
    if rng.random() < 0.5:  # the end returns towards the door
        pts.append(pts[-1] - Z * neck * 0.4 + X * side * 0.01)
    square = rng.random() < 0.35
    parts.append(kit.rod("lever", pts, r, section_kind="square" if square else "circle", smooth=rng.random() < 0.6,
                         radii=[1.0] + [rng.uniform(0.8, 1.2)] * (len(pts) - 1)))
    return parts


def knob(rng: np.random.Generator, at: Sequence[float], plate: bool = False) -> list[PartCalls]:
    """A turned knob (neck flaring into a mushroom, ball or disc head) on a rose (or on a ``plate``)."""
    at = np.asarray(at, dtype=float)
    parts = []
    t = rng.uniform(0.006, 0.012)
    if not plate:
        parts.append(rose(at, rng.uniform(0.025, 0.035), t))
    neck_r, head_r = rng.uniform(0.008, 0.012), rng.uniform(0.02, 0.032)
    neck, head = rng.uniform(0.02, 0.04), rng.uniform(0.02, 0.035)
    style = ("mushroom", "ball", "disc")[rng.integers(3)]
    if style == "mushroom":
        outline = [[neck_r, 0.0], [neck_r, neck], [head_r, neck + head * 0.5], [0.0, neck + head]]
        codes = [1, 1, 1, 1, 0, 0, 0, 0]
    elif style == "ball":
        outline = [[neck_r, 0.0], [neck_r * 0.8, neck], [head_r, neck + head], [0.0, neck + 2 * head]]
        codes = [1, 1, 1, 0, 0, 0, 0, 0]
    else:
        outline = [[neck_r, 0.0], [neck_r, neck], [head_r, neck], [head_r, neck + head * 0.6], [0.0, neck + head * 0.6]]
        codes = [1] * 10
    pts = np.array([[x, y, 0.0] for x, y in outline])
    parts.append(kit.revolve("knob", at + Z * t, pts, codes, 0.0, axis=Z))
    return parts


def bar_pull(rng: np.random.Generator, at: Sequence[float], length: float, vertical: bool,
             label: str = "handle") -> list[PartCalls]:
    """A bar on two posts standing off the face: round or square bar, overhanging its posts or not."""
    at = np.asarray(at, dtype=float)
    along = np.array([0.0, 1.0, 0.0]) if vertical else X
    standoff, post_r = rng.uniform(0.025, 0.045), rng.uniform(0.005, 0.009)
    span = length * rng.uniform(0.7, 1.0)
    parts = [kit.cylinder("post", at + s * along * span / 2 + Z * standoff / 2, post_r, standoff, axis=Z)
             for s in (-1, 1)]
    bar_r = post_r * rng.uniform(1.0, 1.6)
    centre = at + Z * (standoff + bar_r * 0.8)
    if rng.random() < 0.5:
        parts.append(kit.cylinder(label, centre, bar_r, length, axis=along))
    else:
        size = np.abs(along) * length + (1 - np.abs(along)) * 2 * bar_r
        parts.append(kit.box(label, centre, size, bevel=0.3))
    return parts


def hinge(rng: np.random.Generator, at: Sequence[float], height: float, angle: float = np.pi,
          screws: bool = True) -> list[PartCalls]:
    """A butt hinge with its knuckle axis vertical through ``at``: one leaf flat on the face (towards -x), the
    other opened by ``angle`` (pi: flat, towards +x), an array of knuckles, a pin and screw heads."""
    at = np.asarray(at, dtype=float)
    leaf_w, t = height * rng.uniform(0.3, 0.5), height * rng.uniform(0.03, 0.05)
    knuckle_r = t * rng.uniform(1.4, 2.0)
    axis = at + Z * knuckle_r
    out_dir = np.array([np.cos(np.pi - angle), 0.0, np.sin(np.pi - angle)])  # leaf two's direction from the axis
    normal2 = -np.cross([0.0, 1.0, 0.0], out_dir)  # its face normal (+z when flat)
    turn = axis_angle([0.0, 1.0, 0.0], angle - np.pi)  # local x onto out_dir
    centre2 = axis + out_dir * (leaf_w / 2 + knuckle_r * 0.5) - normal2 * (knuckle_r - t / 2)
    parts = [kit.box("leaf", axis + [-leaf_w / 2 - knuckle_r * 0.5, 0.0, -knuckle_r + t / 2], [leaf_w, height, t]),
             kit.box("leaf", centre2, [leaf_w, height, t], rotation=turn)]
    n = int(rng.choice([3, 5]))
    pitch = height / n
    knuckle = kit.cylinder("knuckle", axis - [0.0, height / 2 - pitch / 2, 0.0], knuckle_r, pitch * 0.96, apply=True)
    parts.append(kit.array_line(knuckle, n, [0.0, pitch, 0.0]))
    cap = knuckle_r * rng.uniform(0.3, 0.8)
    parts.append(kit.cylinder("pin", axis, knuckle_r * 0.5, height + 2 * cap))
    if rng.random() < 0.5:
        for s in (-1, 1):
            parts.append(kit.sphere("finial", axis + [0.0, s * (height / 2 + cap), 0.0], [knuckle_r * 0.9] * 3))
    if screws:
        rows = int(rng.integers(2, 4))
        gap = height * 0.7 / (rows - 1)
        for centre, normal in ((axis + [-leaf_w / 2 - knuckle_r * 0.5, 0.0, -knuckle_r + t], Z),
                               (centre2 + normal2 * t / 2, normal2)):
            screw = kit.cylinder("screw", centre - [0.0, height * 0.35, 0.0] + normal * t * 0.3, t * 1.6, t * 0.6,
                                 axis=normal, apply=True)
            parts.append(kit.array_line(screw, rows, [0.0, gap, 0.0]))
    return parts


def hinge_barrel(rng: np.random.Generator, at: Sequence[float], height: float) -> PartCalls:
    """The visible knuckles of a hinge mounted on an edge: an array of short vertical barrels centred on ``at``."""
    n = int(rng.choice([2, 3, 5]))
    pitch = height / n
    r = rng.uniform(0.006, 0.01)
    knuckle = kit.cylinder("hinge", np.asarray(at, dtype=float) - [0.0, height / 2 - pitch / 2, 0.0], r,
                           pitch * 0.92, apply=True)
    return kit.array_line(knuckle, n, [0.0, pitch, 0.0])


def _backplate(rng: np.random.Generator, w: float, h: float) -> tuple[PartCalls, float]:
    t = rng.uniform(0.006, 0.012)
    return kit.box("backplate", [0.0, h / 2, t / 2], [w, h, t], bevel=rng.uniform(0.05, 0.4)), t


def _keyhole(rng: np.random.Generator, centre: np.ndarray) -> list[PartCalls]:
    r = rng.uniform(0.007, 0.011)
    if rng.random() < 0.5:
        return [kit.cylinder("keyhole", centre + Z * 0.002, r, 0.004, axis=Z)]
    return [kit.cylinder("escutcheon", centre + Z * 0.003, r * 2.2, 0.006, axis=Z),
            kit.box("keyhole", centre + Z * 0.007, [r * 0.5, r * 1.6, 0.003])]


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("lever on rose", "lever on backplate", "knob on rose", "knob on backplate", "bar pull", "arch pull",
             "ring pull", "butt hinge", "barrel bolt")[rng.integers(9)]
    parts: list[PartCalls] = []
    if style in ("lever on rose", "knob on rose"):
        separate = rng.random() < 0.6  # a keyhole on its own escutcheon below the handle
        grip = np.array([0.0, 0.035 + (rng.uniform(0.07, 0.1) if separate else 0.0), 0.0])
        parts += lever(rng, grip) if style.startswith("lever") else knob(rng, grip)
        if separate:
            parts += _keyhole(rng, np.array([0.0, 0.025, 0.0]))
    elif style in ("lever on backplate", "knob on backplate"):
        w, h = rng.uniform(0.04, 0.065), rng.uniform(0.15, 0.28)
        plate, t = _backplate(rng, w, h)
        parts.append(plate)
        grip = np.array([0.0, h * rng.uniform(0.6, 0.75), t])
        parts += lever(rng, grip, plate=True) if style.startswith("lever") else knob(rng, grip, plate=True)
        if rng.random() < 0.7:
            parts += _keyhole(rng, np.array([0.0, h * 0.25, t]))
        if rng.random() < 0.3:
            parts.append(kit.box("thumb turn", [0.0, h * 0.9, t + 0.01], [0.012, 0.03, 0.02], bevel=0.3))
    elif style == "bar pull":
        length = rng.uniform(0.1, 0.4)
        vertical = rng.random() < 0.5
        parts += bar_pull(rng, [0.0, length / 2 if vertical else 0.02, 0.0], length, vertical, label="bar")
        if rng.random() < 0.4:  # on a backplate
            pw, ph = (0.04, length * 1.1) if vertical else (length * 1.1, 0.04)
            parts.append(kit.box("backplate", [0.0, length / 2 if vertical else 0.02, -0.002], [pw, ph, 0.004]))
    elif style == "arch pull":
        span, rise = rng.uniform(0.06, 0.16), rng.uniform(0.02, 0.04)
        r = rng.uniform(0.004, 0.008)
        y = rng.uniform(0.015, 0.03)
        parts.append(kit.arc_rod("pull", [-span / 2, y, 0.004], [0.0, y, rise], [span / 2, y, 0.004], r))
        for s in (-1, 1):
            parts.append(kit.box("foot", [s * span / 2, y, 0.002], [r * 4, r * 4, 0.004], bevel=0.3))
    elif style == "ring pull":
        r = rng.uniform(0.015, 0.03)
        boss_y = 2 * r + rng.uniform(0.01, 0.02)
        if rng.random() < 0.5:
            parts.append(rose([0.0, boss_y, 0.0], rng.uniform(0.02, 0.03), 0.006, label="backplate"))
        else:
            parts.append(kit.box("backplate", [0.0, boss_y, 0.003], [0.04, 0.06, 0.006], bevel=0.2))
        parts.append(kit.sphere("boss", [0.0, boss_y, 0.012], [0.009, 0.009, 0.008]))
        tube = rng.uniform(0.003, 0.006)
        parts.append(kit.ring("ring", [0.0, boss_y - r, 0.016], r, tube, axis=Z))
    elif style == "butt hinge":
        h = rng.uniform(0.07, 0.12)
        parts += hinge(rng, [0.0, h / 2 + 0.01, 0.0], h, angle=rng.choice([np.pi, rng.uniform(0.4, 0.9) * np.pi]),
                       screws=rng.random() < 0.7)
    else:
        w, h = rng.uniform(0.1, 0.2), rng.uniform(0.03, 0.05)
        plate, t = _backplate(rng, w, h)
        parts.append(plate)
        r = h * rng.uniform(0.15, 0.25)
        y = h / 2
        parts.append(kit.cylinder("bolt", [0.05 * w, y, t + r], r, w * 1.1, axis=X))
        n = int(rng.integers(2, 4))
        guide = kit.box("guide", [-w / 2 + w * 0.15, y, t + r], [w * 0.08, r * 3, r * 2.4], apply=True)
        parts.append(kit.array_line(guide, n, [w * 0.7 / (n - 1), 0.0, 0.0]))
        parts.append(kit.rod("knob", [[-w * 0.1, y, t + r], [-w * 0.1, y, t + r + 0.03]], r * 0.9))
        keeper_x = w / 2 + w * 0.15
        parts.append(kit.box("keeper", [keeper_x, y, t + r * 0.6], [w * 0.12, r * 4, r * 3.2]))
    return NAME, parts
