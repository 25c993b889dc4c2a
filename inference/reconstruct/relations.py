"""Congruent parts share their sizes: four legs fitted one by one come back with four slightly different radii;
a designer writes one. Parts that are one primitive call of the same kind, whose sorted sizes agree within
SIZE_TOLERANCE, get the group's mean size (each written in its own axis order). The change is kept for a group
only when every changed part still explains its points: its CD stays under CD_SLACK times its own, or under the
part's sampling floor.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from inference.reconstruct.fit.scoring import Scorer
from shape_api.program import CallSite, call_sites, format_number, replace_literal

SIZE_TOLERANCE = 0.08  # largest relative difference of any sorted size to the group's mean
CD_SLACK = 1.25
DIGITS = 6


def share_sizes(codes: Sequence[str], points: Sequence[np.ndarray], pool, seed: int = 0) -> list[str]:
    """``codes`` with congruent primitives' sizes made equal where every changed part still fits its points."""
    out = list(codes)
    for group in _congruent(codes):
        sizes = np.array([np.sort(_scale(codes[i]))[::-1] for i in group])
        mean = sizes.mean(axis=0)
        changed = [_with_size(codes[i], mean) for i in group]
        if all(_fits(codes[i], new, points[i], pool, seed) for i, new in zip(group, changed, strict=True)):
            for i, new in zip(group, changed, strict=True):
                out[i] = new
    return out


def _primitive(code: str) -> CallSite | None:
    """The ``create_primitive`` call when it is the part's only creator and carries a 3-number scale."""
    sites = call_sites(code)
    creators = [s for s in sites if s.func.startswith("create_")]
    if len(creators) != 1 or creators[0].func != "create_primitive":
        return None
    if sum(1 for lit in creators[0].literals if lit.arg == "scale") != 3:
        return None
    return creators[0]


def _kind(code: str) -> str | None:
    site = _primitive(code)
    if site is None:
        return None
    text = code[site.start:site.end]
    for kind in ("cube", "cylinder", "uv_sphere", "ico_sphere", "cone", "torus"):
        if f"'{kind}'" in text or f'"{kind}"' in text:
            return kind
    return None


def _scale(code: str) -> np.ndarray:
    site = _primitive(code)
    return np.array([abs(lit.value) for lit in site.literals if lit.arg == "scale"], dtype=np.float64)


def _congruent(codes: Sequence[str]) -> list[list[int]]:
    """Groups (two or more) of same-kind primitives whose sorted sizes all lie within SIZE_TOLERANCE of the mean."""
    by_kind: dict[str, list[int]] = {}
    for i, code in enumerate(codes):
        kind = _kind(code)
        if kind is not None and np.all(_scale(code) > 0):
            by_kind.setdefault(kind, []).append(i)
    groups = []
    for members in by_kind.values():
        left = sorted(members, key=lambda i: -float(np.prod(_scale(codes[i]))))
        while len(left) >= 2:
            seed_size = np.sort(_scale(codes[left[0]]))[::-1]
            near = [i for i in left
                    if np.all(np.abs(np.sort(_scale(codes[i]))[::-1] / seed_size - 1.0) <= SIZE_TOLERANCE)]
            left = [i for i in left if i not in near]
            if len(near) < 2:
                continue
            mean = np.mean([np.sort(_scale(codes[i]))[::-1] for i in near], axis=0)
            if all(np.all(np.abs(np.sort(_scale(codes[i]))[::-1] / mean - 1.0) <= SIZE_TOLERANCE) for i in near):
                groups.append(near)
    return groups


def _with_size(code: str, sorted_size: np.ndarray) -> str:
    """``code`` with its scale set to ``sorted_size`` (largest first), each value on the axis its own rank held."""
    site = _primitive(code)
    scale = [lit for lit in site.literals if lit.arg == "scale"]
    rank = np.argsort(-np.array([abs(lit.value) for lit in scale]), kind="stable")
    values = np.empty(3)
    values[rank] = sorted_size
    for lit, value in sorted(zip(scale, values, strict=True), key=lambda p: -p[0].start):
        code = replace_literal(code, lit, format_number(float(value), DIGITS, "significant"))
    return code


def _fits(old: str, new: str, points: np.ndarray, pool, seed: int) -> bool:
    scorer = Scorer(points, pool, seed=seed)
    before, after = scorer.run([old, new])
    return np.isfinite(after.cd) and after.cd <= max(CD_SLACK * before.cd, scorer.floor)
