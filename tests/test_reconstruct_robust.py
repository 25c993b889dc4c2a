"""Reconstruction robustness: degenerate but valid shapes never crash the engine, the budget is a deadline
that holds under CPU load, and self-crossing candidates are not taken."""

from __future__ import annotations

import multiprocessing
import time

import numpy as np
import pytest
from executed_clouds import executed_cloud, executed_mesh

from inference.reconstruct import reconstruct
from inference.reconstruct.decompose.whole import revolved_core
from inference.reconstruct.fit.plausibility import Judge, Welded, crosses_itself, folds, free_form_names
from inference.reconstruct.fit.scoring import Mesh, Scorer
from inference.reconstruct.fit.search import propose, solve
from inference.reconstruct.geometry.neighbourhoods import median_spacing
from inference.reconstruct.inputs.cloud import prepare

POINTS = 3000
BUDGET = 2.0


# ------------------------------------------------------------------------------------ degenerate shapes

def _box(n: int, extents=(1.0, 0.6, 0.4), corners: bool = True, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Area-uniform points on an axis-aligned box with exact face normals (and its 8 exact corners)."""
    rng = np.random.default_rng(seed)
    half = np.asarray(extents, dtype=float) / 2
    areas = np.tile([half[1] * half[2], half[0] * half[2], half[0] * half[1]], 2)
    face = rng.choice(6, n, p=areas / areas.sum())
    axis, sign = face % 3, np.where(face < 3, 1.0, -1.0)
    points = rng.uniform(-1, 1, (n, 3)) * half
    points[np.arange(n), axis] = sign * half[axis]
    normals = np.zeros((n, 3))
    normals[np.arange(n), axis] = sign
    if corners:
        points[:8] = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T * half
    return points, normals


def _rotated(cloud: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    q, _ = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))
    return cloud[0] @ q.T, cloud[1] @ q.T


def _sphere(n: int) -> tuple[np.ndarray, np.ndarray]:
    v = np.random.default_rng(1).normal(size=(n, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    return 0.5 * v, v


def _plate(n: int) -> tuple[np.ndarray, np.ndarray]:
    """A sheet of zero thickness: every point in one plane."""
    rng = np.random.default_rng(2)
    points = np.column_stack([rng.uniform(-1, 1, n), np.zeros(n), rng.uniform(-0.5, 0.5, n)])
    normals = np.tile([0.0, 1.0, 0.0], (n, 1))
    normals[::2] *= -1
    return points, normals


def _hexagonal_prism(n: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(4)
    corners = 0.5 * np.column_stack([np.cos(np.arange(6) * np.pi / 3), np.sin(np.arange(6) * np.pi / 3)])
    m = n // 2
    side, t = rng.integers(0, 6, m), rng.uniform(0, 1, m)
    a, b = corners[side], corners[(side + 1) % 6]
    out = (a + b) / np.linalg.norm(a + b, axis=1, keepdims=True)
    walls = np.column_stack([a + (b - a) * t[:, None], rng.uniform(-0.5, 0.5, m)])
    k = n - m
    r, angle = 0.43 * np.sqrt(rng.uniform(0, 1, k)), rng.uniform(0, 2 * np.pi, k)
    z = np.where(np.arange(k) % 2 == 0, 0.5, -0.5)
    caps = np.column_stack([r * np.cos(angle), r * np.sin(angle), z])
    return (np.concatenate([walls, caps]),
            np.concatenate([np.column_stack([out, np.zeros(m)]), np.column_stack([np.zeros((k, 2)), np.sign(z)])]))


def _mirrored(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Two boxes, one the exact mirror image of the other."""
    p, nrm = _box(n // 2, (0.8, 0.5, 0.3), corners=False)
    p = p + [0.6, 0.0, 0.0]
    flip = np.array([-1.0, 1.0, 1.0])
    return np.concatenate([p, p * flip]), np.concatenate([nrm, nrm * flip])


def _duplicated(n: int) -> tuple[np.ndarray, np.ndarray]:
    p, nrm = _box(n // 4)
    return np.tile(p, (4, 1)), np.tile(nrm, (4, 1))


def _scaled(factor: float):
    def make(n: int) -> tuple[np.ndarray, np.ndarray]:
        p, nrm = _box(n, (1.0, 1.0, 1.0))
        return p * factor, nrm
    return make


def _cereal_box(n: int) -> tuple[np.ndarray, np.ndarray]:
    """A thin box, turned: its two large faces' normal lines are parallel (the singular meeting point)."""
    return _rotated(_box(n, (0.19, 0.065, 0.28), corners=False))


SHAPES = {"box": _box, "rotated box": lambda n: _rotated(_box(n)), "sphere": _sphere, "flat plate": _plate,
          "hexagonal prism": _hexagonal_prism, "mirrored": _mirrored, "duplicated points": _duplicated,
          "cube at 1e-9": _scaled(1e-9), "cube at 1e6": _scaled(1e6), "cereal box": _cereal_box}


def test_the_revolved_core_of_a_turned_thin_box_does_not_raise():
    work = prepare(*_cereal_box(POINTS))
    core = revolved_core(work.points, work.normals, median_spacing(work.points))
    assert core is None or len(core) <= len(work.points)


@pytest.mark.slow
@pytest.mark.worker
@pytest.mark.parametrize("with_normals", [True, False], ids=["normals", "no normals"])
@pytest.mark.parametrize("shape", SHAPES)
def test_a_degenerate_shape_returns_an_executable_program(pool, shape, with_normals):
    points, normals = SHAPES[shape](POINTS)
    result = reconstruct(points, normals if with_normals else None, budget_s=BUDGET, pool=pool)
    assert result.parts and result.code.startswith("import bpy")
    run = pool.map([result.code])[0]
    assert run.ok, run.error
    assert np.isfinite(result.cd)


# ---------------------------------------------------------------------------------------------- deadline

def _spin(stop) -> None:
    while not stop.is_set():
        pass


DEADLINE_BUDGET = 8.0
# the assembly and the last run of the whole program come after the deadline: a fixed allowance for them
# (measured at a load average of 30 on two cores: 1.7 s)
FINAL_RUN_ALLOWANCE = 10.0


@pytest.mark.slow
@pytest.mark.worker
def test_the_budget_is_a_deadline_under_cpu_load(pool):
    points, normals = _hexagonal_prism(16384)  # more work than the budget plans for, even on an idle machine
    stop = multiprocessing.Event()
    load = [multiprocessing.Process(target=_spin, args=(stop,), daemon=True) for _ in range(2)]
    for p in load:
        p.start()
    try:
        start = time.perf_counter()
        result = reconstruct(points, normals, budget_s=DEADLINE_BUDGET, pool=pool)
        elapsed = time.perf_counter() - start
    finally:
        stop.set()
        for p in load:
            p.join(5)
    assert [w for w in result.warnings if w.startswith(f"to keep the deadline of {DEADLINE_BUDGET:g} s")], \
        result.warnings
    assert elapsed <= 1.2 * DEADLINE_BUDGET + FINAL_RUN_ALLOWANCE
    assert pool.map([result.code])[0].ok


# ----------------------------------------------------------------------------------------- plausibility

def _ring_sweep(path: list[list[float]]) -> str:
    return ("create_circle(name='part_section', radius=0.03, center='MEDIAN')\n"
            f"create_curve(name='part', profile_name='part_section', control_points={path}, "
            "handle_type=[0, 0, 0, 0, 0, 0, 0, 0], closed=True, thickness=0.0, fill_caps='both')\n")


# the same four corners: in order around a rectangle, and in the order of a figure eight (its sides cross)
RING = _ring_sweep([[-0.4, -0.2, 0.0], [0.4, -0.2, 0.0], [0.4, 0.2, 0.0], [-0.4, 0.2, 0.0]])
EIGHT = _ring_sweep([[-0.4, -0.2, 0.0], [0.4, 0.2, 0.0], [0.4, -0.2, 0.0], [-0.4, 0.2, 0.0]])


@pytest.mark.worker
def test_a_self_crossing_sweep_is_told_from_a_clean_one(pool):
    ring, eight = Welded.of(executed_mesh(pool, RING)), Welded.of(executed_mesh(pool, EIGHT))
    assert crosses_itself(eight) and not crosses_itself(ring)
    assert not folds(ring) and not folds(eight)


def _grid_faces(rows: int, columns: int) -> np.ndarray:
    """Two triangles a cell of a rows x columns vertex grid (row-major), wound one way."""
    a = np.arange(rows * columns).reshape(rows, columns)[:-1, :-1].ravel()
    return np.concatenate([np.column_stack([a, a + 1, a + columns + 1]),
                           np.column_stack([a, a + columns + 1, a + columns])])


def test_a_sheet_folded_back_on_itself_folds_and_a_coarse_flat_cylinder_does_not():
    # a strip 30 vertices long, 5 across, then folded back over itself at its far edge (a hairpin)
    u, v = np.meshgrid(np.linspace(0, 1, 30), np.linspace(0, 0.2, 9), indexing="ij")
    out_and_back = np.where(v <= 0.1, v, 0.2 - v)  # across: out to 0.1, then back over the same ground
    sheet = np.column_stack([u.ravel(), out_and_back.ravel(), np.where(v.ravel() <= 0.1, 0.0, 0.002)])
    assert folds(Welded.of(Mesh(sheet, _grid_faces(30, 9))))
    # a 32-segment elliptic cylinder of 16:450 turns by 140 degrees at two side edges of each narrow end
    t = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    ring = np.column_stack([16 * np.cos(t), 450 * np.sin(t)])
    vertices = np.vstack([np.column_stack([ring, np.full(32, z)]) for z in (-160.0, 160.0)]
                         + [[0, 0, -160], [0, 0, 160]])
    k, k1 = np.arange(32), (np.arange(32) + 1) % 32
    faces = np.concatenate([np.column_stack([k, k1, k1 + 32]), np.column_stack([k, k1 + 32, k + 32]),
                            np.column_stack([np.full(32, 64), k1, k]),
                            np.column_stack([np.full(32, 65), k + 32, k1 + 32])])
    assert not folds(Welded.of(Mesh(vertices, faces)))


def test_only_the_free_form_parts_of_a_program_are_judged():
    code = ("from bpy_lib import *\n\n# part_1: leg\ncreate_primitive(name='leg_1', primitive_type='cone', "
            "scale=[0.5, 0.5, 0.05])\narray_rotate(name='leg_1', count=3, rotation_angle=0.667)\n\n# part_2: rail\n"
            + EIGHT.replace("'part_section'", "'section_2'").replace("name='part'", "name='rail_2'"))
    assert free_form_names(code) == {"section_2", "rail_2"}


@pytest.mark.worker
def test_a_self_crossing_candidate_is_rejected_and_a_clean_one_kept(pool):
    eight_points, eight_normals = executed_cloud(pool, EIGHT, 3000)
    judge = Judge()
    assert judge.problem("translation", executed_mesh(pool, EIGHT)) == "crosses itself"
    assert judge.problem("translation", executed_mesh(pool, RING)) is None
    # the sweep proposer follows the eight: some of its executed readings cross themselves, and the part's
    # search does not return them
    proposals = propose(eight_points, eight_normals, ["translation"], "fit", 0, [], box=False, model=False)
    crossing = {s.code for s in Scorer(eight_points, pool).run([p.code for p, _ in proposals])
                if s.mesh is not None and crosses_itself(Welded.of(s.mesh))}
    assert crossing
    runs = solve(eight_points, eight_normals, pool=pool, family="translation", budget_s=0.5, refine_literals=False)
    assert runs and not {candidate.code for candidate, _ in runs} & crossing
