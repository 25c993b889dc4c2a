"""Per-part program search: propose (closed forms, the part model), execute, score, refine, keep the best."""

from __future__ import annotations

import threading
import time
import zlib
from collections.abc import Callable, Iterable

import numpy as np

from inference.reconstruct.completion import coverage
from inference.reconstruct.deadline import NEVER, Deadline
from inference.reconstruct.families import GROUPS, PROPOSERS, READS_ENDS
from inference.reconstruct.families.base import Proposal
from inference.reconstruct.families.primitive import PRIMITIVE_PROPOSERS, fallback_box
from inference.reconstruct.fit.design_cost import prefer_overlap_in_ties, rank_by_design
from inference.reconstruct.fit.model_source import model_codes
from inference.reconstruct.fit.plausibility import Judge
from inference.reconstruct.fit.prior_stages import plan_for
from inference.reconstruct.fit.refine import refine
from inference.reconstruct.fit.scoring import Scored, Scorer
from inference.reconstruct.geometry.normals import estimate_normals, measure_noise
from inference.reconstruct.inputs.cloud import check_points
from inference.reconstruct.pools import pool_or_own
from inference.reconstruct.result import Candidate, ReconstructionError
from inference.registry import METHODS, fit_as_choices
from shape_api.transform import transform_code

MODEL_SAMPLES = 4
REFINE_TOP = 2  # how many distinct families get refined
KEEP = 3  # candidates reported per part
IOU_CHECKED = 5  # best candidates by CD whose voxel IoU is measured
EVAL_SECONDS = 0.08  # planning figure for one execution + scoring, per worker
# A closed-form primitive whose CD is within NEAR_PERFECT of the sampling floor (the CD of a perfect program,
# Scorer.floor) and whose voxel IoU reaches NEAR_PERFECT_IOU explains the part: the costlier families are
# not proposed and nothing is refined. (Measured on training parts: exact primitives score 1.03-1.06 x the
# floor, thin panels that a primitive only approximates 1.35 x and more, with IoU under 0.85.)
NEAR_PERFECT = 1.15
NEAR_PERFECT_IOU = 0.85


def families_for(family: str | None) -> list[str]:
    if family is None:
        return list(PROPOSERS)
    if family in GROUPS:
        return list(GROUPS[family])
    if family not in PROPOSERS:
        raise ReconstructionError(f"family {family!r} has no proposer; choose from {', '.join(fit_as_choices())}")
    return [family]


def check_method(method: str) -> str:
    if method not in METHODS:
        raise ReconstructionError(f"method {method!r} is not one of {', '.join(METHODS)}")
    return method


def propose(points: np.ndarray, normals: np.ndarray | None, families: Iterable[str], method: str,
            seed: int, warnings: list[str], box: bool = True,
            model: bool = True, open_ends: bool = False, deadline: Deadline = NEVER) -> list[tuple[Proposal, str]]:
    """(proposal, source) pairs: the fallback box first (with ``box``), then the proposers' and (with
    ``model``) the part model's. Each proposer draws from a random stream of its own (the seed and its name),
    so a change in how one proposer samples leaves the others' proposals as they were. ``open_ends`` goes to
    the proposers that read whether the points are the whole shape (READS_ENDS). Once ``deadline`` is set,
    the proposers not yet asked are not."""
    out = [(fallback_box(points), "box")] if box else []
    if method in ("fit", "hybrid"):
        for name in families:
            if deadline.is_set():
                break
            try:
                rng = np.random.default_rng([seed, zlib.crc32(name.encode())])
                extra = {"open_ends": open_ends} if name in READS_ENDS else {}
                out += [(p, "fit") for p in PROPOSERS[name](points, normals, rng, **extra)]
            except Exception as exc:  # noqa: BLE001 - one failing proposer must not stop the part
                warnings.append(f"{name} proposer failed: {type(exc).__name__}: {exc}")
    if model and method in ("model", "hybrid") and not deadline.is_set():
        out += [(Proposal("model", code, "part model"), "model")
                for code in model_codes(points, normals, MODEL_SAMPLES, warnings, hybrid=method == "hybrid")]
    return out


def stages(families: list[str]) -> list[list[str]]:
    """The closed-form primitives first, then the other families (skipped when a primitive is near-perfect)."""
    first = [f for f in families if f in PRIMITIVE_PROPOSERS]
    return [first, [f for f in families if f not in PRIMITIVE_PROPOSERS]]


def run_until(scorer: Scorer, codes: list[str], deadline: Deadline) -> list[Scored]:
    """The executed programs of ``codes``, a few at a time (a batch per two rounds of the workers) until
    ``deadline`` is set; the first batch always runs (it holds the oriented box)."""
    batch = 2 * len(scorer.pool.executors)
    out: list[Scored] = []
    for at in range(0, len(codes), batch):
        if at and deadline.is_set():
            break
        out += scorer.run(codes[at:at + batch])
    return out


def near_perfect(entries: list[tuple[str, str, Scored]], scorer: Scorer) -> bool:
    best = min(entries, key=lambda e: e[2].cd)[2]
    return best.cd <= NEAR_PERFECT * scorer.floor and scorer.scored_iou(best) >= NEAR_PERFECT_IOU


def solve(points: np.ndarray, normals: np.ndarray | None, *, pool, family: str | None = None,
          budget_s: float = 1.0, method: str = "hybrid", seed: int = 0, cancel: threading.Event | None = None,
          refine_literals: bool = True, warnings: list[str] | None = None,
          open_ends: bool = False, deadline: Deadline = NEVER, family_prior: bool = False,
          noise: float = 0.0, unseen: Callable[[np.ndarray], np.ndarray] | None = None
          ) -> list[tuple[Candidate, Scored]]:
    """Candidates for one part in the coordinates of ``points`` (best first, each executed), with their runs.

    ``open_ends``: the points are the whole shape (a single part), so a sweep's end they leave without a cap
    is an open rim and a sheet with no thickness an open sheet; in an object a part's bare end or face is
    mostly where it meets another part, and stays closed.

    The work done is planned from ``budget_s`` (not measured against the clock), so a seed always gives the
    same result; the clock only stops refinement early when executions run far slower than planned, and
    ``deadline`` (the whole reconstruction's) stops proposing, executing and refining: the part keeps the best
    of what was executed by then (at least its oriented box).

    Only plausible surfaces (``plausibility.Judge``: none crossing itself or folding) are refined or returned;
    past the deadline the free-form candidates are not judged, so not taken. They are ranked by
    ``design_cost``: the error plus the price of their literals; ``noise`` (the points' measured noise
    deviation, ``inference.reconstruct.geometry.normals.measure_noise``) raises the CD floor. ``unseen``: which
    surface normals face directions a partial input never saw (``Scorer``'s), so a candidate is not charged for
    its unseen side.

    ``family_prior``: the learned family prior orders the proposers and the search stops once the execution
    confirms the likely families (``fit.prior_stages``); without it (or with ``family``) every family is asked.
    """
    start = time.perf_counter()
    warnings = [] if warnings is None else warnings
    scorer = Scorer(points, pool, seed=seed, noise=noise, unseen=unseen)
    judge = Judge(deadline)
    first, rest = stages(families_for(family))
    plan = plan_for(points, seed) if family_prior and family is None else None  # None: every family
    entries: list[tuple[str, str, Scored]] = []
    explained = False
    asked: list[str] = []
    for k, names in enumerate(plan.stages(first, rest) if plan else (first, rest)):
        if entries and deadline.is_set():
            break
        proposals = propose(points, normals, names, method, seed, warnings, box=not entries, model=k == 1,
                            open_ends=open_ends, deadline=deadline)
        scored = run_until(scorer, [p.code for p, _ in proposals], deadline)
        entries += [(p.family, source, s) for (p, source), s in zip(proposals, scored, strict=False)]
        asked += names
        explained = near_perfect(entries, scorer) or (
            plan is not None and plan.confirmed(
                asked, next((e[2].cd for e in _by_design(entries, scorer)), float("inf")), scorer.floor))
        if explained:
            break
    workers = len(pool.executors)
    evaluations = int(budget_s * workers / EVAL_SECONDS) - len(entries)
    if refine_literals and evaluations > 0 and not explained:
        ranked = _by_design(entries, scorer)
        chosen, seen = [], set()
        for e in ranked:
            if e[0] not in seen and judge.plausible(e[0], e[2].mesh):
                chosen.append(e)
                seen.add(e[0])
            if len(chosen) == REFINE_TOP:
                break
        size = float(np.max(np.ptp(points, axis=0)))
        for i, (fam, _, base) in enumerate(chosen):
            share = evaluations // len(chosen)
            if deadline.is_set():
                break
            if time.perf_counter() - start > 2 * budget_s or (cancel is not None and cancel.is_set()):
                warnings.append("part budget spent before refinement finished")
                break
            better = refine(base, scorer, share, seed + i, size, cancel, deadline=min(start + 2 * budget_s,
                                                                                      deadline.at))
            if better is not base:
                entries.append((fam, "refined", better))
    good = _by_design(entries, scorer)
    unique, codes = [], set()
    for e in good:
        if len(unique) == IOU_CHECKED:
            break
        if e[2].code not in codes and judge.plausible(e[0], e[2].mesh):
            unique.append(e)
            codes.add(e[2].code)
    if not unique:
        raise ReconstructionError("no candidate program could be executed for this part")
    elapsed = time.perf_counter() - start
    scored_top = [(Candidate(fam, s.code, s.cd, scorer.scored_iou(s), elapsed, source), s)
                  for fam, source, s in unique[:IOU_CHECKED]]
    return prefer_overlap_in_ties(scored_top, lambda c: c[0].code, lambda c: c[0].cd, lambda c: c[0].iou)[:KEEP]


def _by_design(entries: list[tuple[str, str, Scored]], scorer: Scorer) -> list[tuple[str, str, Scored]]:
    return rank_by_design(entries, lambda e: e[0], lambda e: e[2].code, lambda e: e[2].cd, scorer.floor)


def fit_part(points: np.ndarray, normals: np.ndarray | None = None, *, family: str | None = None,
             budget_s: float = 1.0, method: str = "hybrid", seed: int = 0, pool=None,
             cancel: threading.Event | None = None, refine_literals: bool = True,
             family_prior: bool = True) -> list[Candidate]:
    """Executed candidate programs for one part, best first, in the coordinates of ``points``.

    ``family`` forces one family (or 'primitive' for all primitives); ``pool`` an ExecutorPool to run on
    (one of two workers is started and closed otherwise); ``family_prior`` as in :func:`solve`.
    """
    check_method(method)
    pts, nrm = check_points(points, normals)
    families_for(family)  # an unknown family is bad input before any worker starts
    low, high = pts.min(axis=0), pts.max(axis=0)
    size = float(np.max(high - low))
    if not size > 0:
        raise ReconstructionError("the part's points are all at one position")
    s = 1.0 / size
    T = -s * (low + high) / 2
    local = pts * s + T
    noise = measure_noise(local)
    nrm = estimate_normals(local, noise=noise, whole=False) if nrm is None else nrm
    seen = coverage(nrm)
    with pool_or_own(pool) as run_pool:
        solved = solve(local, nrm, pool=run_pool, family=family, budget_s=budget_s, method=method, seed=seed,
                       cancel=cancel, refine_literals=refine_literals, open_ends=True, family_prior=family_prior,
                       noise=noise.noise, unseen=seen.unseen if seen.partial else None)
    out = []
    for cand, _ in solved:
        cand.code = transform_code(cand.code, np.eye(3), -T / s, 1.0 / s, digits=7)
        out.append(cand)
    return out


def with_earlier(runs: list[tuple[Candidate, Scored]], family: str, code: str, points: np.ndarray, pool,
               seed: int, unseen=None) -> list[tuple[Candidate, Scored]]:
    """The part's candidates with the program (of ``family``) that explained its points before it was solved
    (the whole object's, a label group's), first when its CD on them is the lowest (the per-part proposers see
    only this part and may miss what that stage found)."""
    scorer = Scorer(points, pool, seed=seed, unseen=unseen)  # scored as the part's own candidates were
    scored = scorer.run([code])[0]
    if scored.mesh is None or not scored.cd < runs[0][0].cd:
        return runs
    whole = Candidate(family, code, scored.cd, scorer.iou(scored.mesh), scored.seconds, "fit")
    return [(whole, scored), *runs]
