"""``meshcoder sample``: area-uniform surface points (and normals) from a mesh, GLB or shape program."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from app.cli._common import InputError, Stages, add_execution_options, cannot_write, output_file, positive_int
from app.cli._geometry import GeometryLoader
from app.cli._scan import add_scan_options, scan_settings
from shape_api.transform.rotations import UP_ROTATIONS

OUTPUT_SUFFIXES = (".npz", ".ply")


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "sample", help="sample a point cloud from a mesh or shape program",
        description="Sample N points uniformly by area from the surface of INPUT (a mesh: .obj .stl .off .glb "
                    ".gltf .ply, or a shape program .py, executed first) and write them as the model's input "
                    "files: .npz with float32 'points' (and 'normals'), or binary .ply. A point file as INPUT "
                    "(.pcd .xyz .txt .npy .npz, .ply without faces) is subsampled to N points instead.")
    parser.add_argument("input", type=Path, metavar="INPUT", help="mesh, point file or shape program")
    parser.add_argument("-n", "--points", type=positive_int, default=16384, metavar="N",
                        help="number of points (default: 16384)")
    parser.add_argument("--normals", action="store_true", help="also write unit surface normals")
    parser.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default: 0)")
    parser.add_argument("-o", "--output", type=Path, required=True, metavar="OUT",
                        help="output file, .npz or .ply")
    scan = parser.add_argument_group("simulated scan", "instead of the whole surface, what a depth sensor sees "
                                     "from VIEWS viewpoints on a ring around the up axis (at most N points; "
                                     "no normals unless --normals)")
    add_scan_options(scan)
    scan.add_argument("--up", choices=list(UP_ROTATIONS), default="y", help="the input's up axis (default: y)")
    add_execution_options(parser)
    parser.set_defaults(handler=handle, command="sample")


def handle(args: argparse.Namespace) -> int:
    from inference.pointcloud import PointCloud, sample_surface, save_points

    out = output_file(args.output, OUTPUT_SUFFIXES, "output")
    settings = scan_settings(args)
    with Stages(["loading", "sampling", "writing"]) as stages:
        stages.next(f"loading {args.input.name}")
        with GeometryLoader(args.timeout, args.trusted, args.max_script_size) as loader:
            geometry = loader.load(args.input)
        stages.next(f"sampling {args.points} points" + (f" seen from {args.scan} views" if settings else ""))
        if settings is not None:
            cloud = _scan(args, geometry, settings)
        elif geometry.is_mesh:
            try:
                points, normals = sample_surface(geometry.vertices, geometry.faces, args.points, seed=args.seed,
                                                 normals=args.normals)
            except ValueError as exc:
                raise InputError(f"{args.input}: {exc}") from None
            cloud = PointCloud(points, normals)
        else:
            cloud = _subsample(args, PointCloud(geometry.vertices, geometry.normals))
        stages.next(f"writing {out.name}")
        try:
            save_points(out, cloud)
        except OSError as exc:
            raise cannot_write(out, exc) from None
    print(f"wrote {len(cloud)} points{' with normals' if cloud.normals is not None else ''} to {out}")
    return 0


def _subsample(args: argparse.Namespace, cloud):
    if len(cloud) < args.points:
        raise InputError(f"{args.input}: holds {len(cloud)} points, fewer than the {args.points} asked for")
    if args.normals and cloud.normals is None:
        raise InputError(f"{args.input}: stores no normals, so --normals cannot be honoured")
    index = np.sort(np.random.default_rng(args.seed).choice(len(cloud), args.points, replace=False))
    cloud = cloud.subset(index)
    if not args.normals:
        cloud.normals = None
    return cloud


def _scan(args: argparse.Namespace, geometry, settings):
    from inference.scan import scan_mesh, scan_points

    try:
        if geometry.is_mesh:
            return scan_mesh(geometry.vertices, geometry.faces, args.points, settings, seed=args.seed)
        return scan_points(geometry.vertices, geometry.normals, args.points, settings, seed=args.seed)
    except ValueError as exc:
        raise InputError(f"{args.input}: {exc}") from None
