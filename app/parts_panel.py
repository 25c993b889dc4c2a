"""The part list: one row per part with a visibility check box, a colour swatch, its Chamfer distance and the
family a reconstruction fitted; right-click for Refit, Alternatives… and Fit as."""

from __future__ import annotations

from PySide6.QtCore import QPoint, Qt, Signal
from PySide6.QtGui import QColor, QIcon, QPixmap
from PySide6.QtWidgets import QColorDialog, QMenu, QTreeWidget, QTreeWidgetItem

from viewer.colors import from_hex, to_hex

NAME, COLOR, CD, FAMILY = 0, 1, 2, 3


def _swatch(rgb: tuple[float, float, float]) -> QIcon:
    pixmap = QPixmap(14, 14)
    pixmap.fill(QColor(to_hex(rgb)))
    return QIcon(pixmap)


class PartsPanel(QTreeWidget):
    visibility_changed = Signal(str, bool)
    color_changed = Signal(str, tuple)
    part_selected = Signal(str)
    refit_requested = Signal(str)
    alternatives_requested = Signal(str)
    fit_as_requested = Signal(str, str)  # part, family

    def __init__(self, parent=None, families: tuple[str, ...] = ()) -> None:
        super().__init__(parent)
        self.families = families  # what Fit as offers; empty: no reconstruction actions
        self.setHeaderLabels(["Part", "", "CD", "Family"])
        self.setRootIsDecorated(False)
        self.setColumnWidth(NAME, 130)
        self.setColumnWidth(COLOR, 22)
        self.header().setStretchLastSection(True)
        self._items: dict[str, QTreeWidgetItem] = {}
        self._colors: dict[str, tuple[float, float, float]] = {}
        self._quiet = False
        self.itemChanged.connect(self._on_item_changed)
        self.itemSelectionChanged.connect(self._on_selection)
        self.itemDoubleClicked.connect(self._on_double_click)
        self.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        self.customContextMenuRequested.connect(self._context_menu)
        self.fit_enabled = False  # set while the parts come from a reconstruction with points per part

    @property
    def names(self) -> list[str]:
        return list(self._items)

    def set_parts(self, names: list[str], colors: dict[str, tuple[float, float, float]],
                  hidden: set[str] = frozenset()) -> None:
        if names == list(self._items) and colors == self._colors and all(
                (self._items[n].checkState(NAME) == Qt.CheckState.Unchecked) == (n in hidden) for n in names):
            return  # the same rows: no rebuild, no repaint
        self._quiet = True
        selected = self.selected_part()
        self.clear()
        self._items.clear()
        for name in names:
            item = QTreeWidgetItem([name, "", "", ""])
            item.setFlags(item.flags() | Qt.ItemFlag.ItemIsUserCheckable)
            item.setCheckState(NAME, Qt.CheckState.Unchecked if name in hidden else Qt.CheckState.Checked)
            item.setIcon(COLOR, _swatch(colors[name]))
            item.setToolTip(COLOR, f"{to_hex(colors[name])} (double-click to change)")
            self.addTopLevelItem(item)
            self._items[name] = item
        self._colors = dict(colors)
        self.resizeColumnToContents(NAME)
        if selected in self._items:
            self._items[selected].setSelected(True)
        self._quiet = False

    def set_visible(self, name: str, visible: bool) -> None:
        """Toggle like the user would (emits ``visibility_changed``)."""
        self._items[name].setCheckState(NAME, Qt.CheckState.Checked if visible else Qt.CheckState.Unchecked)

    def color(self, name: str) -> tuple[float, float, float]:
        return self._colors[name]

    def set_color(self, name: str, rgb: tuple[float, float, float]) -> None:
        """Change a part's colour like the user would (emits ``color_changed``)."""
        self._colors[name] = rgb
        self._items[name].setIcon(COLOR, _swatch(rgb))
        self._items[name].setToolTip(COLOR, to_hex(rgb))
        self.color_changed.emit(name, rgb)

    def set_chamfer(self, values: dict[str, float], note: str = "") -> None:
        """The CD column (``note`` says where stale values come from, on hover)."""
        for name, item in self._items.items():
            value = values.get(name)
            item.setText(CD, "" if value is None else f"{value:.2e}")
            item.setToolTip(CD, "Chamfer distance between this part and the input points nearest to it"
                            + (f", {note}" if note and value is not None else ""))

    def set_families(self, families: dict[str, str]) -> None:
        for name, item in self._items.items():
            item.setText(FAMILY, families.get(name, ""))

    def chamfer_text(self, name: str) -> str:
        return self._items[name].text(CD)

    def selected_part(self) -> str | None:
        items = self.selectedItems()
        return items[0].text(NAME) if items else None

    def select_part(self, name: str | None, emit: bool = False) -> None:
        self._quiet = not emit
        self.clearSelection()
        if name in self._items:
            self._items[name].setSelected(True)
            self.scrollToItem(self._items[name])
        self._quiet = False

    def _on_item_changed(self, item: QTreeWidgetItem, column: int) -> None:
        if not self._quiet and column == NAME:
            self.visibility_changed.emit(item.text(NAME), item.checkState(NAME) == Qt.CheckState.Checked)

    def _on_selection(self) -> None:
        name = self.selected_part()
        if not self._quiet and name:
            self.part_selected.emit(name)

    def _on_double_click(self, item: QTreeWidgetItem, column: int) -> None:
        if column != COLOR:
            return
        name = item.text(NAME)
        chosen = QColorDialog.getColor(QColor(to_hex(self._colors[name])), self, f"Colour of {name}")
        if chosen.isValid():
            self.set_color(name, from_hex(chosen.name()))

    def context_menu(self, name: str) -> QMenu:
        """The right-click menu of part ``name``: Refit, Alternatives…, Fit as ▸ (enabled after a reconstruction)."""
        menu = QMenu(self)
        refit = menu.addAction("Refit (larger budget)", lambda: self.refit_requested.emit(name))
        alternatives = menu.addAction("Alternatives…", lambda: self.alternatives_requested.emit(name))
        fit_as = menu.addMenu("Fit as")
        for family in self.families:
            fit_as.addAction(family.replace("_", " "), lambda f=family: self.fit_as_requested.emit(name, f))
        for entry in (refit, alternatives, fit_as.menuAction()):
            entry.setEnabled(self.fit_enabled and bool(self.families))
            entry.setToolTip("" if self.fit_enabled else "Available for parts of a reconstruction")
        return menu

    def _context_menu(self, pos: QPoint) -> None:
        item = self.itemAt(pos)
        if item is not None:
            self.context_menu(item.text(NAME)).exec(self.viewport().mapToGlobal(pos))
