"""Boolean combination of two named meshes (Blender's Boolean modifier, applied)."""

from __future__ import annotations

import bpy

from ._args import choice, fail
from ._ops import delete_helpers, mesh_object
from ._scene import add_modifier, recalc_normals

__all__ = ["boolean_operation"]

OPERATIONS = ("UNION", "DIFFERENCE", "INTERSECT")
SOLVERS = ("EXACT", "FAST")


def boolean_operation(name1: str, name2: str, operation: str = "UNION", flip_normals: bool = False,
                      solver_mode: str = "EXACT") -> bpy.types.Object:
    """Combine ``name2`` (in world space) into ``name1`` by UNION, DIFFERENCE or INTERSECT; ``name2`` is deleted.

    Normals are recalculated afterwards, outward (inward with ``flip_normals``).
    """
    operation = choice("boolean_operation", "operation", operation, OPERATIONS)
    solver = choice("boolean_operation", "solver_mode", solver_mode, SOLVERS)
    target = mesh_object("boolean_operation", name1, "name1")
    operand = mesh_object("boolean_operation", name2, "name2")
    if operand == target:
        raise fail("boolean_operation", "name2", name2, "an object other than name1")
    add_modifier(target, "BOOLEAN", object=operand, operation=operation, solver=solver)
    delete_helpers([operand])
    recalc_normals(target, inside=bool(flip_normals))
    return target
