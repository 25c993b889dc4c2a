"""Part labels: the segmenter's semantic label where the part's shape agrees with it, else a shape word
(plate, bar, rod, disc, ring, ...) from the family and the extents."""

from __future__ import annotations

import numpy as np

from inference.reconstruct.geometry.frames import principal_axes

FAMILY_WORDS = {"sphere": "ball", "cone": "cone", "torus": "ring", "revolution": "body", "translation": "tube",
                "bridge_loop": "shell", "array": "array", "boolean": "block", "fill_grid": "panel"}
LONG = 4.0  # largest / middle extent over which a part is a bar (or a rod) ...
THIN = 0.15  # ... else smallest / middle extent under which it is a plate (or a disc)
# Semantic labels that promise a shape: a board-like word needs a flat part (smallest / middle extent under
# FLAT_AT_MOST), a post-like word an elongated one (largest / middle extent at least LONG_AT_LEAST). A round leg
# the segmenter called 'seat' is neither a seat's shape nor any board's, so it is named by its shape instead.
FLAT_WORDS = ("top", "seat", "shelf", "board", "panel", "door leaf", "sill", "tray")
LONG_WORDS = ("leg", "post", "rail", "stretcher", "spindle", "pole", "spoke", "muntin", "jamb", "gas lift")
FLAT_AT_MOST = 0.5
LONG_AT_LEAST = 2.0


def part_label(semantic: str | None, family: str, points: np.ndarray) -> str:
    """The segmenter's ``semantic`` label when the part's shape fits what the word promises, else a noun for
    the part's shape (also the label of an unlabelled part, ``semantic=None``)."""
    ext = _extents(points)
    if semantic is not None and _shape_fits(semantic, ext):
        return semantic
    return _shape_word(family, ext)


def _extents(points: np.ndarray) -> np.ndarray:
    """The principal extents, largest first (never zero)."""
    local = points @ principal_axes(points)[1].T
    return np.maximum(np.sort(np.ptp(local, axis=0))[::-1], 1e-12)


def _shape_fits(semantic: str, ext: np.ndarray) -> bool:
    word = semantic.lower()
    if any(w in word for w in FLAT_WORDS):
        return ext[2] / ext[1] <= FLAT_AT_MOST
    if any(w in word for w in LONG_WORDS):
        return ext[0] / ext[1] >= LONG_AT_LEAST
    return True


def _shape_word(family: str, ext: np.ndarray) -> str:
    long, thin = ext[0] / ext[1] > LONG, ext[2] / ext[1] < THIN
    if family in ("box", "fallback"):
        return "bar" if long else "plate" if thin else "block"
    if family == "cylinder":
        return "rod" if long else "disc" if thin else "cylinder"
    if family == "sphere":  # an ellipsoid squashed flat is a disc, stretched out a rod
        return "rod" if long else "disc" if thin else "ball"
    return FAMILY_WORDS.get(family, "rod" if long else "plate" if thin else "part")
