"""Planar loop proposer: a section swept around a rectangle (sharp or bevelled) or a circle comes back as that
path with its size, bevel and section recovered; a solid part gets no loop."""

from __future__ import annotations

import re

import numpy as np
import pytest

from benchmarks.proposers import best_proposal, ground_truth
from inference.reconstruct.families import planar_loop
from inference.synthesis.codegen import N, PartCalls, call

TURN = [0.9, 0.3, -0.2, 0.25]
CIRCLE = call("create_circle", name=N("sec"), radius=0.06, center="MEDIAN")
ARC = call("create_arc_by_3Dpoints", name=N("sec"), control_points=[[-0.08, 0.05, 0.0], [-0.01, -0.06, 0.0],
                                                                    [0.09, 0.01, 0.0]])


def _number(code: str, name: str) -> float:
    return float(re.search(rf"{name}=(-?[0-9.e-]+)", code).group(1))


def _loop(executor, section, path: str, **kwargs):
    return ground_truth(executor, PartCalls("sweep", [section, call(
        path, name=N(), profile_name=N("sec"), location=[0.1, -0.2, 0.05], rotation=TURN, thickness=0.0,
        **kwargs)]), normalise=False)


@pytest.mark.parametrize(("section", "bevel"), [(CIRCLE, None), (ARC, 0.15)])
def test_rectangle_loop_recovers_path_and_section(executor, section, bevel):
    extra = {} if bevel is None else {"bevel_width": bevel}
    gt = _loop(executor, section, "create_rectangle", width=1.2, length=0.8, **extra)
    props = planar_loop.propose(gt.points, gt.normals, np.random.default_rng(0))
    assert props and all("create_rectangle(name='part'" in p.code for p in props)
    best = best_proposal(executor, gt, props)
    assert best is not None and best.iou > 0.85
    sides = sorted([_number(best.proposal.code, "width"), _number(best.proposal.code, "length")])
    assert np.allclose(sides, [0.8, 1.2], rtol=0.03), sides
    if bevel is None:
        assert "bevel_width" not in best.proposal.code
        assert _number(best.proposal.code, "radius") == pytest.approx(0.06, rel=0.08)
    else:
        assert _number(best.proposal.code, "bevel_width") == pytest.approx(bevel, rel=0.15)
        assert "create_arc_by_3Dpoints" in best.proposal.code


def test_ring_is_a_circle_loop(executor):
    gt = _loop(executor, call("create_rectangle", name=N("sec"), width=0.08, length=0.12), "create_circle",
               radius=0.7, fill_caps="none")
    best = best_proposal(executor, gt, planar_loop.propose(gt.points, gt.normals, np.random.default_rng(0)))
    assert best is not None and "create_circle(name='part'" in best.proposal.code
    assert _number(best.proposal.code.split("\n")[1], "radius") == pytest.approx(0.7, rel=0.03)
    assert best.iou > 0.85


def test_a_solid_plate_is_no_loop():
    rng = np.random.default_rng(0)
    plate = np.column_stack([rng.uniform(-1, 1, (3000, 2)), rng.uniform(-0.05, 0.05, 3000)])
    assert planar_loop.propose(plate, None, rng) == []
