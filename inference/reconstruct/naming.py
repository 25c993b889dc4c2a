"""Shape words for parts without a semantic label: plate, bar, rod, disc, ring, ... from family and extents."""

from __future__ import annotations

import numpy as np

from inference.reconstruct.geometry.frames import principal_axes

FAMILY_WORDS = {"sphere": "ball", "cone": "cone", "torus": "ring", "revolution": "body", "translation": "tube",
                "bridge_loop": "shell", "array": "array", "boolean": "block", "fill_grid": "panel"}
LONG = 4.0  # largest / middle extent over which a part is a bar (or a rod) ...
THIN = 0.15  # ... else smallest / middle extent under which it is a plate (or a disc)


def shape_word(family: str, points: np.ndarray) -> str:
    """A noun for the part's shape (the label of an unlabelled part)."""
    local = points @ principal_axes(points)[1].T
    ext = np.sort(np.ptp(local, axis=0))[::-1]
    ext = np.maximum(ext, 1e-12)
    long, thin = ext[0] / ext[1] > LONG, ext[2] / ext[1] < THIN
    if family in ("box", "fallback"):
        return "bar" if long else "plate" if thin else "block"
    if family == "cylinder":
        return "rod" if long else "disc" if thin else "cylinder"
    return FAMILY_WORDS.get(family, "rod" if long else "plate" if thin else "part")
