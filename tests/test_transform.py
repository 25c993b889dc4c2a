"""transform_code and canonical_frame against the real bpy_lib, run through the Executor.

Shape equality is measured as a surface Chamfer distance: points (vertices plus area samples) of each mesh
against the other mesh's triangles (exact point-to-triangle distance), after normalising by the reference's
bounding box. Identical surfaces give ~1e-14 whatever their triangulation; the bound is the issue's 1e-6.
"""

from __future__ import annotations

import ast
import re
import zlib

import numpy as np
import pytest
from transform_programs import PROGRAMS, mesh_of, surface_cd

from shape_api.program import HEADER
from shape_api.transform import TransformError, canonical_frame, invert_similarity, transform_code
from shape_api.transform.rotations import euler_to_matrix, matrix_to_euler, matrix_to_quat, quat_to_matrix
from shape_api.transform.source import SIGNATURES

TOLERANCE = 1e-6


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=4)
    return quat_to_matrix(q / np.linalg.norm(q))


def similarities(seed: int) -> dict[str, tuple[np.ndarray, np.ndarray, float]]:
    """A general similarity, one without rotation (sweeps rewrite their parameters) and one without scale
    (revolves rewrite theirs)."""
    rng = np.random.default_rng(seed)
    R, T, s = random_rotation(rng), rng.uniform(-1, 1, 3), float(rng.uniform(0.3, 3.0))
    return {"general": (R, T, s), "no_rotation": (np.eye(3), T, s), "no_scale": (R, T, 1.0)}


def assert_transform_exact(executor, code: str, R, T, s) -> str:
    original = executor.run(code)
    assert original.ok, original.error
    new_code = transform_code(code, R, T, s)
    moved = executor.run(new_code)
    assert moved.ok, f"{moved.error}\n{new_code}"
    assert sorted(moved.parts) == sorted(original.parts)
    cd = surface_cd(mesh_of(original, R, T, s), mesh_of(moved))
    assert cd <= TOLERANCE, f"normalized CD {cd:.3e}\n{new_code}"
    return new_code


@pytest.mark.parametrize("program", sorted(PROGRAMS))
def test_every_function_transforms_exactly(executor, program):
    code = HEADER + PROGRAMS[program]
    for seed, (kind, (R, T, s)) in enumerate(similarities(zlib.crc32(program.encode()) % 1000).items()):
        try:
            assert_transform_exact(executor, code, R, T, s)
        except AssertionError as exc:
            raise AssertionError(f"{program} under the {kind} similarity (seed {seed}): {exc}") from None


def test_programs_cover_every_api_function():
    called = set()
    for body in PROGRAMS.values():
        for node in ast.walk(ast.parse(body)):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                called.add(node.func.id)
    harness_only = {"delete_all", "get_faces"}
    assert set(SIGNATURES) - harness_only <= called, sorted(set(SIGNATURES) - harness_only - called)


def test_creator_table_matches_signatures():
    from shape_api.transform.rules import CREATORS, RULES

    assert set(RULES) == set(SIGNATURES)
    makers = {f for f in SIGNATURES if f.startswith("create_")}
    assert makers | {"bezier_rotation", "star_curve_rotation", "bridge_edge_loops"} == CREATORS


def test_placement_rejects_non_similarities(executor):
    result = executor.run(HEADER + "create_primitive(name='a')\n"
                          "transform_object('a', matrix=[2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])\n")
    assert not result.ok and result.error.line == 7
    assert "transform_object(): argument 'matrix' must be 16 row-major numbers of a similarity" in result.error.message
    result = executor.run(HEADER + "create_primitive(name='a')\nrebase_object('a', rotation=[0, 0, 0, 0])\n")
    assert not result.ok and "rebase_object(): argument 'rotation'" in result.error.message


def test_signature_table_lists_every_spec_function(shared_dir):
    spec = (shared_dir / "specs" / "meshcoder_api.md").read_text()
    table = spec[spec.index("## 2. Functions"):spec.index("### 2.1")]
    names = set(re.findall(r"`([a-z_0-9A-Z]+)\(", table))
    helpers = {"find_circle", "calculate_angle", "arc2bezier", "get_bezier_points_by_angles"}
    assert names - helpers <= set(SIGNATURES), sorted(names - helpers - set(SIGNATURES))


def test_synthesised_parts_of_every_family(executor):
    from inference.synthesis.codegen import render_script
    from inference.synthesis.parts import FAMILIES

    for i, (family, generate) in enumerate(sorted(FAMILIES.items())):
        for draw in range(3):
            rng = np.random.default_rng(100 * draw + i)
            code = render_script([generate(rng)])
            R, T, s = similarities(10 * i + draw)["general"]
            try:
                assert_transform_exact(executor, code, R, T, s)
            except AssertionError as exc:
                raise AssertionError(f"family {family}, draw {draw}: {exc}") from None


def test_synthesised_objects(executor):
    """Whole objects from the category generators. (Not 'window': its arched head is a boolean whose cutter
    face passes exactly through the cylinder's axis; such coplanar booleans are decided by rounding, so any
    change of coordinates can change them.)"""
    from inference.synthesis.codegen import render_script
    from inference.synthesis.objects import CATEGORIES

    for i, category in enumerate(["chair", "desk_lamp", "office_chair", "sofa", "vase"]):
        name, parts = CATEGORIES[category](np.random.default_rng(i))
        R, T, s = similarities(50 + i)["general"]
        try:
            assert_transform_exact(executor, render_script(parts, object_name=name), R, T, s)
        except AssertionError as exc:
            raise AssertionError(f"category {category}: {exc}") from None


def test_reference_examples_round_trip(executor, shared_dir):
    R, T, s = similarities(7)["general"]
    for path in sorted((shared_dir / "reference" / "meshcoder_examples").glob("*.py")):
        code = path.read_text()
        moved = assert_transform_exact(executor, code, R, T, s)
        if path.stem == "lamp":  # and back again: the inverse rewrite of the rewrite rebuilds the original
            restored = executor.run(transform_code(moved, *invert_similarity(R, T, s)))
            assert surface_cd(mesh_of(executor.run(code)), mesh_of(restored)) <= TOLERANCE


def test_rewrite_keeps_comments_and_untouched_text():
    code = HEADER + "# part_1: leg\ncreate_primitive(name='leg_1', primitive_type='cube')  # trailing\n\n" \
                    "create_circle(name='c', radius=0.1)\n"
    out = transform_code(code, np.eye(3), [0.0, 1.0, 0.0], 2.0, digits=4)
    lines = out.splitlines()
    assert lines[:5] == HEADER.splitlines()
    assert "# part_1: leg" in lines
    assert "create_primitive(name='leg_1', primitive_type='cube', location=[0.0, 1.0, 0.0], " \
           "scale=[2.0, 2.0, 2.0])  # trailing" in lines
    # An unused profile-less circle is a path: its object carries the similarity.
    assert "create_circle(name='c', radius=0.1, location=[0.0, 1.0, 0.0], scale=[2.0, 2.0, 2.0])" in lines


def test_sweep_under_rotation_is_placed_not_reparametrised():
    code = HEADER + ("create_polygon(name='p', sides=6, radius=0.02)\n"
                     "create_curve(name='t', profile_name='p', control_points=[[0, 0, 0], [0, 1, 0]], "
                     "handle_type=[1, 1, 1, 1])\n")
    R = quat_to_matrix([0.9, 0.3, 0.1, 0.0])
    out = transform_code(code, R, [0, 0, 0], 2.0)
    assert "create_polygon(name='p', sides=6, radius=0.02)" in out  # the profile keeps its size ...
    assert "control_points=[[0, 0, 0], [0, 1, 0]]" in out  # ... and the path its points
    assert "transform_object('t', location=[0.0, 0.0, 0.0]" in out and "scale=2.0)" in out
    assert "# placed, not rewritten: Blender rolls this sweep's profile by world Z" in out  # and says why
    # Without rotation the sweep's own parameters carry the similarity.
    out = transform_code(code, np.eye(3), [1, 0, 0], 2.0)
    assert "radius=0.04" in out and "control_points=[[1.0, 0.0, 0.0], [1.0, 2.0, 0.0]]" in out
    assert "transform_object" not in out


def test_round_profile_sweep_takes_a_turn_in_its_arguments(executor):
    """A circle profile looks the same however Blender rolls it: the sweep is rewritten, not wrapped."""
    code = HEADER + ("create_circle(name='p', radius=0.02, center='MEDIAN')\n"
                     "create_curve(name='t', profile_name='p', control_points=[[0, 0, 0], [0.1, 0.5, 0], "
                     "[0, 1, 0.2]], handle_type=[1, 1, 0, 0, 1, 1], fill_caps='both')\n")
    R = quat_to_matrix([0.9, 0.3, 0.1, 0.0])
    out = assert_transform_exact(executor, code, R, [0.1, 0.2, 0.3], 1.7)
    assert "transform_object" not in out and "radius=0.034" in out


def test_revolve_under_a_scale_is_rewritten_within_tolerance(executor):
    """bezier_rotation's unit path circle does not scale: its profile scaled instead moves the surface by at
    most revolve_error, so it is rewritten when a tolerance allows that and placed (with the reason) otherwise."""
    from inference.metrics import point_to_mesh_distance
    from shape_api.transform.rotations import Similarity
    from shape_api.transform.rules import revolve_error

    code = HEADER + ("create_curve(name='p', control_points=[[0.3, 0.0, 0.0], [0.4, 0.2, 0.0]], "
                     "handle_type=[1, 1, 1, 1])\n"
                     "bezier_rotation(name='ring', profile_name='p', location=[0.0, 0.1, 0.0], resolution=RES)\n")
    R = quat_to_matrix([0.7, 0.7, 0.0, 0.0])
    for s, resolution in ((0.13, 3), (2.5, 12), (1000.0, 4)):
        code = code.replace("resolution=RES", f"resolution={resolution}")
        bound = revolve_error(Similarity(R, [0, 0, 0], s))
        exact = transform_code(code, R, [0.0, 0.0, 1.0], s, tolerance=bound / 2)
        assert "# placed, not rewritten: the revolve's unit path circle" in exact
        direct = transform_code(code, R, [0.0, 0.0, 1.0], s, tolerance=bound)
        assert "transform_object" not in direct
        a, b = executor.run(exact), executor.run(direct)
        assert a.ok and b.ok, (a.error, b.error)
        va, fa = mesh_of(a)
        vb, fb = mesh_of(b)
        moved = max(point_to_mesh_distance(vb, va, fa).max(), point_to_mesh_distance(va, vb, fb).max())
        assert moved <= bound, (s, resolution, moved, bound)
        code = code.replace(f"resolution={resolution}", "resolution=RES")


@pytest.mark.parametrize("body, message", [
    ("for i in range(3):\n    create_primitive(name=f'a{i}')\n", "line 6: cannot transform a For statement"),
    ("create_primitive(name='a', location=foo)\n", "line 6: cannot evaluate 'foo'"),
    ("my_helper('a')\n", "line 6: cannot transform a call to my_helper()"),
    ("bevel(name='ghost', width=0.1)\n", "line 6: bevel() uses object 'ghost'"),
    ("create_primitive(name='a', colour=1)\n", "line 6: create_primitive() has no parameter 'colour'"),
    ("create_primitive(name='a'\n", "syntax error"),
    ("bezier_rotation(name='b', profile_name='missing')\n", "profile 'missing' is not created"),
])
def test_untransformable_scripts_name_the_line(body, message):
    with pytest.raises(TransformError, match=re.escape(message)):
        transform_code(HEADER + body, np.eye(3), [0, 0, 0], 1.0)


def test_bad_similarity_is_rejected():
    with pytest.raises(ValueError, match="proper 3x3 rotation"):
        transform_code(HEADER, np.diag([1.0, 1.0, -1.0]), [0, 0, 0], 1.0)
    with pytest.raises(ValueError, match="positive"):
        transform_code(HEADER, np.eye(3), [0, 0, 0], 0.0)


def test_rotation_helpers_round_trip():
    rng = np.random.default_rng(3)
    for _ in range(50):
        R = random_rotation(rng)
        np.testing.assert_allclose(quat_to_matrix(matrix_to_quat(R)), R, atol=1e-12)
        np.testing.assert_allclose(euler_to_matrix(matrix_to_euler(R)), R, atol=1e-12)
    # Blender's all-zero quaternion is a half turn about X.
    np.testing.assert_allclose(quat_to_matrix([0, 0, 0, 0]), np.diag([1.0, -1.0, -1.0]))


def _asymmetric_part(rng: np.random.Generator) -> np.ndarray:
    """A box (its corners fix a unique minimum box) filled with points and a lump near one corner, so it is
    skewed along each of its axes and its frame is unique."""
    half = np.array([0.6, 0.25, 0.1])
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * half
    inside = rng.uniform(-1, 1, (3000, 3)) * half * 0.95
    lump = np.clip(rng.normal(size=(800, 3)) * 0.03 + [0.45, 0.15, 0.05], -half * 0.95, half * 0.95)
    return np.concatenate([corners, inside, lump])


def test_canonical_frame_fits_unit_cube_and_is_proper():
    rng = np.random.default_rng(0)
    pts = _asymmetric_part(rng) @ random_rotation(rng).T + [0.3, -0.2, 0.1]
    R, T, s = canonical_frame(pts)
    local = s * pts @ R.T + T
    assert np.linalg.det(R) == pytest.approx(1.0)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-9)
    assert local.min() >= -1 - 1e-9 and local.max() <= 1 + 1e-9
    extents = local.max(axis=0) - local.min(axis=0)
    assert extents[0] == pytest.approx(2.0) and extents[0] >= extents[1] >= extents[2]
    # A minimum-volume box: no larger than the axis-aligned box or the principal-axes box of the points.
    volume = np.prod(extents) / s**3
    centred = pts - pts.mean(axis=0)
    pca = centred @ np.linalg.svd(centred, full_matrices=False)[2].T
    assert volume <= np.prod(np.ptp(pts, axis=0)) + 1e-9
    assert volume <= np.prod(np.ptp(pca, axis=0)) + 1e-9


def test_canonical_frame_follows_the_part():
    rng = np.random.default_rng(1)
    part = _asymmetric_part(rng)
    canon = []
    for _ in range(3):
        Q, t = random_rotation(rng), rng.uniform(-2, 2, 3)
        moved = rng.permutation(part @ Q.T + t)
        R, T, s = canonical_frame(moved)
        canon.append(np.sort(s * moved @ R.T + T, axis=0))
    np.testing.assert_allclose(canon[0], canon[1], atol=1e-6)
    np.testing.assert_allclose(canon[0], canon[2], atol=1e-6)


def test_canonical_frame_degenerate_and_bad_input():
    flat = np.c_[np.linspace(0, 1, 20), np.linspace(0, 2, 20), np.zeros(20)]
    R, T, s = canonical_frame(flat)
    local = s * flat @ R.T + T
    assert np.abs(local).max() == pytest.approx(1.0)
    assert np.linalg.det(R) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="canonical_frame"):
        canonical_frame(np.zeros((0, 3)))


def test_part_code_in_canonical_frame_rebuilds_part(executor):
    code = HEADER + PROGRAMS["curve_sweep_polygon_bevel_point"]
    original = executor.run(code)
    verts, _ = mesh_of(original)
    R, T, s = canonical_frame(verts)
    canonical = executor.run(transform_code(code, R, T, s))
    v, _ = mesh_of(canonical)
    assert np.abs(v).max() <= 1 + 1e-5 and np.abs(v).max() >= 1 - 1e-5
    back = executor.run(transform_code(transform_code(code, R, T, s), *invert_similarity(R, T, s)))
    assert surface_cd(mesh_of(original), mesh_of(back)) <= TOLERANCE


def test_rotation_one_degree_off_an_axis_is_written_exactly(executor):
    from shape_api.transform.literals import regular_literals

    off = matrix_to_quat(quat_to_matrix([1.0, 1.0, 0.0, 0.0]) @ euler_to_matrix([0.0, np.radians(1.0), 0.0]))
    far = matrix_to_quat(euler_to_matrix([np.radians(5.0), 0.0, 0.0]))
    code = HEADER + (f"create_primitive(name='a', primitive_type='cylinder', scale=[0.2, 0.1, 0.05], "
                     f"rotation={off.tolist()})\n"
                     f"create_primitive(name='b', primitive_type='cube', rotation={far.tolist()})\n"
                     f"create_primitive(name='c', primitive_type='cube', location=[0.5, 0.0, 0.0], "
                     f"scale=[0.3, 0.02, 0.1], rotation={off.tolist()})\n"
                     "bevel(name='c', width=0.01, segments=2)\n")
    out = regular_literals(code, 0.001)
    assert "scale=[0.2, 0.1, 0.05], rotation=[1.0, 1.0, 0.0, 0.0])" in out  # 90° about X, exactly (normalised)
    assert "rotation=[0.999, 0.0436, 0.0, 0.0]" in out  # 5° off: only rounded (short style below 0.1)
    # the turned cube is the same cube with its sizes swapped and no turn
    assert "location=[0.5, 0.0, 0.0], scale=[0.3, 0.1, 0.02], rotation=[1.0, 0.0, 0.0, 0.0])" in out
    snapped = executor.run(out)
    exact = executor.run(code.replace(str(off.tolist()), "[1.0, 1.0, 0.0, 0.0]"))
    assert snapped.ok and exact.ok, (snapped.error, exact.error)
    assert surface_cd(mesh_of(exact), mesh_of(snapped)) < 1e-8  # float32 noise: the same shapes


def test_rounding_round_trips(executor):
    """Lengths rounded to 1e-3 of the object's size (here in millimetres) keep the shape: CD moves < 5 %."""
    from shape_api.transform.literals import regular_literals

    for name in ("curve_sweep_circle_profile", "primitives_quaternion", "trapezoid"):
        code = transform_code(HEADER + PROGRAMS[name], quat_to_matrix([0.9, 0.1, 0.3, 0.2]), [12.5, -3.25, 7.0],
                              1234.5678)
        exact = executor.run(code)
        size = float(np.ptp(mesh_of(exact)[0], axis=0).max())
        rounded = regular_literals(code, 1e-3 * size)
        assert len(rounded) < len(code)
        moved = executor.run(rounded)
        assert moved.ok, moved.error
        # CD of each against the exact shape's own samples, relative to the sampling CD of the shape itself
        cd = surface_cd(mesh_of(exact), mesh_of(moved))
        assert cd < 0.05 * 1e-3 or cd < 0.05 * surface_cd(mesh_of(exact), mesh_of(exact), n=100), (name, cd, rounded)


@pytest.mark.worker
def test_a_cube_at_1e_minus_9_keeps_its_size():
    from inference.assembly import write_in_frame
    from shape_api.executor import ExecutorPool
    from shape_api.transform.rotations import Similarity

    work = HEADER + "create_primitive(name='cube_1', primitive_type='cube', location=[0.0, 0.0, 0.0], " \
                    "scale=[0.5, 0.25, 0.125])\n"
    to_caller = Similarity(np.eye(3), [3e-9, 1e-9, 0.0], 1e-9)
    with ExecutorPool(1) as pool:
        written = write_in_frame(work, to_caller, 1e-9, pool, lambda result: (0.0, 1.0) if result.ok else (np.inf, 0.0))
    assert written.result.ok and written.step == pytest.approx(1e-12)
    assert "scale=[5e-10, 2.5e-10, 1.25e-10]" in written.code and "location=[3e-09, 1e-09, 0.0]" in written.code
    vertices = written.result.parts["cube_1"].vertices.astype(float)
    np.testing.assert_allclose(np.ptp(vertices, axis=0), [1e-9, 5e-10, 2.5e-10], rtol=1e-3)


def test_closed_bridge_of_loops_at_the_world_origin_is_rewritten(executor):
    """Loops left at the world origin ('POINT' curves) bridged with caps at both ends: the closed surface faces
    outward wherever its origin is, so the loops' points take the transform and nothing is wrapped."""
    code = HEADER + ("create_curve(name=['a', 'b', 'c'], control_points=[[[0.2, 0.0, 0.0], [0.0, 0.0, 0.25], "
                     "[-0.2, 0.0, 0.0], [0.0, 0.0, -0.15]], [[0.1, 0.3, 0.0], [0.0, 0.3, 0.12], [-0.1, 0.3, 0.0], "
                     "[0.0, 0.3, -0.1]], [[0.15, 0.6, 0.05], [0.0, 0.6, 0.2], [-0.12, 0.6, 0.0], [0.0, 0.6, -0.1]]], "
                     "handle_type=[0, 0, 0, 0, 0, 0, 0, 0], closed=True)\n"
                     "bridge_edge_loops(name='vase', profile_name=['a', 'b', 'c'], number_cuts=2, fill_caps='both')\n")
    out = assert_transform_exact(executor, code, quat_to_matrix([0.9, 0.3, 0.1, 0.2]), [0.4, -0.2, 0.3], 2.5)
    assert "transform_object" not in out and "rebase_object" not in out
