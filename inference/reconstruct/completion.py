"""Completion of what a partial cloud (a scan) leaves unseen: which surface directions the input never saw
(``Coverage``), how much of a program's surface no point supports (``inferred_share``), and the object's
mirror plane through the up axis with the mirrored copies of parts whose other side went unseen
(``mirror_planes``, ``mirror_completions``).

A closed surface sampled uniformly by area faces every direction ``d`` with as much projected area as it
faces ``-d`` (the divergence theorem: ``Σ max(n·d, 0) = Σ max(-n·d, 0)``). A scan breaks that balance where
it saw one side only: the underside of an object seen from above, the back of a cylinder seen from the front.
A direction whose facing area is under HIDDEN_RATIO of its opposite's was not seen, nor, once the balance is
broken somewhere, one that almost no point's normal comes near (SEEN_CONE); a candidate's surface that
faces such a direction has no points to be compared with, so the part search does not count it against the
candidate (``fit.scoring.Scorer``). A full cloud is balanced everywhere, and is scored as before.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.pointcloud import sample_surface
from shape_api.transform import transform_code

DIRECTIONS = 200  # Fibonacci directions the facing area is measured in
HIDDEN_RATIO = 0.3  # facing area under this share of the opposite direction's: that direction went unseen
MIN_HIDDEN_AREA = 0.05  # ... when the opposite direction faces at least this share of all the points
SEEN_CONE = 10.0  # degrees: in a partial cloud, a direction no point's normal comes this close to went unseen,
SPARSE = 0.07  # ... counting fewer than this share of the normals a sphere sampled evenly would have there
INFERRED_REACH = 3.0  # spacings: a surface sample with no input point this near was seen nowhere
INFERRED_SAMPLES = 1024
MIRROR_POINTS = 1500  # points the mirror planes are tested on
MIRROR_REACH = 3.0  # spacings: a reflected point this near an input point matches
MIRROR_MATCH = 0.45  # share of the reflected points that must match for the plane to be the object's
MIRROR_ANGLES = 36  # plane normals tried (half a turn about the up axis)
MIRROR_OFFSETS = 5  # plane offsets tried per normal, up to MIRROR_SHIFT of the extent from its middle
MIRROR_SHIFT = 0.02  # (a large flat face matches its reflection at any offset: the extent places the plane)
MIRROR_APART = 20.0  # degrees between the normals of two mirror planes
MIRROR_RELATIVE = 0.75  # a plane matching under this share of the best plane's match is not the object's (a
# tray's long floor matches half its reflection across planes far from its two true ones, which match fully)
MIRROR_EMPTY = 0.1  # a mirrored part is added when at most this share of its samples has input points near
MIRROR_FIT = 2.0  # sample spacings: a proper motion reproducing the reflection within this (RMS) writes the copy


@dataclass(frozen=True)
class Coverage:
    """The surface directions an input's oriented normals saw (``hidden[k]``: direction ``k`` went unseen)."""

    directions: np.ndarray
    hidden: np.ndarray

    @property
    def partial(self) -> bool:
        return bool(self.hidden.any())

    def unseen(self, normals: np.ndarray) -> np.ndarray:
        """Which of the unit ``normals`` (a candidate's surface) face a direction the input never saw."""
        if not self.partial:
            return np.zeros(len(normals), dtype=bool)
        return self.hidden[np.argmax(np.asarray(normals, dtype=np.float64) @ self.directions.T, axis=1)]


def fibonacci_directions(n: int) -> np.ndarray:
    """``n`` unit vectors spread evenly over the sphere."""
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = np.pi * (1.0 + 5 ** 0.5) * k
    r = np.sqrt(1.0 - z * z)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def coverage(normals: np.ndarray) -> Coverage:
    """The directions the cloud's outward ``normals`` saw: a direction is hidden when the points facing it
    project under HIDDEN_RATIO of the area those facing the opposite way do (and that is not a sliver)."""
    directions = fibonacci_directions(DIRECTIONS)
    cos = np.asarray(normals, dtype=np.float64) @ directions.T
    facing = np.maximum(cos, 0.0).sum(axis=0)
    away = np.maximum(-cos, 0.0).sum(axis=0)
    substantial = away >= MIN_HIDDEN_AREA * len(cos)
    unbalanced = (facing < HIDDEN_RATIO * away) & substantial
    if not unbalanced.any():
        return Coverage(directions, unbalanced)  # a closed surface: everything it faces was seen
    # the balance is a wide (cosine) lobe; where the points saw one side, what none of them faces went unseen
    near = np.count_nonzero(cos >= np.cos(np.radians(SEEN_CONE)), axis=0)
    sparse = near < SPARSE * len(cos) * (1.0 - np.cos(np.radians(SEEN_CONE))) / 2.0
    return Coverage(directions, unbalanced | sparse)


def inferred_share(vertices: np.ndarray, faces: np.ndarray, tree: cKDTree, reach: float, seed: int = 0) -> float:
    """Share of a program's surface (area samples) with no input point of ``tree`` within ``reach``: the part of
    it no point was seen on (an unseen side, a face hidden against another part), so inferred, not measured."""
    if not len(faces):
        return 0.0
    samples, _ = sample_surface(vertices, faces, INFERRED_SAMPLES, seed=seed, normals=False)
    distance, _ = tree.query(samples)
    return float(np.mean(distance > reach))


@dataclass(frozen=True)
class MirrorPlane:
    """The plane ``x·normal = offset`` and the share of the (reflected) points that matched across it."""

    normal: np.ndarray
    offset: float
    match: float

    def reflect(self, points: np.ndarray) -> np.ndarray:
        return points - 2.0 * ((points @ self.normal) - self.offset)[:, None] * self.normal


def mirror_planes(points: np.ndarray, up: np.ndarray, spacing: float, seed: int = 0) -> list[MirrorPlane]:
    """The planes through the up axis that map ``MIRROR_MATCH`` of the points or more onto points (and at least
    MIRROR_RELATIVE of the best plane's share), best first, each the best of its normals within MIRROR_APART
    degrees (a table has two: across its length and width). Tried: normals every 5° about ``up``, offsets
    across the middle of the extent along each; reflections that land where nothing was seen do not match, so
    a scan's share is below a full cloud's."""
    rng = np.random.default_rng(seed)
    few = points[rng.choice(len(points), min(len(points), MIRROR_POINTS), replace=False)]
    tree = cKDTree(points)
    up = up / np.linalg.norm(up)
    side = np.cross(up, [1.0, 0.0, 0.0] if abs(up[0]) < 0.9 else [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    other = np.cross(up, side)
    best: list[MirrorPlane] = []  # per normal
    for angle in np.pi * np.arange(MIRROR_ANGLES) / MIRROR_ANGLES:
        normal = np.cos(angle) * side + np.sin(angle) * other
        along = few @ normal
        low, high = np.percentile(along, [1.0, 99.0])
        tried = []
        for offset in (low + high) / 2 + (high - low) * np.linspace(-MIRROR_SHIFT, MIRROR_SHIFT, MIRROR_OFFSETS):
            plane = MirrorPlane(normal, float(offset), 0.0)
            distance, _ = tree.query(plane.reflect(few))
            tried.append(MirrorPlane(normal, float(offset), float(np.mean(distance <= MIRROR_REACH * spacing))))
        best.append(max(tried, key=lambda p: p.match))
    kept: list[MirrorPlane] = []
    bar = max(MIRROR_MATCH, MIRROR_RELATIVE * max(p.match for p in best))
    for plane in sorted(best, key=lambda p: -p.match):
        apart = all(abs(plane.normal @ k.normal) < np.cos(np.radians(MIRROR_APART)) for k in kept)
        if plane.match >= bar and apart:
            kept.append(plane)
    return kept


@dataclass(frozen=True)
class MirroredPart:
    """A part's mirror image across the object's plane, written as a proper motion of the part's code."""

    source: int  # index of the mirrored part
    code: str
    points: np.ndarray  # the source part's points reflected (evidence borrowed from the seen side)


def mirror_completions(plane: MirrorPlane, parts: list[tuple[str, np.ndarray, np.ndarray]],
                       tree: cKDTree, spacing: float, seed: int = 0) -> list[MirroredPart]:
    """Mirrored copies of the ``parts`` (code, part points, executed surface samples) whose image across
    ``plane`` lands where almost no input point is (the unseen side) and that a proper motion of their code
    reproduces (a box, cylinder or sphere turned half a turn about the plane normal, a shape symmetric
    across a parallel plane moved along it)."""
    out = []
    reach = MIRROR_REACH * spacing
    for k, (code, part_points, samples) in enumerate(parts):
        if not len(samples):
            continue
        image = plane.reflect(samples)
        distance, _ = tree.query(image)
        if np.mean(distance <= reach) > MIRROR_EMPTY:
            continue  # the image is (partly) seen: a part of the object is there already or none should be
        motion = _motion_for(plane, samples, image, spacing)
        if motion is None:
            continue
        R, T = motion
        out.append(MirroredPart(k, transform_code(code, R, T, 1.0), plane.reflect(part_points)))
    return out


def _motion_for(plane: MirrorPlane, samples: np.ndarray, image: np.ndarray,
                spacing: float) -> tuple[np.ndarray, np.ndarray] | None:
    """(R, T) of a proper motion taking ``samples``' surface onto its reflection ``image``, or None."""
    n = plane.normal
    centre = samples.mean(axis=0)
    mirrored_centre = plane.reflect(centre[None])[0]
    half_turn = 2.0 * np.outer(n, n) - np.eye(3)
    image_tree = cKDTree(image)
    own, _ = image_tree.query(image, k=2)  # two samplings of one surface lie about a sample spacing apart
    tolerance = MIRROR_FIT * max(float(np.median(own[:, 1])), spacing)
    for R in (half_turn, np.eye(3)):
        T = mirrored_centre - R @ centre
        moved = samples @ R.T + T
        distance, _ = image_tree.query(moved)
        if np.sqrt(np.mean(distance ** 2)) <= tolerance:
            return R, T
    return None
