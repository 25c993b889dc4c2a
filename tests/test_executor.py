"""The executor: real Blender worker processes, their limits, crash recovery, output capture and the pool."""

from __future__ import annotations

import ast
import os
import pickle
import struct
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from shape_api.executor import Executor, ExecutorPool, Part, Result, ScriptError
from shape_api.executor.protocol import ChannelClosed, ChannelTimeout, recv, send
from shape_api.executor.result import merge_parts

pytestmark = pytest.mark.worker  # every test here runs programs in executor workers

TRIANGLE = textwrap.dedent("""\
    import bpy
    mesh = bpy.data.meshes.new("tri")
    mesh.from_pydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [], [(0, 1, 2)])
    obj = bpy.data.objects.new("tri", mesh)
    obj.location = (10.0, 0.0, 0.0)
    bpy.context.scene.collection.objects.link(obj)
    curve = bpy.data.objects.new("path", bpy.data.curves.new("path", "CURVE"))
    bpy.context.scene.collection.objects.link(curve)
    bpy.context.scene.collection.objects.link(bpy.data.objects.new("empty", None))
    print("built", len(bpy.data.objects))
""")


@pytest.fixture(scope="module")
def ex():
    with Executor(timeout=60.0) as executor:
        yield executor


@pytest.fixture(scope="module")
def limited():
    """Trusted (so scripts can crash it on purpose), with small time and memory limits. The time limit leaves
    room for a loaded machine: filling 256 MB takes ~0.8 s idle, and over 2 s was seen while CI ran the suite."""
    with Executor(timeout=5.0, memory_limit_mb=256, trusted=True) as executor:
        yield executor


def test_ok_run_returns_world_space_mesh_parts_only(ex):
    res = ex.run(TRIANGLE)
    assert isinstance(res, Result) and res.ok and res.error is None
    assert list(res.parts) == ["tri"]  # the curve and the empty are not parts
    part = res.parts["tri"]
    assert isinstance(part, Part)
    assert part.vertices.dtype == np.float32 and part.vertices.shape == (3, 3)
    assert part.faces.dtype == np.int32 and part.faces.shape == (1, 3)
    np.testing.assert_allclose(part.vertices[:, 0], [10.0, 11.0, 10.0])
    assert res.stdout == "built 3\n"
    assert res.seconds > 0


def test_bpy_lib_script_with_transform(ex):
    res = ex.run("from bpy_lib import *\ndelete_all()\n"
                 "create_primitive(name='box_1', primitive_type='cube', location=[1, 2, 3], scale=[0.5, 0.5, 0.5])\n")
    assert res.ok, res.error
    verts = res.parts["box_1"].vertices
    np.testing.assert_allclose(verts.min(axis=0), [0.5, 1.5, 2.5], atol=1e-6)
    np.testing.assert_allclose(verts.max(axis=0), [1.5, 2.5, 3.5], atol=1e-6)
    assert len(res.parts["box_1"].faces) == 12


def test_each_full_run_starts_from_a_clean_scene(ex):
    assert ex.run(TRIANGLE).ok
    res = ex.run("from bpy_lib import *\ncreate_primitive(name='only', primitive_type='cube')\n")
    assert list(res.parts) == ["only"]
    assert ex.run(TRIANGLE).ok
    after_one = ex.stats()["datablocks"]
    for _ in range(15):
        assert ex.run(TRIANGLE).ok
    assert ex.stats()["datablocks"] == after_one  # nothing accumulates between runs


def test_reset_removes_every_kind_of_datablock(ex):
    dirty = ex.run("import bpy\nbpy.context.scene.name = 'Renamed'\nbpy.data.scenes.new('Other')\n"
                   "bpy.data.materials.new('mat')\nbpy.data.collections.new('coll')\n"
                   "bpy.data.node_groups.new('nodes', 'GeometryNodeTree')\n"
                   "bpy.context.scene.cursor.location = (1.0, 2.0, 3.0)\n")
    assert dirty.ok, dirty.error
    res = ex.run("import bpy\nprint(bpy.data.scenes.keys(), len(bpy.data.materials), len(bpy.data.collections), "
                 "len(bpy.data.node_groups), tuple(bpy.context.scene.cursor.location))\n")
    assert res.stdout == "['Scene'] 0 0 0 (0.0, 0.0, 0.0)\n"


def test_script_error_reports_line_of_the_script(ex):
    res = ex.run("from bpy_lib import *\ndelete_all()\n\n"
                 "create_primitive(name='a')\nbevel(name='missing', width=0.1)\n")
    assert not res.ok
    assert res.error.kind == "script" and res.error.type == "KeyError"
    assert res.error.line == 5 and res.error.message == "no object named 'missing'"  # no KeyError quotes
    assert list(res.parts) == ["a"]  # what was built before the failure


def test_error_inside_script_function_reports_innermost_script_line(ex):
    res = ex.run("def helper(x):\n    return 1 / x\n\nhelper(0)\n")
    assert res.error.type == "ZeroDivisionError" and res.error.line == 2


def test_syntax_error_line(ex):
    res = ex.run("import bpy\nx = 1\ny = 2 +* 3\nz = 4\n")
    assert res.error.kind == "syntax" and res.error.type == "SyntaxError" and res.error.line == 3
    res = ex.run("x = 1\nreturn x\n")  # found by the compiler, not the parser
    assert res.error.kind == "syntax" and res.error.line == 2
    assert isinstance(res.error, ScriptError) and "line 2" in str(res.error)


def test_stdout_and_stderr_captured(limited):
    res = limited.run("import sys\nprint('out', 1)\nprint('err', 2, file=sys.stderr)\n")
    assert res.ok and res.stdout == "out 1\n" and res.stderr == "err 2\n"


def test_system_exit_is_a_script_error_and_worker_survives(limited):
    pid = limited.worker_pid
    res = limited.run("x = 1\nraise SystemExit(3)\n")
    assert res.error.kind == "script" and res.error.type == "SystemExit" and res.error.line == 2
    assert limited.worker_pid == pid


def test_timeout_kills_worker_then_next_run_works(limited):
    pid = limited.worker_pid
    res = limited.run("import bpy\nx = 0\nwhile True:\n    x += 1\n")
    assert res.error.kind == "timeout" and res.error.line in (3, 4)
    assert res.error.message == "script ran longer than the time limit of 5 s"
    assert res.seconds >= limited.timeout  # not stopped before the limit (a hang is bounded by pytest-timeout)
    assert limited.worker_pid != pid  # the stuck worker was killed and replaced
    assert limited.run("print('again')\n").stdout == "again\n"


@pytest.mark.parametrize("script", [
    "x = [0] * (10 ** 10)\n",
    "import numpy as np\nblocks = []\nwhile True:\n    blocks.append(np.ones(10 ** 7))\n",
])
def test_memory_limit_then_recovery(limited, script):
    res = limited.run(script)
    assert res.error.kind == "memory" and res.error.line is not None
    assert limited.run("print('fine')\n").ok


@pytest.mark.parametrize("script, line", [
    ("import ctypes\n\nctypes.string_at(0)\n", 3),
    ("import os\nos.kill(os.getpid(), 11)\n", 2),
])
def test_crash_is_detected_and_next_run_works(limited, script, line):
    res = limited.run(script)
    assert res.error.kind == "crash" and res.error.line == line and "SIGSEGV" in res.error.message
    res = limited.run("from bpy_lib import *\ncreate_primitive(name='after_crash')\n")
    assert res.ok and list(res.parts) == ["after_crash"]


def test_garbage_on_the_reply_pipe_is_a_crash(limited):
    # The worker's reply pipe is fd 4 (dup of its original stdout, after fd 3 = the request pipe).
    res = limited.run("import os, struct\nos.write(4, struct.pack('>Q', 5) + b'junk!')\n")
    assert res.error.kind == "crash" and "malformed reply" in res.error.message
    assert limited.run("print('clean')\n").stdout == "clean\n"


def test_worker_runs_under_rlimits(limited):
    res = limited.run("import resource\nprint(*resource.getrlimit(resource.RLIMIT_AS), "
                      "resource.getrlimit(resource.RLIMIT_CPU)[0], resource.getrlimit(resource.RLIMIT_CORE)[0])\n"
                      "resource.setrlimit(resource.RLIMIT_AS, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))\n")
    address, address_hard, cpu, core = (int(v) for v in res.stdout.split())
    assert 256 * 2**20 < address < 16 * 2**30  # Blender's own mappings plus the 256 MB allowance
    assert address_hard == address and 0 < cpu < 10**6 and core == 0
    assert res.error.type == "ValueError" and res.error.line == 3  # even trusted code cannot lift the cap


def test_save_blend_round_trip(ex, limited, tmp_path):
    with Executor() as fresh, pytest.raises(RuntimeError, match="no successful run"):
        fresh.save_blend(tmp_path / "none.blend")
    with pytest.raises(ValueError, match="scene.txt"):
        ex.save_blend(tmp_path / "scene.txt")
    with pytest.raises(FileNotFoundError, match="missing"):
        ex.save_blend(tmp_path / "missing" / "scene.blend")
    assert ex.run(TRIANGLE).ok
    path = ex.save_blend(tmp_path / "scene.blend")
    assert path.read_bytes()[:7] == b"BLENDER"
    res = limited.run(f"import bpy\nwith bpy.data.libraries.load({str(path)!r}) as (src, dst):\n"
                      "    print(sorted(src.objects))\n")
    assert res.stdout.strip() == "['Z_up', 'empty', 'path', 'tri']"  # upright in Blender under one parent empty
    flat = ex.save_blend(tmp_path / "flat.blend", up="y")  # and the live scene lost the empty again
    res = limited.run(f"import bpy\nwith bpy.data.libraries.load({str(flat)!r}) as (src, dst):\n"
                      "    print(sorted(src.objects))\n")
    assert res.stdout.strip() == "['empty', 'path', 'tri']"
    with pytest.raises(ValueError, match="'up' must be 'y' or 'z'"):
        ex.save_blend(tmp_path / "x.blend", up="x")


def test_parent_side_never_imports_blender():
    code = ("import sys\nfrom shape_api.executor import Executor\nimport shape_api.executor.incremental\n"
            "with Executor() as ex:\n    assert ex.run('print(1)\\n').ok\n"
            "print(sorted(m for m in ('bpy', 'bmesh', 'mathutils', 'shape_api.bpy_lib') if m in sys.modules))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout == "[]\n"


def test_bad_arguments():
    with pytest.raises(ValueError, match="timeout"):
        Executor(timeout=0)
    with pytest.raises(ValueError, match="memory_limit_mb"):
        Executor(memory_limit_mb=-5)
    with pytest.raises(ValueError, match="'n'"):
        ExecutorPool(0)


def test_worker_that_cannot_start_is_reported(monkeypatch, tmp_path):
    broken = tmp_path / "python"
    broken.write_text("#!/bin/sh\necho 'ImportError: no Blender here' >&2\nexit 1\n")
    broken.chmod(0o755)
    monkeypatch.setattr("shape_api.executor.process.sys.executable", str(broken))
    with Executor() as executor:
        res = executor.run("print(1)\n")
        assert res.error.kind == "crash" and res.error.type == "WorkerStartError"
        assert "no Blender here" in res.error.message
        monkeypatch.undo()  # the next run starts a real worker
        assert executor.run("print(2)\n").stdout == "2\n"


def test_run_rejects_non_string(ex):
    with pytest.raises(TypeError, match="script"):
        ex.run(b"print(1)")


# Each script waits (bounded) until two workers have started scripts: neither worker can take them all.
BOTH_WORKERS = textwrap.dedent("""\
    import os, pathlib, time
    started = pathlib.Path({folder!r})
    (started / str(os.getpid())).touch()
    deadline = time.monotonic() + 240
    while len(list(started.iterdir())) < 2 and time.monotonic() < deadline:
        time.sleep(0.01)
    print(os.getpid())
    print({i})
""")


def test_pool_keeps_order_and_uses_all_workers(tmp_path):
    scripts = [BOTH_WORKERS.format(folder=str(tmp_path), i=i) for i in range(6)]
    scripts[3] = "raise ValueError('third')\n"
    with ExecutorPool(2, trusted=True, timeout=300.0) as pool:
        results = pool.map(scripts)
        pids = {e.worker_pid for e in pool.executors}
        assert not any(e.incremental for e in pool.executors)  # batch runs are independent full runs
    assert [r.stdout.split()[1] for i, r in enumerate(results) if i != 3] == ["0", "1", "2", "4", "5"]
    assert results[3].error.message == "third"
    assert {int(r.stdout.split()[0]) for r in results if r.ok} == pids and len(pids) == 2


def test_canonical_merge_lists_a_mesh_one_way_whatever_order_it_came_in():
    from inference.pointcloud import sample_surface

    rng = np.random.default_rng(0)
    verts = rng.random((30, 3)).astype(np.float32)
    verts[7] = verts[3]  # two vertices at one position: either may come first
    faces = np.array([rng.choice(30, 3, replace=False) for _ in range(40)])
    order = rng.permutation(30)
    relisted = np.argsort(order)[faces]  # the same triangles over the vertices listed in another order,
    relisted = np.roll(relisted, 1, axis=1)[rng.permutation(40)]  # each started at another corner, reordered
    lid = Part(verts[:3], [[0, 1, 2]])
    a = merge_parts({"p": Part(verts, faces), "lid": lid}, canonical=True)
    b = merge_parts({"p": Part(verts[order], relisted), "lid": lid}, canonical=True)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[0][a[1]], b[0][b[1]])  # same corners, same winding
    assert np.array_equal(a[1][-1], [30, 31, 32])  # parts keep their order: the lid's triangle comes last
    assert np.array_equal(sample_surface(*a, 500, seed=1)[0], sample_surface(*b, 500, seed=1)[0])
    plain = merge_parts({"p": Part(verts[order], relisted)})
    assert np.array_equal(plain[0], verts[order])  # without canonical the listing is kept


def test_protocol_round_trip_and_refusals():
    read_fd, write_fd = os.pipe()
    try:
        message = {"parts": {"a": (np.arange(9, dtype=np.float32).reshape(3, 3), np.zeros((1, 3), np.int32))},
                   "records": {0: (["a"], [])}, "error": None}
        send(write_fd, message)
        got = recv(read_fd, deadline=None)
        np.testing.assert_array_equal(got["parts"]["a"][0], message["parts"]["a"][0])
        assert got["records"] == message["records"]
        for hostile in (pickle.dumps(os.system), pickle.dumps(np.array([None, 1], dtype=object))):
            os.write(write_fd, struct.pack(">Q", len(hostile)) + hostile)
            with pytest.raises(pickle.UnpicklingError):
                recv(read_fd)
        with pytest.raises(ChannelTimeout):
            recv(read_fd, deadline=0.0)
    finally:
        os.close(write_fd)
    with pytest.raises(ChannelClosed):
        recv(read_fd)
    os.close(read_fd)


def test_worker_parses_a_single_statement_at_its_script_line():
    """An incremental run sends the worker only the statements it runs, each with its first line; what they
    compile to reports the script's lines, as the whole script parsed would."""
    import traceback

    from shape_api.executor.protocol import SCRIPT_FILENAME
    from shape_api.executor.worker import _statement, script_line

    node = _statement(7, "create_primitive(name='a',\n                 scale=[1 / 0, 1, 1])")
    assert (node.lineno, node.end_lineno) == (7, 8)
    code = compile(ast.Module(body=[node], type_ignores=[]), SCRIPT_FILENAME, "exec", dont_inherit=True)
    with pytest.raises(ZeroDivisionError) as caught:
        exec(code, {"create_primitive": lambda **_: None})
    assert script_line(caught.value.__traceback__) == 8, traceback.format_exception(caught.value)
    with pytest.raises(ValueError, match="line 3: expected one statement, got 2"):
        _statement(3, "a()\nb()")
