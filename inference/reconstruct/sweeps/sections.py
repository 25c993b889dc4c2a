"""The cross-section of a sweep read along its path (the points in profile coordinates come from
``sweeps.skeleton.section_points``): the section as a circle, a turned rectangle, a polar outline, a polygon with
sharp corners or an open arc (a strip, solidified when its points spread across it), each written as the profile
call 'part_section', and the section size at each knot."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull

from inference.reconstruct.geometry.closed_form import fit_circle
from inference.reconstruct.geometry.skeleton import polygon_area, sector_edges
from inference.reconstruct.literals import num, vec
from inference.reconstruct.sweeps.skeleton import Skeleton, section_points

OUTLINE_KNOTS = 12
ARC_GAP = np.radians(60.0)  # a section whose points leave a wider gap around their circle is an open arc
POLYGON_SECTORS = 48  # polar sectors of the outline a polygon section is read from
POLYGON_CUT = 0.03  # a polygon's corner cutting off less than this share of its area is no corner (a 9-gon's cut 5 %)
POLYGON_MAX = 9   # more corners: a round section
POLYGON_SIDE = 0.05  # a side holds at least this share of the points
STRIP = 0.02  # an arc section thicker than this share of its length is a solidified strip ...
MAX_STRIP = 0.5  # ... up to this share of its radius


def _radii(rad: np.ndarray, s: np.ndarray, knot_s: np.ndarray, span: float) -> np.ndarray:
    """Section size at each knot relative to the median, from the points' distances to the path: a straight
    line fitted to distance against arc length near the knot (a taper reads right up to the end knots)."""
    overall = float(np.median(rad))
    out = []
    for k in knot_s:
        near = np.abs(s - k) < span
        if near.sum() <= 10:
            out.append(1.0)
            continue
        x = s[near] - k
        if np.ptp(x) > 0.5 * span:
            slope, at = np.polyfit(x, rad[near], 1)
            at = float(np.clip(at, np.percentile(rad[near], 10), np.percentile(rad[near], 90) + abs(slope) * span))
        else:
            at = float(np.median(rad[near]))
        out.append(at / overall)
    return np.clip(np.array(out), 0.2, 5.0)


def _rot(a: float) -> np.ndarray:
    return np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])


def section_calls(q: np.ndarray) -> list[tuple[float, str, str]]:
    """Profile calls named 'part_section' for 2D section points ``q`` (circle, turned rectangle, polar
    outline, polygon with VECTOR corners, open arc), each with its mean distance from the points to the
    outline it makes."""
    r = np.linalg.norm(q, axis=1)
    radius = float(np.percentile(r, 75))
    out = [(float(np.mean(np.abs(r - radius))), "circle",
            f"create_circle(name='part_section', radius={num(radius)}, center='MEDIAN')")]
    few = q[:: max(1, len(q) // 400)]
    a = min(np.linspace(0, np.pi / 2, 19)[:-1],
            key=lambda t: float(np.prod(np.percentile(np.abs(few @ _rot(t)), 97, axis=0))))
    rot = q @ _rot(a)
    half = np.percentile(np.abs(rot), 97, axis=0)
    gap = np.abs(np.abs(rot) - half)
    err = float(np.mean(np.min(np.where(np.abs(rot) <= half * 1.05, gap, np.linalg.norm(gap, axis=1)[:, None]),
                               axis=1)))
    out.append((err, "rectangle", f"create_rectangle(name='part_section', width={num(2 * half[0])}, "
                                  f"length={num(2 * half[1])}, rotation_rad={num(a / np.pi)})"))
    ang = np.arctan2(q[:, 1], q[:, 0])
    edges = np.linspace(-np.pi, np.pi, OUTLINE_KNOTS + 1)
    bins = np.clip(np.searchsorted(edges, ang, side="right") - 1, 0, OUTLINE_KNOTS - 1)
    rr = np.array([np.percentile(r[bins == b], 95) if (bins == b).sum() >= 3 else radius
                   for b in range(OUTLINE_KNOTS)])
    mids = (edges[:-1] + edges[1:]) / 2
    pts = np.stack([rr * np.cos(mids), rr * np.sin(mids), np.zeros(OUTLINE_KNOTS)], axis=1)
    out.append((float(np.mean(np.abs(r - np.interp(ang, mids, rr, period=2 * np.pi)))), "outline",
                f"create_curve(name='part_section', control_points={vec(pts)}, "
                f"handle_type={[0] * (2 * OUTLINE_KNOTS)}, closed=True, center='MEDIAN')"))
    corners = polygon_corners(_outline(q, POLYGON_SECTORS), q[:: max(1, len(q) // 600)])
    if corners is not None:
        pts = np.column_stack([corners, np.zeros(len(corners))])
        out.append((_polygon_error(q, corners), "polygon",
                    f"create_curve(name='part_section', control_points={vec(pts)}, "
                    f"handle_type={[1] * (2 * len(corners))}, closed=True, center='POINT')"))
    arc = arc_section(q)
    if arc is not None:
        out.append(arc)
    return sorted(out, key=lambda t: t[0])


def _outline(q: np.ndarray, sectors: int) -> np.ndarray:
    """The 95th-percentile distance of each of ``sectors`` polar sectors as 2D points (the sector's middle
    angle; sectors with fewer than 3 points left out)."""
    a, rr, counts = sector_edges(q, sectors, 95)
    keep = counts >= 3
    return np.stack([rr[keep] * np.cos(a[keep]), rr[keep] * np.sin(a[keep])], axis=1)


def polygon_corners(outline: np.ndarray, q: np.ndarray) -> np.ndarray | None:
    """The corners of a convex polygon with at most POLYGON_MAX corners around the 2D section points ``q``:
    the convex hull of their polar ``outline``, the corner cutting off the least area dropped while it cuts
    off less than POLYGON_CUT of the area, then each side a line fitted to the points nearest it and the
    corners where neighbouring lines meet (sides that hold too few points dropped). None when more corners
    are needed (a round section)."""
    if len(outline) < 3:
        return None
    hull = outline[ConvexHull(outline).vertices]
    area = polygon_area(hull)
    while len(hull) > 3:
        prev, nxt = np.roll(hull, 1, axis=0), np.roll(hull, -1, axis=0)
        cut = np.abs(np.cross(hull - prev, nxt - prev)) / 2
        k = int(np.argmin(cut))
        if cut[k] > POLYGON_CUT * area:
            break
        hull = np.delete(hull, k, axis=0)
    for _ in range(2):
        if not 3 <= len(hull) <= POLYGON_MAX:
            return None
        side = np.argmin(_side_distances(q, hull), axis=1)
        lines = []
        for k in range(len(hull)):
            on = q[side == k]
            if len(on) < POLYGON_SIDE * len(q):
                continue
            centre = on.mean(axis=0)
            direction = np.linalg.svd(on - centre)[2][0]
            lines.append((centre, direction))
        if len(lines) < 3:
            return None
        corners = []
        for (p1, d1), (p2, d2) in zip(lines, lines[1:] + lines[:1], strict=True):
            den = d1[0] * d2[1] - d1[1] * d2[0]
            if abs(den) < 1e-9:
                return None
            w = p2 - p1
            corners.append(p1 + d1 * (w[0] * d2[1] - w[1] * d2[0]) / den)
        hull = np.array(corners)
    reach = float(np.max(np.linalg.norm(q, axis=1)))
    return hull if 3 <= len(hull) <= POLYGON_MAX and np.linalg.norm(hull, axis=1).max() < 2 * reach else None


def _side_distances(q: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """(points, sides) distances from the points to the polygon's sides (segments)."""
    a, b = corners, np.roll(corners, -1, axis=0)
    d = b - a
    t = np.clip(np.einsum("nkd,kd->nk", q[:, None, :] - a[None], d) / np.maximum(np.einsum("kd,kd->k", d, d),
                                                                                 1e-18), 0, 1)
    foot = a[None] + t[:, :, None] * d[None]
    return np.linalg.norm(q[:, None, :] - foot, axis=2)


def _polygon_error(q: np.ndarray, corners: np.ndarray) -> float:
    """Mean distance from the points to the polygon's sides."""
    return float(np.mean(np.min(_side_distances(q, corners), axis=1)))


@dataclass(frozen=True)
class Arc:
    """A circular arc fitted to 2D section points: centre, radius, start angle and span (radians), the mean
    distance of the points to it and the spread of that distance (a strip's thickness)."""

    centre: np.ndarray
    radius: float
    start: float
    span: float
    err: float
    thickness: float

    def call(self, offset: float = 0.0) -> str:
        """The arc (its radius moved by ``offset``) as a profile named 'part_section'."""
        a = self.start + np.array([0.0, self.span / 2, self.span])
        r = self.radius + offset
        pts = np.stack([self.centre[0] + r * np.cos(a), self.centre[1] + r * np.sin(a), np.zeros(3)], axis=1)
        return f"create_arc_by_3Dpoints(name='part_section', control_points={vec(pts)})"


def fit_arc(q: np.ndarray) -> Arc | None:
    """The open circular arc through the section points, when they leave a gap of more than ARC_GAP around
    the circle fitted to them; None otherwise."""
    if len(q) < 10:
        return None
    centre, radius = fit_circle(q)
    if not 0 < radius < 50 * float(np.max(np.ptp(q, axis=0))):
        return None
    ang = np.sort(np.arctan2(q[:, 1] - centre[1], q[:, 0] - centre[0]))
    gaps = np.diff(np.concatenate([ang, ang[:1] + 2 * np.pi]))
    k = int(np.argmax(gaps))
    if gaps[k] < ARC_GAP:
        return None
    resid = np.abs(np.linalg.norm(q - centre, axis=1) - radius)
    # a strip's two faces lie half its thickness either side of the middle arc
    return Arc(centre, radius, float(ang[(k + 1) % len(ang)]), float(2 * np.pi - gaps[k]), float(np.mean(resid)),
               2 * float(np.median(resid)))


def arc_section(q: np.ndarray) -> tuple[float, str, str] | None:
    """An open circular arc through the section points (an open profile swept into a strip) with its mean
    distance to them, or None (see fit_arc)."""
    arc = fit_arc(q)
    return None if arc is None else (arc.err, "arc", arc.call())


def profiles(shape: np.ndarray, best: int = 2) -> list[tuple[str, str, float]]:
    """(kind, profile call, sweep thickness) of the ``best`` sections of the 2D section points ``shape``;
    an arc whose points spread across it may be a solidified strip: then also with its thickness, the arc on
    either face (the side solidify grows to follows the surface's normals)."""
    out = []
    for _, kind, call in section_calls(shape)[:best]:
        out.append((kind, call, 0.0))  # also for a strip: a sheet thinner than the data resolves is one
        arc = fit_arc(shape) if kind == "arc" else None
        if arc is not None and STRIP * arc.radius * arc.span < arc.thickness < MAX_STRIP * arc.radius:
            out += [(f"arc strip ({side})", arc.call(sign * arc.thickness / 2), arc.thickness)
                    for side, sign in (("inner", -1.0), ("outer", 1.0))]
    return out


def read_sections(p: np.ndarray, path: Skeleton, knot_s: np.ndarray, size: float) -> tuple[np.ndarray, np.ndarray]:
    """The relative section size at each knot and the 2D section points scaled back to size 1, read in the
    frames of the path that will be written (its twist follows the knots), caps left out."""
    q, s = section_points(p, path)
    rad = np.linalg.norm(q, axis=1)
    body = np.ones(len(s), bool) if path.closed else (s > 0.5 * size) & (s < path.s[-1] - 0.5 * size)
    if body.sum() <= 20:
        body[:] = True
    radii = _radii(rad[body], s[body], knot_s, span=max(2 * size, 0.05 * path.s[-1]))
    scale = np.interp(s[body], knot_s, radii) if len(knot_s) > 1 else np.ones(int(body.sum()))
    return radii, q[body] / scale[:, None]
