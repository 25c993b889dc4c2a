"""Test helpers for the VTK views: a part scene shown on the (virtual) display, and the frame a view drew last,
read back without drawing it again."""

from __future__ import annotations

import numpy as np


def last_frame(view) -> np.ndarray:
    """The view's last frame as (H, W, 3) ints, top row first (as on the screen)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    grab = vtkWindowToImageFilter()
    grab.SetInput(view.render_window)
    grab.ShouldRerenderOff()
    grab.ReadFrontBufferOff()
    grab.Update()
    width, height, _ = grab.GetOutput().GetDimensions()
    pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(height, width, -1)
    return pixels[::-1, :, :3].astype(int)


def shown_part_scene(qtbot, width: int, height: int):
    """A ``viewer.part_scene.PartScene`` of ``width`` x ``height`` pixels, shown and exposed."""
    from viewer.part_scene import PartScene

    scene = PartScene()
    scene.resize(width, height)
    scene.show()
    qtbot.waitExposed(scene)
    return scene
