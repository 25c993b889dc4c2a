"""``meshcoder reconstruct``: point clouds or meshes to executed, part-by-part shape programs."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tqdm import tqdm

from app.cli._common import (
    InputError,
    budget_seconds,
    cannot_write,
    input_file,
    output_file,
    output_folder,
    positive_int,
    worker_count,
)
from inference.reconstruct.inputs.cloud import UP_ROTATIONS


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "reconstruct", help="reconstruct a shape program from a point cloud or mesh",
        description="Turn each INPUT (a point file .npz .npy .ply .pcd .xyz .txt, or a mesh .obj .stl .off .glb "
                    ".gltf .ply, sampled to 16384 points) into a part-by-part MeshCoder program, every program "
                    "executed and scored against the input. The program rebuilds the shape in the input's own "
                    "coordinates and units unless --normalized. The same input and seed give the same program.")
    parser.add_argument("inputs", type=Path, nargs="+", metavar="INPUT", help="point cloud or mesh file(s)")
    parser.add_argument("-o", "--output", type=Path, metavar="OUT",
                        help="output program OUT.py for one input, or a folder OUTDIR (created) receiving "
                             "<input stem>.py for several; without it one input's program goes to stdout")
    parser.add_argument("--glb", type=Path, metavar="OUT.glb",
                        help="also write the program's parts as a GLB (one input only)")
    parser.add_argument("--json", action="store_true", help="print a JSON summary (figures, parts, warnings)")
    parser.add_argument("--budget", type=budget_seconds, default=None, metavar="S",
                        help="seconds per object, at most 3600 (default: 20; 2 with --single-part)")
    parser.add_argument("--method", choices=("hybrid", "fit", "model"), default="hybrid",
                        help="candidate sources: analytic fitters, the learned part model, or both (default)")
    parser.add_argument("--family-prior", action=argparse.BooleanOptionalAction, default=None,
                        help="the part searches ask the families the learned family prior finds likely first and "
                             "stop once the execution confirms them (default: the engine's)")
    parser.add_argument("--up", choices=list(UP_ROTATIONS), default="y", help="the input's up axis (default: y)")
    parser.add_argument("--single-part", action="store_true",
                        help="treat the whole input as one part (no decomposition)")
    parser.add_argument("--normalized", action="store_true",
                        help="write the program in the working frame (Y up, centred, longest side 1)")
    parser.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default: 0)")
    parser.add_argument("--workers", type=positive_int, default=2, metavar="K",
                        help="Blender worker processes, at most one per CPU core (default: 2); with --ray, Ray actors")
    parser.add_argument("--ray", metavar="ADDRESS", default=None,
                        help="reconstruct the inputs on a Ray cluster ('local' starts one here); needs the 'ray' extra")
    parser.set_defaults(handler=handle, command="reconstruct")


def _targets(args: argparse.Namespace) -> list[Path | None]:
    """The program file of each input (None: stdout), each checked to be writable before any work."""
    if len(args.inputs) > 1:
        if args.output is None or args.output.suffix.lower() == ".py":
            raise InputError("several inputs need -o OUTDIR (a folder for <input stem>.py files)")
        if args.glb is not None:
            raise InputError("--glb takes one input")
        stems = [p.stem for p in args.inputs]
        twice = sorted({s for s in stems if stems.count(s) > 1})
        if twice:
            raise InputError(f"inputs share the stem(s) {', '.join(twice)}: their programs would overwrite "
                             "each other in OUTDIR")
    elif args.output is None or args.output.suffix.lower() == ".py":
        return [None if args.output is None else output_file(args.output, (".py",), "program")]
    folder = output_folder(args.output)
    return [output_file(folder / f"{p.stem}.py", (".py",), "program") for p in args.inputs]


def handle(args: argparse.Namespace) -> int:
    from inference.loading import load_input
    from inference.pointcloud import SUFFIXES, PointCloudError
    from inference.reconstruct import ReconstructionError, reconstruct
    from inference.reconstruct.pools import make_pool

    for path in args.inputs:
        input_file(path, SUFFIXES, "point cloud or mesh")
    targets = _targets(args)
    glb = output_file(args.glb, (".glb",), "--glb") if args.glb is not None else None
    budget = args.budget if args.budget is not None else (2.0 if args.single_part else 20.0)
    if args.ray and glb is not None:
        raise InputError("--glb takes one input, reconstructed here: leave out --ray")
    options = {"up": args.up, "budget_s": budget, "method": args.method, "single_part": args.single_part,
               "normalized": args.normalized}
    if args.family_prior is not None:
        options["family_prior"] = args.family_prior
    results = []
    if args.ray:
        from app.cli.reconstruct_ray import reconstruct_on_ray

        on_ray = iter(reconstruct_on_ray(args.inputs, args.ray, args.workers, args.seed, **options))
    pool = None if args.ray else make_pool(worker_count(args), wait=False)  # boots while the first input is read
    try:
        for path in args.inputs:
            if args.ray:
                result = next(on_ray)
            else:
                try:
                    loaded = load_input(path, seed=args.seed)
                except (PointCloudError, ValueError) as exc:
                    raise InputError(str(exc)) from None
                with tqdm(total=100, desc=path.name, file=sys.stderr, disable=None, leave=False,
                          bar_format="{desc}: {percentage:3.0f}% {elapsed} {postfix}") as bar:
                    try:
                        result = reconstruct(loaded.points, loaded.normals, seed=args.seed,
                                             progress=_progress_bar(bar), pool=pool, part_ids=loaded.part_ids,
                                             **options)
                    except ReconstructionError as exc:
                        raise InputError(f"{path}: {exc}") from None
            for warning in result.warnings:
                print(f"meshcoder reconstruct: {path.name}: warning: {warning}", file=sys.stderr)
            _check_executed(path, result)
            results.append(result)
    finally:
        if pool is not None:
            pool.close()
    _write_all(results, targets, glb)
    summaries = [_summary(path, target, result)
                 for path, target, result in zip(args.inputs, targets, results, strict=True)]
    if args.json:
        print(json.dumps(summaries[0] if len(summaries) == 1 else summaries, indent=2))
    elif targets[0] is None:
        print(results[0].code, end="")
    else:
        for s in summaries:
            print(f"wrote {s['output']}: {len(s['parts'])} parts, cd {s['cd']:.3g}, iou {s['iou']:.3f}, "
                  f"{s['seconds']:.1f} s" + (f", parts in {glb}" if glb is not None else ""))
    return 0


def _check_executed(path: Path, result) -> None:
    """InputError unless the engine's last run executed ``result.code`` as written without an error: a program
    that does not run is never written (for example literals that lost their precision at a tiny scale)."""
    run = result.run
    if run is not None and run.ok:
        return
    if run is None:
        reason = "it was not executed"
    else:
        where = f" at line {run.error.line}" if run.error.line else ""
        reason = f"it fails{where} ({run.error.type}: {run.error.message})"
    raise InputError(f"{path}: the reconstructed program is not written: {reason}")


def _write_all(results: list, targets: list[Path | None], glb: Path | None) -> None:
    """Every output file of the command, each to a temporary file first; renamed into place together once all
    are complete, so a failed write replaces none of them."""
    from shape_api.atomic import atomic_paths
    from shape_api.export import export_parts

    files = [(target, result.code) for target, result in zip(targets, results, strict=True) if target is not None]
    if glb is not None:
        files.append((glb, results[0].run.parts))
    if not files:
        return
    current = files[0][0]  # the file whose write failed: named in the message
    try:
        with atomic_paths([target for target, _ in files]) as temps:
            for temp, (target, content) in zip(temps, files, strict=True):
                current = target
                if target.suffix.lower() == ".glb":
                    export_parts(content, temp, file_type="glb")
                else:
                    temp.write_text(content, encoding="utf-8")
    except OSError as exc:
        raise cannot_write(current, exc) from None


# Share of the bar each stage fills, in order.
_STAGE_SPAN = {"input": (0, 5), "decomposition": (5, 20), "parts": (20, 95), "assembly": (95, 100)}


def _progress_bar(bar):
    def progress(stage: str, fraction: float, message: str, part=None) -> None:
        low, high = _STAGE_SPAN.get(stage, (0, 100))
        bar.n = int(low + (high - low) * fraction)
        bar.set_postfix_str(message, refresh=False)
        bar.refresh()
    return progress


def _summary(path: Path, target: Path | None, result) -> dict:
    return {
        "input": str(path), "output": None if target is None else str(target),
        "cd": result.cd, "iou": result.iou, "seconds": round(result.seconds, 3), "category": result.category,
        "warnings": result.warnings,
        "parts": [{"name": p.name, "label": p.label, "family": p.family, "cd": p.cd, "iou": p.iou,
                   "seconds": round(p.seconds, 3), "points": int(len(p.point_indices)),
                   "inferred_share": round(p.inferred_share, 4),
                   "candidates": len(p.candidates)} for p in result.parts],
        **({"code": result.code} if target is None else {}),
    }
