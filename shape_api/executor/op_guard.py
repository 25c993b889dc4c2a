"""Worker-side guard on Blender operators while an untrusted script runs: geometry categories only, no file paths.

Every ``bpy.ops.<category>.<name>(...)`` call ends in the module-level ``_op_call`` of ``bpy/ops.py``; the
guard replaces that function, so it sees operators however the script reached them. Imports Blender.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

import bpy
import bpy.ops

from shape_api.executor.sandbox import SandboxViolation

# Operator categories a geometry script may use (bpy_lib itself calls object.mode_set, mesh.select_all, ...).
ALLOWED_CATEGORIES = frozenset({"object", "mesh", "curve", "curves", "transform", "material", "uv", "view3d",
                                "geometry", "lattice", "armature", "pose", "surface"})
# Operators with one of these properties read or write files (import/export helpers, file browsers).
FILE_PROPERTIES = frozenset({"filepath", "directory", "filename", "files"})

_state = {"active": False}
_verdicts: dict[str, str | None] = {}


def _verdict(idname_py: str) -> str | None:
    if idname_py not in _verdicts:
        category, _, func = idname_py.partition(".")
        why = None
        if category not in ALLOWED_CATEGORIES:
            why = f"operator bpy.ops.{idname_py} is not allowed in untrusted scripts (category {category!r})"
        else:
            rna = bpy.ops._op_get_rna_type(f"{category.upper()}_OT_{func}")
            touched = FILE_PROPERTIES & {p.identifier for p in rna.properties}
            if touched:
                why = f"operator bpy.ops.{idname_py} takes file paths ({', '.join(sorted(touched))}): not allowed"
        _verdicts[idname_py] = why
    return _verdicts[idname_py]


def install() -> None:
    """Wrap ``bpy.ops``' operator entry point once per process."""
    real = bpy.ops._op_call
    if getattr(real, "_meshcoder_guard", False):
        return

    def guarded_call(idname_py: str, *args: object) -> object:
        if _state["active"]:
            why = _verdict(idname_py)
            if why:
                raise SandboxViolation(why)
        return real(idname_py, *args)

    guarded_call._meshcoder_guard = True  # type: ignore[attr-defined]
    bpy.ops._op_call = guarded_call


@contextlib.contextmanager
def untrusted(active: bool = True) -> Iterator[None]:
    """Apply the operator policy (and keep Python drivers off) inside the block when ``active``."""
    if not active:
        yield
        return
    bpy.context.preferences.filepaths.use_scripts_auto_execute = False
    _state["active"] = True
    try:
        yield
    finally:
        _state["active"] = False
