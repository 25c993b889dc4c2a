"""Worker-side scene bookkeeping: clean resets, lineage teardown and cached part extraction. Imports Blender."""

from __future__ import annotations

from collections.abc import Iterable

import bpy

from shape_api.bpy_lib._scene import mesh_arrays, purge_orphans, remove_object
from shape_api.executor.incremental import base_name

# The window manager, screens and workspaces are the fixed frame; every other ID collection is reset.
_KEPT = frozenset({"screens", "window_managers", "workspaces"})


def _id_collections() -> dict[str, bpy.types.bpy_prop_collection]:
    found = {}
    for attr in dir(bpy.data):
        if attr.startswith("_") or attr in _KEPT:
            continue
        try:
            value = getattr(bpy.data, attr)
        except (AttributeError, RuntimeError):
            continue
        if isinstance(value, bpy.types.bpy_prop_collection):
            found[attr] = value
    return found


def _pointers(attr: str) -> set[int]:
    return {block.as_pointer() for block in getattr(bpy.data, attr)}


class SceneState:
    """The worker's one scene, with the parts extracted so far cached by object name."""

    def __init__(self) -> None:
        bpy.ops.wm.read_factory_settings(use_empty=True)
        # By pointer, not name: a script may rename the scene.
        self._baseline = {attr: {block.as_pointer() for block in coll} for attr, coll in _id_collections().items()}
        self._scene_name = bpy.context.scene.name
        self._frame = {attr: set(self._baseline[attr]) if attr in self._baseline else _pointers(attr)
                       for attr in (*_KEPT, "scenes")}
        self._parts: dict[str, tuple] = {}

    def intact(self) -> bool:
        """Whether the fixed frame (window manager, screens, workspaces, the scene) survived the last script;
        a script that removed them leaves a process Blender may crash in later."""
        return all(ptrs <= _pointers(attr) for attr, ptrs in self._frame.items())

    def reset(self) -> None:
        """Remove every datablock a script created and put the 3D cursor back: an empty scene."""
        doomed = [block for attr, coll in _id_collections().items()
                  for block in coll if block.as_pointer() not in self._baseline.get(attr, ())]
        if doomed:
            bpy.data.batch_remove(doomed)
        bpy.context.scene.name = self._scene_name
        cursor = bpy.context.scene.cursor
        cursor.location = (0.0, 0.0, 0.0)
        cursor.rotation_euler = (0.0, 0.0, 0.0)
        self._parts.clear()

    def teardown(self, bases: Iterable[str]) -> None:
        """Delete the objects of the given lineages (names equal to a base, or its ``.001`` duplicates)."""
        bases = set(bases)
        doomed = [o for o in bpy.data.objects if base_name(o.name) in bases]
        for obj in doomed:
            remove_object(obj)
        for name in [n for n in self._parts if base_name(n) in bases]:
            del self._parts[name]
        if doomed:
            purge_orphans()

    def forget(self, names: Iterable[str]) -> None:
        for name in names:
            self._parts.pop(name, None)

    def object_names(self) -> set[str]:
        return set(bpy.context.scene.objects.keys())

    def parts(self) -> dict[str, tuple]:
        """(vertices, faces) of every MESH object in the scene, by name; cached ones are reused."""
        out: dict[str, tuple] = {}
        for obj in sorted(bpy.context.scene.objects, key=lambda o: o.name):
            if obj.type != "MESH":
                continue
            cached = self._parts.get(obj.name)
            if cached is None:
                cached = self._parts[obj.name] = mesh_arrays(obj)
            out[obj.name] = cached
        for name in set(self._parts) - set(out):
            del self._parts[name]
        return out

