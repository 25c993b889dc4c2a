"""``meshcoder generate``: a program for one point cloud from a MeshCoder model (greedy, or best-of-N)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from app.cli._common import (
    InputError,
    ScriptFailed,
    add_execution_options,
    cannot_write,
    output_file,
    positive_float,
    positive_int,
)
from app.cli._geometry import GeometryLoader

POINTS = 16384
FRAME_SIDE = 1.5  # longest side after normalising a cloud that is not already in the part frame


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "generate", help="write a shape program for a point cloud with a trained model",
        description="Decode a program for INPUT (a point file, a mesh, or a shape program, sampled first) with a "
                    "MeshCoder model: greedy by default; with -n N > 1 the greedy decode and N-1 samples are "
                    "executed and the one closest to the input (Chamfer distance) is written. A cloud outside "
                    "the part frame (inside [-1,1]^3, longest side 1-1.96) is centred and scaled to longest side "
                    f"{FRAME_SIDE} first; the program is in that frame.")
    parser.add_argument("input", type=Path, metavar="INPUT", help="point file, mesh or shape program")
    parser.add_argument("--model", default="part-cpu", metavar="NAME|RUN",
                        help="bundled model name or a run/model folder (default: part-cpu)")
    parser.add_argument("-n", type=positive_int, default=1, metavar="N", help="candidates (default 1: greedy)")
    parser.add_argument("--temperature", type=positive_float, default=0.7, metavar="T",
                        help="sampling temperature of candidates 2..N (default 0.7)")
    parser.add_argument("--top-p", type=positive_float, default=0.95, metavar="P", help="nucleus (default 0.95)")
    parser.add_argument("--max-tokens", type=positive_int, default=None, metavar="M",
                        help="tokens per program (default: the model's)")
    parser.add_argument("--seed", type=int, default=0, metavar="S")
    parser.add_argument("-o", "--output", type=Path, default=None, metavar="OUT.py", help="write here (else stdout)")
    add_execution_options(parser)
    parser.set_defaults(handler=handle, command="generate")


def to_part_frame(points: np.ndarray) -> tuple[np.ndarray, float, np.ndarray]:
    """``points`` unchanged when already in the part frame, else centred with longest side FRAME_SIDE;
    with the scale and centre used (x' = (x - centre) * scale)."""
    low, high = points.min(axis=0), points.max(axis=0)
    side = float(np.max(high - low))
    if not side > 0:
        raise InputError("the input's points all coincide")
    if 1.0 <= side <= 1.96 and low.min() >= -1 and high.max() <= 1:
        return points, 1.0, np.zeros(3)
    centre = (low + high) / 2
    return (points - centre) * (FRAME_SIDE / side), FRAME_SIDE / side, centre


def handle(args: argparse.Namespace) -> int:
    from inference.model import ModelError, load_model

    if args.top_p > 1:
        raise InputError(f"--top-p {args.top_p}: must be in (0, 1]")
    out = output_file(args.output, (".py",), "output") if args.output else None
    with GeometryLoader(timeout=args.timeout, trusted=args.trusted) as loader:
        geometry = loader.load(args.input)
    if geometry.is_mesh:
        from inference.pointcloud import sample_surface

        points, normals = sample_surface(geometry.vertices, geometry.faces, POINTS, seed=args.seed)
    else:
        points, normals = geometry.vertices, geometry.normals
    points, scale, centre = to_part_frame(np.asarray(points, np.float64))
    if scale != 1.0:
        print(f"input normalised: x' = (x - {np.round(centre, 4).tolist()}) * {scale:.4g}", file=sys.stderr)
    try:
        model = load_model(args.model)
        codes = model.generate(points, normals, n=args.n, temperature=args.temperature if args.n > 1 else 0.0,
                               top_p=args.top_p, max_tokens=args.max_tokens, seed=args.seed)
    except ModelError as exc:
        raise InputError(str(exc)) from None
    from inference.model.scoring import best_of
    from shape_api.atomic import write_text
    from shape_api.executor import Executor

    with Executor(timeout=args.timeout, trusted=args.trusted) as executor:  # no program is written unexecuted
        best, scores = best_of(executor, codes, points)
    if len(codes) > 1:
        ok = sum(s.ok for s in scores)
        print(f"best of {len(codes)}: candidate {best + 1}, CD {scores[best].cd:.5f} ({ok} executed)",
              file=sys.stderr)
    if not scores[best].ok:
        which = "the generated program does" if len(codes) == 1 else f"none of the {len(codes)} generated programs does"
        raise ScriptFailed(f"{args.input}: {which} not execute to a mesh ({scores[best].error}); nothing was written")
    code = codes[best]
    if out is None:
        sys.stdout.write(code)
    else:
        try:
            write_text(out, code)
        except OSError as exc:
            raise cannot_write(out, exc) from None
        print(f"wrote {out}", file=sys.stderr)
    return 0
