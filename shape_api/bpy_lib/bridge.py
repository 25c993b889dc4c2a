"""Surfaces between edge loops (Blender's Bridge Edge Loops) and n-gon caps on open ends."""

from __future__ import annotations

from collections.abc import Sequence

import bmesh
import bpy
import numpy as np
from mathutils import Matrix

from ._args import count, number
from ._ops import curve_polylines, delete_helpers, fill_boundaries, mesh_object, object_of, world_matrix
from ._scene import edit_bmesh, evaluated_mesh, get_object, new_object, recalc_normals
from .sweep import _boundary_loops

__all__ = ["bridge_edge_loops", "make_caps"]

INTERPOLATIONS = ("LINEAR", "PATH", "SURFACE")
PROFILE_SHAPES = ("SMOOTH", "SPHERE", "ROOT", "INVERSE_SQUARE", "SHARP", "LINEAR")
FILL_CAPS = ("none", "start", "end", "both")
DEFAULT_CUTS = 32  # number_cuts=None


def bridge_edge_loops(name: str | Sequence[str], profile_name: Sequence, number_cuts: int | Sequence | None = None,
                      smoothness: float | Sequence = 0.0, profile_shape_factor: float | Sequence = 0.0,
                      twist: int | Sequence = 0, interpolation: str | Sequence = "PATH",
                      profile_shape: str | Sequence = "SMOOTH", flip_normals: bool | Sequence = False,
                      fill_caps: str | Sequence = "none", use_minimum_face: bool = True,
                      average_edge_length: float | None = None) -> str | list[str]:
    """Bridge edge loops (curves or meshes) into one surface object per bridge.

    ``name`` a str with ``profile_name`` a list of >= 2 loop names makes one bridge; a list of names with
    ``profile_name`` a list of lists makes one per entry, and every option may then be a per-bridge list.
    Loops may be shared between the bridges of one call; all loops are deleted afterwards. The surface is
    in the first loop's frame, capped per ``fill_caps`` ('start'/'end': the first/last listed loop,
    'both': every open boundary) and its normals point outward (inward with ``flip_normals``).
    ``use_minimum_face`` and ``average_edge_length`` are accepted for compatibility; they change nothing.
    """
    names, jobs = _jobs(name, profile_name)
    loops = {n: _loop_geometry(n) for job in jobs for n in job}
    built = []
    for i, (job_name, job) in enumerate(zip(names, jobs, strict=True)):
        opts = {key: _per(key, value, i, len(jobs)) for key, value in (
            ("number_cuts", number_cuts), ("smoothness", smoothness), ("profile_shape_factor", profile_shape_factor),
            ("twist", twist), ("interpolation", interpolation), ("profile_shape", profile_shape),
            ("flip_normals", flip_normals), ("fill_caps", fill_caps))}
        built.append((job_name, *_bridge(job_name, [loops[n] for n in job], **opts)))
    delete_helpers([get_object(n) for n in loops if n in bpy.data.objects])
    for job_name, mesh, matrix, inside in built:
        obj = new_object(job_name, mesh)
        obj.matrix_world = matrix
        recalc_normals(obj, inside=inside)
    return names[0] if isinstance(name, str) else names


def _jobs(name: object, profile_name: object) -> tuple[list[str], list[list[str]]]:
    if isinstance(name, str):
        _assert_loops(profile_name, "profile_name")
        return [name], [list(profile_name)]
    assert isinstance(name, (list, tuple)) and name and all(isinstance(n, str) for n in name), (
        f"bridge_edge_loops(): 'name' must be a name or a list of names, got {name!r}")
    assert isinstance(profile_name, (list, tuple)) and len(profile_name) == len(name), (
        f"bridge_edge_loops(): with {len(name)} names 'profile_name' must be a list of {len(name)} loop lists, "
        f"got {profile_name!r}")
    for i, job in enumerate(profile_name):
        _assert_loops(job, f"profile_name[{i}]")
    return list(name), [list(job) for job in profile_name]


def _assert_loops(loops: object, arg: str) -> None:
    assert isinstance(loops, (list, tuple)) and len(loops) >= 2 and all(isinstance(n, str) for n in loops), (
        f"bridge_edge_loops(): {arg!r} must list at least 2 loop names, got {loops!r}")


def _per(arg: str, value: object, i: int, n: int) -> object:
    if isinstance(value, (list, tuple)):
        assert len(value) == n, f"bridge_edge_loops(): per-bridge {arg!r} needs {n} entries, got {value!r}"
        return value[i]
    return value


def _loop_geometry(loop_name: str) -> tuple[np.ndarray, list[tuple[int, int]], Matrix]:
    """World-space vertices, edges and world matrix of one loop (a curve at its resolution, or a mesh's edges)."""
    obj = object_of("bridge_edge_loops", "profile_name", loop_name)
    if obj.type == "CURVE":
        verts, edges = [], []
        for points, cyclic in curve_polylines(obj):
            start = sum(len(v) for v in verts)
            idx = list(range(start, start + len(points)))
            edges += list(zip(idx[:-1], idx[1:], strict=True)) + ([(idx[-1], idx[0])] if cyclic else [])
            verts.append(points)
        local = np.concatenate(verts) if verts else np.zeros((0, 3))
    elif obj.type == "MESH":
        mesh = evaluated_mesh(obj)
        local = np.array([v.co[:] for v in mesh.vertices], dtype=float).reshape(-1, 3)
        edges = [tuple(e.vertices) for e in mesh.edges]
        bpy.data.meshes.remove(mesh)
    else:
        raise ValueError(f"bridge_edge_loops(): loop {loop_name!r} is a {obj.type}, not a curve or mesh")
    if not edges:
        raise ValueError(f"bridge_edge_loops(): loop {loop_name!r} has no edges")
    matrix = world_matrix(obj)
    m = np.array(matrix)
    world = local @ m[:3, :3].T + m[:3, 3]
    return world, edges, matrix


def _bridge(name: str, loops: list, number_cuts: object, smoothness: object, profile_shape_factor: object,
            twist: object, interpolation: object, profile_shape: object, flip_normals: object,
            fill_caps: object) -> tuple[bpy.types.Mesh, Matrix, bool]:
    assert interpolation in INTERPOLATIONS, (
        f"bridge_edge_loops(): 'interpolation' must be one of {INTERPOLATIONS}, got {interpolation!r}")
    assert profile_shape in PROFILE_SHAPES, (
        f"bridge_edge_loops(): 'profile_shape' must be one of {PROFILE_SHAPES}, got {profile_shape!r}")
    assert fill_caps in FILL_CAPS, f"bridge_edge_loops(): 'fill_caps' must be one of {FILL_CAPS}, got {fill_caps!r}"
    cuts = DEFAULT_CUTS if number_cuts is None else count("bridge_edge_loops", "number_cuts", number_cuts)
    twist_offset = count("bridge_edge_loops", "twist", twist, minimum=-(10**6))
    smooth = number("bridge_edge_loops", "smoothness", smoothness)
    factor = number("bridge_edge_loops", "profile_shape_factor", profile_shape_factor)
    frame = loops[0][2]
    to_frame = np.array(frame.inverted_safe())
    bm = bmesh.new()
    try:
        loop_verts = []
        for world, edges, _ in loops:
            local = world @ to_frame[:3, :3].T + to_frame[:3, 3]
            verts = [bm.verts.new(p) for p in local]
            for a, b in edges:
                bm.edges.new((verts[a], verts[b]))
            loop_verts.append(set(verts))
        try:
            ret = bmesh.ops.bridge_loops(bm, edges=bm.edges[:], twist_offset=twist_offset)
        except RuntimeError as exc:
            raise ValueError(f"bridge_edge_loops(): cannot bridge {name!r}: {exc}") from None
        if not ret["faces"]:
            raise ValueError(f"bridge_edge_loops(): bridging {name!r} made no faces")
        if cuts:
            for ring in _edge_rings(ret["edges"], loop_verts, interpolation):
                bmesh.ops.subdivide_edgering(bm, edges=ring, interp_mode=interpolation, smooth=smooth,
                                             cuts=cuts, profile_shape=profile_shape, profile_shape_factor=factor)
        if fill_caps == "both":
            fill_boundaries(bm, [e for e in bm.edges if e.is_boundary])
        elif fill_caps != "none":
            ring = loop_verts[0] if fill_caps == "start" else loop_verts[-1]
            fill_boundaries(bm, [e for e in bm.edges if e.is_boundary and e.verts[0] in ring and e.verts[1] in ring])
        mesh = bpy.data.meshes.new(name)
        bm.to_mesh(mesh)
    finally:
        bm.free()
    return mesh, frame, bool(flip_normals)


def _edge_rings(edges: list, loop_verts: list[set], interpolation: str) -> list[list]:
    """The bridge edges to subdivide in one go: one group per bridged pair of loops, in loop order, except for
    SURFACE interpolation, which reads the neighbouring loops and so takes all of them at once (as Blender does).

    Subdividing a chain of 3+ loops in one call orders the work by memory address inside bmesh, so the same script
    gave different meshes in processes with different histories; pair by pair gives the result a fresh process gets.
    """
    if interpolation == "SURFACE":
        return [list(edges)]
    owner = {v: i for i, verts in enumerate(loop_verts) for v in verts}
    groups: dict[tuple[int, int], list] = {}
    for e in edges:
        a, b = owner.get(e.verts[0]), owner.get(e.verts[1])
        groups.setdefault((min(a, b), max(a, b)) if a is not None and b is not None else (-1, -1), []).append(e)
    return [groups[k] for k in sorted(groups)]


def make_caps(name: str, type: str = "start") -> bpy.types.Object:
    """Close the first ('start'), last ('end') or every ('both') open ring of a swept mesh with one n-gon each.

    The first ring is the boundary holding the lowest vertex index (sweeps are meshed ring by ring).
    """
    if type not in ("start", "end", "both"):
        raise ValueError(f"make_caps(): argument 'type' must be 'start', 'end' or 'both', got {type!r}")
    obj = mesh_object("make_caps", name)
    with edit_bmesh(obj) as bm:
        bm.verts.index_update()
        rings = _boundary_loops(bm)
        if rings and type != "both":
            pick = min if type == "start" else max
            rings = [pick(rings, key=lambda ring: pick(v.index for v in ring))]
        for ring in rings:
            members = set(ring)
            fill_boundaries(bm, [e for v in ring for e in v.link_edges if e.is_boundary and set(e.verts) <= members])
    return obj
