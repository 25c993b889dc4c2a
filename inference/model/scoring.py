"""Execute generated programs in the Blender worker and score them against the input cloud (CD, voxel IoU)."""

from __future__ import annotations

import ast
from dataclasses import dataclass

import numpy as np

from inference.scoring import score

FAILED_CD = 1.0  # the Chamfer distance charged to a program that does not execute (for ranking only)


@dataclass
class Score:
    ok: bool
    cd: float  # FAILED_CD when not ok
    iou: float  # 0 when not ok
    error: str = ""


def score_program(executor, code: str, points: np.ndarray, n_points: int = 2048) -> Score:
    """Run ``code`` and compare the union of its meshes with ``points`` (same frame) by the one scorer: both
    mapped by the points' bounding box, ``n_points`` surface samples against as many of the points."""
    result = executor.run(code)
    if not result.ok:
        return Score(False, FAILED_CD, 0.0, str(result.error))
    if not any(len(part.faces) for part in result.parts.values()):
        return Score(False, FAILED_CD, 0.0, "the program made no mesh")
    figures = score(result.parts, np.asarray(points, np.float64), n_points=n_points)
    return Score(True, figures.cd, figures.iou)


def best_of(executor, codes: list[str], points: np.ndarray) -> tuple[int, list[Score]]:
    """Index of the candidate with the lowest CD (failures last), and every candidate's score. A candidate
    that does not parse fails without running, and a repeated one is run once."""
    unique: dict[str, Score] = {}
    for code in codes:
        if code not in unique:
            unique[code] = _unparsable(code) or score_program(executor, code, points)
    scores = [unique[c] for c in codes]
    return min(range(len(codes)), key=lambda i: (not scores[i].ok, scores[i].cd)), scores


def _unparsable(code: str) -> Score | None:
    try:
        ast.parse(code)
    except SyntaxError as exc:
        return Score(False, FAILED_CD, 0.0, f"SyntaxError: {exc.msg} (line {exc.lineno})")
    return None


def evaluate(model, executor, points: np.ndarray, normals: np.ndarray | None, n: int = 8,
             temperature: float = 0.7, seed: int = 0, constrained: bool = True) -> dict:
    """Model-only quality on one cloud: the greedy program's score, the best of ``n`` candidates (greedy +
    n-1 samples) by executed CD, and the decoding seconds of each."""
    import time

    start = time.perf_counter()
    greedy_code = model.generate(points, normals, n=1, temperature=0.0, seed=seed, constrained=constrained)[0]
    greedy_s = time.perf_counter() - start
    start = time.perf_counter()
    codes = model.generate(points, normals, n=n, temperature=temperature, seed=seed, constrained=constrained) \
        if n > 1 else [greedy_code]
    sample_s = time.perf_counter() - start
    best, scores = best_of(executor, codes, points)
    greedy = scores[0] if codes[0] == greedy_code else score_program(executor, greedy_code, points)
    return {"greedy": greedy, "best": scores[best], "greedy_s": greedy_s,
            "best_of_s": sample_s, "greedy_code": greedy_code}
