"""The family prior's ablation: the engine with and without it, interleaved on one warm pool, same samples.

Part level (``--single-part`` as ``meshcoder eval parts`` runs it, scored by the evaluation's own
``run_sample``): IoU, CD and CPU seconds per part (this process and the executor pool's Blender workers, read
from /proc) per family, with the prior's ratios to the baseline measured in the same run; the order of the two
runs alternates from sample to sample. No deadline (``deadline_s=inf``): both runs do their planned work
whatever the machine's load, so the figures do not depend on it and the CPU seconds compare the work. Also
the classifier's top-1 / top-2 accuracy against the generator's family and its agreement with the family the
full search keeps. With ``--devset N``, the same on the first N val objects of the development set (no
deadline either), time per part from the parts stage::

    PYTHONPATH=. nice -n 15 python benchmarks/family_prior.py --split test
    PYTHONPATH=. nice -n 15 python benchmarks/family_prior.py --families none --devset 3
"""

from __future__ import annotations

import argparse
import functools
import math
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from inference.evaluate import Sample
from inference.evaluate.methods import Program
from inference.evaluate.runner import run_sample, sample_executor
from inference.evaluate.samples import dataset_ids, dataset_samples
from inference.reconstruct import reconstruct
from inference.reconstruct.family_prior.classifier import bundled_prior
from inference.reconstruct.family_prior.train import family_label
from inference.reconstruct.pools import make_pool
from inference.registry import FAMILIES

TICKS = os.sysconf("SC_CLK_TCK")
FAMILY_OF_PROPOSER = {p: f.name for f in FAMILIES for p in f.proposers} | {"box": "primitive"}


def worker_cpu(pool) -> dict[int, float]:
    """CPU seconds so far of each of the pool's worker processes, by pid."""
    out = {}
    for executor in pool.executors:
        pid = executor.worker_pid
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        out[pid] = (int(fields[11]) + int(fields[12])) / TICKS
    return out


def timed(pool, job):
    """``job()``'s result, CPU seconds (this process + the workers that ran throughout) and wall seconds."""
    before, cpu, wall = worker_cpu(pool), time.process_time(), time.perf_counter()
    result = job()
    cpu = time.process_time() - cpu
    after = worker_cpu(pool)
    cpu += sum(after[p] - before[p] for p in after if p in before)
    return result, cpu, time.perf_counter() - wall


def part_rows(samples: list[Sample], pool, budget: float, out: Path) -> list[dict]:
    executor = sample_executor(60.0)
    rows = []
    try:
        for i, sample in enumerate(samples):
            row = {"id": sample.id, "family": sample.group,
                   "label": family_label(sample.group, sample.reference_code or "")}
            row["prior"] = bundled_prior().probabilities(sample.points)
            for prior in ((False, True) if i % 2 == 0 else (True, False)):
                kept = {}

                def method(points, normals, part_ids=None, prior=prior, kept=kept):
                    result, cpu, wall = timed(pool, lambda: reconstruct(
                        points, normals, budget_s=budget, single_part=True, pool=pool, family_prior=prior,
                        deadline_s=math.inf))
                    kept.update(cpu=cpu, wall=wall, chosen=result.parts[0].family)
                    return Program(result.code, len(result.parts))

                scored = run_sample(sample, method, executor, out / ("on" if prior else "off"))
                row["on" if prior else "off"] = {**kept, "iou": scored["iou"], "cd": scored["cd"] or math.inf}
            rows.append(row)
            print(f"{sample.id:24} IoU {row['off']['iou']:.3f} -> {row['on']['iou']:.3f}  CPU "
                  f"{row['off']['cpu']:5.2f} -> {row['on']['cpu']:5.2f} s  {row['off']['chosen']} -> "
                  f"{row['on']['chosen']}  prior top {next(iter(row['prior']))}", flush=True)
    finally:
        executor.close()
    return rows


def summarise(rows: list[dict], key: str = "family") -> None:
    groups: dict[str, list[dict]] = {}
    for r in rows:
        groups.setdefault(r[key], []).append(r)
    print(f"\n{'group':12} {'n':>3} {'IoU off':>8} {'IoU on':>8} {'CD off':>9} {'CD on':>9} {'CPU off':>8} "
          f"{'CPU on':>7} {'ratio':>6}")
    for name, g in [*sorted(groups.items()), ("all", rows)]:
        cpu_off, cpu_on = (sum(r[m]["cpu"] for r in g) for m in ("off", "on"))
        print(f"{name:12} {len(g):3d} {100 * statistics.mean(r['off']['iou'] for r in g):8.2f} "
              f"{100 * statistics.mean(r['on']['iou'] for r in g):8.2f} "
              f"{statistics.mean(r['off']['cd'] for r in g):9.2e} {statistics.mean(r['on']['cd'] for r in g):9.2e} "
              f"{cpu_off / len(g):8.2f} {cpu_on / len(g):7.2f} {cpu_on / max(cpu_off, 1e-9):6.2f}")
    wall = sum(r["on"]["wall"] for r in rows) / max(sum(r["off"]["wall"] for r in rows), 1e-9)
    median = statistics.median(r["on"]["cpu"] / max(r["off"]["cpu"], 1e-9) for r in rows)
    total = sum(r["on"]["cpu"] for r in rows) / max(sum(r["off"]["cpu"] for r in rows), 1e-9)
    print(f"CPU time with / without the prior: total {total:.2f}x, median per part {median:.2f}x; wall {wall:.2f}x")


def accuracy(rows: list[dict]) -> None:
    labelled = [r for r in rows if r.get("label")]
    top = [list(r["prior"]) for r in labelled]
    if labelled:
        t1 = np.mean([t[0] == r["label"] for t, r in zip(top, labelled, strict=True)])
        t2 = np.mean([r["label"] in t[:2] for t, r in zip(top, labelled, strict=True)])
        print(f"classifier vs the generator's family: top-1 {100 * t1:.1f} %, top-2 {100 * t2:.1f} % "
              f"({len(labelled)} parts)")
    chosen = [FAMILY_OF_PROPOSER.get(r["off"]["chosen"], r["off"]["chosen"]) for r in rows]
    agree1 = np.mean([c == list(r["prior"])[0] for c, r in zip(chosen, rows, strict=True)])
    agree2 = np.mean([c in list(r["prior"])[:2] for c, r in zip(chosen, rows, strict=True)])
    print(f"classifier vs the family the full search keeps: top-1 {100 * agree1:.1f} %, top-2 {100 * agree2:.1f} %")


def devset_rows(n: int, pool, seed: int, start: int = 0) -> list[dict]:
    from benchmarks._shared import reference_examples
    from benchmarks.devset_reconstruct import DEFAULT_DATA, sample_of
    from inference.devset import read_manifest, select
    from inference.scoring import score
    from shape_api.executor.result import merge_parts

    examples = reference_examples()
    shared = examples.parents[1] if examples is not None else None
    entries = sorted((e for e in select(read_manifest(DEFAULT_DATA), "val", copies=False)
                      if e.source != "reference"), key=lambda e: e.name)[start:start + n]
    rows = []
    for i, entry in enumerate(entries):
        sample = sample_of(entry, DEFAULT_DATA, shared, seed)
        row = {"id": entry.name, "family": entry.category}
        for prior in ((False, True) if i % 2 == 0 else (True, False)):
            marks: list[tuple[str, float]] = []
            result, cpu, wall = timed(pool, functools.partial(
                reconstruct, sample.points, sample.normals, up=entry.up, pool=pool, deadline_s=math.inf,
                family_prior=prior, progress=lambda stage, fraction, message, part=None, marks=marks:
                marks.append((stage, time.perf_counter()))))
            run = pool.map([result.code])[0]
            figures = score(merge_parts(run.parts, sorted(run.parts), canonical=True), sample.reference,
                            n_points=100_000) if run.ok and run.parts else None
            parts_s = next(t for s, t in marks if s == "assembly") - max(t for s, t in marks if s == "decomposition")
            row["on" if prior else "off"] = {"iou": figures.iou if figures else 0.0,
                                             "cd": figures.cd if figures else math.inf, "cpu": cpu, "wall": wall,
                                             "per_part": parts_s / len(result.parts), "parts": len(result.parts),
                                             "chosen": ""}
        rows.append(row)
        print(f"{entry.name:24} IoU {row['off']['iou']:.3f} -> {row['on']['iou']:.3f}  CPU {row['off']['cpu']:6.1f} "
              f"-> {row['on']['cpu']:6.1f} s  wall s/part {row['off']['per_part']:.2f} -> {row['on']['per_part']:.2f}"
              f"  parts {row['off']['parts']} -> {row['on']['parts']}", flush=True)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=Path("/work/data/eval/parts"))
    parser.add_argument("--split", default="test")
    parser.add_argument("--limit", type=int, default=None, help="samples per family")
    parser.add_argument("--skip", type=int, default=0, help="leave out the first K samples of each family")
    parser.add_argument("--families", nargs="*", default=None, help="generators to run ('none': no parts)")
    parser.add_argument("--budget", type=float, default=2.0)
    parser.add_argument("--devset", type=int, default=0, help="also N dev-set val objects (by name)")
    parser.add_argument("--devset-start", type=int, default=0, help="from the K-th (0: the first)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    pool = make_pool(2)
    try:
        if args.families != ["none"]:
            chosen = dataset_ids(args.data, "parts", args.split, args.limit)
            skipped = frozenset(i for g in {i.rsplit("-", 1)[0] for i in chosen}
                                for i in [c for c in chosen if c.rsplit("-", 1)[0] == g][:args.skip])
            samples = [s for s in dataset_samples(args.data, "parts", args.split, args.limit, skip=skipped)
                       if args.families is None or s.group in args.families]
            with tempfile.TemporaryDirectory(prefix="family-prior-") as out:
                rows = part_rows(samples, pool, args.budget, Path(out))
            summarise(rows)
            accuracy(rows)
        if args.devset:
            rows = devset_rows(args.devset, pool, args.seed, args.devset_start)
            summarise(rows)
            per_part = statistics.mean(r["on"]["per_part"] / r["off"]["per_part"] for r in rows)
            print(f"wall seconds per part (parts stage), with / without: mean ratio {per_part:.2f}x")
    finally:
        pool.close()


if __name__ == "__main__":
    main()
