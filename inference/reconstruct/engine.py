"""``reconstruct``: input → decomposition → per-part search → assembly, every returned program executed."""

from __future__ import annotations

import functools
import math
import threading
import time
from collections import Counter
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.spatial import cKDTree

from inference.assembly import PartCode, assemble, rename_part, write_in_frame
from inference.pointcloud import sample_surface
from inference.reconstruct.blas import single_blas_thread
from inference.reconstruct.completion import (
    INFERRED_REACH,
    Coverage,
    MirroredPart,
    coverage,
    inferred_share,
    mirror_completions,
    mirror_planes,
)
from inference.reconstruct.deadline import AnyOf, Deadline, within
from inference.reconstruct.decompose.chunks import decompose
from inference.reconstruct.decompose.joins import join_parts
from inference.reconstruct.decompose.label_groups import join_label_groups
from inference.reconstruct.decompose.learned import learned_hint
from inference.reconstruct.decompose.whole import whole_revolution
from inference.reconstruct.fit.boxes import executed_boxes
from inference.reconstruct.fit.copies import copy_from_solved
from inference.reconstruct.fit.model_source import model_available
from inference.reconstruct.fit.scoring import Scored, run_mesh
from inference.reconstruct.fit.search import check_method, solve, with_earlier
from inference.reconstruct.geometry.neighbourhoods import median_spacing
from inference.reconstruct.inputs.cloud import WorkCloud, check_points, prepare
from inference.reconstruct.naming import part_label
from inference.reconstruct.pace import Pace
from inference.reconstruct.pools import pool_or_own
from inference.reconstruct.relations import share_sizes
from inference.reconstruct.residuals import RESIDUAL_MIN, RESIDUAL_SAMPLES, connected_sets, unexplained
from inference.reconstruct.result import Candidate, ReconstructedPart, Reconstruction, ReconstructionError
from inference.scoring import score
from shape_api.program import block_code, parse_blocks
from shape_api.transform import Similarity, transform_code

Progress = Callable[..., None]
PLANNED_OVERHEAD = 6.0  # seconds of the budget kept for input, decomposition and the final run
SINGLE_PART_BUDGET = 2.0
OBJECT_POINTS = 8192
DIGITS = 6
MAX_EXTRA_PARTS = 6
DECOMPOSITION_GRACE = 0.1  # of the budget: how long past the deadline a stopped decomposition is waited for
JOIN_GRACE = 0.1  # of the budget: how long past the deadline the joins of solved parts may still start a round
COPY_GRACE = 0.1  # of the budget: how long past the deadline a part may still be copied rather than boxed


def _noop(stage: str, fraction: float, message: str, part: ReconstructedPart | None = None) -> None:
    return None


def _check_budget(budget_s: float, name: str = "budget_s") -> float:
    if isinstance(budget_s, bool) or not isinstance(budget_s, int | float) or not math.isfinite(budget_s) \
            or budget_s <= 0:
        raise ReconstructionError(f"{name} must be a positive number of seconds, got {budget_s!r}")
    return float(budget_s)


def _blocks(code: str) -> dict[int, str]:
    """Part number -> the calls of its ``# part_<n>:`` block in ``code``."""
    return {block.index: block_code(code, block) for block in parse_blocks(code)}


@dataclass
class _Job:
    """One object being reconstructed: the prepared cloud, the options and what is found along the way."""

    work: WorkCloud
    caller_points: np.ndarray
    pool: object
    start: float
    budget: float
    limit: float  # seconds from start to the deadline
    method: str
    seed: int
    report: Progress
    cancel: threading.Event | None
    refine_literals: bool
    to_caller: Similarity | None
    warnings: list[str] = field(default_factory=list)
    category: str | None = None
    # part id -> (family, the executed program of the whole object or of a label group that explained it): a
    # candidate of its own
    verified: dict[int, tuple[str, str]] = field(default_factory=dict)
    unsplit: set[int] = field(default_factory=set)  # part ids whose unexplained points are not split off
    # solve index -> how the deadline cut the part: "box" (reached after it) or "cut" (its search stopped)
    cut: dict[int, str] = field(default_factory=dict)
    family_prior: bool = False  # the part searches ask the likely families first and stop once confirmed
    meshes: dict[int, object] = field(default_factory=dict)  # solve index -> its best program's mesh

    def cancelled(self) -> bool:
        return self.cancel is not None and self.cancel.is_set()

    @functools.cached_property
    def deadline(self) -> Deadline:
        """The budget as a wall-clock deadline (and the caller's cancel): what is reached after it keeps its
        best executed closed-form program."""
        return Deadline(self.start + self.limit, self.cancel)

    @functools.cached_property
    def coverage(self) -> Coverage:
        """The surface directions the input saw (a scan leaves some unseen; a full cloud none)."""
        return coverage(self.work.normals)

    @property
    def unseen(self):
        """What the part search leaves out of a candidate's program→points distance (None for a full cloud)."""
        return self.coverage.unseen if self.coverage.partial else None

    @functools.cached_property
    def spacing(self) -> float:
        """The working cloud's median nearest-neighbour distance."""
        return median_spacing(self.work.points)


def reconstruct(points: np.ndarray, normals: np.ndarray | None = None, *, up: str = "y", budget_s: float = 20.0,
                method: str = "hybrid", single_part: bool = False, normalized: bool = False, seed: int = 0,
                progress: Progress | None = None, cancel: threading.Event | None = None, pool=None,
                part_ids: np.ndarray | None = None, refine_literals: bool = True,
                deadline_s: float | None = None, family_prior: bool = True,
                viewpoints: np.ndarray | None = None) -> Reconstruction:
    """An executed, part-by-part MeshCoder program for a point cloud, every returned program run in Blender.

    ``points``: (N, 3) coordinates in any units and frame; ``normals``: (N, 3) normals or None (estimated:
    robust PCA, outwards or to ``viewpoints``); bad input raises ReconstructionError naming the problem. ``up``: the
    input's up axis (y, -y, z, -z, x, -x), turned onto +Y for the working frame. ``budget_s``: seconds per
    object the work is planned for (the part searches' literal refinement); the same input and seed give the
    same program, the clock only cutting refinement short when the machine runs far slower than planned (a
    warning says so). ``method``: candidate sources, 'fit' (analytic proposers), 'model' (the learned part
    model) or 'hybrid' (both). ``single_part``: the whole input as one part (no decomposition; sweeps may
    leave ends open). ``normalized``: write the program in the working frame (Y up, centred, longest side 1)
    instead of the caller's coordinates and units. ``seed``: subsampling and proposal randomness.
    ``progress``: called as ``progress(stage, fraction, message, part)`` with stages 'input',
    'decomposition', 'parts' (once per solved part, ``part`` its provisional ReconstructedPart in the
    caller's frame) and 'assembly'. ``cancel``: a threading.Event; once set, the remaining parts keep their
    executed oriented box. ``pool``: an ExecutorPool to run on (a warm one for many inputs; else one is
    started and closed). ``part_ids``: proposed parts, one id per point (a mesh's pieces or named nodes),
    verified like the engine's own splits, never kept as they are. ``refine_literals=False`` skips the
    literal refinement (the ablation). ``family_prior``: each part's search asks the families the learned
    family prior finds likely first and stops once the execution confirms them (``fit.prior_stages``).
    ``viewpoints``: the sensor position each point was seen from ((N, 3), or (3,) for one), when known:
    estimated normals face it.

    Returns a Reconstruction: the program, its parts (names, labels, families, per-part figures, the input
    points each explains), the object's CD and IoU against the input (``inference.scoring.score``),
    the seconds taken, the category a segmenter named, and the warnings.
    """
    start = time.perf_counter()
    report = progress or _noop
    check_method(method)
    budget = _check_budget(budget_s)
    limit = budget if deadline_s is None else math.inf if deadline_s == math.inf else \
        _check_budget(deadline_s, "deadline_s")
    caller_points, _ = check_points(points, None)
    if part_ids is not None and len(np.asarray(part_ids).reshape(-1)) != len(caller_points):
        raise ReconstructionError(f"part_ids has {len(np.asarray(part_ids).reshape(-1))} entries for "
                                  f"{len(caller_points)} points")
    warnings: list[str] = []
    if method == "model" and not model_available():
        warnings.append("no part model is installed: method 'model' can only return each part's oriented box")
    report("input", 0.0, "checking the point cloud")
    work = prepare(points, normals, up=up, seed=seed, viewpoints=viewpoints)
    if work.dropped_outliers:
        warnings.append(f"dropped {work.dropped_outliers} outlier points")
    report("input", 1.0, f"{len(work.points)} points in the working frame"
           + (" (normals estimated)" if work.estimated_normals else ""))
    # one BLAS thread: the fits' tiny systems cost more to hand to a thread pool than to solve
    with single_blas_thread(), pool_or_own(pool, wait=False) as run_pool:  # workers boot meanwhile
        job = _Job(work, caller_points, run_pool, start, budget, limit, method, seed, report, cancel,
                   refine_literals, None if normalized else work.to_work.inverse(), warnings,
                   family_prior=family_prior)
        ids, labels_of = _decompose(job, single_part, part_ids)
        groups = [np.flatnonzero(ids == k) for k in np.unique(ids)]
        share = SINGLE_PART_BUDGET if single_part else max(budget - PLANNED_OVERHEAD, 0.0) / len(groups)
        solved, labels = _solve_parts(job, groups, ids, labels_of, min(share, budget), split=not single_part)
        if not single_part and not job.cancelled():
            groups, solved, labels = _join(job, groups, ids, solved, labels)
        part_points = [work.points[g] for g in groups]
        if not single_part:
            for mirrored in _mirrored(job, solved, part_points):
                solved.append([replace(solved[mirrored.source][0], code=mirrored.code, source="mirrored")])
                labels.append(labels[mirrored.source])
                part_points.append(mirrored.points)
        return _assemble(job, groups, ids, solved, labels, part_points)


def _decompose(job: _Job, single_part: bool, part_ids: np.ndarray | None) -> tuple[np.ndarray, dict[int, str]]:
    """A part id per working point, and the semantic label of the ids a segmenter named."""
    work = job.work
    job.report("decomposition", 0.0, "splitting into parts")
    labels_of: dict[int, str] = {}
    if single_part:
        ids = np.zeros(len(work.points), dtype=int)
    else:
        hint = None if part_ids is None else np.asarray(part_ids).reshape(-1)[work.source]
        # the segmenter runs beside the geometric decomposition; its labels are only a hint, so past the
        # deadline the parts go without them
        thread = ThreadPoolExecutor(max_workers=1, thread_name_prefix="segmenter")
        learning = thread.submit(learned_hint, work.points, work.normals, job.warnings)
        thread.shutdown(wait=False)
        # stopped by the deadline, the decomposition returns the pieces it has after its current step: it is
        # waited for a little longer (the pieces' boxes beat one box of the whole)
        grace = Deadline(job.deadline.at + DECOMPOSITION_GRACE * job.budget, job.cancel)
        done, ids = within(grace, lambda: _whole_or_geometric(job, hint))
        if not done:  # its current step overran the deadline: the object is one part
            ids = np.zeros(len(work.points), dtype=int)
            if not job.cancelled():
                job.warnings.append("the decomposition had not finished by the deadline: the object is one part")
        learned = _in_time(learning, job)
        if learned is not None:
            job.category = learned.category
            for k in np.unique(ids):
                label = learned.label_of(ids == k)
                if label is not None:
                    labels_of[int(k)] = label
        if not job.verified and not job.deadline.is_set():
            regrouped = join_label_groups(work.points, work.normals, ids, labels_of, job.pool, job.seed,
                                          job.spacing, stop=job.deadline)
            ids, labels_of = regrouped.ids, regrouped.labels_of
            job.verified.update(regrouped.verified)
    job.report("decomposition", 1.0, f"{len(np.unique(ids))} parts")
    return ids, labels_of


def _in_time(future: Future, job: _Job):
    """The segmenter's result once it is done, or None (with a warning) when the deadline comes first."""
    done, result = within(job.deadline, future.result)
    if not done and not job.cancelled():
        job.warnings.append("the segmenter had not finished by the deadline: parts are named by shape")
    return result


def _whole_or_geometric(job: _Job, hint: np.ndarray | None) -> np.ndarray:
    """Part ids from a kept whole-object revolution, else from the geometric decomposition (cut along the
    ``hint``'s proposed parts), which runs on a thread meanwhile (while the revolution's programs run and the
    workers boot) and stops once the whole is kept."""
    work = job.work
    stop = threading.Event()
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="decompose") as thread:
        geometric = thread.submit(decompose, work.points, work.normals, seed=job.seed, hint=hint,
                                  cancel=AnyOf(stop, job.deadline), unseen=job.unseen)
        try:
            ids = _around_whole(job, stop)
        except BaseException:
            stop.set()
            raise
        return geometric.result() if ids is None else ids


def _around_whole(job: _Job, stop: threading.Event) -> np.ndarray | None:
    """Part ids when one executed revolution explains most of the object (part 0; each connected piece it
    leaves, such as a handle, the next parts), else None. ``stop`` is set once the revolution is kept."""
    work = job.work
    spacing = job.spacing
    whole = whole_revolution(work.points, work.normals, job.pool, job.seed, spacing)
    if whole is None or job.deadline.is_set():  # past it, the caller may have gone on without this
        return None
    stop.set()
    ids = np.zeros(len(work.points), dtype=int)
    job.verified[0] = ("revolution", whole.code)
    job.unsplit.add(0)
    rest = np.setdiff1d(np.arange(len(work.points)), whole.index)
    pieces = connected_sets(work.points, rest, spacing) if len(rest) >= RESIDUAL_MIN else []
    # each connected leftover (a handle) is one part: the part solver's sweeps follow a bent rod, which the
    # primitive-driven merge would cut into pieces, and it splits off whatever that part's program leaves
    for k, piece in enumerate(pieces, start=1):  # scattered stragglers stay with the revolution
        ids[piece] = k
    job.report("decomposition", 0.5, f"one revolution explains {whole.share:.0%} of the points")
    return ids


def _solve_parts(job: _Job, groups: list[np.ndarray], ids: np.ndarray, labels_of: dict[int, str],
                 share: float, split: bool) -> tuple[list[list[Candidate]], list[str]]:
    """Candidates (best first) and a label for every part, each reported as it is solved. With ``split``,
    points a part's program leaves unexplained become parts of their own (``groups`` and ``ids`` grow)."""
    solved: list[list[Candidate]] = []
    labels: list[str] = []
    spacing = job.spacing
    extra = 0
    boxed: dict[int, list[tuple[Candidate, Scored]]] | None = None
    pace = Pace()
    copy_stop = Deadline(job.deadline.at + COPY_GRACE * job.budget, job.cancel)  # a copy costs a box's batch
    k = -1
    while k + 1 < len(groups):
        k += 1
        index = groups[k]
        pts, nrm = job.work.points[index], job.work.normals[index]
        own = copy_stop.is_set() or int(ids[index[0]]) in job.verified  # no copy: past its grace, or found before
        copied = None if own else copy_from_solved(
            pts, [(job.work.points[groups[j]], solved[j]) for j in range(k)], job.pool, job.spacing,
            job.seed + k, job.work.noise.noise, job.unseen)
        if copied is not None:
            runs = copied
        elif job.deadline.is_set():
            if boxed is None:  # every part from here on: their oriented boxes, executed side by side
                boxed = dict(enumerate(_boxes(job, groups[k:]), start=k))
            runs = boxed[k]
            job.cut[k] = "box"
        else:
            family = pace.family_for(job.deadline.at, len(groups) - k)
            began = time.perf_counter()
            done, runs = within(job.deadline, functools.partial(
                solve, pts, nrm, pool=job.pool, family=family, budget_s=share, method=job.method,
                seed=job.seed + k, cancel=job.cancel, refine_literals=job.refine_literals, warnings=job.warnings,
                open_ends=not split and job.unseen is None, deadline=job.deadline, family_prior=job.family_prior,
                noise=job.work.noise.noise, unseen=job.unseen))
            pace.record(family, time.perf_counter() - began)
            if family is not None:
                job.cut[k] = "primitives"
            if not done:  # a proposer or a run overran the deadline: the part gets its box with the rest
                boxed = dict(enumerate(_boxes(job, groups[k:]), start=k))
                runs = boxed[k]
                job.cut[k] = "box"
            else:
                whole = job.verified.get(int(ids[index[0]]))
                if whole is not None:
                    runs = with_earlier(runs, *whole, pts, job.pool, job.seed + k, job.unseen)
                if job.deadline.is_set():
                    job.cut[k] = "cut"
        if split and not job.deadline.is_set() and extra < MAX_EXTRA_PARTS and int(ids[index[0]]) not in job.unsplit:
            residual = unexplained(job.work.points, index, runs[0][1].mesh, spacing, job.seed)
            if residual:
                extra += len(residual)
                index = np.setdiff1d(index, np.concatenate(residual))
                groups[k] = index
                for piece in residual:
                    ids[piece] = ids.max() + 1
                    groups.append(piece)
                pts = job.work.points[index]
        candidates = [c for c, _ in runs]
        best = candidates[0]
        job.meshes[k] = runs[0][1].mesh
        label = part_label(labels_of.get(int(ids[index[0]])), best.family, runs[0][1].mesh.vertices)
        labels.append(label)
        solved.append(candidates)
        preview, _ = rename_part(best.code, label, k + 1)
        if job.to_caller is not None:
            preview = transform_code(preview, job.to_caller.R, job.to_caller.T, job.to_caller.s, digits=DIGITS)
        job.report("parts", (k + 1) / len(groups), f"part {k + 1}/{len(groups)}: {label} ({best.family}, "
                   f"cd {best.cd:.2e})", ReconstructedPart(f"{label}_{k + 1}", label, best.family, best.cd,
                                                         best.iou, best.seconds, preview,
                                                         job.work.source[index], candidates))
    if job.cancelled():
        job.warnings.append("cancelled: parts solved after the request kept their oriented box")
    return solved, labels


def _join(job: _Job, groups: list[np.ndarray], ids: np.ndarray, solved: list[list[Candidate]],
          labels: list[str]) -> tuple[list[np.ndarray], list[list[Candidate]], list[str]]:
    """The parts after the verified joins (``decompose/joins.py``): each join's members become its first
    member's part (``ids`` rewritten in place), whose one candidate is the joined program."""
    work = job.work
    # past the deadline the joins get a short grace; a round of them runs as one batch, so it ends soon after
    stop = Deadline(job.deadline.at + JOIN_GRACE * job.budget, job.cancel)
    joins = join_parts(work.points, work.normals, groups, [c[0] for c in solved], job.pool, job.spacing,
                       job.seed, stop=stop)
    gone: set[int] = set()
    groups, solved, labels = list(groups), list(solved), list(labels)
    for join in joins:
        first, rest = join.members[0], join.members[1:]
        for m in rest:
            ids[groups[m]] = ids[groups[first][0]]
        groups[first] = np.sort(np.concatenate([groups[m] for m in join.members]))
        solved[first] = [join.candidate]
        labels[first] = part_label(None, join.candidate.family, join.mesh.vertices)
        gone.update(rest)
    keep = [k for k in range(len(groups)) if k not in gone]
    # the deadline's record follows the parts (a joined part is no longer cut: its program is the join's)
    joined = {j.members[0]: j for j in joins}
    job.cut = {new: job.cut[old] for new, old in enumerate(keep) if old in job.cut and old not in joined}
    job.meshes = {new: joined[old].mesh if old in joined else job.meshes[old]
                  for new, old in enumerate(keep) if old in joined or old in job.meshes}
    return [groups[k] for k in keep], [solved[k] for k in keep], [labels[k] for k in keep]


def _mirrored(job: _Job, solved: list[list[Candidate]], part_points: list[np.ndarray]) -> list[MirroredPart]:
    """Mirrored copies of the parts whose other side a partial input did not see, across the object's mirror
    plane through the up axis (none for a full cloud, an object without one, or past the deadline)."""
    if not job.coverage.partial or job.deadline.is_set() or job.cancelled():
        return []
    work = job.work
    planes = mirror_planes(work.points, np.array([0.0, 1.0, 0.0]), job.spacing, job.seed)
    if not planes:
        return []
    parts = []
    for k, candidates in enumerate(solved):
        mesh = job.meshes.get(k)
        if mesh is None:
            continue
        samples, _ = sample_surface(mesh.vertices, mesh.faces, RESIDUAL_SAMPLES // 8, seed=job.seed, normals=False)
        parts.append((candidates[0].code, part_points[k], samples.astype(np.float64)))
    found: list[MirroredPart] = []
    for plane in planes:  # a part mirrored across one plane is not mirrored again, nor into a copy's place
        done = {m.source for m in found}
        tree = cKDTree(np.concatenate([work.points, *[m.points for m in found]]))
        new = mirror_completions(plane, [p if k not in done else (p[0], p[1], p[2][:0]) for k, p in enumerate(parts)],
                                 tree, job.spacing, job.seed)
        if new:
            job.warnings.append(f"{len(new)} parts completed by mirroring across a symmetry plane of the object "
                                f"({plane.match:.0%} of the points match their reflection)")
        found += new
    return found


def _assemble(job: _Job, groups: list[np.ndarray], ids: np.ndarray, solved: list[list[Candidate]],
              labels: list[str], part_points: list[np.ndarray]) -> Reconstruction:
    """The object program in the caller's frame, run once more, with per-part figures. Parts past
    ``groups`` (mirrored copies) explain no input point."""
    work, to_caller = job.work, job.to_caller
    job.report("assembly", 0.0, "assembling the object program")
    if not job.cancelled():
        shared = share_sizes([c[0].code for c in solved], part_points, job.pool, job.seed)
        solved = [c if code == c[0].code else [replace(c[0], code=code), *c[1:]]
                  for c, code in zip(solved, shared, strict=True)]
    asm = assemble([PartCode(label, c[0].code, None, points)
                    for label, points, c in zip(labels, part_points, solved, strict=True)],
                   job.category or "object", digits=DIGITS)
    kept = job.caller_points[work.source]
    reference = kept if to_caller is not None else work.points
    to_units = 1.0 if to_caller is None else to_caller.s  # working-frame lengths (longest side 1) to the caller's
    written = write_in_frame(asm.code, to_caller, to_units, job.pool,
                             lambda result: _object_figures(result, reference, job.seed),
                             tolerance=job.spacing * to_units, digits=DIGITS)
    code, final = written.code, written.result
    if not final.ok:
        job.warnings.append(f"the assembled program failed when run again: {final.error}")
    blocks = _blocks(code)
    assigned = _assign(job.caller_points, kept, ids)
    part_ids = np.unique(ids)
    seen = cKDTree(reference)
    parts = []
    for number, i in enumerate(asm.order, start=1):
        candidates = solved[i] if to_caller is None else [_in_caller(c, to_caller) for c in solved[i]]
        best = candidates[0]
        explained = np.flatnonzero(assigned == int(part_ids[i])) if i < len(groups) else np.zeros(0, dtype=int)
        made = final.parts.get(asm.names[number - 1]) if final.ok else None
        inferred = 1.0 if made is None else inferred_share(made.vertices, made.faces, seen,
                                                           INFERRED_REACH * job.spacing * to_units, job.seed)
        parts.append(ReconstructedPart(asm.names[number - 1], labels[i], best.family, best.cd, best.iou,
                                       best.seconds, blocks.get(number, ""), explained, candidates, inferred))
    if job.cut and not job.cancelled():
        job.warnings.append(_deadline_warning(job, [asm.names[asm.order.index(i)] for i in range(len(labels))]))
    cd, iou = written.cd, written.iou
    job.report("assembly", 1.0, f"{len(parts)} parts, cd {cd:.2e}, iou {iou:.3f}")
    warnings = [w if n == 1 else f"{w} ({n} times)" for w, n in Counter(job.warnings).items()]
    return Reconstruction(code, parts, cd, iou, time.perf_counter() - job.start, job.category, warnings, final)


def _deadline_warning(job: _Job, names: list[str]) -> str:
    """What the deadline cut, naming the parts (``names``: the program's part name of each solve index)."""
    boxed = [names[i] for i, how in sorted(job.cut.items()) if how == "box"]
    stopped = [names[i] for i, how in sorted(job.cut.items()) if how == "cut"]
    held = [names[i] for i, how in sorted(job.cut.items()) if how == "primitives"]
    said = [f"the search of {', '.join(held)} was held to the closed-form primitives"] if held else []
    said += [f"the search of {', '.join(stopped)} stopped at its best executed program"] if stopped else []
    said += [f"{', '.join(boxed)} kept their executed oriented box"] if boxed else []
    return f"to keep the deadline of {job.limit:g} s: " + "; ".join(said)


def _boxes(job: _Job, groups: list[np.ndarray]) -> list[list[tuple[Candidate, Scored]]]:
    return executed_boxes([job.work.points[g] for g in groups], job.pool, job.seed)


def _in_caller(candidate: Candidate, to_caller) -> Candidate:
    code = transform_code(candidate.code, to_caller.R, to_caller.T, to_caller.s, digits=DIGITS)
    return Candidate(candidate.family, code, candidate.cd, candidate.iou, candidate.seconds, candidate.source)


def _assign(all_points: np.ndarray, kept: np.ndarray, ids: np.ndarray) -> np.ndarray:
    """The part id of every caller point: that of the nearest kept point."""
    _, near = cKDTree(kept).query(all_points)
    return ids[near]


def _object_figures(final, reference: np.ndarray, seed: int) -> tuple[float, float]:
    """(CD, IoU) of the final run's meshes against the points by the one scorer (bbox-normalised)."""
    if not final.ok or run_mesh(final.parts) is None:
        return float("inf"), 0.0
    figures = score(final.parts, reference, n_points=OBJECT_POINTS, seed=seed)
    return figures.cd, figures.iou
