"""What one script run returns: its parts, its output and, on failure, a located error.

Plain picklable dataclasses over numpy arrays; nothing here imports Blender.
"""

from __future__ import annotations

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
