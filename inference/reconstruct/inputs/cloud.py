"""Input stage: check a cloud, drop outliers, measure its noise, estimate missing normals (oriented toward the
sensor when the viewpoints are known) and map it into the Y-up working frame.

The working frame is the one the published scripts use: Y up, the bounding box centred on the origin and its
longest side 1. ``WorkCloud.to_work`` is the similarity from the caller's coordinates into it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.geometry.normals import CloudNoise, estimate_normals, measure_noise
from inference.reconstruct.result import ReconstructionError
from shape_api.transform import Similarity
from shape_api.transform.rotations import UP_ROTATIONS

MAX_POINTS = 16384
MIN_POINTS = 10
# second / largest principal extent under which a cloud is a line, not a shape (a plane is a valid shape: a sheet)
FLAT_RATIO = 1e-4
OUTLIER_NEIGHBOURS = 8
OUTLIER_MADS = 8.0



@dataclass
class WorkCloud:
    """The cloud in the working frame. ``source`` indexes the caller's points kept (after subsampling and
    outlier removal); ``to_work`` maps caller coordinates to the working frame; ``noise`` is the working
    cloud's measured point spacing and noise (working units), which the fitting's tolerances scale with."""

    points: np.ndarray
    normals: np.ndarray
    source: np.ndarray
    to_work: Similarity
    estimated_normals: bool
    dropped_outliers: int
    noise: CloudNoise


def up_rotation(up: str) -> np.ndarray:
    key = str(up).strip().lower().lstrip("+")
    if key not in UP_ROTATIONS:
        raise ReconstructionError(f"up axis {up!r} is not one of {', '.join(UP_ROTATIONS)}")
    return UP_ROTATIONS[key]


def check_points(points: object, normals: object = None) -> tuple[np.ndarray, np.ndarray | None]:
    """(N,3) float64 points and unit normals (or None); ReconstructionError naming what is wrong."""
    try:
        pts = np.asarray(points, dtype=np.float64)
    except (TypeError, ValueError):
        raise ReconstructionError(f"points must be an (N, 3) array of numbers, got {type(points).__name__}") from None
    if pts.size == 0:
        raise ReconstructionError("the point cloud is empty")
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ReconstructionError(f"points must be an (N, 3) array, got shape {pts.shape}")
    bad = ~np.all(np.isfinite(pts), axis=1)
    if bad.any():
        raise ReconstructionError(f"the point cloud has {int(bad.sum())} of {len(pts)} points with NaN or "
                                  "infinite coordinates")
    if len(pts) == 1:
        raise ReconstructionError("the point cloud has one point; a shape needs at least "
                                  f"{MIN_POINTS}")
    if len(pts) < MIN_POINTS:
        raise ReconstructionError(f"the point cloud has {len(pts)} points; a shape needs at least {MIN_POINTS}")
    if normals is None:
        return pts, None
    try:
        nrm = np.asarray(normals, dtype=np.float64)
    except (TypeError, ValueError):
        raise ReconstructionError("normals must be an (N, 3) array of numbers") from None
    if nrm.shape != pts.shape:
        raise ReconstructionError(f"normals have shape {nrm.shape}, points {pts.shape}: they must match")
    length = np.linalg.norm(nrm, axis=1)
    if not np.all(np.isfinite(nrm)) or np.mean(length > 1e-9) < 0.9:
        return pts, None  # unusable normals: estimate them instead
    return pts, nrm / np.maximum(length, 1e-12)[:, None]


def drop_outliers(points: np.ndarray) -> np.ndarray:
    """Boolean mask of the points to keep: those whose mean distance to their neighbours is not far above
    the cloud's typical spacing (median + OUTLIER_MADS robust deviations)."""
    k = min(OUTLIER_NEIGHBOURS + 1, len(points))
    dist, _ = cKDTree(points).query(points, k=k)
    mean = dist[:, 1:].mean(axis=1)
    median = np.median(mean)
    mad = 1.4826 * np.median(np.abs(mean - median))
    return mean <= median + OUTLIER_MADS * max(mad, 0.25 * median)


def check_viewpoints(viewpoints: object, count: int) -> np.ndarray | None:
    """(count, 3) float64 sensor positions from (3,) or (count, 3) ``viewpoints`` (None stays None);
    ReconstructionError naming what is wrong."""
    if viewpoints is None:
        return None
    try:
        views = np.asarray(viewpoints, dtype=np.float64)
    except (TypeError, ValueError):
        raise ReconstructionError("viewpoints must be a (3,) or (N, 3) array of numbers") from None
    if views.shape == (3,):
        views = np.broadcast_to(views, (count, 3))
    if views.shape != (count, 3):
        raise ReconstructionError(f"viewpoints have shape {views.shape}: give one (3,) sensor position or one "
                                  f"per point, ({count}, 3)")
    if not np.all(np.isfinite(views)):
        raise ReconstructionError("viewpoints have NaN or infinite coordinates")
    return views


def prepare(points: object, normals: object = None, up: str = "y", seed: int = 0,
            max_points: int = MAX_POINTS, viewpoints: object = None) -> WorkCloud:
    """The caller's cloud as a WorkCloud (see the module docstring). ``viewpoints``: the sensor position
    each point was seen from (or one for all), used to orient estimated normals."""
    rotation = up_rotation(up)
    pts, nrm = check_points(points, normals)
    views = check_viewpoints(viewpoints, len(pts))
    source = np.arange(len(pts))
    if len(pts) > max_points:
        source = np.sort(np.random.default_rng(seed).choice(len(pts), max_points, replace=False))
    keep = drop_outliers(pts[source])
    source = source[keep]
    kept = pts[source]
    _check_extent(kept)
    low, high = kept.min(axis=0), kept.max(axis=0)
    size = float(np.max(high - low))
    s = 1.0 / size
    rotated_centre = rotation @ ((low + high) / 2)
    to_work = Similarity(rotation, -s * rotated_centre, s)
    work = kept @ (s * rotation).T + to_work.T
    noise = measure_noise(work)
    if nrm is None:
        seen_from = None if views is None else views[source] @ (s * rotation).T + to_work.T
        work_normals, estimated = estimate_normals(work, viewpoints=seen_from, noise=noise), True
    else:
        work_normals, estimated = nrm[source] @ rotation.T, False
    return WorkCloud(work, work_normals, source, to_work, estimated, int(len(keep) - keep.sum()), noise)


def _check_extent(points: np.ndarray) -> None:
    if len(points) < MIN_POINTS:
        raise ReconstructionError(f"only {len(points)} points are left after dropping outliers; a shape needs "
                                  f"at least {MIN_POINTS}")
    centred = points - points.mean(axis=0)
    singular = np.linalg.svd(centred, compute_uv=False)
    if not singular[0] > 0:
        raise ReconstructionError("every point of the cloud is at the same position")
    if singular[1] < FLAT_RATIO * singular[0]:
        raise ReconstructionError("the point cloud is degenerate: its points lie on a line")
