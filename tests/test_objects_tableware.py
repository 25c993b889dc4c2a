"""Tableware categories (chopsticks, fork, spoon, jar, lid, plate, wineglass, lamp) and the category names:
every category executes in a real Blender worker into its labelled parts at several seeds, with part_ids aligned
to the points, resting on y = 0 at metre scale, in at least 5 structurally different variants; keys, the
paper's names (any case), 'all' and 'paper' select categories in the API and the CLI."""

from __future__ import annotations

import re

import numpy as np
import pytest

from app.cli import main
from inference.metrics import point_to_mesh_distance
from inference.synthesis import dataset, stats
from inference.synthesis.codegen import IDENTITY, part_names, render_script
from inference.synthesis.objects import CATEGORIES, PAPER_CATEGORIES, PAPER_NAMES, category_key, select
from inference.synthesis.pipeline import SynthesisError, draft, executor_runner, synthesize
from shape_api.executor.result import merge_parts

# The paper's Table 2 names, as issue 22 lists them.
ISSUE_22_NAMES = (
    "ArmChair", "BarChair", "Bathtub", "BeverageFridge", "Bottle", "Bowl", "CeilingClassicLamp", "CeilingLight",
    "CellShelf", "Chair", "Chopsticks", "Cup", "DeskLamp", "Dishwasher", "FloorLamp", "Fork", "Hardware", "Jar",
    "Lamp", "LargeShelf", "Lid", "LiteDoor", "LouverDoor", "Microwave", "OfficeChair", "PanelDoor", "Plate",
    "SidetableDesk", "SimpleBookcase", "SimpleDesk", "Sofa", "Spoon", "TableCocktail", "TableDining", "Toilet",
    "TriangleShelf", "TV", "TVStand", "Vase", "Window", "Wineglass")
# Today's categories keep their keys (datasets on disk use them) and gain the paper's name.
KEPT = {"chair": "Chair", "armchair": "ArmChair", "office_chair": "OfficeChair", "sofa": "Sofa",
        "dining_table": "TableDining", "desk": "SimpleDesk", "desk_lamp": "DeskLamp", "floor_lamp": "FloorLamp",
        "bookcase": "SimpleBookcase", "bottle": "Bottle", "mug": "Cup", "bowl": "Bowl", "vase": "Vase",
        "door": "PanelDoor", "window": "Window", "bed": None, "cabinet": None}
# Each tableware category: the labels its parts may carry, and those that must appear in 40 seeds.
LABELS = {
    "chopsticks": ({"chopstick", "handle", "tip", "band", "rest", "hinge", "finger ring"}, {"chopstick", "tip"}),
    "fork": ({"fork", "head", "handle", "tines", "neck", "bolster", "rivet"}, {"handle", "tines"}),
    "spoon": ({"spoon", "bowl", "handle", "hook", "foot"}, {"bowl", "handle"}),
    "jar": ({"body", "neck", "thread", "rim", "lid", "knob", "clamp", "label", "handle"}, {"body", "neck", "lid"}),
    "lid": ({"lid", "rim", "flange", "knob", "handle", "thread"}, {"lid", "knob", "handle"}),
    "plate": ({"plate", "foot", "rim", "divider", "handle"}, {"plate", "foot"}),
    "wineglass": ({"bowl", "stem", "foot", "knob", "rim"}, {"bowl", "stem", "foot"}),
    "lamp": ({"base", "stem", "knob", "socket", "bulb", "shade", "harp", "finial", "switch"},
             {"base", "stem", "shade", "bulb"}),
}
TABLEWARE = tuple(LABELS)
SEEDS = (0, 1, 2, 3, 4, 5)
POINTS = 1024


def _signature(category: str, seed: int) -> tuple:
    """Which parts, built by which calls: the structure, whatever the dimensions."""
    return tuple(sorted((p.label, tuple(c.func for c in p.calls)) for p in draft("object", category, seed).parts))


def test_every_paper_category_of_issue_22_has_a_generator():
    assert len(ISSUE_22_NAMES) == 41
    missing = sorted(set(ISSUE_22_NAMES) - set(PAPER_NAMES.values()))
    assert not missing, f"no generator for {missing}"
    assert len(PAPER_CATEGORIES) == 41


def test_paper_names_are_issue_22_names_and_unique():
    named = [p for p in PAPER_NAMES.values() if p]
    assert len(named) == len(set(named))
    assert set(named) <= set(ISSUE_22_NAMES)
    assert {PAPER_NAMES[k] for k in TABLEWARE} == {"Chopsticks", "Fork", "Spoon", "Jar", "Lid", "Plate",
                                                   "Wineglass", "Lamp"}


def test_existing_keys_are_kept_and_mapped():
    for key, paper in KEPT.items():
        assert key in CATEGORIES and PAPER_NAMES[key] == paper


@pytest.mark.parametrize(("name", "key"), [("TableDining", "dining_table"), ("tabledining", "dining_table"),
                                           ("dining_table", "dining_table"), ("Dining Table", "dining_table"),
                                           ("Cup", "mug"), ("mug", "mug"), ("WINEGLASS", "wineglass"),
                                           ("SimpleBookcase", "bookcase"), ("PanelDoor", "door"), ("bed", "bed")])
def test_category_key_takes_keys_and_paper_names_in_any_case(name, key):
    assert category_key(name) == key
    assert select(name) == [key]


def test_unknown_category_names_the_value_and_the_choices():
    with pytest.raises(ValueError, match=r"unknown object category 'teapot'.*dining_table \(TableDining\).*'paper'"):
        category_key("teapot")
    with pytest.raises(dataset.DatasetError, match="unknown object category 'Teapot'"):
        dataset.resolve_names("object", "Teapot")


def test_all_and_paper_selections():
    assert select("all") == select("ALL") == list(CATEGORIES) == dataset.resolve_names("object", "all")
    assert select("Paper") == list(PAPER_CATEGORIES)
    paper = dataset.resolve_names("object", "paper")
    assert paper == list(PAPER_CATEGORIES) and "bed" not in paper and "cabinet" not in paper
    assert set(paper) | {"bed", "cabinet"} == set(CATEGORIES)
    assert all(PAPER_NAMES[k] for k in paper)


@pytest.mark.parametrize("category", TABLEWARE)
def test_variants_differ_structurally(category):
    structures = {_signature(category, s) for s in range(40)}
    assert len(structures) >= 5, f"{category}: only {len(structures)} distinct part structures in 40 seeds"
    allowed, required = LABELS[category]
    seen = {label for structure in structures for label, _ in structure}
    assert required <= seen <= allowed, f"{category}: labels drawn {sorted(seen)}"
    assert len({render_script(draft("object", category, s).parts) for s in range(10)}) == 10


@pytest.mark.worker
@pytest.mark.parametrize("category", TABLEWARE)
def test_draw_rests_on_the_floor_y_up_at_metre_scale(category, executor):
    for seed in SEEDS[:3]:
        d = draft("object", category, seed)
        res = executor.run(render_script(d.parts, IDENTITY, d.object_name))
        assert res.ok, res.error
        verts, _ = merge_parts(res.parts, part_names(d.parts), canonical=True)
        lo, hi = verts.min(axis=0), verts.max(axis=0)
        assert -0.01 < lo[1] < 0.005, f"{category} seed {seed}: lowest point at y = {lo[1]:.4f} m"
        assert 0.05 < float(np.max(hi - lo)) < 1.0, f"{category} seed {seed}: size {hi - lo} m"


@pytest.mark.worker
@pytest.mark.parametrize("category", TABLEWARE)
def test_samples_carry_their_labels_in_code_and_aligned_part_ids(category, executor):
    allowed, _ = LABELS[category]
    out = synthesize("object", [(category, s) for s in SEEDS], executor_runner(executor), n_points=POINTS)
    for sample in out:
        assert not isinstance(sample, SynthesisError), str(sample)
        labels = re.findall(r"^# part_\d+: (.+)$", sample.code, flags=re.M)
        assert sample.part_names == [f"{label}_{i}" for i, label in enumerate(labels, 1)]
        assert set(labels) <= allowed, f"{category}: unexpected labels {set(labels) - allowed}"
        assert sample.part_ids.shape == (len(sample.points),)
        assert sample.part_ids.min() >= 0 and sample.part_ids.max() < len(sample.part_names)
        # Each point lies on the surface of the part its id names (exact point-to-triangle distance).
        res = executor.run(sample.code)
        assert res.ok, res.error
        for k, name in enumerate(sample.part_names):
            on = sample.part_ids == k
            if on.any():
                gap = point_to_mesh_distance(sample.points[on], res.parts[name].vertices, res.parts[name].faces)
                assert gap.max() < 1e-5, f"{category} seed {sample.seed}: points of {name} lie {gap.max():.3g} off it"


@pytest.mark.worker
def test_cli_takes_paper_names_and_stats_report_labels_and_literals(tmp_path, capsys):
    out = tmp_path / "objects"
    assert main(["dataset", "objects", "--category", "Wineglass", "-n", "2", "-o", str(out), "--points",
                 "128"]) == 0
    assert "2 samples in 1 shards" in capsys.readouterr().out
    assert (out / "objects-wineglass-00000.parquet").exists()
    assert main(["dataset", "objects", "--category", "Teapot", "-n", "1", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "unknown object category 'Teapot'" in err and "mug (Cup)" in err
    report = stats.write_report(out, tmp_path / "report").read_text()
    row = next(line for line in report.splitlines() if line.startswith("| object | wineglass | 2 |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    header = [c.strip() for c in next(line for line in report.splitlines()
                                      if line.startswith("| kind |")).strip("|").split("|")]
    values = dict(zip(header, cells, strict=True))
    assert float(values["literals (mean)"]) > 10
    assert values["part labels"].split(": ")[1].split(", ")[0] == "bowl"
    assert int(values["part labels"].split(":")[0]) >= 1


@pytest.mark.worker
def test_cli_gallery_of_one_category_by_paper_name(tmp_path, capsys):
    assert main(["dataset", "gallery", "-o", str(tmp_path), "--category", "Lid", "-n", "2"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["objects_lid.png"]
    assert (tmp_path / "objects_lid.png").read_bytes()[:4] == b"\x89PNG"
    assert main(["dataset", "gallery", "-o", str(tmp_path), "--category", "saucepan"]) == 2
    assert "unknown object category 'saucepan'" in capsys.readouterr().err
