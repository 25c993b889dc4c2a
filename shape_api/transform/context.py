"""What a rewrite rule sees: the statement being rewritten, and the Context with the similarity, every object's
local frame map and the emitters for helper calls (see :mod:`shape_api.transform.rewriter`)."""

from __future__ import annotations

import ast
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from .rotations import IDENTITY, Similarity
from .source import BoundCall, TransformError, format_statement


@dataclass
class Statement:
    node: ast.stmt
    call: BoundCall | None
    before: list[str] = field(default_factory=list)
    after: list[str] = field(default_factory=list)


class Context:
    """What a rule sees: the similarity, the frame map of every object, and emitters for helper calls."""

    def __init__(self, sim: Similarity, digits: int, profile_roles: dict[tuple[int, str], bool],
                 round_at: set[int] | None = None, tolerance: float = 0.0) -> None:
        self.sim = sim
        self.digits = digits
        self.frames: dict[str, np.ndarray] = {}
        self.profile_roles = profile_roles
        self.round_at = round_at or set()  # statements sweeping a round profile
        self.tolerance = tolerance  # how far an approximate rewrite may move a surface
        self.index = 0  # statement being rewritten
        self.statement: Statement | None = None

    # --- objects ---------------------------------------------------------------------------------------
    def frame(self, name: str, call: BoundCall) -> np.ndarray:
        if not isinstance(name, str):
            raise TransformError(f"line {call.line}: {call.func}() needs an object name here, got {name!r}")
        if name not in self.frames:
            raise TransformError(f"line {call.line}: {call.func}() uses object {name!r}, which the script has "
                                 "not created at that point")
        return self.frames[name]

    def local_scale(self, name: str, call: BoundCall) -> float:
        """How much local-unit lengths of ``name`` grow in the transformed script."""
        return float(np.cbrt(np.linalg.det(self.frame(name, call)[:3, :3])))

    def local_rotation_free(self, name: str, call: BoundCall) -> bool:
        g = self.frame(name, call)[:3, :3]
        return bool(np.allclose(g / np.cbrt(np.linalg.det(g)), np.eye(3), atol=1e-12))

    def set_frame(self, names: str | Iterable[str], frame: np.ndarray) -> None:
        for n in [names] if isinstance(names, str) else names:
            self.frames[n] = frame

    def delete(self, names: str | Iterable[str]) -> None:
        for n in [names] if isinstance(names, str) else names:
            self.frames.pop(n, None)

    def profile_scaled(self, name: str) -> bool | None:
        """For a curve created by the current statement: True if a rewritten sweep uses it as its profile
        (scale it by s), False if a kept sweep does (leave it), None if it is not a profile (a path)."""
        return self.profile_roles.get((self.index, name))

    def curve_sim(self, name: str) -> Similarity | None:
        """The map a profile-less curve's data must go through (None: leave the call as it is)."""
        role = self.profile_scaled(name)
        if role is None:
            return self.sim
        return Similarity(np.eye(3), np.zeros(3), self.sim.s) if role else None

    def solidified(self, name: str, call: BoundCall) -> np.ndarray:
        """Frame map after solidify baked rotation and scale: M when data sat at the world origin, else M's
        linear part (the origins correspond)."""
        g = self.frame(name, call)
        return g if np.linalg.norm(g[:3, 3]) > 1e-12 else self.sim.linear.matrix

    # --- emitters --------------------------------------------------------------------------------------
    def emit(self, where: str, func: str, *args: object, **kwargs: object) -> None:
        assert self.statement is not None
        getattr(self.statement, where).append(format_statement(func, self.digits, *args, **kwargs))

    def explain(self, where: str, why: str) -> None:
        """A comment saying why the next emitted call places an object instead of rewriting its arguments."""
        assert self.statement is not None
        if why:
            getattr(self.statement, where).append(f"# placed, not rewritten: {why}")

    def place(self, names: Sequence[str], sim: Similarity, where: str = "after", why: str = "") -> None:
        if names and not sim.identity:
            self.explain(where, why)
            self.emit(where, "transform_object", _one_or_list(names), **sim.placement())

    def keep_and_place(self, call: BoundCall, names: Sequence[str], why: str = "") -> None:
        """Fallback for a creating call: run it unchanged, then move what it made by the similarity."""
        call.changes.clear()
        self.place(names, self.sim, why=why)
        self.set_frame(names, IDENTITY)

    def rebase_to_identity(self, name: str, call: BoundCall, why: str = "") -> None:
        """Emit a rebase so that ``name``'s local data equals the original script's again (frame map I)."""
        g = self.frame(name, call)
        if not np.allclose(g, IDENTITY, atol=1e-12):
            self.explain("before", why)
            self.emit("before", "rebase_object", name, **Similarity.from_matrix(g).placement())
            self.frames[name] = IDENTITY

    def unwrap(self, call: BoundCall, inputs: Sequence[str], outputs: Sequence[str], why: str = "") -> None:
        """Fallback for an operation: bring its inputs back to the original frame, run the call unchanged,
        and move the results by the similarity again."""
        call.changes.clear()
        self.explain("before", why)
        for n in inputs:
            self.rebase_to_identity(n, call)
        self.place(inputs, self.sim.inverse(), where="before")
        self.delete(inputs)
        self.place(outputs, self.sim)
        self.set_frame(outputs, IDENTITY)


def _one_or_list(names: Sequence[str]) -> str | list[str]:
    return names[0] if len(names) == 1 else list(names)
