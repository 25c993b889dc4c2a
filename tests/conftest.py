"""Shared fixtures (a fresh in-process Blender scene, one shared executor, the optional reference data folder, the
studio's dialog answers and its window on the demo) and the test tiers: ``bpy`` (imports Blender into the test
process), ``worker`` (needs Blender: starts executor worker processes, and every ``bpy`` test), ``gui`` (Qt
widgets). Tests using the tier fixtures are marked here; tests that start an Executor themselves carry the marker.
``-m "not gui and not worker"`` runs the Qt-free, Blender-free rest.

Nothing here imports Blender at import time: GUI test processes must never load it; nor Qt, for the Qt-free tier.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path
from typing import NamedTuple

import psutil
import pytest

SHARED_CANDIDATES = (Path(__file__).resolve().parents[2] / "shared", Path("/work/shared"))


@pytest.fixture
def blender_scene():
    """An empty factory-settings Blender scene (bpy imported on first use), reset again afterwards."""
    import bpy

    bpy.ops.wm.read_factory_settings(use_empty=True)
    yield bpy.context.scene
    bpy.ops.wm.read_factory_settings(use_empty=True)


@pytest.fixture(scope="session")
def executor():
    """One full-run executor shared by the tests that only need scripts executed (a worker start costs ~1 s)."""
    from shape_api.executor import Executor

    with Executor(timeout=60.0, incremental=False) as ex:
        yield ex


def _find_shared() -> Path | None:
    return next((candidate for candidate in SHARED_CANDIDATES if candidate.is_dir()), None)


@pytest.fixture
def shared_dir() -> Path:
    """The read-only reference folder next to the repository (../shared), skipping the test when it is absent."""
    found = _find_shared()
    if found is None:
        pytest.skip("reference folder ../shared (or /work/shared) is not available")
    return found


def pytest_generate_tests(metafunc: pytest.Metafunc) -> None:
    """``reference_script``: one test per reference program in ``shared_dir``/reference/meshcoder_examples
    (one skipped test when the folder is absent)."""
    if "reference_script" not in metafunc.fixturenames:
        return
    found = _find_shared()
    folder = found / "reference" / "meshcoder_examples" if found else None
    scripts = sorted(folder.glob("*.py")) if folder and folder.is_dir() else []
    if scripts:
        metafunc.parametrize("reference_script", scripts, ids=[p.stem for p in scripts])
    else:
        metafunc.parametrize("reference_script", [pytest.param(None, marks=pytest.mark.skip(
            reason="reference scripts (../shared/reference/meshcoder_examples) not available"))])


class Question(NamedTuple):
    kind: str  # "info", "warning", "error" or "question"
    title: str
    text: str


class Answers:
    """Stands in for every modal dialog of the studio (``app.dialogs.handler``): records each question and answers
    with the next of ``replies``, else ``reply`` when the dialog offers it, else the dialog's last button."""

    def __init__(self) -> None:
        self.asked: list[Question] = []
        self.replies: list[str] = []
        self.reply: str | None = None

    def __call__(self, kind: str, title: str, text: str, buttons: tuple[str, ...]) -> str:
        self.asked.append(Question(kind, title, text))
        if self.replies:
            return self.replies.pop(0)
        return self.reply if self.reply in buttons else buttons[-1]

    def reset(self) -> None:
        self.asked.clear()
        self.replies.clear()
        self.reply = None


@pytest.fixture(scope="module")
def pool():
    """One two-worker executor pool per module, for the reconstruction engine's tests."""
    from inference.reconstruct.pools import make_pool

    pool = make_pool(2)
    yield pool
    pool.close()


@pytest.fixture(scope="module")
def dialog_answers():
    """One Answers for a whole module (a module-wide window asks through it too)."""
    from app import dialogs

    recorder = Answers()
    dialogs.handler = recorder
    yield recorder
    dialogs.handler = None


@pytest.fixture
def answers(dialog_answers):
    """The module's Answers, with no questions recorded and no replies scripted yet."""
    dialog_answers.reset()
    return dialog_answers


@pytest.fixture(scope="module")
def studio_home(tmp_path_factory):
    """A studio settings and recovery folder of the module's own (``MESHCODER_STUDIO_HOME``)."""
    from app.recovery import HOME_ENV

    home = tmp_path_factory.mktemp("studio_home")
    old = os.environ.get(HOME_ENV)
    os.environ[HOME_ENV] = str(home)
    yield home
    if old is None:
        os.environ.pop(HOME_ENV, None)
    else:
        os.environ[HOME_ENV] = old


DEMO_WAIT_S = 120  # at most, for the demo's first meshes on a busy machine


@pytest.fixture(scope="module")
def window(request, qapp, studio_home, dialog_answers):
    """One studio window per module, shown on the bundled demo once its meshes are in. A module's
    ``EXECUTOR_TIMEOUT`` (seconds) sets the executor's time limit."""
    from app.runner import default_executor_factory
    from app.window import StudioWindow

    timeout = getattr(request.module, "EXECUTOR_TIMEOUT", None)
    win = StudioWindow(executor_factory=None if timeout is None else default_executor_factory(timeout=timeout))
    win.resize(1500, 850)
    win.show()
    done = []
    win.scene_updated.connect(lambda: done.append(1))
    win.start(demo=True)
    deadline = time.monotonic() + DEMO_WAIT_S
    while not done and time.monotonic() < deadline:
        qapp.processEvents()
        time.sleep(0.01)
    assert done, "the demo never produced meshes"
    yield win
    dialog_answers.replies[:] = ["discard"]
    win.close()


# Fixtures that put a test (and every test using a fixture built on them) in a tier.
TIER_FIXTURES = {
    "blender_scene": ("bpy", "worker"),
    "executor": ("worker",), "executors": ("worker",), "untrusted": ("worker",),  # the executor fixtures
    "qtbot": ("gui",), "qapp": ("gui",),
}


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        names = set(getattr(item, "fixturenames", ()))
        if item.get_closest_marker("bpy"):
            names.add("blender_scene")
        for fixture, tiers in TIER_FIXTURES.items():
            if fixture in names:
                for tier in tiers:
                    if not item.get_closest_marker(tier):
                        item.add_marker(tier)


_exit_status: list[int] = []


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    _exit_status.append(int(exitstatus))


@pytest.hookimpl(trylast=True)
def pytest_unconfigure(config: pytest.Config) -> None:
    """Leave without bpy's interpreter teardown once the summary is out, stopping the virtual display and workers first.

    With bpy 4.5 and torch in one process, bpy's exit code waits forever on one of its own threads, so a suite that
    ran in-process Blender tests would print its result and then never exit.
    """
    if "bpy" in sys.modules and _exit_status:
        _stop_virtual_display(config)
        _stop_children()
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(_exit_status[-1])


def _stop_virtual_display(config: pytest.Config) -> None:
    """Stop pytest-xvfb's server now: its own clean-up runs at interpreter exit, which ``os._exit`` skips."""
    plugin = config.pluginmanager.get_plugin("xvfb")
    if plugin is not None and getattr(plugin, "xvfb_instance", None) is not None:
        plugin.shutdown_xvfb()
        plugin.xvfb_instance = None


def _stop_children(grace: float = 3.0) -> None:
    """End any process this session started and did not close (a worker an unclosed Executor left, say)."""
    children = psutil.Process().children(recursive=True)
    for child in children:
        try:
            child.terminate()
        except psutil.NoSuchProcess:
            pass
    _, alive = psutil.wait_procs(children, timeout=grace)
    for child in alive:
        try:
            child.kill()
        except psutil.NoSuchProcess:
            pass
    psutil.wait_procs(alive, timeout=grace)
