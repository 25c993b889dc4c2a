"""Synthesis speed: parts/s/worker for each part family and objects/s/worker for each object category, and
the projection to a 100,000-object dataset on 2 cores.

Each sample is the full pipeline (draw, execute, normalise, order, execute again, sample the point cloud) on
warm executors. The baseline, measured in the same run, is the executor's round trip on an empty script;
"x baseline" says how many empty round trips one sample costs. The projection assumes the categories in equal
shares, one worker per core, and the per-worker rate measured here (run with ``--workers 2`` on a 2-core
machine to include the contention of two workers).

Usage: python benchmarks/synthesis_speed.py [-n 20] [--points 16384] [--workers 1] [--kind object]
                                            [--category all|paper|NAME]
"""

from __future__ import annotations

import argparse
import time

from inference.synthesis.dataset import resolve_names
from inference.synthesis.pipeline import SynthesisError, generators, local_synth
from shape_api.executor import ExecutorPool

EMPTY = "from bpy_lib import *\ndelete_all()\n"
TARGET_OBJECTS = 100_000
CORES = 2
OVERNIGHT_HOURS = 10.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=20, help="samples per family / category")
    parser.add_argument("--points", type=int, default=16384)
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--kind", choices=("part", "object", "both"), default="both")
    parser.add_argument("--category", default="all", help="object categories: a key or paper name, all, paper")
    args = parser.parse_args()
    kinds = ("part", "object") if args.kind == "both" else (args.kind,)
    with ExecutorPool(args.workers, timeout=30.0) as pool:
        pool.map([EMPTY] * args.workers)  # warm every worker
        start = time.perf_counter()
        for _ in range(10):
            pool.map([EMPTY] * args.workers)
        baseline = (time.perf_counter() - start) / 10
        print(f"baseline: empty-script round trip {baseline * 1000:.1f} ms ({args.workers} worker(s), in parallel)")
        synth = local_synth(pool.map)
        object_seconds = []
        for kind in kinds:
            unit = f"{kind}s"
            print(f"\n{'family' if kind == 'part' else 'category':<20} {unit + '/s/worker':>16} {'ms/sample':>10} "
                  f"{'x baseline':>11} {'failed':>7}")
            names = list(generators(kind)) if kind == "part" else resolve_names(kind, args.category)
            for name in names:
                jobs = [(name, seed) for seed in range(args.n)]
                start = time.perf_counter()
                out = synth(kind, jobs, args.points)
                seconds = time.perf_counter() - start
                per_sample = seconds * args.workers / args.n
                failed = sum(isinstance(o, SynthesisError) for o in out)
                print(f"{name:<20} {1 / per_sample:>16.2f} {per_sample * 1000:>10.1f} "
                      f"{per_sample / baseline:>11.1f} {failed:>7}")
                if kind == "object":
                    object_seconds.append(per_sample)
    if object_seconds:
        mean = sum(object_seconds) / len(object_seconds)
        slowest = max(object_seconds)
        hours = TARGET_OBJECTS * mean / CORES / 3600
        print(f"\nprojection: {TARGET_OBJECTS:,} objects over {len(object_seconds)} categories in equal shares on "
              f"{CORES} cores: {mean * 1000:.0f} ms/object/worker (slowest category {slowest * 1000:.0f} ms) -> "
              f"{hours:.1f} h ({'fits' if hours <= OVERNIGHT_HOURS else 'does not fit'} a {OVERNIGHT_HOURS:.0f} h "
              f"night; {TARGET_OBJECTS * slowest / CORES / 3600:.1f} h if all were the slowest)")


if __name__ == "__main__":
    main()
