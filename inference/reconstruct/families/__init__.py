"""Analytic proposers: one module per program family, each turning a part's points into candidate code."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from inference.reconstruct.families import (
    array,
    boolean,
    bridge_loop,
    fill_grid,
    planar_loop,
    revolution,
    translation,
    utensil,
)
from inference.reconstruct.families.base import Proposal
from inference.reconstruct.families.primitive import PRIMITIVE_PROPOSERS
from inference.registry import FAMILIES

Proposer = Callable[[np.ndarray, np.ndarray | None, np.random.Generator], list[Proposal]]

# One function per proposer name of inference.registry (tests/test_registry.py checks both name the same set).
PROPOSERS: dict[str, Proposer] = {
    **PRIMITIVE_PROPOSERS,
    "array": array.propose,
    "boolean": boolean.propose,
    "bridge_loop": bridge_loop.propose,
    "fill_grid": fill_grid.propose,
    "loop": planar_loop.propose,
    "revolution": revolution.propose,
    "translation": translation.propose,
    "utensil": utensil.propose,
}

# Proposers that read whether the points are the whole shape (keyword ``open_ends``), where a sweep's bare end
# or a sheet with no thickness is the shape's own, not where it meets another part.
READS_ENDS = ("bridge_loop", "fill_grid", "translation")

# Families of several proposers a caller may force in fit_part(family=...): 'primitive' stands for every
# primitive proposer, 'translation' for both sweep proposers (free paths and planar loops).
GROUPS: dict[str, tuple[str, ...]] = {f.name: f.proposers for f in FAMILIES if len(f.proposers) > 1}
