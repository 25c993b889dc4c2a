"""``meshcoder eval``: measure a reconstruction method on part / object test sets or on mesh files, as a report."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from tqdm import tqdm

from app.cli._common import InputError, positive_float, positive_int, worker_count
from app.cli._scan import add_scan_options, scan_settings, scan_words
from inference.reconstruct.inputs.cloud import UP_ROTATIONS


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "eval", help="measure reconstruction on part/object test sets or mesh files (report with plots)",
        description="Reconstruct every sample, execute the program, score it by the MeshCoder paper's protocol "
                    "(voxel IoU 32³; L2 Chamfer distance on 100,000 points per surface, both shapes in [-1,1]³ by "
                    "the ground truth's box) and write REPORT_DIR/results.jsonl, report.md and PNG plots. "
                    "Resumable: samples already in results.jsonl are skipped.")
    sub = parser.add_subparsers(title="what to evaluate", metavar="WHAT", required=True)
    for level, helptext in (("parts", "the part dataset (each sample reconstructed as a single part)"),
                            ("objects", "the object dataset")):
        p = sub.add_parser(level, help=helptext, description=f"Evaluate on {helptext}.")
        p.add_argument("--data", type=Path, required=True, metavar="DIR",
                       help=f"a `meshcoder dataset {level}` folder")
        p.add_argument("--split", choices=("test", "val", "train", "all"), default="test",
                       help="which split (default: test)")
        _common(p, level, "at most N samples per family" if level == "parts" else "at most N samples per category")
    p = sub.add_parser("meshes", help="mesh, GLB or point-cloud files (or folders of them)",
                       description="Evaluate on any meshes / GLBs / point clouds: each is sampled to 16,384 points, "
                                   "reconstructed and compared with its original surface (a point-cloud input "
                                   "with its own points).")
    p.add_argument("inputs", nargs="+", type=Path, metavar="DIR_OR_FILE")
    p.add_argument("--up", choices=list(UP_ROTATIONS), default="y", help="the inputs' up axis (default: y)")
    scan = p.add_argument_group("simulated scan", "reconstruct from what a depth sensor sees of each file from "
                                "VIEWS viewpoints on a ring around the up axis (no normals unless --normals), "
                                "and compare the program with the whole surface")
    add_scan_options(scan)
    scan.add_argument("--normals", action="store_true", help="keep the seen points' true normals")
    _common(p, "meshes", "at most N files")


def _common(p: argparse.ArgumentParser, level: str, limit_help: str) -> None:
    p.add_argument("--method", choices=("hybrid", "fit", "model", "box"), default="hybrid",
                   help="hybrid (default), fit, model (the reconstruction engine) or box (one oriented box "
                        "per sample: the baseline)")
    p.add_argument("--limit", type=positive_int, default=None, metavar="N", help=limit_help)
    p.add_argument("--workers", type=positive_int, default=1, metavar="K",
                   help="samples evaluated at once, each with its own Blender worker (default: 1)")
    p.add_argument("--budget", type=positive_float, default=2.0 if level == "parts" else 20.0, metavar="S",
                   help="reconstruction time budget per sample, seconds (default: 2 for parts, 20 otherwise)")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="reconstruction and sampling seed (default: 0)")
    p.add_argument("--cd-points", type=positive_int, default=100_000, metavar="N",
                   help="points per surface for the Chamfer distance (default: 100000, the paper's)")
    p.add_argument("--voxels", type=positive_int, default=32, metavar="R", help="voxel grid for IoU (default: 32)")
    p.add_argument("-o", "--output", type=Path, required=True, metavar="REPORT_DIR", help="report folder")
    p.add_argument("--ray", metavar="ADDRESS", default=None,
                   help="run the samples on a Ray cluster, --workers actors ('local' starts one here); needs the "
                        "'ray' extra")
    p.add_argument("--timeout", type=positive_float, default=60.0, metavar="S",
                   help="time limit for each program's execution, seconds (default: 60); programs always run "
                        "in the sandbox")
    p.set_defaults(handler=handle, command=f"eval {level}", level=level)


def handle(args: argparse.Namespace) -> int:
    from inference.evaluate import EvaluationError, WarmPools, evaluate, resolve_method, write_report
    from inference.evaluate.results import read_results, start_run
    from inference.evaluate.samples import SampleError, dataset_ids, dataset_samples, mesh_files, mesh_samples
    from inference.evaluate.summary import running_text, summarise
    from inference.ray_cluster import RayError

    level = args.level
    args.workers = worker_count(args)
    scan = scan_settings(args) if level == "meshes" else None
    config = {"level": level, "method": args.method, "data": str(args.data) if level != "meshes" else None,
              "split": args.split if level != "meshes" else None, "seed": args.seed, "budget_s": args.budget,
              "cd_points": args.cd_points, "voxels": args.voxels, "limit": args.limit, "workers": args.workers,
              "scan": None if scan is None else scan.record(), "command": _command(args)}
    pools = WarmPools()  # the engine's executor pools stay warm from one sample to the next
    try:
        method = resolve_method(args.method, level, args.budget, args.seed, getattr(args, "up", "y"), pools)
        if level == "meshes":
            planned = [i for i, _ in mesh_files(args.inputs)][:args.limit]
        else:
            planned = dataset_ids(args.data, level, args.split, args.limit)
        start_run(args.output, config)
        rows = read_results(args.output)
        done = frozenset(r["id"] for r in rows) & frozenset(planned)
        if level == "meshes":
            samples = mesh_samples(args.inputs, args.limit, seed=args.seed, skip=done, scan=scan)
        else:
            samples = dataset_samples(args.data, level, args.split, args.limit, skip=done)
        bar = tqdm(total=len(planned), initial=len(done), desc=f"eval {level} ({args.method})", unit="sample",
                   file=sys.stderr, disable=None, dynamic_ncols=True)
        if rows:
            bar.set_postfix_str(running_text(summarise(rows)))

        def progress(row: dict) -> None:
            rows.append(row)
            bar.update(1)
            bar.set_postfix_str(running_text(summarise(rows)))

        try:
            if args.ray:
                from inference.evaluate.on_ray import evaluate_on_ray

                evaluate_on_ray(samples, args.ray, args.workers, args.output, args.method, level, args.budget,
                                args.seed, getattr(args, "up", "y"), args.timeout, args.cd_points, args.voxels,
                                on_result=progress)
            else:
                evaluate(samples, method, args.output, workers=args.workers, timeout=args.timeout,
                         cd_points=args.cd_points, voxels=args.voxels, on_result=progress)
        finally:
            bar.close()
            pools.close()
        report = write_report(args.output)
    except (EvaluationError, SampleError) as exc:
        raise InputError(str(exc)) from None
    except RayError as exc:
        raise InputError(f"eval: {exc}") from None
    total = summarise(rows)
    cd = "-" if total.cd is None else f"{total.cd:.3e}"
    print(f"{report}: {total.samples} samples, IoU {100 * total.iou:.2f} %, F-score {100 * total.fscore:.2f} %, "
          f"CD {cd}, {total.failures} failures, median {total.seconds_median or 0:.2f} s per sample")
    return 0


def _command(args: argparse.Namespace) -> str:
    """The command line that reproduces this evaluation (recorded in run.json and the report)."""
    words = ["meshcoder", "eval", args.level]
    if args.level == "meshes":
        words += [str(p) for p in args.inputs] + ["--up", args.up]
        words += scan_words(args) + (["--normals"] if args.scan is not None and args.normals else [])
    else:
        words += ["--data", str(args.data), "--split", args.split]
    words += ["--method", args.method, "--seed", str(args.seed), "--budget", f"{args.budget:g}"]
    if args.limit is not None:
        words += ["--limit", str(args.limit)]
    if args.cd_points != 100_000 or args.voxels != 32:
        words += ["--cd-points", str(args.cd_points), "--voxels", str(args.voxels)]
    words += ["--workers", str(args.workers)] + (["--ray", args.ray] if args.ray else []) + ["-o", str(args.output)]
    return " ".join(shlex.quote(w) for w in words)
