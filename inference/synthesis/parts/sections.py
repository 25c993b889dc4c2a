"""2D sections in data coordinates (XY, centred near the origin): sweep profiles and revolution outlines."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import L, N, call

SECTIONS = ("rectangle", "circle", "arc", "polygon", "bezier")
CLOSED = {"rectangle": True, "circle": True, "arc": False, "polygon": True, "bezier": True}


def arc_points(radius: float, span: float, start: float) -> np.ndarray:
    """Three points (start, middle, end) on a circle of ``radius`` about the origin in the XY plane."""
    a = start + np.array([0.0, span / 2, span])
    return np.stack([radius * np.cos(a), radius * np.sin(a), np.zeros(3)], axis=1)


def blob(rng: np.random.Generator, size: float, knots: int) -> np.ndarray:
    """A star-shaped closed outline: ``knots`` points at jittered angles and radii ``size * U(0.55, 1)``."""
    angles = (np.arange(knots) + rng.uniform(-0.25, 0.25, knots)) * 2 * np.pi / knots
    radii = size * rng.uniform(0.55, 1.0, knots)
    return np.stack([radii * np.cos(angles), radii * np.sin(angles), np.zeros(knots)], axis=1)


def profile(rng: np.random.Generator, kind: str, size: float, name: N) -> list:
    """Calls making a profile curve called ``name`` of the given kind, about ``size`` in radius."""
    if kind == "rectangle":
        w, h = size * rng.uniform(0.5, 2.0, 2)
        return [call("create_rectangle", name=name, width=L(w), length=L(h))]
    if kind == "circle":
        return [call("create_circle", name=name, radius=L(size), center="MEDIAN")]
    if kind == "polygon":
        return [call("create_polygon", name=name, sides=int(rng.integers(3, 9)), radius=L(size))]
    if kind == "arc":
        span = rng.uniform(np.pi / 3, 1.6 * np.pi)
        pts = arc_points(size, span, rng.uniform(0, 2 * np.pi))
        return [call("create_arc_by_3Dpoints", name=name, control_points=L(pts - pts.mean(axis=0)))]
    if kind == "bezier":
        knots = int(rng.integers(3, 7))
        return [call("create_curve", name=name, control_points=L(blob(rng, size, knots)),
                     handle_type=[0] * (2 * knots), closed=True, center="MEDIAN")]
    raise ValueError(f"profile(): unknown section kind {kind!r}; choose from {SECTIONS}")


OUTLINES = ("bottle", "vase", "bowl", "plate", "glass")


def outline(rng: np.random.Generator, kind: str) -> tuple[np.ndarray, list[int]]:
    """A revolution outline (X = radius >= 0, Y = height, from the axis at the bottom) and its handle types."""
    if kind == "bottle":
        rb, h = rng.uniform(0.2, 0.45), rng.uniform(0.8, 1.6)
        rn, shoulder = rb * rng.uniform(0.2, 0.45), h * rng.uniform(0.45, 0.7)
        pts = [[0, 0], [rb, 0], [rb, shoulder], [rn, shoulder + 0.6 * (h - shoulder)], [rn, h]]
        handles = [1, 1, 1, 1, 1, 0, 0, 0, 0, 0]
    elif kind == "vase":
        rb, h = rng.uniform(0.12, 0.3), rng.uniform(0.8, 1.5)
        belly, neck, lip = rb * rng.uniform(1.2, 2.0), rb * rng.uniform(0.5, 0.9), rb * rng.uniform(0.8, 1.5)
        pts = [[0, 0], [rb, 0], [belly, h * rng.uniform(0.25, 0.45)], [neck, h * rng.uniform(0.7, 0.85)], [lip, h]]
        handles = [1, 1, 1, 0, 0, 0, 0, 0, 0, 0]
    elif kind == "bowl":
        r, h = rng.uniform(0.4, 0.8), rng.uniform(0.2, 0.5)
        foot = r * rng.uniform(0.25, 0.5)
        pts = [[0, 0], [foot, 0], [foot * 1.05, h * 0.08], [r * 0.85, h * 0.6], [r, h]]
        handles = [0, 0, 0, 0, 1, 1, 1, 1, 0, 0]
    elif kind == "plate":
        r, h = rng.uniform(0.6, 1.0), rng.uniform(0.04, 0.12)
        flat = r * rng.uniform(0.5, 0.75)
        pts = [[0, 0], [flat, 0], [r, h]]
        handles = [1, 1, 1, 0, 0, 0]
    elif kind == "glass":
        rb, h = rng.uniform(0.2, 0.35), rng.uniform(0.6, 1.2)
        pts = [[0, 0], [rb, 0], [rb * rng.uniform(1.0, 1.5), h]]
        handles = [1, 1, 1, 1, 1, 1]
    else:
        raise ValueError(f"outline(): unknown outline kind {kind!r}; choose from {OUTLINES}")
    pts = np.array([[x, y, 0.0] for x, y in pts])
    return pts, handles
