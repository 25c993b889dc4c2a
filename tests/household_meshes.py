"""A desk, a mug and a tray built with trimesh, Z-up in metres (as a CAD user would model them), and the same turned
Y-up and scaled to millimetres: the up-axis and the studio's real-mesh tests."""

from __future__ import annotations

import numpy as np
import trimesh

Z_UP_TO_Y_UP = np.array([[1.0, 0, 0, 0], [0, 0, 1.0, 0], [0, -1.0, 0, 0], [0, 0, 0, 1.0]])  # +Z goes to +Y


def _box(size, centre) -> trimesh.Trimesh:
    return trimesh.creation.box(extents=size, transform=trimesh.transformations.translation_matrix(centre))


def desk() -> trimesh.Trimesh:
    """A 1.4 × 0.7 m desk, 0.75 m high: a 3 cm top on four 5 cm legs set in 5 cm from the edges."""
    parts = [_box((1.4, 0.7, 0.03), (0, 0, 0.735))]
    for x in (-0.6, 0.6):
        for y in (-0.25, 0.25):
            parts.append(_box((0.05, 0.05, 0.72), (x, y, 0.36)))
    return trimesh.util.concatenate(parts)


def mug() -> trimesh.Trimesh:
    """A mug 10 cm high, 8 cm across, a 4 mm wall on a 6 mm base, with a handle."""
    wall = trimesh.creation.annulus(r_min=0.036, r_max=0.04, height=0.094,
                                    transform=trimesh.transformations.translation_matrix((0, 0, 0.053)))
    base = trimesh.creation.cylinder(radius=0.04, height=0.006,
                                     transform=trimesh.transformations.translation_matrix((0, 0, 0.003)))
    handle = trimesh.creation.torus(major_radius=0.025, minor_radius=0.006)
    handle.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, (1, 0, 0)))
    handle.apply_translation((0.045, 0, 0.055))
    return trimesh.util.concatenate([wall, base, handle])


def tray() -> trimesh.Trimesh:
    """A 40 × 30 cm tray, 6 cm high: a 5 mm bottom and 5 mm walls, open on top."""
    parts = [_box((0.4, 0.3, 0.005), (0, 0, 0.0025))]
    for sign in (-1, 1):
        parts.append(_box((0.4, 0.005, 0.06), (0, sign * 0.1475, 0.03)))
        parts.append(_box((0.005, 0.3, 0.06), (sign * 0.1975, 0, 0.03)))
    return trimesh.util.concatenate(parts)


SHAPES = {"desk": desk, "mug": mug, "tray": tray}


def y_up_mm(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """``mesh`` (Z-up, metres) turned Y-up and in millimetres."""
    turned = mesh.copy()
    turned.apply_transform(Z_UP_TO_Y_UP)
    turned.apply_scale(1000.0)
    return turned
