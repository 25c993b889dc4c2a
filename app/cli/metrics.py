"""``meshcoder metrics``: L2 Chamfer distance and voxel IoU between two shapes, as JSON."""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

import numpy as np

from app.cli._common import InputError, Stages, add_execution_options, positive_int
from app.cli._geometry import Geometry, GeometryLoader


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "metrics", help="Chamfer distance and voxel IoU between two shapes",
        description="Compare shapes A and B (meshes .obj .stl .off .glb .gltf .ply, shape programs .py, or point "
                    "files .pcd .xyz .txt .npy .npz) and print JSON {cd, iou, iou_mode, normalize, points}. cd is "
                    "the L2 Chamfer distance (mean squared nearest-neighbour distance both ways, summed) on N "
                    "area-uniform surface points per shape; iou is voxel IoU on a grid over both shapes' box, "
                    "solid occupancy (the surface's voxels plus those whose centre is inside) when both are "
                    "closed meshes (coincident copies of a face once, every edge borders an even number of "
                    "faces), surface occupancy otherwise.")
    parser.add_argument("a", type=Path, metavar="A", help="first shape (the reference for --normalize)")
    parser.add_argument("b", type=Path, metavar="B", help="second shape")
    parser.add_argument("--points", type=positive_int, default=100_000, metavar="N",
                        help="surface points per shape for the Chamfer distance (default: 100000); point "
                             "files with more are subsampled")
    parser.add_argument("--voxels", type=positive_int, default=32, metavar="R",
                        help="voxel grid resolution along the longest side (default: 32)")
    parser.add_argument("--normalize", choices=("bbox", "each", "none"), default="bbox",
                        help="bbox (default): map both shapes by A's bounding box (centre, longest side 2), "
                             "the paper's normalised CD; each: map each shape by its own bounding box (for "
                             "shapes stored in different frames); none: raw coordinates")
    parser.add_argument("--seed", type=int, default=0, metavar="S", help="sampling seed (default: 0)")
    add_execution_options(parser)
    parser.set_defaults(handler=handle, command="metrics")


MAX_VOXELS = 512  # a 512^3 occupancy grid is 128 MiB per shape
MAX_POINTS = 10_000_000  # 10 M surface points per shape: ~0.5 GB with the k-d trees


def handle(args: argparse.Namespace) -> int:
    from inference.metrics import chamfer_distance, voxel_iou

    if args.voxels > MAX_VOXELS:
        raise InputError(f"--voxels {args.voxels}: at most {MAX_VOXELS} (the grid has R^3 cells)")
    if args.points > MAX_POINTS:
        raise InputError(f"--points {args.points}: at most {MAX_POINTS:,} points per shape")
    with Stages(["loading A", "loading B", "sampling", "chamfer", "voxel IoU"]) as stages:
        with GeometryLoader(args.timeout, args.trusted, args.max_script_size) as loader:
            loader.check(args.a)
            loader.check(args.b)
            shapes = []
            for label, path in (("A", args.a), ("B", args.b)):
                stages.next(f"loading {label}: {path.name}")
                shapes.append(loader.load(path))
        paths = (args.a, args.b)
        shapes = [Geometry(np.asarray(g.vertices, np.float64), g.faces) for g in shapes]  # extents near float32 max
        if args.normalize != "none":
            shapes = [Geometry(_normalised(g, *((path, g) if args.normalize == "each" else (args.a, shapes[0]))),
                               g.faces) for path, g in zip(paths, shapes, strict=True)]
        _warn_far(args, shapes)
        stages.next(f"sampling {args.points} points")
        clouds = []
        for path, geometry in zip(paths, shapes, strict=True):
            try:
                clouds.append(_points(geometry, args.points, args.seed))
            except ValueError as exc:
                raise InputError(f"{path}: {_plain(exc)}") from None
        stages.next("chamfer distance")
        cd = chamfer_distance(*clouds)
        stages.next(f"voxel IoU at {args.voxels}^3")
        try:
            iou, mode = voxel_iou(*((g.vertices, g.faces) if g.is_mesh else g.vertices for g in shapes),
                                  resolution=args.voxels)
        except ValueError as exc:
            raise InputError(f"{args.a} and {args.b}: {_plain(exc)}") from None
    print(json.dumps({"cd": cd, "iou": iou, "iou_mode": mode, "normalize": args.normalize, "points": args.points,
                      "points_a": len(clouds[0]), "points_b": len(clouds[1]), "a": str(args.a), "b": str(args.b)}))
    return 0


def _normalised(geometry: Geometry, path: Path, reference: Geometry) -> np.ndarray:
    """``geometry``'s vertices in the --normalize frame of ``reference`` (read from ``path``): InputError naming
    ``path`` when that box has zero size."""
    from inference.metrics import normalize_by_bbox

    try:
        return normalize_by_bbox(geometry.vertices, reference.vertices)
    except ValueError:
        raise InputError(f"{path}: its bounding box has zero size (all points in one place), so it cannot be "
                         "normalised; use --normalize none") from None


FAR_NORMALISED = 1e3  # a shape this far out in the other's normalised frame ([-1, 1]) is in another frame
FAR_RAW = 1e15  # beyond this, float32 points keep too few digits for distances to mean anything


def _warn_far(args: argparse.Namespace, shapes: list[Geometry]) -> None:
    """A warning on stderr when the coordinates make the numbers meaningless (they are still printed)."""
    limit = FAR_RAW if args.normalize == "none" else FAR_NORMALISED
    for path, geometry in zip((args.a, args.b), shapes, strict=True):
        reach = float(np.abs(geometry.vertices).max())
        if reach > limit:
            hint = ("float32 points keep about 7 digits, so cd and iou are not meaningful" if args.normalize == "none"
                    else "the shapes look like different units or frames: try --normalize each")
            print(f"meshcoder metrics: warning: {path}: coordinates reach {reach:.3g}"
                  + ("" if args.normalize == "none" else f" in {args.a}'s normalised frame ([-1, 1])")
                  + f"; {hint}", file=sys.stderr)


def _plain(exc: Exception) -> str:
    """A library message without its ``function(): `` prefix, for a command-line user."""
    return re.sub(r"^\w+\(\): ", "", str(exc))


def _points(geometry: Geometry, n: int, seed: int) -> np.ndarray:
    from inference.scoring import surface_points

    return surface_points((geometry.vertices, geometry.faces), n, seed)
