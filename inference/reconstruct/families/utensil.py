"""Cutlery -> ``create_spoon`` / ``create_fork``: a thin sheet lofted through six anchor rows (position along
the length, half width, height), a bowl dented into a spoon's head, slots cut into a fork's tip. The part's
principal axes give the length, width and sheet normal; the wider end is the head; the half width and the
mid-surface height are read off the points at each anchor (the narrowest place before the head is the
neck); a spoon's dent is the drop of the head's middle below its edges; a fork's tip starts where the
points across the head thin out into tines. Only a long, flat part is taken for cutlery."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.geometry.frames import principal_axes, quat
from inference.reconstruct.geometry.sdf_fits import solve_small
from inference.reconstruct.literals import num, vec

MAX_POINTS = 16384  # all of a part: the anchors read off a random subset vary with it
BINS = 50
MIN_ELONGATION = 3.0   # length over width of anything taken for cutlery ...
MIN_WIDTH = 0.01       # ... and width over length (a line of points is no sheet)
MAX_FLATNESS = 0.8     # height (sheet and its bend) over width, at most
HEAD_SHARE = (0.25, 0.4)
NECK_RANGE = (0.55, 0.8)  # where the neck is looked for along the length
NECK_STEP = 0.01
EDGE_ROWS = 0.6        # across the sheet beyond this share of the half width, the height is an anchor's
DENT_KEPT = 0.55       # the dent measured across the head (subdivided, solidified) is this share of z_depth
FORK_CUTS = (2, 3, 4)
EDGE = 0.03            # anchors at the very ends are read this far inside (the sheet's ends are rounded)
ACROSS = 16            # sub-bins across the head when looking for a fork's slots
SLOTTED = 0.8          # a head row is slotted when under this share of its width is covered


def _profile(x: np.ndarray, values: np.ndarray, fn) -> np.ndarray:
    """``fn`` of ``values`` in each of BINS bins of ``x`` in [0, 1] (NaN where a bin is empty)."""
    k = np.minimum((x * BINS).astype(int), BINS - 1)
    return np.array([fn(values[k == b]) if np.any(k == b) else np.nan for b in range(BINS)])


def _at(profile: np.ndarray, x):
    """The profile linearly interpolated at ``x`` (a number or an array) over its non-empty bins."""
    centres = (np.arange(BINS) + 0.5) / BINS
    ok = np.isfinite(profile)
    return np.interp(x, centres[ok], profile[ok])


def _half_width(v: np.ndarray) -> float:
    return (np.percentile(v, 98) - np.percentile(v, 2)) / 2 if len(v) > 3 else np.nan


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    """A spoon and forks with 2-4 slots fitted to a long flat part, or [] for any other part."""
    return guarded(_fit, points, normals, rng, MAX_POINTS)


def subdivision(count: int) -> np.ndarray:
    """The (2 count - 1, count) matrix of one Catmull-Clark step along a row of ``count`` anchors: the ends
    kept, inner anchors (1, 6, 1) / 8 of their neighbours, a midpoint between each pair."""
    m = np.zeros((2 * count - 1, count))
    m[0, 0] = m[-1, -1] = 1.0
    for i in range(1, count - 1):
        m[2 * i, i - 1:i + 2] = [1 / 8, 6 / 8, 1 / 8]
    for i in range(count - 1):
        m[2 * i + 1, i:i + 2] = 0.5
    return m


def _interpolation(at: np.ndarray, knots: np.ndarray) -> np.ndarray:
    """The matrix that linearly interpolates values at increasing ``knots`` to the positions ``at``."""
    j = np.clip(np.searchsorted(knots, at) - 1, 0, len(knots) - 2)
    w = np.clip((at - knots[j]) / np.maximum(knots[j + 1] - knots[j], 1e-9), 0.0, 1.0)
    m = np.zeros((len(at), len(knots)))
    m[np.arange(len(at)), j] = 1 - w
    m[np.arange(len(at)), j + 1] = w
    return m


def anchor_positions(start: float) -> np.ndarray:
    """Six anchors along the length: the handle's end and middle, the neck at ``start``, the head."""
    share = 1.0 - start
    return np.array([0.0, start * 0.5, start, start + share * 0.3, start + share * 0.7, 1.0])


def fit_anchors(profile: np.ndarray, xs: np.ndarray) -> tuple[np.ndarray, float]:
    """Anchor values whose subdivided row best matches ``profile`` (per bin, NaN where empty), and the
    squared error per bin."""
    centres = (np.arange(BINS) + 0.5) / BINS
    ok = np.isfinite(profile)
    ok[[0, -1]] = False  # the sheet's ends are rounded off beyond what one step along the row explains
    sub = subdivision(len(xs))
    design = _interpolation(centres[ok], sub @ xs) @ sub
    values = solve_small(design.T @ design + 1e-9 * np.eye(len(xs)), design.T @ profile[ok])
    return values, float(np.mean((design @ values - profile[ok]) ** 2))


def sheet_thickness(p: np.ndarray, n: np.ndarray, normal: np.ndarray) -> float:
    """The median distance from the points facing along ``normal`` to those facing against it."""
    facing = n @ normal
    top, bottom = p[facing > 0.7], p[facing < -0.7]
    if len(top) < 5 or len(bottom) < 5:
        return 0.0
    return float(np.median(cKDTree(bottom).query(top)[0]))


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator) -> list[Proposal]:
    c, axes, _ = principal_axes(p)
    t = (p - c) @ axes.T
    extent = np.ptp(t, axis=0)
    if not MIN_WIDTH * extent[0] < extent[1] < extent[0] / MIN_ELONGATION or extent[2] > MAX_FLATNESS * extent[1]:
        return []
    x = (t[:, 0] - t[:, 0].min()) / extent[0]
    width = _profile(x, t[:, 1], _half_width)
    # an end whose bins hold too few points to measure (NaN) counts as narrow: no All-NaN max
    ends = [np.fmax.reduce(width[: int(BINS * HEAD_SHARE[1])], initial=0.0),
            np.fmax.reduce(width[-int(BINS * HEAD_SHARE[1]):], initial=0.0)]
    if ends[0] > ends[1]:  # the head at +x
        axes, t, x = axes * np.array([[-1.0], [-1.0], [1.0]]), t * np.array([-1.0, -1.0, 1.0]), 1.0 - x
        width = width[::-1]
    length = float(extent[0])
    # the neck: where the subdivided anchor row explains the width profile best
    fits = [(fit_anchors(width, anchor_positions(s)), s) for s in np.arange(*NECK_RANGE, NECK_STEP)]
    (ys, _), start = min(fits, key=lambda e: e[0][1])
    xs = anchor_positions(start)
    ys = np.maximum(ys / length, 1e-3)
    thickness = max(sheet_thickness(p, n, axes[2]) / length, 1e-3)
    out = []
    for sign in (1.0, -1.0):  # which side of the sheet is up is tried both ways
        rows = axes * np.array([[1.0], [sign], [sign]])
        tz = t[:, 2] * sign
        edge = np.abs(t[:, 1]) > EDGE_ROWS * _at(width, x)  # a spoon's middle line is dented
        zs, _ = fit_anchors(_profile(x[edge], tz[edge], np.median), xs)
        zs = (zs - zs[2]) / length
        box_mid = (t.min(axis=0) + t.max(axis=0)) / 2 * np.array([1.0, sign, sign])
        placement = (f"location={vec(c + box_mid @ rows)}, rotation={quat(rows.T)}, "
                     f"scale={vec([length] * 3)}")
        anchors = f"x_anchors={vec(xs)}, y_anchors={vec(ys)}, z_anchors={vec(zs)}"
        head = (x > xs[3]) & (x < xs[4])
        rel = np.abs(t[head, 1]) / max(float(_at(width, (xs[3] + xs[4]) / 2)), 1e-9)
        depth = (np.median(tz[head][rel > 0.6]) - np.median(tz[head][rel < 0.25])) / length if (
            np.sum(rel > 0.6) > 3 and np.sum(rel < 0.25) > 3) else 0.0
        out.append(Proposal("spoon", f"create_spoon(name='part', z_depth={num(max(depth, 0.0) / DENT_KEPT)}, "
                                     f"thickness={num(thickness)}, {anchors}, {placement})\n",
                            "spoon: anchors read off the points"))
        if sign > 0:
            tip = _tip(x, t[:, 1], width, xs)
            for cuts in FORK_CUTS:
                out.append(Proposal("fork", f"create_fork(name='part', x_tip={num(tip)}, "
                                            f"thickness={num(thickness)}, n_cuts={cuts}, {anchors}, "
                                            f"{placement})\n", f"fork with {cuts} slots"))
    return out


def _tip(x: np.ndarray, y: np.ndarray, width: np.ndarray, xs: np.ndarray) -> float:
    """Where a fork's slots start: the first head row (from the neck on) whose points cover under SLOTTED
    of its width, else the head's widest anchor."""
    centres = (np.arange(BINS) + 0.5) / BINS
    k = np.minimum((x * BINS).astype(int), BINS - 1)
    for b in range(int(xs[3] * BINS), BINS):
        if not np.isfinite(width[b]) or width[b] <= 0:
            continue
        rel = y[k == b] / width[b]
        covered = np.unique(np.clip(((rel + 1) / 2 * ACROSS).astype(int), 0, ACROSS - 1))
        if len(covered) < SLOTTED * ACROSS:
            return float(np.clip(centres[b] - 0.5 / BINS, xs[3], xs[4] - 1e-3))
    return float(xs[4] - 1e-3)
