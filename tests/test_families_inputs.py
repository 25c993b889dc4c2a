"""Every analytic proposer of the harder families takes odd input without raising and without proposals."""

from __future__ import annotations

import numpy as np
import pytest

from inference.reconstruct.families import PROPOSERS
from inference.reconstruct.families.base import Proposal

FAMILIES = ("revolution", "translation", "bridge_loop", "array", "boolean", "fill_grid", "utensil", "loop")
# the families a proposer's programs may belong to beyond its own name (a boolean's base alone is a primitive)
EMITS = {"boolean": {"box", "cylinder", "sphere", "cone", "torus"}, "utensil": {"spoon", "fork"},
         "loop": {"translation"}}
rng0 = np.random.default_rng(0)
ODD = {
    "empty": (np.zeros((0, 3)), None),
    "one point": (np.zeros((1, 3)), None),
    "all nan": (np.full((500, 3), np.nan), None),
    "one place": (np.ones((500, 3)), None),
    "wrong shape": (np.zeros((10, 2)), None),
}
SHAPES = {
    "collinear": (np.outer(np.linspace(0, 1, 500), [1.0, 2.0, 3.0]), None),
    "flat square": (np.concatenate([rng0.uniform(-0.5, 0.5, (500, 2)), np.zeros((500, 1))], axis=1), None),
    "noise ball": (rng0.normal(size=(2000, 3)) * 0.3, None),
    "normals of another cloud": (rng0.normal(size=(500, 3)), np.ones((3, 3))),
    "zero normals": (rng0.normal(size=(500, 3)), np.zeros((500, 3))),
}


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("case", sorted(ODD))
def test_odd_input_gives_no_proposal(family, case):
    points, normals = ODD[case]
    assert PROPOSERS[family](points, normals, np.random.default_rng(0)) == []


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("case", sorted(SHAPES))
def test_degenerate_shapes_never_raise(family, case):
    points, normals = SHAPES[case]
    out = PROPOSERS[family](points, normals, np.random.default_rng(0))
    assert isinstance(out, list) and all(isinstance(p, Proposal) and p.family in {family} | EMITS.get(family, set())
                                       for p in out)
    for p in out:
        compile(p.code, family, "exec")
        assert "name='part'" in p.code


def test_principal_axes_of_a_single_point_are_finite():
    from inference.reconstruct.geometry.frames import principal_axes

    with np.errstate(all="raise"):
        c, axes, variances = principal_axes(np.array([[0.5, -1.0, 2.0]]))
    assert np.allclose(c, [0.5, -1.0, 2.0]) and np.isfinite(axes).all() and np.allclose(variances, 0)
    assert np.isclose(np.linalg.det(axes), 1.0)
