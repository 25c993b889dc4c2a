import numpy as np
import pytest

from inference.part_order import characteristic_cells, part_order


def box(lo, hi, n=200, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(lo, hi, size=(n, 3))


def test_bottom_to_top_then_left_to_right_then_front_to_back():
    top = box([-1, 0.8, -1], [1, 1, 1])
    leg_right = box([0.7, -1, 0.0], [0.9, 0.8, 0.2])
    leg_left = box([-0.9, -1, 0.0], [-0.7, 0.8, 0.2])
    leg_left_back = box([-0.9, -1, -0.9], [-0.7, 0.8, -0.7])
    shelf = box([-1, 0.0, -1], [1, 0.1, 1])
    parts = [top, leg_right, leg_left, shelf, leg_left_back]
    order = part_order(parts)
    # Legs first (lowest), left before right; the two left legs share x, so the smaller z comes first.
    assert order == [4, 2, 1, 3, 0]


def test_key_is_lowest_cell_with_tie_breaks():
    # A diagonal part: its lowest cell is at the far right; a second part is low only on its left end.
    a = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    b = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 1.0]])
    cells = characteristic_cells([a, b], grid=4, bounds=([0, 0, 0], [1, 1, 1]))
    assert cells == [(0, 3, 0), (0, 0, 3)]
    assert part_order([a, b], grid=4, bounds=([0, 0, 0], [1, 1, 1])) == [1, 0]


def test_union_bbox_versus_given_bounds():
    a = np.array([[0.0, 0.0, 0.0], [0.1, 0.1, 0.1]])
    b = np.array([[0.0, 0.2, 0.0]])
    # Over their own union bbox the parts fall in different Y cells ...
    assert characteristic_cells([a, b], grid=32)[1][0] == 31
    # ... while inside a much larger given box they share the bottom cell and keep input order.
    big = ([-100, -100, -100], [100, 100, 100])
    assert characteristic_cells([a, b], grid=32, bounds=big) == [(16, 16, 16)] * 2
    assert part_order([b, a], grid=32, bounds=big) == [0, 1]


def test_flat_extent_and_empty_list():
    flat = [np.array([[0.0, 0.0, 0.0]]), np.array([[1.0, 0.0, 0.0]])]
    assert part_order(flat) == [0, 1]
    assert part_order(flat[::-1]) == [1, 0]
    assert part_order([]) == []


def test_bad_input_names_part():
    with pytest.raises(ValueError, match="part 1"):
        part_order([np.zeros((3, 3)), np.zeros((3, 2))])
    with pytest.raises(ValueError, match="grid"):
        part_order([np.zeros((3, 3))], grid=0)
