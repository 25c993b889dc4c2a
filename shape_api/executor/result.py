"""What one script run returns: its parts, its output and, on failure, a located error.

Plain picklable dataclasses over numpy arrays; nothing here imports Blender.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

ERROR_KINDS = ("syntax", "script", "security", "timeout", "memory", "crash")


@dataclass
class Part:
    """One MESH object: world-space vertices (V,3) float32 and triangles (F,3) int32."""

    vertices: np.ndarray
    faces: np.ndarray

    def __post_init__(self) -> None:
        self.vertices = np.ascontiguousarray(self.vertices, dtype=np.float32).reshape(-1, 3)
        self.faces = np.ascontiguousarray(self.faces, dtype=np.int32).reshape(-1, 3)


def canonical_faces(faces: np.ndarray, rank: np.ndarray | None = None) -> np.ndarray:
    """Triangles in a canonical order: each rotated to start at its smallest index (winding kept), rows sorted.
    With ``rank`` (one per vertex) triangles are rotated and sorted by their vertices' ranks instead.

    Blender may list the same triangles in a different order from run to run (seen with UV spheres after other
    scripts ran in the worker); area sampling picks triangles by position, so sampling uses this order.
    """
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    key = f if rank is None else np.asarray(rank)[f]
    rows, cols = np.arange(len(f))[:, None], (np.argmin(key, axis=1)[:, None] + np.arange(3)) % 3
    rolled, rolled_key = f[rows, cols], key[rows, cols]
    return rolled[np.lexsort(rolled_key.T[::-1])]


def canonical_mesh(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The same mesh listed in one order whatever order it came in: vertices sorted by position (x, then y,
    then z), triangles as ``canonical_faces`` of them, ranked by position so that vertices at one position
    (listed in any order) rank alike.

    Blender's exact boolean lists the same vertices and triangles in a different order from one worker process
    to the next; with triangles alone in order, the sampled points still followed the vertex order.
    """
    v = np.asarray(vertices, dtype=np.float32).reshape(-1, 3)
    order = np.lexsort(v.T[::-1])
    ordered = v[order]
    new_index = np.empty(len(v), dtype=np.int64)
    new_index[order] = np.arange(len(v))
    first_of_run = np.ones(len(v), dtype=bool)
    first_of_run[1:] = np.any(ordered[1:] != ordered[:-1], axis=1)
    rank = np.maximum.accumulate(np.where(first_of_run, np.arange(len(v)), 0))
    f = new_index[np.asarray(faces, dtype=np.int64).reshape(-1, 3)]
    return ordered, canonical_faces(f, rank)


def merge_parts(parts: Mapping[str, Part], names: Sequence[str] | None = None,
                canonical: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """The meshes of ``names`` (default: all, in order) as one float32 vertex / int32 triangle pair; with
    ``canonical`` each part's mesh in ``canonical_mesh`` order (so the same surface always samples the same
    points). Parts keep their order, so each part's triangles stay one block."""
    verts, faces, base = [], [], 0
    for name in parts if names is None else names:
        part = parts[name]
        v = np.asarray(part.vertices, dtype=np.float32).reshape(-1, 3)
        f = np.asarray(part.faces, dtype=np.int64).reshape(-1, 3)
        if canonical:
            v, f = canonical_mesh(v, f)
        verts.append(v)
        faces.append(f + base)
        base += len(v)
    if not verts:
        return np.zeros((0, 3), np.float32), np.zeros((0, 3), np.int32)
    return np.concatenate(verts), np.concatenate(faces).astype(np.int32)


@dataclass
class ScriptError:
    """Why a run failed: ``kind`` is one of ERROR_KINDS, ``line`` a 1-based line of the user's script or None."""

    kind: str
    type: str
    message: str
    line: int | None = None

    def __post_init__(self) -> None:
        if self.kind not in ERROR_KINDS:
            raise ValueError(f"ScriptError: kind must be one of {ERROR_KINDS}, got {self.kind!r}")

    def __str__(self) -> str:
        where = f"line {self.line}: " if self.line is not None else ""
        return f"{where}{self.type}: {self.message} [{self.kind}]"


@dataclass
class Result:
    """Outcome of ``Executor.run``; ``mode`` says whether it was a "full" or an "incremental" run."""

    ok: bool
    parts: dict[str, Part] = field(default_factory=dict)
    error: ScriptError | None = None
    stdout: str = ""
    stderr: str = ""
    seconds: float = 0.0
    mode: str = "full"
    statements_run: int = 0
