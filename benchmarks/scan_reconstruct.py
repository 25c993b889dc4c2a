"""Reconstruction from simulated scans of the development set, against the whole mesh (issue 23's targets).

Each object of a dev-set half is scanned with ``inference.scan`` (VIEWS views on a ring at ELEVATION degrees,
range noise NOISE of the diagonal, hidden points removed, no normals), told its manifest's up axis,
reconstructed by the evaluation harness (``inference.evaluate``: the records and scoring of ``meshcoder eval
meshes``) and compared with its **whole** mesh. Prints per object and per view count: mean IoU, mean F-score
at 1 %, seconds per object (reconstruction + one execution), against the targets. Self-contained (it needs
only ``inference.scan`` and the harness), so the same file measures an older tree::

    PYTHONPATH=. python benchmarks/scan_reconstruct.py --views 3 -o /tmp/scan
    PYTHONPATH=/work/wt/base python benchmarks/scan_reconstruct.py --views 3 -o /tmp/scan-base
    PYTHONPATH=. python benchmarks/scan_reconstruct.py --views 1 2 3 --every 2 -o /tmp/scan-curve

Resumable: objects already in OUT/views-V/results.jsonl are not run again.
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
from inference.pointcloud import load_mesh
from inference.scan import ScanSettings, scan_mesh

DEFAULT_DATA = Path("/work/data/devset")
INPUT_POINTS = 16384
TARGETS = {"iou": 0.80, "fscore": 0.80, "seconds": 20.0}


def scanned_sample(entry: Entry, data: Path, shared: Path | None, settings: ScanSettings, seed: int) -> Sample:
    """The entry's simulated scan (no normals unless the settings keep them), compared with its whole mesh."""
    vertices, faces = load_mesh(mesh_path(data, entry, shared))
    cloud = scan_mesh(vertices, faces, INPUT_POINTS, settings, seed=seed)
    return Sample(entry.name, "file", entry.name, cloud.points, cloud.normals, reference=(vertices, faces))


def summary(rows: list[dict]) -> tuple[float, float, float]:
    """Mean IoU, mean F-score (failures count 0) and mean seconds per object."""
    iou = statistics.mean(r.get("iou") or 0.0 for r in rows)
    fscore = statistics.mean(r.get("fscore") or 0.0 for r in rows)
    seconds = statistics.mean(r.get("seconds") or 0.0 for r in rows)
    return iou, fscore, seconds


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA, help=f"dev-set folder (default {DEFAULT_DATA})")
    parser.add_argument("--split", choices=("val", "test", "all"), default="test")
    parser.add_argument("--views", type=int, nargs="+", default=[3], help="view counts to run (default 3)")
    parser.add_argument("--elevation", type=float, default=30.0, help="degrees above the horizon (default 30)")
    parser.add_argument("--noise", type=float, default=0.005, help="range noise, fraction of the diagonal")
    parser.add_argument("--budget", type=float, default=20.0, help="seconds per object (default 20)")
    parser.add_argument("--method", choices=("hybrid", "fit", "model", "box"), default="hybrid")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--every", type=int, default=1, help="every N-th object in name order (a subset)")
    parser.add_argument("--limit", type=int, default=None, help="at most N objects (after --every)")
    parser.add_argument("--no-copies", action="store_true", help="leave out the rotated/scaled copies")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="just these objects (before --every)")
    parser.add_argument("-o", "--output", type=Path, required=True, help="report folder (a views-V folder per count)")
    args = parser.parse_args()
    entries, shared = devset_and_shared(args.data)
    chosen = [e for e in select(entries, args.split, not args.no_copies)
              if (shared is not None or e.source != "reference") and (not args.only or e.name in args.only)]
    if args.only and len(chosen) < len(set(args.only)):
        missing = sorted(set(args.only) - {e.name for e in chosen})
        parser.error(f"--only: not in the {args.split} half of {args.data}: {', '.join(missing)}")
    chosen = sorted(chosen, key=lambda e: e.name)[::args.every][:args.limit]
    curve = []
    pools = WarmPools()
    try:
        for views in args.views:
            curve.append((views, run_views(args, views, chosen, shared, pools)))
    finally:
        pools.close()
    print(f"\nscans of the dev set's {args.split} half ({len(chosen)} objects: {', '.join(e.name for e in chosen)}), "
          f"elevation {args.elevation:g}°, noise {args.noise:g}, no normals, method {args.method}, "
          f"budget {args.budget:g} s, against the whole mesh")
    print(f"{'views':>5} {'IoU':>6} {'F@1%':>6} {'s/obj':>6}")
    for views, rows in curve:
        iou, fscore, seconds = summary(rows)
        print(f"{views:5d} {iou:6.3f} {fscore:6.3f} {seconds:6.1f}")
    for views, rows in curve:
        iou, fscore, seconds = summary(rows)
        print(f"{views} views: IoU {iou:.3f} (target >= {TARGETS['iou']}: "
              f"{'met' if iou >= TARGETS['iou'] else 'MISSED'}), "
              f"F {fscore:.3f} (>= {TARGETS['fscore']}: {'met' if fscore >= TARGETS['fscore'] else 'MISSED'}), "
              f"{seconds:.1f} s/object (<= {TARGETS['seconds']:g}: "
              f"{'met' if seconds <= TARGETS['seconds'] else 'MISSED'})")
    return 0


def run_views(args: argparse.Namespace, views: int, chosen: list[Entry], shared: Path | None,
              pools: WarmPools) -> list[dict]:
    """Evaluate every chosen object scanned from ``views`` views; their records."""
    out = args.output / f"views-{views}"
    config = {"level": "meshes", "method": args.method, "data": str(args.data), "split": args.split,
              "seed": args.seed, "budget_s": args.budget, "cd_points": 100_000, "voxels": 32, "limit": args.limit,
              "workers": 1, "scan": {"views": views, "elevation_deg": args.elevation, "noise": args.noise,
                                     "normals": False},
              "command": "PYTHONPATH=. python " + " ".join(sys.argv)}
    start_run(out, config)
    done = {r["id"] for r in read_results(out)}
    for up in sorted({e.up for e in chosen}):
        todo = [e for e in chosen if e.up == up and e.name not in done]
        if not todo:
            continue
        settings = ScanSettings(views=views, elevation_deg=args.elevation, noise=args.noise, up=up)
        method = resolve_method(args.method, "meshes", args.budget, args.seed, up, pools)
        samples = (scanned_sample(e, args.data, shared, settings, args.seed) for e in todo)
        evaluate(samples, method, out, on_result=lambda r: print(
            f"  {views} views {r['id']}: F {r.get('fscore') or 0:.3f} IoU {r.get('iou') or 0:.3f} "
            f"{r.get('seconds') or 0:.1f} s", file=sys.stderr))
    write_report(out)
    names = {e.name for e in chosen}
    rows = [r for r in read_results(out) if r["id"] in names]
    for r in sorted(rows, key=lambda r: r["id"]):
        print(f"{views} views {r['id']:28} IoU {r.get('iou') or 0:6.3f} F {r.get('fscore') or 0:6.3f} "
              f"{r.get('seconds') or 0:6.1f} s {'' if r.get('ok') else 'FAILED: ' + (r.get('error') or '')[:60]}")
    return rows


if __name__ == "__main__":
    sys.exit(main())
