"""Thin panels -> a closed outline curve grid-filled by ``fill_grid`` with a thickness: the panel plane (least
spread), the thickness across it, the outline in the plane as a smooth polar curve (AUTO knots) or a convex
polygon (VECTOR corners, an even count as Grid Fill needs), laid on the lower face. Points that show one face
only (all normals to one side: a face of a solid the decomposition split off) give a slab grown behind that face
(against the normals), so a panel is a closed solid; unless the points are the whole shape (``open_ends``: a
single part), where a sheet with no thickness is the shape itself and stays an open sheet."""

from __future__ import annotations

import functools

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.geometry.frames import principal_axes
from inference.reconstruct.geometry.neighbourhoods import median_spacing
from inference.reconstruct.geometry.skeleton import greedy_knots
from inference.reconstruct.literals import num, vec

FAMILY = "fill_grid"
MAX_POINTS = 3000
MAX_THINNESS = 0.25    # thickness / second extent above this: not a panel
SMOOTH_KNOTS = (6, 10)
CORNERS = (4, 6, 8)
MIN_THICKNESS = 1e-3   # thinner: one face, whose slab grows behind it
FACE_SLAB = 1.5        # ... that many of the points' spacings thick (at least MIN_THICKNESS)
ONE_SIDED = 0.5        # mean normal component across the plane above this: the points show one face


def polar_outline(uv: np.ndarray, knots: int) -> np.ndarray:
    """``knots`` points of the outline about the centre: the far edge of each angular sector."""
    ang = np.arctan2(uv[:, 1], uv[:, 0])
    r = np.linalg.norm(uv, axis=1)
    edges = np.linspace(-np.pi, np.pi, knots + 1)
    bins = np.clip(np.searchsorted(edges, ang, side="right") - 1, 0, knots - 1)
    mids = (edges[:-1] + edges[1:]) / 2
    rr = np.array([np.percentile(r[bins == b], 97) if (bins == b).sum() >= 3 else np.percentile(r, 90)
                   for b in range(knots)])
    return np.stack([rr * np.cos(mids), rr * np.sin(mids)], axis=1)


def hull_outline(uv: np.ndarray, corners: int) -> np.ndarray | None:
    """The convex hull reduced to ``corners`` vertices (where it turns most), or None."""
    try:
        hull = uv[ConvexHull(uv).vertices]
    except QhullError:
        return None
    if len(hull) < corners:
        return None
    loop = np.concatenate([hull, hull[:1]])
    dense = np.concatenate([np.linspace(a, b, 8, endpoint=False) for a, b in zip(loop[:-1], loop[1:], strict=True)])
    start = int(np.argmax(np.linalg.norm(dense, axis=1)))
    dense = np.roll(dense, -start, axis=0)
    idx = greedy_knots(np.concatenate([dense, dense[:1]]), corners + 1)[:-1]
    return dense[idx]


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator,
            open_ends: bool = False) -> list[Proposal]:
    """Panel proposals (smooth or cornered outline, either offset) or [] when the points are not thin."""
    return guarded(functools.partial(_fit, open_ends=open_ends), points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator, open_ends: bool = False) -> list[Proposal]:
    c, axes, _ = principal_axes(p)
    local = (p - c) @ axes.T
    lo, hi = np.percentile(local, 1, axis=0), np.percentile(local, 99, axis=0)
    thickness = float(hi[2] - lo[2])
    if thickness > MAX_THINNESS * float(hi[1] - lo[1]):
        return []
    # The outlines run counter-clockwise about the plane's third axis, and the solidify grows along it: start
    # from the lower face (measured on synthesized panels).
    mid = (lo[2] + hi[2]) / 2
    sheet = thickness < MIN_THICKNESS and open_ends  # the whole shape is this sheet
    if sheet:
        level = mid
    elif thickness < MIN_THICKNESS:
        level, thickness = _face_slab(p, n @ axes[2], mid)
    else:
        level = mid - thickness / 2
    thick = "" if sheet else f", thickness={num(thickness)}"
    uv_centre = np.median(local[:, :2], axis=0)
    uv = local[:, :2] - uv_centre
    outlines = [(f"{k} AUTO knots", polar_outline(uv, k), 0) for k in SMOOTH_KNOTS]
    outlines += [(f"{k} corners", o, 1) for k in CORNERS if (o := hull_outline(uv, k)) is not None]
    out = []
    for note, outline, code in outlines:
        plane = np.concatenate([outline + uv_centre, np.full((len(outline), 1), level)], axis=1)
        out.append(Proposal(FAMILY, f"create_curve(name='part', control_points={vec(c + plane @ axes)}, "
                                    f"handle_type={[code] * (2 * len(outline))}, closed=True)\n"
                                    f"fill_grid(name='part'{thick})\n",
                            f"{note}, thickness {thickness:.3g}"))
    return out


def _face_slab(p: np.ndarray, across: np.ndarray, mid: float) -> tuple[float, float]:
    """(lower level, thickness) of the slab behind a sheet of points at height ``mid`` across the plane:
    FACE_SLAB spacings thick, behind the face its normals (component ``across``) show, centred on the sheet
    when they point both ways."""
    spacing = median_spacing(p)
    thickness = max(FACE_SLAB * spacing, MIN_THICKNESS)
    side = float(np.mean(across))
    if side > ONE_SIDED:  # the face looks along the third axis: the solid lies below it
        return mid - thickness, thickness
    if side < -ONE_SIDED:
        return mid, thickness
    return mid - thickness / 2, thickness
