"""The untrusted-script policy: static refusals with line numbers, restricted builtins, and trusted=True."""

from __future__ import annotations

import ast

import pytest

from shape_api.executor import Executor
from shape_api.executor.sandbox import SandboxViolation, check_script, module_problem, restricted_builtins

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
])
def test_static_refusals_name_construct_and_line(line, fragment):
    script = HEADER + "\n" + "x = 1\n" + line + "\n"
    with pytest.raises(SandboxViolation) as info:
        check_script(ast.parse(script))
    assert fragment in info.value.message
    assert info.value.line == 6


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


def test_trusted_lifts_the_policy():
    with Executor(trusted=True, timeout=30.0) as trusted:
        res = trusted.run("import os\nprint(os.getpid() > 0, getattr(os, 'sep'), ().__class__.__name__)\n")
    assert res.ok and res.stdout == "True / tuple\n"
