"""The reconstruction options panel (remembered), the families *Fit as* offers, and the engine's module when it is
installed. The controller that runs it is :mod:`app.reconstruct_controller`."""

from __future__ import annotations

import importlib
import re
from typing import Any

from PySide6.QtCore import QSettings, Signal
from PySide6.QtWidgets import QCheckBox, QComboBox, QDoubleSpinBox, QFormLayout, QLabel, QWidget

from app.session import METHODS, UP_AXES, ReconstructOptions
from inference.up_axis import UpSuggestion, axis_label

FAMILIES = ("box", "cylinder", "sphere", "cone", "torus", "primitive", "translation", "revolution", "bridge_loop",
            "array", "boolean", "fill_grid", "utensil")


def engine() -> Any:
    """The ``inference.reconstruct`` module when it provides ``reconstruct``, else None."""
    try:
        module = importlib.import_module("inference.reconstruct")
    except ImportError:
        return None
    return module if hasattr(module, "reconstruct") and hasattr(module, "fit_part") else None


def rename_part(code: str, name: str) -> str:
    """A candidate's part program with its object ``'part'`` named ``name`` (helpers ``'part_x'`` become
    ``'<name>_x'``), unless it already makes ``name``."""
    if f"'{name}'" in code or f'"{name}"' in code:
        return code
    return re.sub(r"(['\"])part((?:_[^'\"]*)?)\1", lambda m: f"{m.group(1)}{name}{m.group(2)}{m.group(1)}", code)


class ReconstructPanel(QWidget):
    """Up axis (suggested from the data), time budget, method, and normalised vs input units."""

    changed = Signal()

    def __init__(self, settings: QSettings, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.settings = settings
        self.up = QComboBox()
        for axis in UP_AXES:
            self.up.addItem(axis_label(axis), axis)
        self.suggestion = QLabel()
        self.suggestion.setWordWrap(True)
        self.budget = QDoubleSpinBox(decimals=0, minimum=1, maximum=3600, suffix=" s", singleStep=5)
        self.method = QComboBox()
        for method in METHODS:
            self.method.addItem(method, method)
        self.normalized = QCheckBox("Normalised units")
        self.normalized.setToolTip("Write the program normalised (longest side 1) instead of in the input's units")
        form = QFormLayout(self)
        form.setContentsMargins(4, 4, 4, 4)
        form.addRow("Up axis", self.up)
        form.addRow("", self.suggestion)
        form.addRow("Time budget", self.budget)
        form.addRow("Method", self.method)
        form.addRow(self.normalized)
        saved = ReconstructOptions()
        try:
            saved = ReconstructOptions(up=str(settings.value("reconstruct/up", "y")),
                                       budget_s=float(settings.value("reconstruct/budget_s", 20.0)),
                                       method=str(settings.value("reconstruct/method", "hybrid")),
                                       normalized=settings.value("reconstruct/normalized", "false") in (True, "true"))
        except (TypeError, ValueError):
            pass  # a hand-edited settings file: the defaults
        self.set_options(saved)
        for signal in (self.up.currentIndexChanged, self.budget.valueChanged, self.method.currentIndexChanged,
                       self.normalized.toggled):
            signal.connect(lambda *_: self._save())

    def options(self) -> ReconstructOptions:
        return ReconstructOptions(up=self.up.currentData(), budget_s=float(self.budget.value()),
                                  method=self.method.currentData(), normalized=self.normalized.isChecked())

    def set_options(self, options: ReconstructOptions) -> None:
        self.up.setCurrentIndex(self.up.findData(options.up))
        self.budget.setValue(options.budget_s)
        self.method.setCurrentIndex(self.method.findData(options.method))
        self.normalized.setChecked(options.normalized)

    def suggest_up(self, suggestion: UpSuggestion) -> None:
        """Take the up axis suggested by the data (the user may change it), with how sure it is and why."""
        self.up.setCurrentIndex(self.up.findData(suggestion.axis))
        self.suggestion.setText(f"suggested: {suggestion.label}, {suggestion.confidence:.0%} sure")
        self.suggestion.setToolTip("<br>".join(suggestion.evidence))

    def _save(self) -> None:
        options = self.options()
        for key, value in (("up", options.up), ("budget_s", options.budget_s), ("method", options.method),
                           ("normalized", "true" if options.normalized else "false")):
            self.settings.setValue(f"reconstruct/{key}", value)
        self.changed.emit()
