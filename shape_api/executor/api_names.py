"""Which arguments of each bpy_lib function name scene objects (from the API spec), for dependency analysis."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Signature:
    """``order``: leading positional parameters, up to the last name-carrying one (later ones carry no names);
    ``names``: the parameters that carry object names; ``defaults``: name parameters with a default name.
    """

    order: tuple[str, ...]
    names: frozenset[str]
    defaults: dict[str, str] = field(default_factory=dict)


def _sig(*order: str, names: tuple[str, ...] = ("name",), defaults: dict[str, str] | None = None) -> Signature:
    return Signature(tuple(order), frozenset(names), defaults or {})


_PROFILE = ("name", "profile_name")
_ARRAY_NAMES = ("fit_curve", "offset_object", "start_cap", "end_cap")
_ARRAY_ORDER = ("fit_type", "count", "fit_length", "fit_curve", "relative_offset", "constant_offset",
                "offset_object", "merge_threshold", "merge_cap", "start_cap", "end_cap")


def _array_nd(dims: int) -> Signature:
    """array_2d / array_3d: per-axis suffixed parameters after the fit types, then the shared caps."""
    per_axis = ("count", "fit_length", "fit_curve", "relative_offset", "constant_offset", "offset_object",
                "merge_threshold", "merge_cap")
    order = ("name", *(f"fit_type_{k}" for k in range(1, dims + 1)),
             *(f"{p}_{k}" for k in range(1, dims + 1) for p in per_axis), "start_cap", "end_cap")
    names = ("name", "start_cap", "end_cap",
             *(f"{p}_{k}" for k in range(1, dims + 1) for p in ("fit_curve", "offset_object")))
    return _sig(*order, names=names)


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
    "array_2d": _array_nd(2),
    "array_3d": _array_nd(3),
    "array_rotate": _sig("name"),
    "join_obj": _sig("name", "seq_name", names=("name", "seq_name")),
    "transform_object": _sig("name"),
    "rebase_object": _sig("name"),
}

# Functions that never touch the scene (math helpers).
PURE_FUNCTIONS = frozenset({"find_circle", "calculate_angle", "arc2bezier", "get_bezier_points_by_angles"})

# Clears the scene: allowed only in the prelude, before any scene function.
RESET_FUNCTION = "delete_all"
