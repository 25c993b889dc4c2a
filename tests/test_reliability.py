"""Bad inputs and outer events, generated here: every one ends with a clear message, no stray process, no temp file.

Each case runs the real ``meshcoder`` command line in a subprocess with its own empty ``TMPDIR``, so leftovers of
the worker (its private temp folder, Blender's ``blender_*`` folder, logs) are visible as files there.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

ROOT = Path(__file__).resolve().parents[1]
BOX = "from bpy_lib import *\n\ndelete_all()\ncreate_primitive(name='box_1', scale=[0.5, 1.0, 0.25])\n"


def _env(tmp_path: Path) -> dict:
    temp = tmp_path / "tmp"
    temp.mkdir(exist_ok=True)
    return dict(os.environ, PYTHONPATH=str(ROOT), TMPDIR=str(temp))


def meshcoder(tmp_path: Path, *args: object, timeout: float = 180) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", *map(str, args)], cwd=tmp_path, env=_env(tmp_path),
                          capture_output=True, text=True, timeout=timeout)


def _alive(procs: list[psutil.Process]) -> list[psutil.Process]:
    alive = []
    for proc in procs:
        try:
            if proc.is_running() and proc.status() != psutil.STATUS_ZOMBIE:
                alive.append(proc)
        except psutil.NoSuchProcess:
            pass
    return alive


def _cmdline(proc: psutil.Process) -> str:
    """The process's command line, or "" for one that just ended (a zombie or gone: short-lived helpers do)."""
    try:
        return " ".join(proc.cmdline())
    except psutil.Error:
        return ""


# How long a stopped family may take to be gone: it only bounds a hang (a survivor would live for minutes: the
# script's child sleeps 600 s); how fast they go is printed here and recorded in docs/executor.md.
GONE_LIMIT_S = 60.0


def _wait_gone(procs: list[psutil.Process], limit: float = GONE_LIMIT_S) -> tuple[list[psutil.Process], float]:
    start = time.monotonic()
    while _alive(procs) and time.monotonic() - start < limit:
        time.sleep(0.01)
    return _alive(procs), time.monotonic() - start


def test_a_run_leaves_no_temp_files(tmp_path):
    (tmp_path / "box.py").write_text(BOX)
    done = meshcoder(tmp_path, "run", "box.py", "-o", "box.stl")
    assert done.returncode == 0, done.stderr
    assert list((tmp_path / "tmp").iterdir()) == []  # no worker folder, no blender_* folder, no log


# A trusted script that starts a process of its own, says so, then never ends.
FOREVER = """\
import pathlib, subprocess, sys
child = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(600)'])
pathlib.Path({mark!r}).write_text(str(child.pid))
while True:
    pass
"""


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP, signal.SIGKILL])
def test_killing_the_cli_leaves_no_process(tmp_path, signum):
    mark = tmp_path / "started"
    (tmp_path / "forever.py").write_text(FOREVER.format(mark=str(mark)))
    cli = subprocess.Popen([sys.executable, "-m", "app.cli", "run", "forever.py", "--trusted", "--timeout", "120"],
                           cwd=tmp_path, env=_env(tmp_path), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True)
    try:
        deadline = time.monotonic() + 120
        while not mark.exists() and time.monotonic() < deadline and cli.poll() is None:
            time.sleep(0.05)
        assert mark.exists(), cli.communicate(timeout=10)
        family = psutil.Process(cli.pid).children(recursive=True)
        script_child = psutil.Process(int(mark.read_text()))
        assert script_child in family and len(family) >= 3  # worker, its reaper, the script's own process
        cli.send_signal(signum)
        left, seconds = _wait_gone([psutil.Process(cli.pid), *family])  # a dead, unreaped CLI counts as gone
        assert left == [], [_cmdline(p) for p in left]
        print(f"{signal.Signals(signum).name}: CLI, worker, reaper and script child gone {seconds:.3f} s after it")
        out, err = cli.communicate(timeout=10)
        if signum != signal.SIGKILL:
            assert cli.returncode == 128 + signum
            assert err.strip().splitlines()[-1] == f"meshcoder: stopped by {signal.Signals(signum).name}"
            assert "Traceback" not in err
        deadline = time.monotonic() + GONE_LIMIT_S
        while list((tmp_path / "tmp").iterdir()) and time.monotonic() < deadline:
            time.sleep(0.02)
        assert list((tmp_path / "tmp").iterdir()) == []
    finally:
        if cli.poll() is None:
            cli.kill()
            cli.wait()


@pytest.mark.gui
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP])
def test_studio_stops_its_worker_on_sigterm_and_sighup(tmp_path, signum):
    if not os.environ.get("DISPLAY"):
        pytest.skip("needs the suite's virtual display (Xvfb)")
    env = dict(_env(tmp_path), MESHCODER_STUDIO_HOME=str(tmp_path / "home"), PYTHONFAULTHANDLER="1")
    studio = subprocess.Popen([sys.executable, "-m", "app.main"], cwd=tmp_path, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 300  # only bounds a hang: three studios starting at load ~25 took over 120 s
        workers: list[psutil.Process] = []
        while not workers and time.monotonic() < deadline and studio.poll() is None:
            time.sleep(0.1)
            workers = [p for p in psutil.Process(studio.pid).children(recursive=True)
                       if "shape_api.executor.worker" in _cmdline(p)]
        assert workers, studio.communicate(timeout=10)
        family = psutil.Process(studio.pid).children(recursive=True)
        studio.send_signal(signum)
        _, err = studio.communicate(timeout=180)  # only bounds a hang: at load ~22 its exit took 30-40 s
        assert studio.returncode == 128 + signum, err
        left, _ = _wait_gone(family)
        assert left == [], [_cmdline(p) for p in left]
    finally:
        if studio.poll() is None:
            studio.kill()
            studio.wait()


# ------------------------------------------------------------------------------------ writes on a full disk

MANY = "from bpy_lib import *\n\ndelete_all()\nfor i in range(40):\n" \
       "    create_primitive(name=f'box_{i}', location=[i * 1.5, 0.0, 0.0], scale=[0.5, 1.0, 0.25])\n"
DISK_LIMIT = 4096  # bytes any one file may grow to: every output below is larger


def _full_disk() -> None:
    """In the child: writes past DISK_LIMIT fail with EFBIG (as ENOSPC would), for the CLI and its worker."""
    import resource

    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (DISK_LIMIT, DISK_LIMIT))


@pytest.mark.parametrize("command", [
    ("run", "many.py", "-o", "out/old.glb"), ("run", "many.py", "-o", "out/old.obj"),
    ("run", "many.py", "-o", "out/old.stl"), ("run", "many.py", "-o", "out/old.ply"),
    ("run", "many.py", "-o", "out/old.blend"),
    ("sample", "many.py", "-n", "2000", "-o", "out/old.npz"), ("sample", "many.py", "-n", "2000", "-o", "out/old.ply"),
])
def test_a_failed_write_keeps_the_existing_file(tmp_path, command):
    (tmp_path / "many.py").write_text(MANY)
    target = tmp_path / command[-1]
    target.parent.mkdir()
    good = b"the good file from an earlier run\n"
    target.write_bytes(good)
    done = subprocess.run([sys.executable, "-m", "app.cli", *command], cwd=tmp_path, env=_env(tmp_path),
                          capture_output=True, text=True, timeout=180, preexec_fn=_full_disk)
    assert done.returncode == 2, done.stderr
    message = done.stderr.strip().splitlines()
    assert len(message) == 1 and "Traceback" not in done.stderr, done.stderr
    assert command[-1] in message[0] and "cannot be written" in message[0], message
    assert target.read_bytes() == good
    assert [p.name for p in target.parent.iterdir()] == [target.name]  # no temporary file left
    assert list((tmp_path / "tmp").iterdir()) == []
    assert _strays(tmp_path) == []


# ------------------------------------------------------------------------------------ limits before parsing

def test_parse_limits_in_process():
    from app.code_blocks import parse_blocks
    from shape_api.script_limits import ScriptLimitError, parse_script

    # Each big script ends in a syntax error: a refusal by size names the limit, so it came before any parse.
    with pytest.raises(ScriptLimitError, match=r"script is 50,000,001 characters, over the limit of 200,000"):
        parse_script("x" * 50_000_000 + "(")
    with pytest.raises(SyntaxError, match="over the limit"):  # the studio's part list refuses it the same way
        parse_blocks("x = 1\n" * 10_000_000 + "(")
    with pytest.raises(ScriptLimitError, match="too deeply nested to parse"):
        parse_script("x = " + "-" * 100_000 + "1\n")
    assert parse_script("x = 1\n", max_chars=None).body


@pytest.mark.parametrize(("script", "message"), [
    ("x = " + "-" * 100_000 + "1\n", "ScriptLimitError: script is too deeply nested to parse"),
    ("x = " + "+".join(["1"] * 60_000) + "\n", "ScriptLimitError: script is too deeply nested to parse"),
])
def test_deep_scripts_are_script_errors_not_tracebacks(tmp_path, script, message):
    (tmp_path / "deep.py").write_text(script)
    done = meshcoder(tmp_path, "run", "deep.py")
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    [line] = done.stderr.strip().splitlines()
    assert line.startswith(f"deep.py: syntax error: {message}"), line


def test_huge_script_refused_before_reading_with_the_cap_named(tmp_path):
    big = tmp_path / "big.py"
    big.write_text("x = 1\n" * 2_000_000)  # 12 MB
    done = meshcoder(tmp_path, "run", "big.py")  # its size in bytes: the file's, known before reading it
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip() == ("meshcoder run: error: big.py: script is 12,000,000 bytes, over the limit of "
                                   "200,000 characters (raise it with --max-script-size)")
    (tmp_path / "box.py").write_text(BOX)
    done = meshcoder(tmp_path, "run", "box.py", "--max-script-size", "50")
    assert done.returncode == 2 and "box.py: script is 91 characters, over the limit of 50" in done.stderr


# ------------------------------------------------------------------------------------ clear messages, exit 2

def _ply(vertex_count: int, face_count: int | None = None) -> str:
    header = ["ply", "format ascii 1.0", f"element vertex {vertex_count}", "property float x", "property float y",
              "property float z"]
    if face_count is not None:
        header += [f"element face {face_count}", "property list uchar int vertex_indices"]
    rows = ["0 0 0", "1 0 0", "0 1 0"][:max(vertex_count, 0)]
    return "\n".join([*header, "end_header", *rows]) + "\n"


CORPUS = {
    "empty.npz": b"", "empty.npy": b"", "vertex0.ply": _ply(0).encode(), "ok.xyz": b"0 0 0\n1 0 0\n0 1 0\n0 0 1\n",
    "flat.xyz": b"1 1 1\n1 1 1\n1 1 1\n", "degenerate.obj": b"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",
    "near_max.xyz": b"3e38 3e38 3e38\n-3e38 -3e38 -3e38\n3e38 -3e38 0\n", "a_file": b"not a folder",
    "box.py": BOX.encode(),
}

BAD_INPUTS = [
    (("sample", "empty.npz", "-o", "x.npz"), "empty.npz: is empty (0 bytes)"),
    (("sample", "empty.npy", "-o", "x.npz"), "empty.npy: is empty (0 bytes)"),
    (("sample", "vertex0.ply", "-o", "x.npz"), "vertex0.ply: contains no points"),
    (("metrics", "flat.xyz", "ok.xyz"), "flat.xyz: its bounding box has zero size"),
    (("metrics", "degenerate.obj", "ok.xyz"), "degenerate.obj: the mesh has no area to sample"),
    (("metrics", "ok.xyz", "ok.xyz", "--voxels", "100000"), "--voxels 100000: at most 512"),
    (("metrics", "ok.xyz", "ok.xyz", "--points", "1000000000"), "--points 1000000000: at most 10,000,000"),
    (("run", "box.py", "-o", "/proc/t.blend"), "/proc/t.blend: cannot be written"),
    (("run", "box.py", "-o", "a_file/t.glb"), "a_file/t.glb: cannot create its folder"),
    (("dataset", "parts", "--family", "primitive", "-n", "1", "-o", "a_file"), "a_file: is a file, not a folder"),
    (("dataset", "parts", "--family", "primitive", "-n", "1", "-o", "/proc/ds"), "/proc/ds: cannot be written"),
    (("dataset", "stats", "a_file"), "a_file: not a folder"),
]


def _corpus(tmp_path: Path) -> None:
    for name, data in CORPUS.items():
        (tmp_path / name).write_bytes(data)


def _strays(tmp_path: Path) -> list[str]:
    """Processes still running in the case's folder (a worker, its reaper, anything a script started)."""
    found = []
    for proc in psutil.process_iter(["cwd", "cmdline"]):
        try:
            if proc.info["cwd"] and Path(proc.info["cwd"]) == tmp_path and proc.pid != os.getpid():
                found.append(" ".join(proc.info["cmdline"] or []))
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass
    return found


def _one_clear_line(done: subprocess.CompletedProcess, command: tuple, message: str) -> None:
    assert done.returncode == 2, (command, done.stdout, done.stderr)
    assert "Traceback" not in done.stderr, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and lines[0].startswith(f"meshcoder {command[0]}"), lines


@pytest.mark.parametrize(("command", "message"), BAD_INPUTS, ids=[" ".join(c) for c, _ in BAD_INPUTS])
def test_bad_input_gives_one_clear_line_and_exit_2(tmp_path, command, message):
    _corpus(tmp_path)
    _one_clear_line(meshcoder(tmp_path, *command), command, message)
    assert list((tmp_path / "tmp").iterdir()) == []
    assert _strays(tmp_path) == []


@pytest.mark.parametrize("interpreter", ["missing", "not_executable"])
def test_a_worker_that_cannot_start_is_a_clear_error(tmp_path, interpreter):
    (tmp_path / "box.py").write_text(BOX)
    fake = tmp_path / interpreter
    if interpreter == "not_executable":
        fake.write_text("#!/bin/sh\n")
        fake.chmod(0o644)
    code = f"import sys; sys.executable = {str(fake)!r}; from app.cli import main; sys.exit(main())"
    done = subprocess.run([sys.executable, "-c", code, "run", "box.py"], cwd=tmp_path, env=_env(tmp_path),
                          capture_output=True, text=True, timeout=120)
    reason = "No such file or directory" if interpreter == "missing" else "Permission denied"
    _one_clear_line(done, ("run",), f"executor worker could not start: {fake}: {reason}")
    assert list((tmp_path / "tmp").iterdir()) == []


# ------------------------------------------------------------------------------------ accepted but wrong

def _write_npy(path: Path, array) -> None:
    import numpy as np

    np.save(path, np.asarray(array))


@pytest.mark.parametrize(("name", "make", "message"), [
    ("negative.ply", lambda p: p.write_text(_ply(3, -5)), "negative.ply: bad face count '-5'"),
    ("complex.npy", lambda p: _write_npy(p, [[1 + 2j, 0, 0]] * 4), "complex.npy: the array holds complex128 values"),
    ("strings.npy", lambda p: _write_npy(p, [["1", "2", "3"]] * 4), "strings.npy: the array holds <U1 values"),
    ("loop.xyz", lambda p: (p.symlink_to(p.with_name("loop2.xyz")), p.with_name("loop2.xyz").symlink_to(p)),
     "loop.xyz: symbolic link loop"),
    ("dangling.xyz", lambda p: p.symlink_to(p.with_name("gone.xyz")), "dangling.xyz: symbolic link to"),
])
def test_inputs_once_accepted_wrongly_are_refused(tmp_path, name, make, message):
    make(tmp_path / name)
    command = ("sample", name, "-n", "2", "-o", "x.npz")
    _one_clear_line(meshcoder(tmp_path, *command), command, message)
    assert not (tmp_path / "x.npz").exists()


def test_a_long_part_name_is_refused_not_cut(tmp_path):
    (tmp_path / "long.py").write_text(BOX.replace("'box_1'", repr("p" * 300)))
    done = meshcoder(tmp_path, "run", "long.py")
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert "long.py: line 4: ValueError: object name 'pppppppppppppppppppppppp'... is 300 bytes long; Blender " \
           "keeps at most 63 and would cut it" in done.stderr


def test_far_coordinates_warn_and_empty_programs_say_no_parts(tmp_path):
    _corpus(tmp_path)
    (tmp_path / "far.xyz").write_text("1e30 0 0\n0 1e30 0\n0 0 1e30\n")
    done = meshcoder(tmp_path, "metrics", "ok.xyz", "far.xyz")
    assert done.returncode == 0 and '"cd": ' in done.stdout
    assert done.stderr.strip() == ("meshcoder metrics: warning: far.xyz: coordinates reach 2e+30 in ok.xyz's "
                                   "normalised frame ([-1, 1]); the shapes look like different units or frames: "
                                   "try --normalize each")
    (tmp_path / "empty.py").write_text("")
    done = meshcoder(tmp_path, "run", "empty.py")
    assert done.returncode == 0 and "0 parts" in done.stdout
    assert done.stderr.strip() == "empty.py: warning: the program made no parts (no mesh objects in the scene)"


@pytest.mark.gui
def test_studio_runner_reports_a_script_too_big_or_too_deep(qapp, qtbot):
    from app.runner import Runner, default_executor_factory

    runner = Runner(default_executor_factory(timeout=20.0), debounce_ms=50)
    try:
        results = []
        runner.result_ready.connect(lambda result, script: results.append(result))
        # The big one ends in a syntax error: a parse would report that one, the size refusal comes first.
        for script in ("x = 1\n" * 40_000 + "(", "x = " + "-" * 100_000 + "1\n"):
            results.clear()
            runner.run_now(script)
            qtbot.waitUntil(lambda: bool(results), timeout=60000)
            assert results[0].error.type == "ScriptLimitError" and results[0].error.kind == "syntax"
    finally:
        runner.close()
