"""The appliance and architecture categories of the paper's Table 2 (BeverageFridge, Dishwasher, Microwave, TV,
LiteDoor, LouverDoor, Hardware, CeilingLight, CeilingClassicLamp): each draws, executes and samples at several
seeds with its semantic labels in the code, in the order its own code gives, its points' part ids point at the
parts they lie on, and its draws differ in structure (which parts exist), not only in size."""

from __future__ import annotations

import importlib
import re

import numpy as np
import pytest
from scipy.spatial import cKDTree

from inference.part_order import part_order
from inference.pointcloud import sample_surface, sample_surface_faces
from inference.synthesis import meshes
from inference.synthesis.codegen import HEADER
from inference.synthesis.objects import CATEGORIES
from inference.synthesis.pipeline import ORDER_POINTS, SynthesisError, draft, executor_runner, synthesize
from shape_api.executor.result import merge_parts

PAPER_NAMES = {"beverage_fridge": "BeverageFridge", "dishwasher": "Dishwasher", "microwave": "Microwave", "tv": "TV",
               "lite_door": "LiteDoor", "louver_door": "LouverDoor", "hardware": "Hardware",
               "ceiling_light": "CeilingLight", "ceiling_classic_lamp": "CeilingClassicLamp"}
# Labels every draw of the category has.
ALWAYS = {"beverage_fridge": {"body", "hinge", "handle"}, "dishwasher": {"control panel"},
          "microwave": {"body", "door", "glass", "control panel", "display"}, "tv": {"screen"},
          "lite_door": {"stile", "rail", "lite", "jamb", "head", "hinge"}, "louver_door": {"stile", "rail", "louver"},
          "hardware": set(), "ceiling_light": set(), "ceiling_classic_lamp": {"canopy", "column", "arm", "cup"}}
# Labels the category's first 40 draws use between them (its vocabulary of semantic parts).
VOCABULARY = {
    "beverage_fridge": {"body", "door", "door frame", "glass door", "handle", "post", "hinge", "shelf", "rack", "foot",
                        "kick plate", "vent", "control panel", "display", "knob", "can", "bottle"},
    "dishwasher": {"body", "tub", "door", "handle", "control panel", "button", "knob", "display", "rack", "tine",
                   "spray arm", "cutlery basket", "toe kick", "worktop", "drawer", "window", "foot", "handle mount",
                   "post"},
    "microwave": {"body", "door", "glass", "turntable", "roller ring", "spindle", "control panel", "display",
                  "button", "knob", "handle", "post", "door release", "foot", "vent grille", "light"},
    "tv": {"screen", "bezel", "back cover", "foot", "neck", "base", "bracket", "arm", "wall plate", "speaker",
           "sound bar", "body", "rear housing", "button", "knob", "stand", "leg"},
    "lite_door": {"stile", "rail", "lite", "muntin", "panel", "raised field", "mullion", "astragal", "jamb", "head",
                  "casing", "threshold", "transom bar", "lever", "knob", "rose", "handle", "post", "hinge"},
    "louver_door": {"stile", "rail", "louver", "panel", "raised field", "tilt rod", "track", "pivot", "knob", "lever",
                    "rose", "jamb", "head", "casing", "threshold", "hinge"},
    "hardware": {"rose", "lever", "knob", "backplate", "keyhole", "escutcheon", "bar", "post", "pull", "foot",
                 "ring", "boss", "leaf", "knuckle", "pin", "finial", "screw", "bolt", "guide", "keeper", "thumb turn"},
    "ceiling_light": {"canopy", "shade", "finial", "diffuser", "rod", "bulb", "cord", "socket", "track", "stem",
                      "spot", "panel", "wire", "ring", "trim ring"},
    "ceiling_classic_lamp": {"canopy", "chain", "down rod", "column", "arm", "cup", "candle", "bulb", "shade",
                             "hoop", "finial"},
}
SEEDS = (0, 1, 2)
POINTS = 2048


def labels_of(category: str, seed: int) -> set[str]:
    return {p.label for p in draft("object", category, seed).parts}


@pytest.fixture(scope="module")
def samples(executor):
    jobs = [(category, seed) for category in PAPER_NAMES for seed in SEEDS]
    out = synthesize("object", jobs, executor_runner(executor), n_points=POINTS)
    return dict(zip(jobs, out, strict=True))


@pytest.mark.parametrize("category", sorted(PAPER_NAMES))
def test_category_is_registered_under_its_paper_name(category):
    generate = CATEGORIES[category]
    module = importlib.import_module(generate.__module__)
    assert module.PAPER_NAME == PAPER_NAMES[category]
    assert module.NAME.replace(" ", "_") == category and module.NAME == module.NAME.lower()


@pytest.mark.parametrize("category", sorted(PAPER_NAMES))
def test_category_executes_and_samples_with_its_labels(category, samples, executor):
    for seed in SEEDS:
        sample = samples[(category, seed)]
        assert not isinstance(sample, SynthesisError), str(sample)
        code = sample.code
        assert code.startswith(HEADER + f"\n# object name: {category.replace('_', ' ')}\n")
        labels = dict(re.findall(r"^# part_(\d+): (.+)$", code, flags=re.M))
        assert ALWAYS[category] <= set(labels.values()), f"seed {seed}: {sorted(set(labels.values()))}"
        for i, name in enumerate(sample.part_names, 1):
            assert name == f"{labels[str(i)]}_{i}" and f"name='{name}'" in code
        # part_ids: one per point, each naming the part whose surface the point lies on.
        ids = np.asarray(sample.part_ids)
        assert ids.shape == (len(sample.points),) and ids.min() >= 0 and ids.max() < len(sample.part_names)
        res = executor.run(code)
        assert res.ok, res.error
        clouds = [sample_surface(res.parts[n].vertices, res.parts[n].faces, ORDER_POINTS, seed=sample.seed,
                                 normals=False)[0] for n in sample.part_names]
        assert part_order(clouds) == list(range(len(clouds))), f"seed {seed}: the code does not give its order"
        verts, faces = merge_parts(res.parts, sample.part_names, canonical=True)
        dense, _, tri = sample_surface_faces(verts, faces, 60000, seed=1)
        dense_ids = meshes.face_parts(res.parts, sample.part_names)[tri]
        for k in np.unique(ids):
            near, _ = cKDTree(dense[dense_ids == k]).query(sample.points[ids == k])
            assert np.quantile(near, 0.99) < 0.02, f"seed {seed}: points of {sample.part_names[k]} are off it"


@pytest.mark.parametrize("category", sorted(PAPER_NAMES))
def test_category_uses_its_vocabulary_and_varies_in_structure(category):
    label_sets = [frozenset(labels_of(category, seed)) for seed in range(40)]
    assert set().union(*label_sets) == VOCABULARY[category]
    # Different objects, not rescaled twins: at least five different sets of parts in 24 draws.
    assert len(set(label_sets[:24])) >= 5, f"{category}: {len(set(label_sets[:24]))} part structures"


def _array_counts(category: str, label: str, func: str, seeds: range) -> list[int]:
    counts = []
    for seed in seeds:
        for part in draft("object", category, seed).parts:
            if part.label == label:
                counts += [c.args["count"] for c in part.calls if c.func == func] or [1]
    return counts


def test_louver_doors_have_four_to_twenty_slats_per_opening():
    counts = _array_counts("louver_door", "louver", "array_1d", range(40))
    assert min(counts) >= 4 and max(counts) <= 20 and len(set(counts)) >= 6


def test_classic_lamps_have_one_to_eight_arms_per_tier():
    counts = _array_counts("ceiling_classic_lamp", "arm", "array_rotate", range(60))
    assert set(counts) == set(range(1, 9))


def test_fridges_hold_two_to_six_shelves_or_racks():
    shelves = []
    for seed in range(40):
        parts = draft("object", "beverage_fridge", seed).parts
        # a wire rack is a frame and an array of wires
        shelves.append(sum(p.label == "shelf" for p in parts) + sum(p.label == "rack" for p in parts) // 2)
    assert min(shelves) >= 2 and max(shelves) <= 6 and len(set(shelves)) == 5


def test_ceiling_lights_hang_from_a_plate_at_their_top(samples, executor):
    for category in ("ceiling_light", "ceiling_classic_lamp"):
        for seed in SEEDS:
            sample = samples[(category, seed)]
            res = executor.run(sample.code)
            tops = {n: float(np.asarray(res.parts[n].vertices)[:, 1].max()) for n in sample.part_names}
            canopy = max(v for n, v in tops.items() if n.startswith("canopy_"))
            assert canopy == pytest.approx(max(tops.values()), abs=2e-3)
