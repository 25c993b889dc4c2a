"""Bridged loops -> ``bridge_edge_loops`` of 3-6 closed sections: the sweep skeleton of the translation
proposer, sections sliced across it at even steps (the first and last at the ends), each a polar outline in the
path's frame (so the loops start at matching angles), written as closed AUTO curves and bridged with caps."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from inference.reconstruct.families.base import Proposal
from inference.reconstruct.families.fitting import guarded, vec
from inference.reconstruct.families.translation import Skeleton, recentre, section_points, skeletons

FAMILY = "bridge_loop"
MAX_POINTS = 1500
LOOPS = (2, 3, 5)
KNOTS = 8
CUTS = 8
DENSE_LOOPS = 9
DENSE_KNOTS = 24
DENSE_EDGE = 50   # thin slices: the sectors' median distance is the surface
CAP_FACING = 0.8    # normal . outward tangent of a point that may be on an end's cap ...
CAP_SAME = np.cos(np.radians(12.0))  # ... then within this angle of the cap points' mean normal ...
CAP_PLANE = 0.01    # ... and this close (part sizes) to their plane
CAP_POINTS = 20
CAP_EDGE = 99       # percentile of a cap's points' distance that is its outline


def loop_outline(q: np.ndarray, knots: int, edge: float = 95) -> np.ndarray:
    """Polar outline of 2D section points: the far edge (the ``edge`` percentile of the distance) of each
    of ``knots`` sectors from profile +X."""
    ang = np.mod(np.arctan2(q[:, 1], q[:, 0]) + np.pi / knots, 2 * np.pi)
    r = np.linalg.norm(q, axis=1)
    bins = np.minimum((ang / (2 * np.pi) * knots).astype(int), knots - 1)
    fallback = float(np.percentile(r, 90)) if len(r) else 0.0
    rr = np.array([np.percentile(r[bins == b], edge) if (bins == b).sum() >= 3 else fallback for b in range(knots)])
    a = np.arange(knots) * 2 * np.pi / knots
    return np.stack([rr * np.cos(a), rr * np.sin(a)], axis=1)


def cap_loop(p: np.ndarray, n: np.ndarray, near: np.ndarray, outward: np.ndarray, frame: np.ndarray,
             knots: int = KNOTS) -> tuple[np.ndarray, np.ndarray] | None:
    """The loop around an end's cap (a filled end loop is a flat face): among the points near the end, those
    facing out of it, narrowed to the commonest normal direction and to one plane; their outline in that
    plane, and which points are on the cap. None without such a face."""
    facing = near & (n @ outward > CAP_FACING)
    if facing.sum() < CAP_POINTS:
        return None
    few = n[facing][:: max(1, int(facing.sum()) // 300)]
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
    ring = loop_outline(np.stack([(cap - centre) @ u, (cap - centre) @ v], axis=1), knots, CAP_EDGE)
    return centre + ring[:, :1] * u + ring[:, 1:] * v, flat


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


# A few smooth loops (the loops of a hand-made bridge) and many polyline loops (any outline, corners kept).
STYLES = tuple(Style(c) for c in LOOPS) + (Style(DENSE_LOOPS, KNOTS + 4, DENSE_EDGE),
                                          Style(DENSE_LOOPS, DENSE_KNOTS, DENSE_EDGE, corners=True))


def _end_caps(p: np.ndarray, n: np.ndarray, sk: Skeleton, s: np.ndarray,
              knots: int) -> list[tuple[np.ndarray, np.ndarray] | None]:
    """The cap loop of each end of the path (None where an end has no flat face) with its points' mask."""
    length = float(sk.s[-1])
    caps = []
    for start in (True, False):
        # out of the part at this end: from the other half's points to this half's (the path's own ends turn
        # with the caps); the frame from a quarter inside
        half = s <= length / 2 if start else s >= length / 2
        outward = p[half].mean(axis=0) - p[~half].mean(axis=0)
        outward /= max(np.linalg.norm(outward), 1e-12)
        f = int(np.clip(np.searchsorted(sk.s, length / 4 if start else 3 * length / 4), 0, len(sk.curve) - 1))
        caps.append(cap_loop(p, n, half, outward, sk.frames[f], knots))  # the whole half: a tilted cap is long
    return caps


def loops(p: np.ndarray, n: np.ndarray, sk: Skeleton, style: Style) -> list[np.ndarray] | None:
    """``style.count`` world-space loops across the path at even steps (the end loops on the caps where the
    ends have flat faces, the others between the caps), or None when a section has too few points."""
    q, s = section_points(p, sk)
    length = float(sk.s[-1])
    caps = _end_caps(p, n, sk, s, style.knots)
    # Slices start beyond a cap's points (a tilted cap reaches into the path): their far edge along it.
    first = float(np.percentile(s[caps[0][1]], 98)) if caps[0] is not None else 0.0
    last = float(np.percentile(s[caps[1][1]], 2)) if caps[1] is not None else length
    if not last > first:
        first, last = 0.0, length
    count = style.count
    window = (last - first) / (2 * (count - 1))
    out = []
    for k, at in enumerate(np.linspace(first, last, count)):
        if k in (0, count - 1) and caps[0 if k == 0 else 1] is not None:
            out.append(caps[0 if k == 0 else 1][0])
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


def bridge_code(rings: list[np.ndarray], style: Style) -> str:
    names = [f"part_loop{k + 1}" for k in range(len(rings))]
    handles = [1 if style.corners else 0] * (2 * style.knots)
    lines = [f"create_curve(name='{n}', control_points={vec(r)}, handle_type={handles}, closed=True)"
             for n, r in zip(names, rings, strict=True)]
    bridge = ("number_cuts=1, smoothness=0.0, interpolation='LINEAR'" if style.dense
              else f"number_cuts={CUTS}, smoothness=0.5, interpolation='PATH'")
    lines.append(f"bridge_edge_loops(name='part', profile_name={names}, {bridge}, fill_caps='both')")
    return "\n".join(lines) + "\n"


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    """Bridge proposals (a few smooth loops, or many polyline loops, on each skeleton) or [] when the points
    have no usable skeleton."""
    return guarded(_fit, points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator) -> list[Proposal]:
    out = []
    for source, found in skeletons(p, n, rng):
        if found.closed:
            continue
        sk = recentre(p, found)
        for style in STYLES:
            rings = loops(p, n, sk, style)
            if rings is not None:
                kind = "polyline" if style.corners else "smooth"
                out.append(Proposal(FAMILY, bridge_code(rings, style),
                                    f"{style.count} {kind} loops on the {source} path"))
    return out
