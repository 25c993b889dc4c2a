"""Revolution proposer: synthesized revolves (bottles, vases, bowls, plates, glasses) come back as
bezier_rotation programs close to the input, and non-revolutions are refused."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from benchmarks.proposers import N_POINTS, GroundTruth, best_proposal, ground_truth, synthesized
from inference.metrics import point_to_mesh_distance
from inference.pointcloud import sample_surface
from inference.reconstruct.families import revolution
from inference.reconstruct.geometry import bezier_profile
from inference.synthesis.codegen import N, PartCalls, call
from shape_api.program import HEADER

# Measured (benchmarks/proposers.py, seeds 0-3): IoU 0.62-0.87, CD 3.9e-4-6.8e-4 (thin walls make the 32³ IoU
# move a lot; the CD sits near the sampling floor).


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_synthesized_revolves_fit(executor, seed):
    gt = synthesized(executor, "revolution", seed)
    props = revolution.propose(gt.points, gt.normals, np.random.default_rng(seed))
    assert props and all(p.family == "revolution" and "bezier_rotation(name='part'" in p.code for p in props)
    best = best_proposal(executor, gt, props)
    assert best is not None
    assert best.cd < 1.5e-3
    assert best.iou > 0.5


def test_axis_and_profile_of_a_tilted_vase(executor):
    """A solid-walled vase about a tilted axis: the fitted axis is the true one within 3°."""
    axis = np.array([0.3, 0.8, 0.52])
    axis /= np.linalg.norm(axis)
    from inference.reconstruct.geometry.frames import frame_with_z, quat
    outline = [[0, 0, 0], [0.25, 0, 0], [0.35, 0.3, 0], [0.18, 0.7, 0], [0.25, 0.9, 0]]
    part = PartCalls("vase", [call("create_curve", name=N("curve"), control_points=outline, handle_type=[1] * 10),
                         call("bezier_rotation", name=N(), profile_name=N("curve"), location=[0.0, -0.4, 0.0],
                              rotation=quat(frame_with_z(axis)), thickness=0.03)])
    gt = ground_truth(executor, part, normalise=False)
    rng = np.random.default_rng(0)
    p, n = gt.points, gt.normals
    _, found, err = revolution._best_axis(p, n, float(np.ptp(p, axis=0).max()))
    assert err < revolution.MAX_ASYMMETRY
    assert abs(float(np.dot(found, axis))) > np.cos(np.radians(3))
    best = best_proposal(executor, gt, revolution.propose(p, n, rng))
    assert best is not None and best.cd < 1e-3 and best.iou > 0.6


def test_boxes_are_not_revolutions(executor):
    part = PartCalls("box", [call("create_primitive", name=N(), primitive_type="cube", scale=[0.5, 0.3, 0.2],
                             rotation=[0.9, 0.3, 0.2, 0.1])])
    gt = ground_truth(executor, part)
    assert revolution.propose(gt.points, gt.normals, np.random.default_rng(0)) == []


def test_closed_profile_knob(executor):
    """A profile from the axis back to the axis (a knob): the profile is closed at both ends."""
    outline = [[0, 0, 0], [0.3, 0, 0], [0.35, 0.2, 0], [0.15, 0.5, 0], [0.0, 0.5, 0]]
    part = PartCalls("knob", [call("create_curve", name=N("curve"), control_points=outline, handle_type=[1] * 10),
                         call("bezier_rotation", name=N(), profile_name=N("curve"), location=[0.0, -0.25, 0.0],
                              rotation=[0.7071, -0.7071, 0.0, 0.0], thickness=0.0)])
    gt = ground_truth(executor, part, normalise=False)
    props = revolution.propose(gt.points, gt.normals, np.random.default_rng(0))
    assert props and all("[0.0, " in p.code.split("control_points=")[1][:8] for p in props)
    best = best_proposal(executor, gt, props)
    # Measured: IoU 0.91, CD 2.4e-4.
    assert best is not None and best.iou > 0.85 and best.cd < 4e-4


@pytest.mark.parametrize("kind", ["cylinder", "cone"])
def test_solids_of_revolution(executor, kind):
    """A single closed surface (no wall to measure) is fitted as a solid: a profile from axis to axis, no wall."""
    part = PartCalls(kind, [call("create_primitive", name=N(), primitive_type=kind, scale=[0.3, 0.3, 0.5],
                            rotation=[0.9, 0.3, 0.2, 0.1], use_minimum_face=False, resolution=64)])
    gt = ground_truth(executor, part)
    props = revolution.propose(gt.points, gt.normals, np.random.default_rng(0))
    assert props and all("wall 0 " in p.note for p in props)
    best = best_proposal(executor, gt, props)
    # Measured: IoU 0.92 / 0.89, CD 3.9e-4 / 2.1e-4.
    assert best is not None and best.iou > 0.85 and best.cd < 6e-4


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "genuinely poor on many draws: over ground-truth sampling seeds 0-19 the stubs tilt the axis 6.1-17.8 "
    "degrees (it crosses y = 0 17-28 mm off) on 11, in canonical mesh order (this draw: 7.4 degrees, 19 mm); on 7 "
    "of 20 in Blender's own listing order (3.4-18.2 degrees, 13-26 mm); on the others it is within 0.33 degrees "
    "and 2 mm, inside the bars below"))
def test_a_handle_does_not_pull_the_axis_off_the_body(executor):
    """A cup's body with a handle's stubs beside its wall (a fifth of the points, on one side): the axis goes
    through the body's centres, not through the centroid or the plain normal-line fit the stubs tilt."""
    body = PartCalls("body", [call("create_curve", name=N("curve"), control_points=[[0, 0, 0], [0.3, 0, 0],
                                                                                  [0.34, 0.7, 0]],
                                   handle_type=[1] * 6),
                              call("bezier_rotation", name=N(), profile_name=N("curve"), location=[0.0, -0.35, 0.0],
                                   rotation=[0.7071, -0.7071, 0.0, 0.0], thickness=0.03)])
    gt = ground_truth(executor, body, normalise=False)
    rng = np.random.default_rng(0)
    stubs = rng.uniform([0.34, -0.25, -0.05], [0.42, 0.25, 0.05], (len(gt.points) // 4, 3))
    stub_normals = np.tile([0.0, 0.0, 1.0], (len(stubs), 1)) * rng.choice([-1.0, 1.0], (len(stubs), 1))
    p, n = np.vstack([gt.points, stubs]), np.vstack([gt.normals, stub_normals])
    origin, axis, _ = revolution._best_axis(p, n, float(np.ptp(p, axis=0).max()))
    assert abs(float(axis[1])) > np.cos(np.radians(1))
    off = origin - origin[1] * axis / axis[1]  # where the axis crosses y = 0
    assert np.hypot(off[0], off[2]) < 0.005


# A vase-like wall: a flat bottom from the axis (VECTOR corners), then smooth (AUTO) to an open rim.
WALL_KNOTS = np.array([[0.0, 0.0], [0.25, 0.0], [0.34, 0.3], [0.16, 0.7], [0.22, 0.95]])
WALL_CODES = [1, 1, 1, 1, 0, 0, 0, 0, 0, 0]


def _wall_points(knots: np.ndarray, codes: list[int], thickness: float, n: int, rng: np.random.Generator):
    """(radius, height) points on both faces of the wall ``bezier_rotation`` makes of the profile: the curve
    and its offset to the right (the side solidify grows to), with a little noise."""
    line = bezier_profile.sample(knots, codes)
    seg = np.diff(line, axis=0)
    pick = rng.choice(len(seg), n, p=np.linalg.norm(seg, axis=1) / np.linalg.norm(seg, axis=1).sum())
    on = line[pick] + rng.random((n, 1)) * seg[pick]
    unit = seg[pick] / np.linalg.norm(seg[pick], axis=1, keepdims=True)
    right = np.stack([unit[:, 1], -unit[:, 0]], axis=1)
    face = rng.random(n) < 0.5
    return on + face[:, None] * thickness * right + rng.normal(0, 2e-4, (n, 2))


def test_bezier_stand_in_is_the_executed_profile(executor):
    """The numpy profile (AUTO, VECTOR and mixed knots) is the one Blender revolves: every vertex of the
    executed surface lies on it (to the 2.7e-4 by which Blender's Bezier circle path is not round)."""
    codes = [1, 1, 1, 0, 0, 0, 1, 1, 0, 0]
    knots = np.array([[0.0, 0.0], [0.5, 0.0], [0.6, 0.5], [0.3, 0.8], [0.35, 1.0]])
    code = (f"{HEADER}\ncreate_curve(name='c', control_points={np.c_[knots, np.zeros(5)].tolist()}, "
            f"handle_type={codes})\nbezier_rotation(name='p', profile_name='c', rotation=[1, 0, 0, 0])\n")
    result = executor.run(code)
    assert result.ok, result.error
    v = np.asarray(result.parts["p"].vertices, dtype=float)
    rz = np.stack([np.hypot(v[:, 0], v[:, 1]), v[:, 2]], axis=1)
    assert np.abs(bezier_profile.wall_residual(rz, knots, codes, 0.0)).max() < 5e-4
    # and a thickness is a wall to the profile's right
    code = code.replace("rotation=[1, 0, 0, 0])", "rotation=[1, 0, 0, 0], thickness=0.05)")
    v = np.asarray(executor.run(code).parts["p"].vertices, dtype=float)
    rz = np.stack([np.hypot(v[:, 0], v[:, 1]), v[:, 2]], axis=1)
    assert np.quantile(bezier_profile.wall_residual(rz, knots, codes, 0.05), 0.95) < 2e-3


def test_profile_fit_recovers_knots_and_wall_thickness():
    """From knots 0.02 off and a wall 40 % too thick, the fit puts the curve back within 0.002 of the true one
    (a smooth knot may slide along it; the rim's end within 0.006) and the thickness within 5 %."""
    rng = np.random.default_rng(0)
    hr = _wall_points(WALL_KNOTS, WALL_CODES, 0.012, 3000, rng)
    start = WALL_KNOTS + rng.uniform(-0.02, 0.02, WALL_KNOTS.shape) * (WALL_KNOTS[:, :1] > 0)
    fitted = bezier_profile.fit(hr, start, WALL_CODES, 0.012 * 1.4, 0.003)
    true, found = bezier_profile.sample(WALL_KNOTS, WALL_CODES), bezier_profile.sample(fitted.knots, WALL_CODES)
    assert bezier_profile.wall_residual(true, fitted.knots, WALL_CODES, 0.0).max() < 2e-3
    back = bezier_profile.wall_residual(found, WALL_KNOTS, WALL_CODES, 0.0)
    # measured: 90 % within 1e-3, the rim's end 4.5e-3 past the true one (a rim's few points hold it loosely)
    assert np.quantile(back, 0.9) < 1.5e-3 and back.max() < 6e-3
    assert abs(fitted.thickness - 0.012) < 0.05 * 0.012
    assert fitted.knots[0, 0] == 0.0  # the knot on the axis stays there
    assert fitted.miss < 1e-3


def test_a_false_corner_is_made_smooth():
    """A VECTOR knot on a smooth bend (as a few-knot polyline suggests) becomes AUTO, and the fit closes in."""
    rng = np.random.default_rng(1)
    hr = _wall_points(WALL_KNOTS, WALL_CODES, 0.01, 3000, rng)
    cornered = list(WALL_CODES)
    cornered[4:6] = [1, 1]
    start = bezier_profile.fit(hr, WALL_KNOTS, cornered, 0.01, 0.003)
    smooth = bezier_profile.smoothed(hr, start, 0.003)
    assert smooth.codes[4:6] == [0, 0] and smooth.codes[2:4] == [1, 1]
    assert smooth.miss < 0.5 * start.miss


def test_thin_wall_thickness_and_profile(executor):
    """A thin-walled bottle (wall 1 % of its height, as a glass bottle's): the best proposal's wall is within
    10 % of the true thickness and its surface within a fifth of the wall of the true one."""
    outline = [[0.0, 0.0, 0.0], [0.16, 0.0, 0.0], [0.16, 0.55, 0.0], [0.05, 0.8, 0.0], [0.045, 0.95, 0.0]]
    part = PartCalls("bottle", [call("create_curve", name=N("curve"), control_points=outline,
                                     handle_type=[1, 1, 1, 1, 0, 0, 0, 0, 0, 0]),
                                call("bezier_rotation", name=N(), profile_name=N("curve"), location=[0.0, -0.45, 0.0],
                                     rotation=[0.7071, -0.7071, 0.0, 0.0], thickness=0.01)])
    gt = ground_truth(executor, part, normalise=False)
    props = revolution.propose(gt.points, gt.normals, np.random.default_rng(0))
    best = best_proposal(executor, gt, props)
    assert best is not None
    wall = float(best.proposal.code.split("thickness=")[1].split(")")[0])
    assert abs(wall - 0.01) < 0.1 * 0.01
    d = point_to_mesh_distance(sample_surface(best.vertices, best.faces, 2000, seed=0, normals=False)[0],
                               gt.vertices, gt.faces)
    assert np.median(d) < 0.2 * 0.01
    # Measured: IoU 0.96 (0.95 unfitted), CD 2.2e-4 (the sampling floor); wall 0.0098.
    assert best.iou > 0.9


def test_a_hooked_profile_folds():
    """A rim end hooked back along the wall (turning more than FOLD) is a fold; a square corner is not."""
    hooked = np.array([[0.0, 0.24], [0.38, 0.2], [0.49, 0.1], [0.5, -0.046], [0.46, 0.019]])
    assert bezier_profile.folds(hooked, [1, 1, 0, 0, 0, 0, 1, 1, 1, 1])
    assert not bezier_profile.folds(np.array([[0.0, 0.0], [0.5, 0.0], [0.5, 1.0]]), [1] * 6)
    assert not bezier_profile.folds(WALL_KNOTS, WALL_CODES)


def test_a_traced_hook_is_cut_off():
    """A traced mid-line whose last few points turn back along the wall ends at the turn; a bend well inside
    the curve (a vase's neck) stays."""
    t = np.linspace(0, 1, 80)
    curve = np.stack([0.3 + 0.1 * np.sin(4 * t), t], axis=1)
    hooked = np.vstack([curve, curve[-1] + [[-0.005, -0.01], [-0.01, -0.02], [-0.015, -0.03]]])
    assert np.array_equal(revolution._unhooked(hooked), curve)
    assert np.array_equal(revolution._unhooked(curve), curve)


def test_a_drum_under_an_overhanging_top_keeps_its_step(executor):
    """A drum table (a wide thin disc on a narrower cylinder, two primitives whose touching faces are sampled
    too): the outer envelope gives the profile its step, which the traced mid-line of the points cuts across."""
    flat = [0.707, -0.707, 0.0, 0.0]
    part = PartCalls("drum", [
        call("create_primitive", name=N(), primitive_type="cylinder", location=[0.0, -0.0125, 0.0],
             scale=[0.4, 0.4, 0.287], rotation=flat),
        call("create_primitive", name=N("top"), primitive_type="cylinder", location=[0.0, 0.287, 0.0],
             scale=[0.5, 0.5, 0.0125], rotation=flat)])
    gt = ground_truth(executor, part)
    best = best_proposal(executor, gt, revolution.propose(gt.points, gt.normals, np.random.default_rng(0)))
    assert best is not None
    # The step, on the executed surface: the disc (the top 0.025) reaches radius 0.5, the drum below stays
    # at 0.4. (The 32³ IoU of a disc thinner than a voxel moves with the grid: 0.87-0.98 for the same step.)
    surface, _ = sample_surface(best.vertices, best.faces, 4000, seed=0)
    radius, height = np.hypot(surface[:, 0], surface[:, 2]), surface[:, 1]
    assert radius[height > height.max() - 0.02].max() > 0.48
    assert radius[np.abs(height) < 0.2].max() < 0.42
    # Measured: CD 6.1e-4 (the envelope or the section, fitted); the traced mid-line cuts across the step.
    assert best.cd < 7e-4


def test_a_thick_mug_whose_bottom_is_thicker_than_its_wall_is_its_section(executor):
    """A mug body as a real mesh has it (one closed surface, normals outwards: pybullet's mug): its section is one
    outline from the axis round the bottom, up the wall, over the rim and down inside to the axis, the bottom
    twice as thick as the wall, which no mid-line with one wall thickness follows. The outline of the region
    the points enclose is proposed, and fits best."""
    outline = [[0.0, 0.0], [0.4, 0.0], [0.4, 1.0], [0.33, 1.0], [0.33, 0.14], [0.0, 0.14]]
    mug = trimesh.creation.revolve(outline, sections=96)
    mug.apply_transform(trimesh.transformations.rotation_matrix(0.6, [1.0, 0.3, 0.0]))
    points, normals = sample_surface(mug.vertices, mug.faces, N_POINTS, seed=0)
    gt = GroundTruth("", points, normals, np.asarray(mug.vertices, float), np.asarray(mug.faces, np.int64))
    props = revolution.propose(points, normals, np.random.default_rng(0))
    sections = [p for p in props if p.note.startswith("section of")]
    assert sections
    best = best_proposal(executor, gt, sections)
    others = best_proposal(executor, gt, [p for p in props if p not in sections])
    # Measured: the section, fitted, IoU 0.94, CD 8.5e-4; the shell (5 knots, wall 0.07) IoU 0.85, CD 1.9e-3.
    assert best is not None and best.iou > 0.9
    assert others is None or best.cd < others.cd
