"""Part-level reconstruction (``--single-part``, the paper's Table 4): voxel IoU 32³ per family on synthesized
parts, with L2 CD and seconds per part.

    PYTHONPATH=. python benchmarks/reconstruct_parts.py --per-family 3 --seed 900000
"""

from __future__ import annotations

import argparse
import statistics

from benchmarks._reconstruct_common import measure, samples
from inference.reconstruct.pools import make_pool
from inference.registry import family_of_generator
from inference.synthesis.parts import FAMILIES


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-family", type=int, default=3)
    parser.add_argument("--seed", type=int, default=900000, help="first seed (held out from training seeds)")
    parser.add_argument("--budget", type=float, default=2.0)
    parser.add_argument("--method", default="hybrid")
    parser.add_argument("--no-refine", action="store_true")
    parser.add_argument("--families", nargs="*", default=list(FAMILIES))
    args = parser.parse_args()
    pool = make_pool(2)
    print(f"{'family':12} {'n':>3} {'IoU %':>7} {'paper':>6} {'CD':>9} {'s/part':>7}  chosen")
    try:
        for family in args.families:
            jobs = [(family, args.seed + i) for i in range(args.per_family)]
            figures = [measure(s.points, s.normals, s.vertices, s.faces, pool, single_part=True,
                               budget_s=args.budget, method=args.method, seed=0,
                               refine_literals=not args.no_refine) for s in samples("part", jobs, pool)]
            if not figures:
                print(f"{family:12} no samples")
                continue
            chosen = statistics.multimode(f.family for f in figures)
            paper = family_of_generator(family).published_iou or float("nan")
            print(f"{family:12} {len(figures):3d} {100 * statistics.mean(f.iou for f in figures):7.2f} "
                  f"{paper:6.2f} {statistics.mean(f.cd for f in figures):9.2e} "
                  f"{statistics.mean(f.seconds for f in figures):7.2f}  {','.join(chosen)}", flush=True)
    finally:
        pool.close()


if __name__ == "__main__":
    main()
