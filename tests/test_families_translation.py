"""Translation proposer: a swept tube recovers its path, and synthesized sweeps come back close to the input."""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks.proposers import best_proposal, ground_truth, synthesized
from inference.reconstruct.families import translation
from inference.reconstruct.families.base import part_cloud
from inference.reconstruct.geometry.skeleton import point_to_polyline, resample
from inference.reconstruct.sweeps import sections as sweep_sections
from inference.reconstruct.sweeps import skeleton as sweep_skeleton
from inference.synthesis.codegen import N, PartCalls, call

PATH = np.array([[-0.45, -0.3, 0.0], [-0.1, 0.05, 0.1], [0.2, 0.0, -0.15], [0.42, 0.3, 0.0]])
RADIUS = 0.04


def _tube(executor, section: list) -> object:
    part = PartCalls("tube", section + [call("create_curve", name=N(), profile_name=N("section"), control_points=PATH,
                                         handle_type=[1] * 8, thickness=0.0, fill_caps="both")])
    return ground_truth(executor, part, normalise=False)


@pytest.fixture(scope="module")
def tube(executor):
    return _tube(executor, [call("create_circle", name=N("section"), radius=RADIUS, center="MEDIAN")])


def test_swept_tube_recovers_its_path(tube):
    rng = np.random.default_rng(0)
    p, n = part_cloud(tube.points, tube.normals, translation.MAX_POINTS, rng)
    sk = sweep_skeleton.recentre(p, sweep_skeleton.skeleton(p, n, sweep_skeleton.medial_curve(p, n, rng)))
    assert not sk.closed
    truth = resample(PATH, 200)
    to_fit, _ = point_to_polyline(truth, sk.curve)
    to_truth, _ = point_to_polyline(sk.curve, truth)
    # On the path to a tenth of the tube radius on average, within 0.75 radius at the (rounded) corners.
    assert to_fit.mean() < 0.1 * RADIUS and to_truth.mean() < 0.1 * RADIUS
    assert max(to_fit.max(), to_truth.max()) < 0.75 * RADIUS
    assert np.linalg.norm(sk.curve[0] - PATH[0]) < RADIUS or np.linalg.norm(sk.curve[0] - PATH[-1]) < RADIUS


def test_swept_tube_program_matches(executor, tube):
    props = translation.propose(tube.points, tube.normals, np.random.default_rng(0))
    assert props and all("create_curve(name='part', profile_name='part_section'" in p.code for p in props)
    best = best_proposal(executor, tube, props)
    assert best is not None and "circle section" in best.proposal.note
    assert best.cd < 2e-4
    assert best.iou > 0.8


def test_rectangle_section_is_recognised(executor):
    gt = _tube(executor, [call("create_rectangle", name=N("section"), width=0.12, length=0.04)])
    best = best_proposal(executor, gt, translation.propose(gt.points, gt.normals, np.random.default_rng(0)))
    # A thin (0.04) plank: the 32³ IoU is coarse for it, the CD is the sharper check.
    assert best is not None and best.cd < 4e-4 and best.iou > 0.5


# Measured (benchmarks/proposers.py, seeds 0-19): IoU mean 0.70, CD median 4.4e-4.
@pytest.mark.parametrize("seed", [0, 2, 5, 13])
def test_synthesized_sweeps_fit(executor, seed):
    gt = synthesized(executor, "translation", seed)
    best = best_proposal(executor, gt, translation.propose(gt.points, gt.normals, np.random.default_rng(seed)))
    assert best is not None
    assert best.cd < 1.5e-3
    assert best.iou > 0.6


def _calls(code: str) -> dict[str, dict]:
    """Keyword arguments of each call in ``code`` by function name (the last call of a name wins)."""
    import ast

    return {node.func.id: {kw.arg: ast.literal_eval(kw.value) for kw in node.keywords}
            for node in ast.walk(ast.parse(code)) if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)}


def _radius_along(knots: np.ndarray, radii: np.ndarray, section: float, at: np.ndarray) -> np.ndarray:
    """Section radius of a swept polyline (radii linear between knots) at the feet of points ``at``."""
    _, s = point_to_polyline(at, knots)
    knot_s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(knots, axis=0), axis=1))])
    return section * np.interp(s, knot_s, radii)


def test_polyline_tube_of_varying_radius_recovers_path_and_radius(executor):
    radii = [0.7, 1.5, 0.9, 1.3]
    part = PartCalls("tube", [call("create_circle", name=N("section"), radius=RADIUS, center="MEDIAN"),
                              call("create_curve", name=N(), profile_name=N("section"), control_points=PATH,
                                   points_radius=radii, handle_type=[1] * 8, thickness=0.0, fill_caps="both")])
    gt = ground_truth(executor, part, normalise=False)
    props = [p for p in translation.propose(gt.points, gt.normals, np.random.default_rng(0))
             if "VECTOR" in p.note and "circle section" in p.note]
    best = best_proposal(executor, gt, props)
    assert best is not None and best.iou > 0.8
    args = _calls(best.proposal.code)
    knots = np.array(args["create_curve"]["control_points"])
    fitted = np.array(args["create_curve"]["points_radius"])
    # the corners: every true knot within a radius of a fitted one
    assert all(np.linalg.norm(knots - k, axis=1).min() < 1.5 * RADIUS for k in PATH)
    # the section radius along the path within 15 % of the truth, away from the caps
    along = resample(PATH, 60)[5:-5]
    truth = _radius_along(PATH, np.array(radii), RADIUS, along)
    got = _radius_along(knots, fitted, args["create_circle"]["radius"], along)
    assert np.abs(got / truth - 1).max() < 0.15


def _arc_tube(executor, section: list, thickness: float = 0.0, caps: str = "both"):
    ends = [[0.45, 0.0, 0.0], [0.0, 0.3, 0.1], [-0.45, 0.0, 0.2]]
    part = PartCalls("arc", section + [call("create_arc_by_3Dpoints", name=N(), profile_name=N("section"),
                                            control_points=ends, points_radius=[1.3, 0.8], thickness=thickness,
                                            fill_caps=caps)])
    return ground_truth(executor, part, normalise=False), np.array(ends)


def test_arc_swept_tube_recovers_its_circle(executor):
    gt, ends = _arc_tube(executor, [call("create_circle", name=N("section"), radius=0.05, center="MEDIAN")])
    props = translation.propose(gt.points, gt.normals, np.random.default_rng(0))
    arcs = [p for p in props if "circular arc" in p.note]
    assert arcs
    best = best_proposal(executor, gt, props)
    assert best is not None and "circular arc" in best.proposal.note and best.iou > 0.85
    fitted = np.array(_calls(best.proposal.code)["create_arc_by_3Dpoints"]["control_points"])
    truth = sweep_skeleton.arc_skeleton(ends[::-1])  # the call runs from its third point to its first
    d, _ = point_to_polyline(sweep_skeleton.arc_skeleton(fitted[::-1]).curve, truth.curve)
    assert d.max() < 0.03
    # the taper keeps its direction and size: radii[0] belongs to the third point, 1.3 / 0.8 at the truth's
    radii = _calls(best.proposal.code)["create_arc_by_3Dpoints"]["points_radius"]
    big, small = (radii[0], radii[1]) if np.linalg.norm(fitted[2] - ends[2]) < 0.05 else (radii[1], radii[0])
    assert abs(big / small / (1.3 / 0.8) - 1) < 0.15


def test_arc_strip_gets_its_thickness(executor):
    arc = [[0.06, 0.0, 0.0], [0.0, 0.06, 0.0], [-0.06, 0.0, 0.0]]
    gt, _ = _arc_tube(executor, [call("create_arc_by_3Dpoints", name=N("section"), control_points=arc)],
                      thickness=0.02, caps="none")
    best = best_proposal(executor, gt, translation.propose(gt.points, gt.normals, np.random.default_rng(0)))
    assert best is not None and "arc strip" in best.proposal.note
    path = _calls(best.proposal.code)["create_arc_by_3Dpoints"]
    assert abs(path["thickness"] - 0.02) < 0.006
    assert best.iou > 0.6


def test_polygon_section_keeps_its_corners(executor):
    # A hexagonal bar along a straight path (at a polyline's sharp corners the sweep mitres the section).
    part = PartCalls("bar", [call("create_polygon", name=N("section"), sides=6, radius=0.06),
                             call("create_curve", name=N(), profile_name=N("section"),
                                  control_points=[[-0.4, -0.2, 0.1], [0.4, 0.25, -0.1]], points_radius=[1.0, 1.0],
                                  handle_type=[1] * 4, thickness=0.0, fill_caps="both")])
    gt = ground_truth(executor, part, normalise=False)
    best = best_proposal(executor, gt, translation.propose(gt.points, gt.normals, np.random.default_rng(0)))
    assert best is not None and "polygon section" in best.proposal.note and best.iou > 0.85
    profile = next(c for c in best.proposal.code.splitlines() if c.startswith("create_curve(name='part_section'"))
    corners = np.array(_calls(profile)["create_curve"]["control_points"])[:, :2]
    assert len(corners) == 6
    # a regular hexagon: the corners at the polygon's radius, 60 degrees apart
    assert np.abs(np.linalg.norm(corners - corners.mean(axis=0), axis=1) / 0.06 - 1).max() < 0.08
    turns = np.diff(np.unwrap(np.arctan2(*(corners - corners.mean(axis=0)).T[::-1])))
    assert np.abs(np.abs(np.degrees(turns)) - 60).max() < 6


def test_section_calls_find_polygons_not_circles():
    rng = np.random.default_rng(3)
    for sides in (3, 4, 5, 7):
        a = 2 * np.pi * np.arange(sides) / sides + 0.3
        v = 0.1 * np.stack([np.cos(a), np.sin(a)], axis=1)
        k, t = rng.integers(0, sides, 2000), rng.random(2000)
        q = v[k] + (np.roll(v, -1, axis=0)[k] - v[k]) * t[:, None]
        corners = sweep_sections.polygon_corners(sweep_sections._outline(q, 48), q)
        assert corners is not None and len(corners) == sides
        assert np.linalg.norm(corners[:, None] - v[None], axis=2).min(axis=1).max() < 0.004
    angle = rng.random(2000) * 2 * np.pi
    circle = 0.1 * np.stack([np.cos(angle), np.sin(angle)], axis=1)
    assert sweep_sections.section_calls(circle)[0][1] == "circle"


def _capped_tube(executor, caps: str):
    part = PartCalls("tube", [call("create_circle", name=N("section"), radius=0.06, center="MEDIAN"),
                              call("create_curve", name=N(), profile_name=N("section"), control_points=PATH,
                                   handle_type=[1] * 8, thickness=0.0, fill_caps=caps)])
    return ground_truth(executor, part, normalise=False)


@pytest.mark.parametrize("caps", ["both", "none", "end"])
def test_sweep_caps_follow_the_points(executor, caps):
    """A closed section's sweep is capped where the input has a cap and open where it is an open tube's
    rim; the capped end of a one-cap tube is the end the cap's points are at."""
    gt = _capped_tube(executor, caps)
    rng = np.random.default_rng(0)
    p, n = part_cloud(gt.points, gt.normals, translation.MAX_POINTS, rng)
    sk = sweep_skeleton.recentre(p, sweep_skeleton.skeleton(p, n, sweep_skeleton.medial_curve(p, n, rng)))
    q, s = sweep_skeleton.section_points(p, sk)
    readings = translation.cap_options(n, q, s, sk, float(np.median(np.linalg.norm(q, axis=1))))
    assert len(readings) == 1
    start_at_first = np.linalg.norm(sk.curve[0] - PATH[0]) < np.linalg.norm(sk.curve[-1] - PATH[0])
    start, end = readings[0] if start_at_first else readings[0][::-1]
    assert (start, end) == {"both": (True, True), "none": (False, False), "end": (False, True)}[caps]
    props = translation.propose(gt.points, gt.normals, np.random.default_rng(0), open_ends=True)
    best = best_proposal(executor, gt, props)
    assert best is not None and best.iou > 0.8
    args = _calls(best.proposal.code)["create_curve"]
    if caps == "end":
        assert args["fill_caps"] in ("start", "end")
        knots = np.array(args["control_points"])
        capped = knots[0] if args["fill_caps"] == "start" else knots[-1]
        assert np.linalg.norm(capped - PATH[-1]) < 0.06
    else:
        assert args["fill_caps"] == caps


def test_part_of_an_object_keeps_its_sweeps_closed(executor):
    """Without ``open_ends`` (a part cut out of an object, whose bare end meets another part) every sweep of a
    closed section is capped at both ends, even where the points show an open rim; bridges fill both loops."""
    from inference.reconstruct.families import bridge_loop

    gt = _capped_tube(executor, "none")
    for proposer in (translation.propose, bridge_loop.propose):
        calls = [_calls(p.code) for p in proposer(gt.points, gt.normals, np.random.default_rng(0))]
        caps = [args[f]["fill_caps"] for args in calls for f in ("create_curve", "bridge_edge_loops")
                if f in args and "fill_caps" in args[f] and args[f].get("closed") is not True]
        assert caps and set(caps) == {"both"}
    opened = bridge_loop.propose(gt.points, gt.normals, np.random.default_rng(0), open_ends=True)
    assert {_calls(p.code)["bridge_edge_loops"]["fill_caps"] for p in opened} == {"none"}


def test_arc_sweep_caps_the_end_its_points_cap(executor):
    """create_arc_by_3Dpoints runs from its third point: 'start' caps that one, 'end' the first."""
    gt, ends = _arc_tube(executor, [call("create_circle", name=N("section"), radius=0.05, center="MEDIAN")],
                         caps="start")
    props = [p for p in translation.propose(gt.points, gt.normals, np.random.default_rng(0), open_ends=True)
             if "circular arc" in p.note]
    best = best_proposal(executor, gt, props)
    assert best is not None and best.iou > 0.8
    args = _calls(best.proposal.code)["create_arc_by_3Dpoints"]
    assert args["fill_caps"] in ("start", "end")
    knots = np.array(args["control_points"])
    capped = knots[2] if args["fill_caps"] == "start" else knots[0]
    assert np.linalg.norm(capped - ends[2]) < 0.05
