"""Building blocks for object generators: labelled parts made of the part families' calls, in a Y-up frame
(x = width, y = height, z = depth, front towards +z), in any unit: objects are normalised after execution."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from inference.synthesis.codegen import L, N, P, PartCalls, call
from inference.synthesis.parts.primitive import primitive_call
from inference.synthesis.sampling import align, upright

IDENTITY_Q = [1.0, 0.0, 0.0, 0.0]
Y = np.array([0.0, 1.0, 0.0])


def box(label: str, centre: Sequence[float], size: Sequence[float], bevel: float = 0.0,
        apply: bool = False, rotation: Sequence[float] = IDENTITY_Q) -> PartCalls:
    """A box of full extents ``size`` (axis-aligned unless turned by the quaternion ``rotation``); ``bevel`` is
    a fraction of the unit cube (local units)."""
    calls = [primitive_call("cube", centre, np.asarray(size, dtype=float) / 2, rotation, apply=apply)]
    if bevel > 0:
        calls.append(call("bevel", name=N(), width=round(float(bevel), 3), segments=4))
    return PartCalls(label, calls)


def cylinder(label: str, centre: Sequence[float], radius: float, height: float,
             axis: Sequence[float] = Y, kind: str = "cylinder", apply: bool = False) -> PartCalls:
    """A cylinder (or cone: base towards -axis) of ``radius`` and ``height`` along ``axis``."""
    q = upright() if np.allclose(np.asarray(axis) / np.linalg.norm(axis), Y) else align([0, 0, 1], axis)
    return PartCalls(label, [primitive_call(kind, centre, [radius, radius, height / 2], q, apply=apply)])


def oval_cylinder(label: str, centre: Sequence[float], rx: float, rz: float, height: float,
                  kind: str = "cylinder", apply: bool = False) -> PartCalls:
    """An upright cylinder (or cone) with an elliptical section: half-widths ``rx`` along X and ``rz`` along Z."""
    return PartCalls(label, [primitive_call(kind, centre, [rx, rz, height / 2], upright(), apply=apply)])


def sphere(label: str, centre: Sequence[float], radii: Sequence[float]) -> PartCalls:
    return PartCalls(label, [primitive_call("uv_sphere", centre, radii, upright())])


def section(kind: str, radius: float, name: N, sides: int = 6) -> list:
    """A profile: 'circle' of ``radius``, 'square' of side 2*radius, or regular 'polygon' with ``sides``."""
    if kind == "circle":
        return [call("create_circle", name=name, radius=L(radius), center="MEDIAN")]
    if kind == "square":
        return [call("create_rectangle", name=name, width=L(2 * radius), length=L(2 * radius))]
    if kind == "polygon":
        return [call("create_polygon", name=name, sides=int(sides), radius=L(radius))]
    raise ValueError(f"section(): unknown kind {kind!r}; choose from circle, square, polygon")


def rod(label: str, points: Sequence[Sequence[float]], radius: float, section_kind: str = "circle",
        radii: Sequence[float] | None = None, smooth: bool = False, sides: int = 6) -> PartCalls:
    """A capped tube of a section swept through ``points`` (corners, or AUTO-smooth when ``smooth``)."""
    pts = np.asarray(points, dtype=float)
    helper = N(section_kind)
    codes = [0 if smooth else 1] * (2 * len(pts))
    args = dict(name=N(), profile_name=helper, control_points=P(pts))
    if radii is not None:
        args["points_radius"] = [round(float(r), 3) for r in radii]
    args.update(handle_type=codes, thickness=0.0, fill_caps="both")
    return PartCalls(label, section(section_kind, radius, helper, sides) + [call("create_curve", **args)])


def arc_rod(label: str, p1: Sequence[float], p2: Sequence[float], p3: Sequence[float], radius: float) -> PartCalls:
    """A round tube along the circular arc through three points (handles, hoops)."""
    helper = N("circle")
    return PartCalls(label, [call("create_circle", name=helper, radius=L(radius), center="MEDIAN"),
                        call("create_arc_by_3Dpoints", name=N(), profile_name=helper,
                             control_points=P(np.array([p1, p2, p3], dtype=float)), thickness=0.0,
                             fill_caps="both")])


def revolve(label: str, base: Sequence[float], outline: np.ndarray, handles: Sequence[int],
            thickness: float, axis: Sequence[float] = Y) -> PartCalls:
    """A surface of revolution about ``axis`` (default the vertical) through ``base``: outline X = radius,
    Y = distance along the axis."""
    helper = N("curve")
    q = upright() if np.allclose(np.asarray(axis) / np.linalg.norm(axis), Y) else align([0, 0, 1], axis)
    return PartCalls(label, [call("create_curve", name=helper, control_points=L(np.asarray(outline, dtype=float)),
                             handle_type=[int(h) for h in handles]),
                        call("bezier_rotation", name=N(), profile_name=helper, location=P(base),
                             rotation=q.tolist(), thickness=L(thickness))])


def ring(label: str, centre: Sequence[float], radius: float, tube: float, axis: Sequence[float] = Y) -> PartCalls:
    """A closed round hoop (a circle path swept by a circle) of ``radius`` about ``axis``."""
    helper = N("circle")
    return PartCalls(label, [call("create_circle", name=helper, radius=L(tube), center="MEDIAN"),
                        call("create_circle", name=N(), profile_name=helper, radius=L(radius), location=P(centre),
                             rotation=align([0, 0, 1], axis).tolist(), thickness=0.0, fill_caps="none")])


def panel(label: str, outline: np.ndarray, thickness: float, smooth: bool = True) -> PartCalls:
    """A flat panel grid-filled inside a closed world-space outline, then given ``thickness``."""
    pts = np.asarray(outline, dtype=float)
    return PartCalls(label, [call("create_curve", name=N(), control_points=P(pts),
                             handle_type=[0 if smooth else 1] * (2 * len(pts)), closed=True),
                        call("fill_grid", name=N(), thickness=L(thickness))])


def rounded_outline(centre: Sequence[float], width: float, depth: float, roundness: float, knots: int = 8,
                    plane: str = "xz") -> np.ndarray:
    """Knots of a superellipse-like outline (``roundness`` 0 = diamond-ish, 1 = rectangle-ish) in a plane."""
    angles = (np.arange(knots) + 0.5) * 2 * np.pi / knots
    c, s = np.cos(angles), np.sin(angles)
    e = 2.0 / (1.0 + 3.0 * roundness)
    u = width / 2 * np.sign(c) * np.abs(c) ** e
    v = depth / 2 * np.sign(s) * np.abs(s) ** e
    zero = np.zeros_like(u)
    local = {"xz": (u, zero, v), "xy": (u, v, zero), "yz": (zero, u, v)}[plane]
    return np.stack(local, axis=1) + np.asarray(centre, dtype=float)


def array_line(part: PartCalls, count: int, offset: Sequence[float]) -> PartCalls:
    """``part`` (whose last object is the element, baked) repeated ``count`` times by a world ``offset``."""
    part.calls.append(call("array_1d", name=N(), fit_type="FIXED_COUNT", count=int(count),
                           constant_offset=L(np.asarray(offset, dtype=float))))
    return part


def array_grid(part: PartCalls, counts: Sequence[int], offsets: Sequence[Sequence[float]]) -> PartCalls:
    """``part`` (whose last object is the element, baked) repeated on a ``counts[0]`` x ``counts[1]`` grid by
    two world offsets (button pads, vent slots, muntin grids)."""
    part.calls.append(call("array_2d", name=N(), fit_type_1="FIXED_COUNT", fit_type_2="FIXED_COUNT",
                           count_1=int(counts[0]), count_2=int(counts[1]),
                           constant_offset_1=L(np.asarray(offsets[0], dtype=float)),
                           constant_offset_2=L(np.asarray(offsets[1], dtype=float))))
    return part


def array_radial(part: PartCalls, count: int, origin: Sequence[float]) -> PartCalls:
    """``part`` repeated ``count`` times in equal turns about the vertical through ``origin`` (arms, spokes)."""
    part.calls.append(call("array_rotate", name=N(), count=int(count), rotation_angle=round(2.0 / count, 4),
                           rotation_origin=P(np.asarray(origin, dtype=float)), rotation_axis=[-0.5, 0.0, 0.0]))
    return part


def cut(part: PartCalls, cutter: PartCalls, operation: str = "DIFFERENCE") -> PartCalls:
    """``part`` combined with ``cutter``'s object (renamed to a helper) by a boolean ``operation``."""
    helper = N(f"{cutter.label}")
    calls = [_rename(c, helper) for c in cutter.calls]
    part.calls += calls + [call("boolean_operation", name1=N(), name2=helper, operation=operation)]
    return part


def _rename(c, helper: N):
    return type(c)(c.func, {k: (helper if isinstance(v, N) and v.base is None else v) for k, v in c.args.items()})


def lying(location: Sequence[float], scale: float) -> dict:
    """Placement arguments of a cutlery sheet (``create_spoon`` / ``create_fork``: length along local X, height
    along local Z) lying flat, length along X and height up Y, its bounding box centred on ``location``."""
    return dict(location=P(location), rotation=[round(float(v), 4) for v in align([0, 0, 1], Y)],
                scale=L([scale] * 3))


def dim(rng: np.random.Generator, lo: float, hi: float, step: float = 0.01) -> float:
    """A size drawn uniformly in [lo, hi] and rounded to ``step`` (centimetres by default), as a designer would."""
    return round(round(float(rng.uniform(lo, hi)) / step) * step, 4)
