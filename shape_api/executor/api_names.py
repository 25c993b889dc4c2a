"""Which arguments of each bpy_lib function name scene objects (from the API spec), for dependency analysis."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Signature:
    """``order``: leading positional parameters; ``names``: those (and keyword-only ones) that carry object names.

    ``more_positional``: whether positional arguments beyond ``order`` are known to carry no names.
    """

    order: tuple[str, ...]
    names: frozenset[str]
    more_positional: bool = True
    defaults: dict[str, str] = field(default_factory=dict)


def _sig(*order: str, names: tuple[str, ...] = ("name",), more_positional: bool = True,
         defaults: dict[str, str] | None = None) -> Signature:
    return Signature(tuple(order), frozenset(names), more_positional, defaults or {})


_PROFILE = ("name", "profile_name")
_ARRAY_NAMES = ("fit_curve", "offset_object", "start_cap", "end_cap")
_ARRAY_ORDER = ("fit_type", "count", "fit_length", "fit_curve", "relative_offset", "constant_offset",
                "offset_object", "merge_threshold", "merge_cap", "start_cap", "end_cap")
_SUFFIXED = tuple(f"{n}_{k}" for n in ("fit_curve", "offset_object") for k in (1, 2, 3))

SCENE_FUNCTIONS: dict[str, Signature] = {
    "create_primitive": _sig("name"),
    "create_curve": _sig("name", "profile_name", names=_PROFILE),
    "create_circle": _sig("name", "location", "profile_name", names=_PROFILE),
    "create_polygon": _sig("name", "sides", "location", "profile_name", names=_PROFILE),
    "create_rectangle": _sig("name", "profile_name", names=_PROFILE),
    "create_square": _sig("name", "profile_name", names=_PROFILE),
    "create_oval": _sig("name"),
    "create_quad": _sig("name"),
    "create_arc_by_3Dpoints": _sig("name", "profile_name", names=_PROFILE),
    "create_arc_points": _sig("name"),
    "create_star": _sig("name"),
    "create_spiral": _sig("name", "profile_name", names=_PROFILE),
    "create_wave": _sig("name"),
    "bezier_rotation": _sig("name", "profile_name", names=_PROFILE),
    "star_curve_rotation": _sig("name", "profile_name", names=_PROFILE),
    "create_trapezoid_body": _sig("name", defaults={"name": "trapezoid_body"}),
    "create_fork": _sig("name"),
    "create_spoon": _sig("name"),
    "bridge_edge_loops": _sig("name", "profile_name", names=_PROFILE),
    "fill_grid": _sig("name"),
    "solidify": _sig("name"),
    "bevel": _sig("name"),
    "corrective_smooth": _sig("name"),
    "subsurf": _sig("name"),
    "weld": _sig("name"),
    "curve2meshgrid": _sig("name"),
    "zoom_upper_face": _sig("name"),
    "change_origin": _sig("name"),
    "recalculate_normals": _sig("name"),
    "make_caps": _sig("name"),
    "curve2mesh": _sig("obj", names=("obj",)),
    "boolean_operation": _sig("name1", "name2", names=("name1", "name2")),
    "add_simple_deform_modifier": _sig("name"),
    "add_curve_modifier_to_object": _sig("name", "curve_name", names=("name", "curve_name")),
    "array_1d": _sig("name", *_ARRAY_ORDER, names=("name", *_ARRAY_NAMES)),
    "array": _sig("obj", *_ARRAY_ORDER, names=("obj", *_ARRAY_NAMES)),
    "array_2d": _sig("name", names=("name", *_ARRAY_NAMES, *_SUFFIXED), more_positional=False),
    "array_3d": _sig("name", names=("name", *_ARRAY_NAMES, *_SUFFIXED), more_positional=False),
    "array_rotate": _sig("name"),
    "join_obj": _sig("name", "seq_name", names=("name", "seq_name")),
    "transform_object": _sig("name"),
    "rebase_object": _sig("name"),
}

# Functions that never touch the scene (math helpers).
PURE_FUNCTIONS = frozenset({"find_circle", "calculate_angle", "arc2bezier", "get_bezier_points_by_angles"})

# Clears the scene: allowed only in the prelude, before any scene function.
RESET_FUNCTION = "delete_all"
