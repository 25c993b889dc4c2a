"""Build the development set (objects the generator never made) into a data folder, with its manifest.

Runs in a separate environment holding the dev set's packages, so the project's venv stays as it is::

    python -m venv /work/data/devset-venv
    /work/data/devset-venv/bin/pip install 'build123d==0.14.0' 'pybullet==3.2.7' 'trimesh==5.2.5'
    PYTHONPATH=$PWD /work/data/devset-venv/bin/python benchmarks/devset/build.py --out /work/data/devset

It imports nothing of the project but ``inference.devset`` (stdlib only: the manifest and the split rule) and
``benchmarks`` helpers. Package meshes are copied byte for byte (their own frame and units), CAD models are
built and exported as STL (millimetres, Z up), the reference GLBs are read in place from ../shared, and a seeded
share of all of them gets a rotated and scaled copy. docs/devset.md describes the result.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from dataclasses import replace
from importlib.metadata import version
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from benchmarks._shared import reference_examples  # noqa: E402
from inference.devset import Entry, split_of, write_manifest  # noqa: E402

DEFAULT_OUT = Path("/work/data/devset")
PYBULLET_LICENCE = "zlib (pybullet_data as distributed with pybullet)"

# (name, file in pybullet_data, category, units, up axis in the file's frame, licence note / origin)
# Up axes follow the package's own URDF/SDF placement of the mesh (rpy 1.57 about X: the file is Y up).
PYBULLET_MESHES: list[tuple[str, str, str, str, str, str]] = [
    ("pb_tray", "tray/tray_textured.obj", "tray", "m (URDF scales it ×0.5)", "z", ""),
    ("pb_kiva_shelf_pod", "kiva_shelf/meshes/pod_lowres.stl", "shelf", "m", "y", ""),
    ("pb_mug", "objects/mug.obj", "mug", "m", "z", ""),
    ("pb_shape_sorter", "toys/shape_sorter.obj", "toy", "m", "z", ""),
    ("pb_concave_box", "toys/concave_box.obj", "tray", "m", "z", ""),
    ("pb_lego_brick", "lego/lego.obj", "toy", "0.1 m (URDF scales it ×0.1)", "y", ""),
    ("pb_bike_rack", "bicycle/files/bike_rack.stl", "bicycle part", "mm", "z",
     "CC BY-SA 3.0: Functional Bicycle, thingiverse thing 309158 (pybullet_data/bicycle/LICENSE.txt)"),
    ("pb_bike_handlebar", "bicycle/files/handlebar_scaled.stl", "bicycle part", "m", "-y",
     "CC BY-SA 3.0: Functional Bicycle, thingiverse thing 309158 (pybullet_data/bicycle/LICENSE.txt)"),
    ("pb_bike_frame", "bicycle/files/frame_scaled.stl", "bicycle part", "m", "y",
     "CC BY-SA 3.0: Functional Bicycle, thingiverse thing 309158 (pybullet_data/bicycle/LICENSE.txt)"),
    ("pb_bike_wheel", "bicycle/files/wheel_scaled.stl", "bicycle part", "m", "y",
     "CC BY-SA 3.0: Functional Bicycle, thingiverse thing 309158 (pybullet_data/bicycle/LICENSE.txt)"),
    ("pb_bike_pedals", "bicycle/files/all_pedal_parts.stl", "bicycle part", "mm", "z",
     "CC BY-SA 3.0: Functional Bicycle, thingiverse thing 309158 (pybullet_data/bicycle/LICENSE.txt)"),
    ("pb_diff_stand", "differential/diff_stand.stl", "machine part", "mm", "y",
     "origin otvinta.com (pybullet_data/differential/modelorigin.txt); licence not stated"),
    ("pb_diff_carrier", "differential/diff_carrier.stl", "machine part", "mm", "y",
     "origin otvinta.com (pybullet_data/differential/modelorigin.txt); licence not stated"),
    ("pb_diff_ring_gear", "differential/diff_ring.stl", "gear", "mm", "y",
     "origin otvinta.com (pybullet_data/differential/modelorigin.txt); licence not stated"),
    ("pb_diff_pinion", "differential/diff_pinion.stl", "gear", "mm", "y",
     "origin otvinta.com (pybullet_data/differential/modelorigin.txt); licence not stated"),
    ("pb_diff_arm", "differential/diff_arm.stl", "machine part", "mm", "y",
     "origin otvinta.com (pybullet_data/differential/modelorigin.txt); licence not stated"),
    ("pb_diff_carrier_cover", "differential/diff_carrier_cover.stl", "machine part", "mm", "y",
     "origin otvinta.com (pybullet_data/differential/modelorigin.txt); licence not stated"),
    ("pb_husky_top_plate", "husky/meshes/top_plate.stl", "robot body", "m", "z", "Clearpath Husky description"),
    ("pb_husky_user_rail", "husky/meshes/user_rail.stl", "rail", "m", "z", "Clearpath Husky description"),
    ("pb_husky_base", "husky/meshes/base_link.stl", "robot body", "m", "z", "Clearpath Husky description"),
    ("pb_husky_wheel", "husky/meshes/wheel.stl", "wheel", "m", "z", "Clearpath Husky description"),
    ("pb_racecar_chassis", "racecar/meshes/chassis.STL", "robot body", "m", "z", "MIT racecar description"),
    ("pb_traffic_cone", "racecar/meshes/cone.obj", "cone", "m", "z", "MIT racecar description"),
    ("pb_aluminium_channel", "quadruped/microtaur/channel.stl", "profile", "m", "-y", "Ghost Robotics Minitaur"),
    ("pb_wsg50_gripper", "gripper/meshes/WSG50_110.stl", "robot part", "m", "z", "Schunk WSG 50 gripper model"),
    ("pb_kuka_link1", "kuka_iiwa/meshes/link_1.stl", "robot-arm link", "m", "z", "KUKA LBR iiwa description"),
]

# The published examples: name, category.
REFERENCES = [("ref_bowl", "bowl", "bowl"), ("ref_lamp", "lamp", "lamp"), ("ref_table", "table", "table")]
EXAMPLES = Path("reference/meshcoder_examples")
AXES = {"x": (1, 0, 0), "-x": (-1, 0, 0), "y": (0, 1, 0), "-y": (0, -1, 0), "z": (0, 0, 1), "-z": (0, 0, -1)}


def package_entries(out: Path) -> list[Entry]:
    import pybullet_data

    data = Path(pybullet_data.getDataPath())
    entries = []
    for name, rel, category, units, up, origin in PYBULLET_MESHES:
        source = data / rel
        target = out / "package" / f"{name}{source.suffix.lower()}"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target)
        entries.append(Entry(name=name, source="package", package="pybullet", version=version("pybullet"),
                             licence=origin if origin.startswith("CC") else PYBULLET_LICENCE, category=category,
                             units=units, up=up, split=split_of(name), path=target.relative_to(out).as_posix(),
                             notes=f"pybullet_data/{rel}" + (f"; {origin}" if origin else "")))
    return entries


PART_SAMPLES = 40_000  # dense samples of a CAD model's labelled parts, spread by area


def write_parts(groups, target: Path, tolerance: float, seed: int) -> None:
    """The labelled parts of a CAD model as dense surface samples: ``points``, ``part`` and ``labels``."""
    import numpy as np
    import trimesh

    meshes, labels = [], []
    for label, pieces in groups:
        for piece in pieces:
            vertices, triangles = piece.tessellate(tolerance, 0.2)
            meshes.append(trimesh.Trimesh([tuple(v) for v in vertices], triangles, process=False))
            labels.append(label)
    areas = np.array([m.area for m in meshes])
    counts = np.maximum((PART_SAMPLES * areas / areas.sum()).astype(int), 16)
    points = [np.asarray(trimesh.sample.sample_surface(m, int(c), seed=seed + k)[0])
              for k, (m, c) in enumerate(zip(meshes, counts, strict=True))]
    np.savez_compressed(target, points=np.concatenate(points).astype(np.float32),
                        part=np.repeat(np.arange(len(meshes)), counts).astype(np.int32), labels=np.array(labels))


def cad_entries(out: Path, tolerance: float) -> list[Entry]:
    from build123d import export_stl

    from benchmarks.devset.cad_models import MODELS, fuse

    entries = []
    for k, (name, category, model, params) in enumerate(MODELS):
        target = out / "cad" / f"{name}.stl"
        target.parent.mkdir(parents=True, exist_ok=True)
        groups = model(**params)
        if not export_stl(fuse(groups), str(target), tolerance=tolerance, angular_tolerance=0.2):
            raise RuntimeError(f"{name}: build123d could not export {target}")
        parts = target.with_name(f"{name}.parts.npz")
        write_parts(groups, parts, tolerance, seed=k)
        entries.append(Entry(name=name, source="cad", package="build123d", version=version("build123d"),
                             licence="this project's (modelled in benchmarks/devset/cad_models.py)",
                             category=category, units="mm", up="z", split=split_of(name),
                             path=target.relative_to(out).as_posix(), parts=parts.relative_to(out).as_posix(),
                             notes=f"{model.__name__}({', '.join(f'{k}={v}' for k, v in params.items())})"))
    return entries


def reference_entries(shared: Path | None) -> list[Entry]:
    """The published examples under ``shared`` (the ../shared folder), read in place."""
    if shared is None:
        print("warning: ../shared/reference/meshcoder_examples not found; the reference GLBs are left out",
              file=sys.stderr)
        return []
    entries = []
    for name, stem, category in REFERENCES:
        glb = shared / EXAMPLES / f"{stem}.glb"
        if not glb.is_file():
            continue
        program = glb.with_suffix(".py")
        root = shared
        entries.append(Entry(name=name, source="reference", package="MeshCoder published example",
                             version="../shared", licence="as published with the MeshCoder paper (arXiv 2508.14879)",
                             category=category, units="normalized (the release's frame)", up="y",
                             split=split_of(name), path=glb.relative_to(root).as_posix(),
                             program=program.relative_to(root).as_posix() if program.is_file() else None,
                             notes="read in place, never copied"))
    return entries


def copies(entries: list[Entry], out: Path, shared: Path | None, share: float, seed: int) -> list[Entry]:
    """A rotated (uniformly at random) and scaled (log-uniform ×0.02..×50) copy of a seeded share of ``entries``."""
    import numpy as np
    import trimesh
    from scipy.spatial.transform import Rotation

    from inference.devset import mesh_path

    rng = np.random.default_rng(seed)
    made = []
    for entry in sorted(entries, key=lambda e: e.name):
        draw, rotation_seed, log_scale = rng.random(), int(rng.integers(2**31)), rng.uniform(np.log(0.02), np.log(50))
        if draw >= share:
            continue
        rotation = Rotation.random(random_state=rotation_seed).as_matrix()
        factor = float(np.exp(log_scale))
        mesh = trimesh.load(mesh_path(out, entry, shared), force="mesh")
        mesh.vertices = (np.asarray(mesh.vertices) @ rotation.T) * factor
        target = out / "copies" / f"{entry.name}_copy.stl"
        target.parent.mkdir(parents=True, exist_ok=True)
        mesh.export(target)
        up_vector = rotation @ np.array(AXES[entry.up], dtype=float)
        up = max(AXES, key=lambda k: float(np.dot(AXES[k], up_vector)))
        made.append(replace(entry, name=f"{entry.name}_copy", up=up,
                            units=f"{entry.units}, ×{factor:.4g}", path=target.relative_to(out).as_posix(),
                            copy_of=entry.name, rotation=np.round(rotation, 9).tolist(), scale=factor,
                            notes=f"rotated and scaled copy of {entry.name}; up is the axis nearest the "
                                  "original's up after the rotation"))
    return made


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"data folder (default {DEFAULT_OUT})")
    parser.add_argument("--seed", type=int, default=21, help="seed of the copies (default 21)")
    parser.add_argument("--copy-share", type=float, default=1 / 3,
                        help="share of the objects that get a rotated/scaled copy (default 1/3)")
    parser.add_argument("--tolerance", type=float, default=0.5, help="CAD tessellation tolerance, mm (default 0.5)")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    examples = reference_examples()
    shared = examples.parents[1] if examples is not None else None
    originals = package_entries(args.out) + cad_entries(args.out, args.tolerance) + reference_entries(shared)
    entries = originals + copies(originals, args.out, shared, args.copy_share, args.seed)
    path = write_manifest(args.out, entries)
    halves = {s: sum(e.split == s for e in entries) for s in ("val", "test")}
    print(f"{path}: {len(entries)} objects ({len(originals)} originals), val {halves['val']}, test {halves['test']}")


if __name__ == "__main__":
    main()
