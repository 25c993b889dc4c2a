"""Spoon and fork parts: a handle-then-head anchor profile lofted into a sheet (dented into a bowl, or slotted
into tines), then placed by a uniform scale, a random orientation and a location (or by a given placement:
the tableware objects lay them flat)."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import L, N, P, PartCalls, call
from inference.synthesis.sampling import orientation


def _anchors(rng: np.random.Generator, head_width: float, head_share: float) -> tuple[list, list, list]:
    """Rows (x along the length in [0, 1], half width, height): a handle tapering into a wider head."""
    handle = rng.uniform(0.012, 0.03)
    neck = handle * rng.uniform(0.5, 0.9)
    start = 1.0 - head_share
    xs = [0.0, start * 0.5, start, start + head_share * 0.3, start + head_share * 0.7, 1.0]
    ys = [handle * rng.uniform(0.8, 1.4), handle, neck, head_width * rng.uniform(0.7, 0.9), head_width,
          head_width * rng.uniform(0.4, 0.9)]
    lift = rng.uniform(0.0, 0.05)
    zs = [lift * 1.5, lift * 0.5, 0.0, 0.0, 0.0, lift * 0.3]
    r = lambda v: [round(float(x), 4) for x in v]  # noqa: E731
    return r(xs), r(ys), r(zs)


def _placement(rng: np.random.Generator) -> dict:
    return dict(location=P([0.0, 0.0, 0.0]), rotation=orientation(rng).tolist(), scale=L([1.0, 1.0, 1.0]))


def spoon(rng: np.random.Generator, placement: dict | None = None) -> PartCalls:
    """A spoon sheet; ``placement`` (``location``, ``rotation``, ``scale`` arguments) replaces the random one."""
    xs, ys, zs = _anchors(rng, rng.uniform(0.05, 0.1), rng.uniform(0.25, 0.4))
    return PartCalls("spoon", [call("create_spoon", name=N(), z_depth=round(float(rng.uniform(0.01, 0.04)), 4),
                               thickness=round(float(rng.uniform(0.004, 0.01)), 4), x_anchors=xs, y_anchors=ys,
                               z_anchors=zs, **(_placement(rng) if placement is None else placement))])


def fork(rng: np.random.Generator, placement: dict | None = None) -> PartCalls:
    """A fork sheet with 3-5 tines; ``placement`` as for :func:`spoon`."""
    xs, ys, zs = _anchors(rng, rng.uniform(0.04, 0.08), rng.uniform(0.25, 0.35))
    x_tip = round(xs[3] + (xs[4] - xs[3]) * rng.uniform(0.3, 1.0), 4)
    return PartCalls("fork", [call("create_fork", name=N(), x_tip=x_tip,
                              thickness=round(float(rng.uniform(0.004, 0.01)), 4), n_cuts=int(rng.integers(2, 5)),
                              x_anchors=xs, y_anchors=ys, z_anchors=zs,
                              **(_placement(rng) if placement is None else placement))])
