"""The input point-cloud scene: points coloured by height along the up axis, or by per-point colours (the
segmentation view), with the up axis named in a corner."""

from __future__ import annotations

import numpy as np
import pyvista as pv

from inference.up_axis import axis_vector
from viewer.view import View3D

CLOUD = "__cloud__"
UP_LABEL = "__up__"


class PointScene(View3D):
    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self._cloud: pv.Actor | None = None
        self.points: np.ndarray | None = None
        self.colors: np.ndarray | None = None
        self.up_label = ""

    def set_points(self, points: np.ndarray, colors: np.ndarray | None = None, render: bool = True) -> None:
        """Show ``points``, coloured by height or by ``colors`` ((N, 3) floats in 0..1). The camera is left as it
        is: framing is the view pair's (``app.views``), over what both views show."""
        if self._cloud is not None:
            self.remove_actor(self._cloud, render=False)
            self._cloud = None
        self.points = np.asarray(points, dtype=np.float32)
        self.colors = None if colors is None else np.asarray(colors, dtype=np.float32)
        cloud = pv.PolyData(self.points)
        if self.colors is None:
            cloud["height"] = self.points @ axis_vector(self.up_axis).astype(np.float32)
            self._cloud = self.add_mesh(cloud, scalars="height", cmap="cividis", point_size=3, show_scalar_bar=False,
                                        name=CLOUD, render=False, reset_camera=False, pickable=False)
        else:
            cloud["rgb"] = (np.clip(self.colors, 0, 1) * 255).astype(np.uint8)
            self._cloud = self.add_mesh(cloud, scalars="rgb", rgb=True, point_size=3, name=CLOUD, render=False,
                                        reset_camera=False, pickable=False)
        if render:
            self.render()
            self._render_linked()

    def set_up_label(self, text: str) -> None:
        """Name the up axis (e.g. "up: +Z (suggested)") in the view's corner."""
        self.add_text(text, position="upper_left", font_size=9, color="white", name=UP_LABEL, render=False)
        self.up_label = text
        self.render()

    def clear(self) -> None:
        if self._cloud is not None:
            self.remove_actor(self._cloud, render=True)
            self._cloud = None
        self.points = None
