"""Cocktail (coffee) tables: a low, wide rectangular, oval or round top on four tapered polygon legs with
stretchers, on legs with an apron and a lower shelf, between two waterfall side panels, on three or four
splayed legs, on a drum, or on a box with a row of drawers."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import casework, kit

NAME = "cocktail table"
PAPER_NAME = "TableCocktail"


def top(rng: np.random.Generator, shape: str, w: float, d: float, h: float, t: float) -> PartCalls:
    if shape == "round":
        return kit.cylinder("table top", [0.0, h - t / 2, 0.0], w / 2, t)
    if shape == "oval":
        return kit.panel("table top", kit.rounded_outline([0.0, h, 0.0], w, d, kit.dim(rng, 0.3, 0.8, 0.1)), t)
    return kit.box("table top", [0.0, h - t / 2, 0.0], [w, t, d], bevel=kit.dim(rng, 0.0, 0.2, 0.05))


def stretchered(rng: np.random.Generator, w: float, d: float, h: float) -> list[PartCalls]:
    """Four polygon legs thickening upwards, joined by a ring of four stretchers low down."""
    inset, r = kit.dim(rng, 0.05, 0.12), kit.dim(rng, 0.01, 0.02, 0.005)
    sides = int(rng.integers(4, 9))
    parts = casework.legs(w, d, h, inset, r, "polygon", sides, taper=kit.dim(rng, 0.4, 0.7, 0.05),
                          splay=kit.dim(rng, 0.0, 0.03))
    y, sr = kit.dim(rng, 0.08, 0.2), kit.dim(rng, 0.006, 0.012, 0.002)
    x, z = w / 2 - inset, d / 2 - inset
    for sz in (-1, 1):
        parts.append(kit.cylinder("stretcher", [0.0, y, sz * z], sr, 2 * x, axis=[1.0, 0.0, 0.0]))
    for sx in (-1, 1):
        parts.append(kit.cylinder("stretcher", [sx * x, y, 0.0], sr, 2 * z, axis=[0.0, 0.0, 1.0]))
    return parts


def with_shelf(rng: np.random.Generator, w: float, d: float, h: float) -> list[PartCalls]:
    """Square legs under an apron, with a lower shelf board notched between them."""
    inset, r = kit.dim(rng, 0.02, 0.06), kit.dim(rng, 0.015, 0.025, 0.005)
    parts = casework.legs(w, d, h, inset + r, r, "square")
    ah, x, z = kit.dim(rng, 0.05, 0.1), w / 2 - inset - r, d / 2 - inset - r
    parts += [kit.box("apron", [0.0, h - ah / 2, sz * z], [2 * x, ah, 0.02]) for sz in (-1, 1)]
    parts += [kit.box("apron", [sx * x, h - ah / 2, 0.0], [0.02, ah, 2 * z - 0.02]) for sx in (-1, 1)]
    y = kit.dim(rng, 0.08, 0.15)
    parts.append(kit.box("shelf", [0.0, y, 0.0], [2 * x - 2 * r, 0.02, 2 * z + 2 * r]))
    return parts


def waterfall(rng: np.random.Generator, w: float, d: float, h: float, t: float) -> list[PartCalls]:
    """Two side panels as thick as the top, from the floor to it, with an optional shelf between them."""
    parts = [kit.box("side panel", [sx * (w / 2 - t / 2), (h - t) / 2, 0.0], [t, h - t, d]) for sx in (-1, 1)]
    if rng.random() < 0.6:
        parts.append(kit.box("shelf", [0.0, kit.dim(rng, 0.1, 0.18), 0.0], [w - 2 * t, t, d * 0.9]))
    return parts


def splayed(rng: np.random.Generator, w: float, d: float, h: float) -> list[PartCalls]:
    """Three or four round legs under a round or oval top, their feet splayed outwards."""
    n = int(rng.integers(3, 5))
    r, splay = kit.dim(rng, 0.012, 0.022, 0.002), kit.dim(rng, 0.04, 0.1)
    parts = []
    for k in range(n):
        a = np.pi / 2 + 2 * np.pi * k / n + (np.pi / 4 if n == 4 else 0.0)
        u = np.array([np.cos(a), 0.0, np.sin(a)])
        tip = u * [w / 2 * 0.65, 0.0, d / 2 * 0.65] + [0.0, h, 0.0]
        parts.append(kit.rod("leg", [tip + u * splay - [0.0, h, 0.0], tip], r, radii=[0.6, 1.0]))
    return parts


def drum(rng: np.random.Generator, w: float, h: float, t: float) -> list[PartCalls]:
    """A round drum base (or a cone-like spun base) under a round top."""
    r = round(w * kit.dim(rng, 0.3, 0.45, 0.05), 2)
    if rng.random() < 0.5:
        return [kit.cylinder("base", [0.0, (h - t) / 2, 0.0], r, h - t)]
    return [kit.rod("base", [[0.0, 0.0, 0.0], [0.0, h - t, 0.0]], r, radii=[1.0, kit.dim(rng, 0.3, 0.6, 0.1)])]


def drawer_box(rng: np.random.Generator, w: float, d: float, h: float, t: float) -> list[PartCalls]:
    """A low cabinet body on a plinth with a row of one to three drawers on its front."""
    plinth, bt = kit.dim(rng, 0.03, 0.08), kit.dim(rng, 0.015, 0.025, 0.005)
    bw, bd = w - 0.06, d - 0.06
    parts = [kit.box("plinth", [0.0, plinth / 2, 0.0], [bw - 0.06, plinth, bd - 0.06]),
             kit.box("cabinet body", [0.0, plinth + (h - t - plinth) / 2, 0.0], [bw, h - t - plinth, bd - 0.04])]
    n = int(rng.integers(1, 4))
    dw = (bw - 2 * bt) / n
    style = casework.HANDLES[rng.integers(len(casework.HANDLES))]
    for k in range(n):
        x = -bw / 2 + bt + dw * (k + 0.5)
        parts += casework.drawers(x, plinth + bt, dw, h - t - plinth - 2 * bt, 1, bd / 2, style)
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    base = ("stretchers", "shelf", "waterfall", "splayed", "drum", "drawers")[rng.integers(6)]
    shape = {"splayed": ("round", "oval"), "drum": ("round",)}.get(base, ("rect", "rect", "oval"))
    shape = shape[rng.integers(len(shape))] if base not in ("waterfall", "shelf", "drawers") else "rect"
    w = kit.dim(rng, 0.8, 1.4) if shape != "round" else kit.dim(rng, 0.6, 1.0)
    d = w if shape == "round" else kit.dim(rng, 0.5, 0.75)
    h, t = kit.dim(rng, 0.35, 0.48), kit.dim(rng, 0.02, 0.05)
    if base == "stretchers":
        parts = stretchered(rng, w, d, h - t)
    elif base == "shelf":
        parts = with_shelf(rng, w, d, h - t)
    elif base == "waterfall":
        parts = waterfall(rng, w, d, h, t)
    elif base == "splayed":
        parts = splayed(rng, w, d, h - t)
    elif base == "drum":
        parts = drum(rng, w, h, t)
    else:
        parts = drawer_box(rng, w, d, h, t)
    parts.append(top(rng, shape, w, d, h, t))
    return NAME, parts
