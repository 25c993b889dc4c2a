"""Point-cloud input: read clouds and meshes from common file formats, sample mesh surfaces, write clouds.

Point files: PLY without faces, PCD (ascii / binary / binary_compressed), XYZ/TXT (3 or 6 columns),
NPY ((N,3) or (N,6)), NPZ (``points`` plus optional ``normals``). Mesh files (OBJ, STL, OFF, GLB, glTF,
PLY with faces) are sampled area-uniformly. Every problem with a file raises :class:`PointCloudError`
naming the file and what is wrong.
"""

from __future__ import annotations

import io
import struct
from pathlib import Path

import numpy as np

from inference.cloud import PointCloud, PointCloudError, read_text_rows
from inference.pcd import read_pcd
from shape_api.atomic import write_bytes

__all__ = ["PointCloud", "PointCloudError", "MESH_SUFFIXES", "POINT_SUFFIXES", "SUFFIXES", "load_points",
           "is_mesh_file", "load_mesh", "read_cloud", "sample_surface", "save_points", "unreadable_mesh"]

MESH_SUFFIXES = frozenset({".obj", ".stl", ".off", ".glb", ".gltf"})
POINT_SUFFIXES = frozenset({".pcd", ".xyz", ".txt", ".npy", ".npz"})
SUFFIXES = MESH_SUFFIXES | POINT_SUFFIXES | {".ply"}  # PLY holds either, decided by its face count


# ----------------------------------------------------------------------------------------------- public API

def load_points(path: str | Path, n: int | None = 16384, seed: int = 0) -> PointCloud:
    """Read a point cloud, or sample ``n`` points from a mesh file.

    A point file with more than ``n`` points is subsampled (seeded, without replacement); one with fewer
    is returned whole. ``n=None`` keeps every point of a point file (meshes then need an explicit ``n``).
    """
    path = Path(path)
    if is_mesh_file(path):
        if n is None:
            raise ValueError(f"load_points(): argument 'n' must be a positive int to sample mesh {path}")
        vertices, faces = load_mesh(path)
        points, normals = sample_surface(vertices, faces, n, seed=seed)
        return PointCloud(points, normals)
    cloud = read_cloud(path)
    if n is not None and len(cloud) > n:
        cloud = cloud.subset(np.sort(np.random.default_rng(seed).choice(len(cloud), n, replace=False)))
    return cloud


def is_mesh_file(path: str | Path) -> bool:
    """Whether ``path`` holds a surface (mesh formats, or a PLY with faces) rather than bare points."""
    path = Path(path)
    suffix = _suffix(path)
    if suffix == ".ply":
        return _ply_face_count(path) > 0
    return suffix in MESH_SUFFIXES


def load_mesh(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (V,3) float32 and triangles (F,3) int32 of a mesh file; scene node transforms applied."""
    import trimesh  # heavy import, only needed for mesh formats

    path = Path(path)
    _check_not_empty(path)
    if not is_mesh_file(path):
        raise PointCloudError(f"{path}: holds no faces, so it is a point cloud, not a mesh")
    try:
        loaded = trimesh.load(str(path), process=False)
        if isinstance(loaded, trimesh.Scene):
            meshes = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh)]
            loaded = trimesh.util.concatenate(meshes) if meshes else None
    except Exception as exc:  # trimesh raises many types for malformed files
        raise unreadable_mesh(path, exc) from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise PointCloudError(f"{path}: contains no triangles")
    vertices = np.asarray(loaded.vertices, dtype=np.float32)
    faces = np.asarray(loaded.faces, dtype=np.int32)
    if not np.all(np.isfinite(vertices)):
        raise PointCloudError(f"{path}: has non-finite vertex coordinates")
    return vertices, faces


def unreadable_mesh(path: Path, exc: Exception) -> PointCloudError:
    """The error for a mesh file its reader refused: the line at fault for an OBJ file, the reader's words else."""
    where = _obj_problem(path) if _suffix(path) == ".obj" else None
    return PointCloudError(f"{path}: {where or f'not a readable {_suffix(path)[1:].upper()} mesh ({exc})'}")


def read_cloud(path: str | Path) -> PointCloud:
    """Every point (and normal, when stored) of a point file."""
    path = Path(path)
    suffix = _suffix(path)
    if suffix in MESH_SUFFIXES:
        raise PointCloudError(f"{path}: is a mesh; use load_points() to sample it")
    reader = _READERS[suffix]
    try:
        _check_not_empty(path)
        cloud = reader(path)
    except PointCloudError:
        raise
    except (OSError, ValueError, KeyError, EOFError, struct.error) as exc:
        raise PointCloudError(f"{path}: cannot be read ({getattr(exc, 'strerror', None) or exc})") from None
    if len(cloud) == 0:
        raise PointCloudError(f"{path}: contains no points")
    if not np.all(np.isfinite(cloud.points)):
        raise PointCloudError(f"{path}: has non-finite point coordinates")
    if np.all(cloud.points == cloud.points[0]):  # the one rule for a degenerate cloud: an error, for every reader
        where = ", ".join(f"{v:g}" for v in cloud.points[0])
        raise PointCloudError(f"{path}: its bounding box has zero size: all {len(cloud)} points are at "
                              f"({where}), so it describes no shape")
    return cloud


def sample_surface(vertices: np.ndarray, faces: np.ndarray, n: int, seed: int = 0,
                   normals: bool = True) -> tuple[np.ndarray, np.ndarray | None]:
    """``n`` points uniform by area on the triangles, with the unit face normal of each (or None)."""
    points, unit, _ = sample_surface_faces(vertices, faces, n, seed=seed)
    return points, (unit if normals else None)


def sample_surface_faces(vertices: np.ndarray, faces: np.ndarray, n: int,
                         seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`sample_surface`'s points and unit normals plus the index of the triangle each point lies on."""
    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 3)
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if int(n) != n or n < 1:
        raise ValueError(f"sample_surface(): argument 'n' must be a positive int, got {n!r}")
    if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
        raise ValueError(f"sample_surface(): argument 'faces' indexes vertices outside 0..{len(vertices) - 1}")
    tri = vertices[faces]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area2 = np.linalg.norm(cross, axis=1)
    total = area2.sum()
    if not total > 0:
        raise ValueError("sample_surface(): the mesh has no area to sample (no faces or all degenerate)")
    rng = np.random.default_rng(seed)
    chosen = np.searchsorted(np.cumsum(area2), rng.random(int(n)) * total, side="right")
    chosen = np.minimum(chosen, len(faces) - 1)
    r1 = np.sqrt(rng.random(int(n)))
    r2 = rng.random(int(n))
    a, b, c = tri[chosen, 0], tri[chosen, 1], tri[chosen, 2]
    points = (1 - r1)[:, None] * a + (r1 * (1 - r2))[:, None] * b + (r1 * r2)[:, None] * c
    unit = cross[chosen] / area2[chosen][:, None]
    return points.astype(np.float32), unit.astype(np.float32), chosen


def save_points(path: str | Path, cloud: PointCloud) -> Path:
    """Write ``cloud`` as .npz (keys ``points``, ``normals``) or binary little-endian .ply."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".npz":
        arrays = {"points": cloud.points}
        if cloud.normals is not None:
            arrays["normals"] = cloud.normals
        buffer = io.BytesIO()  # whole in memory first: a failing disk never sees numpy's half-closed zip file
        np.savez(buffer, **arrays)
        write_bytes(path, buffer.getvalue())
    elif suffix == ".ply":
        names = ["x", "y", "z"] + (["nx", "ny", "nz"] if cloud.normals is not None else [])
        header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(cloud)}"]
        header += [f"property float {name}" for name in names] + ["end_header"]
        columns = [cloud.points] + ([cloud.normals] if cloud.normals is not None else [])
        body = np.ascontiguousarray(np.hstack(columns), dtype="<f4")
        write_bytes(path, ("\n".join(header) + "\n").encode("ascii") + body.tobytes())
    else:
        raise ValueError(f"save_points(): cannot write {path}: suffix must be .npz or .ply")
    return path


# ----------------------------------------------------------------------------------------------- helpers

def _suffix(path: Path) -> str:
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        raise PointCloudError(f"{path}: unknown suffix {path.suffix!r}; expected one of {', '.join(sorted(SUFFIXES))}")
    if not path.is_file():
        raise PointCloudError(f"{path}: no such file")
    return suffix


def _split_columns(cloud_path: Path, table: np.ndarray, what: str) -> PointCloud:
    _check_real(cloud_path, what, table)
    if table.ndim != 2 or table.shape[1] not in (3, 6):
        raise PointCloudError(f"{cloud_path}: {what} must have shape (N,3) or (N,6), got {table.shape}")
    table = table.astype(np.float32, copy=False)
    return PointCloud(table[:, :3], table[:, 3:] if table.shape[1] == 6 else None)


def _check_real(path: Path, what: str, array: np.ndarray) -> None:
    """Only real numbers are coordinates: complex values would lose their imaginary part, strings be parsed."""
    if array.dtype.kind not in "fiu":
        raise PointCloudError(f"{path}: {what} holds {array.dtype} values, not real numbers")


def _read_npy(path: Path) -> PointCloud:
    return _split_columns(path, np.load(path, allow_pickle=False), "the array")


def _read_npz(path: Path) -> PointCloud:
    with np.load(path, allow_pickle=False) as data:
        if "points" not in data:
            raise PointCloudError(f"{path}: has no 'points' array (arrays: {', '.join(data.files) or 'none'})")
        points = np.asarray(data["points"])
        normals = np.asarray(data["normals"]) if "normals" in data else None
    _check_real(path, "'points'", points)
    if normals is not None:
        _check_real(path, "'normals'", normals)
    if points.ndim != 2 or points.shape[1] != 3:
        raise PointCloudError(f"{path}: 'points' must have shape (N,3), got {points.shape}")
    if normals is not None and normals.shape != points.shape:
        raise PointCloudError(f"{path}: 'normals' has shape {normals.shape}, 'points' {points.shape}")
    return PointCloud(points, normals)


def _read_xyz(path: Path) -> PointCloud:
    table, _ = read_text_rows(path, _read_text(path), (3, 6), "columns (x y z [nx ny nz])")
    return _split_columns(path, table, "the table")


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise PointCloudError(f"{path}: is not a text file (byte {exc.start} is not UTF-8)") from None


def _read_ply(path: Path) -> PointCloud:
    import trimesh

    if _ply_face_count(path) > 0:
        raise PointCloudError(f"{path}: is a mesh; use load_points() to sample it")
    try:
        loaded = trimesh.load(str(path), file_type="ply", process=False)
    except KeyError as exc:
        raise PointCloudError(f"{path}: PLY vertex element has no {exc.args[0]!r} property") from None
    except Exception as exc:
        raise PointCloudError(f"{path}: not a readable PLY file (the header does not match the data: "
                              f"{type(exc).__name__}: {exc})") from None
    if not hasattr(loaded, "vertices"):  # trimesh gives an empty Scene for 'element vertex 0'
        raise PointCloudError(f"{path}: contains no points")
    vertex = loaded.metadata.get("_ply_raw", {}).get("vertex", {}).get("data")
    points = np.asarray(loaded.vertices, dtype=np.float32)
    normals = None
    names = set(vertex.keys() if isinstance(vertex, dict) else getattr(getattr(vertex, "dtype", None), "names", None)
                or ())  # trimesh keeps ascii PLY columns in a dict, binary ones in a structured array
    if {"nx", "ny", "nz"} <= names:
        normals = np.stack([vertex["nx"], vertex["ny"], vertex["nz"]], axis=1).reshape(-1, 3)
    return PointCloud(points, normals)


def _check_not_empty(path: Path) -> None:
    """PointCloudError for a 0-byte file (numpy's EOFError and trimesh's guesses say less)."""
    if path.is_file() and path.stat().st_size == 0:
        raise PointCloudError(f"{path}: is empty (0 bytes)")


def _ply_face_count(path: Path) -> int:
    """Number of faces a PLY header declares (0 for a point cloud)."""
    _check_not_empty(path)
    with open(path, "rb") as fh:
        if fh.readline().strip() != b"ply":
            raise PointCloudError(f"{path}: not a PLY file (first line is not 'ply')")
        for _ in range(10000):
            line = fh.readline()
            if not line:
                break
            words = line.split()
            if words[:1] == [b"end_header"]:
                return 0
            if len(words) == 3 and words[0] == b"element" and words[1] == b"face":
                try:
                    count = int(words[2])
                except ValueError:
                    count = -1
                if count < 0:
                    raise PointCloudError(f"{path}: bad face count {words[2].decode(errors='replace')!r}")
                return count
    raise PointCloudError(f"{path}: PLY header has no end_header line")


def _obj_problem(path: Path) -> str | None:
    """``line N: ...`` for the first face of an OBJ file that names a vertex it does not have (indices as the
    file writes them: from 1, or negative from the last vertex read), None when no face does."""
    vertices = 0
    with open(path, "rb") as fh:
        total = sum(1 for line in fh if line.startswith(b"v "))
    with open(path, "rb") as fh:
        for number, line in enumerate(fh, start=1):
            words = line.split()
            if words[:1] == [b"v"]:
                vertices += 1
            elif words[:1] == [b"f"]:
                for word in words[1:]:
                    text = word.split(b"/")[0].decode(errors="replace")
                    try:
                        index = int(text)
                    except ValueError:
                        return f"line {number}: face vertex {text!r} is not a vertex number"
                    if index == 0 or index > total or -index > vertices:
                        return (f"line {number}: face refers to vertex {index}, but the file has {total} vertices"
                                f" ({vertices} before this line)")
    return None


_READERS = {".pcd": read_pcd, ".xyz": _read_xyz, ".txt": _read_xyz, ".npy": _read_npy, ".npz": _read_npz,
            ".ply": _read_ply}
