"""Sweeps -> ``create_curve`` (or ``create_arc_by_3Dpoints``) with a profile: the path and its knots
(``sweeps.skeleton``), the best cross-sections read along it (``sweeps.sections``), each end capped or left open
by what its points show, and the sweep call with a per-knot radius from the section size along the path."""

from __future__ import annotations

import functools

import numpy as np

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.geometry.skeleton import arc_length
from inference.reconstruct.literals import num, vec
from inference.reconstruct.sweeps.sections import profiles, read_sections
from inference.reconstruct.sweeps.skeleton import (
    Skeleton,
    arc_path,
    arc_skeleton,
    path_knots,
    polyline_skeleton,
    recentre,
    section_points,
    sharpen,
    skeletons,
)

FAMILY = "translation"
MAX_POINTS = 1500
CAP_FACING = 0.8  # a point whose normal is this close to the path's tangent at an end may lie on a cap ...
CAP_FLAT = 0.95   # ... and does when this close (a cap is square to the path; a wall beyond a bend is not)
CAP_SHARE = 0.05  # an end is capped when cap points are this share of those within a section size of it
CAP_SECTORS = 16  # an end is open only when also under CAP_INSIDE of its points lie inside half their polar
CAP_INSIDE = 0.02  # sector's edge (an open tube's points are all on its wall; a curved cap's fill the inside)


def _codes(count: int, closed: bool, corners: bool) -> list[int]:
    """VECTOR knots (a polyline) or AUTO knots (a smooth Bezier; open ends VECTOR)."""
    if corners:
        return [1] * (2 * count)
    return [0] * (2 * count) if closed else [1, 1] + [0] * (2 * count - 4) + [1, 1]


def cap_options(n: np.ndarray, q: np.ndarray, s: np.ndarray, sk: Skeleton, size: float) -> list[tuple[bool, bool]]:
    """The (start capped, end capped) readings of a sweep's ends, likeliest first, from the points' normals
    ``n``, section coordinates ``q`` and arc lengths ``s``. An end is open only when the points within a
    section size of it show no cap: under CAP_SHARE of them face along the path within CAP_FACING and under
    CAP_INSIDE lie inside the section's wall (an open tube's rim); a closed input gets closed ends. An end
    whose points face along the path only within CAP_FACING (a wall just past a bend, a cap at a slant) is
    read both ways (the executions decide; two such ends together, so there are at most two readings)."""
    if sk.closed:
        return [(False, False)]
    length = float(sk.s[-1])
    ends = []
    for near, t in ((s <= size, sk.curve[1] - sk.curve[0]), (s >= length - size, sk.curve[-1] - sk.curve[-2])):
        along = np.abs(n[near] @ (t / max(float(np.linalg.norm(t)), 1e-12)))
        least = max(3, CAP_SHARE * near.sum())
        if (along > CAP_FLAT).sum() >= least or _inside_share(q[near]) >= CAP_INSIDE:
            ends.append((True,))
        else:
            ends.append((False,) if (along > CAP_FACING).sum() < least else (True, False))
    return list(dict.fromkeys((ends[0][k % len(ends[0])], ends[1][k % len(ends[1])]) for k in range(2)))


def _inside_share(q: np.ndarray) -> float:
    """The share of 2D section points nearer the path than half the 90th-percentile distance of their polar
    sector (of CAP_SECTORS)."""
    if len(q) < CAP_SECTORS:
        return 1.0
    r = np.linalg.norm(q, axis=1)
    sector = np.minimum((np.mod(np.arctan2(q[:, 1], q[:, 0]), 2 * np.pi) / (2 * np.pi) * CAP_SECTORS).astype(int),
                        CAP_SECTORS - 1)
    edge = np.array([np.percentile(r[sector == k], 90) if (sector == k).sum() >= 3 else np.percentile(r, 90)
                     for k in range(CAP_SECTORS)])
    return float(np.mean(r < 0.5 * edge[sector]))


def fill_caps(caps: tuple[bool, bool]) -> str:
    """The ``fill_caps`` argument for (start capped, end capped)."""
    return {(True, True): "both", (True, False): "start", (False, True): "end", (False, False): "none"}[caps]


def sweep_code(section: str, knots: np.ndarray, radii: np.ndarray, codes: list[int], closed: bool,
               open_section: bool = False, thickness: float = 0.0, caps: tuple[bool, bool] = (True, True)) -> str:
    """``section`` swept along the path through ``knots``, its ends capped per ``caps`` (start, end) unless
    the path is closed or the section open."""
    caps = "none" if closed or open_section else fill_caps(caps)
    return (f"{section}\ncreate_curve(name='part', profile_name='part_section', control_points={vec(knots)}, "
            f"points_radius={vec(np.round(radii, 3))}, handle_type={codes}, closed={closed}, "
            f"thickness={num(thickness)}, fill_caps='{caps}')\n")


def arc_sweep_code(section: str, ends: np.ndarray, radii: np.ndarray, open_section: bool = False,
                   thickness: float = 0.0, caps: tuple[bool, bool] = (True, True)) -> str:
    """``section`` swept along the circular arc through ``ends`` (start, middle, end; the call runs from its
    third point to its first, the radii and ``caps`` (start, end) in that order)."""
    caps = "none" if open_section else fill_caps(caps)
    return (f"{section}\ncreate_arc_by_3Dpoints(name='part', profile_name='part_section', "
            f"control_points={vec(ends[::-1])}, points_radius={vec(np.round(radii, 3))}, "
            f"thickness={num(thickness)}, fill_caps='{caps}')\n")


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator,
            open_ends: bool = False) -> list[Proposal]:
    """Sweep proposals (circle / rectangle / outline section on the fitted path) or [] when the points have
    no curve skeleton longer than their section. With ``open_ends`` (the points are all of the shape) an
    end the points leave uncapped is left open (see cap_options); otherwise a closed section's sweep is
    capped at both ends (a part's bare end in an object is where it meets another part)."""
    return guarded(functools.partial(_fit, open_ends=open_ends), points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator, open_ends: bool = False) -> list[Proposal]:
    return [prop for source, sk in skeletons(p, n, rng) for prop in _sweeps(p, n, sk, source, open_ends)]


def _sweeps(p: np.ndarray, n: np.ndarray, sk: Skeleton, source: str, open_ends: bool) -> list[Proposal]:
    sk = recentre(p, sk)
    q, s = section_points(p, sk)
    size = float(np.median(np.linalg.norm(q, axis=1)))
    readings = cap_options(n, q, s, sk, size) if open_ends else [(True, True)]
    out = []
    for corners in (True, False):
        idx = path_knots(sk, size, 0.5 if corners else 0.25)
        knots = sharpen(sk.curve, idx, sk.closed) if corners else sk.curve[idx]
        path = polyline_skeleton(knots, sk.closed)
        knot_s = arc_length(np.concatenate([knots, knots[:1]]) if sk.closed else knots)[:len(knots)]
        radii, shape = read_sections(p, path, knot_s, size)
        codes = _codes(len(knots), sk.closed, corners)
        out += [Proposal(FAMILY, sweep_code(call, knots, radii, codes, sk.closed, kind.startswith("arc"), thick, caps),
                         f"{source} path, {kind} section, {len(knots)} {'VECTOR' if corners else 'AUTO'} "
                         f"knots{' closed' if sk.closed else ''}{_caps_note(caps, readings, kind)}")
                for kind, call, thick in profiles(shape, 2 if corners else 1)  # a smooth path: its best only
                for caps in _readings(readings, kind)]
    ends = None if sk.closed else arc_path(sk.curve, size)
    if ends is not None:
        path = arc_skeleton(ends)
        radii, shape = read_sections(p, path, np.array([0.0, path.s[-1]]), size)
        out += [Proposal(FAMILY, arc_sweep_code(call, ends, radii, kind.startswith("arc"), thick, caps),
                         f"{source} path, {kind} section, circular arc{_caps_note(caps, readings, kind)}")
                for kind, call, thick in profiles(shape) for caps in _readings(readings, kind)]
    return out


def _readings(readings: list[tuple[bool, bool]], kind: str) -> list[tuple[bool, bool]]:
    """The cap readings a section of ``kind`` is proposed with (an open arc has no caps to fill)."""
    return readings[:1] if kind.startswith("arc") else readings


def _caps_note(caps: tuple[bool, bool], readings: list[tuple[bool, bool]], kind: str) -> str:
    return f", caps {fill_caps(caps)}" if len(_readings(readings, kind)) > 1 else ""
