"""Bar chairs: a high round, square or rounded seat on three or four (splayed) legs, a pedestal column on a
round base, or a sled frame; a footrest ring, rails or bar (or none); no back (a stool), a hoop, or posts
holding a backrest."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "bar chair"
PAPER_NAME = "BarChair"


def leg_frame(rng: np.random.Generator, w: float, d: float, h: float, round_seat: bool) -> list[PartCalls]:
    """Three or four legs under the seat and a footrest joining them (a ring, rails, a front bar or none)."""
    n = int(rng.integers(3, 5)) if round_seat else 4
    inset, splay = kit.dim(rng, 0.03, 0.06), kit.dim(rng, 0.0, 0.1)
    r = kit.dim(rng, 0.012, 0.022, 0.002)
    section, sides = ("circle", "square", "polygon")[rng.integers(3)], int(rng.integers(5, 9))
    taper = kit.dim(rng, 0.6, 1.0, 0.05) if rng.random() < 0.5 else 1.0
    if round_seat:
        phase = np.pi / 4 if n == 4 else np.pi / 2
        dirs = [np.array([np.cos(a), 0.0, np.sin(a)]) for a in phase + 2 * np.pi * np.arange(n) / n]
        tops = [u * (w / 2 - inset) + [0.0, h, 0.0] for u in dirs]
    else:
        dirs = [np.array([sx, 0.0, sz]) / np.sqrt(2) for sx, sz in ((1, 1), (-1, 1), (-1, -1), (1, -1))]
        tops = [np.array([np.sign(u[0]) * (w / 2 - inset), h, np.sign(u[2]) * (d / 2 - inset)]) for u in dirs]
    feet = [t + u * splay - [0.0, h, 0.0] for t, u in zip(tops, dirs, strict=True)]
    parts = [kit.rod("leg", [f, t], r, section, radii=[taper, 1.0], sides=sides) for f, t in zip(feet, tops,
                                                                                             strict=True)]
    style = ("ring", "rails", "bar", "none")[rng.integers(4)]
    if style == "none":
        return parts
    y = kit.dim(rng, 0.22, 0.34) * h / 0.7
    at = [f + (t - f) * y / h for f, t in zip(feet, tops, strict=True)]  # leg axes at footrest height
    tube = kit.dim(rng, 0.008, 0.014, 0.002)
    if style == "ring":
        radius = float(np.mean([np.hypot(p[0], p[2]) for p in at]))
        return parts + [kit.ring("footrest", [0.0, y, 0.0], round(radius, 3), tube)]
    if style == "bar":  # one bar across the front pair of legs
        front = sorted(range(n), key=lambda i: -at[i][2])[:2]
        return parts + [kit.rod("footrest", [at[front[0]], at[front[1]]], tube)]
    return parts + [kit.rod("footrest", [at[i], at[(i + 1) % n]], tube) for i in range(n)]


def pedestal(rng: np.random.Generator, h: float) -> list[PartCalls]:
    """A round (or cone) base, a gas-lift column, a seat plate and an optional footrest ring on spokes."""
    base_r, base_t = kit.dim(rng, 0.18, 0.25), kit.dim(rng, 0.02, 0.04)
    col_r = kit.dim(rng, 0.025, 0.04, 0.005)
    parts = [kit.cylinder("base", [0.0, base_t / 2, 0.0], base_r, base_t),
             kit.cylinder("column", [0.0, (base_t + h - 0.02) / 2, 0.0], col_r, h - 0.02 - base_t),
             kit.cylinder("seat plate", [0.0, h - 0.01, 0.0], kit.dim(rng, 0.08, 0.12), 0.02)]
    if rng.random() < 0.6:
        y, ring_r, tube = kit.dim(rng, 0.22, 0.32), kit.dim(rng, 0.14, 0.2), kit.dim(rng, 0.008, 0.012, 0.002)
        parts.append(kit.ring("footrest", [0.0, y, 0.0], ring_r, tube))
        spokes = int(rng.integers(2, 5))
        for k in range(spokes):
            a = np.pi / 2 + 2 * np.pi * k / spokes
            u = np.array([np.cos(a), 0.0, np.sin(a)])
            parts.append(kit.rod("footrest support", [u * col_r + [0.0, y, 0.0], u * ring_r + [0.0, y, 0.0]],
                                 tube * 0.8))
    return parts


def sled(rng: np.random.Generator, w: float, d: float, h: float) -> list[PartCalls]:
    """Two trapezoid side frames of bent tube and a footrest bar across their fronts."""
    r, flare = kit.dim(rng, 0.01, 0.016, 0.002), kit.dim(rng, 0.04, 0.1)
    y = kit.dim(rng, 0.22, 0.3)
    parts = []
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.02)
        parts.append(kit.rod("leg", [[x, h, -d / 2 + 0.03], [x, r, -d / 2 - flare], [x, r, d / 2 + flare],
                                     [x, h, d / 2 - 0.03]], r))
    z = d / 2 + flare - (flare + 0.03) * (y - r) / (h - r)
    parts.append(kit.rod("footrest", [[-(w / 2 - 0.02), y, z], [w / 2 - 0.02, y, z]], r))
    return parts


def seat(rng: np.random.Generator, shape: str, w: float, d: float, h: float, t: float,
         roundness: float) -> PartCalls:
    if shape == "round":
        return kit.cylinder("seat", [0.0, h + t / 2, 0.0], w / 2, t)
    if shape == "square":
        return kit.box("seat", [0.0, h + t / 2, 0.0], [w, t, d], bevel=kit.dim(rng, 0.05, 0.3, 0.05))
    return kit.panel("seat", kit.rounded_outline([0.0, h + t, 0.0], w, d, roundness), t)


def rear(w: float, d: float, p: float | None, x: float) -> float:
    """The seat's rear edge at ``x``: a rectangle (``p`` None) or a superellipse of exponent ``p`` (2: a circle),
    as ``kit.rounded_outline`` draws it."""
    if p is None:
        return -d / 2
    return -d / 2 * (1 - min(abs(2 * x / w), 1.0) ** p) ** (1 / p)


def back(rng: np.random.Generator, w: float, d: float, y0: float, p: float | None) -> list[PartCalls]:
    """A bent tube hoop, or two posts with a backrest board (or a padded one), just inside the seat's rear edge."""
    bh, tilt = kit.dim(rng, 0.2, 0.4), kit.dim(rng, 0.0, 0.08)
    r = kit.dim(rng, 0.01, 0.016, 0.002)
    x = w / 2 - 0.05 if p is None else round(w / 2 * 0.55, 3)
    z = round(rear(w, d, p, x) + 0.03, 3)
    if rng.random() < 0.4:
        return [kit.rod("backrest", [[-x, y0, z], [-x, y0 + bh * 0.75, z - tilt * 0.75], [0.0, y0 + bh, z - tilt],
                                     [x, y0 + bh * 0.75, z - tilt * 0.75], [x, y0, z]], r, smooth=True)]
    parts = [kit.rod("back post", [[sx * x, y0, z], [sx * x, y0 + bh, z - tilt]], r) for sx in (-1, 1)]
    rest_h = kit.dim(rng, 0.06, 0.16)
    parts.append(kit.box("backrest", [0.0, y0 + bh - rest_h / 2, z - tilt - 0.01], [2 * x + 0.04, rest_h, 0.03],
                         bevel=kit.dim(rng, 0.0, 0.3, 0.1)))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    shape = ("round", "square", "rounded")[rng.integers(3)]
    w = kit.dim(rng, 0.34, 0.46)
    d = w if shape == "round" else kit.dim(rng, 0.32, 0.42)
    h, t = kit.dim(rng, 0.6, 0.8), kit.dim(rng, 0.03, 0.07)
    roundness = kit.dim(rng, 0.4, 0.9, 0.1)
    p = {"round": 2.0, "rounded": 1 + 3 * roundness}.get(shape)  # the outline's superellipse exponent
    k = 1.0 if p is None else round(2 ** (-1 / p), 2)  # how far out along the diagonal the outline reaches
    base = ("legs", "pedestal", "sled")[rng.choice(3, p=[0.55, 0.3, 0.15])]
    if base == "legs":
        parts = leg_frame(rng, w * k if shape == "rounded" else w, d * k if shape == "rounded" else d, h,
                          shape == "round")
    elif base == "pedestal":
        parts = pedestal(rng, h)
    else:
        parts = sled(rng, w * k, d * k, h)
    parts.append(seat(rng, shape, w, d, h, t, roundness))
    if rng.random() < 0.6:
        parts += back(rng, w, d, h + t, p)
    return NAME, parts
