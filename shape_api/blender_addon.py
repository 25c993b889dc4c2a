"""Blender add-on that offers ``bpy_lib`` (``shape_api.bpy_lib``) to scripts run inside the Blender GUI.

Install this single file through Edit > Preferences > Add-ons > Install from Disk (or run it from the
Text Editor), then point its "MeshCoder Studio folder" preference at the repository root. Scripts written
for MeshCoder (``from bpy_lib import *``) then run unchanged from Blender's Text Editor.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import bpy

bl_info = {
    "name": "MeshCoder bpy_lib",
    "author": "MeshCoder Studio",
    "version": (0, 1, 0),
    "blender": (4, 5, 0),
    "location": "Text Editor > Run Script (scripts may `from bpy_lib import *`)",
    "description": "Makes the MeshCoder geometry library importable as bpy_lib",
    "category": "Development",
}

MODULE_NAME = "bpy_lib"
PACKAGE = "shape_api.bpy_lib"
_state: dict[str, str | None] = {"path": None}


def _guess_root() -> str:
    """The checkout this file sits in (shape_api/blender_addon.py), or "" when it was copied elsewhere."""
    try:
        here = Path(__file__).resolve().parents[1]
    except (NameError, IndexError):  # run as a Text Editor block, which has no real file
        return ""
    return str(here) if (here / "shape_api" / "bpy_lib" / "__init__.py").is_file() else ""


def install(project_root: str | Path | None = None):
    """Import ``shape_api.bpy_lib`` (from ``project_root`` if given) and register it as ``bpy_lib``.

    Returns the module. Raises ImportError naming the folder when the package cannot be found there.
    """
    root = str(Path(project_root).expanduser().resolve()) if project_root else ""
    if root:
        if not (Path(root) / "shape_api" / "bpy_lib" / "__init__.py").is_file():
            raise ImportError(f"MeshCoder bpy_lib: {root!r} has no shape_api/bpy_lib package "
                              "(set the add-on preference to the MeshCoder Studio repository root)")
        if root not in sys.path:
            sys.path.insert(0, root)
            _state["path"] = root
    module = importlib.import_module(PACKAGE)
    sys.modules[MODULE_NAME] = module
    return module


def uninstall() -> None:
    """Forget ``bpy_lib`` (only if it is ours) and the search path this add-on added."""
    module = sys.modules.get(MODULE_NAME)
    if module is not None and getattr(module, "__name__", None) == PACKAGE:
        del sys.modules[MODULE_NAME]
    if _state["path"] in sys.path:
        sys.path.remove(_state["path"])
    _state["path"] = None


def _root_changed(prefs, _context) -> None:
    uninstall()
    try:
        install(prefs.project_root or None)
    except ImportError as exc:
        print(exc)


class MESHCODER_AP_preferences(bpy.types.AddonPreferences):
    """Where the MeshCoder Studio checkout lives (its folder holds shape_api/)."""

    bl_idname = __name__
    project_root: bpy.props.StringProperty(name="MeshCoder Studio folder", subtype="DIR_PATH",
                                           default=_guess_root(), update=_root_changed)

    def draw(self, _context) -> None:
        self.layout.prop(self, "project_root")
        self.layout.label(text="Loaded" if MODULE_NAME in sys.modules else "Not loaded: check the folder")


def _preferred_root() -> str:
    addon = bpy.context.preferences.addons.get(__name__)
    return addon.preferences.project_root if addon is not None else _guess_root()


def register() -> None:
    bpy.utils.register_class(MESHCODER_AP_preferences)
    try:
        install(_preferred_root() or None)
    except ImportError as exc:  # keep the add-on enabled so the folder can be fixed in its preferences
        print(exc)


def unregister() -> None:
    uninstall()
    bpy.utils.unregister_class(MESHCODER_AP_preferences)


if __name__ == "__main__":  # run from Blender's Text Editor
    register()
