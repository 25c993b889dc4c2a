"""Triangle shelves: a corner unit of 2-6 tiers (triangles, quarter rounds or cut-corner pentagons, the same
size or tapering upwards) held by three posts, two wall panels, a corner post with a front post, or spacer
columns between the tiers; optional front guard rails and post finials.

The unit stands in a room corner: its corner is at (-s/2, -s/2) in x-z, its two walls run along +x and +z."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import kit

NAME = "triangle shelf"
PAPER_NAME = "TriangleShelf"


def outline(shape: str, size: float, cut: float) -> np.ndarray:
    """The tier's corners (an even count, as grid filling needs) in x-z, relative to the room corner."""
    if shape == "triangle":  # a right triangle, its hypotenuse split at the middle
        return np.array([[0.0, 0.0], [size, 0.0], [size / 2, size / 2], [0.0, size]])
    if shape == "quarter":
        a = np.linspace(0.0, np.pi / 2, 5)
        return np.vstack([[0.0, 0.0], np.stack([size * np.cos(a), size * np.sin(a)], axis=1)])
    return np.array([[0.0, 0.0], [size, 0.0], [size, cut], [(size + cut) / 2, (size + cut) / 2], [cut, size],
                     [0.0, size]])


def tier(shape: str, corner: np.ndarray, size: float, cut: float, y: float, t: float) -> PartCalls:
    xz = outline(shape, size, cut) + corner
    # A grid-filled panel grows its thickness downwards from the outline: the outline is the tier's top face.
    return kit.panel("shelf", np.stack([xz[:, 0], np.full(len(xz), y + t), xz[:, 1]], axis=1), t, smooth=False)


def posts(rng: np.random.Generator, shape: str, corner: np.ndarray, sizes: list[float], heights: list[float],
          h: float, r: float, three: bool) -> list[PartCalls]:
    """Floor-to-top posts through every tier: at the corner and the two wall ends (leaning in with the taper), or
    at the corner and the middle of the front edge; optional ball finials."""
    def at(y: float) -> float:  # the tier size a post passes through at height y
        return sizes[0] + (sizes[-1] - sizes[0]) * (y - heights[0]) / (heights[-1] - heights[0])

    def spots(s: float) -> list[np.ndarray]:
        if three:
            return [np.array([r, r]), np.array([s - 3 * r, r]), np.array([r, s - 3 * r])]
        reach = {"triangle": s / 2, "quarter": s / np.sqrt(2)}.get(shape, (s + s * 0.45) / 2)
        return [np.array([r, r]), np.array([reach, reach]) - 2 * r]

    section = ("circle", "square")[rng.integers(2)]
    parts = []
    for f, top in zip(spots(at(0.0)), spots(at(h)), strict=True):
        a, b = corner + f, corner + top
        parts.append(kit.rod("post", [[a[0], 0.0, a[1]], [b[0], h, b[1]]], r, section))
    if rng.random() < 0.3:
        parts += [kit.sphere("finial", [corner[0] + p[0], h + r, corner[1] + p[1]], [r * 1.6] * 3)
                  for p in spots(at(h))]
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    tiers, shape = int(rng.integers(2, 7)), ("triangle", "quarter", "pentagon")[rng.integers(3)]
    size, t = kit.dim(rng, 0.3, 0.5), kit.dim(rng, 0.015, 0.03, 0.005)
    h = round(kit.dim(rng, 0.2, 0.35) * tiers + 0.05, 2)
    support = ("posts", "walls", "corner and front", "spacers")[rng.integers(4)]
    taper = kit.dim(rng, 0.0, 0.3, 0.05) if support in ("posts", "spacers") and rng.random() < 0.5 else 0.0
    corner = np.array([-size / 2, -size / 2])
    bottom = kit.dim(rng, 0.02, 0.15) if support != "spacers" else 0.0
    pitch = (h - bottom - t) / (tiers - 1)
    heights = [round(bottom + k * pitch, 3) for k in range(tiers)]
    sizes = [round(size * (1 - taper * k / (tiers - 1)), 3) for k in range(tiers)]
    parts = [tier(shape, corner, s, round(s * 0.45, 3), y, t) for s, y in zip(sizes, heights, strict=True)]
    r = kit.dim(rng, 0.01, 0.02, 0.005)
    if support in ("posts", "corner and front"):
        parts += posts(rng, shape, corner, sizes, heights, h, r, support == "posts")
    elif support == "walls":
        pt = kit.dim(rng, 0.012, 0.02, 0.002)
        parts.append(kit.box("back panel", [corner[0] + size / 2, h / 2, corner[1] - pt / 2], [size, h, pt]))
        parts.append(kit.box("side panel", [corner[0] - pt / 2, h / 2, corner[1] + (size - pt) / 2],
                             [pt, h, size + pt]))
    else:  # spacer columns standing on each tier, under the next
        for k in range(tiers - 1):
            gap = heights[k + 1] - heights[k] - t
            for p in np.array([[0.22, 0.22], [0.72, 0.12], [0.12, 0.72]]) * sizes[k + 1]:
                c = corner + p
                parts.append(kit.cylinder("spacer", [c[0], heights[k] + t + gap / 2, c[1]], r * 1.5, gap))
    if support != "walls" and rng.random() < 0.4:  # a lip rod lying along the front edge of every tier
        lip = kit.dim(rng, 0.006, 0.012, 0.002)
        for s, y in zip(sizes, heights, strict=True):
            inner = s - 4 * lip
            xz = outline(shape, inner, round(s * 0.45, 3) - lip)[1:] + corner + lip
            pts = [[p[0], y + t + lip, p[1]] for p in xz]
            if shape == "quarter":
                parts.append(kit.arc_rod("guard rail", pts[0], pts[len(pts) // 2], pts[-1], lip))
            else:
                parts.append(kit.rod("guard rail", pts, lip))
    return NAME, parts

