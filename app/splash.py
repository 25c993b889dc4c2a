"""The window shown at once while the studio loads (pyvista, VTK and the editor take seconds to import on a loaded
machine): the studio's name, what it is doing, and the input points drawn flat, turned to their suggested up axis."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PySide6.QtCore import QPointF
from PySide6.QtGui import QColor, QPainter, QPen
from PySide6.QtWidgets import QWidget

SIZE = (1000, 640)
MAX_DRAWN = 6000
BACKGROUND = QColor(38, 41, 48)


class Splash(QWidget):
    def __init__(self, title: str, status: str) -> None:
        super().__init__()
        self.setWindowTitle(title)
        self.resize(*SIZE)
        self.status = status
        self.points2d: np.ndarray | None = None  # in 0..1, y up
        self.heights: np.ndarray | None = None  # in 0..1

    def show_points(self, path: Path) -> None:
        """Draw ``path``'s points (a point file or a sampled mesh), up as suggested; nothing when it cannot be read
        (the studio says why once it is up)."""
        from inference.pointcloud import PointCloudError, load_points
        from inference.up_axis import axis_vector, suggest_up

        try:
            cloud = load_points(path, n=MAX_DRAWN)
        except (PointCloudError, OSError, ValueError):
            return
        up = axis_vector(suggest_up(cloud.points, cloud.normals, path).axis)
        side = np.cross(up, [0.0, 0.0, 1.0] if abs(up[2]) < 0.5 else [0.0, 1.0, 0.0])
        depth = np.cross(side, up)
        view = side * 0.8 + depth * 0.6  # from the front-right, as the studio's views look
        view /= np.linalg.norm(view)
        across = np.cross(up, view)
        flat = np.stack([cloud.points @ across, cloud.points @ up], axis=1)
        low, span = flat.min(axis=0), max(float(np.ptp(flat, axis=0).max()), 1e-30)
        self.points2d = (flat - low) / span
        self.heights = self.points2d[:, 1] / max(float(self.points2d[:, 1].max()), 1e-30)
        self.update()

    def set_status(self, text: str) -> None:
        self.status = text
        self.update()

    def paintEvent(self, event) -> None:  # noqa: N802 (Qt override)
        painter = QPainter(self)
        painter.fillRect(self.rect(), BACKGROUND)
        painter.setPen(QColor(230, 230, 230))
        font = painter.font()
        font.setPointSize(14)
        painter.setFont(font)
        painter.drawText(24, 40, self.windowTitle())
        font.setPointSize(10)
        painter.setFont(font)
        painter.drawText(24, 66, self.status)
        if self.points2d is not None:
            size = min(self.width() - 80, self.height() - 140)
            left, bottom = (self.width() - size) / 2, self.height() - 40
            for k in range(4):  # four shades by height, cheap to draw
                chosen = (self.heights >= k / 4) & (self.heights <= (k + 1) / 4)
                shade = 90 + 40 * k
                painter.setPen(QPen(QColor(shade, shade, 150 + 25 * k), 2))
                painter.drawPoints([QPointF(left + x * size, bottom - y * size) for x, y in self.points2d[chosen]])
        painter.end()
