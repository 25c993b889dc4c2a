"""The up-axis suggestion (inference.up_axis) on real mesh files: a desk, a mug and a tray, Z-up in metres and Y-up in
millimetres, written in several formats (whose conventions sometimes disagree with the shape) and sampled to points
as the studio and the CLI read them."""

from __future__ import annotations

import numpy as np
import pytest

from inference.pointcloud import load_points
from inference.up_axis import AXES, axis_label, axis_vector, suggest_up
from tests.household_meshes import SHAPES, y_up_mm

FORMATS = ("stl", "obj", "glb", "ply")


@pytest.fixture(scope="module")
def mesh_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("meshes")
    written = {}
    for name, make in SHAPES.items():
        for frame, mesh in (("z", make()), ("y", y_up_mm(make()))):
            for ext in FORMATS:
                path = folder / f"{name}_{frame}up.{ext}"
                mesh.export(path)
                written[name, frame, ext] = path
    return written


@pytest.mark.parametrize("count", [4096, 16384])  # the studio samples 16,384 points from a mesh
@pytest.mark.parametrize("ext", FORMATS)
@pytest.mark.parametrize("frame", ["z", "y"])
@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_suggested_axis_is_the_modelled_up(mesh_files, shape, frame, ext, count):
    path = mesh_files[shape, frame, ext]
    cloud = load_points(path, n=count)
    for normals in (cloud.normals, None):  # a mesh's sampled normals, and bare points
        suggestion = suggest_up(cloud.points, normals, path)
        assert suggestion.axis == frame, (path.name, suggestion.describe(), suggestion.scores)
        assert suggestion.confidence > 1 / 3 and suggestion.evidence
        if (ext in ("stl", "ply")) != (frame == "z"):  # the format's convention says otherwise: the shape wins, said
            assert "but the shape says" in suggestion.describe()


def test_every_signed_axis_is_found_on_turned_and_scaled_points(mesh_files):
    cloud = load_points(mesh_files["desk", "z", "stl"])
    for axis in AXES:  # turn +Z onto each signed axis (a rotation), in centimetres
        target = axis_vector(axis)
        helper = np.array([1.0, 0, 0]) if abs(target[0]) < 0.5 else np.array([0, 1.0, 0])
        side = np.cross(target, helper)
        rotation = np.stack([np.cross(side, target), side, target], axis=1)  # columns: where x, y, z go
        suggestion = suggest_up(cloud.points @ rotation.T * 100, cloud.normals @ rotation.T)
        assert suggestion.axis == axis, (axis, suggestion.describe())


def test_upside_down_and_on_its_side_are_not_up(mesh_files):
    cloud = load_points(mesh_files["mug", "z", "stl"])
    suggestion = suggest_up(cloud.points, cloud.normals)
    assert suggestion.scores["-z"] < suggestion.scores["z"]  # on its rim, its base up
    assert max(suggestion.scores[a] for a in ("x", "-x", "y", "-y")) < suggestion.scores["-z"]  # it would roll


def test_no_support_anywhere_falls_back_and_says_so():
    rng = np.random.default_rng(0)
    sphere = rng.normal(size=(4000, 3))
    sphere /= np.linalg.norm(sphere, axis=1, keepdims=True)
    suggestion = suggest_up(sphere, sphere)
    assert suggestion.axis == "y" and suggestion.confidence == 0.0
    assert "no side it stands on steadily" in suggestion.evidence
    assert suggest_up(sphere, sphere, "ball.stl").axis == "z"  # the format's convention, with nothing against it
    assert suggest_up(np.zeros((2, 3))).confidence == 0.0


def test_labels_and_bad_input():
    assert [axis_label(a) for a in AXES] == ["+Y", "−Y", "+Z", "−Z", "+X", "−X"]
    with pytest.raises(ValueError, match="up axis 'w'"):
        axis_vector("w")
    with pytest.raises(ValueError, match="normals have shape"):
        suggest_up(np.zeros((10, 3)), np.zeros((9, 3)))
