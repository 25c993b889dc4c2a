"""The two 3D views as one pair: input points | parts from code, with one shared camera (*View ▸ Link cameras*)
and one framing over everything either view shows, so an input that sits elsewhere than the program shows as an
offset instead of being hidden by separate framings; the up axis; the segmentation view's colours."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QObject, QSettings, Signal
from PySide6.QtGui import QAction, QKeySequence

from app import code_blocks
from app.session import Session
from viewer.part_scene import PartScene
from viewer.point_scene import PointScene
from viewer.view import joint_bounds


class ViewPair(QObject):
    """``point_view`` and ``part_view`` with their View-menu actions (link, segmentation, reset);
    ``message(text)`` for the status bar."""

    message = Signal(str)

    def __init__(self, session: Session, settings: QSettings, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.session = session
        self.point_view = PointScene()
        self.part_view = PartScene()
        self.frame_parts = True  # the next parts shown belong to another object: frame them (with the points)
        self.link_action = QAction("&Link cameras", self, checkable=True,
                                   checked=settings.value("view/link", "true") in (True, "true"))
        self.link_action.toggled.connect(self.set_linked)
        self.segmentation_action = QAction("&Segmentation view", self, checkable=True,
                                           shortcut=QKeySequence("Ctrl+G"))
        self.segmentation_action.toggled.connect(self.set_segmentation)
        self.reset_action = QAction("&Reset views", self, shortcut=QKeySequence("Ctrl+0"))
        self.reset_action.triggered.connect(lambda _=False: self.reset())
        if self.link_action.isChecked():
            self.set_linked(True)

    def actions(self) -> list[QAction]:
        return [self.link_action, self.segmentation_action, self.reset_action]

    # points
    def show_points(self, frame: bool = False) -> None:
        """Draw the input points (aligned when fitted), coloured by height or, in the segmentation view, by part;
        ``frame`` frames both views on everything they show."""
        points = self.session.shown_points()
        if points is None:
            return
        colors = self.segmentation_colors() if self.segmentation_action.isChecked() else None
        self.point_view.set_points(points, colors, render=not frame)
        if frame:
            self.reset()

    def refresh_segmentation(self) -> None:
        """Recolour the points when the segmentation view shows (a part arrived or changed colour)."""
        if self.segmentation_action.isChecked():
            self.show_points()

    def segmentation_colors(self) -> np.ndarray:
        """Per input point: the colour of the part the reconstruction assigned it to (grey when none)."""
        state, session = self.session.reconstruction, self.session
        colors = np.full((len(session.points), 3), 0.35, dtype=np.float32)
        parts = state.result.parts if state.result is not None else state.solved
        for part in parts:
            names = [n for n in session.colors if code_blocks.base_name(n) == part.name] or [part.name]
            rgb = session.colors.get(names[0])
            if rgb is not None:
                colors[np.asarray(part.point_indices, dtype=np.int64)] = rgb
        return colors

    def set_segmentation(self, on: bool) -> None:
        if on and self.session.reconstruction.result is None and not self.session.reconstruction.solved:
            self.message.emit("The segmentation view colours the points by part after a reconstruction.")
        self.show_points()

    def set_up(self, axis: str, label: str) -> None:
        """Turn both views to ``axis`` up, name it (``label``) on the input view, and frame them again."""
        for view in (self.point_view, self.part_view):
            view.up_axis = axis
        self.point_view.set_up_label(label)
        self.show_points(frame=True)

    # parts
    def show_parts(self, meshes: dict[str, tuple[np.ndarray, np.ndarray]],
                   colors: dict[str, tuple[float, float, float]], hidden: set[str]) -> None:
        """Put ``meshes`` in the part view (not rendered yet); a new object's first meshes frame both views."""
        for name in hidden:
            self.part_view.set_visible(name, False, render=False)
        self.part_view.set_parts(meshes, colors, render=False)
        if self.frame_parts and self.part_view.part_names:
            self.frame_parts = False
            self.reset(render=False)
            self.point_view.render()

    # camera
    def set_linked(self, on: bool) -> None:
        if on:
            self.part_view.link_camera(self.point_view)
        else:
            self.part_view.unlink_camera()

    def reset(self, render: bool = True) -> None:
        """Frame both views on the bounds of everything they show together (the same framing, linked or not)."""
        bounds = joint_bounds([self.point_view.content_bounds(), self.part_view.content_bounds()])
        self.point_view.view_y_up(bounds=bounds)
        if bounds is not None:  # near and far planes around both datasets, not only the points
            self.point_view.renderer.ResetCameraClippingRange(bounds)
        if self.part_view.linked is None:  # the same camera settings, not a framing of its own (its aspect differs)
            self.part_view.renderer.camera.DeepCopy(self.point_view.renderer.camera)
        if render:
            self.point_view.render()
            self.part_view.render()

    def close(self) -> None:
        for view in (self.point_view, self.part_view):
            view.close()
