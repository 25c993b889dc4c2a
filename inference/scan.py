"""Simulated scans: what a depth sensor sees of a surface from a few viewpoints, with range noise.

Views stand on a ring around the up axis at a given elevation above the horizon, each looking at the shape's
centre from 2.5 bounding radii away. A dense area sample of the surface stands in for the surface: a point is
seen from a view when it faces the camera and no other sample lies closer to the camera along nearly the same
ray (a depth buffer of splatted samples). Noise moves each point along its view ray, with a standard deviation
of ``noise`` times the bounding-box diagonal at the mean range, growing linearly with the range. Normals are
dropped unless asked for (a scanner gives none). Everything is seeded.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.cloud import PointCloud
from inference.pointcloud import sample_surface
from shape_api.program import check_up
from shape_api.transform.rotations import UP_ROTATIONS

CAMERA_DISTANCE = 2.5  # bounding radii from the centre
DENSE_FACTOR = 12  # dense surface samples per returned point
PIXEL_SPACINGS = 3.0  # a depth pixel's side in mean spacings: about 9 samples a pixel, so few are empty
DEPTH_TOLERANCE = 1.5  # pixels: a sample within this depth behind the nearest one in its pixel is still seen


@dataclass(frozen=True)
class ScanSettings:
    """How a scan is taken: ``views`` cameras on a ring at ``elevation_deg`` above the horizon of ``up``."""

    views: int = 3
    elevation_deg: float = 30.0
    noise: float = 0.005
    up: str = "y"
    keep_normals: bool = False

    def __post_init__(self) -> None:
        if int(self.views) != self.views or not 1 <= self.views <= 64:
            raise ValueError(f"scan views must be an integer from 1 to 64, got {self.views!r}")
        if not -90.0 < self.elevation_deg < 90.0:
            raise ValueError(f"scan elevation must lie strictly between -90 and 90 degrees, got {self.elevation_deg!r}")
        if not 0.0 <= self.noise < 0.5:
            raise ValueError(f"scan noise must be a fraction of the diagonal in [0, 0.5), got {self.noise!r}")
        check_up(self.up)  # ValueError naming an unknown axis

    def record(self) -> dict:
        """The settings as an evaluation's records and run.json say them."""
        return {"views": self.views, "elevation_deg": self.elevation_deg, "noise": self.noise, "up": self.up,
                "normals": self.keep_normals}


def camera_positions(centre: np.ndarray, radius: float, settings: ScanSettings, seed: int = 0) -> np.ndarray:
    """(views, 3) camera centres on the ring, evenly spaced in azimuth from a seeded start."""
    up = UP_ROTATIONS[check_up(settings.up)][1]  # the input axis that the rotation takes onto +Y
    side = np.cross(up, [1.0, 0.0, 0.0] if abs(up[0]) < 0.9 else [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    other = np.cross(up, side)
    start = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi)
    azimuth = start + 2.0 * np.pi * np.arange(settings.views) / settings.views
    elevation = np.radians(settings.elevation_deg)
    directions = (np.cos(elevation) * (np.cos(azimuth)[:, None] * side + np.sin(azimuth)[:, None] * other)
                  + np.sin(elevation) * up)
    return centre + CAMERA_DISTANCE * radius * directions


@dataclass
class Scan:
    """A scan's points (and true normals when kept) and, per point, the camera position it was seen from."""

    cloud: PointCloud
    viewpoints: np.ndarray


def scan_mesh(vertices: np.ndarray, faces: np.ndarray, n: int, settings: ScanSettings = ScanSettings(),
              seed: int = 0) -> PointCloud:
    """A simulated scan of a triangle mesh: up to ``n`` seen points (fewer when less is visible)."""
    return mesh_scan(vertices, faces, n, settings, seed).cloud


def mesh_scan(vertices: np.ndarray, faces: np.ndarray, n: int, settings: ScanSettings = ScanSettings(),
              seed: int = 0) -> Scan:
    """:func:`scan_mesh` with the viewpoint of each point."""
    points, normals = sample_surface(vertices, faces, DENSE_FACTOR * int(n), seed=seed)
    return surface_scan(points, normals, n, settings, seed)


def scan_points(points: np.ndarray, normals: np.ndarray | None, n: int, settings: ScanSettings = ScanSettings(),
                seed: int = 0) -> PointCloud:
    """A simulated scan of a dense surface sample (normals, when known, also cull back faces)."""
    return surface_scan(points, normals, n, settings, seed).cloud


def surface_scan(points: np.ndarray, normals: np.ndarray | None, n: int, settings: ScanSettings = ScanSettings(),
                 seed: int = 0) -> Scan:
    """:func:`scan_points` with the viewpoint of each point."""
    points = np.asarray(points, dtype=np.float64)
    low, high = points.min(axis=0), points.max(axis=0)
    centre, diagonal = (low + high) / 2.0, float(np.linalg.norm(high - low))
    if not diagonal > 0:
        raise ValueError("scan: the surface has a zero-size bounding box")
    cameras = camera_positions(centre, diagonal / 2.0, settings, seed)
    spacing = _mean_spacing(points, seed)
    first_view = np.full(len(points), -1)
    for view, camera in enumerate(cameras):
        seen = visible(points, normals, camera, centre, PIXEL_SPACINGS * spacing) & (first_view < 0)
        first_view[seen] = view
    index = np.flatnonzero(first_view >= 0)
    rng = np.random.default_rng(seed + 1)
    if len(index) > n:
        index = np.sort(rng.choice(index, int(n), replace=False))
    ray = points[index] - cameras[first_view[index]]
    distance = np.linalg.norm(ray, axis=1)
    sigma = settings.noise * diagonal * distance / distance.mean()
    noisy = points[index] + (rng.standard_normal(len(index)) * sigma / distance)[:, None] * ray
    kept = normals[index] if settings.keep_normals and normals is not None else None
    cloud = PointCloud(noisy.astype(np.float32), None if kept is None else np.asarray(kept, dtype=np.float32))
    return Scan(cloud, cameras[first_view[index]])


def visible(points: np.ndarray, normals: np.ndarray | None, camera: np.ndarray, target: np.ndarray,
            pixel: float, tolerance: float = DEPTH_TOLERANCE) -> np.ndarray:
    """Which points a pinhole camera at ``camera`` looking at ``target`` sees (depth buffer of the points; a
    point up to ``tolerance`` pixels behind its pixel's nearest is seen too)."""
    forward = target - camera
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 1.0, 0.0] if abs(forward[1]) < 0.9 else [1.0, 0.0, 0.0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    rel = points - camera
    depth = rel @ forward
    facing = np.ones(len(points), dtype=bool) if normals is None else np.einsum("ij,ij->i", normals, rel) < 0
    focal = float(np.linalg.norm(target - camera))  # pixels are `pixel` wide at the target's depth
    u = np.floor((rel @ right) / depth * focal / pixel).astype(np.int64)
    v = np.floor((rel @ down) / depth * focal / pixel).astype(np.int64)
    cell = (u - u.min()) * (v.max() - v.min() + 1) + (v - v.min())
    nearest = np.full(int(cell.max()) + 1, np.inf)
    np.minimum.at(nearest, cell[facing], depth[facing])
    behind = tolerance * pixel * depth / focal
    return facing & (depth > 0) & (depth <= nearest[cell] + behind)



def _mean_spacing(points: np.ndarray, seed: int) -> float:
    """The side of the area each sample stands for: for an area-uniform sample the median nearest-neighbour
    distance is about half of it (measured on a seeded subset of at most 2,000 points)."""
    probe = np.random.default_rng(seed).choice(len(points), min(len(points), 2000), replace=False)
    distance, _ = cKDTree(points).query(points[probe], k=2)
    return 2.0 * float(np.median(distance[:, 1]))
