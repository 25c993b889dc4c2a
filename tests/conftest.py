"""Shared fixtures: a fresh in-process Blender scene for the bpy_lib tests, and the optional reference data folder.

Nothing here imports Blender at import time: GUI test processes must never load it.
"""

from __future__ import annotations

from pathlib import Path

import pytest

SHARED_CANDIDATES = (Path(__file__).resolve().parents[2] / "shared", Path("/work/shared"))


@pytest.fixture
def blender_scene():
    """An empty factory-settings Blender scene (bpy imported on first use), reset again afterwards."""
    import bpy

    bpy.ops.wm.read_factory_settings(use_empty=True)
    yield bpy.context.scene
    bpy.ops.wm.read_factory_settings(use_empty=True)


@pytest.fixture
def shared_dir() -> Path:
    """The read-only reference folder next to the repository (../shared), skipping the test when it is absent."""
    for candidate in SHARED_CANDIDATES:
        if candidate.is_dir():
            return candidate
    pytest.skip("reference folder ../shared (or /work/shared) is not available")
