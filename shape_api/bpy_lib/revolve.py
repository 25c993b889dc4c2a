"""Surfaces of revolution: a profile swept around a unit circle (bezier_rotation) or a star (star_curve_rotation)."""

from __future__ import annotations

import bpy

from ._args import count, positive, vector
from .geometry_math import quaternion
from .sections import circle_knots, star_knots
from .splines import curve_object
from .sweep import finish, profile_object, sweep, thickness_value

__all__ = ["bezier_rotation", "star_curve_rotation"]

# With curve offset 1 Blender lays the profile's X straight out as the distance from a unit path's centre.
REVOLVE_OFFSET = 1.0


def _revolve(func: str, name: str, profile_name: str, knots, location, rotation, thickness, resolution: int,
             offset: float, use_smooth: bool) -> bpy.types.Object:
    thick = thickness_value(func, thickness)
    profile = profile_object(func, profile_name)
    path = curve_object(name, knots, True, resolution)
    path.location = location
    path.rotation_mode = "QUATERNION"
    path.rotation_quaternion = quaternion(func, "rotation", rotation)
    obj, ends = sweep(path, profile, "none", offset=offset)
    finish(func, obj, ends, "VT!", "none", thick)
    if use_smooth:
        obj.data.shade_smooth()
    return obj


def bezier_rotation(name, profile_name, location=[0, 0, 0], rotation=[0, 0, 0, 0], thickness=0.,  # noqa: B006
                    use_smooth=False, resolution=12):
    """Revolve a profile a full turn about local Z: profile X is the radius, profile Y the height.

    ``resolution`` samples per quarter turn; the result is solidified (a coincident double shell at 0).
    """
    loc = vector("bezier_rotation", "location", location, 3)
    return _revolve("bezier_rotation", name, profile_name, circle_knots(1.0), loc, rotation, thickness,
                    count("bezier_rotation", "resolution", resolution, 1), REVOLVE_OFFSET, use_smooth)


def star_curve_rotation(name, profile_name, num_points=16, r_diff=0.1, location=[0, 0, 0],  # noqa: B006
                        rotation=[0, 0, 0, 0], thickness=0.002, use_smooth=False):  # noqa: B006
    """A fluted revolve: the profile swept along a smooth star of ``num_points`` tips (radii 1 and 1+r_diff).

    The curve offset 1.05·(1+r_diff) pulls the profile in by just over the tip radius, so profile X is
    (about) the distance from the axis at the ribs, less r_diff in the grooves. The reference's star
    add-on is unavailable; its exact star shape is an assumption here.
    """
    func = "star_curve_rotation"
    n = count(func, "num_points", num_points, 2)
    diff = positive(func, "r_diff", r_diff, allow_zero=True)
    knots = star_knots(1.0 + diff, 1.0, n, sharp=False)
    return _revolve(func, name, profile_name, knots, vector(func, "location", location, 3), rotation, thickness,
                    12, 1.05 * (1.0 + diff), use_smooth)
