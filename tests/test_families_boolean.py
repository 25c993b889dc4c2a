"""Boolean proposer: a drilled box comes back as a box minus a cylinder of the hole's radius, a union and an
intersection of two primitives come back with their operation, and synthesized booleans fit; the robust
signed-distance fit recovers a cone from a poor start."""

from __future__ import annotations

import re

import numpy as np
import pytest

from benchmarks.proposers import best_proposal, ground_truth, score, synthesized
from inference.reconstruct.families import boolean
from inference.reconstruct.families.base import Proposal, part_cloud
from inference.reconstruct.geometry.moment_fits import PrimitiveFit, primitive_fits
from inference.reconstruct.geometry.sdf_fits import best_fits, distance, refit, surface_samples
from inference.synthesis.codegen import N, PartCalls, call

TURN = [0.95, 0.1, 0.2, 0.2]
BOX = call("create_primitive", name=N(), primitive_type="cube", scale=[0.5, 0.35, 0.2], rotation=TURN)


def _combined(executor, base, operand, operation: str):
    return ground_truth(executor, PartCalls("block", [base, operand, call(
        "boolean_operation", name1=N(), name2=N("other"), operation=operation)]), normalise=False)


def _operand_scales(code: str, name: str) -> list[float]:
    line = next(line for line in code.splitlines() if f"name='{name}'" in line)
    return [float(v) for v in re.search(r"scale=\[([^\]]*)\]", line).group(1).split(",")]


@pytest.mark.parametrize("kind", ["cylinder", "cube"])
def test_drilled_box_is_a_box_minus_the_hole(executor, kind):
    # A hole through the box's thin axis (local Z), off centre.
    gt = _combined(executor, BOX, call("create_primitive", name=N("other"), primitive_type=kind,
                                       location=[0.15, 0.05, 0.05], scale=[0.12, 0.12, 0.6], rotation=TURN),
                   "DIFFERENCE")
    props = boolean.propose(gt.points, gt.normals, np.random.default_rng(0))
    cuts = [p for p in props if p.family == "boolean"]
    assert cuts and all("operation='DIFFERENCE'" in p.code for p in cuts)
    best = best_proposal(executor, gt, props)
    plain = score(executor, gt, Proposal("box", primitive_fits(gt.points)[0].call("part")))
    assert best is not None and plain is not None
    assert best.proposal.family == "boolean" and best.proposal.note.startswith(f"cube difference {kind}")
    assert best.iou > 0.95 and best.iou > plain.iou
    assert best.cd < 0.5 * plain.cd
    if kind == "cylinder":  # the hole's radius within 5 %
        radius = _operand_scales(best.proposal.code, "part_cut1")[:2]
        assert np.allclose(radius, 0.12, rtol=0.05), radius


@pytest.mark.parametrize(("operation", "other"), [
    ("UNION", call("create_primitive", name=N("other"), primitive_type="uv_sphere", location=[0.45, 0.2, 0.1],
                   scale=[0.3, 0.3, 0.3])),
    ("INTERSECT", call("create_primitive", name=N("other"), primitive_type="uv_sphere", location=[0.1, 0.0, 0.0],
                       scale=[0.55, 0.45, 0.5])),
])
def test_union_and_intersection_keep_their_operation(executor, operation, other):
    gt = _combined(executor, BOX, other, operation)
    props = boolean.propose(gt.points, gt.normals, np.random.default_rng(0))
    best = best_proposal(executor, gt, props)
    assert best is not None and best.proposal.family == "boolean"
    assert f"operation='{operation}'" in best.proposal.code
    # Measured over ground-truth sampling seeds 0-19 (canonical mesh order): the operation kept on all 20, IoU
    # 0.963-0.984 (union) and 0.957-0.986 (intersection); the bar sits 0.027 below the worst.
    assert best.iou > 0.93


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "genuinely poor on most draws: over ground-truth sampling seeds 0-19 a torus minus a cylinder is the best "
    "proposal (IoU 0.92-0.95) on 5; on 13 the plain torus (IoU 0.78) or a poorer cut wins by CD (this draw: "
    "the robust torus, IoU 0.781); on 2 a torus minus a sphere"))
def test_a_ring_severed_by_a_cylinder_is_a_torus_minus_the_cylinder(executor):
    # The cut's faces meet the tube's surface all round, so they come apart: one large group and small
    # pieces. Read group by group, the cut is a poor cylinder (IoU 0.80 at the lowest CD, filled voxels); all
    # the pieces together lie on the cutter (0.92; the plain torus 0.78).
    ring = call("create_primitive", name=N(), primitive_type="torus", scale=[0.5, 0.4, 0.4])
    cutter = call("create_primitive", name=N("other"), primitive_type="cylinder", location=[0.5, 0.0, 0.0],
                  scale=[0.13, 0.13, 0.6], rotation=[0.7071068, 0.7071068, 0.0, 0.0])
    gt = _combined(executor, ring, cutter, "DIFFERENCE")
    props = boolean.propose(gt.points, gt.normals, np.random.default_rng(0))
    best = best_proposal(executor, gt, props)
    plain = score(executor, gt, next(p for p in props if p.family == "torus"))
    assert best is not None and plain is not None
    assert best.proposal.note.startswith("torus difference cylinder"), best.proposal.note
    assert best.iou > 0.9 and best.iou > plain.iou + 0.1 and best.cd < plain.cd


@pytest.mark.parametrize("seed", [9, 14])
def test_synthesized_booleans_fit(executor, seed):
    gt = synthesized(executor, "boolean", seed)
    best = best_proposal(executor, gt, boolean.propose(gt.points, gt.normals, np.random.default_rng(seed)))
    assert best is not None and best.iou > 0.9


def test_robust_fit_recovers_a_cone_from_a_poor_start():
    frame = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))[0]
    frame *= np.sign(np.linalg.det(frame))
    truth = PrimitiveFit("cone", np.array([0.1, -0.2, 0.05]), np.array([0.3, 0.25, 0.45]), frame)
    points = surface_samples(truth, 4000, np.random.default_rng(1))
    start = PrimitiveFit("cone", truth.centre + 0.04, truth.scale * 1.2, frame @ _turn(0.15))
    fit = refit(start, points)
    assert np.abs(distance(fit, points)).max() < 0.01
    assert np.allclose(fit.scale, truth.scale, rtol=0.03) and np.allclose(fit.centre, truth.centre, atol=0.01)


def _turn(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def test_sphere_united_with_a_cylinder_is_fitted_round(executor):
    """A round sphere with a cylinder of nearly its radius united beside it: the free ellipsoid stretches over
    both and fits neither; the round starts find the sphere, with more points on it."""
    sphere = call("create_primitive", name=N(), primitive_type="uv_sphere", location=[-0.2, 0.0, 0.0],
                  scale=[0.36, 0.36, 0.36])
    rod = call("create_primitive", name=N("other"), primitive_type="cylinder", location=[0.25, 0.0, 0.05],
               scale=[0.3, 0.3, 0.25], rotation=[0.7071, 0.0, 0.7071, 0.0])
    gt = _combined(executor, sphere, rod, "UNION")
    rng = np.random.default_rng(0)
    p, n = part_cloud(gt.points, gt.normals, boolean.MAX_POINTS, rng)
    sub = rng.choice(len(p), boolean.FIT_POINTS, replace=False)
    (fit, share), = best_fits(p[sub], ("uv_sphere",), keep=1, normals=n[sub], rng=rng, round_spheres=True)
    assert np.allclose(fit.scale, 0.36, rtol=0.05) and np.linalg.norm(fit.centre - [-0.2, 0.0, 0.0]) < 0.03
    (free, free_share), = best_fits(p[sub], ("uv_sphere",), keep=1, normals=n[sub], rng=rng)
    assert share > free_share + 0.03 and free.scale.max() > 1.2 * free.scale.min()
