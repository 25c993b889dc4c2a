"""Per-function rewrite rules of transform_code (one entry of RULES per shape-API function).

A rule sets the call's changed arguments (``call.set``), records the frame map of what the call creates or
modifies (see :mod:`shape_api.transform.rewriter`), or falls back to ``keep_and_place``/``unwrap`` where the
function's parameters cannot express the transformed shape. Semantics follow the spec
(``../shared/specs/meshcoder_api.md`` beside the repository) and the bpy_lib implementation.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from shape_api.api import CREATORS

from .context import Context, Statement
from .rotations import IDENTITY, Similarity, quat_to_matrix
from .source import BoundCall, TransformError

Rule = Callable[[BoundCall, Context], None]
RULES: dict[str, Rule] = {}

# Calls that sweep a profile curve (their ``profile_name`` is read in the profile's data coordinates).
PROFILE_CONSUMERS = ("create_curve", "create_circle", "create_polygon", "create_rectangle", "create_square",
                     "create_arc_by_3Dpoints", "create_spiral", "bezier_rotation", "star_curve_rotation")


def rule(*names: str) -> Callable[[Rule], Rule]:
    def register(fn: Rule) -> Rule:
        for n in names:
            RULES[n] = fn
        return fn
    return register


def names_of(value: Any) -> list[str]:
    return [value] if isinstance(value, str) else list(value)


def scaled(call: BoundCall, ctx: Context, *params: str, factor: float | None = None) -> None:
    """Multiply the given (truthy, numeric) arguments by ``factor`` (default: the similarity's scale)."""
    k = ctx.sim.s if factor is None else factor
    for p in params:
        v = call.get(p)
        if v is not None and not isinstance(v, bool) and v != 0:
            call.set(p, (np.asarray(v, dtype=float) * k).tolist() if isinstance(v, list) else float(v) * k)


# How far (at most) Blender's unit Bezier circle, as bezier_rotation samples it, strays from the unit circle, with
# the offset-1 pull of the profile along its normals (tests/test_transform.py measures it): scaling a revolve's
# profile instead of the whole revolve moves its surface by at most |1 - s| times this.
BEZIER_CIRCLE_DEVIATION = 1.5e-3


def round_profile(call: BoundCall, name: str) -> bool:
    """Whether the profile-less curve ``name`` made by ``call`` is a circle about its data origin: a sweep of it is
    the same surface however the sweep rolls the profile about its path (up to the tessellation's phase)."""
    if call.func != "create_circle" or call.get("profile_name") is not None or call.get("bend_angle"):
        return False
    names = names_of(call.get("name"))
    i, count = names.index(name), len(names)
    center = per_entry(call.get("center"), count, nested=False)[i]
    scale = per_entry(call.get("scale"), count, nested=True)[i] or [1.0, 1.0, 1.0]
    rotation = per_entry(call.get("rotation"), count, nested=True)[i]
    # 'POINT' bakes the rotation into the data: only a turn about Z keeps the circle in the profile plane
    flat = center != "POINT" or not rotation or abs(abs(quat_to_matrix(rotation)[2, 2]) - 1.0) < 1e-12
    return flat and abs(float(scale[0])) == abs(float(scale[1]))


def revolve_error(sim: Similarity) -> float:
    """How far a revolve's surface moves when its profile is scaled instead of the revolve (see above)."""
    return abs(1.0 - sim.s) * BEZIER_CIRCLE_DEVIATION


def sweep_rewrites(call: BoundCall, sim: Similarity, round_sweep: bool = False, tolerance: float = 0.0) -> bool:
    """Whether a sweep's parameters can express it transformed (else it is kept and placed). ``round_sweep``: its
    profile is a circle about its origin (see :func:`round_profile`); ``tolerance``: how far an approximate rewrite
    may move the surface."""
    return kept_sweep(call, sim, round_sweep, tolerance) is None


def kept_sweep(call: BoundCall, sim: Similarity, round_sweep: bool = False, tolerance: float = 0.0) -> str | None:
    """Why a sweep's parameters cannot express it transformed (a comment for the kept call), None when they can."""
    if call.func in ("create_curve", "create_arc_by_3Dpoints"):
        # The path is world-space data: Blender's minimum-twist roll follows world Z, not the path's turn (which
        # a round profile does not show). With the origin left at the world origin, the normal fix-up (N) of an
        # open sheet also depends on where that origin is, which a translation changes.
        origin_moves = call.func == "create_curve" and call.get("center") == "POINT" and not call.get("volumn_origin")
        if not (sim.rotation_free or round_sweep):
            return "Blender rolls this sweep's profile by world Z, so its points cannot take the turn"
        if origin_moves and not sim.identity and np.any(sim.T):
            return "this open sheet's normals are set about the world origin, so its points cannot take the move"
        return None
    if call.func == "create_circle":
        return "a bent circle sweep's path cannot take the transform" if call.get("bend_angle") else None
    if call.func == "bezier_rotation":
        # The profile rides on a fixed unit Bezier circle (curve offset 1), whose sides are not exactly
        # radial: the revolve turns with the similarity but does not scale with it, up to revolve_error.
        if abs(sim.s - 1.0) < 1e-12 or revolve_error(sim) <= tolerance:
            return None
        return "the revolve's unit path circle does not scale with its profile"
    if call.func == "star_curve_rotation":
        return "the fluted revolve's star path does not scale or move with its profile"
    return None


def _kept(call: BoundCall, ctx: Context) -> str | None:
    """Why the sweep being rewritten must be kept and placed (None: its arguments take the transform)."""
    return kept_sweep(call, ctx.sim, ctx.index in ctx.round_at, ctx.tolerance)


def round_sweeps(statements: list[Statement]) -> set[int]:
    """The statements sweeping a round profile (see :func:`round_profile`)."""
    creator: dict[str, int] = {}
    found = set()
    for index, st in enumerate(statements):
        call = st.call
        if call is None:
            continue
        profile = call.get("profile_name") if call.func in PROFILE_CONSUMERS else None
        if isinstance(profile, str) and profile in creator:
            made = statements[creator[profile]].call
            if made is not None and round_profile(made, profile):
                found.add(index)
        for n in names_of(call.args.get("name", [])) if call.func in CREATORS else []:
            if isinstance(n, str):
                creator[n] = index
    return found


def profile_roles(statements: list[Statement], sim: Similarity, round_at: set[int],
                  tolerance: float = 0.0) -> dict[tuple[int, str], bool]:
    """(creating statement, curve name) -> whether the sweep that uses the curve as profile is rewritten
    (``round_at``: the statements sweeping a round profile)."""
    creator: dict[str, int] = {}
    roles: dict[tuple[int, str], bool] = {}
    for index, st in enumerate(statements):
        call = st.call
        if call is None:
            continue
        profile = call.get("profile_name") if call.func in PROFILE_CONSUMERS else None
        if isinstance(profile, str):
            if profile not in creator:
                raise TransformError(f"line {call.line}: profile {profile!r} is not created before this call")
            key = (creator[profile], profile)
            decision = sweep_rewrites(call, sim, index in round_at, tolerance)
            if roles.get(key, decision) != decision:
                raise TransformError(f"line {call.line}: profile {profile!r} is shared by sweeps that need "
                                     "different rewrites")
            roles[key] = decision
        for n in names_of(call.args.get("name", [])) if call.func in CREATORS else []:
            if isinstance(n, str):
                creator[n] = index
    return roles


def scale_frame(s: float) -> np.ndarray:
    """Frame map of an object whose data was scaled by ``s`` about its origin."""
    return np.diag([s, s, s, 1.0])


def per_entry(value: Any, count: int, nested: bool) -> list[Any]:
    """A batchable option as one value per entry (given once for all, or per entry)."""
    if nested:
        if isinstance(value, list) and value and isinstance(value[0], list):
            return list(value)
        return [value] * count
    return list(value) if isinstance(value, list) else [value] * count


def set_rotation(call: BoundCall, ctx: Context, param: str, sim: Similarity, mode: str = "QUATERNION",
                 default: Any = None) -> None:
    value = call.get(param)
    if value is not None and isinstance(value, list) and len(value) == 0:
        value = None
    if value is None and default is not None:
        value = default
    if value is None and sim.rotation_free:
        return
    call.set(param, sim.rotation(value, mode))


def set_location(call: BoundCall, param: str, sim: Similarity) -> None:
    value = call.get(param)
    if value is None or (isinstance(value, list) and len(value) == 0):
        value = [0.0, 0.0, 0.0]
    call.set(param, sim.point(value))


# --- primitives --------------------------------------------------------------------------------------------

@rule("create_primitive")
def _primitive(call: BoundCall, ctx: Context) -> None:
    sim = ctx.sim
    set_location(call, "location", sim)
    scale = call.get("scale")
    call.set("scale", (np.asarray(scale if scale else [1.0, 1.0, 1.0], dtype=float) * sim.s).tolist())
    set_rotation(call, ctx, "rotation", sim, call.get("rotation_mode"))
    ctx.set_frame(call.get("name"), sim.matrix if call.get("apply") else IDENTITY)


@rule("create_trapezoid_body")
def _trapezoid(call: BoundCall, ctx: Context) -> None:
    sim = ctx.sim
    scaled(call, ctx, "size")
    set_location(call, "location", sim)
    set_rotation(call, ctx, "rotation", sim, call.get("rotation_mode"))
    ctx.set_frame(call.get("name"), sim.matrix if call.get("apply") else scale_frame(sim.s))


@rule("create_fork", "create_spoon")
def _utensil(call: BoundCall, ctx: Context) -> None:
    sim = ctx.sim
    set_location(call, "location", sim)
    set_rotation(call, ctx, "rotation", sim, default=[0.0, 0.0, 0.0, 0.0])
    call.set("scale", (np.asarray(call.get("scale"), dtype=float) * sim.s).tolist())
    ctx.set_frame(call.get("name"), sim.matrix)  # everything is baked into world-space data


# --- profile-less curves -----------------------------------------------------------------------------------

def curve_frame(sim: Similarity, center: str) -> np.ndarray:
    """Frame map of a curve whose data went through ``sim``: 'MEDIAN' re-centres the origin (linear part)."""
    return sim.matrix if center == "POINT" else sim.linear.matrix


def rewrite_curve_data(call: BoundCall, ctx: Context) -> None:
    """Move the control points of profile-less curves (one or a batch) and record their frames."""
    name = call.get("name")
    names = names_of(name)
    batch = not isinstance(name, str)
    point_lists = call.get("control_points") if batch else [call.get("control_points")]
    centers = per_entry(call.get("center"), len(names), nested=False)
    new_lists = []
    for n, pts, center in zip(names, point_lists, centers, strict=True):
        sim = ctx.curve_sim(n)
        new_lists.append(pts if sim is None else sim.points(pts))
        ctx.set_frame(n, IDENTITY if sim is None else curve_frame(sim, center))
    call.set("control_points", new_lists if batch else new_lists[0])


def rewrite_path_sweep(call: BoundCall, ctx: Context, lengths: tuple[str, ...], moved_origin: bool) -> None:
    """A profile swept along control points: move the points and scale the lengths, or keep it and place it."""
    name = call.get("name")
    why = _kept(call, ctx)
    if why is not None:
        ctx.keep_and_place(call, [name], why)
        return
    call.set("control_points", ctx.sim.points(call.get("control_points")))
    scaled(call, ctx, *lengths)
    ctx.set_frame(name, ctx.sim.linear.matrix if moved_origin else ctx.sim.matrix)


@rule("create_curve")
def _curve(call: BoundCall, ctx: Context) -> None:
    if call.get("profile_name") is not None:
        moved_origin = call.get("center") != "POINT" or call.get("volumn_origin")
        rewrite_path_sweep(call, ctx, ("thickness", "bevel_width"), moved_origin)
        return
    rewrite_curve_data(call, ctx)


@rule("create_quad")
def _quad(call: BoundCall, ctx: Context) -> None:
    rewrite_curve_data(call, ctx)


@rule("create_arc_by_3Dpoints")
def _arc3(call: BoundCall, ctx: Context) -> None:
    name = call.get("name")
    if call.get("profile_name") is not None:
        rewrite_path_sweep(call, ctx, ("thickness",), moved_origin=True)
        return
    sim = ctx.curve_sim(name)
    if sim is not None:
        call.set("control_points", sim.points(call.get("control_points")))
    ctx.set_frame(name, IDENTITY if sim is None else curve_frame(sim, call.get("center")))


def _swept_section(call: BoundCall, ctx: Context, lengths: tuple[str, ...]) -> None:
    """A circle/polygon/rectangle path at location/rotation with a profile swept round it."""
    set_location(call, "location", ctx.sim)
    set_rotation(call, ctx, "rotation", ctx.sim)
    scaled(call, ctx, "thickness", *lengths)
    ctx.set_frame(call.get("name"), ctx.sim.linear.matrix)  # origin at the volume centre / location, rotation baked


@rule("create_circle", "create_polygon")
def _round_section(call: BoundCall, ctx: Context) -> None:
    if call.get("profile_name") is not None:
        why = _kept(call, ctx)
        if why is not None:
            ctx.keep_and_place(call, [call.get("name")], why)
            return
        _swept_section(call, ctx, ("radius",))
        return
    names = names_of(call.get("name"))
    count = len(names)
    batch = not isinstance(call.get("name"), str)
    radius = per_entry(call.get("radius"), count, nested=False)
    location = per_entry(call.get("location"), count, nested=True)
    rotation = per_entry(call.get("rotation"), count, nested=True)
    scale = per_entry(call.get("scale"), count, nested=True)
    point_center = call.get("center") == "POINT"
    placed = []
    for i, n in enumerate(names):
        role = ctx.profile_scaled(n)
        if role is None and point_center:
            placed.append(n)  # 'POINT' bakes the rotation and ignores the location: place the object instead
        elif role is None:
            location[i] = ctx.sim.point(location[i])
            rotation[i] = ctx.sim.quaternion(rotation[i])
            scale[i] = (np.asarray(scale[i], dtype=float) * ctx.sim.s).tolist()
        elif role:
            radius[i] = float(radius[i]) * ctx.sim.s
        ctx.set_frame(n, scale_frame(ctx.sim.s) if role else IDENTITY)
    unpack = (lambda v: v) if batch else (lambda v: v[0])
    for param, values, original in (("radius", radius, per_entry(call.get("radius"), count, False)),
                                    ("location", location, per_entry(call.get("location"), count, True)),
                                    ("rotation", rotation, per_entry(call.get("rotation"), count, True)),
                                    ("scale", scale, per_entry(call.get("scale"), count, True))):
        if values != original:
            call.set(param, unpack(values))
    ctx.place(placed, ctx.sim, why="a 'POINT' circle bakes its turn and ignores its location")


@rule("create_rectangle", "create_square")
def _rectangle(call: BoundCall, ctx: Context) -> None:
    lengths = ("width", "length", "bevel_width") if call.func == "create_rectangle" else ("length",)
    if call.get("profile_name") is not None:
        _swept_section(call, ctx, lengths)
        return
    name = call.get("name")
    role = ctx.profile_scaled(name)
    if role is False:
        ctx.set_frame(name, IDENTITY)
        return
    scaled(call, ctx, *lengths)
    if role is None:
        # Data scaled by s about the origin, the object carries the rotation and location.
        set_location(call, "location", ctx.sim)
        set_rotation(call, ctx, "rotation", ctx.sim)
    ctx.set_frame(name, scale_frame(ctx.sim.s))


def _profile_or_place(call: BoundCall, ctx: Context, lengths: tuple[str, ...]) -> None:
    """Curves whose parameters scale but cannot move or turn: as a profile scale them, as a path place them."""
    name = call.get("name")
    role = ctx.profile_scaled(name)
    if role is None:
        ctx.keep_and_place(call, [name], f"{call.func}() as a path has no location or turn to take the transform")
    elif role and lengths:
        scaled(call, ctx, *lengths)
        ctx.set_frame(name, scale_frame(ctx.sim.s))
    elif role:
        # No scalable parameter: the sweep reads profile data times the profile object's X/Y scale.
        ctx.place([name], Similarity(np.eye(3), np.zeros(3), ctx.sim.s),
                  why="a wave's span, frequency and phase are coupled, so no argument scales it")
        ctx.set_frame(name, IDENTITY)
    else:
        ctx.set_frame(name, IDENTITY)


@rule("create_oval")
def _oval(call: BoundCall, ctx: Context) -> None:
    _profile_or_place(call, ctx, ("a", "b"))


@rule("create_star")
def _star(call: BoundCall, ctx: Context) -> None:
    _profile_or_place(call, ctx, ("outer_radius", "inner_radius"))


@rule("create_wave")
def _wave(call: BoundCall, ctx: Context) -> None:
    # Its span, frequency and phase are coupled (u runs over 1 + length), so no parameter scales it.
    _profile_or_place(call, ctx, ())


@rule("create_arc_points")
def _arc_points(call: BoundCall, ctx: Context) -> None:
    name = call.get("name")
    sim = ctx.curve_sim(name)
    if sim is not None:
        # Data = location + Euler(rotation)·turn_z(rotation_rad)·arc(radius), all baked at the world origin.
        scaled(call, ctx, "radius", factor=sim.s)
        set_location(call, "location", sim)
        call.set("rotation", sim.euler_pi(call.get("rotation")))
    ctx.set_frame(name, IDENTITY if sim is None else sim.matrix)


@rule("create_spiral")
def _spiral(call: BoundCall, ctx: Context) -> None:
    name = call.get("name")
    if call.get("profile_name") is not None:
        sim: Similarity | None = ctx.sim
        scaled(call, ctx, "thickness")
    else:
        sim = ctx.curve_sim(name)
    if sim is None:
        ctx.set_frame(name, IDENTITY)
        return
    set_location(call, "location", sim)
    set_rotation(call, ctx, "rotation", sim, default=[0.0, 0.0, 0.0, 0.0])
    scaled(call, ctx, "radius", "dif_z", factor=sim.s)
    # Rotation and location are set after centring and baked: the data sits at the world origin.
    ctx.set_frame(name, sim.matrix)


@rule("bezier_rotation")
def _revolve(call: BoundCall, ctx: Context) -> None:
    why = _kept(call, ctx)
    if why is not None:
        ctx.keep_and_place(call, [call.get("name")], why)
        return
    set_location(call, "location", ctx.sim)
    set_rotation(call, ctx, "rotation", ctx.sim, default=[0.0, 0.0, 0.0, 0.0])
    scaled(call, ctx, "thickness")
    ctx.set_frame(call.get("name"), ctx.sim.linear.matrix)


@rule("star_curve_rotation")
def _star_revolve(call: BoundCall, ctx: Context) -> None:
    ctx.keep_and_place(call, [call.get("name")], _kept(call, ctx) or "")


# --- multi-object builders ---------------------------------------------------------------------------------

@rule("bridge_edge_loops")
def _bridge(call: BoundCall, ctx: Context) -> None:
    name, loops = call.get("name"), call.get("profile_name")
    jobs = [(name, loops)] if isinstance(name, str) else list(zip(name, loops, strict=True))
    frames = {n: ctx.frame(job[0], call) for n, job in jobs}
    loops = list(dict.fromkeys(loop for _, job in jobs for loop in job))
    for loop in loops:
        ctx.frame(loop, call)
    caps = per_entry(call.get("fill_caps"), len(jobs), nested=False)
    if any(np.any(frame[:3, 3]) for frame in frames.values()) and not all(c == "both" for c in caps):
        # The surface is built (and an open one's normals fixed) about the first loop's origin; when that origin
        # does not follow the similarity (a curve left at the world origin) bridge in the original frame. A
        # closed surface (caps at both ends) faces outward wherever its origin is.
        ctx.unwrap(call, loops, [n for n, _ in jobs], "an open bridge's normals are set about a loop left at the "
                                                      "world origin")
        return
    ctx.delete(loops)
    for n, frame in frames.items():
        ctx.set_frame(n, frame)  # the surface is built in its first loop's frame


@rule("join_obj")
def _join(call: BoundCall, ctx: Context) -> None:
    seq = names_of(call.get("seq_name"))
    frame = ctx.frame(seq[-1], call)
    for n in seq:
        ctx.frame(n, call)
    scaled(call, ctx, "weld_threshold", factor=ctx.local_scale(seq[-1], call))
    ctx.delete(seq)
    ctx.set_frame(call.get("name"), frame)


@rule("boolean_operation")
def _boolean(call: BoundCall, ctx: Context) -> None:
    ctx.frame(call.get("name1"), call)
    ctx.frame(call.get("name2"), call)
    ctx.delete(call.get("name2"))


# --- modifiers ---------------------------------------------------------------------------------------------

@rule("solidify")
def _solidify(call: BoundCall, ctx: Context) -> None:
    scaled(call, ctx, "thickness")
    if not call.given("thickness") and ctx.sim.s != 1:
        call.set("thickness", 0.01 * ctx.sim.s)
    for n in names_of(call.get("name")):
        ctx.set_frame(n, ctx.solidified(n, call))


@rule("fill_grid")
def _fill_grid(call: BoundCall, ctx: Context) -> None:
    name = call.get("name")
    ctx.frame(name, call)
    if call.get("thickness"):
        scaled(call, ctx, "thickness")
        ctx.set_frame(name, ctx.solidified(name, call))


@rule("curve2meshgrid")
def _curve2meshgrid(call: BoundCall, ctx: Context) -> None:
    name = call.get("name")
    ctx.set_frame(name, ctx.solidified(name, call))
    scaled(call, ctx, "thickness")
    scaled(call, ctx, "bevel_width", factor=ctx.local_scale(name, call))


def _local_lengths(call: BoundCall, ctx: Context, param: str, default: float | None = None) -> None:
    """A local-unit length applied to one or several objects; split scales fall back to unwrapping."""
    names = names_of(call.get("name") if "name" in call.args else call.get("obj"))
    factors = {round(ctx.local_scale(n, call), 12) for n in names}
    if len(factors) > 1:
        ctx.unwrap(call, names, names, f"{call.func}() applies one length to objects of different scales")
        return
    factor = factors.pop()
    if call.given(param) or default is None:
        scaled(call, ctx, param, factor=factor)
    elif factor != 1:
        call.set(param, default * factor)


@rule("bevel")
def _bevel(call: BoundCall, ctx: Context) -> None:
    _local_lengths(call, ctx, "width")


@rule("weld")
def _weld(call: BoundCall, ctx: Context) -> None:
    _local_lengths(call, ctx, "merge_threshold", 1e-3)


@rule("curve2mesh")
def _curve2mesh(call: BoundCall, ctx: Context) -> None:
    _local_lengths(call, ctx, "merge_threshold", 1e-4)


@rule("corrective_smooth", "subsurf", "recalculate_normals", "make_caps")
def _shape_only(call: BoundCall, ctx: Context) -> None:
    """Similarity-invariant operations: nothing to rewrite, but the objects must exist."""
    for n in names_of(call.get("name")):
        ctx.frame(n, call)


@rule("zoom_upper_face")
def _zoom(call: BoundCall, ctx: Context) -> None:
    # Faces are picked by their local z > 0 and scaled about their mean: only the original local frame works.
    ctx.rebase_to_identity(call.get("name"), call, "zoom_upper_face() picks faces by their local z")


@rule("change_origin")
def _change_origin(call: BoundCall, ctx: Context) -> None:
    name = call.get("name")
    frame = ctx.frame(name, call).copy()
    set_location(call, "location", ctx.sim)
    frame[:3, 3] = 0.0  # the origins now correspond
    ctx.set_frame(name, frame)


# --- deforms -----------------------------------------------------------------------------------------------

def _frame_args(call: BoundCall, ctx: Context) -> None:
    """Deform frames are world-space: origin through the similarity, rotation turned by R (each list entry)."""
    origin, rotation = call.get("origin"), call.get("rotation")
    if isinstance(origin, list) and origin and isinstance(origin[0], list):
        call.set("origin", [ctx.sim.point(o) for o in origin])
    else:
        call.set("origin", ctx.sim.point(origin))
    if isinstance(rotation, list) and rotation and isinstance(rotation[0], list):
        call.set("rotation", [ctx.sim.quaternion(r) for r in rotation])
    else:
        call.set("rotation", ctx.sim.quaternion(rotation))


@rule("add_simple_deform_modifier")
def _simple_deform(call: BoundCall, ctx: Context) -> None:
    name = call.get("name")
    ctx.frame(name, call)
    if call.get("mode") in ("BEND", "TWIST") or ctx.sim.s == 1:
        _frame_args(call, ctx)
    else:
        # TAPER/STRETCH factors act on raw coordinates in the frame, so they do not scale along.
        ctx.unwrap(call, [name], [name], "taper and stretch factors act on raw coordinates")


@rule("add_curve_modifier_to_object")
def _curve_deform(call: BoundCall, ctx: Context) -> None:
    ctx.frame(call.get("name"), call)
    ctx.frame(call.get("curve_name"), call)
    _frame_args(call, ctx)
    ctx.delete(call.get("curve_name"))


# --- arrays ------------------------------------------------------------------------------------------------

def _with_helpers(name: str, helpers: list[str]) -> list[str]:
    """The arrayed object and the other objects (caps, offset objects, fit curves) a call relates it to."""
    return [name, *(h for h in dict.fromkeys(helpers) if h != name)]


_ARRAY_AXES = {"array": [""], "array_1d": [""], "array_2d": ["_1", "_2"], "array_3d": ["_1", "_2", "_3"]}


@rule("array", "array_1d", "array_2d", "array_3d")
def _array(call: BoundCall, ctx: Context) -> None:
    name = call.get("obj" if call.func == "array" else "name")
    ctx.frame(name, call)
    axes = _ARRAY_AXES[call.func]
    helpers = [call.get(p) for p in ("start_cap", "end_cap") if call.get(p) is not None]
    helpers += [call.get(f"{k}{x}") for x in axes for k in ("offset_object", "fit_curve")
                if call.get(f"{k}{x}") is not None]
    relative = any(call.get(f"relative_offset{x}") is not None for x in axes)
    if helpers or (relative and not ctx.local_rotation_free(name, call)):
        # Caps, offset objects and curve lengths relate several objects' frames; relative offsets follow the
        # local box, which a turned frame changes: run the array in the original frame.
        objects = _with_helpers(name, helpers)
        ctx.unwrap(call, objects, objects, "the array relates several objects' frames or its local box")
        return
    g = ctx.frame(name, call)[:3, :3]
    c = ctx.local_scale(name, call)
    for x in axes:
        offset = call.get(f"constant_offset{x}")
        if offset is not None:
            call.set(f"constant_offset{x}", (g @ np.asarray(offset, dtype=float)).tolist())
        scaled(call, ctx, f"fit_length{x}", f"merge_threshold{x}", factor=c)


@rule("array_rotate")
def _array_rotate(call: BoundCall, ctx: Context) -> None:
    name = call.get("name")
    ctx.frame(name, call)
    caps = [call.get(p) for p in ("start_cap", "end_cap") if call.get(p) is not None]
    if caps:
        objects = _with_helpers(name, caps)
        ctx.unwrap(call, objects, objects, "the caps' frames relate to the array's")
        return
    # The step is conjugated by the similarity: origin moves, axis turns, the shift along it scales.
    call.set("rotation_origin", ctx.sim.point(call.get("rotation_origin")))
    set_rotation(call, ctx, "rotation_axis", ctx.sim, call.get("rotation_mode"))
    scaled(call, ctx, "z_offset")
    scaled(call, ctx, "merge_threshold", factor=ctx.local_scale(name, call))


# --- scene -------------------------------------------------------------------------------------------------

@rule("delete_all")
def _delete_all(call: BoundCall, ctx: Context) -> None:
    ctx.frames.clear()


@rule("delete_obj")
def _delete_obj(call: BoundCall, ctx: Context) -> None:
    sub = call.get("sub_name")
    ctx.delete([n for n in ctx.frames if isinstance(sub, str) and sub in n])


@rule("get_faces")
def _get_faces(call: BoundCall, ctx: Context) -> None:
    return None


@rule("transform_object", "rebase_object")
def _placement(call: BoundCall, ctx: Context) -> None:
    names = names_of(call.get("name"))
    for n in names:
        ctx.frame(n, call)
    if call.get("matrix") is not None:
        given = Similarity.from_matrix(np.asarray(call.get("matrix"), dtype=float).reshape(4, 4))
    else:
        rot = call.get("rotation")
        given = Similarity(np.eye(3) if rot is None else quat_to_matrix(rot), call.get("location") or [0, 0, 0],
                           1.0 if call.get("scale") is None else call.get("scale"))
    if call.func == "transform_object":
        new = ctx.sim.conjugate(given)  # a world-space motion
    else:
        if len({ctx.frame(n, call).tobytes() for n in names}) > 1:
            raise TransformError(f"line {call.line}: rebase_object() on objects with different frames; "
                                 "rebase them one per call")
        new = Similarity.from_matrix(ctx.frame(names[0], call)).conjugate(given)  # a local-frame change
    if call.get("matrix") is not None:
        call.set("matrix", new.matrix.reshape(-1).tolist())
    else:
        for key, value in new.placement().items():
            call.set(key, value)
