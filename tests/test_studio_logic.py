"""Qt-free studio logic: customizer literals, part code blocks, ast-derived completion, recovery store."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest

from app import code_blocks, completion, customizer
from app.recovery import RecoveryStore
from shape_api.api import BPY_LIB_DIR

SCRIPT = """from bpy_lib import *

delete_all()

# part_1: seat
create_primitive(name='seat_1', primitive_type='cube', location=[0.0, -0.07, 0.0], scale=[0.3, 0.02, 0.3])

# part_2: leg
create_circle(name='circle_2', radius=0.02, center='MEDIAN')
create_curve(name='leg_2', profile_name='circle_2', control_points=[[0.1, -0.5, 0.1], [0.1, 0.0, 0.1]],
             handle_type=[1, 1, 1, 1], bevel_segments=8)  # é in a comment shifts bytes, not chars
"""


def test_call_at_finds_numeric_literals_with_byte_ranges():
    data = SCRIPT.encode()
    offset = data.index(b"scale=")
    site = customizer.call_at(SCRIPT, offset)
    assert site is not None and site.func == "create_primitive"
    labels = [lit.label for lit in site.literals]
    assert labels == ["location[0]", "location[1]", "location[2]", "scale[0]", "scale[1]", "scale[2]"]
    neg = site.literals[1]
    assert neg.value == pytest.approx(-0.07) and neg.text == "-0.07"
    assert data[neg.start:neg.end] == b"-0.07"
    assert not any(lit.integer for lit in site.literals)


def test_integer_args_and_nested_lists():
    offset = SCRIPT.encode().index(b"bevel_segments")
    site = customizer.call_at(SCRIPT, offset)
    assert site.func == "create_curve"
    by_label = {lit.label: lit for lit in site.literals}
    assert by_label["control_points[1][2]"].value == pytest.approx(0.1)
    assert by_label["bevel_segments"].integer and by_label["handle_type[3]"].integer
    assert not by_label["control_points[0][1]"].integer
    assert customizer.is_integer_arg("count_2") and not customizer.is_integer_arg("scale")


def test_rewrite_changes_exactly_one_literal():
    site = customizer.call_at(SCRIPT, SCRIPT.index("scale="))
    lit = next(lit for lit in site.literals if lit.label == "scale[1]")
    new, start, end, text = customizer.rewrite(SCRIPT, lit, 0.125)
    assert text == "0.125" and (start, end) == (lit.start, lit.end)
    assert new.replace("scale=[0.3, 0.125, 0.3]", "scale=[0.3, 0.02, 0.3]") == SCRIPT
    # The tree is unchanged except for that one constant.
    diff = [(a.value, b.value) for a, b in zip(ast.walk(ast.parse(SCRIPT)), ast.walk(ast.parse(new)), strict=True)
            if isinstance(a, ast.Constant) and a.value != b.value]
    assert diff == [(0.02, 0.125)]
    with pytest.raises(ValueError, match="script changed"):
        customizer.rewrite(new, lit, 0.5)


def test_format_number():
    assert customizer.format_number(0.1 + 0.2, False) == "0.3"
    assert customizer.format_number(2.0, False) == "2.0"
    assert customizer.format_number(-0.00001, False) == "0.0"
    assert customizer.format_number(7.6, True) == "8"
    with pytest.raises(ValueError, match="non-finite"):
        customizer.format_number(float("nan"), False)


def test_call_at_outside_call_or_bad_code():
    assert customizer.call_at(SCRIPT, 0) is None
    assert customizer.call_at("create_primitive(name='a', scale=[1,", 20) is None


def test_blocks_map_parts_both_ways():
    blocks = code_blocks.parse_blocks(SCRIPT)
    assert [(b.index, b.label) for b in blocks] == [(1, "seat"), (2, "leg")]
    seat, leg = blocks
    assert seat.start_line == 5 and seat.end_line == 6
    assert leg.start_line == 8 and leg.end_line == len(SCRIPT.splitlines())
    assert code_blocks.block_for_part(blocks, "leg_2") is leg
    assert code_blocks.block_for_part(blocks, "seat_1.001") is seat
    assert code_blocks.block_for_part(blocks, "nothing") is None
    assert code_blocks.block_at_line(blocks, 10) is leg and code_blocks.block_at_line(blocks, 2) is None
    assert code_blocks.parts_of_block(leg, ["seat_1", "leg_2"]) == ["leg_2"]


def test_blocks_without_part_comments_and_batches():
    src = "a = create_primitive('cube_a')\ncreate_curve(name=['c1', 'c2'])\nx = 1\n"
    blocks = code_blocks.parse_blocks(src)
    assert [(b.start_line, b.names) for b in blocks] == [(1, ("cube_a",)), (2, ("c1", "c2"))]
    with pytest.raises(SyntaxError):
        code_blocks.parse_blocks("def (")


def test_completion_parses_sources_without_bpy(tmp_path):
    (tmp_path / "_private.py").write_text("def hidden(): pass\n")
    (tmp_path / "prims.py").write_text(
        '__all__ = ["make"]\n'
        'def make(name, size=1.0, *more, location=None, **kw):\n    """Make a thing.\n\n    Details."""\n'
        "def helper(x): pass\n")
    (tmp_path / "broken.py").write_text("def oops(:\n")
    sigs = completion.load_signatures(tmp_path)
    assert list(sigs) == ["make"]
    sig = sigs["make"]
    assert sig.head() == "make(name, size=1.0, *more, location=None, **kw)"
    assert sig.call_tip() == sig.head() + "\nMake a thing."
    start, end = sig.param_span(1)
    assert sig.head()[start:end] == "size=1.0"
    # Long signatures wrap, and the highlighted ranges still land on their parameters.
    wide = completion.Signature("wide", tuple(completion.Param(f"argument_{i}", "0.0", "positional")
                                              for i in range(12)), "", "m")
    lines = wide.head().split("\n")
    assert len(lines) > 1 and max(map(len, lines)) <= completion.TIP_WIDTH
    long_doc = completion.Signature("f", (), "word " * 60 + "\n\nDetails.", "m").call_tip()
    assert max(map(len, long_doc.split("\n"))) <= completion.TIP_WIDTH and "Details" not in long_doc
    for i in range(12):
        start, end = wide.param_span(i)
        assert wide.head()[start:end] == f"argument_{i}=0.0"
    assert completion.completions("", sigs, call="make") == ["location=", "name=", "size=", "make"]
    assert completion.completions("ma", sigs) == ["make"]


def test_real_api_signatures_come_from_bpy_lib_sources():
    sigs = completion.load_signatures()
    sources = [p for p in BPY_LIB_DIR.glob("*.py") if not p.name.startswith("_")]
    if not sources:
        pytest.skip("no bpy_lib family modules written yet")
    # Every public function defined in those files is offered, none hard-coded.
    defined = {n.name for p in sources for n in ast.parse(p.read_text()).body
               if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
    assert set(sigs) <= defined and sigs


@pytest.mark.gui  # imports the Qt studio (in a subprocess)
def test_studio_modules_never_import_blender():
    code = ("import sys\nfrom app import window, main\nfrom app.completion import api_signatures\n"
            "assert api_signatures()\nbad = sorted(m for m in sys.modules if m == 'bpy' or m.startswith('bpy.'))\n"
            "print(bad)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                         env={**os.environ, "QT_QPA_PLATFORM": "offscreen"})
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_recovery_round_trip_and_crash_detection(tmp_path):
    store = RecoveryStore(tmp_path)
    assert store.pending_recovery() is None
    store.begin_session()
    assert store.save("x = 1\n", Path("/tmp/a.py"), tmp_path / "mug.stl")
    assert not store.save("x = 1\n", Path("/tmp/a.py"), tmp_path / "mug.stl")  # unchanged: not written again
    # Still our own live session: nothing to recover.
    assert RecoveryStore(tmp_path).pending_recovery() is None
    # A lock left by a dead process means a crash.
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    store.lock_path.write_text(str(dead.pid))
    rec = RecoveryStore(tmp_path).pending_recovery()
    assert rec is not None and rec.text == "x = 1\n" and rec.script_path == Path("/tmp/a.py")
    assert rec.points_path == (tmp_path / "mug.stl").resolve()  # the input the script was made for
    store.end_session()
    assert not store.lock_path.exists() and RecoveryStore(tmp_path).pending_recovery() is None


def test_background_saves_land_in_order_and_never_after_a_discard(tmp_path):
    store = RecoveryStore(tmp_path)
    store.begin_session()
    for k in range(20):
        store.save_soon(f"x = {k}\n", Path("/tmp/a.py"))
    store.wait()
    assert store.buffer_path.read_text(encoding="utf-8") == "x = 19\n"  # the newest text, not an older one
    assert not store.save("x = 19\n", Path("/tmp/a.py"))  # already saved: the background write counted
    store.save_soon("x = 20\n")
    store.discard()  # waits for the queued write, then removes it: nothing stale to recover
    assert not store.buffer_path.exists() and not store.meta_path.exists()
    store.save_soon("x = 21\n")
    store.end_session()
    assert not store.buffer_path.exists() and not store.lock_path.exists()
    failures = []
    store.home.rename(tmp_path.with_name(tmp_path.name + "_gone"))  # the studio home vanished: writes fail
    store.save_soon("x = 22\n", on_error=failures.append)
    store.wait()  # reported to on_error, not raised here
    assert len(failures) == 1 and isinstance(failures[0], FileNotFoundError)


def test_studio_home_env_override(tmp_path, monkeypatch):
    from app.recovery import HOME_ENV, studio_home

    monkeypatch.setenv(HOME_ENV, str(tmp_path / "h"))
    assert studio_home() == tmp_path / "h" and (tmp_path / "h").is_dir()
    assert os.environ[HOME_ENV]


def test_call_context_tracks_nesting_strings_and_keywords():
    ctx = completion.call_context
    assert ctx("create_primitive(name='a, (b', scale=[1, 2") == ("create_primitive", 1, "scale")
    # After a keyword argument only another keyword may follow: no positional parameter is current.
    assert ctx("create_primitive(name='a', ") == ("create_primitive", -1, None)
    assert ctx("create_primitive(name='a', location=[0, 0, 0], ") == ("create_primitive", -1, None)
    assert ctx("f(1, ") == ("f", 1, None)
    assert completion.call_name_start("x = 1\nf(g(1), 2") == len("x = 1\n")
    assert completion.call_name_start("f(1)") is None
    assert ctx("f(g(1), 2") == ("f", 1, None)
    assert ctx("f(g(1, ") == ("g", 1, None)
    assert ctx("x = [1, 2") is None and ctx("f(1)") is None
    sig = completion.Signature("f", (completion.Param("a", None, "positional"),
                                     completion.Param("b", "2", "positional")), "", "m")
    assert completion.argument_index(sig, 0, "b") == 1 and completion.argument_index(sig, 5, None) == -1
    assert completion.argument_index(sig, -1, None) == -1
