"""Export of the current meshes: the options dialog, and the export job that runs on the executor's thread."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QRadioButton,
    QWidget,
)

from app import dialogs, files
from shape_api.export import DEFAULT_UP, describe_up
from shape_api.program import PUBLISHED_UP, parse_frame

FORMATS = {"glb": "glTF binary (*.glb)", "obj": "Wavefront OBJ (*.obj)", "stl": "STL (*.stl)",
           "ply": "PLY (*.ply)", "blend": "Blender (*.blend)"}


FOLDER_KEY = "export/folder"  # the last export's folder: the next export starts there
UP_LABELS = {"y": "Y up", "z": "Z up"}


def program_up_of(script: str | None) -> str:
    """The up axis a program's header records (Y for none); ValueError naming the header line otherwise."""
    try:
        return parse_frame(script or "").up
    except ValueError as exc:
        raise ValueError(f"the program's header: {exc}") from None


@dataclass(frozen=True)
class ExportOptions:
    path: Path
    merged: bool = True
    only_visible: bool = False
    up: str | None = None  # None: the format's default (shape_api.export.DEFAULT_UP)

    @property
    def format(self) -> str:
        return self.path.suffix.lower().lstrip(".")


def export_job(options: ExportOptions, parts: Mapping[str, Any], hidden: set[str],
               program_up: str = PUBLISHED_UP) -> Callable[[Any], list[Path]]:
    """A job for ``Runner.call``: writes the parts (minus ``hidden`` when asked) and returns the files written.
    ``program_up`` is the up axis of the program that made them (``program_up_of`` its script).

    ``.blend`` saves the executor's scene of the last successful run (Executor.save_blend), always whole
    and merged: a .blend is the scene itself.
    """
    chosen = {n: p for n, p in parts.items() if not (options.only_visible and n in hidden)}
    if options.format not in FORMATS:
        raise ValueError(f"cannot export to {options.path.name!r}: the format must be one of "
                         + ", ".join(f".{f}" for f in FORMATS))
    if not chosen and options.format != "blend":
        raise ValueError("nothing to export: no visible parts")

    def run(executor: Any) -> list[Path]:
        options.path.parent.mkdir(parents=True, exist_ok=True)
        if options.format == "blend":
            executor.save_blend(options.path, up=options.up or DEFAULT_UP[".blend"], program_up=program_up)
            return [options.path]
        from shape_api.export import export_parts

        return export_parts(chosen, options.path, merged=options.merged, up=options.up, program_up=program_up)

    return run


def remembered_folder() -> Path | None:
    """The folder of the last export, when it still exists."""
    folder = files.settings().value(FOLDER_KEY)
    return Path(folder) if folder and Path(folder).is_dir() else None


class ExportDialog(QDialog):
    """Format, file, up axis (remembered per format in the studio's settings), merged or per part, visible only."""

    def __init__(self, parent: QWidget | None, default_path: Path, program_up: str = PUBLISHED_UP) -> None:
        super().__init__(parent)
        self.program_up = program_up
        self.setWindowTitle("Export meshes")
        self._settings = files.settings()
        self.up = QComboBox()
        for key, label in UP_LABELS.items():
            self.up.addItem(label, key)
        self.up_note = QLabel()
        self.format = QComboBox()
        for key, label in FORMATS.items():
            self.format.addItem(label, key)
        self.path = QLineEdit(str(default_path))
        self.path.setMinimumWidth(360)  # room for a whole path
        browse = QPushButton("…")
        browse.clicked.connect(self._browse)
        path_row = QHBoxLayout()
        path_row.addWidget(self.path, 1)
        path_row.addWidget(browse)
        self.merged = QRadioButton("All parts in one file")
        self.per_part = QRadioButton("One file per part")
        self.merged.setChecked(True)
        self.only_visible = QCheckBox("Only visible parts")
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form = QFormLayout(self)
        form.addRow("Format", self.format)
        form.addRow("File", path_row)
        form.addRow("Up axis", self.up)
        form.addRow(self.up_note)
        form.addRow(self.merged)
        form.addRow(self.per_part)
        form.addRow(self.only_visible)
        form.addRow(buttons)
        self.format.currentIndexChanged.connect(self._sync_suffix)
        suffix = default_path.suffix.lower().lstrip(".")
        if suffix in FORMATS:
            self.format.setCurrentIndex(list(FORMATS).index(suffix))
        self._sync_up()
        self.up.currentIndexChanged.connect(self._describe_up)

    def _sync_suffix(self) -> None:
        key = self.format.currentData()
        self.path.setText(str(Path(self.path.text()).with_suffix(f".{key}")))
        blend = key == "blend"
        for widget in (self.merged, self.per_part, self.only_visible):
            widget.setEnabled(not blend)
        self._sync_up()

    def _sync_up(self) -> None:
        """The remembered (or default) up axis of the chosen format; glTF is always Y-up."""
        key = self.format.currentData()
        axis = "y" if key == "glb" else str(self._settings.value(f"export/up_{key}", DEFAULT_UP[f".{key}"]))
        self.up.setCurrentIndex(max(0, self.up.findData(axis)))
        self.up.setEnabled(key != "glb")
        self._describe_up()

    def _describe_up(self) -> None:
        key, axis = self.format.currentData(), self.up.currentData()
        turned = describe_up(self.program_up, axis)
        if key == "glb":
            text = f"glTF is Y-up: {turned}."
        elif key == "blend":
            text = (f"Opens upright in Blender ({turned})." if axis == "z"
                    else f"{turned} (lying on its back in Blender).")
        else:
            text = f"The program's +{self.program_up.upper()} is the file's +{axis.upper()} ({turned})."
        self.up_note.setText(text)

    def accept(self) -> None:
        key = self.format.currentData()
        if key != "glb":
            self._settings.setValue(f"export/up_{key}", self.up.currentData())
        self._settings.setValue(FOLDER_KEY, str(Path(self.path.text()).expanduser().resolve().parent))
        super().accept()

    def _browse(self) -> None:
        key = self.format.currentData()
        chosen = dialogs.choose_file(self, "save", "Export to", self.path.text(), FORMATS[key])
        if chosen:
            self.path.setText(chosen)

    def options(self) -> ExportOptions:
        return ExportOptions(Path(self.path.text()).with_suffix(f".{self.format.currentData()}"),
                             merged=self.merged.isChecked(), only_visible=self.only_visible.isChecked(),
                             up=self.up.currentData())
