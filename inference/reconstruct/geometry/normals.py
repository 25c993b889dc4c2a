"""The engine's one normal estimate for a cloud that comes without normals, and its measure of the cloud's noise.

Estimation is robust to a scan's noise and stray points: the neighbourhood grows with the measured noise
(from NORMAL_NEIGHBOURS up to MAX_NEIGHBOURS points, the smallest whose radius is NOISE_RADII noise deviations),
and each plane is a weighted PCA, reweighted twice so that points off the local plane (noise tails, the other
side of an edge) count less.

Orientation needs no closed surface: the signs are propagated along a minimum spanning tree of surface
neighbours (links weighted by how much the normals turn, none across a gap), and each tree's overall sign is
voted by the viewpoints when they are known (points seen head-on also face their sensor on their own). Else
virtual cameras all round the cloud vote (a point a camera sees faces it), for each tree whose votes agree
(a whole surface: the underside of a table top faces the cameras below it, wherever the hull runs); a tree
they split (a sheet seen from both sides, or a scan's inside seen through its missing back) falls back on a
convexity prior: points on the convex hull face out of it, and a tree with none of those faces away from its
wider neighbourhoods' centres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import breadth_first_order, connected_components, minimum_spanning_tree
from scipy.spatial import ConvexHull, QhullError, cKDTree

from inference.reconstruct.completion import coverage
from inference.scan import visible

NORMAL_NEIGHBOURS = 16
MAX_NEIGHBOURS = 48
WIDE_NEIGHBOURS = 64  # the wider neighbourhood whose centre a point off the hull faces away from
NOISE_RADII = 12.0  # the neighbourhood radius in noise deviations: a plane then tilts by about 1/12 rad of noise
REWEIGHTS = 2
RESIDUAL_SCALE = 2.0  # noise deviations at which a neighbour's weight has fallen to 1/e
TREE_NEIGHBOURS = 10  # neighbours each point links to in the orientation graph
TANGENT_SLOPE = 0.6  # a link leaving the tangent plane steeper than this (beyond the noise) crosses a gap
HULL_POINTS = 1000  # the hull is taken of a seeded subset (its facets are compared with every point)
HULL_NOISES = 3.0  # a point within this many noise deviations (or one spacing) of the convex hull is on it
SMOOTH_COS = 0.9  # links turning more than about 25 degrees carry no sign: propagation errs across them
PRIOR_WEIGHT = 0.01  # a point off the hull votes its tree's sign this much (a hull point: 1)
OFFSET_NOISES = 3.0  # a point this many noise deviations off its wide neighbourhood's centre faces away from it
VIEW_DECISIVE = 0.3  # a normal within about 70 degrees of its view ray is turned toward the sensor
VIRTUAL_DISTANCE = 3.0  # the virtual cameras' distance from the cloud's centre, in half diagonals
VIRTUAL_PIXEL = 3.0  # their depth pixels' side in median spacings (about 9 points a pixel: few empty ones)
VIRTUAL_DEPTH = 0.5  # pixels behind a pixel's nearest point still seen: the far side of a thin wall is not
VIEW_AGREEMENT = 0.8  # a point's virtual votes decide when their sum is this share of their mass ...
VIRTUAL_DECISIVE = 1.0  # ... and at least this (one camera head-on, or more at an angle: a lone grazing view
# through a gap in the depth pixels is no evidence)
MAD_TO_SIGMA = 1.4826


@dataclass(frozen=True)
class CloudNoise:
    """A cloud's measured ``spacing`` (median nearest-neighbour distance) and ``noise`` (robust standard deviation
    of the points' distances to their neighbours' planes), both in the cloud's units."""

    spacing: float
    noise: float


def measure_noise(points: np.ndarray, k: int = NORMAL_NEIGHBOURS, tree: cKDTree | None = None) -> CloudNoise:
    """The cloud's point spacing and noise (the residual of local planes; curvature adds a little on a clean
    curved surface, and the other face of a wall thinner than two spacings counts as noise)."""
    tree = cKDTree(points) if tree is None else tree
    return _noise_of(points, *tree.query(points, k=min(k, len(points))))


def _noise_of(points: np.ndarray, distance: np.ndarray, near: np.ndarray) -> CloudNoise:
    """:func:`measure_noise` from each point's nearest neighbours (distances and indices, nearest first)."""
    normals, centres = _weighted_planes(points[near], np.ones(near.shape))
    residual = np.abs(np.einsum("ij,ij->i", points - centres, normals))
    return CloudNoise(float(np.median(distance[:, 1])), MAD_TO_SIGMA * float(np.median(residual)))


def estimate_normals(points: np.ndarray, k: int = NORMAL_NEIGHBOURS, viewpoints: np.ndarray | None = None,
                     noise: CloudNoise | None = None, whole: bool = True) -> np.ndarray:
    """Unit normals of ``points`` (see the module docstring). ``k``: the smallest neighbourhood;
    ``viewpoints``: the sensor position each point was seen from ((N, 3), or (3,) for one sensor), when known;
    ``noise``: the cloud's measure, if already taken; ``whole``: the points are a whole input in the working
    frame (Y up), which the virtual cameras may look at from all round (not a part cut out of one, whose
    open cuts they would look through)."""
    points = np.asarray(points, dtype=np.float64)
    k = min(k, len(points))
    distance, near = cKDTree(points).query(points, k=min(max(k, MAX_NEIGHBOURS, WIDE_NEIGHBOURS), len(points)))
    noise = _noise_of(points, distance[:, :k], near[:, :k]) if noise is None else noise
    chosen, radius = _neighbourhoods(distance, near, k, noise)
    normals = _robust_planes(points, chosen, radius, noise)
    normals[_propagated_flips(points, normals, chosen, near, noise, viewpoints, whole)] *= -1
    return normals


def _neighbourhoods(distance: np.ndarray, near: np.ndarray, k: int, noise: CloudNoise
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Each point's neighbours (the smallest count from k to MAX_NEIGHBOURS whose median radius reaches
    NOISE_RADII noise deviations) and its own radius (its farthest neighbour's distance)."""
    most = min(MAX_NEIGHBOURS, near.shape[1])
    counts = [c for c in range(min(k, most), most + 1, 4)] + [most]
    count = next((c for c in counts if np.median(distance[:, c - 1]) >= NOISE_RADII * noise.noise), most)
    return near[:, :count], np.maximum(distance[:, count - 1], 1e-12)


def _weighted_planes(nbrs: np.ndarray, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The normal (least eigenvector of the weighted covariance) and weighted centre of each neighbourhood."""
    w = weights / np.maximum(weights.sum(axis=1, keepdims=True), 1e-300)
    centres = np.einsum("nk,nki->ni", w, nbrs)
    centred = nbrs - centres[:, None, :]
    cov = np.matmul((centred * w[:, :, None]).transpose(0, 2, 1), centred)
    _, vecs = np.linalg.eigh(cov)
    return vecs[:, :, 0].copy(), centres


def _robust_planes(points: np.ndarray, near: np.ndarray, radius: np.ndarray, noise: CloudNoise) -> np.ndarray:
    """Weighted PCA normals: Gaussian in distance, then reweighted by each neighbour's distance to the plane."""
    nbrs = points[near]
    offset = nbrs - points[:, None, :]
    spatial = np.exp(-np.einsum("nki,nki->nk", offset, offset) / (radius[:, None] ** 2))
    normals, centres = _weighted_planes(nbrs, spatial)
    scale = RESIDUAL_SCALE * max(noise.noise, 0.1 * noise.spacing)
    for _ in range(REWEIGHTS):
        residual = np.einsum("nki,ni->nk", nbrs - centres[:, None, :], normals)
        normals, centres = _weighted_planes(nbrs, spatial * np.exp(-(residual / scale) ** 2))
    return normals


def _propagated_flips(points: np.ndarray, normals: np.ndarray, near: np.ndarray, wide: np.ndarray,
                      noise: CloudNoise, viewpoints: np.ndarray | None, whole: bool) -> np.ndarray:
    """Which normals to flip: signs propagated along a minimum spanning tree of surface links, each tree's
    overall sign voted by the viewpoints (each point's cosine toward its sensor; a point seen at a steep enough
    angle, VIEW_DECISIVE, faces its sensor whatever its tree says), else by the convexity prior and then, for a
    ``whole`` cloud, by the virtual cameras where they agree."""
    n = len(points)
    cols = near[:, 1:min(TREE_NEIGHBOURS + 1, near.shape[1])]
    rows = np.repeat(np.arange(n), cols.shape[1])
    cols = cols.reshape(-1)
    link = points[cols] - points[rows]
    rise = np.abs(np.einsum("ij,ij->i", link, normals[rows]))
    alike = np.abs(np.einsum("ij,ij->i", normals[rows], normals[cols]))
    along = (rise <= TANGENT_SLOPE * np.linalg.norm(link, axis=1)) & (rows != cols) & (alike >= SMOOTH_COS)
    rows, cols = rows[along], cols[along]
    turn = 1.0 - alike[along] + 1e-6
    graph = coo_matrix((turn, (rows, cols)), shape=(n, n)).tocsr()
    tree = minimum_spanning_tree(graph.maximum(graph.T))
    tree = tree.maximum(tree.T)
    count, labels = connected_components(tree, directed=False)
    sign = np.ones(n)
    visited = np.zeros(n, dtype=bool)
    for root in range(n):
        if visited[root]:
            continue
        order, parent = breadth_first_order(tree, root, directed=False)
        visited[order] = True
        turn_sign = np.where(np.einsum("ij,ij->i", normals[order[1:]], normals[parent[order[1:]]]) >= 0, 1.0, -1.0)
        for node, step in zip(order[1:], turn_sign, strict=True):
            sign[node] = sign[parent[node]] * step
    oriented = normals * sign[:, None]
    if viewpoints is not None:
        toward = np.broadcast_to(np.asarray(viewpoints, dtype=np.float64), points.shape) - points
        toward = toward / np.maximum(np.linalg.norm(toward, axis=1, keepdims=True), 1e-300)
        vote = np.einsum("ij,ij->i", oriented, toward)
        outward_sign = _tree_signs(vote, labels, count, sign)
        decisive = np.abs(vote) >= VIEW_DECISIVE
        outward_sign[decisive] = np.sign(vote[decisive]) * sign[decisive]
        return outward_sign < 0
    vote, offset = _convexity_votes(points, oriented, wide, noise)
    outward_sign = _tree_signs(vote, labels, count, sign)
    # off a thin wall's mid-plane, or on a bulge, by more than the noise: away from the wide centre
    clear = np.abs(offset) >= OFFSET_NOISES * noise.noise + 1e-3 * noise.spacing
    outward_sign[clear] = np.sign(offset[clear]) * sign[clear]
    if not whole:
        return outward_sign < 0
    # Virtual cameras then vote, from the directions the surface so oriented was seen from (a camera where a
    # scan's back is missing would look at its inside): a point whose cameras agree (and see it at a fair
    # angle) faces them, and such points vote their tree's sign; the prior stands only where a tree has none.
    seen_from = (VIRTUAL_DIRECTIONS[:, 1] >= 0) | ~coverage(normals * outward_sign[:, None]).unseen(VIRTUAL_DIRECTIONS)
    seen, mass = _virtual_votes(points, oriented, noise, VIRTUAL_DIRECTIONS[seen_from])
    decisive = (np.abs(seen) >= VIEW_AGREEMENT * mass) & (np.abs(seen) >= VIRTUAL_DECISIVE)
    voted = (np.bincount(labels, weights=decisive.astype(float), minlength=count) > 0)[labels]
    outward_sign[voted] = _tree_signs(np.where(decisive, seen, 0.0), labels, count, sign)[voted]
    outward_sign[decisive] = np.sign(seen[decisive]) * sign[decisive]
    return outward_sign < 0


def _tree_signs(vote: np.ndarray, labels: np.ndarray, count: int, sign: np.ndarray) -> np.ndarray:
    """Each point's propagated ``sign``, turned over where the summed ``vote`` of its tree is negative."""
    tree_vote = np.bincount(labels, weights=vote, minlength=count)
    return np.where(tree_vote[labels] < 0, -sign, sign)


def _cube_directions() -> np.ndarray:
    grid = np.array([(x, y, z) for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (-1, 0, 1) if (x, y, z) != (0, 0, 0)])
    return grid / np.linalg.norm(grid, axis=1, keepdims=True)


VIRTUAL_DIRECTIONS = _cube_directions()  # the virtual cameras: the faces, edges and corners of a cube


def _virtual_votes(points: np.ndarray, normals: np.ndarray, noise: CloudNoise, directions: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Per point, the summed cosine between its normal and the rays to the virtual cameras (one far out in
    each of ``directions``) that see it, and the summed |cosine| (the votes' mass; 0 where none sees it)."""
    low, high = points.min(axis=0), points.max(axis=0)
    diagonal = float(np.linalg.norm(high - low))
    centre, reach = (low + high) / 2, VIRTUAL_DISTANCE * diagonal / 2
    # every point duplicated makes the median spacing 0: then the spacing of that many points on the object
    pixel = VIRTUAL_PIXEL * (noise.spacing if noise.spacing > 0 else diagonal / np.sqrt(len(points)))
    seen, mass = np.zeros(len(points)), np.zeros(len(points))
    if not pixel > 0:
        return seen, mass
    for direction in directions:
        camera = centre + reach * direction
        sees = visible(points, None, camera, centre, pixel, VIRTUAL_DEPTH)
        ray = camera - points[sees]
        cos = np.einsum("ij,ij->i", normals[sees], ray) / np.maximum(np.linalg.norm(ray, axis=1), 1e-300)
        seen[sees] += cos
        mass[sees] += np.abs(cos)
    return seen, mass


def _convexity_votes(points: np.ndarray, normals: np.ndarray, wide: np.ndarray, noise: CloudNoise) -> np.ndarray:
    """Per point, how much its normal agrees with pointing outwards: out of the convex hull for points on it
    (weight 1 each), else (weight 0.01) away from its wider neighbourhood's centre or the cloud's centre."""
    vote = np.zeros(len(points))
    on_hull = np.zeros(len(points), dtype=bool)
    probe = np.random.default_rng(0).choice(len(points), min(len(points), HULL_POINTS), replace=False)
    try:
        equations = ConvexHull(points[probe]).equations
    except QhullError:  # a flat or degenerate cloud has no hull of volume
        equations = None
    tolerance = max(HULL_NOISES * noise.noise, noise.spacing)
    for chunk in np.array_split(np.arange(len(points)), max(1, len(points) // 2048)) if equations is not None else ():
        height = points[chunk] @ equations[:, :3].T + equations[:, 3]
        facet = np.argmax(height, axis=1)
        near = -height[np.arange(len(chunk)), facet] <= tolerance
        on_hull[chunk[near]] = True
        vote[chunk[near]] = np.einsum("ij,ij->i", normals[chunk[near]], equations[facet[near], :3])
    away = points - points[wide].mean(axis=1)
    fallback = points - points.mean(axis=0)
    use_wide = np.linalg.norm(away, axis=1) > 1e-3 * np.ptp(points, axis=0).max()
    direction = np.where(use_wide[:, None], away, fallback)
    direction /= np.maximum(np.linalg.norm(direction, axis=1, keepdims=True), 1e-300)
    vote[~on_hull] = PRIOR_WEIGHT * np.einsum("ij,ij->i", normals[~on_hull], direction[~on_hull])
    offset = np.where(on_hull, 0.0, np.einsum("ij,ij->i", normals, away))
    return vote, offset
