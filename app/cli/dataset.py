"""``meshcoder dataset``: synthesise part or object datasets (sharded Parquet), report on them, draw galleries."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tqdm import tqdm

from app.cli._common import InputError, cannot_write, output_folder, positive_int, worker_count


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "dataset", help="synthesise, summarise or draw procedural part/object datasets",
        description="Synthesise datasets of shape programs with their point clouds (sharded Parquet + index.json), "
                    "write a statistics report, or draw sample galleries.")
    sub = parser.add_subparsers(title="dataset commands", metavar="WHAT", required=True)
    for what, option, helptext, choice in (
            ("parts", "--family", "part programs of one family (or all)", "a family, or 'all'"),
            ("objects", "--category", "indoor objects of one category (or all)",
             "a category key or paper name in any case (dining_table, TableDining), 'all' (every category) or "
             "'paper' (the paper's 41)")):
        p = sub.add_parser(what, help=helptext, description=f"Write N {helptext} per name into DIR. Resumable: "
                           "samples already in DIR are skipped. Splits are 70/15/15 by seed.")
        p.add_argument(option, dest="name", required=True, metavar="NAME", help=choice)
        p.add_argument("-n", type=positive_int, required=True, metavar="N", help="samples per family/category")
        p.add_argument("-o", "--output", type=Path, required=True, metavar="DIR", help="dataset folder")
        p.add_argument("--workers", type=positive_int, default=1, metavar="K", help="Blender workers (default 1)")
        p.add_argument("--seed", type=int, default=0, metavar="S", help="first seed (seeds S..S+N-1; default 0)")
        p.add_argument("--points", type=positive_int, default=16384, metavar="P", help="points per sample")
        p.add_argument("--shard-size", type=positive_int, default=2000, metavar="M",
                       help="samples per shard, at most 2000 (default 2000)")
        p.add_argument("--ray", metavar="ADDRESS", default=None,
                       help="run on a Ray cluster ('local' starts one here); needs the 'ray' extra")
        p.set_defaults(handler=handle_generate, command=f"dataset {what}", kind=what[:-1])
    p = sub.add_parser("stats", help="write a markdown report with plots about a dataset folder",
                       description="Write DIR/stats/report.md with PNG plots: samples per family/category, parts "
                                   "per object, code length (characters and tokens), bounding boxes.")
    p.add_argument("folder", type=Path, metavar="DIR")
    p.add_argument("-o", "--output", type=Path, default=None, metavar="OUT", help="report folder (DIR/stats)")
    p.set_defaults(handler=handle_stats, command="dataset stats")
    p = sub.add_parser("gallery", help="draw one PNG grid per family and per category",
                       description="Synthesise a few samples of every family and category and draw them.")
    p.add_argument("-o", "--output", type=Path, required=True, metavar="DIR")
    p.add_argument("-n", type=positive_int, default=8, metavar="N", help="samples per grid (default 8)")
    p.add_argument("--seed", type=int, default=0, metavar="S")
    p.add_argument("--category", default=None, metavar="NAME",
                   help="only these object categories: a key or paper name, 'all' or 'paper' (default: every "
                        "family and category)")
    p.set_defaults(handler=handle_gallery, command="dataset gallery")


def _synth(args: argparse.Namespace):
    from inference.synthesis.pipeline import local_synth

    if args.ray:
        from inference.synthesis.ray_synth import RaySynth

        synth = RaySynth(args.ray, args.workers)
        return synth, synth.close, 8 * args.workers
    from shape_api.executor import ExecutorPool

    pool = ExecutorPool(args.workers)
    return local_synth(pool.map), pool.close, 8 * args.workers


def handle_generate(args: argparse.Namespace) -> int:
    from inference.synthesis import dataset

    if args.shard_size > dataset.SHARD_SIZE:
        raise InputError(f"--shard-size {args.shard_size}: at most {dataset.SHARD_SIZE} samples per shard")
    try:
        names = dataset.resolve_names(args.kind, args.name)
        shards = dataset.plan(args.kind, names, args.n, args.seed, args.shard_size)
        output_folder(args.output)
        if args.ray in (None, "local"):  # a cluster's workers run on its machines, not this one
            args.workers = worker_count(args)
        synth, close, batch = _synth(args)
    except dataset.DatasetError as exc:
        raise InputError(str(exc)) from None
    bar = tqdm(total=len(names) * args.n, desc=f"{args.kind}s", unit="sample", file=sys.stderr, disable=None)
    try:
        index = dataset.generate(args.kind, shards, args.output, synth, args.points, batch, bar.update)
    except dataset.DatasetError as exc:
        raise InputError(str(exc)) from None
    except OSError as exc:
        raise cannot_write(args.output, exc) from None
    finally:
        bar.close()
        close()
    failed = [f for f in index["failed"] if any(f["id"].startswith(f"{n}-") for n in names)]
    print(f"{args.output}: {index['samples']} samples in {len(index['shards'])} shards"
          + (f"; {len(failed)} seeds gave no valid sample (see index.json)" if failed else ""))
    return 0


def handle_stats(args: argparse.Namespace) -> int:
    from inference.synthesis import dataset, stats

    if not args.folder.is_dir():
        raise InputError(f"{args.folder}: {'not a folder' if args.folder.exists() else 'no such folder'}")
    if args.output is not None:
        output_folder(args.output)
    try:
        report = stats.write_report(args.folder, args.output)
    except dataset.DatasetError as exc:
        raise InputError(str(exc)) from None
    except OSError as exc:
        raise cannot_write(args.output or args.folder / "stats", exc) from None
    print(f"wrote {report}")
    return 0


def handle_gallery(args: argparse.Namespace) -> int:
    from inference.synthesis import dataset
    from inference.synthesis.gallery import write_galleries
    from shape_api.executor import Executor

    try:
        categories = None if args.category is None else dataset.resolve_names("object", args.category)
    except dataset.DatasetError as exc:
        raise InputError(str(exc)) from None
    with Executor(incremental=False) as executor:
        paths = write_galleries(args.output, executor, args.n, args.seed, categories)
    print(f"wrote {len(paths)} galleries to {args.output}")
    return 0
