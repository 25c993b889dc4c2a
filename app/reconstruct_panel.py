"""The reconstruction options panel (remembered) and the families *Fit as* offers (the registry's). The controller
that runs the engine is :mod:`app.reconstruct_controller`."""

from __future__ import annotations

from PySide6.QtCore import QSettings, Signal
from PySide6.QtWidgets import QCheckBox, QComboBox, QDoubleSpinBox, QFormLayout, QLabel, QWidget

from app.session import UP_AXES, ReconstructOptions
from inference.registry import METHODS, fit_as_choices
from inference.up_axis import UpSuggestion, axis_label

FAMILIES = fit_as_choices()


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
