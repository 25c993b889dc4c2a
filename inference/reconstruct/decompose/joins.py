"""Solved parts that a designer would write as one: adjacent pieces of one plank or leg become one box or
cylinder, and congruent parts at even spacing (a rack's pegs) become one array part (``families.array``'s
element and lattice, fitted to their points together).

Every join is verified by execution: the joined program and the members' own programs, run together, are
scored on the members' points; the join is kept where it is shorter and its CD within CD_MARGIN of theirs,
or where its design cost (``fit.design_cost``: log CD plus the literals' price) is lower, its CD at most
JOIN_SLACK times theirs (or under the sampling floor) either way.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from inference.assembly import rename_part
from inference.reconstruct.decompose.chunks import Stop
from inference.reconstruct.families import array
from inference.reconstruct.families.base import Proposal
from inference.reconstruct.families.primitive import box_code, cylinder_code
from inference.reconstruct.fit.design_cost import design_cost, literal_count
from inference.reconstruct.fit.scoring import Mesh, Scored, Scorer, run_together
from inference.reconstruct.geometry.closed_form import Box, best_fit
from inference.reconstruct.geometry.frames import similar_sizes, spreads
from inference.reconstruct.result import Candidate

JOIN_SLACK = 2.0  # a join may at most double the members' CD on their points (the design cost decides below)
CD_MARGIN = 1.25  # a shorter join within this factor of the members' CD is kept whatever the design cost says
CONGRUENT_COUNT = 0.3  # relative difference in point count between congruent parts
CONGRUENT_EXTENT = 0.15  # relative difference of any sorted principal extent
TOUCH = 3.0  # spacings: parts with points this close are adjacent
FAR = 3.0  # spacings from the union's closed-form primitive beyond which a point is unexplained
MERGE_FAR_SHARE = 0.03  # a pair is tried only when its union's best closed form leaves this share unexplained
MAX_PAIRS = 8  # adjacent pairs looked at per round (the most-touching first)
MERGE_ROUNDS = 2
FIT_POINTS = 400  # points of a union its closed-form primitive is fitted to
FIT_SAMPLES = 160  # surface samples of that primitive
FIT_AXES = 2  # cylinder axis candidates
PRIMITIVE_TYPE = re.compile(r"primitive_type='(\w+)'")


@dataclass(frozen=True)
class Join:
    """Parts (indices, ascending) that become one, with the executed program that explains them."""

    members: tuple[int, ...]
    candidate: Candidate
    mesh: Mesh


@dataclass
class _Part:
    members: tuple[int, ...]
    index: np.ndarray
    candidate: Candidate
    mesh: Mesh | None = None


def join_parts(points: np.ndarray, normals: np.ndarray, groups: Sequence[np.ndarray],
               best: Sequence[Candidate], pool, spacing: float, seed: int = 0,
               stop: Stop | None = None) -> list[Join]:
    """The joins of solved parts (``groups``: their point indices; ``best``: their programs); each member is in
    at most one join."""
    parts = [_Part((k,), np.asarray(g), c) for k, (g, c) in enumerate(zip(groups, best, strict=True))]
    rng = np.random.default_rng(seed)
    # arrays first (past the deadline there may be time for one batch only, and a row of boxed pegs is worth
    # the most), then merges, then arrays of what the merges made whole
    parts = _arrays(points, normals, parts, pool, rng, seed, stop)
    merged = _merge_adjacent(points, normals, parts, pool, spacing, rng, seed, stop)
    if len(merged) < len(parts):
        merged = _arrays(points, normals, merged, pool, rng, seed, stop)
    parts = merged
    return [Join(p.members, p.candidate, p.mesh) for p in parts if len(p.members) > 1 and p.mesh is not None]


def _stopped(stop: Stop | None) -> bool:
    return stop is not None and stop.is_set()


def _offer(points: np.ndarray, members: Sequence[_Part], proposals: Sequence[Proposal], pool,
           seed: int) -> tuple[Scorer, list[str], list[Proposal]]:
    """What verifies a join: a scorer of the members' points, and the programs it runs (the members' own
    programs together first, then the proposals)."""
    together = "\n".join(rename_part(p.candidate.code, "member", k)[0] for k, p in enumerate(members))
    return Scorer(points, pool, seed=seed), [together, *(p.code for p in proposals)], list(proposals)


def _verify(pool, offers: Sequence[tuple[Scorer, list[str], list[Proposal]]]
            ) -> list[tuple[Candidate, Mesh, float] | None]:
    """For each offer (all executed in one batch), the proposal whose design cost beats the members' programs
    run together, with its gain in design cost; None where none does within JOIN_SLACK of their CD."""
    runs = run_together(pool, [(scorer, codes) for scorer, codes, _ in offers]) if offers else []
    return [_best(scorer, codes, proposals, scored)
            for (scorer, codes, proposals), scored in zip(offers, runs, strict=True)]


def _best(scorer: Scorer, codes: list[str], proposals: list[Proposal], runs: list[Scored]
          ) -> tuple[Candidate, Mesh, float] | None:
    base = runs[0]
    if base.mesh is None or not np.isfinite(base.cd):
        return None
    floor = scorer.floor
    literals = literal_count(codes[0])
    base_cost = design_cost(base.cd, floor, literals)
    best = None
    for proposal, run in zip(proposals, runs[1:], strict=True):
        if run.mesh is None or not run.cd <= max(JOIN_SLACK * base.cd, floor):
            continue
        shorter = literal_count(proposal.code) < literals
        gain = base_cost - design_cost(run.cd, floor, literal_count(proposal.code))
        if (gain > 0 or (shorter and run.cd <= max(CD_MARGIN * base.cd, floor))) \
                and (best is None or gain > best[2]):
            best = (proposal, run, gain)
    if best is None:
        return None
    proposal, run, gain = best
    candidate = Candidate(proposal.family, proposal.code, run.cd, scorer.iou(run.mesh), run.seconds, "fit")
    return candidate, run.mesh, gain


def _union(parts: Sequence[_Part]) -> np.ndarray:
    return np.sort(np.concatenate([p.index for p in parts]))


def _joined(parts: Sequence[_Part], candidate: Candidate, mesh: Mesh) -> _Part:
    return _Part(tuple(sorted(m for p in parts for m in p.members)), _union(parts), candidate, mesh)


# --- adjacent pieces of one primitive ----------------------------------------------------------------------

def _contacts(points: np.ndarray, parts: Sequence[_Part], spacing: float) -> dict[tuple[int, int], int]:
    """(i, j) -> how many point pairs of parts i < j lie within TOUCH spacings."""
    owner = np.empty(len(points), dtype=int)
    owner.fill(-1)
    for k, p in enumerate(parts):
        owner[p.index] = k
    used = np.flatnonzero(owner >= 0)
    pairs = cKDTree(points[used]).query_pairs(TOUCH * spacing, output_type="ndarray").reshape(-1, 2)
    a, b = owner[used[pairs[:, 0]]], owner[used[pairs[:, 1]]]
    cross = a != b
    keys, counts = np.unique(np.sort(np.column_stack([a[cross], b[cross]]), axis=1), axis=0, return_counts=True)
    return {(int(i), int(j)): int(n) for (i, j), n in zip(keys, counts, strict=True)}


def _one_primitive(points: np.ndarray, normals: np.ndarray, index: np.ndarray, spacing: float,
                   rng: np.random.Generator) -> Proposal | None:
    """The closed-form box or cylinder of the union, when it leaves under MERGE_FAR_SHARE of it unexplained."""
    pick = index if len(index) <= FIT_POINTS else index[np.linspace(0, len(index) - 1, FIT_POINTS).astype(int)]
    _, shape = best_fit(points[pick], normals[pick], rng, FIT_SAMPLES, FIT_AXES, points[index], ellipsoid=False)
    far = np.count_nonzero(np.abs(shape.distance(points[index])) > FAR * spacing)
    if far > MERGE_FAR_SHARE * len(index):
        return None
    if isinstance(shape, Box):
        return Proposal("box", box_code(shape) + "\n", "one box of adjacent parts")
    return Proposal("cylinder", cylinder_code(shape) + "\n", "one cylinder of adjacent parts")


def _merge_adjacent(points: np.ndarray, normals: np.ndarray, parts: list[_Part], pool, spacing: float,
                    rng: np.random.Generator, seed: int, stop: Stop | None) -> list[_Part]:
    """Greedy rounds: the most-touching adjacent pairs whose union one closed-form box or cylinder explains
    are offered it (all of a round's offers executed in one batch); the verified joins with the largest gains
    are taken, each part in one join a round."""
    tried: set[tuple[tuple[int, ...], tuple[int, ...]]] = set()
    for _ in range(MERGE_ROUNDS):
        if _stopped(stop):
            break
        contacts = _contacts(points, parts, spacing)
        pairs, offers = [], []
        fresh = [ij for ij in sorted(contacts, key=lambda ij: (-contacts[ij], ij))
                 if (parts[ij[0]].members, parts[ij[1]].members) not in tried]
        for i, j in fresh[:MAX_PAIRS]:
            if _stopped(stop):
                break
            tried.add((parts[i].members, parts[j].members))
            index = _union([parts[i], parts[j]])
            proposal = _one_primitive(points, normals, index, spacing, rng)
            if proposal is not None:
                pairs.append((i, j))
                offers.append(_offer(points[index], [parts[i], parts[j]], [proposal], pool, seed))
        found = [(f[2], i, j, f[0], f[1]) for (i, j), f in zip(pairs, _verify(pool, offers), strict=True)
                 if f is not None]
        taken: set[int] = set()
        merged = []
        for _, i, j, candidate, mesh in sorted(found, key=lambda g: (-g[0], g[1], g[2])):
            if i not in taken and j not in taken:
                taken |= {i, j}
                merged.append(_joined([parts[i], parts[j]], candidate, mesh))
        if not merged:
            break
        parts = sorted([p for k, p in enumerate(parts) if k not in taken] + merged, key=lambda p: p.members[0])
    return parts


# --- congruent parts in a row or grid ---------------------------------------------------------------------

def congruent_sets(points: np.ndarray, parts: Sequence[np.ndarray]) -> list[list[int]]:
    """Sets (two or more) of parts alike in point count (CONGRUENT_COUNT) and sorted principal extents
    (CONGRUENT_EXTENT) to the set's largest part, largest parts first."""
    counts = np.array([len(p) for p in parts], dtype=float)
    extents = [spreads(points[p]) for p in parts]
    left = sorted(range(len(parts)), key=lambda k: (-counts[k], k))
    out = []
    while left:
        seed_part = left[0]
        near = [k for k in left
                if similar_sizes(counts[seed_part], extents[seed_part], counts[k], extents[k], CONGRUENT_COUNT,
                                 CONGRUENT_EXTENT, 1e-9 * extents[seed_part][0])]
        left = [k for k in left if k not in near]
        if len(near) >= 2:
            out.append(sorted(near))
    return out


def _in_kind(members: Sequence[_Part], proposals: list[Proposal]) -> list[Proposal]:
    """The array proposals whose element is the primitive every member was solved as, when they agree (four
    legs each solved as a box are an array of boxes: a cylinder may explain legs cut with bits of their rails
    by CD, but it is not what they are); all of them otherwise."""
    kinds = {tuple(PRIMITIVE_TYPE.findall(m.candidate.code)) for m in members}
    if len(kinds) != 1 or len(next(iter(kinds))) != 1:
        return proposals
    kind = next(iter(kinds))[0]
    return [p for p in proposals if PRIMITIVE_TYPE.findall(p.code)[:1] == [kind]] or proposals


def _arrays(points: np.ndarray, normals: np.ndarray, parts: list[_Part], pool, rng: np.random.Generator,
            seed: int, stop: Stop | None) -> list[_Part]:
    """Each congruent set whose union the array proposer writes as a line or grid of one element, when the
    array is verified (all sets' offers executed in one batch)."""
    if _stopped(stop):
        return parts
    sets, offers = [], []
    for members in congruent_sets(points, [p.index for p in parts]):
        if _stopped(stop):
            break
        chosen = [parts[k] for k in members]
        index = _union(chosen)
        proposals = array.propose(points[index], normals[index], rng)
        if not any("array_" in p.code for p in proposals):  # members that touch (legs at a hub) are one piece
            members_at = [np.searchsorted(index, part.index) for part in chosen]  # of the union, but a ring
            proposals = array.ring_of(points[index], members_at, rng)
        proposals = _in_kind(chosen, [p for p in proposals if "array_" in p.code])
        if proposals:
            sets.append(members)
            offers.append(_offer(points[index], chosen, proposals, pool, seed))
    out, gone = list(parts), set()
    for members, found in zip(sets, _verify(pool, offers), strict=True):
        if found is not None:
            gone |= set(members)
            out.append(_joined([parts[k] for k in members], found[0], found[1]))
    return sorted([p for k, p in enumerate(out) if k not in gone], key=lambda p: p.members[0])
