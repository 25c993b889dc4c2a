"""Primitive proposers (cube, cylinder, UV sphere, cone, torus) by closed-form fits, and the oriented-box fallback."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from inference.oriented_box import oriented_box_code
from inference.reconstruct.completion import coverage
from inference.reconstruct.families.base import Proposal
from inference.reconstruct.geometry.closed_form import (
    Box,
    Cylinder,
    cylinder_axes,
    faces_on_points,
    fit_box,
    fit_circle,
    fit_cylinder,
    fit_sphere,
    slab_box,
    two_sided,
)
from inference.reconstruct.geometry.frames import axes_with_z, principal_axes, proper
from inference.reconstruct.geometry.rounded_edges import rounded_edges
from inference.reconstruct.literals import decimals, num
from shape_api.transform import canonical_frame
from shape_api.transform.rotations import matrix_to_quat

TORUS_MINOR = 0.25  # Blender's default torus: major radius 1, minor 0.25


def primitive_call(kind: str, centre: np.ndarray, scale: np.ndarray, axes: np.ndarray) -> str:
    """``create_primitive`` of the part: ``axes`` rows are the primitive's local X, Y, Z in the part's frame."""
    quat = matrix_to_quat(proper(axes).T)
    return (f"create_primitive(name='part', primitive_type='{kind}', location={decimals(centre)}, "
            f"scale={decimals(scale)}, rotation={decimals(quat)})")


def box_code(box: Box) -> str:
    return primitive_call("cube", box.centre, box.half, box.axes)


def cylinder_code(cyl: Cylinder) -> str:
    return primitive_call("cylinder", cyl.centre, [cyl.radius, cyl.radius, cyl.half_height], axes_with_z(cyl.axis))


OBB_POINTS = 400  # the hull-face search of the minimum-volume box grows with the points: an even subset does


def obb_axes(points: np.ndarray) -> np.ndarray:
    """Rows of the minimum-volume oriented bounding box (the canonical frame's rotation) of an even subset."""
    step = max(1, len(points) // OBB_POINTS)
    R, _, _ = canonical_frame(points[::step])
    return proper(R)


def fallback_box(points: np.ndarray) -> Proposal:
    """The part's oriented bounding box, the honest answer when no family fits (the evaluation's box baseline)."""
    return Proposal("box", oriented_box_code(points), "oriented bounding box")


def _frames(points: np.ndarray) -> Box:
    """The minimum-volume oriented box of the points, extents from robust percentiles."""
    return fit_box(points, obb_axes(points))


def _along(box: Box, k: int) -> tuple[np.ndarray, np.ndarray]:
    """(axes, half extents) of the box re-ordered so that its k-th axis becomes local Z (right-handed)."""
    i, j = [(1, 2), (2, 0), (0, 1)][k]
    return proper(box.axes[[i, j, k]]), box.half[[i, j, k]]


def propose_box(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    proposals = []
    # a box seen on some faces only (a scan's part) also with its seen faces on their points: a percentile
    # extent sits outside a noisy face by the noise
    seen_some = normals is not None and coverage(normals).partial
    for note, axes in (("min-volume box", obb_axes(points)), ("principal axes", principal_axes(points)[1]),
                       ("world axes", np.eye(3))):
        box = fit_box(points, axes)
        snapped = faces_on_points(box, points, normals) if seen_some else box
        boxes = [(box, note)] + ([(snapped, f"{note}, faces on points")] if snapped is not box else [])
        for code, how in ((box_code(b), how) for b, how in boxes):
            if all(p.code != code for p in proposals):
                proposals.append(Proposal("box", code, how))
    slab = slab_box(points, normals)
    if slab is not None:
        proposals.append(Proposal("box", box_code(slab), "plate between its dense faces"))
    return proposals + bevelled_boxes(points, normals)


BEVEL_SEGMENTS = 4


def bevelled_boxes(points: np.ndarray, normals: np.ndarray | None) -> list[Proposal]:
    """The min-volume box baked with its edges rounded and chamfered (``bevel``), when its points show them."""
    edges = rounded_edges(points, normals, _frames(points))
    if edges is None:
        return []
    cube = box_code(edges.box)[:-1] + ", apply=True)"
    return [Proposal("box", f"{cube}\nbevel(name='part', width={num(width)}, segments={segments})",
                     f"box with {what} edges") for width, segments, what in
            ((edges.radius, BEVEL_SEGMENTS, "rounded"), (edges.chamfer, 1, "chamfered"))]


CYLINDER_KEEP = 2  # circle-fit axis candidates kept, by their closed-form two-sided distance


def propose_cylinder(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    """Round cylinders by circle fits about the likeliest axes (ranked by their distance to the points, the side
    the points never face left out, so an arc seen from one side gives its whole cylinder), and elliptic ones
    inscribed in the oriented box along each of its axes (a primitive's scale need not be uniform across the
    section)."""
    tree = cKDTree(points)
    fits = [fit_cylinder(points, normals, axis) for axis in cylinder_axes(points, normals)]
    seen = coverage(normals) if normals is not None else None
    unseen = seen.unseen if seen is not None and seen.partial else None  # a cylinder's unseen back is not charged
    ranked = sorted(fits, key=lambda c: two_sided(c, points, tree, rng, unseen=unseen))[:CYLINDER_KEEP]
    out = [Proposal("cylinder", cylinder_code(c), "circle fit") for c in ranked]
    box = _frames(points)
    for k in range(3):
        axes, half = _along(box, k)
        out.append(Proposal("cylinder", primitive_call("cylinder", box.centre, half, axes), "inscribed in box"))
    return out


def _extreme_box(points: np.ndarray) -> Box:
    """The minimum-volume oriented box with the points' extreme extents (a round shape's extremes are single
    points: percentiles would cut them)."""
    axes = obb_axes(points)
    local = points @ axes.T
    lo, hi = local.min(axis=0), local.max(axis=0)
    return Box(((lo + hi) / 2) @ axes, axes, np.maximum((hi - lo) / 2, 1e-6))


def propose_sphere(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    sphere = fit_sphere(points)
    box = _extreme_box(points)
    return [Proposal("sphere", primitive_call("uv_sphere", sphere.centre, sphere.half, sphere.axes), "sphere"),
            Proposal("sphere", primitive_call("uv_sphere", box.centre, box.half, box.axes), "ellipsoid in box")]


def propose_cone(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    """Full cones (Blender's: base radius 1 at z=-1, apex at +1) inscribed in the oriented box along each of
    its axes, base at either end."""
    box = _frames(points)
    out = []
    for k in range(3):
        axes, half = _along(box, k)
        for sign in (1.0, -1.0):
            flipped = axes if sign > 0 else proper(np.array([axes[1], axes[0], -axes[2]]))
            size = half if sign > 0 else half[[1, 0, 2]]
            out.append(Proposal("cone", primitive_call("cone", box.centre, size, flipped), "inscribed in box"))
    return out


def propose_torus(points: np.ndarray, normals: np.ndarray | None, rng: np.random.Generator) -> list[Proposal]:
    """A round ring: axis = least-spread direction, a circle fit of the meridian section (radial distance,
    height); and elliptic rings inscribed in the oriented box."""
    axis = principal_axes(points)[1][2]
    centre = points.mean(axis=0)
    t = (points - centre) @ axis
    rho = np.linalg.norm(points - centre - t[:, None] * axis, axis=1)
    (major, height), minor = fit_circle(np.column_stack([rho, t]))
    out = []
    if major > 0 and minor > 0:
        scale = [major, major, minor / TORUS_MINOR]
        out.append(Proposal("torus", primitive_call("torus", centre + height * axis, scale, axes_with_z(axis)),
                            "meridian circle"))
    # a primitive's scale need not be uniform: an elliptic ring (or a flat washer) inscribed in the oriented
    # box, its axis along each of the box's axes (Blender's torus spans 1 + 0.25 across, 0.25 along its axis)
    box = _extreme_box(points)
    for k in range(3):
        axes, half = _along(box, k)
        size = half / np.array([1 + TORUS_MINOR, 1 + TORUS_MINOR, TORUS_MINOR])
        out.append(Proposal("torus", primitive_call("torus", box.centre, size, axes), "elliptic ring in box"))
    return out


PRIMITIVE_PROPOSERS = {
    "box": propose_box,
    "cylinder": propose_cylinder,
    "sphere": propose_sphere,
    "cone": propose_cone,
    "torus": propose_torus,
}
