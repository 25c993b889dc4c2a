"""Colours: one distinct colour per part, and the colour map for point-to-surface distances."""

from __future__ import annotations

import colorsys

DISTANCE_CMAP = "viridis"
BACKGROUND = (0.13, 0.14, 0.16)
POINT_COLOR = (0.35, 0.72, 0.95)
HIGHLIGHT_EDGE = (1.0, 0.85, 0.1)

_GOLDEN = 0.618033988749895


def part_color(index: int) -> tuple[float, float, float]:
    """Colour number ``index`` of an endless sequence in which neighbours differ clearly (golden-ratio hues)."""
    hue = (0.08 + index * _GOLDEN) % 1.0
    sat = 0.55 if index % 2 == 0 else 0.7
    val = 0.95 if index % 3 != 2 else 0.8
    return colorsys.hsv_to_rgb(hue, sat, val)


def to_hex(rgb: tuple[float, float, float]) -> str:
    return "#" + "".join(f"{round(max(0.0, min(1.0, c)) * 255):02x}" for c in rgb)


def from_hex(text: str) -> tuple[float, float, float]:
    text = text.lstrip("#")
    if len(text) != 6:
        raise ValueError(f"colour must be #rrggbb, got {text!r}")
    return tuple(int(text[i:i + 2], 16) / 255 for i in (0, 2, 4))  # type: ignore[return-value]
