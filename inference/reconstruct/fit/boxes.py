"""The executed box of each point set: what the parts the deadline reached keep."""

from __future__ import annotations

import numpy as np

from inference.assembly import rename_part
from inference.pointcloud import sample_surface
from inference.reconstruct.families.primitive import box_code
from inference.reconstruct.fit.scoring import Scored, Scorer, run_mesh
from inference.reconstruct.geometry.closed_form import fit_box
from inference.reconstruct.result import Candidate, ReconstructionError
from shape_api.program import HEADER


def executed_boxes(point_sets: list[np.ndarray], pool, seed: int) -> list[list[tuple[Candidate, Scored]]]:
    """The box of each point set (the smaller of its principal and world-axis boxes, which needs no hull
    search), executed as one script per worker of ``pool``."""
    scorers = [Scorer(points, pool, seed=seed) for points in point_sets]
    named = [rename_part(box_code(fit_box(scorer.points)), "box", k) for k, scorer in enumerate(scorers)]
    workers = len(pool.executors)
    results = pool.map([HEADER + "\n".join(code for code, _ in named[w::workers]) for w in range(workers)])
    out = []
    for k, ((code, name), scorer) in enumerate(zip(named, scorers, strict=True)):
        result = results[k % workers]
        if not result.ok:
            raise ReconstructionError(f"the boxes of the parts do not execute: {result.error}")
        mesh = run_mesh({name: result.parts[name]})
        samples, _ = sample_surface(mesh.vertices, mesh.faces, scorer.n, seed=seed, normals=False)
        scored = Scored(code, scorer.cd(samples), mesh, result.seconds * workers / len(named))
        # the voxel IoU is not measured (NaN): past the deadline it costs more than the box's run
        out.append([(Candidate("box", code, scored.cd, float("nan"), scored.seconds, "box"), scored)])
    return out
