"""The learned family prior: its descriptor's invariances, the bundled weights (offline, no torch), its accuracy
on held-out synthesized parts, and the part search with it keeping the family the full search keeps."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from inference.reconstruct import fit_part
from inference.reconstruct.family_prior.classifier import WEIGHTS, PriorError, bundled_prior, read_prior
from inference.reconstruct.family_prior.features import descriptor
from inference.reconstruct.family_prior.train import family_label
from inference.reconstruct.fit.prior_stages import ASK_P, CONFIRM_FLOOR, PriorPlan, plan_for
from inference.registry import BY_NAME
from inference.synthesis.parts import FAMILIES as GENERATORS
from inference.synthesis.pipeline import synthesize
from shape_api.transform.rotations import quat_to_matrix

ROOT = Path(__file__).resolve().parents[1]
HELD_OUT_SEEDS = (910001, 910002, 910003)  # the bundled prior was trained on seeds 100000-100999
TOP1_RATE = 0.70  # stated on 24 held-out parts; the card's figures on 1,200 are higher
TOP2_RATE = 0.85


@pytest.fixture(scope="module")
def held_out(pool):
    jobs = [(g, s) for g in GENERATORS for s in HELD_OUT_SEEDS]
    return [s for s in synthesize("part", jobs, pool.map, n_points=4096) if not isinstance(s, Exception)]


def _torus(n: int, rng: np.random.Generator) -> np.ndarray:
    u, v = rng.uniform(0, 2 * np.pi, (2, n))
    return np.stack([(1 + 0.3 * np.cos(v)) * np.cos(u), (1 + 0.3 * np.cos(v)) * np.sin(u), 0.3 * np.sin(v)], 1)


def test_the_descriptor_ignores_position_rotation_scale_and_density():
    rng = np.random.default_rng(3)
    torus = _torus(3000, rng)
    turned = torus @ quat_to_matrix([0.8, 0.2, -0.5, 0.3]).T * 37.0 + [5.0, -2.0, 9.0]
    assert np.allclose(descriptor(torus, seed=1), descriptor(turned, seed=1), atol=1e-6)
    sparse, dense, box = descriptor(_torus(600, rng)), descriptor(_torus(12000, rng)), descriptor(rng.uniform(
        -1, 1, (3000, 3)) * [1.0, 0.5, 0.2])
    assert np.abs(sparse - dense).mean() < 0.5 * np.abs(dense - box).mean()
    with pytest.raises(ValueError, match="N x 3"):
        descriptor(np.zeros((3, 3)))


def test_the_bundled_prior_loads_offline_without_torch():
    script = ("import sys, numpy as np\n"
              "from inference.reconstruct.family_prior.classifier import bundled_prior\n"
              "p = bundled_prior().probabilities(np.random.default_rng(0).normal(size=(500, 3)))\n"
              "assert abs(sum(p.values()) - 1) < 1e-6, p\n"
              "assert 'torch' not in sys.modules\n"
              "print(next(iter(p)))\n")
    env = {"PYTHONPATH": str(ROOT), "HF_HUB_OFFLINE": "1", "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() in BY_NAME
    prior = bundled_prior()
    assert WEIGHTS.stat().st_size < 200_000 and set(prior.families) <= set(BY_NAME)
    assert prior.record["figures"]["test"]["top1"] > 0.8  # what its card says it reached


def test_a_file_that_is_not_a_prior_is_named(tmp_path):
    with pytest.raises(PriorError, match="no family prior"):
        read_prior(tmp_path / "missing.safetensors")
    bad = tmp_path / "bad.safetensors"
    bad.write_bytes(b"not a safetensors file")
    with pytest.raises(PriorError, match="bad.safetensors"):
        read_prior(bad)


def test_the_plan_asks_likely_families_first_and_confirms_only_near_the_floor():
    plan = PriorPlan({"array": 0.7, "boolean": 0.2, "primitive": 0.06, "translation": 0.04})
    first, likely, rest = plan.stages(["box", "cylinder"], ["translation", "boolean", "array", "loop", "utensil"])
    assert first == ["box", "cylinder"] and likely == ["array", "boolean"]
    assert rest == ["translation", "loop", "utensil"]
    assert not plan.confirmed(first, 1.0, 1.0)  # array and boolean are likely and not asked yet
    assert plan.confirmed(first + likely, CONFIRM_FLOOR * 0.99, 1.0)
    assert not plan.confirmed(first + likely, CONFIRM_FLOOR * 1.01, 1.0)
    assert not plan.confirmed(first + likely, 0.0, 0.0)  # no floor measured: nothing is confirmed
    assert ASK_P > 0.04
    assert plan_for(np.zeros((3, 3)), seed=0) is None  # too few points to describe: every family is asked
    assert set(plan_for(np.random.default_rng(0).normal(size=(200, 3)), seed=0).probabilities) <= set(BY_NAME)


@pytest.mark.worker
def test_the_top_family_matches_the_generator_on_held_out_parts(held_out):
    prior = bundled_prior()
    tops = [list(prior.probabilities(s.points)) for s in held_out]
    labels = [family_label(s.name, s.code) for s in held_out]
    top1 = np.mean([t[0] == y for t, y in zip(tops, labels, strict=True)])
    top2 = np.mean([y in t[:2] for t, y in zip(tops, labels, strict=True)])
    assert len(held_out) >= 20
    assert top1 >= TOP1_RATE and top2 >= TOP2_RATE, (top1, top2)


@pytest.mark.worker
@pytest.mark.parametrize("generator, seed", [("primitive", 910004), ("translation", 910005), ("array", 910006)])
def test_the_search_with_the_prior_keeps_the_family_of_the_full_search(pool, generator, seed):
    sample = synthesize("part", [(generator, seed)], pool.map, n_points=4096)[0]
    full = fit_part(sample.points, sample.normals, budget_s=1.0, pool=pool, family_prior=False)
    with_prior = fit_part(sample.points, sample.normals, budget_s=1.0, pool=pool, family_prior=True)
    family = {p: f.name for f in BY_NAME.values() for p in f.proposers} | {"box": "primitive"}
    assert family[with_prior[0].family] == family[full[0].family]
    assert with_prior[0].cd <= 1.5 * full[0].cd
