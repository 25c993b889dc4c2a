"""The one API table (shape_api.api): read from the bpy_lib sources, and equal to the real, imported bpy_lib."""

from __future__ import annotations

import json

import pytest

from shape_api import api
from shape_api.executor import Executor

REAL_SIGNATURES = """
import inspect, json, bpy_lib
table = {}
for name in dir(bpy_lib):
    f = getattr(bpy_lib, name)
    if inspect.isfunction(f) and f.__module__.startswith("shape_api.bpy_lib"):
        table[name] = [(p.name, p.kind.name, None if p.default is p.empty else repr(p.default))
                       for p in inspect.signature(f).parameters.values()]
print(json.dumps(table))
"""
KINDS = {"POSITIONAL_OR_KEYWORD": "positional", "POSITIONAL_ONLY": "positional", "VAR_POSITIONAL": "vararg",
         "KEYWORD_ONLY": "keyword_only", "VAR_KEYWORD": "varkw"}


@pytest.mark.worker
def test_table_equals_the_imported_bpy_lib():
    """Every function ``from bpy_lib import *`` gives a script is in the table, with the same parameters, kinds
    and defaults, and nothing else is."""
    with Executor(trusted=True, timeout=60.0) as executor:
        res = executor.run(REAL_SIGNATURES)
    assert res.ok, res.error
    real = json.loads(res.stdout)
    assert set(api.API) == set(real), sorted(set(api.API) ^ set(real))
    for name, params in real.items():
        table = [(p.name, p.kind, None if p.default is None else repr(p.value())) for p in api.API[name].params]
        assert table == [(n, KINDS[k], d) for n, k, d in params], name


def test_every_function_has_one_role():
    scene, pure = set(api.SCENE_FUNCTIONS), set(api.PURE_FUNCTIONS)
    assert scene | pure | {api.RESET_FUNCTION} <= set(api.API)
    assert not scene & pure and api.RESET_FUNCTION not in scene | pure
    assert api.CREATORS <= scene
    # Left out of the name analysis on purpose (a full run handles them): deleting by name and reading faces.
    assert set(api.API) - scene - pure - {api.RESET_FUNCTION} == {"delete_obj", "get_faces"}


def test_object_args_follow_the_signatures():
    curve = api.SCENE_FUNCTIONS["create_curve"]
    assert curve.order == ("name", "profile_name") and curve.names == {"name", "profile_name"}
    assert api.SCENE_FUNCTIONS["create_trapezoid_body"].defaults == {"name": "trapezoid_body"}
    assert api.SCENE_FUNCTIONS["array_2d"].order[-2:] == ("start_cap", "end_cap")
    assert api.API["bevel"].param("segments").value() == 8 and api.API["bevel"].param("width").default is None


def test_value_checks_read_the_modules_own_checks():
    checks = api.value_checks()
    assert set(checks) == set(api.API)
    primitive = checks["create_primitive"]
    assert primitive.vectors == {"location": 3, "scale": 3} and "cube" in primitive.choices["primitive_type"]
    assert checks["create_curve"].knots and not primitive.knots
    assert all(set(c.vectors) | set(c.choices) <= {p.name for p in api.API[f].params} for f, c in checks.items())


def test_load_signatures_skips_private_and_broken_modules(tmp_path):
    (tmp_path / "_hidden.py").write_text("def secret(): pass\n")
    (tmp_path / "broken.py").write_text("def oops(:\n")
    (tmp_path / "shown.py").write_text("def shown(a, *b, c=1, **d):\n    'Doc.'\n")
    sigs = api.load_signatures(tmp_path)
    assert list(sigs) == ["shown"]
    assert [(p.name, p.kind) for p in sigs["shown"].params] == [
        ("a", "positional"), ("b", "vararg"), ("c", "keyword_only"), ("d", "varkw")]
