"""Shared pieces of the reconstruction benchmarks: synthesized samples and the figures of one reconstruction."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from inference.reconstruct import reconstruct
from inference.reconstruct.fit.scoring import run_mesh
from inference.scoring import score
from inference.synthesis.pipeline import synthesize

CD_POINTS = 16384


@dataclass
class Figures:
    iou: float
    cd: float
    seconds: float
    parts: int
    executes: bool
    family: str
    stage_seconds: dict


def _stage_seconds(marks: list[tuple[str, float]], total: float) -> dict[str, float]:
    """Seconds per stage from the progress marks: input, decomposition and assembly from their first to their
    last mark (assembly to the end), parts from the end of decomposition to the start of assembly."""
    first: dict[str, float] = {}
    last: dict[str, float] = {}
    for stage, t in marks:
        first.setdefault(stage, t)
        last[stage] = t
    out = {s: last[s] - first[s] for s in ("input", "decomposition") if s in first}
    if "assembly" in first:
        out["assembly"] = total - first["assembly"]
        out["parts"] = first["assembly"] - last.get("decomposition", first["assembly"])
    return out


def samples(kind: str, jobs: list[tuple[str, int]], pool) -> list:
    """Synthesized samples (errors dropped) for (name, seed) jobs."""
    return [s for s in synthesize(kind, jobs, pool.map) if not isinstance(s, Exception)]


def measure(points: np.ndarray, normals: np.ndarray | None, vertices: np.ndarray, faces: np.ndarray, pool,
            **options) -> Figures:
    """Reconstruct ``points`` and compare the executed program with the ground-truth mesh: voxel IoU 32³
    (solid when both are closed meshes) and L2 CD on CD_POINTS samples, both mapped by the truth's bbox."""
    marks: list[tuple[str, float]] = []
    start = time.perf_counter()
    result = reconstruct(points, normals, pool=pool,
                         progress=lambda stage, fraction, message, part=None:
                         marks.append((stage, time.perf_counter() - start)), **options)
    stage_seconds = _stage_seconds(marks, result.seconds)
    run = pool.map([result.code])[0]
    mesh = run_mesh(run.parts) if run.ok else None
    if mesh is None:
        return Figures(0.0, float("inf"), result.seconds, len(result.parts), False, "", stage_seconds)
    figures = score((mesh.vertices, mesh.faces), (vertices, faces), n_points=CD_POINTS, seed=1)
    families = "+".join(sorted({p.family for p in result.parts}))
    return Figures(figures.iou, figures.cd, result.seconds, len(result.parts), True, families, stage_seconds)
