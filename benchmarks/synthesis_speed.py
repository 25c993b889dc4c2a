"""Synthesis speed: parts/s/worker for each part family and objects/s/worker for each object category.

Each sample is the full pipeline (draw, execute, normalise, order, execute again, sample the point cloud) on
one warm executor. The baseline, measured in the same run, is the executor's round trip on an empty script;
"x baseline" says how many empty round trips one sample costs.

Usage: python benchmarks/synthesis_speed.py [-n 20] [--points 16384] [--workers 1]
"""

from __future__ import annotations

import argparse
import time

from inference.synthesis.pipeline import SynthesisError, generators, local_synth
from shape_api.executor import ExecutorPool

EMPTY = "from bpy_lib import *\ndelete_all()\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=20, help="samples per family / category")
    parser.add_argument("--points", type=int, default=16384)
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_args()
    with ExecutorPool(args.workers, timeout=30.0) as pool:
        pool.map([EMPTY] * args.workers)  # warm every worker
        start = time.perf_counter()
        for _ in range(10):
            pool.map([EMPTY] * args.workers)
        baseline = (time.perf_counter() - start) / 10
        print(f"baseline: empty-script round trip {baseline * 1000:.1f} ms ({args.workers} worker(s), in parallel)")
        synth = local_synth(pool.map)
        for kind, unit in (("part", "parts"), ("object", "objects")):
            print(f"\n{'family' if kind == 'part' else 'category':<14} {unit + '/s/worker':>16} {'ms/sample':>10} "
                  f"{'x baseline':>11} {'failed':>7}")
            for name in generators(kind):
                jobs = [(name, seed) for seed in range(args.n)]
                start = time.perf_counter()
                out = synth(kind, jobs, args.points)
                seconds = time.perf_counter() - start
                per_sample = seconds * args.workers / args.n
                failed = sum(isinstance(o, SynthesisError) for o in out)
                print(f"{name:<14} {1 / per_sample:>16.2f} {per_sample * 1000:>10.1f} "
                      f"{per_sample / baseline:>11.1f} {failed:>7}")


if __name__ == "__main__":
    main()
