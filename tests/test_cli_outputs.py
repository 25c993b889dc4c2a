"""``meshcoder reconstruct`` and ``generate`` keep the CLI's promises: outputs checked before the work, written whole
and together (a full disk replaces nothing), bounded workers and budget, no unexecuted program, clear messages.

Commands run in a subprocess with their own empty ``TMPDIR`` (leftovers of a worker are visible there). Full disks
are small tmpfs mounts where this machine lets us mount them (root in a container that allows it).
"""

from __future__ import annotations

import argparse
import errno
import os
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import psutil
import pytest

from app.cli._common import worker_count
from shape_api import atomic

ROOT = Path(__file__).resolve().parents[1]


def _env(tmp_path: Path) -> dict:
    temp = tmp_path / "tmp"
    temp.mkdir(exist_ok=True)
    return dict(os.environ, PYTHONPATH=str(ROOT), TMPDIR=str(temp))


def meshcoder(tmp_path: Path, *args: object, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", *map(str, args)], cwd=tmp_path, env=_env(tmp_path),
                          capture_output=True, text=True, timeout=timeout)


def _error_line(done: subprocess.CompletedProcess, command: str) -> str:
    """The one line a failed command prints (exit 2, no traceback)."""
    assert done.returncode == 2, (done.stdout, done.stderr)
    assert "Traceback" not in done.stderr, done.stderr
    lines = [line for line in done.stderr.strip().splitlines() if ": warning: " not in line]
    assert len(lines) == 1 and lines[0].startswith(f"meshcoder {command}: error: "), lines
    return lines[0]


def _cube_cloud(n: int = 4000, scale: float = 1.0, seed: int = 0) -> np.ndarray:
    """Points on the surface of an axis-aligned box of sides 1, 0.8, 0.6 (times ``scale``)."""
    rng = np.random.default_rng(seed)
    half = np.array([0.5, 0.4, 0.3])
    points = (rng.random((n, 3)) * 2 - 1) * half
    axis = rng.integers(0, 3, n)
    points[np.arange(n), axis] = np.where(rng.random(n) < 0.5, -1, 1) * half[axis]
    return points * scale


@pytest.fixture
def tmpfs(tmp_path):
    """A function mounting a small tmpfs at a new folder (skips where mounting is not allowed)."""
    mounted: list[Path] = []

    def mount(name: str, size: str = "256k") -> Path:
        folder = tmp_path / name
        folder.mkdir()
        done = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(folder)],
                              capture_output=True, text=True)
        if done.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs here: {done.stderr.strip()}")
        mounted.append(folder)
        return folder

    yield mount
    for folder in mounted:
        subprocess.run(["umount", "-l", str(folder)], check=False)


def _fill(folder: Path) -> None:
    """Take every free byte of ``folder``'s file system."""
    with open(folder / "filler", "wb", buffering=0) as handle:
        try:
            while True:
                handle.write(b"\0" * 4096)
        except OSError as exc:
            assert exc.errno == errno.ENOSPC


def _worker_leftovers(tmp_path: Path) -> list[str]:
    """What the executor's workers left in the command's TMPDIR: their private folders, Blender's temp folders
    (torch's kernel cache, which the learned segmenter keeps there on purpose, is not theirs)."""
    return [p.name for p in (tmp_path / "tmp").iterdir() if p.name.startswith(("meshcoder-worker-", "blender"))]


def _temporaries(*folders: Path) -> list[str]:
    return [p.name for folder in folders for p in folder.iterdir() if p.name.startswith(".")]


# ----------------------------------------------------------------------------------------- atomic, all or nothing

def test_atomic_paths_renames_all_or_none(tmp_path):
    first, second = tmp_path / "a.py", tmp_path / "b.glb"
    first.write_text("old a")
    with pytest.raises(OSError), atomic.atomic_paths([first, second]) as (temp_a, temp_b):
        temp_a.write_text("new a")
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    assert first.read_text() == "old a" and not second.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.py"]
    with atomic.atomic_paths([first, second]) as (temp_a, temp_b):
        temp_a.write_text("new a")
        temp_b.write_bytes(b"glb")
        assert first.read_text() == "old a"  # nothing replaced before the block ends
    assert first.read_text() == "new a" and second.read_bytes() == b"glb"
    with pytest.raises(ValueError, match="named twice"), atomic.atomic_paths([first, tmp_path / "." / "a.py"]):
        pass


# ----------------------------------------------------------------------------------------- checks before the work

# A Python whose executor cannot start a worker: an output error is reported only if it is checked first.
NO_WORKERS = "import sys; sys.executable = '/nonexistent/python'; from app.cli import main; sys.exit(main())"


@pytest.mark.parametrize(("args", "message"), [
    (("-o", "existing.py"), "existing.py: is a folder, not a file name"),
    (("-o", "/proc/x.py"), "/proc/x.py: cannot be written"),
    (("-o", "a_file/x.py"), "a_file/x.py: cannot create its folder"),
    (("-o", "a_file"), "a_file: is a file, not a folder"),
    (("-o", "/proc/outdir"), "/proc/outdir: cannot be written"),
    (("--glb", "/proc/x.glb"), "/proc/x.glb: cannot be written"),
    (("--glb", "x.obj"), "x.obj: unknown --glb suffix"),
    (("--budget", "1e9"), "--budget: at most 3600 seconds"),
])
def test_reconstruct_checks_its_outputs_before_any_work(tmp_path, args, message):
    np.save(tmp_path / "cube.npy", _cube_cloud())
    (tmp_path / "existing.py").mkdir()
    (tmp_path / "a_file").write_text("not a folder")
    done = subprocess.run([sys.executable, "-c", NO_WORKERS, "reconstruct", "cube.npy", *args], cwd=tmp_path,
                          env=_env(tmp_path), capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert message in done.stderr.strip().splitlines()[-1], done.stderr
    assert "could not start" not in done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file", "cube.npy", "existing.py", "tmp"]


def test_generate_checks_its_output_before_any_work(tmp_path):
    np.save(tmp_path / "cube.npy", _cube_cloud())
    (tmp_path / "existing.py").mkdir()
    done = subprocess.run([sys.executable, "-c", NO_WORKERS, "generate", "cube.npy", "-o", "existing.py"],
                          cwd=tmp_path, env=_env(tmp_path), capture_output=True, text=True, timeout=120)
    assert "existing.py: is a folder, not a file name" in _error_line(done, "generate")


def test_worker_count_is_capped_by_cores_with_a_message(capsys):
    cores = len(os.sched_getaffinity(0))
    assert worker_count(argparse.Namespace(workers=1, command="reconstruct")) == 1
    assert capsys.readouterr().err == ""
    capped = worker_count(argparse.Namespace(workers=cores + 1000, command="reconstruct"))
    assert 1 <= capped <= cores
    assert capsys.readouterr().err == (f"meshcoder reconstruct: warning: --workers {cores + 1000}: using {capped} "
                                       f"({cores} CPU cores)\n")


def test_eval_caps_its_workers(tmp_path):
    done = meshcoder(tmp_path, "eval", "meshes", "missing.obj", "--workers", "100000", "-o", "report")
    assert done.returncode == 2
    assert "warning: --workers 100000: using" in done.stderr.splitlines()[0], done.stderr


# ----------------------------------------------------------------------------------------- input messages

def _obj_with_bad_face(path: Path) -> None:
    lines = ["v 0 0 0", "v 1 0 0", "v 0 1 0", *["f 1 2 3"] * 95, "f 1 2 99"]  # line 99 names vertex 99
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize(("name", "make", "message"), [
    ("empty.ply", lambda p: p.write_bytes(b""), "empty.ply: is empty (0 bytes)"),
    ("bad.obj", _obj_with_bad_face, "bad.obj: line 99: face refers to vertex 99, but the file has 3 vertices"),
    ("same.npy", lambda p: np.save(p, np.tile([[0.5, 0.25, 0.125]], (5000, 1))),
     "same.npy: its bounding box has zero size: all 5000 points are at (0.5, 0.25, 0.125)"),
])
@pytest.mark.parametrize("command", ["sample", "metrics", "reconstruct"])
def test_bad_point_files_name_the_problem(tmp_path, name, make, message, command):
    make(tmp_path / name)
    np.save(tmp_path / "cube.npy", _cube_cloud())
    args = {"sample": ("sample", name, "-n", "100", "-o", "x.npz"), "metrics": ("metrics", name, "cube.npy"),
            "reconstruct": ("reconstruct", name, "-o", "x.py")}[command]
    assert message in _error_line(meshcoder(tmp_path, *args), command)
    assert not (tmp_path / "x.npz").exists() and not (tmp_path / "x.py").exists()
    assert list((tmp_path / "tmp").iterdir()) == []


def test_a_flat_part_frame_raises_no_numpy_warning():
    from shape_api.transform import canonical_frame

    rng = np.random.default_rng(0)
    flat = np.c_[rng.random((500, 2)) * [2.0, 1.0], np.zeros(500)]
    turn = np.array([[np.cos(0.5), -np.sin(0.5), 0], [np.sin(0.5), np.cos(0.5), 0], [0, 0, 1]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # trimesh's hull of a flat set divided its zero volume
        R, T, s = canonical_frame(flat @ turn.T)
    np.testing.assert_allclose(np.abs(R[0] @ turn[:, 0]), 1.0, atol=1e-6)  # the long side, not a PCA guess
    local = s * (flat @ turn.T) @ R.T + T
    np.testing.assert_allclose(np.ptp(local, axis=0), [2.0, 1.0, 0.0], atol=0.01)


# ----------------------------------------------------------------------------------------- dataset folders

@pytest.mark.parametrize("args", [("--family", "bogus"), ("--family", "primitive", "--ray", "nonsense")])
def test_a_failed_dataset_command_leaves_no_folder_it_created(tmp_path, args):
    done = meshcoder(tmp_path, "dataset", "parts", *args, "-n", "1", "-o", "new/ds", timeout=300)
    _error_line(done, "dataset parts")
    assert not (tmp_path / "new").exists()
    (tmp_path / "kept").mkdir()
    done = meshcoder(tmp_path, "dataset", "parts", *args, "-n", "1", "-o", "kept", timeout=300)
    _error_line(done, "dataset parts")
    assert (tmp_path / "kept").is_dir()  # it was there before: not the command's to remove


# ----------------------------------------------------------------------------------------- with Blender workers

@pytest.mark.worker
def test_run_blend_on_a_full_disk_names_the_file_and_enospc(tmp_path, tmpfs):
    (tmp_path / "box.py").write_text("from bpy_lib import *\n\ndelete_all()\n"
                                     "create_primitive(name='box_1', scale=[0.5, 1.0, 0.25])\n")
    full = tmpfs("full", "64k")
    (full / "x.blend").write_bytes(b"the old scene")
    _fill(full)
    line = _error_line(meshcoder(tmp_path, "run", "box.py", "-o", full / "x.blend"), "run")
    assert line.endswith(f"{full / 'x.blend'}: cannot be written (No space left on device, ENOSPC)"), line
    assert (full / "x.blend").read_bytes() == b"the old scene" and _temporaries(full) == []
    assert list((tmp_path / "tmp").iterdir()) == []


RECONSTRUCT = ("--single-part", "--budget", "1", "--workers", "1")


@pytest.mark.worker
def test_reconstruct_on_a_full_disk_replaces_nothing_and_leaves_no_empty_file(tmp_path, tmpfs):
    np.save(tmp_path / "cube.npy", _cube_cloud())
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.py").write_text("# the good program of an earlier run\n")
    full = tmpfs("full")
    _fill(full)
    done = meshcoder(tmp_path, "reconstruct", "cube.npy", *RECONSTRUCT, "-o", out / "keep.py",
                     "--glb", full / "new.glb")
    line = _error_line(done, "reconstruct")
    assert line.endswith(f"{full / 'new.glb'}: cannot be written (No space left on device, ENOSPC)"), line
    assert (out / "keep.py").read_text() == "# the good program of an earlier run\n"  # the .py waited for the .glb
    assert not (full / "new.glb").exists() and _temporaries(out, full) == []
    assert _worker_leftovers(tmp_path) == []


@pytest.mark.worker
def test_reconstruct_writes_programs_that_run(tmp_path):
    np.save(tmp_path / "cube.npy", _cube_cloud())
    np.save(tmp_path / "tiny.npy", _cube_cloud(scale=1e-9))
    done = meshcoder(tmp_path, "reconstruct", "cube.npy", *RECONSTRUCT[:-2], "--workers", "100000", "-o", "a.py",
                     "--glb", "a.glb")
    assert done.returncode == 0, done.stderr
    assert "warning: --workers 100000: using" in done.stderr
    assert meshcoder(tmp_path, "run", "a.py", "-o", "again.glb").returncode == 0
    assert (tmp_path / "a.glb").stat().st_size > 0
    # A cloud a billion times smaller: rebuilt by a program that runs as written, or refused with the reason.
    done = meshcoder(tmp_path, "reconstruct", "tiny.npy", *RECONSTRUCT, "-o", "tiny.py", "--glb", "tiny.glb")
    if done.returncode == 0:
        ran = meshcoder(tmp_path, "run", "tiny.py", "--json")
        assert ran.returncode == 0, ran.stderr
    else:
        assert "tiny.npy: the reconstructed program is not written: it fails" in _error_line(done, "reconstruct")
        assert not (tmp_path / "tiny.py").exists() and not (tmp_path / "tiny.glb").exists()
    assert _temporaries(tmp_path) == [] and _worker_leftovers(tmp_path) == []


@pytest.mark.worker
def test_generate_writes_only_a_program_that_ran_and_replaces_nothing_on_a_full_disk(tmp_path, tmpfs):
    np.save(tmp_path / "cube.npy", _cube_cloud())
    done = meshcoder(tmp_path, "generate", "cube.npy", "--max-tokens", "4", "-o", "cut.py")
    assert done.returncode == 1 and "nothing was written" in done.stderr.strip().splitlines()[-1], done.stderr
    assert not (tmp_path / "cut.py").exists()
    full = tmpfs("full")
    (full / "keep.py").write_text("# the good program of an earlier run\n")
    _fill(full)
    line = _error_line(meshcoder(tmp_path, "generate", "cube.npy", "-o", full / "keep.py"), "generate")
    assert line.endswith(f"{full / 'keep.py'}: cannot be written (No space left on device, ENOSPC)"), line
    assert (full / "keep.py").read_text() == "# the good program of an earlier run\n" and _temporaries(full) == []


def _family(pid: int) -> list[psutil.Process]:
    try:
        return psutil.Process(pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []


def _workers(procs: list[psutil.Process]) -> list[psutil.Process]:
    found = []
    for proc in procs:
        try:
            if "shape_api.executor.worker" in " ".join(proc.cmdline()):
                found.append(proc)
        except psutil.Error:
            pass
    return found


@pytest.mark.worker
def test_sigterm_ends_reconstruct_and_every_worker_promptly(tmp_path):
    np.save(tmp_path / "cube.npy", _cube_cloud(16384))
    temp = tmp_path / "tmp"
    cli = subprocess.Popen([sys.executable, "-m", "app.cli", "reconstruct", "cube.npy", "--workers", "2",
                            "--budget", "600", "-o", "cube.py"], cwd=tmp_path, env=_env(tmp_path),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 300
        # both workers booted (each made its temp folder) and busy with the reconstruction's programs
        while len(list(temp.glob("meshcoder-worker-*"))) < 2 and time.monotonic() < deadline and cli.poll() is None:
            time.sleep(0.05)
        assert cli.poll() is None, cli.communicate()
        family = _family(cli.pid)
        assert len(_workers(psutil.Process(cli.pid).children())) == 2, [p.cmdline() for p in family]
        cli.send_signal(signal.SIGTERM)
        start = time.monotonic()
        out, err = cli.communicate(timeout=60)
        print(f"reconstruct ended {time.monotonic() - start:.2f} s after SIGTERM")
        assert cli.returncode == 128 + signal.SIGTERM, err
        assert err.strip().splitlines()[-1] == "meshcoder: stopped by SIGTERM" and "Traceback" not in err, err
        gone = psutil.wait_procs(family, timeout=5)[1]
        assert gone == [], gone
        assert _worker_leftovers(tmp_path) == [] and not (tmp_path / "cube.py").exists()
    finally:
        if cli.poll() is None:
            cli.kill()
            cli.wait()


@pytest.mark.worker
def test_closing_a_pool_cuts_a_run_in_flight_short():
    import threading

    from shape_api.executor import ExecutorPool

    pool = ExecutorPool(1, timeout=300)
    assert pool.map(["print(1)\n"])[0].ok
    worker = pool.executors[0].worker_pid
    results: list = []
    thread = threading.Thread(target=lambda: results.extend(pool.map(["while True:\n    pass\n"])))
    thread.start()
    while not pool.executors[0]._lock.locked():  # the run is in flight
        time.sleep(0.01)
    pool.close()
    thread.join()
    (result,) = results
    assert not result.ok and result.error.kind == "crash", result.error  # killed, not run to its 300 s limit
    assert not psutil.pid_exists(worker) or psutil.Process(worker).status() == psutil.STATUS_ZOMBIE
