"""The development set: its manifest and split rule, program sizes, and the CAD models (where build123d is)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from inference.devset import MANIFEST, DevsetError, Entry, mesh_path, read_manifest, select, split_of, write_manifest
from shape_api.program import program_stats

TABLE_LIKE = """import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: table
# part_1: leg
create_primitive(name='leg_1', primitive_type='cylinder', location=[-0.4, -0.5, 0.3], scale=[0.02, 0.02, 0.5])

# part_2: top
create_primitive(name='top_2', primitive_type='cube', location=[0.0, 0.5, 0.0], scale=[0.5, 0.5, 0.01])
bevel(name='top_2', width=0.15, segments=9)
for i in range(2):
    x = -0.5 + i
"""


def test_program_stats_counts_literals_characters_parts_and_calls():
    stats = program_stats(TABLE_LIKE)
    # 6 + 6 numbers in the two create_primitive calls, 2 in bevel, 1 in range(2), and -0.5 outside any call
    assert stats.literals == 6 + 6 + 2 + 1 + 1
    assert stats.characters == len(TABLE_LIKE)
    assert stats.parts == 2
    assert stats.calls == 5  # delete_all, two create_primitive, bevel, range
    assert program_stats("f(x=-1.5, y=[-(2), --3], flag=True)\n").literals == 3  # a sign is part of its number
    half = program_stats(TABLE_LIKE.split("# part_2")[0])
    ratios = stats.ratios(half)
    assert ratios["parts"] == 2.0 and ratios["literals"] == pytest.approx(16 / 6)
    assert program_stats("x = 1\n").ratios(program_stats("pass\n"))["literals"] is None  # nothing to compare with
    with pytest.raises(SyntaxError):
        program_stats("create_primitive(name='a'\n")


def test_published_programs_are_counted(shared_dir):
    folder = shared_dir / "reference" / "meshcoder_examples"
    table = program_stats((folder / "table.py").read_text())
    assert table.parts == 9 and table.calls == 15 and 100 < table.literals < 200


def _entry(name: str, **changes) -> Entry:
    fields = dict(name=name, source="package", package="pkg", version="1.0", licence="MIT", category="mug",
                  units="m", up="z", split=split_of(name), path=f"package/{name}.stl")
    fields.update(changes)
    return Entry(**fields)


def test_split_is_the_stated_hash_rule_and_copies_follow_their_original():
    names = [f"object_{i}" for i in range(200)]
    for name in names:
        assert split_of(name) == ("val" if hashlib.sha256(name.encode()).digest()[0] < 128 else "test")
    halves = [split_of(n) for n in names]
    assert 70 < halves.count("val") < 130  # a hash rule, not a constant
    copy = _entry("object_7_copy", copy_of="object_7", rotation=[[1, 0, 0], [0, 1, 0], [0, 0, 1]], scale=2.0,
                  split=split_of("object_7"))
    entries = [_entry(n) for n in names[:20]] + [copy]
    test = select(entries, "test")
    assert all(e.split == "test" for e in test) and len(select(entries, "all")) == 21
    assert (copy in test) == (split_of("object_7") == "test")
    assert copy not in select(entries, "all", copies=False)
    with pytest.raises(DevsetError, match="split must be val, test or all"):
        select(entries, "train")


def test_manifest_round_trips_and_bad_entries_name_the_entry_and_field(tmp_path):
    entries = [_entry("b_mug"), _entry("a_tray", category="tray", units="mm", up="y")]
    path = write_manifest(tmp_path, entries)
    assert path == tmp_path / MANIFEST
    assert [e.name for e in read_manifest(tmp_path)] == ["a_tray", "b_mug"]
    assert read_manifest(tmp_path)[0] == entries[1]
    assert mesh_path(tmp_path, entries[0], None) == tmp_path / "package" / "b_mug.stl"
    reference = _entry("ref_bowl", source="reference", path="reference/meshcoder_examples/bowl.glb")
    assert mesh_path(tmp_path, reference, Path("/shared")) == Path("/shared/reference/meshcoder_examples/bowl.glb")
    with pytest.raises(DevsetError, match="not available"):
        mesh_path(tmp_path, reference, None)
    with pytest.raises(DevsetError, match="used twice"):
        write_manifest(tmp_path, [entries[0], entries[0]])

    def broken(change: dict) -> str:
        body = json.loads(path.read_text())
        body["objects"][1].update(change)
        path.write_text(json.dumps(body))
        with pytest.raises(DevsetError) as err:
            read_manifest(tmp_path)
        write_manifest(tmp_path, entries)
        return str(err.value)

    wrong = "test" if split_of("b_mug") == "val" else "val"
    assert "object 1 ('b_mug'): split" in broken({"split": wrong}) and "hash rule" in broken({"split": wrong})
    assert "up 'up' is not one of" in broken({"up": "up"})
    assert "unknown field 'colour'" in broken({"colour": "red"})
    assert "a copy names both copy_of and rotation" in broken({"copy_of": "a_tray"})
    path.write_text("{\n  oops")
    with pytest.raises(DevsetError, match=r"manifest.json: line 2: not JSON"):
        read_manifest(tmp_path)
    with pytest.raises(DevsetError, match="no such file; build the dev set"):
        read_manifest(tmp_path / "nowhere")


def test_cad_models_build_valid_solids_with_their_parameters():
    pytest.importorskip("build123d", reason="the dev set's CAD kernel (build123d) is not installed")
    from benchmarks.devset.cad_models import MODELS, fuse, peg_rack, stool

    categories = {category for _, category, _, _ in MODELS}
    assert len(MODELS) >= 12 and {"stool", "bench", "crate", "rack", "shelf", "bathtub", "toilet", "window", "box",
                                  "tray"} <= categories
    for name, _, model, params in MODELS:
        groups = model(**params)
        assert all(label and pieces for label, pieces in groups), name
        part = fuse(groups)
        assert part.is_valid and part.volume > 0, name
        box = part.bounding_box()
        assert box.min.Z == pytest.approx(0, abs=1e-6), f"{name} rests on z = 0"
    tall = fuse(stool(seat_d=380, height=760)).bounding_box()
    assert (tall.size.X, tall.size.Z) == (pytest.approx(380), pytest.approx(760))
    # twelve identical pegs and six identical pegs on the same board: the pegs' volume scales with their count
    def volume(pegs: int) -> float:
        return fuse(peg_rack(pegs=pegs)).volume

    board = volume(2)
    assert volume(12) - board == pytest.approx(5 * (volume(4) - board), rel=1e-3)
    assert [len(pieces) for label, pieces in peg_rack(pegs=12) if label == "peg"] == [12]
