"""The input point-cloud scene: points coloured by height (+Y), or by given per-point scalars."""

from __future__ import annotations

import numpy as np
import pyvista as pv

from viewer.view import View3D

CLOUD = "__cloud__"


class PointScene(View3D):
    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self._cloud: pv.Actor | None = None
        self.points: np.ndarray | None = None

    def set_points(self, points: np.ndarray) -> None:
        if self._cloud is not None:
            self.remove_actor(self._cloud, render=False)
            self._cloud = None
        self.points = np.asarray(points, dtype=np.float32)
        cloud = pv.PolyData(self.points)
        cloud["height"] = self.points[:, 1]
        self._cloud = self.add_mesh(cloud, scalars="height", cmap="cividis", point_size=3, show_scalar_bar=False,
                                    name=CLOUD, render=False, reset_camera=False, pickable=False)
        # A new cloud is framed even when the camera is shared: it may sit anywhere, at any scale.
        self.view_y_up()
        self.render()
        self._render_linked()

    def clear(self) -> None:
        if self._cloud is not None:
            self.remove_actor(self._cloud, render=True)
            self._cloud = None
        self.points = None
