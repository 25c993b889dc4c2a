"""A pyvista Qt view with a Y-up camera, camera linking, screenshots and click/hover picking of actors."""

from __future__ import annotations

import numpy as np
import pyvista as pv
from PySide6.QtCore import Qt, QTimer, Signal
from PySide6.QtGui import QCursor
from PySide6.QtOpenGLWidgets import QOpenGLWidget
from PySide6.QtWidgets import QToolTip, QWidget
from pyvistaqt import QtInteractor
from vtkmodules.vtkRenderingCore import vtkPropPicker

from inference.up_axis import axis_vector
from viewer.colors import BACKGROUND
from viewer.static_layer import StaticLayer

_CLICK_SLOP = 4  # pixels the mouse may move between press and release for a click
SETTLE_MS = 500  # after a quick (not anti-aliased) frame, the anti-aliased one follows once this long is quiet


class View3D(QtInteractor):
    """Base of the point and part views. ``actor_clicked``/``actor_hovered`` carry the picked actor's name;
    ``frame_rendered`` fires when :meth:`render_quick` has rendered, before the frame is put on the display."""

    actor_clicked = Signal(str)
    actor_hovered = Signal(str)
    frame_rendered = Signal()

    def __init__(self, parent=None) -> None:
        # No periodic re-render timer: every change renders once itself, and VTK renders on interaction.
        # FXAA instead of 4x multisampling: on a software renderer MSAA costs more than the rest of a frame.
        super().__init__(parent, auto_update=False, multi_samples=0)
        self.enable_anti_aliasing("fxaa")
        self.set_background(BACKGROUND)
        self.add_axes(interactive=False, line_width=2, color="white")
        self._linked: View3D | None = None
        self._press: tuple[int, int] | None = None
        self._hover_timer = QTimer(self, singleShot=True, interval=80)
        self._hover_timer.timeout.connect(self._hover_pick)
        self._hovered = ""
        self._settle_timer = QTimer(self, singleShot=True, interval=SETTLE_MS)
        self._settle_timer.timeout.connect(self._settle)
        self._picker = vtkPropPicker()
        self._pickable: dict[int, str] = {}  # id(vtk actor) -> name
        self.iren.add_observer("LeftButtonPressEvent", self._on_press)
        self.iren.add_observer("LeftButtonReleaseEvent", self._on_release)
        self.iren.add_observer("MouseMoveEvent", lambda *_: self._hover_timer.start())
        self.iren.add_observer("EndInteractionEvent", lambda *_: self._render_linked())
        self.iren.add_observer("InteractionEvent", lambda *_: self._render_linked())
        self.layers = StaticLayer(self.renderer, self.render_window)
        self._clipped = False  # the clipping range is set for the frame being drawn
        self.renderer.AddObserver("StartEvent", lambda *_: self._on_render_start())
        self.renderer.AddObserver("EndEvent", lambda *_: self.layers.end())

    # camera
    up_axis = "y"  # which signed axis the views show as up ("y", "-z", ...): scripts are Y-up, scans often Z-up

    def view_y_up(self, bounds: tuple[float, ...] | None = None) -> None:
        """Look at the scene from the front-right, above, with ``up_axis`` (+Y unless set) up; frame ``bounds``
        (xmin, xmax, ymin, ymax, zmin, zmax) or everything shown. Works at any scale."""
        up = axis_vector(self.up_axis)
        front = np.array({"y": (1.0, 0.7, 1.6), "z": (1.0, -1.6, 0.7), "x": (0.7, 1.0, 1.6)}[self.up_axis.lstrip("+-")])
        front[up != 0] *= up.sum()  # from above, whichever way up points
        self.view_vector(tuple(front), viewup=tuple(up), render=False)
        self.reset_camera(render=False, bounds=bounds)
        self.reset_camera_clipping_range()

    def content_bounds(self) -> np.ndarray | None:
        """(2, 3) low/high corners of the visible actors, or None when nothing is shown."""
        b = np.asarray(self.renderer.ComputeVisiblePropBounds(), dtype=float)
        if not np.all(np.isfinite(b)) or b[0] > b[1]:
            return None
        return b.reshape(3, 2).T

    def link_camera(self, other: View3D) -> None:
        """Share one camera with ``other``: moving either view moves both."""
        # Through pyvista's setter: it also repoints pyvista's own camera reference, which
        # view_vector/reset_camera/on-render defaults use (a bare SetActiveCamera leaves it stale).
        other.renderer.camera = self.renderer.camera
        self._linked, other._linked = other, self
        other.render()

    def unlink_camera(self) -> None:
        other = self._linked
        if other is None:
            return
        camera = pv.Camera()
        camera.DeepCopy(self.renderer.camera)
        other.renderer.camera = camera
        self._linked = other._linked = None

    @property
    def linked(self) -> View3D | None:
        return self._linked

    def _clip_to_linked(self) -> None:
        """With a shared camera, the near and far planes take in what both views show: an interaction resets them
        to this view's own actors, which could cut away the other view's (an input far from the program)."""
        if self._linked is None:
            return
        bounds = joint_bounds([self.content_bounds(), self._linked.content_bounds()])
        if bounds is not None:
            self.renderer.ResetCameraClippingRange(*bounds)

    def _on_render_start(self) -> None:
        if not self._clipped:
            self._clip_to_linked()
        self.layers.begin()

    def _render_linked(self) -> None:
        if self._linked is not None:
            self._linked.render()

    def render_quick(self) -> None:
        """Render what changed now and put it on the display at once; anti-aliased once nothing changed for
        ``SETTLE_MS``.

        On a software renderer FXAA is about a third of a frame, and the frame's cost goes with the triangles
        drawn: the props that did not change come from an image of them (``viewer.static_layer``), drawn once
        after a change to other props. The frame is composed and swapped here, not in a later paint event, which
        would first paint every other widget the result touched (status bar, part list)."""
        self.renderer.SetUseFXAA(False)
        self._clip_to_linked()  # once, for the frame and for an image of the unchanged props drawn before it
        self._clipped = True
        try:
            self.layers.frame(self.render)
        finally:
            self._clipped = False
        self.frame_rendered.emit()
        if self.isVisible():
            QOpenGLWidget.repaint(self)  # the frame is fresh: the paint only blits it (not pyvistaqt's repaint)
        self._settle_timer.start()

    def _settle(self) -> None:
        self.renderer.SetUseFXAA(True)
        self.render()

    def _cleanup_context(self) -> None:
        """Before the GL context goes: the kept image's framebuffer first, with the context current."""
        if self._ctx is not None and self._surface is not None:
            self._ctx.makeCurrent(self._surface)
            self.layers.forget()
        super()._cleanup_context()

    # picking
    def register_pickable(self, actor, name: str) -> None:
        self._pickable[id(actor)] = name

    def clear_pickable(self) -> None:
        self._pickable.clear()

    def pick_at(self, x: int, y: int) -> str:
        """Name of the registered actor under VTK display position (x, y), or ""."""
        if not self._pickable:
            return ""
        self._picker.Pick(x, y, 0, self.renderer)
        prop = self._picker.GetViewProp()
        return self._pickable.get(id(prop), "") if prop is not None else ""

    def _on_press(self, *_) -> None:
        self._press = self.iren.interactor.GetEventPosition()

    def _on_release(self, *_) -> None:
        pos = self.iren.interactor.GetEventPosition()
        if self._press is not None and max(abs(pos[0] - self._press[0]), abs(pos[1] - self._press[1])) <= _CLICK_SLOP:
            name = self.pick_at(*pos)
            if name:
                self.actor_clicked.emit(name)
        self._press = None

    def _hover_pick(self) -> None:
        name = self.pick_at(*self.iren.interactor.GetEventPosition())
        if name != self._hovered:
            self._hovered = name
            self.setToolTip(name)
            # Show it now: a plain tool tip would wait for the mouse to rest once more.
            if name:
                QToolTip.showText(QCursor.pos(), name, self)
            else:
                QToolTip.hideText()
            self.actor_hovered.emit(name)

    # output
    def grab_image(self) -> np.ndarray:
        """The rendered view as an (H, W, 3) uint8 array (anti-aliased)."""
        self._settle_timer.stop()
        self._settle()
        return np.asarray(self.screenshot(return_img=True))

    def save_png(self, path: str) -> None:
        self._settle_timer.stop()
        self._settle()
        self.screenshot(path)


def own_window(container: QWidget) -> QWidget:
    """Give ``container`` (holding a 3D view) a native window of its own and return it.

    A view is a QOpenGLWidget: Qt draws it into a texture and composes every native window that holds one with
    OpenGL, the whole window for each frame. Alone in its own native window, a view's new frame composes and
    swaps only that window, and the rest of the studio (code, lists, status bar) goes back to plain raster
    flushes of what changed. On a software renderer this was most of the way from a rendered frame to the display:
    at load 10-15 on the shared 2-core box, 64-98 ms a frame for the whole studio window, 24-34 ms for a view's own
    (the median from the render's end to ``frameSwapped``, benchmarks/studio_latency.py --breakdown).
    """
    container.setAttribute(Qt.WidgetAttribute.WA_DontCreateNativeAncestors)
    container.setAttribute(Qt.WidgetAttribute.WA_NativeWindow)
    return container


def joint_bounds(boxes: list[np.ndarray | None]) -> tuple[float, ...] | None:
    """(xmin, xmax, ymin, ymax, zmin, zmax) around every (2, 3) low/high box given (None when there is none)."""
    boxes = [b for b in boxes if b is not None]
    if not boxes:
        return None
    low, high = np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)
    return tuple(float(v) for v in np.stack([low, high]).T.ravel())


def as_polydata(vertices: np.ndarray, faces: np.ndarray) -> pv.PolyData:
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    return pv.PolyData.from_regular_faces(np.asarray(vertices, dtype=np.float32), faces)
