"""What an evaluation runs on: test samples of a synthesized part or object dataset, or arbitrary mesh and
point-cloud files, each with its input cloud and the ground truth it is compared with."""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from inference.loading import INPUT_POINTS, LoadedInput, load_input
from inference.pointcloud import SUFFIXES, PointCloudError, is_mesh_file, load_mesh
from inference.scan import ScanSettings, scan_mesh, scan_points

LEVELS = ("parts", "objects", "meshes")
SPLITS = ("test", "val", "train", "all")


class SampleError(ValueError):
    """A dataset folder or input file that cannot be evaluated; the message names it and the problem."""


@dataclass
class Sample:
    """One input cloud and its ground truth: ``reference_code`` (a program to execute) or ``reference``
    (vertices, faces), faces None for a point-cloud ground truth. ``part_ids``: the input's proposed parts (a
    mesh file's pieces, as :func:`inference.loading.load_input` reads them), or None. ``published_code`` is a
    program written for a mesh file (``table.py`` beside ``table.glb``), compared with the reconstruction's size
    only."""

    id: str
    group_key: str  # 'family', 'category' or 'file'
    group: str
    points: np.ndarray
    normals: np.ndarray | None
    reference_code: str | None = None
    reference: tuple[np.ndarray, np.ndarray | None] | None = None
    part_ids: np.ndarray | None = None
    published_code: str | None = None
    scan: dict | None = None  # the simulated scan's settings (``inference.scan.ScanSettings.record``), if scanned

    @property
    def reference_program(self) -> str | None:
        """The program the reconstruction's size is compared with, None without one."""
        return self.reference_code if self.reference_code is not None else self.published_code


def _table(folder: str | Path, level: str, columns: list[str]):
    from inference.synthesis.dataset import DatasetError, read_table

    if level not in ("parts", "objects"):
        raise SampleError(f"dataset samples: level must be 'parts' or 'objects', got {level!r}")
    kind = level[:-1]
    try:
        table = read_table(folder, columns=columns, kind=kind)
    except (DatasetError, OSError) as exc:
        raise SampleError(f"{folder}: not a readable {kind} dataset ({exc})") from None
    if table.num_rows == 0:
        raise SampleError(f"{folder}: holds no {kind} samples")
    return table


def _group_column(level: str) -> str:
    from inference.synthesis.dataset import name_column

    return name_column(level[:-1])


def dataset_ids(folder: str | Path, level: str, split: str = "test", limit: int | None = None) -> list[str]:
    """Ids of the samples of a ``meshcoder dataset parts|objects`` folder in ``split`` (or 'all'), the first
    ``limit`` (by id) of each family/category."""
    if split not in SPLITS:
        raise SampleError(f"dataset samples: split must be one of {', '.join(SPLITS)}, got {split!r}")
    key = _group_column(level)
    table = _table(folder, level, ["id", "split", key]).to_pydict()
    chosen: dict[str, list[str]] = {}
    for sample_id, sample_split, group in sorted(zip(table["id"], table["split"], table[key], strict=True)):
        if split in ("all", sample_split) and (limit is None or len(chosen.get(group, [])) < limit):
            chosen.setdefault(group, []).append(sample_id)
    if not chosen:
        raise SampleError(f"{folder}: no {level[:-1]} samples in split {split!r}")
    return [i for ids in chosen.values() for i in ids]


def dataset_samples(folder: str | Path, level: str, split: str = "test", limit: int | None = None,
                    skip: frozenset[str] = frozenset()) -> Iterator[Sample]:
    """The samples :func:`dataset_ids` chooses, less the ids in ``skip``, each compared with its program."""
    wanted = set(dataset_ids(folder, level, split, limit)) - skip
    key = _group_column(level)
    for batch in _table(folder, level, ["id", key, "code", "points", "normals"]).to_batches():
        rows = batch.select(["id", key, "code"]).to_pylist()
        points, normals = _clouds(batch.column("points")), _clouds(batch.column("normals"))
        for i, row in enumerate(rows):
            if row["id"] in wanted:
                yield Sample(row["id"], key, row[key], points(i), normals(i), reference_code=row["code"])


def _clouds(column):
    """Row i of a ``list<fixed_size_list<float32, 3>>`` column as an (N,3) array, without Python lists (a
    shard's clouds are millions of floats; converting them row by row would hold the GIL for seconds)."""
    offsets = column.offsets.to_numpy()
    flat = column.values.flatten().to_numpy(zero_copy_only=False).reshape(-1, 3)
    return lambda i: np.array(flat[offsets[i]:offsets[i + 1]], dtype=np.float32)


def mesh_files(inputs: Sequence[str | Path]) -> list[tuple[str, Path]]:
    """(id, path) of every mesh or point file named, or found under a named folder (ids are paths relative
    to that folder), sorted within each folder."""
    found: list[tuple[str, Path]] = []
    for item in map(Path, inputs):
        if item.is_dir():
            files = sorted(p for p in item.rglob("*") if p.is_file() and p.suffix.lower() in SUFFIXES)
            if not files:
                raise SampleError(f"{item}: no mesh or point files ({', '.join(sorted(SUFFIXES))}) in this folder")
            found += [(p.relative_to(item).as_posix(), p) for p in files]
        elif item.is_file():
            if item.suffix.lower() not in SUFFIXES:
                raise SampleError(f"{item}: unknown suffix {item.suffix or '(none)'!r}; "
                                  f"expected one of {', '.join(sorted(SUFFIXES))}")
            found.append((item.name, item))
        else:
            raise SampleError(f"{item}: no such file or folder")
    ids = [i for i, _ in found]
    if len(set(ids)) != len(ids):
        twice = sorted({i for i in ids if ids.count(i) > 1})
        raise SampleError(f"two inputs share the id {twice[0]!r}; evaluate them in separate runs")
    return found


def mesh_samples(inputs: Sequence[str | Path], limit: int | None = None, n_points: int = INPUT_POINTS,
                 seed: int = 0, skip: frozenset[str] = frozenset(),
                 scan: ScanSettings | None = None) -> Iterator[Sample]:
    """Each file's input as ``meshcoder reconstruct`` and the studio read it (:func:`inference.loading.load_input`:
    meshes sampled to ``n_points`` with their pieces as part ids, point files whole), compared with the mesh's
    own surface or with all the file's points. A mesh's published program is the ``.py`` file of the same stem
    beside it, when there is one. With ``scan``, the input is instead a simulated scan of the file's surface
    (``inference.scan``, at most ``n_points``, no part ids), still compared with the whole surface."""
    for sample_id, path in mesh_files(inputs)[:limit]:
        if sample_id in skip:
            continue
        try:
            loaded, reference = _input_and_reference(path, n_points, seed, scan)
            published = _published_program(path) if is_mesh_file(path) else None
        except (PointCloudError, OSError, ValueError) as exc:
            raise SampleError(str(exc) if str(path) in str(exc) else f"{path}: {exc}") from None
        yield Sample(sample_id, "file", sample_id, loaded.points, loaded.normals, reference=reference,
                     part_ids=loaded.part_ids, published_code=published,
                     scan=None if scan is None else scan.record())


def _input_and_reference(path: Path, n_points: int, seed: int, scan: ScanSettings | None
                         ) -> tuple[LoadedInput, tuple[np.ndarray, np.ndarray | None]]:
    """The file's input (as read, or a simulated scan of it) and its whole surface (a point file: all its points;
    their normals, if any, cull the scan's back faces)."""
    if is_mesh_file(path):
        mesh = load_mesh(path)
        if scan is None:
            return load_input(path, n_points, seed=seed), mesh
        cloud = scan_mesh(*mesh, n_points, scan, seed=seed)
        return LoadedInput(cloud.points, cloud.normals, None, None), mesh
    whole = load_input(path, n_points, seed=seed)
    if scan is None:
        return whole, (whole.points, None)
    cloud = scan_points(whole.points, whole.normals, n_points, scan, seed=seed)
    return LoadedInput(cloud.points, cloud.normals, None, None), (whole.points, None)


def _published_program(mesh: Path) -> str | None:
    program = mesh.with_suffix(".py")
    return program.read_text(encoding="utf-8") if program.is_file() else None


def file_name(sample_id: str) -> str:
    """A file-system-safe stem for a sample id (path separators and odd characters become '_')."""
    return re.sub(r"[^A-Za-z0-9._-]", "_", sample_id)
