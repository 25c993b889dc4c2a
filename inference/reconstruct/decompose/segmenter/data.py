"""Training data from object datasets (generator >= 1.1): per-point semantic label, part centre and category."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa

from inference.synthesis.dataset import read_table

COLUMNS = ["id", "split", "category", "seed", "part_names", "points", "normals", "part_ids"]


def label_of(part_name: str) -> str:
    """The semantic label of a part name: ``'drawer front_3'`` -> ``'drawer front'``."""
    head, sep, tail = part_name.rpartition("_")
    return head if sep and tail.isdigit() else part_name


@dataclass
class Objects:
    """Object clouds with their per-point part index, each part's label and each object's category name."""

    ids: list[str]
    categories: list[str]
    points: list[np.ndarray]
    normals: list[np.ndarray]
    part_ids: list[np.ndarray]
    part_labels: list[list[str]]

    def __len__(self) -> int:
        return len(self.ids)

    def take(self, index: Sequence[int]) -> Objects:
        return Objects(*([getattr(self, f)[i] for i in index] for f in
                         ("ids", "categories", "points", "normals", "part_ids", "part_labels")))

    def sample(self, limit: int, seed: int = 0) -> Objects:
        """At most ``limit`` objects (0: all), drawn at random but kept in their order."""
        if not limit or len(self) <= limit:
            return self
        return self.take(np.sort(np.random.default_rng(seed).permutation(len(self))[:limit]))

    def label_vocabulary(self) -> list[str]:
        return sorted({label for labels in self.part_labels for label in labels})


def _split_lists(column: pa.ChunkedArray) -> list[np.ndarray]:
    """A list column (of numbers or of fixed-size lists of numbers) as one flat numpy array per row."""
    arr = column.combine_chunks()
    flat = arr.flatten()
    if isinstance(flat.type, pa.FixedSizeListType):
        flat = flat.flatten()
    width = arr.type.value_type.list_size if isinstance(arr.type.value_type, pa.FixedSizeListType) else 1
    values = flat.to_numpy(zero_copy_only=False)
    offsets = arr.offsets.to_numpy() - arr.offsets[0].as_py()
    return [values[a * width:b * width].copy() for a, b in zip(offsets[:-1], offsets[1:], strict=True)]


def load_objects(folders: Sequence[str | Path], splits: Sequence[str]) -> Objects:
    """Every object sample of ``splits`` in ``folders`` (each a dataset folder)."""
    out = Objects([], [], [], [], [], [])
    for folder in folders:
        table = read_table(folder, columns=COLUMNS, kind="object")
        if "part_ids" not in table.column_names:
            raise ValueError(f"{folder}: object shards have no part_ids column (generator version < 1.1)")
        keep = np.isin(np.asarray(table.column("split").to_pylist()), list(splits))
        table = table.filter(keep)
        points, normals, ids = (_split_lists(table.column(c)) for c in ("points", "normals", "part_ids"))
        out.ids += table.column("id").to_pylist()
        out.categories += table.column("category").to_pylist()
        out.points += [p.reshape(-1, 3) for p in points]
        out.normals += [n.reshape(-1, 3) for n in normals]
        out.part_ids += [i.astype(np.int64) for i in ids]
        out.part_labels += [[label_of(n) for n in names] for names in table.column("part_names").to_pylist()]
    return out


def part_centres(points: np.ndarray, part_ids: np.ndarray, n_parts: int) -> np.ndarray:
    """(n_parts, 3) mean of each part's points (zeros for a part with no point)."""
    sums = np.zeros((n_parts, 3))
    np.add.at(sums, part_ids, points)
    counts = np.bincount(part_ids, minlength=n_parts)[:, None]
    return (sums / np.maximum(counts, 1)).astype(np.float32)
