"""PartCalls programs: every family executes, lands in [-1, 1]^3 with its longest edge in [1, 2], is reproducible from
its seed, and its code rebuilds the sampled point cloud exactly."""

from __future__ import annotations

import numpy as np
import pytest

from inference.metrics import chamfer_distance, surface_area
from inference.pointcloud import sample_surface
from inference.synthesis import meshes
from inference.synthesis.codegen import HEADER, IDENTITY, L, N, P, PartCalls, Placement, call, render_script
from inference.synthesis.parts import FAMILIES
from inference.synthesis.pipeline import SynthesisError, draft, executor_runner, synthesize
from inference.synthesis.sampling import orientation
from shape_api.executor.result import canonical_faces, merge_parts
from shape_api.program import format_number
from shape_api.transform.rotations import quat_to_matrix

POINTS = 1024


@pytest.fixture(scope="module")
def samples(executor):
    """Two samples of every family, made once for the module."""
    jobs = [(family, seed) for family in FAMILIES for seed in (11, 12)]
    out = synthesize("part", jobs, executor_runner(executor), n_points=POINTS)
    return {job: s for job, s in zip(jobs, out, strict=True)}


def test_format_number_matches_script_style():
    assert format_number(0.1234567) == "0.123"
    assert format_number(-0.0001) == "-0.0001"
    assert format_number(-0.0) == "0.0"
    assert format_number(0.004567) == "0.00457"
    assert format_number(12.0) == "12.0"
    with pytest.raises(ValueError, match="non-finite"):
        format_number(float("nan"))


def test_render_applies_similarity_to_tagged_values_only():
    part = PartCalls("leg", [call("create_circle", name=N("circle"), radius=L(0.5), center="MEDIAN"),
                        call("create_curve", name=N(), profile_name=N("circle"), control_points=P([[1, 2, 3]]),
                             points_radius=[0.5], handle_type=[1, 1])])
    code = render_script([part], Placement(2.0, (1.0, 0.0, -1.0)))
    assert code.startswith(HEADER)
    assert "create_circle(name='circle_1', radius=1.0, center='MEDIAN')" in code
    assert ("create_curve(name='leg_1', profile_name='circle_1', control_points=[[3.0, 4.0, 5.0]], "
            "points_radius=[0.5], handle_type=[1, 1])") in code


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_family_sample_is_valid_normalised_and_rebuilds_its_cloud(family, samples, executor):
    for seed in (11, 12):
        sample = samples[(family, seed)]
        assert not isinstance(sample, SynthesisError), str(sample)
        lo, hi = meshes.bbox(sample.vertices)
        assert np.all(lo >= -1.0 - 2e-3) and np.all(hi <= 1.0 + 2e-3), (lo, hi)
        assert 0.97 <= float(np.max(hi - lo)) <= 2.0 + 1e-2
        assert sample.points.shape == (POINTS, 3) and sample.points.dtype == np.float32
        assert np.allclose(np.linalg.norm(sample.normals, axis=1), 1.0, atol=1e-3)
        assert surface_area(sample.vertices, sample.faces) > 1e-6
        assert sample.code.startswith(HEADER) and len(sample.part_names) == 1
    # The stored code, run again, gives the same surface: same-seed sampling reproduces the cloud.
    sample = samples[(family, 11)]
    res = executor.run(sample.code)
    assert res.ok, res.error
    verts, faces = merge_parts(res.parts, sample.part_names, canonical=True)
    again, _ = sample_surface(verts, faces, POINTS, seed=sample.seed)
    assert chamfer_distance(again, sample.points) < 1e-10


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_family_draws_are_reproducible_and_vary(family):
    first = [render_script(draft("part", family, s).parts) for s in range(6)]
    again = [render_script(draft("part", family, s).parts) for s in range(6)]
    assert first == again
    assert len(set(first)) == 6


def test_samples_differ_between_seeds(samples):
    for family in FAMILIES:
        assert samples[(family, 11)].code != samples[(family, 12)].code


def test_primitive_draws_follow_the_paper_distribution():
    """Per-axis scale 10^U[-2,2] (ratios spanning orders of magnitude), uniform directions, all five types."""
    kinds, ratios, axes = set(), [], []
    for seed in range(300):
        c = draft("part", "primitive", seed).parts[0].calls[0]
        kinds.add(c.args["primitive_type"])
        scale = np.asarray(c.args["scale"].value)
        ratios.append(np.log10(scale.max() / scale.min()))
        axes.append(quat_to_matrix(c.args["rotation"]) @ [0.0, 0.0, 1.0])
    assert kinds == {"cube", "cylinder", "uv_sphere", "cone", "torus"}
    assert max(ratios) > 3.0 and np.median(ratios) > 1.0
    axes = np.array(axes)
    assert np.linalg.norm(axes.mean(axis=0)) < 0.15  # uniform on the sphere: mean direction near zero
    assert np.all(np.abs(axes).mean(axis=0) > 0.4)


def test_translation_covers_sections_trajectories_and_revolutions():
    funcs, profiles = set(), set()
    for seed in range(150):
        calls = draft("part", "translation", seed).parts[0].calls
        funcs.add(calls[-1].func)
        profiles.add(calls[0].func)
    assert {"create_curve", "create_circle", "create_rectangle", "create_arc_by_3Dpoints",
            "bezier_rotation"} <= funcs
    assert {"create_rectangle", "create_circle", "create_polygon", "create_arc_by_3Dpoints",
            "create_curve"} <= profiles


def test_boolean_uses_all_three_operations():
    ops = {c.args["operation"] for s in range(60) for c in draft("part", "boolean", s).parts[0].calls
           if c.func == "boolean_operation"}
    assert ops == {"UNION", "DIFFERENCE", "INTERSECT"}


def test_canonical_faces_keep_winding_and_ignore_listing_order():
    faces = np.array([[5, 3, 4], [2, 0, 1], [7, 9, 8]])
    shuffled = np.array([[8, 7, 9], [1, 2, 0], [4, 5, 3]])
    assert canonical_faces(faces).tolist() == [[0, 1, 2], [3, 4, 5], [7, 9, 8]]
    assert np.array_equal(canonical_faces(shuffled), canonical_faces(faces))


def test_array_covers_line_bend_path_and_grid():
    funcs = {c.func for s in range(60) for c in draft("part", "array", s).parts[0].calls}
    assert {"array_1d", "array_2d", "add_simple_deform_modifier", "add_curve_modifier_to_object"} <= funcs


def test_orientation_turns_z_onto_the_given_axis():
    rng = np.random.default_rng(3)
    axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    assert np.allclose(quat_to_matrix(orientation(rng, axis)) @ [0, 0, 1], axis)


def _flaky(rng: np.random.Generator) -> PartCalls:
    """An unknown primitive type in about half the draws: a real script error in the executor."""
    kind = "cube" if rng.random() < 0.5 else "teapot"
    return PartCalls("cube", [call("create_primitive", name=N(), primitive_type=kind, location=P([0.0, 0.0, 0.0]),
                              scale=L([0.5, 0.3, 0.2]))])


def _broken(rng: np.random.Generator) -> PartCalls:
    return PartCalls("cube", [call("create_primitive", name=N(), primitive_type="teapot")])


def test_failed_draws_are_redrawn_deterministically(monkeypatch, executor):
    monkeypatch.setitem(FAMILIES, "flaky", _flaky)
    seeds = range(8)
    first_fails = [draft("part", "flaky", s).parts[0].calls[0].args["primitive_type"] == "teapot" for s in seeds]
    assert any(first_fails)
    runner = executor_runner(executor)
    out = synthesize("part", [("flaky", s) for s in seeds], runner, n_points=64)
    again = synthesize("part", [("flaky", s) for s in seeds], runner, n_points=64)
    assert all(not isinstance(o, SynthesisError) for o in out)
    assert [o.code for o in out] == [o.code for o in again]
    assert all("teapot" not in o.code for o in out)


def test_a_draw_that_never_works_reports_why(monkeypatch, executor):
    monkeypatch.setitem(FAMILIES, "broken", _broken)
    (err,) = synthesize("part", [("broken", 7)], executor_runner(executor), n_points=64, max_attempts=2)
    assert isinstance(err, SynthesisError)
    assert "part 'broken' seed 7: no valid sample in 2 attempts" in str(err) and "teapot" in str(err)


def test_unknown_family_names_the_choices():
    with pytest.raises(ValueError, match="unknown family 'teapot'.*primitive"):
        draft("part", "teapot", 0)


def test_identity_render_is_plain():
    code = render_script(draft("part", "primitive", 0).parts, IDENTITY)
    assert "location=[0.0, 0.0, 0.0]" in code
