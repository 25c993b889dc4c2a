"""The untrusted-script policy: static refusals with line numbers, restricted builtins, and trusted=True."""

from __future__ import annotations

import ast

import pytest

from shape_api.executor import Executor
from shape_api.executor.sandbox import (
    ModuleSnapshot,
    SandboxViolation,
    check_script,
    module_problem,
    restricted_builtins,
)

HEADER = "import bpy\nfrom math import radians, pi\nfrom bpy_lib import *\n"  # 3 lines


@pytest.mark.parametrize("line, fragment", [
    ("import os", "module 'os'"),
    ("import subprocess as sp", "module 'subprocess'"),
    ("from shutil import rmtree", "module 'shutil'"),
    ("import numpy.ctypeslib", "module 'numpy.ctypeslib'"),
    ("from . import sibling", "relative import"),
    ("from shape_api.executor import Executor", "module 'shape_api.executor'"),
    ("import shape_api.bpy_lib._scene", "module 'shape_api.bpy_lib._scene'"),
    ("x = shape_api.executor", "attribute 'executor'"),
    ("np.ma.dump(np.zeros(2), 'x.pkl')", "attribute 'dump'"),
    ("from random import _os", "private import of '_os'"),
    ("from numpy import load", "import of 'load' from 'numpy'"),
    ("open('/etc/passwd')", "builtin 'open'"),
    ("exec('x = 1')", "builtin 'exec'"),
    ("eval('1')", "builtin 'eval'"),
    ("compile('1', 'f', 'eval')", "builtin 'compile'"),
    ("__import__('os')", "'__import__'"),
    ("getattr(bpy, 'ops')", "builtin 'getattr'"),
    ("setattr(bpy, 'x', 1)", "builtin 'setattr'"),
    ("delattr(bpy, 'x')", "builtin 'delattr'"),
    ("g = globals()", "builtin 'globals'"),
    ("l = locals()", "builtin 'locals'"),
    ("v = vars()", "builtin 'vars'"),
    ("input()", "builtin 'input'"),
    ("breakpoint()", "builtin 'breakpoint'"),
    ("f = eval", "builtin 'eval'"),
    ("x = ().__class__", "dunder attribute '__class__'"),
    ("b = __builtins__", "dunder name '__builtins__'"),
    ("import math as __builtins__", "dunder name '__builtins__'"),
    ("def f(__x): pass", "dunder name '__x'"),
    ("x = random._os", "private attribute '_os'"),
    ("x = np.lib.npyio", "attribute 'lib'"),
    ("np.save('x.npy', np.zeros(3))", "attribute 'save'"),
    ("bpy.ops.wm.save_as_mainfile(filepath='/tmp/x.blend')", "attribute 'wm'"),
    ("bpy.utils.execfile('x.py')", "attribute 'utils'"),
    ("f = (i for i in ()).gi_frame", "attribute 'gi_frame'"),
    # string-formatting reads attributes and items named in the template
    ("print('{0.__class__}'.format(()))", "format template field '0.__class__'"),
    ("print('{0.__globals__[os]}'.format(create_primitive))", "format template field '0.__globals__[os]'"),
    ("print('{:{0.real}}'.format(1))", "format template field"),
    ("print(t.format(1))", "non-literal template"),
    ("print(str.format('{0.__class__}', 1))", "non-literal template"),
    ("print('{x.real}'.format_map({'x': 1}))", "attribute 'format_map'"),
    # string-keyed RNA access would reach bpy.data.libraries / texts past the attribute check
    ("bpy.data.path_resolve('libraries').write('/tmp/x.blend', set())", "attribute 'path_resolve'"),
    ("t = bpy.data.path_resolve('texts')", "attribute 'path_resolve'"),
    # Python drivers evaluate their expression with full builtins once auto-execution is on
    ("d = bpy.data.objects[0].driver_add('location', 0)", "attribute 'driver_add'"),
    ("fc.expression = \"__import__('os')\"", "attribute 'expression'"),
    ("p.filepaths.use_scripts_auto_execute = True", "attribute 'use_scripts_auto_execute'"),
    ("copy.dispatch_table[int] = print", "attribute 'dispatch_table'"),
    ("g = np.emath.nx.operator.attrgetter('__globals__')(create_primitive)", "attribute 'operator'"),
    ("w = np.rec.warnings", "attribute 'warnings'"),
    ("bpy.ops.console.execute()", "attribute 'console'"),
    ("x = np.ctypeslib.as_array", "attribute 'ctypeslib'"),
    ("np.os.system('true')", "attribute 'os'"),
    ("x = np.load('x.npy', allow_pickle=True)", "attribute 'load'"),
    ("x = np.fromfile('/etc/passwd')", "attribute 'fromfile'"),
    ("np.zeros(3).tofile('/tmp/x')", "attribute 'tofile'"),
    ("x = bpy.app.handlers", "attribute 'app'"),
    ("x = bpy.path.abspath('//')", "attribute 'path'"),
    ("bpy.ops.script.python_file_run(filepath='x.py')", "attribute 'script'"),
    ("bpy.ops.preferences.addon_enable(module='x')", "attribute 'preferences'"),
    ("m = bpy.data.texts.new('x').as_module()", "attribute 'texts'"),
    ("x = math.__loader__", "dunder attribute '__loader__'"),
    ("f = np.ma.core.re.enum.bltns.open('/etc/passwd')", "attribute 're'"),
    ("bpy.ops.cachefile.open(filepath='/etc/passwd')", "attribute 'open'"),
    ("print(f'{().__class__}')", "dunder attribute '__class__'"),
])
def test_static_refusals_name_construct_and_line(line, fragment):
    script = HEADER + "\n" + "x = 1\n" + line + "\n"
    with pytest.raises(SandboxViolation) as info:
        check_script(ast.parse(script))
    assert fragment in info.value.message
    assert info.value.line == 6


def test_plain_format_templates_pass():
    check_script(ast.parse("name = 'leg_{}'.format(3)\ntext = '{0:>4} {x:.2f} {{literal}}'.format(1, x=2.0)\n"))


def test_first_violation_by_line_is_reported():
    with pytest.raises(SandboxViolation) as info:
        check_script(ast.parse("x = 1\ny = [eval('2'),\n     __import__('os')]\nimport os\n"))
    assert info.value.line == 2 and "eval" in info.value.message


def test_memoised_check_keeps_line_numbers():
    for prefix in ("", "x = 1\n\n", "def f():\n    return 1\n"):
        script = prefix + "y = 2\nz = [1,\n     ().__class__]\n"
        with pytest.raises(SandboxViolation) as info:
            check_script(ast.parse(script), script)
        assert info.value.line == prefix.count("\n") + 3 and "__class__" in info.value.message


def test_reference_style_script_passes():
    check_script(ast.parse(HEADER + "import math, random, copy, bmesh, mathutils\nimport numpy as np\n"
                           "from shape_api.bpy_lib import create_primitive\nfrom mathutils import Vector\n"
                           "delete_all()\ncreate_primitive(name='a', location=[math.cos(pi), np.sqrt(2), 0])\n"))


def test_module_policy():
    assert module_problem("shape_api.bpy_lib") is None and module_problem("numpy.linalg") is None
    assert module_problem("bpy_lib") is None and module_problem("mathutils.bvhtree") is None
    assert module_problem("sys") and module_problem("shape_api._secret") and module_problem("bpy.utils")


def test_restricted_builtins_withhold_and_guard():
    safe = restricted_builtins()
    for name in ("open", "exec", "eval", "compile", "getattr", "setattr", "delattr", "globals", "locals", "vars",
                 "input", "breakpoint"):
        assert name not in safe
    assert safe["len"] is len and "__build_class__" in safe
    assert safe["__import__"]("math").pi > 3
    with pytest.raises(SandboxViolation, match="'os'"):
        safe["__import__"]("os")
    with pytest.raises(SandboxViolation, match="relative"):
        safe["__import__"]("x", None, None, (), 1)
    with pytest.raises(SandboxViolation, match="_os"):
        safe["__import__"]("random", None, None, ("_os",), 0)


@pytest.fixture(scope="module")
def untrusted():
    with Executor(timeout=30.0) as executor:
        yield executor


def test_executor_refuses_before_running(untrusted):
    res = untrusted.run(HEADER + "print('never')\nimport os\n")
    assert not res.ok and res.stdout == ""
    assert res.error.kind == "security" and res.error.line == 5 and "'os'" in res.error.message


def test_runtime_builtins_are_restricted_in_the_worker(untrusted):
    res = untrusted.run("import bpy_lib\nimport math\nprint(sorted(dir()))\n")
    assert res.ok and res.stdout == "['__builtins__', '__name__', 'bpy_lib', 'math']\n"
    for name in ("help", "exit", "memoryview"):  # statically allowed, absent from the worker's builtins
        res = untrusted.run(f"x = 1\nprint({name})\n")
        assert res.error.kind == "script" and res.error.type == "NameError" and res.error.line == 2


def test_untrusted_reference_style_run(untrusted):
    res = untrusted.run(HEADER + "delete_all()\ncreate_primitive(name='ok_1', primitive_type='cube')\n")
    assert res.ok and list(res.parts) == ["ok_1"]


@pytest.mark.worker
def test_trusted_lifts_the_policy():
    with Executor(trusted=True, timeout=30.0) as trusted:
        res = trusted.run("import os\nprint(os.getpid() > 0, getattr(os, 'sep'), ().__class__.__name__)\n")
    assert res.ok and res.stdout == "True / tuple\n"


@pytest.mark.parametrize("call, fragment", [
    ("bpy.ops.anim.keying_set_export(filepath=TARGET)", "category 'anim'"),  # writes a Python file
    ("bpy.ops.anim.keying_set_export(**{'filepath': TARGET})", "category 'anim'"),
    ("bpy.ops.sequencer.export_subtitles(filepath=TARGET)", "category 'sequencer'"),
    ("bpy.ops.uv.export_layout(filepath=TARGET)", "takes file paths (filepath)"),
    ("bpy.ops.object.empty_image_add(filepath=TARGET)", "takes file paths (filepath)"),
    ("bpy.ops.outliner.orphans_purge()", "category 'outliner'"),
])
def test_operator_guard_refuses_at_run_time(untrusted, tmp_path, call, fragment):
    target = tmp_path / "escape.out"
    res = untrusted.run(HEADER + f"TARGET = {str(target)!r}\n" + call + "\n")
    assert res.error.kind == "security" and res.error.line == 5, res.error
    assert fragment in res.error.message and not target.exists()


def test_operator_guard_keeps_geometry_operators(untrusted):
    res = untrusted.run(HEADER + "delete_all()\nbpy.ops.mesh.primitive_cube_add(size=2)\n"
                        "bpy.ops.object.select_all(action='SELECT')\nbpy.ops.transform.translate(value=(1, 0, 0))\n")
    assert res.ok, res.error
    assert list(res.parts) == ["Cube"] and res.parts["Cube"].vertices[:, 0].min() > -0.01


def test_module_monkeypatching_does_not_reach_the_next_script(untrusted):
    res = untrusted.run("import math\nimport bpy_lib\nmath.pi = 3\nbpy_lib.create_primitive = len\n"
                        "math.extra = 1\ndel math.tau\nprint(math.pi)\n")
    assert res.ok and res.stdout == "3\n"
    res = untrusted.run("import math\nimport mathutils.bvhtree\nfrom bpy_lib import *\n"
                        "print(math.pi > 3.14, hasattr(math, 'extra'), math.tau > 6, create_primitive is len)\n")
    assert res.ok and res.stdout == "True False True False\n"



def test_module_snapshot_undoes_every_kind_of_change_and_only_those(monkeypatch):
    """In process (no Blender): the snapshot's fast check passes untouched modules and catches each change, also one
    that keeps the keys and the objects (two names deleted and re-added, each bound to the other's object)."""
    import sys
    import types

    first, second, sub = object(), object(), types.ModuleType("math.snapshot_probe.sub")
    probe = types.ModuleType("math.snapshot_probe")
    probe.a, probe.b, probe.c = first, second, 3
    monkeypatch.setitem(sys.modules, probe.__name__, probe)
    snapshot = ModuleSnapshot()
    assert snapshot.restore() == []  # nothing changed anywhere
    del probe.a, probe.b
    probe.b, probe.a = first, second  # the same keys and objects as before, each name bound to the other's
    assert snapshot.restore() == ["math.snapshot_probe"] and probe.a is first and probe.b is second
    probe.c, probe.extra, probe.sub = 4, 1, sub
    del probe.a
    assert snapshot.restore() == ["math.snapshot_probe"]
    assert (probe.a, probe.c, hasattr(probe, "extra"), probe.sub) == (first, 3, False, sub)  # a submodule stays


def test_script_that_breaks_blenders_frame_gets_a_fresh_worker(untrusted):
    pid = untrusted.worker_pid
    res = untrusted.run(HEADER + "bpy.data.batch_remove(list(bpy.data.screens))\n")
    assert res.ok and untrusted.worker_pid != pid
    with pytest.raises(RuntimeError, match="no successful run"):
        untrusted.save_blend("/tmp/never.blend")
    res = untrusted.run(HEADER + "print(len(bpy.data.screens) > 0)\ndelete_all()\ncreate_primitive(name='a')\n")
    assert res.ok and res.stdout == "True\n" and list(res.parts) == ["a"]


CRAWL = '''
import builtins, sys, types
import bmesh, bpy, copy, math, mathutils, numpy, random
import bpy_lib, shape_api
from shape_api.executor.sandbox import ALLOWED_MODULES, FORBIDDEN_BUILTINS, REACHABLE_MODULES, _attribute_problem

dangerous = {id(getattr(builtins, n)): n for n in FORBIDDEN_BUILTINS}
frontier = [(m.__name__, m) for m in (bmesh, bpy, copy, math, mathutils, numpy, random, bpy_lib, shape_api)]
seen, found = set(), set()
for depth in range(7):
    following = []
    for path, obj in frontier:
        if id(obj) in seen:
            continue
        seen.add(id(obj))
        if (isinstance(obj, types.ModuleType) and obj.__name__.split(".")[0] not in ALLOWED_MODULES
                and obj.__name__ not in REACHABLE_MODULES):
            found.add(f"module {obj.__name__} at {path}")
        if id(obj) in dangerous:
            found.add(f"builtin {dangerous[id(obj)]} at {path}")
        if not isinstance(obj, (types.ModuleType, type)):
            continue
        for attr in dir(obj):
            if not _attribute_problem(attr, attr):
                try:
                    following.append((f"{path}.{attr}", getattr(obj, attr)))
                except Exception:
                    pass
    frontier = following
print(len(seen), sorted(found))
'''


@pytest.mark.worker
def test_no_other_module_or_forbidden_builtin_is_reachable_by_allowed_attributes():
    """Crawl the allowed modules (in a worker, with Blender loaded) through every attribute name the static
    check lets through, seven levels deep (the graph saturates at about 5,000 objects): no module outside the
    allowed list and no refused builtin may turn up (np.emath.nx.operator.attrgetter reads '__globals__')."""
    with Executor(trusted=True, timeout=120.0) as trusted:
        res = trusted.run(CRAWL)
    assert res.ok, res.error
    visited, found = res.stdout.split(" ", 1)
    assert int(visited) > 3000 and found.strip() == "[]", found
