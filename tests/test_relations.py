"""Congruent parts share their sizes, verified by execution."""

from __future__ import annotations

import pytest
from executed_clouds import executed_cloud

from inference.reconstruct import relations
from inference.reconstruct.pools import make_pool
from inference.reconstruct.relations import share_sizes
from shape_api.program import call_sites

pytestmark = pytest.mark.worker


def _leg(x: float, z: float, radius: float, half_height: float, name: str = "leg") -> str:
    return (f"create_primitive(name='{name}', primitive_type='cylinder', location=[{x}, 0.0, {z}], "
            f"scale=[{radius}, {radius}, {half_height}], rotation=[0.7071068, 0.7071068, 0.0, 0.0])\n")


def _scales(code: str) -> list[float]:
    site = next(s for s in call_sites(code) if s.func == "create_primitive")
    return [lit.value for lit in site.literals if lit.arg == "scale"]


@pytest.fixture(scope="module")
def pool():
    with make_pool(1) as p:
        yield p


def test_four_legs_fitted_apart_share_one_size(pool):
    truth = [_leg(x, z, 0.02, 0.4) for x, z in ((-0.3, -0.2), (0.3, -0.2), (-0.3, 0.2), (0.3, 0.2))]
    points = [executed_cloud(pool, code, 600, seed=i)[0] for i, code in enumerate(truth)]
    fitted = [_leg(x, z, r, h) for (x, z), r, h in zip(((-0.3, -0.2), (0.3, -0.2), (-0.3, 0.2), (0.3, 0.2)),
                                                       (0.0203, 0.0198, 0.0201, 0.0196), (0.404, 0.397, 0.401, 0.398),
                                                       strict=True)]
    shared = share_sizes(fitted, points, pool)
    sizes = {tuple(_scales(code)) for code in shared}
    assert len(sizes) == 1
    radius, _, height = sizes.pop()
    assert abs(radius - 0.02) < 5e-4 and abs(height - 0.4) < 5e-3


def test_a_box_written_in_another_axis_order_keeps_its_own_order(pool):
    a = "create_primitive(name='a', primitive_type='cube', location=[0.0, 0.0, 0.0], scale=[0.1, 0.3, 0.2])\n"
    b = "create_primitive(name='b', primitive_type='cube', location=[1.0, 0.0, 0.0], scale=[0.29, 0.205, 0.1])\n"
    points = [executed_cloud(pool, a, 600)[0], executed_cloud(pool, b, 600)[0]]
    out = share_sizes([a, b], points, pool)
    assert _scales(out[0]) == pytest.approx([0.1, 0.295, 0.2025])
    assert _scales(out[1]) == pytest.approx([0.295, 0.2025, 0.1])


def test_parts_of_different_sizes_or_kinds_stay_as_they_are(pool):
    small, big = _leg(0.0, 0.0, 0.02, 0.2), _leg(0.5, 0.0, 0.02, 0.4)
    box = "create_primitive(name='c', primitive_type='cube', location=[0.0, 0.0, 0.0], scale=[0.02, 0.02, 0.4])\n"
    points = [executed_cloud(pool, code, 400)[0] for code in (small, big, box)]
    assert share_sizes([small, big, box], points, pool) == [small, big, box]


def test_a_shared_size_that_no_longer_fits_is_refused(pool, monkeypatch):
    # With a wide tolerance a thin and a thick leg are grouped; their mean radius fits neither, so the execution
    # check keeps both as they were.
    monkeypatch.setattr(relations, "SIZE_TOLERANCE", 0.5)
    thin, thick = _leg(0.0, 0.0, 0.02, 0.4), _leg(0.5, 0.0, 0.04, 0.4)
    points = [executed_cloud(pool, code, 3000)[0] for code in (thin, thick)]
    assert relations._congruent([thin, thick]) == [[1, 0]]
    assert share_sizes([thin, thick], points, pool) == [thin, thick]
