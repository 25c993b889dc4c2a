"""Analytic proposers of the harder families: voxel IoU (32³, as in the paper's Table 4) and Chamfer distance of
the best proposal (chosen by CD, no refinement) on synthesized parts in the working frame (longest side 1).

Each part is drawn with the synthesis generators, executed, centred and scaled to longest side 1, executed
again and sampled (4,000 points with normals, the proposers' input); every proposal is executed and scored against
the ground-truth mesh by ``inference.scoring.score`` (4,000 samples of each surface), and the best by CD is reported.
"ms/propose" is the proposer's CPU time (process time, so a busy machine inflates it less than wall time).
Tests use the same helpers (``ground_truth``, ``best_proposal``).

Usage: nice -n 15 python benchmarks/proposers.py [-n 20] [--family revolution ...]

Measured 2026-12-16 (2-core machine shared by 8 jobs, load ~10-20; seeds 0-19; a family without a proposal
counts IoU 0), before the CD was taken against samples of the ground-truth mesh (it was against the proposers'
input points then, so the best by CD may now be another proposal): to re-measure.

    family       parts  IoU mean  IoU med   CD mean    CD med no prop ms/propose
    revolution      20     69.74    79.51  4.05e-04  4.09e-04       0       25.2
    translation     20     72.32    72.90  4.56e-04  4.40e-04       0       89.7
    bridge_loop     20     68.81    70.72  3.52e-03  2.31e-03       0       80.3
    array           20     56.00    66.67  2.63e-04  1.14e-04       4       21.0
    boolean         20     53.56    60.99  5.27e-03  5.17e-03       4       62.1
    fill_grid       20     93.00    93.21  2.25e-04  2.40e-04       0       13.5
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from inference.pointcloud import sample_surface
from inference.reconstruct.families import PROPOSERS
from inference.reconstruct.families.base import Proposal
from inference.scoring import score as score_shape
from inference.synthesis.codegen import PartCalls, Placement, render_script
from inference.synthesis.parts import FAMILIES, translation
from inference.synthesis.parts.sections import OUTLINES, SECTIONS
from inference.synthesis.parts.translation import TRAJECTORIES
from shape_api.executor.result import merge_parts
from shape_api.program import HEADER

N_POINTS = 4000


@dataclass
class GroundTruth:
    code: str
    points: np.ndarray
    normals: np.ndarray
    vertices: np.ndarray
    faces: np.ndarray


@dataclass
class Scored:
    proposal: Proposal
    cd: float
    iou: float
    vertices: np.ndarray
    faces: np.ndarray


def _mesh(result) -> tuple[np.ndarray, np.ndarray]:
    """The run's meshes merged in canonical order: the same surface samples the same points in any worker."""
    v, f = merge_parts(result.parts, sorted(result.parts), canonical=True)
    return v.astype(np.float64), f.astype(np.int64)


def ground_truth(executor, part: PartCalls, seed: int = 0, normalise: bool = True) -> GroundTruth | None:
    """``part`` executed, centred and scaled to longest side 1 (unless not ``normalise``), sampled with
    normals; None if it fails."""
    code = render_script([part], digits=5)
    if normalise:
        first = executor.run(code)
        if not first.ok or not first.parts:
            return None
        v, _ = _mesh(first)
        lo, hi = v.min(axis=0), v.max(axis=0)
        s = 1.0 / float(np.max(hi - lo))
        code = render_script([part], Placement(s, tuple(float(x) for x in -s * (lo + hi) / 2)), digits=5)
    res = executor.run(code)
    if not res.ok or not res.parts:
        return None
    v, f = _mesh(res)
    pts, nrm = sample_surface(v, f, N_POINTS, seed=seed)
    return GroundTruth(code, pts.astype(np.float64), nrm.astype(np.float64), v, f)


def score(executor, gt: GroundTruth, proposal: Proposal) -> Scored | None:
    """The proposal executed and scored against the ground-truth mesh by ``inference.scoring.score`` in the
    working frame (CD on N_POINTS samples of each surface, voxel IoU 32³)."""
    res = executor.run(HEADER + "\n" + proposal.code)
    if not res.ok or "part" not in res.parts:
        return None
    v, f = _mesh(res)
    if len(f) == 0:
        return None
    try:
        figures = score_shape((v, f), (gt.vertices, gt.faces), normalize="none", n_points=N_POINTS, resolution=32,
                              seed=1)
    except ValueError:
        return None
    return Scored(proposal, figures.cd, figures.iou, v, f)


def best_proposal(executor, gt: GroundTruth, proposals: list[Proposal]) -> Scored | None:
    """The executed proposal closest to the ground truth by Chamfer distance."""
    scored = [s for s in (score(executor, gt, p) for p in proposals) if s is not None]
    return min(scored, key=lambda s: s.cd) if scored else None


def _revolve(rng: np.random.Generator) -> PartCalls:
    kind = OUTLINES[rng.integers(len(OUTLINES))]
    return PartCalls(kind, translation.revolve(rng, kind))


def _sweep(rng: np.random.Generator) -> PartCalls:
    section = SECTIONS[rng.integers(len(SECTIONS))]
    trajectory = TRAJECTORIES[rng.integers(len(TRAJECTORIES))]
    return PartCalls("sweep", translation.sweep(rng, section, trajectory))


# The harder families (inference.registry's names): revolutions and sweeps apart (synthesis draws both as
# 'translation'), the others by their synthesis generator.
GENERATORS: dict[str, Callable[[np.random.Generator], PartCalls]] = {
    "revolution": _revolve,
    "translation": _sweep,
    **{name: FAMILIES[name] for name in ("bridge_loop", "array", "boolean", "fill_grid")},
}


def synthesized(executor, family: str, seed: int) -> GroundTruth | None:
    return ground_truth(executor, GENERATORS[family](np.random.default_rng([seed, 9])), seed)


def main() -> None:
    from shape_api.executor import Executor

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=20, help="parts per family")
    parser.add_argument("--family", nargs="*", default=list(GENERATORS))
    parser.add_argument("-v", "--verbose", action="store_true", help="one line per part")
    args = parser.parse_args()
    print(f"{'family':<12} {'parts':>5} {'IoU mean':>9} {'IoU med':>8} {'CD mean':>9} {'CD med':>9} "
          f"{'no prop':>7} {'ms/propose':>10}")
    with Executor(timeout=30.0, trusted=True) as ex:
        for family in args.family:
            ious, cds, missing, times = [], [], 0, []
            for seed in range(args.n):
                gt = synthesized(ex, family, seed)
                if gt is None:
                    continue
                start = time.process_time()
                props = PROPOSERS[family](gt.points, gt.normals, np.random.default_rng(seed))
                times.append(time.process_time() - start)
                best = best_proposal(ex, gt, props)
                if best is None:
                    missing += 1
                    ious.append(0.0)
                    continue
                ious.append(best.iou)
                cds.append(best.cd)
                if args.verbose:
                    print(f"  {family} seed {seed}: IoU {best.iou:.3f} CD {best.cd:.2e} ({best.proposal.note})")
            print(f"{family:<12} {len(ious):>5} {np.mean(ious) * 100:>9.2f} {np.median(ious) * 100:>8.2f} "
                  f"{np.mean(cds) if cds else float('nan'):>9.2e} {np.median(cds) if cds else float('nan'):>9.2e} "
                  f"{missing:>7} {np.mean(times) * 1000:>10.1f}")


if __name__ == "__main__":
    main()
