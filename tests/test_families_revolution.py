"""Revolution proposer: synthesized revolves (bottles, vases, bowls, plates, glasses) come back as
bezier_rotation programs close to the input, and non-revolutions are refused."""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks.proposers import best_proposal, ground_truth, synthesized
from inference.reconstruct.families import revolution
from inference.synthesis.codegen import N, PartCalls, call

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
    from inference.reconstruct.families.fitting import frame_with_z, quat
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
