"""inference.pointcloud: every format written as a real file, read back; malformed files; surface sampling."""

from __future__ import annotations

import struct

import numpy as np
import pytest
import trimesh

from inference.pointcloud import (
    PointCloud,
    PointCloudError,
    is_mesh_file,
    load_mesh,
    load_points,
    read_cloud,
    sample_surface,
    save_points,
)

RNG = np.random.default_rng(7)
POINTS = RNG.uniform(-1, 1, size=(50, 3)).astype(np.float32)
NORMALS = (RNG.normal(size=(50, 3)) / 3).astype(np.float32)
NORMALS /= np.linalg.norm(NORMALS, axis=1, keepdims=True)


def _check(cloud: PointCloud, normals: bool = True) -> None:
    np.testing.assert_allclose(cloud.points, POINTS, atol=1e-6)
    assert cloud.points.dtype == np.float32
    if normals:
        np.testing.assert_allclose(cloud.normals, NORMALS, atol=1e-6)
        assert cloud.normals.dtype == np.float32
    else:
        assert cloud.normals is None


# --------------------------------------------------------------------------------------------- PLY

def _ply_header(fmt: str, n: int, faces: int = 0) -> str:
    props = "".join(f"property float {p}\n" for p in ("x", "y", "z", "nx", "ny", "nz"))
    face = f"element face {faces}\nproperty list uchar int vertex_indices\n" if faces else ""
    return f"ply\nformat {fmt} 1.0\ncomment test\nelement vertex {n}\n{props}{face}end_header\n"


def test_ply_ascii_and_binary(tmp_path):
    table = np.hstack([POINTS, NORMALS])
    ascii_path = tmp_path / "a.ply"
    ascii_path.write_text(_ply_header("ascii", 50) + "\n".join(" ".join(f"{v:.9g}" for v in row) for row in table))
    _check(read_cloud(ascii_path))
    for fmt, order in (("binary_little_endian", "<f4"), ("binary_big_endian", ">f4")):
        path = tmp_path / f"{fmt}.ply"
        path.write_bytes(_ply_header(fmt, 50).encode() + table.astype(order).tobytes())
        _check(read_cloud(path))
        assert not is_mesh_file(path)


def test_ply_mesh_is_sampled(tmp_path):
    path = tmp_path / "mesh.ply"
    trimesh.creation.box(extents=[1, 2, 3]).export(path)
    assert is_mesh_file(path)
    cloud = load_points(path, n=500)
    assert cloud.points.shape == (500, 3) and cloud.normals.shape == (500, 3)
    np.testing.assert_allclose(np.abs(cloud.points).max(axis=0), [0.5, 1.0, 1.5], atol=0.05)


def test_ply_truncated_names_file(tmp_path):
    path = tmp_path / "short.ply"
    path.write_bytes(_ply_header("binary_little_endian", 50).encode() + b"\0" * 40)
    with pytest.raises(PointCloudError, match="short.ply"):
        read_cloud(path)
    garbage = tmp_path / "garbage.ply"
    garbage.write_bytes(b"solid nonsense\n")
    with pytest.raises(PointCloudError, match="garbage.ply.*not a PLY"):
        load_points(garbage)


def test_ply_without_y_names_the_missing_property(tmp_path):
    path = tmp_path / "no_y.ply"
    path.write_text("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float z\nend_header\n"
                    "0 0\n1 1\n")
    with pytest.raises(PointCloudError, match="no_y.ply: PLY vertex element has no 'y' property"):
        load_points(path)


# --------------------------------------------------------------------------------------------- PCD

def _pcd_header(data: str, fields="x y z normal_x normal_y normal_z", size=None, type_=None, count=None,
                width=50, points=50) -> bytes:
    n = len(fields.split())
    lines = ["# .PCD v0.7 - Point Cloud Data file format", "VERSION 0.7", f"FIELDS {fields}",
             f"SIZE {size or ' '.join(['4'] * n)}", f"TYPE {type_ or ' '.join(['F'] * n)}",
             f"COUNT {count or ' '.join(['1'] * n)}", f"WIDTH {width}", "HEIGHT 1", "VIEWPOINT 0 0 0 1 0 0 0",
             f"POINTS {points}", f"DATA {data}"]
    return ("\n".join(lines) + "\n").encode()


def test_pcd_ascii(tmp_path):
    path = tmp_path / "a.pcd"
    rows = "\n".join(" ".join(f"{v:.9g}" for v in row) for row in np.hstack([POINTS, NORMALS]))
    path.write_bytes(_pcd_header("ascii") + rows.encode() + b"\n")
    _check(read_cloud(path))


def test_pcd_binary_with_extra_fields(tmp_path):
    # x y z as float32, an rgb packed uint32, a 3-wide float field (COUNT 3), normals as float64.
    dtype = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<u4"), ("hist", "<f4", (3,)),
                      ("normal_x", "<f8"), ("normal_y", "<f8"), ("normal_z", "<f8")])
    records = np.zeros(50, dtype=dtype)
    for i, axis in enumerate("xyz"):
        records[axis] = POINTS[:, i]
        records[f"normal_{axis}"] = NORMALS[:, i]
    records["rgb"] = 0xFF8800
    records["hist"] = 1.5
    path = tmp_path / "b.pcd"
    path.write_bytes(_pcd_header("binary", fields="x y z rgb hist normal_x normal_y normal_z",
                                 size="4 4 4 4 4 8 8 8", type_="F F F U F F F F", count="1 1 1 1 3 1 1 1")
                     + records.tobytes())
    _check(read_cloud(path))


def _lzf_compress(data: bytes) -> bytes:
    """Greedy LZF encoder (literal runs plus back-references), enough to build test files."""
    out, literal, last, i = bytearray(), bytearray(), {}, 0

    def flush() -> None:
        for k in range(0, len(literal), 32):
            chunk = literal[k:k + 32]
            out.append(len(chunk) - 1)
            out.extend(chunk)
        literal.clear()

    while i < len(data):
        key = data[i:i + 3]
        ref = last.get(key)
        last[key] = i
        if ref is not None and len(key) == 3 and i - ref - 1 < 8192:
            length = 3
            while i + length < len(data) and length < 264 and data[ref + length] == data[i + length]:
                length += 1
            flush()
            offset, code = i - ref - 1, length - 2
            if code < 7:
                out.append((code << 5) | (offset >> 8))
            else:
                out += bytes([(7 << 5) | (offset >> 8), code - 7])
            out.append(offset & 0xFF)
            i += length
        else:
            literal.append(data[i])
            i += 1
    flush()
    return bytes(out)


def test_pcd_binary_compressed(tmp_path):
    columns = [POINTS[:, 0], POINTS[:, 1], np.zeros(50, np.float32), NORMALS[:, 0], NORMALS[:, 1], NORMALS[:, 2]]
    raw = b"".join(np.ascontiguousarray(c, dtype="<f4").tobytes() for c in columns)  # one column per field
    packed = _lzf_compress(raw)
    assert len(packed) < len(raw)  # the zero column really is stored as back-references
    path = tmp_path / "c.pcd"
    path.write_bytes(_pcd_header("binary_compressed") + struct.pack("<II", len(packed), len(raw)) + packed)
    cloud = read_cloud(path)
    np.testing.assert_allclose(cloud.points[:, :2], POINTS[:, :2])
    assert not cloud.points[:, 2].any()
    np.testing.assert_allclose(cloud.normals, NORMALS)


def test_pcd_drops_nan_points(tmp_path):
    points = POINTS.copy()
    points[[3, 9]] = np.nan
    path = tmp_path / "organized.pcd"
    path.write_bytes(_pcd_header("binary", fields="x y z", width=10, points=50).replace(b"HEIGHT 1", b"HEIGHT 5")
                     + points.astype("<f4").tobytes())
    cloud = read_cloud(path)
    assert len(cloud) == 48 and cloud.normals is None


@pytest.mark.parametrize(("body", "message"), [
    (_pcd_header("binary") + b"\0" * 100, r"holds 100 bytes, header needs 1200"),
    (_pcd_header("binary", fields="a b c"), r"lack x, y and z"),
    (_pcd_header("binary", type_="F F F F F Q"), r"'normal_z' has unsupported TYPE Q"),
    (_pcd_header("binary", size="4 4 4"), r"SIZE has 3 entries for 6 FIELDS"),
    (_pcd_header("lzma"), r"DATA must be ascii, binary or binary_compressed"),
    (b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n", r"ends before its DATA line"),
    (b"VERSION 0.7\nCOLOUR red\n", r"line 2: unknown PCD header entry 'COLOUR'"),
    (_pcd_header("ascii", fields="x y z", points=2) + b"1 2 3\n4 5\n", r"line 13: wrong column count"),
    (_pcd_header("ascii", fields="x y z", points=3) + b"1 2 3\n4 5 6\n", r"declares 3 points, data has 2"),
    (_pcd_header("binary_compressed") + struct.pack("<II", 4, 1200) + b"\x1f\x00", r"corrupt"),
])
def test_pcd_malformed(tmp_path, body, message):
    path = tmp_path / "bad.pcd"
    path.write_bytes(body)
    with pytest.raises(PointCloudError, match=r"bad\.pcd: .*" + message):
        read_cloud(path)


# ---------------------------------------------------------------------------------------- XYZ / TXT

def test_xyz_whitespace_and_comma(tmp_path):
    plain = tmp_path / "p.xyz"
    plain.write_text("# x y z\n\n" + "\n".join("  ".join(f"{v:.9g}" for v in row) for row in POINTS) + "\n")
    _check(read_cloud(plain), normals=False)
    comma = tmp_path / "p.txt"
    comma.write_text("\n".join(", ".join(f"{v:.9g}" for v in row) for row in np.hstack([POINTS, NORMALS])))
    _check(read_cloud(comma))


def test_xyz_errors_name_line(tmp_path):
    path = tmp_path / "bad.xyz"
    lines = [" ".join(f"{v:.4f}" for v in row) for row in POINTS[:10]]
    lines[6] += " 0.5"
    path.write_text("\n".join(lines))
    with pytest.raises(PointCloudError, match=r"bad\.xyz: line 7: wrong column count: expected 3 .* got 4"):
        read_cloud(path)
    path.write_text("1 2 3\n4 five 6\n")
    with pytest.raises(PointCloudError, match=r"line 2: 'five' is not a number"):
        read_cloud(path)
    path.write_text("1 2 3 4\n")
    with pytest.raises(PointCloudError, match=r"line 1: expected 3 or 6 columns"):
        read_cloud(path)
    path.write_text("# only a comment\n")
    with pytest.raises(PointCloudError, match="contains no points"):
        read_cloud(path)
    path.write_bytes(b"\xff\xfe\x00binary")
    with pytest.raises(PointCloudError, match="not a text file"):
        read_cloud(path)


# ---------------------------------------------------------------------------------------- NPY / NPZ

def test_npy_and_npz(tmp_path):
    np.save(tmp_path / "p3.npy", POINTS)
    _check(read_cloud(tmp_path / "p3.npy"), normals=False)
    np.save(tmp_path / "p6.npy", np.hstack([POINTS, NORMALS]).astype(np.float64))
    _check(read_cloud(tmp_path / "p6.npy"))
    np.savez(tmp_path / "p.npz", points=POINTS, normals=NORMALS)
    _check(read_cloud(tmp_path / "p.npz"))


def test_npy_npz_errors(tmp_path):
    np.save(tmp_path / "wide.npy", np.zeros((5, 4)))
    with pytest.raises(PointCloudError, match=r"wide\.npy: the array must have shape \(N,3\) or \(N,6\), got \(5, 4\)"):
        read_cloud(tmp_path / "wide.npy")
    np.savez(tmp_path / "nopoints.npz", xyz=POINTS)
    with pytest.raises(PointCloudError, match=r"nopoints\.npz: has no 'points' array \(arrays: xyz\)"):
        read_cloud(tmp_path / "nopoints.npz")
    np.savez(tmp_path / "mismatch.npz", points=POINTS, normals=NORMALS[:10])
    with pytest.raises(PointCloudError, match=r"'normals' has shape \(10, 3\)"):
        read_cloud(tmp_path / "mismatch.npz")
    (tmp_path / "junk.npy").write_bytes(b"not numpy")
    with pytest.raises(PointCloudError, match=r"junk\.npy: cannot be read"):
        read_cloud(tmp_path / "junk.npy")
    np.save(tmp_path / "nan.npy", np.full((4, 3), np.nan))
    with pytest.raises(PointCloudError, match="non-finite"):
        read_cloud(tmp_path / "nan.npy")


# ------------------------------------------------------------------------------------- mesh formats

@pytest.mark.parametrize("suffix", [".obj", ".stl", ".off", ".glb"])
def test_mesh_formats_sampled(tmp_path, suffix):
    box = trimesh.creation.box(extents=[0.4, 1.0, 0.2])
    box.apply_translation([1.0, 2.0, 3.0])
    path = tmp_path / f"box{suffix}"
    box.export(path)
    vertices, faces = load_mesh(path)
    assert vertices.dtype == np.float32 and faces.dtype == np.int32 and len(faces) == 12
    cloud = load_points(path, n=2000, seed=3)
    assert cloud.points.shape == (2000, 3)
    np.testing.assert_allclose(cloud.points.min(axis=0), [0.8, 1.5, 2.9], atol=0.02)
    np.testing.assert_allclose(cloud.points.max(axis=0), [1.2, 2.5, 3.1], atol=0.02)
    np.testing.assert_allclose(np.linalg.norm(cloud.normals, axis=1), 1.0, atol=1e-5)
    # Every sample lies on a face of the box: one coordinate sits on that face's plane.
    on_face = np.isclose(cloud.points, box.bounds[0], atol=1e-5) | np.isclose(cloud.points, box.bounds[1], atol=1e-5)
    assert on_face.any(axis=1).all()
    np.testing.assert_array_equal(load_points(path, n=2000, seed=3).points, cloud.points)


def test_glb_scene_transforms_applied(tmp_path):
    scene = trimesh.Scene()
    scene.add_geometry(trimesh.creation.box(extents=[1, 1, 1]), node_name="moved",
                       transform=trimesh.transformations.translation_matrix([5, 0, 0]))
    scene.export(tmp_path / "s.glb")
    vertices, _ = load_mesh(tmp_path / "s.glb")
    np.testing.assert_allclose(vertices.min(axis=0), [4.5, -0.5, -0.5], atol=1e-6)


def test_bad_paths(tmp_path):
    with pytest.raises(PointCloudError, match=r"missing\.ply: no such file"):
        load_points(tmp_path / "missing.ply")
    (tmp_path / "cloud.las").write_text("x")
    with pytest.raises(PointCloudError, match=r"cloud\.las: unknown suffix '\.las'"):
        load_points(tmp_path / "cloud.las")
    (tmp_path / "broken.obj").write_text("v 0 0 0\nv 1 0 0\n")
    with pytest.raises(PointCloudError, match=r"broken\.obj: contains no triangles"):
        load_points(tmp_path / "broken.obj")
    np.save(tmp_path / "p.npy", POINTS)
    with pytest.raises(PointCloudError, match="point cloud, not a mesh"):
        load_mesh(tmp_path / "p.npy")


def test_point_files_subsampled_to_n(tmp_path):
    np.savez(tmp_path / "p.npz", points=POINTS, normals=NORMALS)
    small = load_points(tmp_path / "p.npz", n=20, seed=1)
    assert len(small) == 20
    index = [np.flatnonzero((POINTS == p).all(axis=1))[0] for p in small.points]
    np.testing.assert_array_equal(small.normals, NORMALS[index])  # normals travel with their points
    assert len(set(index)) == 20
    assert len(load_points(tmp_path / "p.npz", n=1000)) == 50
    assert len(load_points(tmp_path / "p.npz", n=None)) == 50


# ------------------------------------------------------------------------------------------ sampling

def test_sample_surface_area_uniform():
    # Two triangles in z=0 (area 0.5) and z=1 (area 1.5): a quarter of the samples land on the first.
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [3, 0, 1], [0, 1, 1]], dtype=float)
    faces = np.array([[0, 1, 2], [3, 4, 5]])
    points, normals = sample_surface(vertices, faces, 40000, seed=0)
    first = points[:, 2] == 0
    assert abs(first.mean() - 0.25) < 0.01
    assert np.all(points[first, 0] + points[first, 1] <= 1 + 1e-6) and np.all(points[:, :2] >= -1e-7)
    np.testing.assert_allclose(np.abs(normals[:, 2]), 1.0)
    # Uniform inside a triangle: the half nearer the right angle (x + y < 1/sqrt2) holds half the area.
    assert abs(np.mean(points[first, 0] + points[first, 1] < np.sqrt(0.5)) - 0.5) < 0.02
    again, none = sample_surface(vertices, faces, 40000, seed=0, normals=False)
    np.testing.assert_array_equal(again, points)
    assert none is None


def test_sample_surface_bad_arguments():
    tri = np.eye(3)
    with pytest.raises(ValueError, match="argument 'n'"):
        sample_surface(tri, [[0, 1, 2]], 0)
    with pytest.raises(ValueError, match="argument 'faces' indexes vertices outside 0..2"):
        sample_surface(tri, [[0, 1, 3]], 10)
    with pytest.raises(ValueError, match="no area"):
        sample_surface(tri, [[0, 0, 1]], 10)


def test_save_points_round_trip(tmp_path):
    cloud = PointCloud(POINTS, NORMALS)
    for name in ("out.npz", "out.ply"):
        save_points(tmp_path / name, cloud)
        _check(read_cloud(tmp_path / name))
    with np.load(tmp_path / "out.npz") as data:
        assert sorted(data.files) == ["normals", "points"] and data["points"].dtype == np.float32
    save_points(tmp_path / "bare.npz", PointCloud(POINTS))
    _check(read_cloud(tmp_path / "bare.npz"), normals=False)
    with pytest.raises(ValueError, match=r"out\.xyz: suffix must be \.npz or \.ply"):
        save_points(tmp_path / "out.xyz", cloud)
