"""Bridge-loop proposer: loops sliced along the skeleton rebuild a hand-written and synthesized bridges."""

from __future__ import annotations

import ast

import numpy as np
import pytest

from benchmarks.proposers import best_proposal, ground_truth, synthesized
from inference.reconstruct.families import bridge_loop
from inference.synthesis.codegen import N, PartCalls, call
from shape_api.transform.rotations import matrix_to_quat, quat_to_matrix

UP = [0.7071, -0.7071, 0.0, 0.0]  # local Z onto world +Y


def test_three_circles_bridged(executor):
    loops = [call("create_circle", name=N(f"loop{k}"), radius=r, location=[0.0, y, 0.0], rotation=UP)
             for k, (r, y) in enumerate([(0.3, -0.5), (0.18, 0.0), (0.25, 0.5)], 1)]
    bridge = call("bridge_edge_loops", name=N(), profile_name=[N("loop1"), N("loop2"), N("loop3")],
                  number_cuts=8, fill_caps="both")
    part = PartCalls("vase", loops + [bridge])
    gt = ground_truth(executor, part, normalise=False)
    props = bridge_loop.propose(gt.points, gt.normals, np.random.default_rng(0))
    assert props and all("bridge_edge_loops(name='part'" in p.code for p in props)
    best = best_proposal(executor, gt, props)
    # Measured: IoU 0.82, CD 9.8e-4 (the end loops come out a little small: the caps' points pull them in).
    assert best is not None and best.iou > 0.75 and best.cd < 1.5e-3


# Measured: these seeds IoU 0.80-0.83, CD 4-5e-4 (benchmarks/proposers.py gives the 20-seed figures).
@pytest.mark.parametrize("seed", [0, 5, 14])
def test_synthesized_bridges_fit(executor, seed):
    gt = synthesized(executor, "bridge_loop", seed)
    best = best_proposal(executor, gt, bridge_loop.propose(gt.points, gt.normals, np.random.default_rng(seed)))
    assert best is not None and best.iou > 0.7 and best.cd < 1e-3


def _tilted(axis, angle: float) -> list[float]:
    """UP turned by ``angle`` about world ``axis`` (w, x, y, z)."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    turn = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
    return [float(v) for v in matrix_to_quat(turn @ quat_to_matrix(np.array(UP)))]


def test_tilted_end_loops_are_the_caps(executor):
    # Two loops, the first tilted 20 degrees off the path: its cap is found in its own plane.
    tilt = _tilted([1.0, 0.0, 0.0], np.radians(20))
    loops = [call("create_circle", name=N("loop1"), radius=0.3, location=[0.0, -0.5, 0.0], rotation=tilt),
             call("create_polygon", name=N("loop2"), sides=6, radius=0.25, location=[0.1, 0.5, 0.0], rotation=UP)]
    bridge = call("bridge_edge_loops", name=N(), profile_name=[N("loop1"), N("loop2")], number_cuts=6,
                  fill_caps="both")
    gt = ground_truth(executor, PartCalls("bridge", loops + [bridge]), normalise=False)
    props = bridge_loop.propose(gt.points, gt.normals, np.random.default_rng(0))
    best = best_proposal(executor, gt, props)
    # Measured: IoU 0.79 (the hexagon's corners come out round), 0.72 with perpendicular end slices.
    assert best is not None and best.iou > 0.75
    truth = quat_to_matrix(np.array(tilt))[:, 2]
    for prop in [best.proposal] + [p for p in props if p.note.startswith("2 loops")]:
        rings = [np.array(ast.literal_eval(c.split(", handle_type")[0]))
                 for c in prop.code.split("control_points=")[1:]]
        tilted = min(rings, key=lambda r: np.linalg.norm(r.mean(axis=0) - [0.0, -0.5, 0.0]))
        normal = np.linalg.svd(tilted - tilted.mean(axis=0))[2][2]
        assert np.degrees(np.arccos(min(abs(normal @ truth), 1.0))) < 5.0, prop.note
        assert np.linalg.norm(tilted.mean(axis=0) - [0.0, -0.5, 0.0]) < 0.03, prop.note


def test_square_section_bridge_keeps_its_corners(executor):
    # Two squares (half side 0.2) along Y, turned 20 degrees about the path to each other.
    loops = [call("create_quad", name=N(f"loop{k}"), control_points=[
        [0.2 * np.cos(a + t) / np.cos(np.pi / 4) * 1.0, y, 0.2 * np.sin(a + t) / np.cos(np.pi / 4)]
        for a in np.pi / 4 + np.arange(4) * np.pi / 2]) for k, (y, t) in enumerate([(-0.5, 0.0), (0.5, 0.0)], 1)]
    bridge = call("bridge_edge_loops", name=N(), profile_name=[N("loop1"), N("loop2")], number_cuts=4,
                  fill_caps="both")
    gt = ground_truth(executor, PartCalls("beam", loops + [bridge]), normalise=False)
    best = best_proposal(executor, gt, bridge_loop.propose(gt.points, gt.normals, np.random.default_rng(0)))
    assert best is not None and best.iou > 0.9
    # the middle of the beam reaches its corners (a rounded section falls short of them by up to 29 %)
    mid = best.vertices[np.abs(best.vertices[:, 1]) < 0.3]
    corner = 0.2 * np.sqrt(2)
    reach = [float(np.max(mid[:, [0, 2]] @ np.array([np.cos(a), np.sin(a)])))
             for a in np.pi / 4 + np.arange(4) * np.pi / 2]
    assert min(reach) > 0.9 * corner
    assert max(reach) < 1.05 * corner
