"""The parameter panel: a spin box and a slider for each numeric literal of the call under the cursor."""

from __future__ import annotations

import math

from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QAbstractSpinBox,
    QDoubleSpinBox,
    QGridLayout,
    QLabel,
    QScrollArea,
    QSlider,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from app.customizer import CallSite, NumericLiteral

SLIDER_STEPS = 1000
SLIDER_SHARE = 0.5  # a float's slider reaches this share of the value (its scale) each way
SLIDER_MIN_PX = 120
ANGLE_ARGS = ("rotation", "angle", "twist", "tilt")  # radians, not lengths: no unit suffix


def _float_step(value: float) -> float:
    if value == 0:
        return 0.01
    return max(1e-4, 10 ** (math.floor(math.log10(abs(value))) - 1))


class _Row:
    """One literal's controls. A float's slider spans half the value's scale each way (the call's own scale for a
    zero), re-centred on every value that lands, so a drag changes a value by a share of itself and can go on."""

    def __init__(self, literal: NumericLiteral, scale: float, units: str | None) -> None:
        self.literal = literal
        value = literal.value
        self.scale = scale
        if literal.integer:
            self.spin: QAbstractSpinBox = QSpinBox()
            self.spin.setRange(-100000, 100000)
            self.spin.setValue(int(round(value)))
        else:
            self.spin = QDoubleSpinBox()
            self.spin.setDecimals(4)
            self.spin.setRange(-1e5, 1e5)
            self.spin.setSingleStep(_float_step(value))
            self.spin.setValue(value)
            if units and not literal.label.startswith(ANGLE_ARGS):
                self.spin.setSuffix(f" {units}")
        self.spin.setKeyboardTracking(False)  # typed values land on Enter (or leaving the box)
        self.spin.setMinimumWidth(80)
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setMinimumWidth(SLIDER_MIN_PX)
        self.centre(value)

    def centre(self, value: float) -> None:
        """The slider's range around ``value``, the slider at it (no signal)."""
        if self.literal.integer:
            span = max(8, int(abs(value)))
            self.lo, self.hi = min(0.0, value), value + span
            steps = int(self.hi - self.lo)
        else:
            half = SLIDER_SHARE * max(abs(value), 0.1 * self.scale, 1e-6)
            self.lo, self.hi = value - half, value + half
            steps = SLIDER_STEPS
        blocked = self.slider.blockSignals(True)
        self.slider.setRange(0, steps)
        self.slider.setValue(self.to_slider(value))
        self.slider.blockSignals(blocked)

    def to_slider(self, value: float) -> int:
        if self.literal.integer:
            return int(round(value - self.lo))
        return int(round((value - self.lo) / (self.hi - self.lo) * SLIDER_STEPS))

    def from_slider(self, pos: int) -> float:
        if self.literal.integer:
            return float(self.lo + pos)
        return self.lo + pos / SLIDER_STEPS * (self.hi - self.lo)


class CustomizerPanel(QWidget):
    """Emits ``value_changed(literal, value, final)``; ``final`` is False while a slider is being dragged."""

    value_changed = Signal(object, float, bool)

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.title = QLabel("Place the cursor in a call to edit its numbers")
        self.title.setWordWrap(True)
        self._body = QWidget()
        self._grid = QGridLayout(self._body)
        self._grid.setContentsMargins(2, 2, 2, 2)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(self._body)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.addWidget(self.title)
        layout.addWidget(scroll, 1)
        self.rows: list[_Row] = []
        self.site: CallSite | None = None
        self.units: str | None = None  # the program's length unit (its header's ``# units:``), None: normalised
        self._units: str | None = None  # the units the rows were built with
        self._quiet = False

    def show_call(self, site: CallSite | None) -> None:
        """Rebuild the controls for ``site``; keeps them when the same call keeps the same literals."""
        if site is not None and self.site is not None and self._same_shape(site):
            self.site = site
            self._quiet = True
            for row, lit in zip(self.rows, site.literals, strict=True):
                row.literal = lit
                if abs(row.spin.value() - lit.value) > 1e-9:
                    row.spin.setValue(int(round(lit.value)) if lit.integer else lit.value)
                    if not row.slider.isSliderDown():
                        row.centre(lit.value)
            self._quiet = False
            return
        self.site, self._units = site, self.units
        self._clear()
        if site is None or not site.literals:
            self.title.setText("Place the cursor in a call to edit its numbers" if site is None
                               else f"{site.func}(): no numeric arguments")
            return
        self.title.setText(f"{site.func}()  — line {site.line}  · "
                           + (f"lengths in {self.units}" if self.units else "normalised units"))
        scale = max(abs(lit.value) for lit in site.literals)
        for i, lit in enumerate(site.literals):
            row = _Row(lit, scale, self.units)
            self._grid.addWidget(QLabel(lit.label), i, 0)
            self._grid.addWidget(row.spin, i, 1)
            self._grid.addWidget(row.slider, i, 2)
            row.spin.valueChanged.connect(lambda v, r=row: self._on_spin(r, v))
            row.slider.sliderMoved.connect(lambda p, r=row: self._on_slider(r, p, False))
            row.slider.sliderReleased.connect(lambda r=row: self._on_release(r))
            row.slider.valueChanged.connect(lambda p, r=row: None if r.slider.isSliderDown()
                                            else self._on_slider(r, p, True))
            self.rows.append(row)
        self._grid.setRowStretch(len(site.literals), 1)
        self._grid.setColumnStretch(2, 1)

    def _same_shape(self, site: CallSite) -> bool:
        old = self.site
        return (old is not None and old.func == site.func and old.start == site.start and self.units == self._units
                and [lit.label for lit in old.literals] == [lit.label for lit in site.literals])

    def _clear(self) -> None:
        while self._grid.count():
            widget = self._grid.takeAt(0).widget()
            if widget is not None:
                widget.deleteLater()
        self.rows = []

    def row(self, label: str) -> _Row:
        return next(r for r in self.rows if r.literal.label == label)

    def _on_spin(self, row: _Row, value: float) -> None:
        if self._quiet:
            return
        row.centre(value)  # a typed value may lie outside the slider's range
        self.value_changed.emit(row.literal, float(value), True)

    def _on_release(self, row: _Row) -> None:
        value = row.from_slider(row.slider.value())
        self._on_slider(row, row.slider.value(), True)
        row.centre(value)  # the next drag goes on from here

    def _on_slider(self, row: _Row, pos: int, final: bool) -> None:
        if self._quiet:
            return
        value = row.from_slider(pos)
        self._quiet = True
        row.spin.setValue(int(round(value)) if row.literal.integer else value)
        self._quiet = False
        self.value_changed.emit(row.literal, value, final)
