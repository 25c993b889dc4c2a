"""Closed planar sweeps -> a section swept around a rectangle (``create_rectangle`` path) or a circle
(``create_circle`` path): a frame or a ring whose points lie near one plane around an empty middle. The plane
is the points' least-spread principal plane; the rectangle is the minimum-area one around the points in it,
the circle a circle fit; the path is moved to the middle of the band the points form, and the section is
read off the points in the sweep's own frame (any of the translation family's sections, open arcs too)."""

from __future__ import annotations

import numpy as np

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.families.translation import FAMILY
from inference.reconstruct.geometry.closed_form import fit_circle
from inference.reconstruct.geometry.frames import principal_axes, quat
from inference.reconstruct.geometry.skeleton import arc_length
from inference.reconstruct.literals import num, vec
from inference.reconstruct.sweeps.sections import section_calls
from inference.reconstruct.sweeps.skeleton import Skeleton, section_points

MAX_POINTS = 2000
FLAT = 0.5           # spread across the plane over the smaller in-plane extent, at most
EMPTY = 0.03         # share of the points allowed in the middle half of the loop
SAMPLES = 240        # path samples for reading sections
ANGLES = 90          # rectangle orientations tried (over 90 degrees)
CORNER = 2.0         # sections are read this many section sizes away from a rectangle's corners
MIN_BEVEL = 0.03     # rounded corners smaller than this share of the rectangle's short side count as sharp
OTHER_PATH = 2.0     # a path whose band strays this much more than the other's is not proposed
WANDER_BINS = 24
SECTIONS = 2         # best sections proposed per path


def _frame(rows: np.ndarray) -> np.ndarray:
    """Columns (in-plane X, in-plane Y, normal), right-handed."""
    m = rows.T.copy()
    if np.linalg.det(m) < 0:
        m[:, 1] *= -1
    return m


def _skeleton(local: np.ndarray, centre: np.ndarray, m: np.ndarray) -> Skeleton:
    """The closed path ``local`` (in-plane coordinates, z = 0) in world coordinates with the sweep's frames:
    profile X = T x normal, Y = X x T."""
    world = centre + local @ m.T
    t = np.roll(world, -1, axis=0) - np.roll(world, 1, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
    x = np.cross(t, m[:, 2])
    x /= np.maximum(np.linalg.norm(x, axis=1, keepdims=True), 1e-12)
    return Skeleton(world, True, np.stack([x, np.cross(x, t)], axis=1), arc_length(world))


def _rectangle(width: float, length: float) -> np.ndarray:
    """Samples of the path create_rectangle makes: from (-w/2, l/2) clockwise."""
    corners = np.array([[-width / 2, length / 2], [width / 2, length / 2], [width / 2, -length / 2],
                        [-width / 2, -length / 2], [-width / 2, length / 2]])
    s = arc_length(np.column_stack([corners, np.zeros(5)]))
    at = np.linspace(0, s[-1], SAMPLES, endpoint=False)
    return np.column_stack([np.interp(at, s, corners[:, 0]), np.interp(at, s, corners[:, 1]), np.zeros(SAMPLES)])


def _circle(radius: float) -> np.ndarray:
    """Samples of the path create_circle makes: counter-clockwise from +X."""
    a = np.linspace(0, 2 * np.pi, SAMPLES, endpoint=False)
    return np.column_stack([radius * np.cos(a), radius * np.sin(a), np.zeros(SAMPLES)])


def _offset(p: np.ndarray, sk: Skeleton) -> np.ndarray:
    """How far (profile X, Y) the middle of the sections lies from the path, over the whole loop."""
    q, _ = section_points(p, sk)
    return (np.percentile(q, 2, axis=0) + np.percentile(q, 98, axis=0)) / 2


def _wander(p: np.ndarray, sk: Skeleton) -> float:
    """How far the band's middle strays from the path across it (median over stretches of the path), over
    the band's width: a path of the wrong shape cuts across the band."""
    q, at = section_points(p, sk)
    k = np.minimum((at / sk.s[-1] * WANDER_BINS).astype(int), WANDER_BINS - 1)
    mids = [(q[k == b, 0].min() + q[k == b, 0].max()) / 2 for b in range(WANDER_BINS) if (k == b).sum() >= 5]
    return float(np.median(np.abs(mids))) / max(float(np.ptp(q[:, 0])), 1e-9) if mids else np.inf


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    """Rectangle- and circle-path sweeps for a flat loop around an empty middle, or []."""
    return guarded(_fit, points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator) -> list[Proposal]:
    c, axes, _ = principal_axes(p)
    uv = (p - c) @ axes[:2].T
    across = np.ptp((p - c) @ axes[2])
    if across > FLAT * float(np.min(np.ptp(uv, axis=0))):
        return []
    paths = []
    for kind, (centre2, local, m) in (("rectangle", _rectangle_fit(uv, axes)), ("circle", _circle_fit(uv, axes))):
        centre = c + centre2 @ axes[:2]
        rel = (p - centre) @ m
        if np.mean(_inside_middle(kind, rel[:, :2], local)) > EMPTY:
            continue
        # the path to the middle of the band: along profile X (in the plane) and Y (the normal)
        sk = _skeleton(_path(kind, local), centre, m)
        dx, dy = _offset(p, sk)
        inward = float(np.sign(np.mean(np.einsum("ij,ij->i", sk.frames[:, 0], centre - sk.curve))))
        local = _shrunk(kind, local, inward * dx)
        centre = centre + m[:, 2] * dy * float(np.sign(np.mean(sk.frames[:, 1] @ m[:, 2])))
        sk = _skeleton(_path(kind, local), centre, m)
        paths.append((_wander(p, sk), kind, local, centre, m, rel, inward, sk))
    out = []
    for spread, kind, local, centre, m, rel, inward, sk in paths:
        if spread > OTHER_PATH * min(e[0] for e in paths) + 0.05:  # the other path follows the band far better
            continue
        q, at = section_points(p, sk)
        variants: list[tuple[float | None, np.ndarray]] = [(None, q)]
        if kind == "rectangle":  # sections are read away from the corners, where the sweep mitres them
            corners = np.array([0.0, local[0], local[0] + local[1], 2 * local[0] + local[1], sk.s[-1]])
            away = np.min(np.abs(at[:, None] - corners[None]), axis=1) > CORNER * float(np.median(
                np.linalg.norm(q, axis=1)))
            q = q[away] if away.sum() > 30 else q
            # a VECTOR corner sets the profile square to its bisector, unstretched: along the sides between
            # two right-angled corners the profile's X (in the plane) is cos 45 degrees of its own
            variants = [(None, q * np.array([np.sqrt(2.0), 1.0]))]
            bevel = _bevel(rel[:, :2], local, float(np.percentile(-inward * q[:, 0], 99)))
            if bevel is not None:  # rounded corners keep the profile's size; the rounded path runs the other
                variants.append((bevel, q * np.array([-1.0, 1.0])))  # way round, which mirrors profile X
        for bevel, sections in variants:
            for _, section, profile in section_calls(sections)[:SECTIONS]:
                out.append(Proposal(FAMILY, f"{profile}\n{_path_call(kind, local, centre, m, bevel)}\n",
                                    f"{kind} loop{' (bevelled)' if bevel else ''}, {section} section"))
    return out


def _bevel(rel: np.ndarray, local: np.ndarray, outward: float) -> float | None:
    """The radius of a rectangle path's rounded corners (``bevel_width``) from how far short of a sharp
    corner the points reach along the diagonals (a round corner of radius b falls short by b (sqrt 2 - 1)),
    or None when the corners are sharp; ``outward`` is how far the profile reaches out of the path."""
    reach = [np.percentile(rel[(rel[:, 0] * sx > 0) & (rel[:, 1] * sy > 0)] @ np.array([sx, sy]) / np.sqrt(2), 99.5)
             for sx in (-1.0, 1.0) for sy in (-1.0, 1.0)]
    sharp = float(np.sum(local)) / (2 * np.sqrt(2)) + outward
    radius = (sharp - float(np.median(reach))) / (np.sqrt(2) - 1)
    return radius if MIN_BEVEL * float(np.min(local)) < radius < float(np.min(local)) / 2 else None


def _rectangle_fit(uv: np.ndarray, axes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centre in the plane, (width, length), frame columns) of the minimum-area rectangle around ``uv``."""
    few = uv[:: max(1, len(uv) // 500)]

    def turned(a: float) -> np.ndarray:
        return few @ np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])

    angle = min(np.linspace(0, np.pi / 2, ANGLES, endpoint=False), key=lambda a: float(np.prod(np.ptp(turned(a), 0))))
    rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    r = uv @ rot
    lo, hi = np.percentile(r, 0.5, axis=0), np.percentile(r, 99.5, axis=0)
    rows = np.vstack([rot.T @ axes[:2], axes[2:3]])
    return ((lo + hi) / 2) @ rot.T, hi - lo, _frame(rows)


def _circle_fit(uv: np.ndarray, axes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    centre, radius = fit_circle(uv)
    return centre, np.array([radius]), _frame(axes)


def _path(kind: str, local: np.ndarray) -> np.ndarray:
    return _rectangle(*local) if kind == "rectangle" else _circle(float(local[0]))


def _shrunk(kind: str, local: np.ndarray, inward: float) -> np.ndarray:
    """The path's size moved ``inward`` (negative: outward) on every side."""
    return np.maximum(local - 2 * inward if kind == "rectangle" else local - inward, 1e-3)


def _inside_middle(kind: str, rel: np.ndarray, local: np.ndarray) -> np.ndarray:
    """Which in-plane points lie in the middle half of the loop (a frame or a ring leaves it empty)."""
    if kind == "rectangle":
        return np.all(np.abs(rel) < local / 4, axis=1)
    return np.linalg.norm(rel, axis=1) < float(local[0]) / 2


def _path_call(kind: str, local: np.ndarray, centre: np.ndarray, m: np.ndarray, bevel: float | None) -> str:
    placement = f"location={vec(centre)}, rotation={quat(m)}, thickness=0.0, fill_caps='none'"
    if kind == "rectangle":
        rounded = "" if bevel is None else f", bevel_width={num(bevel)}"
        return (f"create_rectangle(name='part', profile_name='part_section', width={num(local[0])}, "
                f"length={num(local[1])}, {placement}{rounded})")
    return f"create_circle(name='part', profile_name='part_section', radius={num(local[0])}, {placement})"
