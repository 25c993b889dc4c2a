import math

import numpy as np
import pytest
from transform_programs import mesh_of, surface_cd

from inference.assembly import (
    AssemblyError,
    PartCode,
    assemble,
    rename_part,
    script_body,
)
from inference.pointcloud import sample_surface
from shape_api.program import HEADER
from shape_api.transform import canonical_frame, transform_code

# Object-frame part programs of a small lamp (Y up), listed top to bottom on purpose.
SHADE = ("create_curve(name='curve_4', control_points=[[0.166, 0.0, 0.0], [0.18, 0.09, 0.0], [0.207, 0.346, 0.0]], "
         "handle_type=[0, 0, 0, 0, 0, 0])\n"
         "create_circle(name='shade', profile_name='curve_4', radius=0.11, location=[0.0, 0.25, 0.0], "
         "rotation=[0.71, 0.71, 0.02, -0.03], thickness=0.0067)")
POST = ("create_primitive(name='post', primitive_type='cylinder', location=[0.0, -0.1, 0.0], "
        "scale=[0.02, 0.02, 0.3], rotation=[0.7071, -0.7071, 0.0, 0.0])")
BASE = ("create_primitive(name='base', primitive_type='cylinder', location=[0.0, -0.45, 0.0], "
        "scale=[0.2, 0.2, 0.03], rotation=[0.7071, 0.7071, 0.0, 0.0])\n"
        "bevel(name='base', width=0.1, segments=3)")
# A swept path of a polygon under a turned canonical frame is kept and placed with transform_object, which is
# renamed too.
CORD = ("create_polygon(name='circle_2', sides=5, radius=0.004)\n"
        "create_curve(name='cord', profile_name='circle_2', control_points=[[0.05, -0.42, 0.0], [0.2, -0.4, 0.05], "
        "[0.3, -0.45, 0.1]], handle_type=[0, 0, 0, 0, 0, 0])")
PARTS = [("shade", SHADE), ("lamp post", POST), ("lamp base", BASE), ("cord", CORD)]


@pytest.fixture(scope="module")
def canonical_parts(executor):
    """Each part as a part model would give it: code in its canonical frame, plus that frame and its points."""
    parts = []
    for label, body in PARTS:
        result = executor.run(HEADER + body)
        assert result.ok, result.error
        points, _ = sample_surface(*mesh_of(result), 4000, seed=0, normals=False)
        R, T, s = canonical_frame(points)
        parts.append(PartCode(label, HEADER + transform_code(body, R, T, s), frame=(R, T, s), points=points))
    return parts


def test_assembles_in_template_order_and_rebuilds_the_object(executor, canonical_parts):
    result = assemble(canonical_parts, object_name="desk lamp")
    assert result.order == [2, 3, 1, 0]  # bottom to top, then left to right
    assert result.names == ["lamp base_1", "cord_2", "lamp post_3", "shade_4"]
    lines = result.code.splitlines()
    assert lines[:8] == ["import bpy", "from math import radians, pi", "from bpy_lib import *", "",
                         "delete_all()", "", "# object name: desk lamp", "# part_1: lamp base"]
    assert "# part_3: lamp post" in lines and "# part_4: shade" in lines
    assert lines[lines.index("# part_3: lamp post") - 1] == ""
    assert "bevel(name='lamp base_1', width=0.1, segments=3)" in lines  # primitive: local-unit width kept
    assert any(line.startswith("create_curve(name='curve_4'") for line in lines)  # helper renamed
    assert "profile_name='curve_4'" in result.code
    assert any(line.startswith("transform_object('cord_2', ") for line in lines)
    assert "create_polygon(name='circle_2', sides=5, radius=0.004)" in lines
    built = executor.run(result.code)
    assert built.ok, built.error
    assert sorted(built.parts) == sorted(result.names)
    for (label, body), name in zip(PARTS, ["shade_4", "lamp post_3", "lamp base_1", "cord_2"], strict=True):
        original = executor.run(HEADER + body)
        part = next(iter(original.parts.values()))
        got = built.parts[name]
        cd = surface_cd((part.vertices.astype(float), part.faces), (got.vertices.astype(float), got.faces))
        assert cd <= 1e-6, (label, cd)


def test_order_from_executed_code_when_points_are_missing(executor):
    parts = [PartCode(label, HEADER + body) for label, body in PARTS]
    assert assemble(parts, "lamp").order == [0, 1, 2, 3]  # nothing to order by: input order
    assert assemble(parts, "lamp", executor=executor).order == [2, 3, 1, 0]


def test_rename_part_helpers_and_collisions():
    body = ("create_circle(name='circle_3', radius=0.01)\n"
            "create_circle(name='circle_9', radius=0.02)\n"
            "create_curve(name='tmp', profile_name='circle_3', control_points=[[0, 0, 0], [0, 1, 0]])\n"
            "create_curve(name='tmp2', profile_name='circle_9', control_points=[[1, 0, 0], [1, 1, 0]])\n"
            "join_obj(name='legs', seq_name=['tmp', 'tmp2'])")
    code, main = rename_part(body, "leg", 4)
    assert main == "leg_4"
    assert code.splitlines() == [
        "create_circle(name='circle_4', radius=0.01)",
        "create_circle(name='circle2_4', radius=0.02)",
        "create_curve(name='tmp_4', profile_name='circle_4', control_points=[[0, 0, 0], [0, 1, 0]])",
        "create_curve(name='tmp2_4', profile_name='circle2_4', control_points=[[1, 0, 0], [1, 1, 0]])",
        "join_obj(name='leg_4', seq_name=['tmp_4', 'tmp2_4'])",
    ]
    with pytest.raises(AssemblyError, match="creates no named object"):
        rename_part("x = 1", "leg", 1)


def test_script_body():
    assert script_body(HEADER + "\ncreate_primitive(name='a')\n") == "create_primitive(name='a')"
    assert script_body("from bpy_lib import *\nbevel(name='a', width=0.1)") == "bevel(name='a', width=0.1)"


def test_failing_part_code_is_reported_with_its_index():
    bad = PartCode("leg", HEADER + "create_primitive(name='a', location=foo)",
                   frame=(np.eye(3), np.zeros(3), 2.0))
    with pytest.raises(AssemblyError, match=r"part 0 \('leg'\): line 1: cannot evaluate 'foo'"):
        assemble([bad], "chair")


def _furniture(top: list[float], top_centre: list[float], legs: list[list[float]], radius: float, height: float,
               up: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Points and normals of a top box on four cylindrical legs standing along axis ``up`` (1: Y, 2: Z)."""
    import trimesh

    box = trimesh.creation.box(extents=top)
    box.apply_translation(top_centre)
    meshes = [box]
    for foot in legs:
        leg = trimesh.creation.cylinder(radius=radius, height=height, sections=48)
        if up == 1:
            leg.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
        centre = np.array(foot, dtype=float)
        centre[up] += height / 2
        leg.apply_translation(centre)
        meshes.append(leg)
    mesh = trimesh.util.concatenate(meshes)
    points, faces = trimesh.sample.sample_surface(mesh, 16384, seed=seed)
    return points, mesh.face_normals[faces]


def _wrappers_explained(code: str) -> int:
    """How many transform_object/rebase_object lines ``code`` has; each must follow its stated reason."""
    lines = code.splitlines()
    wrappers = [i for i, line in enumerate(lines) if line.startswith(("transform_object(", "rebase_object("))]
    for i in wrappers:
        assert any(lines[j].startswith("# placed, not rewritten: ") for j in range(max(0, i - 3), i)), lines[i]
    return len(wrappers)


@pytest.mark.worker
def test_reconstructions_are_written_in_the_inputs_frame_and_units(tmp_path):
    """A Z-up desk in metres and a Y-up stool in millimetres: each program's header records its frame, its
    numbers are in the input's units (the desk top near 0.735 m, the stool seat near 465 mm), it wraps no call
    in a transform without saying why (the Y-up stool needs none), and its exports open upright."""
    import trimesh

    from inference.reconstruct import reconstruct
    from shape_api.executor import Executor
    from shape_api.export import export_parts
    from shape_api.program import call_sites, parse_frame

    desk = _furniture([1.2, 0.6, 0.03], [0.0, 0.0, 0.735], [[x, y, 0.0] for x in (-0.55, 0.55) for y in (-0.25, 0.25)],
                      0.02, 0.72, up=2, seed=1)
    stool = _furniture([400.0, 30.0, 400.0], [0.0, 465.0, 0.0], [[x, 0.0, z] for x in (-170, 170) for z in (-170, 170)],
                       15.0, 450.0, up=1, seed=2)
    for points, normals, up, top, wrapped in ((*desk, "z", 0.735, None), (*stool, "y", 465.0, 0)):
        result = reconstruct(points, normals, up=up, budget_s=10.0, deadline_s=math.inf)  # load must not cut it
        frame = parse_frame(result.code)
        assert (frame.up, frame.units) == (up, "input"), result.code.splitlines()[:6]
        assert result.iou > 0.5, result.code  # a sanity bar: the figures here are about frames, not fit
        values = [lit.value for site in call_sites(result.code) for lit in site.literals]
        assert any(abs(v - top) < 0.03 * top for v in values), result.code  # the top where the input has it
        wrappers = _wrappers_explained(result.code)
        assert wrapped is None or wrappers == wrapped, result.code
        with Executor() as executor:
            run = executor.run(result.code)
        assert run.ok, run.error
        for suffix, tall in ((".stl", 2), (".glb", 1)):  # the file's own up axis: Z for STL, Y for glTF
            [path] = export_parts(run.parts, tmp_path / f"{up}{suffix}", program_up=up)
            extents = trimesh.load(path, force="mesh").extents
            height = 0.75 if up == "z" else 480.0
            assert extents[tall] == pytest.approx(height, rel=0.05), (suffix, extents)
