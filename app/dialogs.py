"""Every modal question the studio asks goes through these functions, so tests can answer them.

Replace ``handler`` (and ``file_handler``) with a callable to answer without showing a dialog.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtWidgets import QFileDialog, QMessageBox, QWidget

# handler(kind, title, text, buttons) -> chosen button name; kind is "info", "warning", "error" or "question".
Handler = Callable[[str, str, str, tuple[str, ...]], str]
# file_handler(mode, title, directory, filters) -> path or "" (cancelled); mode is "open" or "save".
FileHandler = Callable[[str, str, str, str], str]

handler: Handler | None = None
file_handler: FileHandler | None = None

_BUTTONS = {
    "ok": QMessageBox.StandardButton.Ok, "yes": QMessageBox.StandardButton.Yes, "no": QMessageBox.StandardButton.No,
    "save": QMessageBox.StandardButton.Save, "discard": QMessageBox.StandardButton.Discard,
    "cancel": QMessageBox.StandardButton.Cancel,
}
_ICONS = {"info": QMessageBox.Icon.Information, "warning": QMessageBox.Icon.Warning,
          "error": QMessageBox.Icon.Critical, "question": QMessageBox.Icon.Question}


def ask(parent: QWidget | None, kind: str, title: str, text: str, buttons: tuple[str, ...] = ("ok",)) -> str:
    """Show a message box and return the name of the button pressed (``"cancel"`` when closed)."""
    if handler is not None:
        return handler(kind, title, text, buttons)
    box = QMessageBox(_ICONS[kind], title, text, parent=parent)
    for name in buttons:
        box.addButton(_BUTTONS[name])
    box.exec()
    clicked = box.standardButton(box.clickedButton())
    return next((n for n, b in _BUTTONS.items() if b == clicked), "cancel")


def tell(parent: QWidget | None, kind: str, title: str, text: str) -> None:
    ask(parent, kind, title, text, ("ok",))


def choose_file(parent: QWidget | None, mode: str, title: str, directory: str, filters: str) -> str:
    if file_handler is not None:
        return file_handler(mode, title, directory, filters)
    if mode == "open":
        return QFileDialog.getOpenFileName(parent, title, directory, filters)[0]
    return QFileDialog.getSaveFileName(parent, title, directory, filters)[0]
