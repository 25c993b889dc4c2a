"""``meshcoder reconstruct``: point clouds or meshes to executed, part-by-part shape programs."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tqdm import tqdm

from app.cli._common import InputError, input_file, positive_float, positive_int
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
    parser.add_argument("--budget", type=positive_float, default=None, metavar="S",
                        help="seconds per object (default: 20; 2 with --single-part)")
    parser.add_argument("--method", choices=("hybrid", "fit", "model"), default="hybrid",
                        help="candidate sources: analytic fitters, the learned part model, or both (default)")
    parser.add_argument("--up", choices=list(UP_ROTATIONS), default="y", help="the input's up axis (default: y)")
    parser.add_argument("--single-part", action="store_true",
                        help="treat the whole input as one part (no decomposition)")
    parser.add_argument("--normalized", action="store_true",
                        help="write the program in the working frame (Y up, centred, longest side 1)")
    parser.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default: 0)")
    parser.add_argument("--workers", type=positive_int, default=2, metavar="K",
                        help="Blender worker processes (default: 2)")
    parser.set_defaults(handler=handle, command="reconstruct")


def _targets(args: argparse.Namespace) -> list[Path | None]:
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
        return [args.output / f"{stem}.py" for stem in stems]
    if args.output is not None and args.output.suffix.lower() != ".py":
        return [args.output / f"{args.inputs[0].stem}.py"]
    return [args.output]


def handle(args: argparse.Namespace) -> int:
    from inference.pointcloud import SUFFIXES, PointCloudError
    from inference.reconstruct import ReconstructionError, reconstruct
    from inference.reconstruct.inputs.files import load_input
    from inference.reconstruct.pools import make_pool

    targets = _targets(args)
    for path in args.inputs:
        input_file(path, SUFFIXES, "point cloud or mesh")
    if args.glb is not None and args.glb.suffix.lower() != ".glb":
        raise InputError(f"{args.glb}: --glb needs a .glb file name")
    budget = args.budget if args.budget is not None else (2.0 if args.single_part else 20.0)
    summaries = []
    pool = make_pool(args.workers, wait=False)  # Blender boots while the first input is read
    try:
        for path, target in zip(args.inputs, targets, strict=True):
            try:
                loaded = load_input(path, seed=args.seed)
            except (PointCloudError, ValueError) as exc:
                raise InputError(str(exc)) from None
            with tqdm(total=100, desc=path.name, file=sys.stderr, disable=None, leave=False,
                      bar_format="{desc}: {percentage:3.0f}% {elapsed} {postfix}") as bar:
                progress = _progress_bar(bar)
                try:
                    result = reconstruct(loaded.points, loaded.normals, up=args.up, budget_s=budget,
                                         method=args.method, single_part=args.single_part,
                                         normalized=args.normalized, seed=args.seed, progress=progress,
                                         pool=pool, part_ids=loaded.part_ids)
                except ReconstructionError as exc:
                    raise InputError(f"{path}: {exc}") from None
            _write(result.code, target)
            if args.glb is not None:
                _write_glb(pool, result.code, args.glb)
            summaries.append(_summary(path, target, result))
            for warning in result.warnings:
                print(f"meshcoder reconstruct: {path.name}: warning: {warning}", file=sys.stderr)
    finally:
        pool.close()
    if args.json:
        print(json.dumps(summaries[0] if len(summaries) == 1 else summaries, indent=2))
    elif targets[0] is None:
        print(result.code, end="")
    else:
        for s in summaries:
            print(f"wrote {s['output']}: {len(s['parts'])} parts, cd {s['cd']:.3g}, iou {s['iou']:.3f}, "
                  f"{s['seconds']:.1f} s")
    return 0


# Share of the bar each stage fills, in order.
_STAGE_SPAN = {"input": (0, 5), "decomposition": (5, 20), "parts": (20, 95), "assembly": (95, 100)}


def _progress_bar(bar):
    def progress(stage: str, fraction: float, message: str, part=None) -> None:
        low, high = _STAGE_SPAN.get(stage, (0, 100))
        bar.n = int(low + (high - low) * fraction)
        bar.set_postfix_str(message, refresh=False)
        bar.refresh()
    return progress


def _write(code: str, target: Path | None) -> None:
    if target is None:
        return
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(code, encoding="utf-8")
    except OSError as exc:
        raise InputError(f"{target}: cannot be written ({exc.strerror or exc})") from None


def _write_glb(pool, code: str, path: Path) -> None:
    from shape_api.export import export_parts

    result = pool.map([code])[0]
    if not result.ok:
        raise InputError(f"{path}: the reconstructed program failed when exported: {result.error}")
    try:
        export_parts(result.parts, path)
    except OSError as exc:
        raise InputError(f"{path}: cannot be written ({exc.strerror or exc})") from None


def _summary(path: Path, target: Path | None, result) -> dict:
    return {
        "input": str(path), "output": None if target is None else str(target),
        "cd": result.cd, "iou": result.iou, "seconds": round(result.seconds, 3), "category": result.category,
        "warnings": result.warnings,
        "parts": [{"name": p.name, "label": p.label, "family": p.family, "cd": p.cd, "iou": p.iou,
                   "seconds": round(p.seconds, 3), "points": int(len(p.point_indices)),
                   "candidates": len(p.candidates)} for p in result.parts],
        **({"code": result.code} if target is None else {}),
    }
