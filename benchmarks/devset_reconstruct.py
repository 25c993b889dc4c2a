"""Reconstruction on the development set (objects the generator never made), against issue 21's targets.

Runs the evaluation harness (``inference.evaluate``: the same records, report.md and scoring as ``meshcoder
eval meshes``) on the dev set's val or test half and on the 3 reference GLBs, each object told its own up axis,
and prints per object and overall: F-score at 1 %, IoU, CD, literals, characters, parts, literals ÷ the
reference program's (where one exists) and seconds; then the targets, met or missed. Build the dev set first
(benchmarks/devset/build.py, docs/devset.md)::

    PYTHONPATH=. python benchmarks/devset_reconstruct.py --split test -o /tmp/devset-test
    PYTHONPATH=. python benchmarks/devset_reconstruct.py --split val --budget 10 --limit 5 -o /tmp/devset-val

Resumable: objects already in OUT/results.jsonl are not run again.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from benchmarks._shared import devset_and_shared
from inference.devset import Entry, mesh_path, select
from inference.evaluate import Sample, WarmPools, evaluate, resolve_method, write_report
from inference.evaluate.results import read_results, start_run
from inference.pointcloud import load_mesh, sample_surface

DEFAULT_DATA = Path("/work/data/devset")
INPUT_POINTS = 16384
TARGETS = {"fscore": 0.90, "iou": 0.85, "literals_median": 200, "literals_ratio": 1.5}


def chosen_entries(entries: list[Entry], split: str, copies: bool, references: bool) -> list[Entry]:
    """The split's entries, plus the reference originals of the other half when ``references``."""
    chosen = select(entries, split, copies)
    names = {e.name for e in chosen}
    if references:
        chosen += [e for e in entries if e.source == "reference" and e.copy_of is None and e.name not in names]
    elif split != "all":
        chosen = [e for e in chosen if e.source != "reference" or e.copy_of is not None]
    return chosen


def sample_of(entry: Entry, data: Path, shared: Path | None, seed: int) -> Sample:
    """The entry's mesh sampled to 16,384 points with normals, compared with its own surface; its published
    program (if any) is what its size is compared with."""
    vertices, faces = load_mesh(mesh_path(data, entry, shared))
    points, normals = sample_surface(vertices, faces, INPUT_POINTS, seed=seed)
    program = None
    if entry.program is not None and shared is not None:
        program = (shared / entry.program).read_text(encoding="utf-8")
    return Sample(entry.name, "file", entry.name, points, normals, reference=(vertices, faces), published_code=program)


def _fmt(value: float | None, spec: str) -> str:
    """``value`` formatted by ``spec``, or a dash as wide as the spec's width."""
    width = int(spec.split(".")[0].rstrip("de") or 0)
    return "-".rjust(width) if value is None else format(value, spec)


def print_table(rows: list[dict], entries: dict[str, Entry]) -> None:
    print(f"{'object':28} {'source':9} {'category':15} {'F@1%':>6} {'IoU':>6} {'CD':>9} {'NC':>5} {'lits':>6} "
          f"{'chars':>7} {'parts':>5} {'×ref':>5} {'s':>6}  ok")
    for r in sorted(rows, key=lambda r: r["id"]):
        e = entries[r["id"]]
        print(f"{r['id']:28} {e.source:9} {e.category[:15]:15} {r.get('fscore') or 0:6.3f} {r.get('iou') or 0:6.3f} "
              f"{_fmt(r.get('cd'), '9.2e')} {_fmt(r.get('normal_consistency'), '5.2f')} "
              f"{_fmt(r.get('literals'), '6d')} {_fmt(r.get('characters'), '7d')} {r.get('parts', 0):5d} "
              f"{_fmt(r.get('literals_ratio'), '5.2f')} {_fmt(r.get('seconds'), '6.1f')}  "
              f"{'yes' if r.get('ok') else 'NO: ' + (r.get('error') or '')[:60]}")


def overall(name: str, rows: list[dict]) -> None:
    """The targets' figures over ``rows``, each against its target."""
    if not rows:
        return
    fscore = statistics.mean(r.get("fscore") or 0.0 for r in rows)
    iou = statistics.mean(r.get("iou") or 0.0 for r in rows)
    cds = [r["cd"] for r in rows if r.get("ok") and r.get("cd") is not None]
    literals = [r["literals"] for r in rows if r.get("literals") is not None]
    ratios = [r["literals_ratio"] for r in rows if r.get("literals_ratio") is not None]
    seconds = [r["seconds"] for r in rows if r.get("seconds") is not None]
    failures = sum(not r.get("ok") for r in rows)

    def verdict(ok: bool) -> str:
        return "met" if ok else "MISSED"

    print(f"\n{name}: {len(rows)} objects, {failures} failures")
    print(f"  mean F-score at 1 %  {fscore:.3f}   target >= {TARGETS['fscore']:.2f}: "
          f"{verdict(fscore >= TARGETS['fscore'])}")
    print(f"  mean IoU             {iou:.3f}   target >= {TARGETS['iou']:.2f}: {verdict(iou >= TARGETS['iou'])}")
    print(f"  mean CD              {_fmt(statistics.mean(cds) if cds else None, '.3e')} (executed programs)")
    if literals:
        median = statistics.median(literals)
        print(f"  median literals      {median:.0f}   target <= {TARGETS['literals_median']}: "
              f"{verdict(median <= TARGETS['literals_median'])}   (max {max(literals)})")
    if ratios:
        within = sum(x <= TARGETS["literals_ratio"] for x in ratios)
        print(f"  literals ÷ reference {', '.join(f'{x:.2f}' for x in ratios)} ({within}/{len(ratios)} within "
              f"{TARGETS['literals_ratio']}×): {verdict(within == len(ratios))}")
    if seconds:
        print(f"  seconds              median {statistics.median(seconds):.1f}, max {max(seconds):.1f} "
              "(reconstruction + one execution)")
    implausible = [(r["id"], part) for r in rows for part in r.get("implausible") or ()]
    print(f"  parts that cross themselves or fold: {len(implausible)}   target 0: {verdict(not implausible)}"
          + "".join(f"\n    {name}: {part}" for name, part in implausible))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA, help=f"dev-set folder (default {DEFAULT_DATA})")
    parser.add_argument("--split", choices=("val", "test", "all"), default="test")
    parser.add_argument("--budget", type=float, default=20.0, help="seconds per object (default 20)")
    parser.add_argument("--method", choices=("hybrid", "fit", "model", "box"), default="hybrid")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--limit", type=int, default=None, help="at most N objects (in name order)")
    parser.add_argument("--no-copies", action="store_true", help="leave out the rotated/scaled copies")
    parser.add_argument("--no-reference", action="store_true", help="leave out the reference GLBs of the other half")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="just these objects (before --limit)")
    parser.add_argument("--workers", type=int, default=1, help="objects at once (default 1)")
    parser.add_argument("-o", "--output", type=Path, required=True, help="report folder")
    args = parser.parse_args()
    entries, shared = devset_and_shared(args.data)
    by_name = {e.name: e for e in entries}
    chosen = chosen_entries(entries, args.split, not args.no_copies, not args.no_reference and shared is not None)
    if shared is None:
        chosen = [e for e in chosen if e.source != "reference" or e.copy_of is not None]
    if args.only:
        missing = sorted(set(args.only) - {e.name for e in chosen})
        if missing:
            parser.error(f"--only: not among the chosen objects of {args.data}: {', '.join(missing)}")
        chosen = [e for e in chosen if e.name in args.only]
    chosen = sorted(chosen, key=lambda e: e.name)[:args.limit]
    config = {"level": "meshes", "method": args.method, "data": str(args.data), "split": args.split,
              "seed": args.seed, "budget_s": args.budget, "cd_points": 100_000, "voxels": 32, "limit": args.limit,
              "workers": args.workers, "command": "PYTHONPATH=. python " + " ".join(sys.argv)}
    start_run(args.output, config)
    done = {r["id"] for r in read_results(args.output)}
    pools = WarmPools()
    try:
        for up in sorted({e.up for e in chosen}):
            todo = [e for e in chosen if e.up == up and e.name not in done]
            if not todo:
                continue
            method = resolve_method(args.method, "meshes", args.budget, args.seed, up, pools)
            samples = (sample_of(e, args.data, shared, args.seed) for e in todo)
            evaluate(samples, method, args.output, workers=args.workers,
                     on_result=lambda r: print(f"  {r['id']}: F {r.get('fscore') or 0:.3f} IoU "
                                               f"{r.get('iou') or 0:.3f} {r.get('seconds') or 0:.1f} s",
                                               file=sys.stderr))
    finally:
        pools.close()
    report = write_report(args.output)
    names = {e.name for e in chosen}
    rows = [r for r in read_results(args.output) if r["id"] in names]
    print(f"\ndev set {args.split} half ({args.data}), method {args.method}, budget {args.budget:g} s; "
          f"report {report}\n")
    print_table(rows, by_name)
    split_rows = [r for r in rows if by_name[r["id"]].split == args.split or args.split == "all"]
    overall(f"{args.split} half", split_rows)
    reference_rows = [r for r in rows if by_name[r["id"]].source == "reference" and by_name[r["id"]].copy_of is None]
    overall("reference GLBs", reference_rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
