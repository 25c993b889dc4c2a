"""The engine runs with one OpenBLAS thread and gives the caller's setting back."""

from __future__ import annotations

import numpy as np
import pytest

from inference.reconstruct.blas import _openblas, single_blas_thread


def _threads() -> list[int]:
    return [int(getter()) for _, getter in _openblas()]


def test_one_thread_inside_and_the_setting_restored_after():
    np.linalg.solve(np.eye(3), np.ones(3))  # numpy's BLAS is loaded
    if not _openblas():
        pytest.skip("no OpenBLAS in this process")
    for setter, _ in _openblas():
        setter(2)
    with single_blas_thread():
        assert _threads() == [1] * len(_threads())
        with single_blas_thread():  # nested: still one, and the outer block restores
            pass
        assert _threads() == [1] * len(_threads())
        x = np.linalg.solve(np.diag([2.0, 4.0, 8.0]), np.ones(3))
    assert np.allclose(x, [0.5, 0.25, 0.125])
    assert _threads() == [2] * len(_threads())
