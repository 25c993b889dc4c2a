"""Rounded and chamfered box edges, read from the points that face between two of a box's axes.

The box is the part's outer box (its flat faces reach the extents). An edge point at depths u, v inside the two
outer faces it lies between sits, on a round edge of radius r, on an arc about the edge pulled in by r:
(r - u)² + (r - v)² = r², so r = u + v + sqrt(2uv); on a chamfer of offset w, u + v = w. The medians over the
edge points are the radius and the chamfer's offset (Blender's bevel width is that offset either way).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from inference.reconstruct.geometry.closed_form import Box

EDGE_COS = 0.9  # a point whose normal is over ~25 degrees from every box axis lies on an edge
MIN_EDGE_SHARE = 0.03  # at least this share of the points on edges, or the edges are sharp
MIN_WIDTH = 0.03  # of the smallest half extent: a narrower edge is as well a sharp box's
MAX_WIDTH = 1.0  # of the smallest half extent (the bevel clamps at overlap there)
OUTER = 99.5  # percentile of the points' depth along each axis that the flat faces reach


@dataclass(frozen=True)
class RoundedEdges:
    box: Box  # the outer box
    radius: float  # of a round edge
    chamfer: float  # offset of a flat one


def rounded_edges(points: np.ndarray, normals: np.ndarray | None, box: Box) -> RoundedEdges | None:
    """The edges of the points' box (``box``'s axes and centre, its faces moved out to the points) when they are
    rounded or chamfered; None when they are sharp or there are no normals to tell."""
    if normals is None or len(points) < 20:
        return None
    local = (points - box.centre) @ box.axes.T
    outer = Box(box.centre, box.axes, np.maximum(np.percentile(np.abs(local), OUTER, axis=0), box.half))
    facing = np.abs(normals @ box.axes.T)
    on_edge = facing.max(axis=1) < EDGE_COS
    if np.count_nonzero(on_edge) < MIN_EDGE_SHARE * len(points):
        return None
    depth = np.maximum(outer.half - np.abs(local[on_edge]), 0.0)
    two = np.argsort(-facing[on_edge], axis=1)[:, :2]  # the faces a point lies between: its normal's two axes
    rows = np.arange(len(two))
    u, v = depth[rows, two[:, 0]], depth[rows, two[:, 1]]
    radius = float(np.median(u + v + np.sqrt(2.0 * u * v)))
    chamfer = float(np.median(u + v))
    smallest = float(outer.half.min())
    if chamfer < MIN_WIDTH * smallest:
        return None
    return RoundedEdges(outer, min(radius, MAX_WIDTH * smallest), chamfer)
