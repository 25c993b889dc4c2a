"""The Help menu's texts: quick start, the keyboard shortcuts of the window's actions, and About (versions)."""

from __future__ import annotations

from collections.abc import Callable
from importlib import metadata

from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QMenu, QMenuBar

QUICK_START = """<h3>Quick start</h3>
<p><b>The panes</b>: <i>Parts / Parameters</i> (the part list — visibility, colour, family and Chamfer distance —
and the numbers of the call under the cursor), <i>Input points</i> (the cloud or mesh you opened),
<i>Parts from code</i> (what the program builds, one colour per part) and <i>Code</i> (the program, run on every
edit).</p>
<p><b>The three main actions</b></p>
<ol><li><b>Open points</b>: <i>File ▸ Open points or mesh…</i> (Ctrl+Shift+O) — PLY, PCD, XYZ, NPY/NPZ, or a mesh
(OBJ, STL, OFF, GLB) sampled to points.</li>
<li><b>Reconstruct</b>: <i>Run ▸ Reconstruct from points</i> (Ctrl+R) turns the points into a part-by-part program;
parts appear as they are solved, Cancel keeps the best program so far. Right-click a part to refit it, pick
an alternative, or force a family.</li>
<li><b>Edit</b>: change the code or drag a parameter; the parts update live. <i>View ▸ Distance overlay</i>
(Ctrl+D) shows how far the input is from the program.</li></ol>
<p><b>Up axis and units</b>: files do not say which way is up. Opening points suggests one of the six signed axes
from the shape (the side it stands on steadily: feet, a flat base, an open top) and the file's convention (glTF
and usually OBJ are Y-up, STL and PLY often Z-up), with how sure it is; hover the suggestion under
<i>Reconstruct</i> for the evidence, and pick another axis there if it is wrong: the views turn to it and the
reconstruction uses it. Units are the input's own (metres, millimetres…): the program is written in them unless
<i>Normalised units</i> is ticked (longest side 1), and the customizer names them when the program's header says
(<code># units: m</code>).</p>"""


def shortcuts(menu_bar: QMenuBar) -> list[tuple[str, str, str]]:
    """(menu, action, shortcut) for every action with a shortcut in ``menu_bar``'s menus."""
    rows = []
    for menu_action in menu_bar.actions():
        menu = menu_action.menu()
        if menu is None:
            continue
        for action in menu.actions():
            if isinstance(action, QAction) and not action.shortcut().isEmpty():
                rows.append((menu.title().replace("&", ""), action.text().replace("&", ""),
                             action.shortcut().toString()))
    return rows


def shortcuts_html(menu_bar: QMenuBar) -> str:
    body = "".join(f"<tr><td>{m}</td><td>{a}</td><td><b>{k}</b></td></tr>" for m, a, k in shortcuts(menu_bar))
    return f"<h3>Keyboard shortcuts</h3><table cellspacing='6'>{body}</table>"


def fill_menu(menu: QMenu, menu_bar: QMenuBar, show: Callable[[str, str], None], about: Callable[[], None]) -> None:
    """The Help menu: Quick start (F1), Keyboard shortcuts (read from ``menu_bar``) and ``about``; ``show(title,
    html)`` shows a text."""
    quick = menu.addAction("&Quick start")
    quick.setShortcut(QKeySequence("F1"))
    quick.triggered.connect(lambda _=False: show("Quick start", QUICK_START))
    menu.addAction("&Keyboard shortcuts").triggered.connect(
        lambda _=False: show("Keyboard shortcuts", shortcuts_html(menu_bar)))
    menu.addAction("&About").triggered.connect(lambda _=False: about())


def versions(blender: str | None) -> dict[str, str]:
    """Blender (asked from the executor's worker: the GUI never imports bpy), Qt, VTK and torch."""
    from PySide6 import __version__ as pyside
    from PySide6.QtCore import qVersion
    from vtkmodules.vtkCommonCore import vtkVersion

    def installed(name: str) -> str:
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            return "not installed"

    return {"Blender": blender or "unknown (the Blender worker did not answer)",
            "Qt": f"{qVersion()} (PySide6 {pyside})", "VTK": vtkVersion.GetVTKVersion(), "torch": installed("torch")}


def about_html(app_name: str, blender: str | None) -> str:
    rows = "".join(f"<tr><td>{k}</td><td>{v}</td></tr>" for k, v in versions(blender).items())
    return (f"<h3>{app_name}</h3><p>Point cloud → editable part-by-part Blender Python program, edited live.</p>"
            f"<table cellspacing='6'>{rows}</table>")
