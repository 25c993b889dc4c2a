"""Booleans -> a base primitive combined with fitted operands: the base is the robust signed-distance fit that
most points lie on; the points off its surface fall into connected groups, each fitted with a primitive of
its own (a partial surface suffices: a hole's wall, an indent's cap, a merged block's outer faces). A group
outside the base is a UNION; a group inside it is a DIFFERENCE when the points' normals face into the
operand and an INTERSECT when they face out of it. An operand face that no point lies on is outside the
result, so a cut's unseen faces are pushed out past the base (through-holes cut clean)."""

from __future__ import annotations

import copy

import numpy as np
from scipy.spatial import cKDTree

from inference.reconstruct.families.base import Proposal, guarded
from inference.reconstruct.geometry.moment_fits import PrimitiveFit
from inference.reconstruct.geometry.neighbourhoods import linked_sets
from inference.reconstruct.geometry.sdf_fits import KINDS, TOL, best_fits, distance, surface_samples, unit_sdf

FAMILY = "boolean"
MAX_POINTS = 3000
FIT_POINTS = 500
BASES = 2              # base primitives tried by their screening (and the best of the other kinds' full fits)
OFF = 2.5 * TOL        # farther than this from the base's surface, a point belongs to an operand
LINK = 3.0             # points closer than this many point spacings are in one group
BASE_SHARE = 0.45      # a base must have at least this share of the points on its surface ...
SECOND_BASE = 0.8      # ... and the second base this fraction of the first's share
MIN_BASE, MAX_BASE = 1e-3, 2.0  # a base's half-extents lie within these multiples of the part's size
COVER_SAMPLES = 600    # operand surface samples for the coverage test
TIE = 0.03             # operand scores this close count as equal
MAX_SCALE = 4.0        # an operand's half-extent is clipped here (a partial surface leaves it open)
MIN_GROUP = 0.015      # groups smaller than this share of the points are noise ...
MIN_PIECE = 0.005      # ... unless no group is larger and such pieces add up to MIN_GROUP (one operand for all)
EVERY_SHARE = 0.8      # a base with this share of the points on it is also read with one operand for all pieces
MIN_SHARE = 0.3        # an operand must have at least this share of its group on its surface
MAX_OPERANDS = 3
MAX_TRIES = 4          # groups fitted per base, at most (the largest first)
JOINT = 0.8            # one operand for all of a side's groups when this share of their points is on it
RIM = 0.85             # a face's points lie inside this share of its half-size (its rim belongs to the sides)
PUSH = 1.0             # how far an unseen face of a cut moves out (part sizes)
OPERANDS = ("cube", "cylinder", "uv_sphere", "cone")
OPERAND_KINDS = 3      # the best-screened operand kinds fitted in full
PRIMITIVE_FAMILY = {"cube": "box", "cylinder": "cylinder", "uv_sphere": "sphere", "cone": "cone", "torus": "torus"}


def groups(points: np.ndarray, minimum: int, link: float) -> list[np.ndarray]:
    """Index arrays of the connected groups (links shorter than ``link``) with at least ``minimum`` points,
    largest first."""
    if len(points) < minimum:
        return []
    sets = linked_sets(points, link)
    sizes = np.array([len(s) for s in sets])
    return [sets[k] for k in np.argsort(-sizes) if sizes[k] >= minimum]


def push_unseen_faces(op: PrimitiveFit, points: np.ndarray) -> PrimitiveFit:
    """``op`` with every flat face that none of ``points`` lies on moved PUSH outwards (a box's six faces,
    a cylinder's two caps); spheres and cones are returned as they are."""
    axes = {"cube": (0, 1, 2), "cylinder": (2,)}.get(op.kind, ())
    u = (points - op.centre) @ op.frame / op.scale
    centre, scale = op.centre.copy(), op.scale.copy()
    for k in axes:
        for sign in (-1.0, 1.0):
            others = np.delete(u, k, axis=1)
            within = np.hypot(*others.T) < RIM if op.kind == "cylinder" else np.abs(others).max(axis=1) < RIM
            on_face = (np.abs(u[:, k] - sign) * op.scale[k] < 2 * TOL) & within  # the rim is the side's too
            if on_face.sum() < max(3, 0.02 * len(points)):
                centre += sign * op.frame[:, k] * PUSH / 2
                scale[k] += PUSH / 2
    return PrimitiveFit(op.kind, centre, scale, op.frame)


def operation(op: PrimitiveFit, points: np.ndarray, normals: np.ndarray, outside: bool) -> str:
    if outside:
        return "UNION"
    u = (points - op.centre) @ op.frame / op.scale
    _, grad = unit_sdf(op.kind, u)
    facing = np.einsum("ij,ij->i", (grad / op.scale) @ op.frame.T, normals)
    return "INTERSECT" if np.median(facing) > 0 else "DIFFERENCE"


def coverage(op: PrimitiveFit, base: PrimitiveFit, outside: bool, tree: cKDTree, reach: float,
             rng: np.random.Generator) -> float:
    """The share of the operand's surface on the result's side of the base (outside it for a union, inside
    otherwise) that has a point of the part within ``reach``: a wrong kind puts surface where none is."""
    s = surface_samples(op, COVER_SAMPLES, rng)
    d = distance(base, s)
    s = s[d > 0] if outside else s[d < 0]
    if len(s) == 0:
        return 0.0
    near, _ = tree.query(s, distance_upper_bound=reach)
    return float(np.mean(np.isfinite(near)))


def clipped(op: PrimitiveFit) -> PrimitiveFit:
    return PrimitiveFit(op.kind, op.centre, np.minimum(op.scale, MAX_SCALE), op.frame)


Operand = tuple[PrimitiveFit, PrimitiveFit, str]  # as fitted, with unseen cut faces pushed out, operation


def best_operand(idx: np.ndarray, base: PrimitiveFit, p: np.ndarray, n: np.ndarray, outside: bool,
                 tree: cKDTree, spacing: float, rng: np.random.Generator) -> tuple[float, Operand] | None:
    """The operand for the points ``idx`` (off the base on one side) with its share of them on its
    surface: the kind whose share times its surface's coverage by the part's points is highest (near-ties
    to the plainer kind), or None when no kind has MIN_SHARE."""
    sub = idx if len(idx) <= FIT_POINTS else rng.choice(idx, FIT_POINTS, replace=False)
    scored = []
    for fit, share in best_fits(p[sub], OPERANDS, keep=OPERAND_KINDS, normals=n[sub], rng=rng):
        if share < MIN_SHARE:
            continue
        if fit.scale.max() > MAX_SCALE:  # an open-ended stretch: a plainer kind is likelier
            share *= 1 - 2 * TIE
        op = clipped(fit)
        how = operation(op, p[sub], n[sub], outside)
        used = op if how == "UNION" else push_unseen_faces(op, p[sub])
        scored.append((share * coverage(used, base, outside, tree, 2 * spacing, rng), share, (op, used, how)))
    if not scored:
        return None
    top = max(e[0] for e in scored)
    _, share, chosen = min((e for e in scored if e[0] >= top - TIE), key=lambda e: OPERANDS.index(e[2][0].kind))
    return share, chosen


def operands(base: PrimitiveFit, p: np.ndarray, n: np.ndarray, rng: np.random.Generator,
             every_piece: bool = False) -> tuple[list[Operand], bool]:
    """An operand for each group of points off the base's surface, unions first: one operand for all the
    groups on a side when it explains JOINT of them (an intersection's cut corners), else one per group,
    a group's leftover points getting operands of their own. The groups are those of MIN_GROUP, or all the
    pieces of MIN_PIECE when no group is that large or with ``every_piece``; also whether ``every_piece``
    would read some side differently (it has small pieces beside a large group)."""
    d = distance(base, p)
    tree = cKDTree(p)
    spacing = float(np.median(tree.query(p[:: max(1, len(p) // 500)], 2)[0][:, 1]))
    found: list[Operand] = []
    tries, differs = 0, False
    minimum, link = max(8, int(MIN_GROUP * len(p))), LINK * spacing
    for outside in (True, False):
        off = np.flatnonzero(d > OFF) if outside else np.flatnonzero(d < -OFF)
        pieces = [off[g] for g in groups(p[off], max(8, int(MIN_PIECE * len(p))), link)]
        queue = [g for g in pieces if len(g) >= minimum]
        # the small pieces together (a cut's faces split by the base's surface) when no group is large
        every = sum(map(len, pieces)) >= minimum
        differs |= every and bool(queue) and len(pieces) > len(queue)
        shared = pieces if every and (every_piece or not queue) else queue
        if len(shared) > 1:
            joint = best_operand(np.concatenate(shared), base, p, n, outside, tree, spacing, rng)
            if joint is not None and joint[0] >= JOINT:
                found.append(joint[1])
                continue
        while queue and len(found) < MAX_OPERANDS and tries < MAX_TRIES:
            idx = queue.pop(0)
            tries += 1
            best = best_operand(idx, base, p, n, outside, tree, spacing, rng)
            if best is None:
                continue
            found.append(best[1])
            rest = idx[np.abs(distance(best[1][0], p[idx])) > OFF]  # a second operand in the same group
            queue = sorted(queue + [rest[g] for g in groups(p[rest], minimum, link)], key=len, reverse=True)
    return found, differs


def program(base: PrimitiveFit, ops: list[tuple[PrimitiveFit, str]]) -> str:
    lines = [base.call("part")]
    for i, (op, how) in enumerate(ops, 1):
        name = f"part_{'add' if how == 'UNION' else 'cut'}{i}"
        lines += [op.call(name), f"boolean_operation(name1='part', name2='{name}', operation='{how}')"]
    return "\n".join(lines) + "\n"


def propose(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    """For each of the best robust base fits: the base alone (a primitive proposal) and, when points lie
    off it, the base combined with its fitted operands (pushed-out cuts, and as fitted), and with the first
    of several operands alone."""
    return guarded(_fit, points, normals, rng, MAX_POINTS)


def _fit(p: np.ndarray, n: np.ndarray, rng: np.random.Generator) -> list[Proposal]:
    sub = np.arange(len(p)) if len(p) <= FIT_POINTS else rng.choice(len(p), FIT_POINTS, replace=False)
    out = []
    size = float(np.max(np.ptp(p, axis=0)))
    def usable(b: PrimitiveFit) -> bool:  # no degenerate base
        return MIN_BASE * size < b.scale.min() and b.scale.max() < MAX_BASE * size

    bases = [(b, share) for b, share in best_fits(p[sub], KINDS, keep=BASES, normals=n[sub], rng=rng, extra=1,
                                                  usable=usable, round_spheres=True) if usable(b)]
    for base, share in bases:
        if share < max(BASE_SHARE, SECOND_BASE * bases[0][1]):
            continue
        out.append(Proposal(PRIMITIVE_FAMILY[base.kind], base.call("part"), f"robust {base.kind}, {share:.0%} on it"))
        again = copy.deepcopy(rng)  # the same draws for the second reading, the stream going on as before
        found, differs = operands(base, p, n, rng)
        out += _combined(base, found)
        if differs and share >= EVERY_SHARE:  # one operand for all of a side's pieces: the executions decide
            codes = {q.code for q in out}
            every, _ = operands(base, p, n, again, every_piece=True)
            out += [q for q in _combined(base, every)[:1] if q.code not in codes]
    return out


def _combined(base: PrimitiveFit, found: list[Operand]) -> list[Proposal]:
    """The base with its operands (pushed-out cuts, and as fitted), and with the first of several alone."""
    if not found:
        return []
    note = f"{base.kind} " + ", ".join(f"{how.lower()} {op.kind}" for op, _, how in found)
    pushed = program(base, [(op, how) for _, op, how in found])
    out = [Proposal(FAMILY, pushed, note)]
    fitted = program(base, [(op, how) for op, _, how in found])
    if fitted != pushed:
        out.append(Proposal(FAMILY, fitted, note + " (as fitted)"))
    if len(found) > 1:  # the first operand alone: a later one may be a misread of a trim or a seam
        _, op, how = found[0]
        out.append(Proposal(FAMILY, program(base, [(op, how)]), f"{base.kind} {how.lower()} {op.kind} only"))
    return out
