"""Synthetic datasets on disk: sharded Parquet (one shard per <= SHARD_SIZE samples of one family or category)
plus ``index.json`` with counts and the generator version; deterministic splits by seed; resumable writes.

Columns: ``id, split, kind, family|category, seed, code, part_names, points, normals, part_ids`` with points
and normals stored as ``list<fixed_size_list<float32, 3>>`` and ``part_ids`` (``list<int32>``, aligned with
``points``) the index into ``part_names`` of the part each point was sampled on. A shard is written to a
temporary name and renamed when complete, so an interrupted job leaves only whole shards and a rerun skips them.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from inference.meshcoder_dataset import DatasetError
from inference.synthesis.pipeline import KINDS, Sample, Synth, SynthesisError, generators
from shape_api.atomic import atomic_path, write_text

GENERATOR_VERSION = "1.1"  # 1.1: per-point part_ids
# Versions whose shards can still be read (1.0 lacks part_ids); only this version's shards can be appended to.
READABLE_VERSIONS = ("1.0", GENERATOR_VERSION)
SHARD_SIZE = 2000
SPLITS = (("train", 70), ("val", 15), ("test", 15))
INDEX = "index.json"
POINT = pa.list_(pa.float32(), 3)


def name_column(kind: str) -> str:
    return "family" if kind == "part" else "category"


def schema(kind: str) -> pa.Schema:
    fields = [("id", pa.string()), ("split", pa.string()), ("kind", pa.string()), (name_column(kind), pa.string()),
              ("seed", pa.int64()), ("code", pa.string()), ("part_names", pa.list_(pa.string())),
              ("points", pa.list_(POINT)), ("normals", pa.list_(POINT)), ("part_ids", pa.list_(pa.int32()))]
    return pa.schema(fields, metadata={"generator_version": GENERATOR_VERSION})


def split_of(seed: int) -> str:
    """'train', 'val' or 'test' (70/15/15) from a hash of the seed: stable across runs and machines."""
    bucket = int.from_bytes(hashlib.blake2b(str(int(seed)).encode(), digest_size=8).digest(), "little") % 100
    for split, share in SPLITS:
        if bucket < share:
            return split
        bucket -= share
    raise AssertionError("split shares must add up to 100")


def sample_id(name: str, seed: int) -> str:
    return f"{name}-{int(seed):08d}"


@dataclass(frozen=True)
class Shard:
    kind: str
    name: str
    index: int
    seeds: tuple[int, ...]

    @property
    def file(self) -> str:
        return f"{self.kind}s-{self.name}-{self.index:05d}.parquet"


def resolve_names(kind: str, name: str) -> list[str]:
    """``[name]``, or every family / category for 'all'; DatasetError naming the choices otherwise. Objects
    also take a paper name in any case, or 'paper' (see :func:`inference.synthesis.objects.select`)."""
    if kind not in KINDS:
        raise DatasetError(f"dataset: kind must be one of {KINDS}, got {kind!r}")
    if kind == "object":
        from inference.synthesis.objects import select

        try:
            return select(name)
        except ValueError as exc:
            raise DatasetError(f"dataset: {exc}") from None
    table = generators(kind)
    if name == "all":
        return list(table)
    if name not in table:
        what = "family" if kind == "part" else "category"
        raise DatasetError(f"dataset: unknown {what} {name!r}; choose from all, {', '.join(table)}")
    return [name]


def plan(kind: str, names: Sequence[str], n: int, seed: int = 0, shard_size: int = SHARD_SIZE) -> list[Shard]:
    """Shards for ``n`` samples of each name, seeds ``seed .. seed+n-1``, at most ``shard_size`` per shard."""
    if n < 1 or shard_size < 1:
        raise DatasetError(f"dataset: n and shard_size must be positive, got n={n}, shard_size={shard_size}")
    seeds = list(range(seed, seed + n))
    return [Shard(kind, name, k, tuple(seeds[i:i + shard_size]))
            for name in names for k, i in enumerate(range(0, n, shard_size))]


def to_row(sample: Sample) -> dict:
    """A dataset row; ``points`` and ``normals`` stay (N, 3) float32 arrays until written."""
    return {"id": sample_id(sample.name, sample.seed), "split": split_of(sample.seed), "kind": sample.kind,
            name_column(sample.kind): sample.name, "seed": int(sample.seed), "code": sample.code,
            "part_names": list(sample.part_names), "points": np.asarray(sample.points, np.float32),
            "normals": np.asarray(sample.normals, np.float32), "part_ids": np.asarray(sample.part_ids, np.int32)}


def _cloud_column(clouds: Sequence[np.ndarray]) -> pa.Array:
    offsets = np.concatenate([[0], np.cumsum([len(c) for c in clouds])]).astype(np.int32)
    flat = np.concatenate([np.asarray(c, np.float32).reshape(-1) for c in clouds]) if clouds else \
        np.zeros(0, np.float32)
    values = pa.FixedSizeListArray.from_arrays(pa.array(flat, pa.float32()), 3)
    return pa.ListArray.from_arrays(pa.array(offsets), values, type=pa.list_(POINT))


def _ids_column(ids: Sequence[np.ndarray]) -> pa.Array:
    offsets = np.concatenate([[0], np.cumsum([len(i) for i in ids])]).astype(np.int32)
    flat = np.concatenate([np.asarray(i, np.int32) for i in ids]) if ids else np.zeros(0, np.int32)
    return pa.ListArray.from_arrays(pa.array(offsets), pa.array(flat, pa.int32()))


def rows_table(kind: str, rows: Sequence[dict]) -> pa.Table:
    sch = schema(kind)
    columns = [_cloud_column([r[f.name] for r in rows]) if f.name in ("points", "normals")
               else _ids_column([r[f.name] for r in rows]) if f.name == "part_ids"
               else pa.array([r[f.name] for r in rows], f.type) for f in sch]
    return pa.Table.from_arrays(columns, schema=sch)


def write_shard(path: Path, table: pa.Table) -> None:
    """Write ``table`` atomically (temporary file, then rename)."""
    with atomic_path(path) as temp:
        pq.write_table(table, temp, compression="zstd")


def shard_ids(path: Path, versions: Sequence[str] = (GENERATOR_VERSION,)) -> list[str]:
    """The ids a finished shard holds; DatasetError if it is unreadable or written by a generator version
    not in ``versions`` (by default only this one, as appending needs)."""
    try:
        meta = pq.read_schema(path).metadata or {}
        version = meta.get(b"generator_version", b"?").decode()
        ids = pq.read_table(path, columns=["id"]).column("id").to_pylist()
    except (OSError, pa.ArrowException) as exc:
        raise DatasetError(f"{path}: not a readable dataset shard ({exc}); delete it to regenerate") from exc
    if version not in versions:
        advice = "write into a new folder" if versions == (GENERATOR_VERSION,) else "regenerate it"
        raise DatasetError(f"{path}: written by generator version {version}, this is {GENERATOR_VERSION}; "
                           f"{advice}")
    return ids


Progress = Callable[[int], None]


def generate(kind: str, shards: Sequence[Shard], out: str | Path, synth: Synth, n_points: int = 16384,
             batch: int = 16, progress: Progress | None = None) -> dict:
    """Write every shard's missing samples into ``out`` (ids already written or known to fail are skipped),
    then the index; returns the index. ``synth`` makes the samples of a batch of jobs (``pipeline.local_synth``
    or the Ray one); ``progress(k)`` is told of k more samples done.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    failures = {f["id"]: f for f in _old_failures(out)}
    for shard in shards:
        path = out / shard.file
        have = set(shard_ids(path)) if path.exists() else set()
        todo = [s for s in shard.seeds if sample_id(shard.name, s) not in have | set(failures)]
        if progress and len(shard.seeds) > len(todo):
            progress(len(shard.seeds) - len(todo))
        if not todo:
            continue
        rows = []
        for i in range(0, len(todo), batch):
            jobs = [(shard.name, s) for s in todo[i:i + batch]]
            for job, res in zip(jobs, synth(kind, jobs, n_points), strict=True):
                if isinstance(res, SynthesisError):
                    failures[sample_id(*job)] = {"id": sample_id(*job), "error": str(res)}
                else:
                    rows.append(to_row(res))
            if progress:
                progress(len(jobs))
        table = rows_table(kind, rows)
        if have:
            table = pa.concat_tables([pq.read_table(path), table])
        order = np.argsort(table.column("seed").to_numpy(), kind="stable")
        write_shard(path, table.take(pa.array(order)))
    return write_index(out, list(failures.values()))


def _old_failures(out: Path) -> list[dict]:
    path = out / INDEX
    if not path.exists():
        return []
    try:
        return list(json.loads(path.read_text()).get("failed", []))
    except (json.JSONDecodeError, AttributeError) as exc:
        raise DatasetError(f"{path}: not a valid index file ({exc})") from exc


def write_index(out: str | Path, failures: Sequence[dict] = ()) -> dict:
    """Rebuild ``index.json`` from the shards in ``out``: counts per kind, name and split, shard list."""
    out = Path(out)
    counts: dict[str, dict[str, dict[str, int]]] = {}
    shards = []
    for path in sorted(out.glob("*.parquet")):
        shard_ids(path)
        table = pq.read_table(path, columns=["kind", "split"] + [c for c in ("family", "category")
                                                                 if c in pq.read_schema(path).names])
        kinds = table.column("kind").to_pylist()
        names = table.column("family" if "family" in table.column_names else "category").to_pylist()
        for kind, name, split in zip(kinds, names, table.column("split").to_pylist(), strict=True):
            by_split = counts.setdefault(kind, {}).setdefault(name, {s: 0 for s, _ in SPLITS})
            by_split[split] += 1
        shards.append({"file": path.name, "rows": table.num_rows})
    index = {"generator_version": GENERATOR_VERSION, "shard_size_max": SHARD_SIZE,
             "samples": sum(s["rows"] for s in shards), "counts": counts, "shards": shards,
             "failed": list(failures)}
    write_text(out / INDEX, json.dumps(index, indent=1) + "\n")
    return index


def read_table(folder: str | Path, columns: Sequence[str] | None = None, kind: str | None = None) -> pa.Table:
    """All shards of ``folder`` (optionally one kind) as one table; DatasetError when there are none."""
    folder = Path(folder)
    paths = sorted(folder.glob(f"{kind}s-*.parquet" if kind else "*.parquet"))
    if not paths:
        raise DatasetError(f"{folder}: no dataset shards (*.parquet) found")
    tables = []
    for path in paths:
        shard_ids(path, READABLE_VERSIONS)
        names = pq.read_schema(path).names
        tables.append(pq.read_table(path, columns=[c for c in columns if c in names] if columns else None))
    return pa.concat_tables(tables, promote_options="default")


def iter_rows(folder: str | Path, kind: str | None = None) -> Iterator[dict]:
    """Rows as dicts with ``points``/``normals`` as (N, 3) float32 arrays and ``part_ids`` as an (N,) int32 array."""
    for batch in read_table(folder, kind=kind).to_batches():
        for row in batch.to_pylist():
            row["points"] = np.asarray(row["points"], np.float32).reshape(-1, 3)
            row["normals"] = np.asarray(row["normals"], np.float32).reshape(-1, 3)
            row["part_ids"] = np.asarray(row.get("part_ids") or [], np.int32)
            yield row
