"""Fill-grid proposer: synthesized panels come back as grid-filled outlines with their thickness."""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks.proposers import HEADER, best_proposal, ground_truth, synthesized
from inference.reconstruct.families import fill_grid
from inference.synthesis.codegen import N, PartCalls, call


# Measured (benchmarks/proposers.py, seeds 0-19): IoU 0.86-0.98 (mean 0.93), CD 1.0e-4-3.8e-4.
@pytest.mark.parametrize("seed", [0, 2, 5, 7])
def test_synthesized_panels_fit(executor, seed):
    gt = synthesized(executor, "fill_grid", seed)
    props = fill_grid.propose(gt.points, gt.normals, np.random.default_rng(seed))
    assert props and all("fill_grid(name='part'" in p.code for p in props)
    best = best_proposal(executor, gt, props)
    assert best is not None and best.iou > 0.85 and best.cd < 5e-4


def test_thickness_is_measured(executor):
    outline = [[-0.5, -0.3, 0.0], [0.5, -0.3, 0.0], [0.5, 0.3, 0.0], [-0.5, 0.3, 0.0]]
    part = PartCalls("panel", [call("create_curve", name=N(), control_points=outline, handle_type=[1] * 8, closed=True),
                          call("fill_grid", name=N(), thickness=0.05)])
    gt = ground_truth(executor, part, normalise=False)
    props = fill_grid.propose(gt.points, gt.normals, np.random.default_rng(0))
    assert all("thickness=0.05" in p.code or "thickness=0.049" in p.code for p in props)
    best = best_proposal(executor, gt, props)
    assert best is not None and "corners" in best.proposal.note and best.iou > 0.9


def test_solids_are_not_panels(executor):
    gt = ground_truth(executor, PartCalls("ball", [call("create_primitive", name=N(), primitive_type="uv_sphere",
                                                   scale=[0.5, 0.4, 0.3])]))
    assert fill_grid.propose(gt.points, gt.normals, np.random.default_rng(0)) == []


def _closed(result) -> bool:
    """Every edge of each executed part (positions welded) borders exactly two faces."""
    for part in result.parts.values():
        _, inverse = np.unique(part.vertices.astype(np.float32), axis=0, return_inverse=True)
        welded = inverse.reshape(-1)[part.faces]
        edges = np.sort(welded[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
        _, counts = np.unique(edges[edges[:, 0] != edges[:, 1]], axis=0, return_counts=True)
        if len(counts) == 0 or not np.all(counts == 2):
            return False
    return True


def test_a_thick_plate_comes_back_closed_with_its_thickness(executor):
    outline = [[-0.5, -0.3, 0.0], [0.5, -0.3, 0.0], [0.5, 0.3, 0.0], [-0.5, 0.3, 0.0]]
    part = PartCalls("panel", [call("create_curve", name=N(), control_points=outline, handle_type=[1] * 8, closed=True),
                               call("fill_grid", name=N(), thickness=0.04)])
    gt = ground_truth(executor, part, normalise=False)
    for prop in fill_grid.propose(gt.points, gt.normals, np.random.default_rng(0)):
        run = executor.run(HEADER + "\n" + prop.code)
        assert run.ok and _closed(run), prop.note
        z = np.concatenate([p.vertices[:, 2] for p in run.parts.values()])
        assert abs((z.max() - z.min()) - 0.04) < 0.006 and abs(z.min() - gt.vertices[:, 2].min()) < 0.004


@pytest.mark.parametrize("up", [1.0, -1.0])
def test_one_face_of_a_solid_becomes_a_closed_slab_behind_it(executor, up):
    """Points of one face only (the top or bottom of a box), normals all one way: a closed slab behind it."""
    rng = np.random.default_rng(3)
    pts = np.column_stack([rng.uniform(-0.4, 0.4, 1500), rng.uniform(-0.25, 0.25, 1500), np.full(1500, 0.2)])
    nrm = np.tile([0.0, 0.0, up], (1500, 1))
    props = fill_grid.propose(pts, nrm, np.random.default_rng(0))
    assert props
    for prop in props:
        run = executor.run(HEADER + "\n" + prop.code)
        assert run.ok and _closed(run), prop.note
        z = np.concatenate([p.vertices[:, 2] for p in run.parts.values()])
        face, back = (z.max(), z.min()) if up > 0 else (z.min(), z.max())
        assert abs(face - 0.2) < 1e-3  # the slab's face lies on the points
        assert 2e-3 < up * (face - back) < 0.05  # and it grows behind them, a few spacings thick


def test_a_whole_shape_sheet_stays_an_open_sheet(executor):
    """The same one-faced points as the whole shape (a single part): the sheet itself, on the points."""
    rng = np.random.default_rng(3)
    pts = np.column_stack([rng.uniform(-0.4, 0.4, 1500), rng.uniform(-0.25, 0.25, 1500), np.full(1500, 0.2)])
    props = fill_grid.propose(pts, np.tile([0.0, 0.0, 1.0], (1500, 1)), np.random.default_rng(0), open_ends=True)
    assert props
    for prop in props:
        run = executor.run(HEADER + "\n" + prop.code)
        assert run.ok and not _closed(run), prop.note
        z = np.concatenate([p.vertices[:, 2] for p in run.parts.values()])
        assert np.ptp(z) < 1e-4 and abs(z.mean() - 0.2) < 1e-3
