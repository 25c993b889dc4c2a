"""Bridged loops -> ``bridge_edge_loops`` of closed sections: the sweep skeleton of the translation proposer,
sections sliced across it at even steps between the end loops (the caps' outlines in their own planes where the
ends are flat), each a polar outline in the path's frame (so the loops start at matching angles). A few smooth
loops bridged along the path (a hand-made bridge), or many thin slices bridged straight (any outline)."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.families.translation import cap_options, fill_caps
from inference.reconstruct.geometry.skeleton import sector_edges
from inference.reconstruct.literals import vec
from inference.reconstruct.sweeps.skeleton import Skeleton, recentre, section_points, skeletons

FAMILY = "bridge_loop"
MAX_POINTS = 4000   # thin slices need the points: a few per sector of each
LOOPS = (5,)
KNOTS = 8
CUTS = 8
DENSE_LOOPS = 9
DENSE_EDGE = 50     # a thin slice's surface: the median distance in each sector
MIN_SECTOR = 3      # points a sector needs to have its own distance
CAP_FACING = 0.8    # normal . outward tangent of a point that may be on an end's cap ...
CAP_SAME = np.cos(np.radians(12.0))  # ... then within this angle of the cap points' mean normal ...
CAP_PLANE = 0.01    # ... and this close (part sizes) to their plane
CAP_POINTS = 20
CAP_EDGE = 99       # percentile of a cap's points' distance that is its outline
FEW_NORMALS = 300


def loop_outline(q: np.ndarray, knots: int, edge: float = 95) -> np.ndarray:
    """Polar outline of 2D section points: the far edge (the ``edge`` percentile of the distance) of each
    of ``knots`` sectors from profile +X (the 90th percentile of all where a sector has too few points)."""
    a, rr, counts = sector_edges(q, knots, edge)
    fallback = float(np.percentile(np.linalg.norm(q, axis=1), 90)) if len(q) else 0.0
    rr = np.where(counts >= MIN_SECTOR, rr, fallback)
    return np.stack([rr * np.cos(a), rr * np.sin(a)], axis=1)


@dataclass(frozen=True)
class Cap:
    """A flat end face: its points (``mask``), their centre, the in-plane axes (along the path's profile X
    and Y) and their 2D coordinates."""

    mask: np.ndarray
    centre: np.ndarray
    u: np.ndarray
    v: np.ndarray
    uv: np.ndarray

    def ring(self, knots: int) -> np.ndarray:
        """The cap's outline as a world-space loop of ``knots`` points."""
        ring = loop_outline(self.uv, knots, CAP_EDGE)
        return self.centre + ring[:, :1] * self.u + ring[:, 1:] * self.v


def find_cap(p: np.ndarray, n: np.ndarray, near: np.ndarray, outward: np.ndarray, frame: np.ndarray) -> Cap | None:
    """The cap of an end (a filled end loop is a flat face): among the points ``near`` the end, those facing
    out of it, narrowed to the commonest normal direction and to one plane. None without such a face."""
    facing = near & (n @ outward > CAP_FACING)
    if facing.sum() < CAP_POINTS:
        return None
    few = n[facing][:: max(1, int(facing.sum()) // FEW_NORMALS)]
    normal = few[int(np.argmax((few @ few.T > CAP_SAME).sum(axis=1)))]  # the flat face's: the commonest
    level = p @ normal
    flat = near & (n @ normal > CAP_SAME)
    if flat.sum() < CAP_POINTS:
        return None
    # the outermost plane with that normal (a side face may share it further in)
    flat &= np.abs(level - np.percentile(level[flat], 90)) < CAP_PLANE * float(np.max(np.ptp(p, axis=0)))
    if flat.sum() < CAP_POINTS:
        return None
    cap = p[flat]
    centre = cap.mean(axis=0)
    u = frame[0] - normal * (frame[0] @ normal)
    u /= np.linalg.norm(u)
    v = np.cross(normal, u) * np.sign(np.cross(normal, u) @ frame[1])
    return Cap(flat, centre, u, v, np.stack([(cap - centre) @ u, (cap - centre) @ v], axis=1))


@dataclass(frozen=True)
class Sections:
    """The points read across one skeleton: 2D section coordinates ``q`` and arc length ``s`` of each, the
    caps of the two ends (None where an end is not flat) and the stretch between them that slices may take."""

    sk: Skeleton
    q: np.ndarray
    s: np.ndarray
    caps: tuple[Cap | None, Cap | None]
    first: float
    last: float


def sections(p: np.ndarray, n: np.ndarray, sk: Skeleton) -> Sections:
    q, s = section_points(p, sk)
    length = float(sk.s[-1])
    caps = []
    for start in (True, False):
        # out of the part at this end: from the other half's points to this half's (the path's own ends turn
        # with the caps); the frame from a quarter inside; the whole half searched: a tilted cap is long
        half = s <= length / 2 if start else s >= length / 2
        outward = p[half].mean(axis=0) - p[~half].mean(axis=0)
        outward /= max(np.linalg.norm(outward), 1e-12)
        f = int(np.clip(np.searchsorted(sk.s, length / 4 if start else 3 * length / 4), 0, len(sk.curve) - 1))
        caps.append(find_cap(p, n, half, outward, sk.frames[f]))
    # Slices start beyond a cap's points (a tilted cap reaches into the path): their far edge along it.
    first = float(np.percentile(s[caps[0].mask], 98)) if caps[0] is not None else 0.0
    last = float(np.percentile(s[caps[1].mask], 2)) if caps[1] is not None else length
    if not last > first:
        first, last = 0.0, length
    return Sections(sk, q, s, (caps[0], caps[1]), first, last)


@dataclass(frozen=True)
class Style:
    """How a proposal's loops are read and written: ``count`` loops of ``knots`` points (the far edge of
    each sector at percentile ``edge``), VECTOR corners (polylines) or AUTO (smooth), bridged along the path
    (smoothly, few loops) or straight (many loops)."""

    count: int
    knots: int = KNOTS
    edge: float = 95
    corners: bool = False

    @property
    def dense(self) -> bool:
        return self.count > max(LOOPS)


# Few smooth loops (the loops of a hand-made bridge) and many thin slices, smooth or with corners.
STYLES = tuple(Style(c) for c in LOOPS) + (Style(DENSE_LOOPS, 12, DENSE_EDGE),
                                          Style(DENSE_LOOPS, 24, DENSE_EDGE, corners=True))


def loops(cut: Sections, style: Style) -> list[np.ndarray] | None:
    """``style.count`` world-space loops across the path at even steps (the end loops on the caps where the
    ends have flat faces, the others between the caps), or None when a section has too few points."""
    sk, q, s = cut.sk, cut.q, cut.s
    length = float(sk.s[-1])
    count = style.count
    window = (cut.last - cut.first) / (2 * (count - 1))
    out = []
    for k, at in enumerate(np.linspace(cut.first, cut.last, count)):
        cap = cut.caps[0] if k == 0 else cut.caps[1] if k == count - 1 else None
        if cap is not None:
            out.append(cap.ring(style.knots))
            continue
        lo, hi = (at, at + window) if k == 0 else (at - window, at) if k == count - 1 else (at - window / 2,
                                                                                           at + window / 2)
        near = (s >= lo) & (s <= hi)
        if near.sum() < 12:
            return None
        i = int(np.clip(np.searchsorted(sk.s, at), 0, len(sk.curve) - 1))
        # The end loops take the frame from a little inside: the path's very ends turn with the caps.
        f = int(np.clip(np.searchsorted(sk.s, np.clip(at, window / 2, length - window / 2)), 0, len(sk.curve) - 1))
        ring = loop_outline(q[near], style.knots, style.edge)
        out.append(sk.curve[i] + ring[:, :1] * sk.frames[f, 0] + ring[:, 1:] * sk.frames[f, 1])
    return out


def bridge_code(rings: list[np.ndarray], style: Style, caps: tuple[bool, bool] = (True, True)) -> str:
    """The loops bridged, the first and last filled per ``caps``."""
    names = [f"part_loop{k + 1}" for k in range(len(rings))]
    handles = [1 if style.corners else 0] * (2 * style.knots)
    lines = [f"create_curve(name='{n}', control_points={vec(r)}, handle_type={handles}, closed=True)"
             for n, r in zip(names, rings, strict=True)]
    bridge = ("number_cuts=1, smoothness=0.0, interpolation='LINEAR'" if style.dense
              else f"number_cuts={CUTS}, smoothness=0.5, interpolation='PATH'")
    lines.append(f"bridge_edge_loops(name='part', profile_name={names}, {bridge}, fill_caps='{fill_caps(caps)}')")
    return "\n".join(lines) + "\n"


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator,
            open_ends: bool = False) -> list[Proposal]:
    """Bridge proposals (a few smooth loops, or many thin slices, on each skeleton) or [] when the points
    have no usable skeleton. The end loops are filled, unless ``open_ends`` (the points are all of the
    shape) and the points leave an end without a cap (translation.cap_options)."""
    return guarded(functools.partial(_fit, open_ends=open_ends), points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator, open_ends: bool = False) -> list[Proposal]:
    out = []
    for source, found in skeletons(p, n, rng):
        if found.closed:
            continue
        sk = recentre(p, found)
        cut = sections(p, n, sk)
        readings = [(True, True)]
        if open_ends:  # an end with a flat cap face is capped; the others as the points near them say
            size = float(np.median(np.linalg.norm(cut.q, axis=1)))
            readings = list(dict.fromkeys((a or cut.caps[0] is not None, b or cut.caps[1] is not None)
                                          for a, b in cap_options(n, cut.q, cut.s, sk, size)))
        for style in STYLES:
            rings = loops(cut, style)
            if rings is not None:
                kind = "polyline" if style.corners else "smooth"
                out += [Proposal(FAMILY, bridge_code(rings, style, caps),
                                 f"{style.count} {kind} loops on the {source} path"
                                 + (f", caps {fill_caps(caps)}" if len(readings) > 1 else ""))
                        for caps in readings]
    return out
