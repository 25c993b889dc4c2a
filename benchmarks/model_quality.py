"""Model-only part reconstruction quality per family: executable rate, IoU and CD of the greedy program and of
the best of N (greedy + N-1 samples, picked by executed CD), on a test split.

Decoding is constrained to the program language (``model.generate``'s default); ``--unconstrained`` measures the
plain decoder instead.

Usage: OMP_NUM_THREADS=1 python benchmarks/model_quality.py --data DIR[,DIR] [--model part-cpu] [--per-family 4]
       [-n 8] [--unconstrained] [--json OUT.json]
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict

import numpy as np

from inference.model import load_model
from inference.model.data import load_samples
from inference.model.scoring import evaluate
from shape_api.executor import Executor


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True)
    parser.add_argument("--model", default="part-cpu")
    parser.add_argument("--split", default="test")
    parser.add_argument("--per-family", type=int, default=4)
    parser.add_argument("-n", type=int, default=8)
    parser.add_argument("--unconstrained", action="store_true", help="plain decoding (no program grammar)")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    model = load_model(args.model)
    samples = load_samples(args.data.split(","), model.config.kind, args.split)
    picked: dict[str, list[int]] = defaultdict(list)
    for i in sorted(range(len(samples)), key=lambda i: samples.ids[i]):
        if len(picked[samples.names[i]]) < args.per_family:
            picked[samples.names[i]].append(i)
    rows = []
    with Executor(timeout=10.0) as executor:
        for family, index in picked.items():
            for i in index:
                r = evaluate(model, executor, samples.points[i].astype(np.float32),
                             samples.normals[i].astype(np.float32), n=args.n, constrained=not args.unconstrained)
                rows.append({"id": samples.ids[i], "family": family, "greedy_ok": r["greedy"].ok,
                             "greedy_iou": r["greedy"].iou, "greedy_cd": r["greedy"].cd, "best_ok": r["best"].ok,
                             "best_iou": r["best"].iou, "best_cd": r["best"].cd, "greedy_s": r["greedy_s"],
                             "best_of_s": r["best_of_s"], "greedy_error": r["greedy"].error})
                print(f"{samples.ids[i]}: greedy ok={r['greedy'].ok} iou={r['greedy'].iou:.3f} | best-of-{args.n} "
                      f"iou={r['best'].iou:.3f} | {r['greedy_s']:.2f} s {r['greedy'].error[-120:]}", flush=True)
    print(f"\n| family | parts | exec (greedy) | IoU greedy | IoU best-of-{args.n} | exec (best-of-{args.n}) |"
          f" CD greedy (executed) |\n|---|---|---|---|---|---|---|")
    for family in [*picked, "all"]:
        group = [r for r in rows if family in ("all", r["family"])]
        ok_cd = [r["greedy_cd"] for r in group if r["greedy_ok"]]
        print(f"| {family} | {len(group)} | {np.mean([r['greedy_ok'] for r in group]):.0%} | "
              f"{np.mean([r['greedy_iou'] for r in group]):.3f} | {np.mean([r['best_iou'] for r in group]):.3f} | "
              f"{np.mean([r['best_ok'] for r in group]):.0%} | "
              f"{np.mean(ok_cd) if ok_cd else float('nan'):.4f} |")
    print(f"\ngreedy generation: {np.mean([r['greedy_s'] for r in rows]):.3f} s/part; best-of-{args.n} decoding "
          f"{np.mean([r['best_of_s'] for r in rows]):.3f} s/part")
    if args.json:
        with open(args.json, "w") as handle:
            json.dump(rows, handle, indent=1)


if __name__ == "__main__":
    main()
