"""``meshcoder run``: execute a shape program and optionally write its parts to a mesh or .blend file."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from app.cli._common import (
    InputError,
    ScriptFailed,
    Stages,
    add_execution_options,
    cannot_write,
    output_file,
    positive_float,
)
from app.cli._geometry import read_script, run_script
from shape_api.export import UP_AXES, check_options, describe_up, export_parts
from shape_api.program import PUBLISHED_UP, parse_frame

OUTPUT_SUFFIXES = (".glb", ".obj", ".stl", ".ply", ".blend")


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "run", help="execute a shape program (Blender Python) and export its parts",
        description="Execute SCRIPT (a MeshCoder program: 'from bpy_lib import *' and part calls) in an isolated "
                    "Blender worker, list its parts and optionally write them to OUT. Exit code 1 and "
                    "'SCRIPT: line N: message' on stderr when the program fails.")
    parser.add_argument("script", type=Path, metavar="SCRIPT.py", help="the shape program to execute")
    parser.add_argument("-o", "--output", type=Path, metavar="OUT",
                        help="write the parts here; format from the suffix: .glb (one named node per part, "
                             "Y-up), .obj, .stl, .ply (merged) or .blend (the Blender scene)")
    parser.add_argument("--up", choices=UP_AXES, metavar="y|z",
                        help="up axis of the written file: the program's up axis (its header's '# up:', y "
                             "without one) is turned onto it, nothing turned where they agree (default: y for "
                             ".obj, z for .stl/.ply and .blend; .glb is always y; a turned .blend holds the parts "
                             "under one parent empty 'Z_up' or 'Y_up')")
    parser.add_argument("--scale", type=positive_float, default=1.0, metavar="F",
                        help="multiply .stl/.ply coordinates by F (e.g. 1000: metres to the millimetres slicers "
                             "read; default 1, the program's own units)")
    parser.add_argument("--json", action="store_true",
                        help='print {"parts": [{"name", "vertices", "faces", "bbox"}], "seconds"} as JSON')
    add_execution_options(parser)
    parser.set_defaults(handler=handle, command="run")


def handle(args: argparse.Namespace) -> int:
    from shape_api.executor import Executor

    source = read_script(args.script, args.max_script_size)  # checks the file before a worker starts
    out = output_file(args.output, OUTPUT_SUFFIXES, "output") if args.output else None
    up = _export_axis(args, out)
    program_up = _program_up(args.script, source)
    with Stages(["executing", "exporting"]) as stages, \
            Executor(timeout=args.timeout, trusted=args.trusted, incremental=False,
                     max_script_chars=args.max_script_size) as executor:
        stages.next(f"executing {args.script.name}")
        result = run_script(executor, args.script, source)
        _forward(result, sys.stderr if args.json else sys.stdout)
        if not result.parts:
            print(f"{args.script}: warning: the program made no parts (no mesh objects in the scene)",
                  file=sys.stderr)
        if out is not None:
            stages.next(f"writing {out.name}")
            if not result.parts and out.suffix.lower() != ".blend":
                raise ScriptFailed(f"{args.script}: the program left no mesh objects, nothing to write to {out}")
            try:
                if out.suffix.lower() == ".blend":
                    executor.save_blend(out, up=up, program_up=program_up)
                else:
                    export_parts(result.parts, out, up=up, scale=args.scale, program_up=program_up)
            except OSError as exc:
                raise cannot_write(out, exc) from None
            except RuntimeError as exc:  # Blender could not save the scene
                raise InputError(f"{out}: cannot be written ({exc})") from None
    summary = _summary(result)
    if args.json:
        print(json.dumps(summary))
    else:
        for part in summary["parts"]:
            low, high = part["bbox"]
            print(f"{part['name']}: {part['vertices']} vertices, {part['faces']} triangles, "
                  f"bbox {_fmt(low)} .. {_fmt(high)}")
        turned = f"{up.upper()}-up" if program_up == PUBLISHED_UP else describe_up(program_up, up)
        written = f", written to {out} ({turned}{_scaled(args.scale)})" if out else ""
        print(f"{len(summary['parts'])} parts in {summary['seconds']:.2f} s{written}")
    return 0


def _export_axis(args: argparse.Namespace, out: Path | None) -> str:
    """The up axis the output gets; InputError for --up/--scale the output's format does not take."""
    if out is None:
        if args.up is not None or args.scale != 1:
            raise InputError("--up and --scale apply to an output file: add -o OUT")
        return "y"
    try:
        return check_options(out, args.up, args.scale)
    except ValueError as exc:
        raise InputError(str(exc).removeprefix("cannot write ")) from None


def _program_up(script: Path, source: str) -> str:
    """The up axis the program's header records; InputError naming the line for one that is not an axis."""
    try:
        return parse_frame(source).up
    except ValueError as exc:
        raise InputError(f"{script}: {exc}") from None


def _scaled(scale: float) -> str:
    return "" if scale == 1 else f", scaled ×{scale:g}"


def _forward(result, stream) -> None:
    if result.stdout:
        stream.write(result.stdout)
    if result.stderr:
        sys.stderr.write(result.stderr)


def _summary(result) -> dict:
    parts = []
    for name, part in result.parts.items():
        vertices = part.vertices
        bbox = [vertices.min(axis=0).tolist(), vertices.max(axis=0).tolist()] if len(vertices) else [[], []]
        parts.append({"name": name, "vertices": int(len(vertices)), "faces": int(len(part.faces)),
                      "bbox": [[round(float(v), 6) for v in corner] for corner in bbox]})
    return {"parts": parts, "seconds": round(float(result.seconds), 4)}


def _fmt(corner: list[float]) -> str:
    return "(" + ", ".join(f"{v:.3f}" for v in corner) + ")"
