"""Incremental re-execution: the dependency analysis, and incremental runs equal to fresh full runs."""

from __future__ import annotations

import ast
import random

import numpy as np
import pytest

from shape_api.api import PURE_FUNCTIONS, SCENE_FUNCTIONS
from shape_api.executor import Executor, Result
from shape_api.executor.edits import STRUCTURAL_EDITS, single_number_edit, structural_edit
from shape_api.executor.incremental import Baseline, analyse, base_name, next_baseline, plan_update
from shape_api.executor.statements import statement_texts

SYNTHETIC = """\
from bpy_lib import *
delete_all()
create_primitive(name='box', primitive_type='cube', scale=[0.5, 0.5, 0.5])
create_primitive(name='hole', primitive_type='cylinder', scale=[0.2, 0.2, 1.0])
boolean_operation(name1='box', name2='hole', operation='DIFFERENCE')
create_primitive(name='leg_a', primitive_type='cube', location=[0.3, -0.8, 0.0], scale=[0.05, 0.3, 0.05])
create_primitive(name='leg_b', primitive_type='cube', location=[-0.3, -0.8, 0.0], scale=[0.05, 0.3, 0.05])
join_obj(name='legs', seq_name=['leg_a', 'leg_b'])
create_polygon(name='hex', sides=6, radius=0.05)
create_curve(name='rail', profile_name='hex', control_points=[[0.0, 0.6, 0.0], [0.5, 0.8, 0.0], [1.0, 0.6, 0.0]], \
handle_type=[1, 1, 1, 1, 1, 1], thickness=0.0, fill_caps='both')
create_primitive(name='lone', primitive_type='uv_sphere', location=[0.0, 1.0, 0.0], scale=[0.1, 0.1, 0.1])
bevel(name='lone', width=0.1, segments=2)
create_primitive(name='dup', primitive_type='cube', location=[2.0, 0.0, 0.0], scale=[0.1, 0.1, 0.1])
create_primitive(name='dup', primitive_type='cube', location=[3.0, 0.0, 0.0], scale=[0.1, 0.1, 0.1])
"""


# ---------------------------------------------------------------- analysis (no Blender)

def _names(source: str) -> list[frozenset[str]]:
    return [s.names for s in analyse(ast.parse(source)).body]


def test_name_carrying_arguments_of_each_form():
    assert _names(SYNTHETIC) == [
        {"box"}, {"hole"}, {"box", "hole"}, {"leg_a"}, {"leg_b"}, {"legs", "leg_a", "leg_b"}, {"hex"},
        {"rail", "hex"}, {"lone"}, {"lone"}, {"dup"}, {"dup"}]
    assert _names("create_circle(['c1', 'c2'], [[0, 0, 0], [1, 0, 0]])\n"
                  "create_circle('ring', [0, 0, 0], 'c1')\n"
                  "bridge_edge_loops(['b1', 'b2'], [['p1', 'p2'], ['p3', 'p4']])\n"
                  "add_curve_modifier_to_object('m', curve_name='path')\n"
                  "array_1d('a', 'FIT_CURVE', fit_curve='fc', offset_object='oo', start_cap='sc')\n"
                  "array_2d('g', 'FIXED_COUNT', 'FIXED_COUNT', offset_object_2='o2')\n"
                  "boolean_operation('x', 'y')\njoin_obj('j', ('k', 'l'))\ncreate_trapezoid_body()\n"
                  "weld(['w1', 'w2'])\nfind_circle([0, 0, 0], [1, 0, 0], [0, 1, 0])\n") == [
        {"c1", "c2"}, {"ring", "c1"}, {"b1", "b2", "p1", "p2", "p3", "p4"}, {"m", "path"}, {"a", "fc", "oo", "sc"},
        {"g", "o2"}, {"x", "y"}, {"j", "k", "l"}, {"trapezoid_body"}, {"w1", "w2"}, frozenset()]


@pytest.mark.worker
def test_name_table_matches_the_bpy_lib_signatures():
    """Every function the analysis knows exists in bpy_lib with its name parameters where the table says."""
    script = ("import inspect, bpy_lib\n"
              "for name in dir(bpy_lib):\n"
              "    f = getattr(bpy_lib, name)\n"
              "    if inspect.isfunction(f):\n"
              "        ps = inspect.signature(f).parameters.values()\n"
              "        print(name, *(p.name + ('' if p.default in (None, p.empty) else '*') for p in ps))\n")
    with Executor(trusted=True, timeout=60.0) as executor:
        res = executor.run(script)
    assert res.ok, res.error
    real = {line.split()[0]: line.split()[1:] for line in res.stdout.splitlines()}
    for func, signature in SCENE_FUNCTIONS.items():
        assert func in real, func
        params = [p.removesuffix("*") for p in real[func]]
        assert tuple(params[:len(signature.order)]) == signature.order, func
        assert signature.names <= set(params), func
        defaulted = {p.removesuffix("*") for p in real[func] if p.endswith("*")}  # a name given by default
        assert signature.names & defaulted == set(signature.defaults), func
    assert PURE_FUNCTIONS <= set(real)


def test_duplicates_share_a_lineage():
    assert base_name("leg.001") == "leg" and base_name("leg_1") == "leg_1" and base_name("a.b") == "a.b"
    assert _names("bevel(name='top.002', width=0.1)\n") == [{"top"}]


@pytest.mark.parametrize("body, why", [
    ("x = 1", "Assign"),
    ("for i in range(3):\n    create_primitive(name=f'p{i}')", "For"),
    ("print('hi')", "print"),
    ("obj.location = (0, 0, 0)", "Assign"),
    ("create_primitive(name=label)", "literal"),
    ("create_primitive(name='a', location=pick())", "pick"),
    ("create_primitive(name=['a', 3])", "not a name"),
    ("create_primitive(**options)", "**"),
    ("delete_obj('leg')", "delete_obj"),
    ("create_primitive(name='a')\ndelete_all()", "delete_all"),
])
def test_unanalysable_scripts(body, why):
    analysis = analyse(ast.parse("from bpy_lib import *\ndelete_all()\n" + body + "\n"))
    line = 2 + len(body.splitlines()) if "delete_all" in body else 3
    assert not analysis.analysable and why in analysis.reason and analysis.reason.startswith(f"line {line}:")


def test_pure_arguments_are_allowed():
    analysis = analyse(ast.parse("from math import radians, pi\nimport math\n"
                                 "create_primitive(name='a', location=[-pi / 2, radians(30), math.cos(0.5)])\n"))
    assert analysis.analysable


def _plan(old: str, new: str):
    baseline = Baseline(analyse(ast.parse(old)))
    return plan_update(baseline, analyse(ast.parse(new)))


def test_plan_rebuilds_only_touched_lineages():
    edited = SYNTHETIC.replace("scale=[0.2, 0.2, 1.0]", "scale=[0.25, 0.2, 1.0]")
    plan = _plan(SYNTHETIC, edited)
    assert plan.indices == (2, 3, 4) and plan.teardown == ("box", "hole")
    plan = _plan(SYNTHETIC, SYNTHETIC.replace("[0.3, -0.8, 0.0]", "[0.35, -0.8, 0.0]"))
    assert plan.indices == (5, 6, 7) and set(plan.teardown) == {"legs", "leg_a", "leg_b"}
    plan = _plan(SYNTHETIC, SYNTHETIC.replace("bevel(name='lone', width=0.1, segments=2)\n", ""))
    assert plan.indices == (10,) and plan.teardown == ("lone",)  # deleting a statement rebuilds its lineage
    commented = SYNTHETIC.replace("create_primitive(name='box'", "  # a comment\ncreate_primitive(name='box'")
    plan = _plan(SYNTHETIC, commented)
    assert plan.indices == () and plan.teardown == ()


def test_plan_falls_back_to_full_run():
    assert _plan(SYNTHETIC, SYNTHETIC.replace("from bpy_lib import *", "from bpy_lib import *\nimport math")) is None
    assert _plan(SYNTHETIC, SYNTHETIC + "x = 1\n") is None
    one_lineage = "create_primitive(name='a')\nbevel(name='a', width=0.1)\n"
    assert _plan(one_lineage, one_lineage.replace("0.1", "0.2")) is None  # everything re-runs anyway


def test_single_number_edit_changes_one_number():
    source = "create_primitive(name='a', location=[0.5, -2, 0.0], scale=[1, 1, 1])\n"
    for seed in range(20):
        edited = single_number_edit(source, random.Random(seed))
        old, new = ast.parse(source).body[0].value, ast.parse(edited).body[0].value
        diffs = [(a.value, b.value) for a, b in zip(ast.walk(old), ast.walk(new), strict=True)
                 if isinstance(a, ast.Constant) and a.value != b.value]
        assert len(diffs) == 1 and edited == single_number_edit(source, random.Random(seed))
    with pytest.raises(ValueError, match="no numeric"):
        single_number_edit("delete_all()\n", random.Random(0))


def test_statement_texts_follow_the_parser_lines():
    source = "a = 'é\u2028x'\r\nb = (1,\n     2); c = 3\x0c\rd = 4\n"
    assert statement_texts(ast.parse(source), source) == ["a = 'é\u2028x'", "b = (1,\n     2)", "c = 3", "d = 4"]
    edited = single_number_edit("create_primitive(name='é', location=[1.5])\n", random.Random(1))
    assert edited.startswith("create_primitive(name='é', location=[") and "1.5]" not in edited


def test_next_baseline_refuses_unpredicted_objects():
    analysis = analyse(ast.parse("create_primitive(name='a')\n"))
    assert next_baseline(analysis, {0: (["a"], [])}).created == {0: frozenset({"a"})}
    assert next_baseline(analysis, {0: (["a.001"], [])}) is not None
    assert next_baseline(analysis, {0: (["a", "helper_empty"], [])}) is None


# ---------------------------------------------------------------- incremental == full (real Blender)

@pytest.fixture(scope="module")
def executors():
    with Executor(timeout=60.0) as incremental, Executor(timeout=60.0, incremental=False) as full:
        yield incremental, full


def assert_same(a: Result, b: Result) -> None:
    assert a.ok == b.ok, (a.error, b.error)
    if not a.ok:
        assert (a.error.kind, a.error.type, a.error.line) == (b.error.kind, b.error.type, b.error.line)
    assert list(a.parts) == list(b.parts)
    for name, part in a.parts.items():
        np.testing.assert_allclose(part.vertices, b.parts[name].vertices, atol=1e-6, err_msg=name)
        # Same triangles; their order may differ (Blender's bevel orders faces by run history).
        np.testing.assert_array_equal(_triangle_set(part.faces), _triangle_set(b.parts[name].faces), err_msg=name)


def _triangle_set(faces: np.ndarray) -> np.ndarray:
    """Triangles rotated to start at their lowest index (orientation kept), sorted."""
    first = np.argmin(faces, axis=1)
    rolled = np.stack([faces[np.arange(len(faces)), (first + i) % 3] for i in range(3)], axis=1)
    return rolled[np.lexsort(rolled.T[::-1])]


def test_reference_scripts_random_edits_equal_full_runs(executors, reference_script):
    path = reference_script
    incremental, full = executors
    rng = random.Random(f"edits-{path.stem}")
    source = path.read_text()
    assert incremental.run(source).ok
    modes = []
    for _ in range(6):
        edited = single_number_edit(source, rng)
        got = incremental.run(edited)
        assert_same(got, full.run(edited))
        modes.append(got.mode)
        if got.ok:  # like a user, keep editing from the last version that worked
            source = edited
    if _lineages(source) > 1:  # with a single lineage every edit re-runs everything, as a full run
        assert "incremental" in modes


def _lineages(source: str) -> int:
    groups: list[set[str]] = []
    for statement in analyse(ast.parse(source)).body:
        touching = [g for g in groups if g & statement.names]
        merged = set(statement.names).union(*touching)
        groups = [g for g in groups if not g & statement.names] + [merged]
    return len(groups)


@pytest.mark.parametrize("old, new, reruns", [
    ("scale=[0.2, 0.2, 1.0]", "scale=[0.25, 0.2, 0.8]", 3),  # boolean operand
    ("[0.3, -0.8, 0.0]", "[0.35, -0.7, 0.1]", 3),  # joined part
    ("radius=0.05", "radius=0.03", 2),  # sweep profile
    ("bevel(name='lone', width=0.1, segments=2)\n", "", 1),  # statement deleted
    ("location=[3.0, 0.0, 0.0]", "location=[3.0, 0.5, 0.0]", 2),  # second of two duplicates
    ("create_primitive(name='leg_b'", "create_primitive(name='leg_c'", 3),  # renamed part
])
def test_dependent_statements_equal_full_runs(executors, old, new, reruns):
    incremental, full = executors
    assert incremental.run(SYNTHETIC).ok
    assert old in SYNTHETIC
    edited = SYNTHETIC.replace(old, new)
    if "leg_c" in new:
        edited = edited.replace("'leg_b']", "'leg_c']")
    got = incremental.run(edited)
    assert got.mode == "incremental" and got.statements_run == reruns
    assert_same(got, full.run(edited))


def test_inserted_and_reordered_statements(executors):
    incremental, full = executors
    assert incremental.run(SYNTHETIC).ok
    lines = SYNTHETIC.splitlines(keepends=True)
    lines[8:10], lines[10:12] = lines[10:12], lines[8:10]  # swap two independent parts (hex+rail, lone+bevel)
    lines.insert(5, "create_primitive(name='extra', primitive_type='cone', location=[0.0, 2.0, 0.0])\n")
    edited = "".join(lines)
    got = incremental.run(edited)
    assert got.ok and got.mode == "incremental" and "extra" in got.parts
    assert_same(got, full.run(edited))


def test_failed_incremental_edit_reports_like_a_full_run(executors):
    incremental, full = executors
    assert incremental.run(SYNTHETIC).ok
    lines = SYNTHETIC.splitlines(keepends=True)
    lines[8], lines[9] = lines[9], lines[8]  # the sweep now runs before its profile exists
    edited = "".join(lines)
    got = incremental.run(edited)
    assert not got.ok and got.error.type == "KeyError" and got.error.line == 9
    assert_same(got, full.run(edited))
    assert incremental.run(SYNTHETIC).mode == "full"  # no baseline after a failure


@pytest.mark.worker
def test_worker_restart_drops_the_baseline():
    with Executor(timeout=3.0, trusted=True) as executor:
        assert executor.run(SYNTHETIC).ok
        assert executor.run(SYNTHETIC.replace("radius=0.05", "radius=0.04")).mode == "incremental"
        assert executor.run("while True:\n    pass\n").error.kind == "timeout"
        again = executor.run(SYNTHETIC)
        assert again.ok and again.mode == "full"


def test_unanalysable_script_runs_fully_and_stays_correct(executors):
    incremental, full = executors
    script = SYNTHETIC + "size = 0.2\ncreate_primitive(name='var', scale=[size, size, size])\n"
    assert incremental.run(script).ok
    edited = script.replace("size = 0.2", "size = 0.3")
    got = incremental.run(edited)
    assert got.mode == "full" and got.statements_run == len(ast.parse(edited).body)
    assert_same(got, full.run(edited))


def test_unchanged_script_reuses_everything(executors):
    incremental, _ = executors
    first = incremental.run(SYNTHETIC)
    again = incremental.run(SYNTHETIC.replace("delete_all()\n", "delete_all()\n\n# just a comment\n"))
    assert again.mode == "incremental" and again.statements_run == 0
    assert_same(again, first)



def test_only_changed_parts_cross_the_pipe_and_results_share_no_arrays(executors):
    """A one-number edit brings one part's arrays from the worker (the others are the executor's copies of the last
    reply's), and still every result owns its arrays: changing one result's never reaches the next."""
    incremental, full = executors
    replies = []
    request = incremental._worker.request

    def spy(message, timeout):
        reply = request(message, timeout)
        replies.append(reply)
        return reply

    incremental._worker.request = spy
    try:
        first = incremental.run(SYNTHETIC)
        edited = SYNTHETIC.replace("location=[2.0, 0.0, 0.0]", "location=[2.0, 0.5, 0.0]")
        got = incremental.run(edited)
    finally:
        del incremental._worker.request
    assert got.mode == "incremental"
    assert sorted(n for n, arrays in replies[-1]["parts"].items() if arrays is not None) == ["dup", "dup.001"]
    assert_same(got, full.run(edited))
    for name in first.parts:
        assert first.parts[name].vertices is not got.parts[name].vertices
    got.parts["box"].vertices[:] = 0
    assert_same(incremental.run(SYNTHETIC), first)


# ---------------------------------------------------------------- synthesized programs, mixed edits (regression)
# The synthesis generators' object programs (many lineages) under chains of number and structural edits: the
# shapes the hunt in benchmarks/incremental_equivalence.py ran hundreds of. Families whose full runs are not
# reproducible themselves (bridge_loop, boolean: face order varies run to run) are left out.

@pytest.mark.parametrize("category, seed", [("chair", 3), ("desk_lamp", 11), ("bookcase", 5), ("office_chair", 2)])
def test_synthesized_objects_mixed_edits_equal_full_runs(executors, category, seed):
    from inference.synthesis.codegen import IDENTITY, render_script
    from inference.synthesis.pipeline import draft

    incremental, full = executors
    d = draft("object", category, seed)
    source = render_script(d.parts, IDENTITY, d.object_name)
    assert incremental.run(source).ok
    rng = random.Random(f"mixed-{category}-{seed}")
    modes = []
    for kind in ("number", *STRUCTURAL_EDITS, "number"):
        edited = single_number_edit(source, rng) if kind == "number" else structural_edit(source, rng, kind)
        got = incremental.run(edited)
        assert_same(got, full.run(edited))
        modes.append(got.mode)
        if got.ok:
            source = edited
    assert modes.count("incremental") >= 4, modes


def test_a_name_blender_would_cut_is_refused_in_both_modes(executors):
    incremental, full = executors
    assert incremental.run(SYNTHETIC).ok
    long_name = "n" * 80  # Blender would cut it to 63 bytes (an object the analysis did not predict): refused now
    edited = SYNTHETIC + f"create_primitive(name='{long_name}', primitive_type='cube', location=[4.0, 0.0, 0.0])\n"
    got = incremental.run(edited)
    assert not got.ok and got.error.type == "ValueError" and "is 80 bytes long" in got.error.message
    assert_same(got, full.run(edited))
    assert incremental.run(SYNTHETIC).ok
