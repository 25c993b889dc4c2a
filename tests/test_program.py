"""shape_api.program: the program format (header, blocks, names), number styles and the literal scan."""

from __future__ import annotations

import pytest

from shape_api import program
from shape_api.api import API
from shape_api.program import (
    HEADER,
    ProgramFrame,
    format_step,
    parse_blocks,
    parse_frame,
    render_header,
    render_program,
    script_body,
    with_frame,
)


def test_render_and_parse_blocks_round_trip():
    code = program.render_program([("seat", "create_primitive(name='seat_1')"),
                                   ("leg", "create_primitive(name='leg_2')\nbevel(name='leg_2', width=0.01)")],
                                  "chair")
    assert code.startswith(program.HEADER + "\n# object name: chair\n")
    blocks = program.parse_blocks(code)
    assert [(b.index, b.label, b.names) for b in blocks] == [(1, "seat", ("seat_1",)), (2, "leg", ("leg_2", "leg_2"))]
    assert program.block_code(code, blocks[1]) == "create_primitive(name='leg_2')\nbevel(name='leg_2', width=0.01)"
    assert program.script_body(code).startswith("# object name: chair")
    lone = program.render_program([("cube", "create_primitive(name='cube_1')")])
    assert lone == program.HEADER + "\ncreate_primitive(name='cube_1')\n"


def test_names():
    assert program.part_name("leg", 3) == "leg_3"
    assert program.base_name("leg_3.001") == "leg_3" and program.base_name("leg_3.1000") == "leg_3"
    assert program.base_name("a.b") == "a.b" and program.base_name("leg_1") == "leg_1"
    assert program.name_stem("circle_3") == "circle" and program.name_stem("circle") == "circle"


@pytest.mark.parametrize("value, digits, style, text", [
    (0.1234567, 3, "short", "0.123"), (0.004567, 3, "short", "0.00457"), (-0.0, 3, "short", "0.0"),
    (0.1234567, 4, "significant", "0.1235"), (2.0, 6, "significant", "2.0"), (1.5e-9, 3, "significant", "1.5e-09"),
    (-0.00001, 4, "decimals", "0.0"), (0.1 + 0.2, 4, "decimals", "0.3"), (2.0, 4, "decimals", "2.0"),
])
def test_number_styles(value, digits, style, text):
    assert program.format_number(value, digits, style) == text


def test_number_errors():
    with pytest.raises(ValueError, match="non-finite"):
        program.format_number(float("inf"), 3, "significant")
    with pytest.raises(ValueError, match="style must be"):
        program.format_number(1.0, 3, "long")
    with pytest.raises(TypeError, match="cannot write a dict"):
        program.format_value({"a": 1})
    assert program.format_value([1, 2.5, "x", None, True]) == "[1, 2.5, 'x', None, True]"


def test_call_at_binds_positional_literals_with_the_api_table():
    src = "create_polygon('hex', 6, [0.0, -1.5, 2])\nbevel(name='hex', width=0.01, segments=4)\n"
    sites = [program.call_at(src, 2, API), program.call_at(src, src.index("bevel") + 2, API)]
    assert [s.func for s in sites] == ["create_polygon", "bevel"]
    assert [(lit.label, lit.value, lit.integer) for lit in sites[0].literals] == [
        ("sides", 6.0, True), ("location[0]", 0.0, False), ("location[1]", -1.5, False), ("location[2]", 2.0, False)]
    width = sites[1].literals[0]
    new = program.replace_literal(src, width, "0.025")
    assert "width=0.025, segments=4" in new and program.call_at("def (", 1) is None
    with pytest.raises(ValueError, match="script changed"):
        program.replace_literal(new, sites[1].literals[1], "5")


def test_several_literals_are_replaced_at_once_and_floats_told_from_integers():
    src = "# pièce\ncreate_primitive(name='é', location=[1, -0.5, 2e-3], scale=[+0.25, 3.0, 4])\n"
    literals = [lit for site in program.call_sites(src) for lit in site.literals]
    assert [lit.written_as_float for lit in literals] == [False, True, True, True, True, False]
    floats = [lit for lit in literals if lit.written_as_float]
    new = program.replace_literals(src, [(lit, f"{i}.5") for i, lit in reversed(list(enumerate(floats)))])
    assert new == "# pièce\ncreate_primitive(name='é', location=[1, 0.5, 1.5], scale=[2.5, 3.5, 4])\n"
    assert program.replace_literals(src, []) == src
    with pytest.raises(ValueError, match="script changed"):
        program.replace_literals(new, [(floats[0], "7.0")])


def test_header_records_the_frame_and_reads_it_back():
    assert render_header() == HEADER and parse_frame(HEADER + "create_primitive(name='a')\n") == ProgramFrame()
    assert "# up" not in HEADER and "# units" not in HEADER  # the published convention is left unsaid
    code = render_program([("leg", "create_primitive(name='leg_1')")], "desk", ProgramFrame("Z", "m"))
    assert "# up: z\n# units: m\n\ndelete_all()" in code
    assert parse_frame(code) == ProgramFrame("z", "m") and not parse_frame(code).published
    assert parse_blocks(code)[0].label == "leg" and script_body(code).startswith("# object name: desk")
    assert with_frame(code, ProgramFrame()) == render_program([("leg", "create_primitive(name='leg_1')")], "desk")
    # frame comments after the first call are not the header's
    assert parse_frame(HEADER + "create_primitive(name='a')\n# up: z\n").up == "y"
    with pytest.raises(ValueError, match=r"line 4: up axis 'w' is not one of y, -y, z, -z, x, -x"):
        parse_frame("import bpy\nfrom math import radians, pi\nfrom bpy_lib import *\n# up: w\n")


@pytest.mark.parametrize(("value", "step", "text"), [
    (0.7351234, 0.0012, "0.735"), (735.123, 1.2, "735.0"), (7.35123e-10, 1.2e-12, "7.35e-10"),
    (1234.5678e9, 1e9, "1235000000000.0"), (3.3e21, 1e18, "3.3e+21"), (-0.00004, 0.001, "0.0"),
    (0.015, 0.0012, "0.015")])
def test_lengths_written_to_a_step_keep_their_value_at_any_scale(value, step, text):
    assert format_step(value, step) == text
    assert abs(float(text) - value) <= step


def test_format_step_errors():
    with pytest.raises(ValueError, match="non-finite"):
        format_step(float("nan"), 0.1)
    with pytest.raises(ValueError, match="step must be a positive number"):
        format_step(1.0, 0.0)
