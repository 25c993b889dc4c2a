"""Model speed: training samples/s of a config on a dataset, and generation seconds per part.

Training: a fresh run of CONFIG on DATA for --steps steps (the first --warmup steps are not timed).
Generation: the model (bundled name or run folder; default the bundled part-cpu) decodes --parts clouds of
DATA's test split with the KV cache, greedily and as best-of-N candidates (decoding only), in three ways taking
turns on each part: the HF forward without the grammar (the baseline), the fast stepper without it, and the
fast stepper with the program grammar (what ``model.generate`` does).

Usage: OMP_NUM_THREADS=1 python benchmarks/model_speed.py --data DIR [--config part-cpu] [--steps 12]
       [--model part-cpu] [--parts 8] [-n 8]
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import torch


def training_speed(config: str, data: list[str], steps: int, warmup: int) -> tuple[float, float]:
    """(samples/s, tokens/s) over steps warmup+1..steps of a fresh run."""
    from inference.model.train import train

    with tempfile.TemporaryDirectory() as tmp:
        run = Path(tmp) / "run"
        train(config, data, run, stop_after=warmup, progress=False)
        train(config, data, run, resume=True, stop_after=steps, progress=False)
        last = [json.loads(line) for line in (run / "metrics.jsonl").read_text().splitlines()][-1]
    return last["samples_per_s"], last["tokens_per_s"]


# (label, decoding backend, constrained): the first is the decoding before the fast stepper and the grammar
VARIANTS = (("baseline: HF forward, plain", "hf", False), ("fast stepper, plain", "layers", False),
            ("fast stepper, constrained", "layers", True))


def generation_speed(model_name: str, data: list[str], parts: int, n: int) -> dict[str, dict[str, float]]:
    """Per variant: wall seconds per part greedy and for ``n`` candidates (greedy + n-1 samples at 0.7), the
    process CPU seconds of each (on one thread: the wall time of an idle core), and the greedy tokens per part.
    The variants take turns on each part, so they share the machine's load."""
    from inference.model import load_model
    from inference.model.data import body, load_samples
    from inference.model.train import validation_set

    model = load_model(model_name)
    samples = validation_set(load_samples(data, model.config.kind, "test"), parts)
    totals = {label: dict.fromkeys(("greedy_s", "greedy_cpu", "best_of_s", "best_of_cpu", "tokens"), 0.0)
              for label, _, _ in VARIANTS}
    model.generate(samples.points[0].astype("float32"), n=n, max_tokens=8)  # warm-up (and the grammar's tables)
    for i in range(len(samples)):
        points, normals = samples.points[i].astype("float32"), samples.normals[i].astype("float32")
        for label, backend, constrained in VARIANTS:
            start, start_cpu = time.perf_counter(), time.process_time()
            code = model.generate(points, normals, n=1, temperature=0.0, constrained=constrained, backend=backend)[0]
            middle, middle_cpu = time.perf_counter(), time.process_time()
            model.generate(points, normals, n=n, temperature=0.7, constrained=constrained, backend=backend)
            end, end_cpu = time.perf_counter(), time.process_time()
            t = totals[label]
            t["greedy_s"] += middle - start
            t["greedy_cpu"] += middle_cpu - start_cpu
            t["best_of_s"] += end - middle
            t["best_of_cpu"] += end_cpu - middle_cpu
            t["tokens"] += len(model.tokenizer.encode(body(code)))
    return {label: {k: v / len(samples) for k, v in t.items()} for label, t in totals.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True, help="dataset folder(s), comma-separated")
    parser.add_argument("--config", default="part-cpu")
    parser.add_argument("--steps", type=int, default=12, help="training steps (0: no training figure)")
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--model", default="part-cpu", help="bundled model name or run folder")
    parser.add_argument("--parts", type=int, default=8)
    parser.add_argument("-n", type=int, default=8, help="candidates of the best-of-N figure")
    args = parser.parse_args()
    data = args.data.split(",")
    print(f"torch {torch.__version__}, {torch.get_num_threads()} thread(s), "
          f"device {'cuda' if torch.cuda.is_available() else 'cpu'}, load average {os.getloadavg()[0]:.1f}")
    if args.steps:
        sps, tps = training_speed(args.config, data, args.steps, args.warmup)
        print(f"training {args.config}: {sps:.2f} samples/s, {tps:.0f} tokens/s")
    figures = generation_speed(args.model, data, args.parts, args.n)
    print(f"generation ({args.model}, {args.parts} test parts, KV cache; wall s, then CPU s = one idle core):\n"
          f"| decoding | greedy s/part | greedy CPU s/part | greedy tokens/part | best-of-{args.n} s/part | "
          f"best-of-{args.n} CPU s/part |\n|---|---|---|---|---|---|")
    base = figures[VARIANTS[0][0]]

    def cell(f: dict[str, float], key: str) -> str:
        return f"{f[key]:.3f} ({base[key] / f[key]:.1f}x)"

    for label, f in figures.items():
        print(f"| {label} | {cell(f, 'greedy_s')} | {cell(f, 'greedy_cpu')} | {f['tokens']:.0f} | "
              f"{cell(f, 'best_of_s')} | {cell(f, 'best_of_cpu')} |")
    print(f"load average after: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
