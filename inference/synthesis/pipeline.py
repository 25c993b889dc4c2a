"""Draw, execute, normalise, order and sample: the steps that turn (family or category, seed) into a sample.

Every step is deterministic in the seed. A draw that fails (script error, missing or degenerate part, out of
bounds) is redrawn with the next attempt number, so a seed always yields the same sample. Execution goes through
a *runner*: any callable mapping a list of scripts to a list of executor results (``ExecutorPool.map`` or a
loop over one ``Executor``), which lets a whole batch run in parallel between the pure-Python steps.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from inference.part_order import part_order
from inference.synthesis import meshes
from inference.synthesis.codegen import IDENTITY, PartCalls, Placement, part_names, render_script
from shape_api.executor.result import merge_parts

RunScripts = Callable[[Sequence[str]], list]  # runs a batch of scripts: one executor Result per script
KINDS = ("part", "object")
MAX_ATTEMPTS = 8
# Parts: longest bbox edge drawn in [1, 2] and kept inside [-1, 1]^3 with room for the rounding of the code.
PART_EDGE = (1.0, 1.96)
PART_BOUND = 0.99
BOUND_TOLERANCE = 2e-3
# Objects: centred, longest side 1 (about +-0.5), like the published scripts.
OBJECT_SIDE = 1.0
ORDER_POINTS = 1024


class SynthesisError(RuntimeError):
    """No valid sample for a (kind, name, seed) after all attempts; the message says why the last one failed."""


@dataclass
class Sample:
    kind: str
    name: str
    seed: int
    code: str
    part_names: list[str]
    points: np.ndarray
    normals: np.ndarray
    part_ids: np.ndarray  # (N,) index into part_names of the part each point was sampled on
    vertices: np.ndarray
    faces: np.ndarray


@dataclass
class _Draft:
    kind: str
    name: str
    seed: int
    attempt: int
    rng: np.random.Generator
    parts: list[PartCalls]
    object_name: str | None
    sim: Placement = IDENTITY
    code: str = ""


def generators(kind: str) -> dict[str, Callable]:
    """The registry of part families (kind 'part') or object categories (kind 'object')."""
    if kind == "part":
        from inference.synthesis.parts import FAMILIES
        return FAMILIES
    if kind == "object":
        from inference.synthesis.objects import CATEGORIES
        return CATEGORIES
    raise ValueError(f"synthesis: kind must be one of {KINDS}, got {kind!r}")


def draft(kind: str, name: str, seed: int, attempt: int = 0) -> _Draft:
    """The generator's draw for this seed and attempt, in its own (un-normalised) frame."""
    table = generators(kind)
    if name not in table:
        raise ValueError(f"synthesis: unknown {'family' if kind == 'part' else 'category'} {name!r}; "
                         f"choose from {', '.join(sorted(table))}")
    rng = np.random.default_rng([int(seed), int(attempt)])
    out = table[name](rng)
    if kind == "part":
        return _Draft(kind, name, seed, attempt, rng, [out], None)
    object_name, parts = out
    return _Draft(kind, name, seed, attempt, rng, list(parts), object_name)


def _place_part(d: _Draft, lo: np.ndarray, hi: np.ndarray) -> Placement:
    """The paper's part normalisation: longest edge uniform in PART_EDGE, position uniform inside the cube."""
    s = d.rng.uniform(*PART_EDGE) / float(np.max(hi - lo))
    half = s * (hi - lo) / 2
    centre = np.array([d.rng.uniform(-PART_BOUND + h, PART_BOUND - h) for h in half])
    return Placement(s, tuple(float(v) for v in centre - s * (lo + hi) / 2))


def _place_object(lo: np.ndarray, hi: np.ndarray) -> Placement:
    s = OBJECT_SIDE / float(np.max(hi - lo))
    # The offset rounded to 0.1 mm of the unit object: a centred axis is written 0.0, not float noise (1e-07).
    return Placement(s, tuple(round(float(v), 4) + 0.0 for v in -s * (lo + hi) / 2))


def _ordered(d: _Draft, parts: dict) -> dict:
    """Objects: the parts renumbered in the paper's order and the code rendered again, the order measured on the
    meshes the normalised code built (the rounding of its numbers can flip near ties, so measuring the drawn
    meshes would store an order the code does not reproduce); returns those meshes under their new names."""
    from inference.pointcloud import sample_surface

    clouds = [sample_surface(parts[p.name(i)].vertices, parts[p.name(i)].faces, ORDER_POINTS, seed=d.seed,
                             normals=False)[0] for i, p in enumerate(d.parts, 1)]
    order = part_order(clouds)
    renamed = {d.parts[k].name(j): parts[d.parts[k].name(k + 1)] for j, k in enumerate(order, 1)}
    d.parts = [d.parts[k] for k in order]
    d.code = render_script(d.parts, d.sim, d.object_name)
    return renamed


def _normalise(d: _Draft, result) -> None:
    names = part_names(d.parts)
    verts, _ = merge_parts(result.parts, names, canonical=True)
    lo, hi = meshes.bbox(verts)
    d.sim = _place_part(d, lo, hi) if d.kind == "part" else _place_object(lo, hi)
    d.code = render_script(d.parts, d.sim, d.object_name)


def _bounds_problem(d: _Draft, verts: np.ndarray) -> str | None:
    lo, hi = meshes.bbox(verts)
    limit = 1.0 if d.kind == "part" else OBJECT_SIDE / 2 + 0.01
    if np.any(lo < -limit - BOUND_TOLERANCE) or np.any(hi > limit + BOUND_TOLERANCE):
        return f"normalised bbox {lo.round(4).tolist()}..{hi.round(4).tolist()} leaves [-{limit}, {limit}]^3"
    return None


def _failure(result) -> str | None:
    if not result.ok:
        err = result.error
        return f"{err.kind} error {err.type}: {err.message} (line {err.line})"
    return None


def synthesize(kind: str, jobs: Sequence[tuple[str, int]], runner: RunScripts, n_points: int = 16384,
               max_attempts: int = MAX_ATTEMPTS) -> list[Sample | SynthesisError]:
    """One sample (or the error of its last attempt) per ``(name, seed)`` job, in job order."""
    from inference.pointcloud import sample_surface_faces

    out: list[Sample | SynthesisError | None] = [None] * len(jobs)
    attempts = {i: 0 for i in range(len(jobs))}
    reasons: dict[int, str] = {}
    while attempts:
        drafts = {i: draft(kind, jobs[i][0], jobs[i][1], a) for i, a in attempts.items()}
        first = runner([render_script(d.parts, IDENTITY, d.object_name) for d in drafts.values()])
        placed = {}
        for (i, d), res in zip(drafts.items(), first, strict=True):
            why = _failure(res) or meshes.problem(res.parts, part_names(d.parts))
            if why is None:
                _normalise(d, res)
                placed[i] = d
            else:
                reasons[i] = why
        final = runner([d.code for d in placed.values()]) if placed else []
        for (i, d), res in zip(placed.items(), final, strict=True):
            why = _failure(res) or meshes.problem(res.parts, part_names(d.parts))
            if why is None:
                built = _ordered(d, res.parts) if kind == "object" else res.parts
                names = part_names(d.parts)
                verts, faces = merge_parts(built, names, canonical=True)
                why = _bounds_problem(d, verts)
            if why is None:
                pts, nrm, tri = sample_surface_faces(verts, faces, n_points, seed=d.seed)
                out[i] = Sample(kind, d.name, d.seed, d.code, names, np.asarray(pts, np.float32),
                                np.asarray(nrm, np.float32), meshes.face_parts(built, names)[tri], verts, faces)
                del attempts[i]
            else:
                reasons[i] = why
        for i in list(attempts):  # the jobs still without a sample: redraw, or give up
            attempts[i] += 1
            if attempts[i] >= max_attempts:
                name, seed = jobs[i]
                out[i] = SynthesisError(f"{kind} {name!r} seed {seed}: no valid sample in {max_attempts} "
                                        f"attempts; last: {reasons.get(i)}")
                del attempts[i]
    return out  # type: ignore[return-value]


def executor_runner(executor) -> RunScripts:
    """A runner over one ``shape_api.executor.Executor`` (scripts run one after another)."""
    return lambda scripts: [executor.run(s) for s in scripts]


Synth = Callable[[str, Sequence[tuple[str, int]], int], list]


def local_synth(runner: RunScripts) -> Synth:
    """``synthesize`` bound to a runner: the form the dataset writer takes (the Ray path provides another)."""
    return lambda kind, jobs, n_points: synthesize(kind, jobs, runner, n_points)
