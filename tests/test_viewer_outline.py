"""The highlight's silhouette (viewer/part_scene.py ``_Outline``): the same edges as VTK's silhouette filter, from
any camera, after the part's points move — under Xvfb with real VTK."""

from __future__ import annotations

import numpy as np
import pytest
from vtk_frames import shown_part_scene

pytestmark = pytest.mark.gui


def _vtk_edges(mesh, camera) -> set[tuple[int, int]]:
    from vtkmodules.vtkFiltersHybrid import vtkPolyDataSilhouette

    reference = vtkPolyDataSilhouette()
    reference.SetInputData(mesh)
    reference.SetCamera(camera)
    reference.SetEnableFeatureAngle(False)
    if camera.GetParallelProjection():  # its default looks from the camera's position, right in perspective only
        reference.SetDirectionToCameraVector()
    reference.Update()
    return _edges(reference.GetOutput(), mesh)


def _edges(lines, mesh) -> set[tuple[int, int]]:
    """The segments of ``lines`` as sorted pairs of ``mesh``'s vertex indices (matched by position)."""
    import pyvista as pv

    lines = pv.wrap(lines)
    index = {tuple(np.round(p, 6)): i for i, p in enumerate(np.asarray(mesh.points))}
    cells = np.asarray(lines.lines).reshape(-1, 3)[:, 1:] if lines.n_lines else np.zeros((0, 2), dtype=int)
    points = np.asarray(lines.points)
    return {tuple(sorted((index[tuple(np.round(points[a], 6))], index[tuple(np.round(points[b], 6))])))
            for a, b in cells}


@pytest.fixture
def view(qtbot):
    import pyvista as pv

    scene = shown_part_scene(qtbot, 300, 240)
    torus = pv.ParametricTorus(ringradius=1.0, crosssectionradius=0.3, u_res=40, v_res=20, w_res=2).triangulate()
    box = pv.Box(bounds=(1.5, 2.5, -0.5, 0.5, -0.5, 0.5)).triangulate()
    parts = {"torus": (np.asarray(torus.points), torus.regular_faces), "box": (np.asarray(box.points),
                                                                               box.regular_faces)}
    scene.set_parts(parts, {"torus": (0.8, 0.5, 0.2), "box": (0.2, 0.5, 0.8)}, render=False)
    scene.view_y_up()
    scene.highlight(["torus", "box"])
    yield scene, parts
    scene.close()


@pytest.mark.parametrize("azimuth, elevation, parallel", [(0, 0, False), (35, 25, False), (120, -40, False),
                                                          (60, 30, True)])
def test_the_outline_is_vtk_s_silhouette(view, azimuth, elevation, parallel):
    scene, _parts = view
    camera = scene.renderer.GetActiveCamera()
    camera.SetParallelProjection(parallel)
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    scene.render()
    for name in ("torus", "box"):
        mesh = scene.actor(name).mapper.dataset
        drawn = _edges(scene._outlines[name].lines, mesh)
        assert drawn == _vtk_edges(mesh, camera)
        assert len(drawn) >= 4


def test_the_outline_follows_moved_points(view):
    scene, parts = view
    vertices, faces = parts["box"]
    parts["box"] = (vertices * np.array([1.0, 3.0, 1.0]) + np.array([0.0, 0.0, 2.0]), faces)
    scene.set_parts(parts, {"torus": (0.8, 0.5, 0.2), "box": (0.2, 0.5, 0.8)}, render=False)
    scene.render_quick()
    mesh = scene.actor("box").mapper.dataset
    assert np.asarray(mesh.points)[:, 1].max() == pytest.approx(1.5)
    drawn = _edges(scene._outlines["box"].lines, mesh)
    assert drawn == _vtk_edges(mesh, scene.renderer.GetActiveCamera())
