"""Which signed axis of an object's points is up: the suggestion, its confidence and the evidence behind it.

Each of the six signed axes is tried as up, the object resting on the plane below it:

* **support** — the points on that plane (a thin slab at the bottom; facing along the axis when normals are known):
  the object stands only when its centre of mass (the points' mean) lies over their convex hull, and that hull
  covers a real share of the object's footprint (a cylinder on its side touches along a line and rolls);
* **what touches** — separate small contacts (feet, legs) are a strong sign of the bottom; a full flat face a
  weaker one, the larger the better; a ring (a rim) a weak one;
* **what is on top** — seen from the other side the same way: feet on top mean upside down; a rim (an open
  container) or a small top (a bottle, a backrest) agree with the axis;
* **the file format's convention** — glTF is Y-up by its specification, OBJ usually, STL and PLY often Z-up.

No Qt here: the studio and the command line use it alike.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

AXES = ("y", "-y", "z", "-z", "x", "-x")  # the engine's names (inference.reconstruct.inputs.UP_ROTATIONS)
FORMAT_CONVENTION = {  # suffix -> (up axis, weight, why)
    ".glb": ("y", 1.0, "glTF files are Y-up by the format's specification"),
    ".gltf": ("y", 1.0, "glTF files are Y-up by the format's specification"),
    ".obj": ("y", 0.75, "OBJ files are usually Y-up"),
    ".stl": ("z", 0.5, "STL files are often Z-up (CAD, slicers)"),
    ".ply": ("z", 0.5, "PLY files are often Z-up (scanners, MeshLab)"),
}
SLAB = 0.005  # the support plane's slab: this share of the height ...
SLAB_DIAGONAL = 0.002  # ... but at least this share of the diagonal (noise)
FLAT_COS = np.cos(np.radians(30.0))  # a point with a normal known touches the plane when it faces along the axis
MIN_CONTACT_POINTS = 6  # a support plane holds at least this many points ...
MIN_CONTACT_SHARE = 0.001  # ... and this share of them (a slab through a volume of points holds a few)
MIN_SUPPORT = 0.15  # the contact's hull must cover this share of the footprint ...
MIN_MARGIN = 0.02  # ... with the centre of mass this far inside it (share of the footprint's size)
CORE = 0.6  # a contact is "full" when its hull, shrunk to this size about its centre, is mostly covered
FULL_CORE = 0.5
GRID = 16  # cells along the contact's longer side, for coverage and separate clusters
RIM_SAMPLES, RIM_NEAR, RIM_SHARE = 64, 0.15, 0.6  # a contact with points near 60 % of its hull's outline is a rim
MIN_KIND_POINTS = 12  # fewer contact points than this say nothing about what touches (a sparse cloud's rim)
BASE_SCORE = {"feet": 3.0, "full": 1.0, "ring": 0.0, "small": 0.0, "sparse": 0.0}
TOP_SCORE = {"feet": -3.0, "full": 0.0, "ring": 0.5, "small": 0.5, "sparse": 0.0}
TIPS_OVER = -3.0
AREA_WEIGHT = 1.0
BASE_WORDS = {"feet": "rests on {n} separate contacts (feet, legs)", "full": "rests on a full flat face",
              "ring": "rests on a rim", "small": "touches the plane at a line or a point",
              "sparse": "rests on a few points"}
TOP_WORDS = {"feet": "has feet on top (upside down?)", "full": "has a flat top", "ring": "is open on top (a rim)",
             "small": "narrows upwards", "sparse": "has few points on top"}


def axis_label(axis: str) -> str:
    """``"-z"`` → ``"−Z"``, ``"y"`` → ``"+Y"``."""
    return ("−" if axis.startswith("-") else "+") + axis.lstrip("+-").upper()


def axis_vector(axis: str) -> np.ndarray:
    """The unit vector of a signed axis name (``"y"``, ``"-z"``, ``"+x"``)."""
    key = axis.strip().lower()
    name = key.lstrip("+-")
    if name not in ("x", "y", "z"):
        raise ValueError(f"up axis {axis!r} is not one of {', '.join(AXES)}")
    return np.eye(3)["xyz".index(name)] * (-1.0 if key.startswith("-") else 1.0)


@dataclass(frozen=True)
class Contact:
    """What the object touches the plane below with, seen along one signed axis."""

    kind: str  # "feet", "full", "ring", "small" or "sparse"
    clusters: int
    area: float  # covered area (the grid's occupied cells)
    stable: bool  # the centre of mass is over the contact's hull, which covers a real share of the footprint


@dataclass(frozen=True)
class UpSuggestion:
    axis: str  # one of AXES
    confidence: float  # 0..1: the suggestion's share of the evidence against the other five axes
    evidence: tuple[str, ...]
    scores: dict[str, float] = field(default_factory=dict)

    @property
    def label(self) -> str:
        return axis_label(self.axis)

    def describe(self) -> str:
        """One line: ``+Z (84 %): rests on 4 separate feet; …``."""
        return f"{self.label} ({self.confidence:.0%}): " + "; ".join(self.evidence)


def _hull(points2d: np.ndarray):
    from scipy.spatial import ConvexHull, QhullError

    if len(points2d) < 3:
        return None
    try:
        return ConvexHull(points2d)
    except QhullError:  # collinear or coincident: a line or a point
        return None


def _contact(points: np.ndarray, normals: np.ndarray | None, axis: str) -> Contact:
    index, sign = "xyz".index(axis.lstrip("-")), (-1.0 if axis.startswith("-") else 1.0)
    height = points[:, index] * sign
    extent = np.ptp(points, axis=0)
    slab = max(SLAB * float(np.ptp(height)), SLAB_DIAGONAL * float(np.linalg.norm(extent)))
    touching = height - height.min() <= slab
    if normals is not None:
        touching &= np.abs(normals[:, index]) >= FLAT_COS
    others = [k for k in range(3) if k != index]
    flat = points[touching][:, others]
    footprint = float(extent[others[0]] * extent[others[1]])
    hull = _hull(flat) if len(flat) >= max(MIN_CONTACT_POINTS, MIN_CONTACT_SHARE * len(points)) else None
    if hull is None or footprint <= 0 or hull.volume < MIN_SUPPORT * footprint:
        return Contact("small", 1, 0.0, False)
    centre = points[:, others].mean(axis=0)
    margin = -float(np.max(hull.equations[:, :2] @ centre + hull.equations[:, 2]))
    stable = margin >= MIN_MARGIN * np.sqrt(footprint)
    covered, core, clusters, cell = _coverage(flat, hull)
    area = float(covered.sum()) * cell * cell
    if len(flat) < MIN_KIND_POINTS:
        kind = "sparse"
    elif core >= FULL_CORE:
        kind = "full"
    elif clusters >= 2 and _rim_share(flat, hull) < RIM_SHARE:  # separate contacts, not a sparse rim's arcs
        kind = "feet"
    else:
        kind = "ring"
    return Contact(kind, clusters, area, stable)


def _coverage(flat: np.ndarray, hull) -> tuple[np.ndarray, float, int, float]:
    """The grid of cells the contact points cover, the covered share of the hull's core, the number of separate
    clusters (cells touching across one empty cell count as one) and the cell's size."""
    from scipy import ndimage
    from scipy.spatial import Delaunay

    low, high = flat.min(axis=0), flat.max(axis=0)
    cell = float(np.max(high - low)) / GRID
    covered = _covered(flat, low, high, cell)
    # cells of at least twice the contact's own point spacing (its points over the area they cover), so that a
    # densely sampled face reads as covered and sparse points as what they are
    spacing = np.sqrt(covered.sum() * cell * cell / len(flat))
    if 2.0 * spacing > cell:
        cell = 2.0 * spacing
        covered = _covered(flat, low, high, cell)
    shape = covered.shape
    corners = flat[hull.vertices]
    middle = corners.mean(axis=0)
    core = Delaunay(middle + CORE * (corners - middle))
    centres = low + (np.stack(np.indices(shape), axis=-1).reshape(-1, 2) + 0.5) * cell
    inside = core.find_simplex(centres) >= 0
    core_share = float(covered.reshape(-1)[inside].mean()) if inside.any() else 1.0
    _, clusters = ndimage.label(ndimage.binary_dilation(covered), structure=np.ones((3, 3)))
    return covered, core_share, int(clusters), cell


def _rim_share(flat: np.ndarray, hull) -> float:
    """The share of the hull's outline that has contact points near it: a rim (however sparse) runs all along it,
    feet only at its corners."""
    from scipy.spatial import cKDTree

    corners = flat[hull.vertices]
    edges = np.roll(corners, -1, axis=0) - corners
    lengths = np.linalg.norm(edges, axis=1)
    along = np.linspace(0.0, lengths.sum(), RIM_SAMPLES, endpoint=False)
    edge = np.minimum(np.searchsorted(np.cumsum(lengths), along, side="right"), len(corners) - 1)
    start = np.concatenate([[0.0], np.cumsum(lengths)[:-1]])[edge]
    samples = corners[edge] + edges[edge] * ((along - start) / np.maximum(lengths[edge], 1e-300))[:, None]
    near = cKDTree(flat).query(samples)[0] <= RIM_NEAR * np.sqrt(hull.volume)
    return float(near.mean())


def _covered(flat: np.ndarray, low: np.ndarray, high: np.ndarray, cell: float) -> np.ndarray:
    shape = np.maximum(np.ceil((high - low) / cell).astype(int), 1)
    index = np.minimum(((flat - low) / cell).astype(int), shape - 1)
    covered = np.zeros(shape, dtype=bool)
    covered[index[:, 0], index[:, 1]] = True
    return covered


def _by_extents(points: np.ndarray) -> str:
    """With no support found anywhere: the longest axis of a tall object (1.6 times the next), the shortest of a
    flat one (half the next), else +Y as scripts are written."""
    extent = np.ptp(points, axis=0)
    order = np.argsort(extent)
    small, middle, large = extent[order]
    if large > 1.6 * middle:
        return "xyz"[order[2]]
    if middle > 2.0 * max(small, 1e-30):
        return "xyz"[order[0]]
    return "y"


def suggest_up(points: np.ndarray, normals: np.ndarray | None = None,
               source: str | Path | None = None) -> UpSuggestion:
    """The likely up axis of ``points`` ((N, 3), any units), from their geometry (``normals`` sharpen the support
    plane) and the convention of the file they came from (``source``'s suffix), with the evidence."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    nrm = None if normals is None else np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    if nrm is not None and nrm.shape != pts.shape:
        raise ValueError(f"normals have shape {nrm.shape}, points {pts.shape}")
    convention = FORMAT_CONVENTION.get(Path(source).suffix.lower()) if source is not None else None
    if len(pts) < 4 or not np.all(np.isfinite(pts)):
        return UpSuggestion(convention[0] if convention else "y", 0.0, ("too few usable points to tell",))
    contacts = {axis: _contact(pts, nrm, axis) for axis in AXES}
    largest = max(c.area for c in contacts.values()) or 1.0
    scores: dict[str, float] = {}
    for axis, contact in contacts.items():
        top = contacts[axis[1:] if axis.startswith("-") else "-" + axis]
        score = BASE_SCORE[contact.kind] + TOP_SCORE[top.kind] + AREA_WEIGHT * contact.area / largest
        if not contact.stable:
            score = TIPS_OVER
        if convention is not None and axis == convention[0]:
            score += convention[1]
        scores[axis] = score
    if max(scores.values()) <= TIPS_OVER + (convention[1] if convention else 0.0):
        axis = convention[0] if convention else _by_extents(pts)
        why = [convention[2]] if convention else ["the object's proportions (tall or flat)"]
        return UpSuggestion(axis, 0.0, ("no side it stands on steadily", *why), scores)
    best = max(scores, key=scores.get)
    weights = np.exp(np.array(list(scores.values())) - scores[best])
    base, top = contacts[best], contacts[best[1:] if best.startswith("-") else "-" + best]
    evidence = [BASE_WORDS[base.kind].format(n=base.clusters) + ", its centre of mass over them"
                if base.kind == "feet" else BASE_WORDS[base.kind] + ", its centre of mass over it",
                TOP_WORDS[top.kind]]
    if convention is not None:
        evidence.append(convention[2] + ("" if convention[0] == best else f", but the shape says {axis_label(best)}"))
    return UpSuggestion(best, float(1.0 / weights.sum()), tuple(evidence), scores)
