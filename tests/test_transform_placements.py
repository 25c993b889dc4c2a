"""Adjacent placements of one object merged into one ``transform_object`` call build the same mesh."""

from __future__ import annotations

import numpy as np
import pytest

from shape_api.program import HEADER
from shape_api.transform.placements import merged_placements

SWEEP = """\
create_circle(name='section', radius=0.05, center='MEDIAN')
create_curve(name='rail', profile_name='section', control_points=[[0.0, 0.0, 0.0], [0.3, 0.1, 0.0],
             [0.5, 0.4, 0.1]], points_radius=[1.0, 0.8, 1.2], handle_type=[1, 1, 1, 1, 1, 1], closed=False,
             thickness=0.0, fill_caps='both')
# placed, not rewritten: the first motion
transform_object('rail', location=[0.0, 0.0, 22.5], rotation=[1.0, 1.0, 0.0, 0.0], scale=3.0)
# placed, not rewritten: the second motion
transform_object(name='rail', location=[0.32, -0.65, -0.29], rotation=[0.2, 0.1, 0.9, -0.3], scale=0.5)
"""


def test_two_placements_of_one_object_become_one():
    merged = merged_placements(SWEEP)
    assert merged.count("transform_object(") == 1
    assert merged.count("# placed, not rewritten") == 1  # the first run's comment stays, the later ones go
    assert "create_curve(name='rail'" in merged


@pytest.mark.worker
def test_the_merged_placement_builds_the_same_mesh(pool):
    before, after = pool.map([HEADER + SWEEP, HEADER + merged_placements(SWEEP)])
    assert before.ok and after.ok, (before.error, after.error)
    a, b = before.parts["rail"], after.parts["rail"]
    assert np.allclose(a.vertices, b.vertices, atol=1e-5 * np.ptp(a.vertices, axis=0).max())


@pytest.mark.parametrize("code", [
    "transform_object('a', location=[1.0, 0.0, 0.0])\ntransform_object('b', location=[1.0, 0.0, 0.0])\n",
    "transform_object('a', location=[1.0, 0.0, 0.0])\nx = 1\ntransform_object('a', location=[1.0, 0.0, 0.0])\n",
    "transform_object('a', matrix=[1.0] * 16)\ntransform_object('a', location=[1.0, 0.0, 0.0])\n",
    "transform_object(['a', 'b'], scale=2.0)\ntransform_object(['a', 'b'], scale=2.0)\n",
])
def test_other_objects_statements_between_and_other_forms_are_left_alone(code):
    assert merged_placements(code) == code
