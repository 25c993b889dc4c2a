"""The part view's split frames (viewer/static_layer.py): after an edit only the changed parts are drawn, over a
kept image of the rest, and the frame is the one a full render draws — under Xvfb with real VTK."""

from __future__ import annotations

import numpy as np
import pytest
from vtk_frames import last_frame, shown_part_scene

pytestmark = pytest.mark.gui


def _box(center, size) -> tuple[np.ndarray, np.ndarray]:
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float) - 0.5
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return corners * np.asarray(size) + np.asarray(center), faces


def _sphere(center, radius) -> tuple[np.ndarray, np.ndarray]:
    import pyvista as pv

    mesh = pv.Sphere(radius=radius, center=center, theta_resolution=60, phi_resolution=60)
    return np.asarray(mesh.points), mesh.regular_faces


COLORS = {"a": (0.9, 0.3, 0.2), "b": (0.2, 0.7, 0.3), "c": (0.3, 0.4, 0.9)}


@pytest.fixture
def view(qtbot):
    scene = shown_part_scene(qtbot, 320, 260)
    parts = {"a": _box((0, 0, 0), (1.0, 0.4, 0.8)), "b": _sphere((0.4, 0.3, 0.1), 0.45),
             "c": _sphere((-0.5, 0.2, 0), 0.3)}
    scene.set_parts(parts, COLORS, render=False)
    scene.view_y_up()
    scene.render_quick()
    yield scene, parts
    scene.close()


def _full_frame(view) -> np.ndarray:
    """The same scene drawn whole (no kept image)."""
    view.layers.forget()
    view.renderer.SetUseFXAA(False)
    view.render()
    return last_frame(view)


def _edit(view, parts, name, scale) -> None:
    vertices, faces = parts[name]
    center = vertices.mean(axis=0)
    parts[name] = ((vertices - center) * np.asarray(scale) + center, faces)
    view.set_parts(parts, COLORS, render=False)
    view.render_quick()


def test_an_edit_draws_only_the_changed_part_over_the_kept_image(view):
    scene, parts = view
    layers = scene.layers
    # the first edit of a part draws the image of the others once; the edits that follow reuse it
    for k in range(3):
        _edit(scene, parts, "a", (1.1 + 0.1 * k, 1.0, 1.0))
    assert (layers.images_drawn, layers.split_frames) == (1, 3)
    split = last_frame(scene)
    full = _full_frame(scene)
    # the same pixels as drawing every part (the box cuts into the spheres: depth against the image)
    assert np.array_equal(split, full)
    assert (np.abs(full - full[0, 0]).max(axis=2) > 0).mean() > 0.1
    _edit(scene, parts, "a", (1.5, 1.0, 1.0))
    # another part changed: the image is drawn again, without it
    _edit(scene, parts, "b", (0.7, 0.7, 0.7))
    assert (layers.images_drawn, layers.split_frames) == (3, 5)
    assert np.array_equal(last_frame(scene), _full_frame(scene))


def test_a_change_to_the_kept_parts_or_the_camera_draws_the_whole_scene(view):
    scene, parts = view
    layers = scene.layers
    _edit(scene, parts, "a", (1.2, 1.0, 1.0))
    splits = layers.split_frames
    scene.set_color("c", (1.0, 1.0, 0.0))  # a kept part's colour: its image is stale
    assert layers.split_frames == splits
    shown = last_frame(scene)
    yellow = (shown[..., 0] > 100) & (shown[..., 1] > 100) & (shown[..., 2] < 0.5 * shown[..., 0])
    assert yellow.mean() > 0.005
    assert np.array_equal(shown, _full_frame(scene))
    _edit(scene, parts, "a", (1.3, 1.0, 1.0))
    splits = layers.split_frames
    scene.camera.azimuth = 30  # a moved camera: the image is of another view
    scene.render()
    assert layers.split_frames == splits
    before = last_frame(scene)
    assert np.array_equal(before, _full_frame(scene))


def test_the_outline_and_hidden_parts_of_a_split_frame(view):
    scene, parts = view
    scene.highlight(["c"], render=False)  # an outline follows the camera: drawn every frame
    _edit(scene, parts, "a", (1.2, 1.0, 1.0))
    _edit(scene, parts, "a", (1.25, 1.0, 1.0))
    assert scene.layers.split_frames >= 1
    with_b = _full_frame(scene)
    assert np.array_equal(last_frame(scene), with_b)
    scene.set_visible("b", False)
    _edit(scene, parts, "a", (1.25, 1.0, 1.0))
    _edit(scene, parts, "a", (1.25, 1.0, 1.0))  # unchanged: nothing to draw again
    shown = last_frame(scene)
    assert np.array_equal(shown, _full_frame(scene))
    assert (np.abs(shown - with_b).max(axis=2) > 30).mean() > 0.01  # the hidden sphere is not in the frame


def test_picking_sees_every_part_after_a_split_frame(view):
    scene, parts = view
    _edit(scene, parts, "a", (1.2, 1.0, 1.0))
    _edit(scene, parts, "a", (1.25, 1.0, 1.0))
    width, height = scene.render_window.GetSize()
    found = {scene.pick_at(x, y) for x in range(0, width, 8) for y in range(0, height, 8)}
    assert {"a", "b", "c"} <= found



def test_the_part_the_caret_moved_into_is_left_out_of_the_image_before_its_first_edit(view):
    scene, parts = view
    layers = scene.layers
    scene.highlight(["a"])  # the caret moved into a's block: its frame keeps an image without a (and its outline)
    assert layers.images_drawn == 1
    assert np.array_equal(last_frame(scene), _full_frame(scene))  # (which drops the image)
    scene.highlight([])
    scene.highlight(["a"])  # the image drawn without a for the first serves the second
    assert layers.images_drawn == 2
    drawn, splits = layers.images_drawn, layers.split_frames
    _edit(scene, parts, "a", (1.2, 1.0, 1.0))  # its first edit draws a over that image: none on its path
    assert (layers.images_drawn, layers.split_frames) == (drawn, splits + 1)
    assert np.array_equal(last_frame(scene), _full_frame(scene))
