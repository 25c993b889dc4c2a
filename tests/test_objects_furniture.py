"""The furniture categories of the paper's Table 2 (bar chair ... toilet): every one generates, executes in
the real Blender worker and samples at several seeds with its semantic labels; points carry the part they lie
on; objects stand on the floor in one connected piece; seeds give structurally different objects."""

from __future__ import annotations

import re
from collections import Counter

import numpy as np
import pytest
from scipy.spatial import cKDTree

from inference.metrics import surface_area
from inference.pointcloud import sample_surface
from inference.synthesis import meshes
from inference.synthesis.codegen import IDENTITY, render_script
from inference.synthesis.objects import (
    CATEGORIES,
    bar_chair,
    bathtub,
    cell_shelf,
    cocktail_table,
    large_shelf,
    sidetable_desk,
    toilet,
    triangle_shelf,
    tv_stand,
)
from inference.synthesis.pipeline import SynthesisError, draft, executor_runner, synthesize

MODULES = (bar_chair, cell_shelf, large_shelf, triangle_shelf, sidetable_desk, cocktail_table, tv_stand, bathtub,
           toilet)
PAPER_NAMES = {"BarChair", "CellShelf", "LargeShelf", "TriangleShelf", "SidetableDesk", "TableCocktail", "TVStand",
               "Bathtub", "Toilet"}
KEYS = [m.NAME.replace(" ", "_") for m in MODULES]
SEEDS = (0, 1, 2)
GALLERY_SEEDS = range(8)  # the seeds 'meshcoder dataset gallery' draws by default
POINTS = 2048
# Labels each category must produce somewhere in its first 32 seeds (its defining parts).
EXPECTED = {"bar_chair": {"seat", "leg", "footrest", "backrest", "column", "base"},
            "cell_shelf": {"side panel", "shelf", "divider", "back panel", "door", "drawer", "handle"},
            "large_shelf": {"upright", "shelf", "beam", "wire shelf", "brace", "caster wheel"},
            "triangle_shelf": {"shelf", "post", "back panel", "side panel", "spacer", "guard rail"},
            "sidetable_desk": {"table top", "leg", "drawer", "column", "frame", "side panel"},
            "cocktail_table": {"table top", "leg", "stretcher", "shelf", "side panel", "drawer"},
            "tv_stand": {"side panel", "divider", "door", "drawer", "handle", "leg", "shelf"},
            "bathtub": {"tub", "foot", "faucet", "apron", "handle", "plinth", "leg"},
            "toilet": {"bowl", "seat", "lid", "tank", "pedestal", "cistern panel", "flush pipe"}}


def dense(part) -> int:
    """Enough surface points for a spacing of about 5 mm (in the part's units) on the part."""
    return int(np.clip(surface_area(part.vertices, part.faces) * 40000, 500, 200000))


def labels(names: list[str]) -> list[str]:
    return [re.sub(r"_\d+$", "", n) for n in names]


@pytest.fixture(scope="module")
def samples(executor):
    jobs = [(key, seed) for key in KEYS for seed in SEEDS]
    out = synthesize("object", jobs, executor_runner(executor), n_points=POINTS)
    return dict(zip(jobs, out, strict=True))


def test_the_furniture_categories_are_registered_with_their_paper_names():
    assert {m.PAPER_NAME for m in MODULES} == PAPER_NAMES
    assert set(KEYS) <= set(CATEGORIES)


@pytest.mark.parametrize("key", KEYS)
@pytest.mark.parametrize("seed", SEEDS)
def test_sample_executes_with_labels_in_the_code_and_aligned_part_ids(key, seed, samples, executor):
    sample = samples[(key, seed)]
    assert not isinstance(sample, SynthesisError), str(sample)
    assert len(sample.part_ids) == len(sample.points) == POINTS
    assert sample.part_ids.min() >= 0 and sample.part_ids.max() < len(sample.part_names)
    code = sample.code
    written = re.findall(r"^# part_(\d+): (.+)$", code, flags=re.M)
    assert [label for _, label in written] == labels(sample.part_names)
    for name in sample.part_names:
        assert f"name='{name}'" in code
    # Every point lies on the surface of the part its part_id names (and not merely somewhere on the object).
    res = executor.run(code)
    assert res.ok, res.error
    for i, name in enumerate(sample.part_names):
        mine = sample.points[sample.part_ids == i]
        if len(mine) == 0:
            continue
        part = res.parts[name]
        surface, _ = sample_surface(part.vertices, part.faces, dense(part), seed=1, normals=False)
        near, _ = cKDTree(surface).query(mine)
        assert np.percentile(near, 95) < 0.01, f"{name}: points labelled with it lie off its surface"


@pytest.mark.parametrize("key", KEYS)
def test_drawn_object_stands_on_the_floor_in_one_piece(key, executor):
    """Before normalisation the object rests on y = 0, metre-sized, and no part floats free of the others."""
    for seed in GALLERY_SEEDS:
        d = draft("object", key, seed)
        res = executor.run(render_script(d.parts, IDENTITY, d.object_name))
        assert res.ok, res.error
        names = [p.name(i) for i, p in enumerate(d.parts, 1)]
        assert meshes.problem(res.parts, names) is None
        clouds = [sample_surface(res.parts[n].vertices, res.parts[n].faces, dense(res.parts[n]), seed=0,
                                 normals=False)[0] for n in names]
        lo, hi = meshes.bbox(np.concatenate([res.parts[n].vertices for n in names]))
        assert abs(lo[1]) < 0.01, f"{key} seed {seed}: lowest point at y={lo[1]:.3f}, not on the floor"
        assert 0.3 < float(np.max(hi - lo)) < 3.5, f"{key} seed {seed}: size {hi - lo} is not furniture-sized"
        # Grow the set of parts touching the first one (within 1 cm) until nothing more joins.
        trees = [cKDTree(c) for c in clouds]
        joined, frontier = {0}, [0]
        while frontier:
            i = frontier.pop()
            for j in range(len(clouds)):
                if j not in joined and trees[j].query(clouds[i], distance_upper_bound=0.01)[0].min() < 0.01:
                    joined.add(j)
                    frontier.append(j)
        loose = [names[j] for j in range(len(names)) if j not in joined]
        assert not loose, f"{key} seed {seed}: {loose} float free of {names[0]}"


@pytest.mark.parametrize("key", KEYS)
def test_seeds_give_structurally_different_objects(key):
    """Part counts and label sets differ across seeds: at least 5 structures in the gallery's 8 seeds, 8 in 24."""
    def structure(seed: int) -> tuple:
        return tuple(sorted(Counter(p.label for p in draft("object", key, seed).parts).items()))

    assert len({structure(s) for s in range(8)}) >= 5
    assert len({structure(s) for s in range(24)}) >= 8
    seen = {p.label for s in range(32) for p in draft("object", key, s).parts}
    assert EXPECTED[key] <= seen, f"{key}: labels {sorted(EXPECTED[key] - seen)} never drawn in 32 seeds"


@pytest.mark.parametrize("key", KEYS)
def test_written_sizes_are_rounded_like_a_designer_would(key):
    """Most box sizes and rod radii are whole centimetres or millimetres (1-3 decimals) before normalisation."""
    values = []
    for seed in range(4):
        for part in draft("object", key, seed).parts:
            for c in part.calls:
                if c.func == "create_primitive":
                    values += list(np.ravel(c.args["scale"].value) * 2)
    rounded = [abs(v * 1000 - round(v * 1000)) < 1e-6 for v in values]
    assert np.mean(rounded) > 0.6
