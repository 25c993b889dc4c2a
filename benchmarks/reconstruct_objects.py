"""Object-level reconstruction: voxel IoU 32³, L2 CD (shapes scaled to [-1,1]³) and seconds per object on the
17 synthesized categories and the reference GLBs (sampled to 16,384 points), with an optional ablation.

    PYTHONPATH=. python benchmarks/reconstruct_objects.py --per-category 1 --seed 900000
    PYTHONPATH=. python benchmarks/reconstruct_objects.py --ablation --categories chair dining_table vase
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from benchmarks._reconstruct_common import Figures, measure, samples
from inference.pointcloud import load_mesh, sample_surface
from inference.reconstruct.pools import make_pool
from inference.synthesis.objects import CATEGORIES

REFERENCE = Path(__file__).resolve().parent.parent / "../shared/reference/meshcoder_examples"  # skipped when absent
ABLATION = [("fit", True), ("fit", False), ("model", True), ("model", False), ("hybrid", True), ("hybrid", False)]


def _row(name: str, figures: list[Figures]) -> str:
    ok = 100 * sum(f.executes for f in figures) / len(figures)
    return (f"{name:16} {len(figures):3d} {statistics.mean(f.iou for f in figures):6.3f} "
            f"{statistics.mean(f.cd for f in figures):9.2e} {statistics.median(f.seconds for f in figures):7.1f} "
            f"{statistics.mean(f.parts for f in figures):6.1f} {ok:5.0f}%")


def _stages(figures: list[Figures]) -> str:
    names = sorted({k for f in figures for k in f.stage_seconds})
    return " ".join(f"{k} {statistics.mean(f.stage_seconds.get(k, 0.0) for f in figures):.1f}s" for k in names)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-category", type=int, default=1)
    parser.add_argument("--seed", type=int, default=900000)
    parser.add_argument("--budget", type=float, default=20.0)
    parser.add_argument("--categories", nargs="*", default=list(CATEGORIES))
    parser.add_argument("--no-reference", action="store_true")
    parser.add_argument("--ablation", action="store_true", help="fit/model/hybrid, with and without refinement")
    args = parser.parse_args()
    pool = make_pool(2)
    header = f"{'object':16} {'n':>3} {'IoU':>6} {'CD':>9} {'med s':>7} {'parts':>6} {'exec':>6}"
    try:
        jobs = [(c, args.seed + i) for c in args.categories for i in range(args.per_category)]
        objects = [(s.name, s.points, s.normals, s.vertices, s.faces) for s in samples("object", jobs, pool)]
        if not args.no_reference and REFERENCE.is_dir():
            for glb in sorted(REFERENCE.glob("*.glb")):
                v, f = load_mesh(glb)
                p, n = sample_surface(v, f, 16384, seed=0)
                objects.append((f"ref:{glb.stem}", p, n, v, f))
        configs = ABLATION if args.ablation else [("hybrid", True)]
        for method, refine in configs:
            print(f"\nmethod {method}, refinement {'on' if refine else 'off'}, budget {args.budget:g} s")
            print(header)
            figures_of: dict[str, list[Figures]] = {}
            for name, p, n, v, f in objects:
                fig = measure(p, n, v, f, pool, budget_s=args.budget, method=method, seed=0,
                              refine_literals=refine)
                figures_of.setdefault(name, []).append(fig)
                print(_row(name, [fig]), flush=True)
            flat = [fig for figs in figures_of.values() for fig in figs]
            synthetic = [fig for name, figs in figures_of.items() if not name.startswith("ref:") for fig in figs]
            if synthetic:
                print(_row("ALL synthetic", synthetic))
            print(_row("ALL", flat))
            print("time per stage:", _stages(flat))
    finally:
        pool.close()


if __name__ == "__main__":
    main()
