"""Cutlery proposer: a synthesized spoon and fork come back as create_spoon / create_fork with their length,
sheet thickness and neck recovered, far closer than the part's box; other parts get no cutlery."""

from __future__ import annotations

import re

import numpy as np
import pytest

from benchmarks.proposers import best_proposal, ground_truth, score
from inference.reconstruct.families import utensil
from inference.reconstruct.families.primitive import fallback_box
from inference.synthesis.parts import utensil as synth


def _literal(code: str, name: str) -> float:
    return float(re.search(rf"{name}=\[?(-?[0-9.e-]+)", code).group(1))


def _list(code: str, name: str) -> np.ndarray:
    return np.array([float(v) for v in re.search(rf"{name}=\[([^\]]*)\]", code).group(1).split(",")])


@pytest.mark.parametrize(("kind", "seed"), [("spoon", 3), ("spoon", 8), ("fork", 3), ("fork", 5)])
def test_cutlery_recovers_its_sheet(executor, kind, seed):
    part = getattr(synth, kind)(np.random.default_rng(seed))
    gt = ground_truth(executor, part, seed, normalise=False)
    truth = gt.code
    props = utensil.propose(gt.points, gt.normals, np.random.default_rng(0))
    assert {p.family for p in props} == {"spoon", "fork"}
    best = best_proposal(executor, gt, props)
    box = score(executor, gt, fallback_box(gt.points))
    assert best is not None and box is not None
    assert best.proposal.family == kind
    assert best.cd < 0.2 * box.cd
    code = best.proposal.code
    assert _literal(code, "scale") == pytest.approx(_literal(truth, "scale"), rel=0.05)
    assert _literal(code, "thickness") == pytest.approx(_literal(truth, "thickness"), rel=0.2)
    assert abs(_list(code, "x_anchors")[2] - _list(truth, "x_anchors")[2]) < 0.1  # the neck
    assert _list(code, "y_anchors").max() == pytest.approx(_list(truth, "y_anchors").max(), rel=0.2)


def test_a_box_is_no_cutlery():
    rng = np.random.default_rng(0)
    box = rng.uniform(-1, 1, (2000, 3)) * [0.5, 0.3, 0.2]
    box[np.arange(2000), rng.integers(0, 3, 2000)] = np.sign(rng.uniform(-1, 1, 2000)) * 0.3
    assert utensil.propose(box, None, rng) == []


@pytest.mark.parametrize("seed", [1, 4])
def test_spoon_bowl_depth_and_head_come_back(executor, seed):
    # The dent measured across the head is about half of z_depth (the subdivided, solidified sheet rounds it
    # off): the proposal's z_depth is within 25 % of the true one, the head's half width within 10 %.
    part = synth.spoon(np.random.default_rng(seed))
    gt = ground_truth(executor, part, seed, normalise=False)
    props = [p for p in utensil.propose(gt.points, gt.normals, np.random.default_rng(0)) if p.family == "spoon"]
    depth = max(_literal(p.code, "z_depth") for p in props)  # one of the two sides up sees the dent
    assert depth == pytest.approx(_literal(gt.code, "z_depth"), rel=0.25)
    assert _list(props[0].code, "y_anchors")[4] == pytest.approx(_list(gt.code, "y_anchors")[4], rel=0.1)
