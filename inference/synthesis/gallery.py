"""Sample galleries: a PNG grid of shaded meshes per family or category, drawn with matplotlib (no display)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from shape_api.atomic import atomic_path

LIGHT = np.array([0.4, 0.8, 0.45])
MAX_FACES = 40000


def _shade(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    tri = vertices[faces]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    light = LIGHT / np.linalg.norm(LIGHT)
    value = 0.35 + 0.65 * np.abs(n @ light)
    colour = np.stack([0.55 * value, 0.68 * value, 0.9 * value, np.ones_like(value)], axis=1)
    return tri, colour


def draw_mesh(ax, vertices: np.ndarray, faces: np.ndarray, title: str = "", limit: float | None = None) -> None:
    """A shaded mesh on a 3D axis, Y up (drawn as matplotlib's Z), viewed from the front-right."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    v = np.asarray(vertices, dtype=np.float64)[:, [0, 2, 1]] * np.array([1.0, -1.0, 1.0])
    f = np.asarray(faces)
    if len(f) > MAX_FACES:
        f = f[np.random.default_rng(0).choice(len(f), MAX_FACES, replace=False)]
    tri, colour = _shade(v, f)
    ax.add_collection3d(Poly3DCollection(tri, facecolors=colour, edgecolors="none"))
    if limit is None:
        lo, hi = v.min(axis=0), v.max(axis=0)
        centre, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 1e-6)
    else:
        centre, half = np.zeros(3), limit
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre, strict=True):
        setter(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=20, azim=-60)
    ax.set_axis_off()
    ax.set_title(title, fontsize=8)


def render_grid(meshes: Sequence[tuple[str, np.ndarray, np.ndarray]], path: str | Path, title: str = "",
                columns: int = 4, cell: float = 2.4, limit: float | None = None) -> Path:
    """Write a PNG grid of ``(caption, vertices, faces)`` meshes to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not meshes:
        raise ValueError(f"render_grid(): no meshes to draw into {path}")
    rows = -(-len(meshes) // columns)
    fig = plt.figure(figsize=(columns * cell, rows * cell + 0.4))
    for k, (caption, v, f) in enumerate(meshes):
        draw_mesh(fig.add_subplot(rows, columns, k + 1, projection="3d"), v, f, caption, limit)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as temp:
        fig.savefig(temp, dpi=80, format=path.suffix.lstrip(".") or "png")
    plt.close(fig)
    return path


def sample_gallery(samples: Sequence, path: str | Path, title: str = "", columns: int = 4) -> Path:
    """A gallery of synthesised samples (``pipeline.Sample``), captioned by seed and part count."""
    meshes = [(f"seed {s.seed}, {len(s.part_names)} part{'s' * (len(s.part_names) > 1)}", s.vertices, s.faces)
              for s in samples]
    return render_grid(meshes, path, title, columns)


def write_galleries(out: str | Path, executor, n: int = 8, seed: int = 0,
                    categories: Sequence[str] | None = None) -> list[Path]:
    """One grid per part family (``parts_<family>.png``) and per object category (``objects_<category>.png``);
    with ``categories`` (keys) only those object categories."""
    from inference.synthesis.pipeline import executor_runner, generators, synthesize

    paths = []
    runner = executor_runner(executor)
    wanted = {"part": [] if categories is not None else list(generators("part")),
              "object": list(generators("object")) if categories is None else list(categories)}
    for kind in ("part", "object"):
        for name in wanted[kind]:
            samples = [s for s in synthesize(kind, [(name, seed + i) for i in range(n)], runner, n_points=256)
                       if not isinstance(s, Exception)]
            if samples:
                paths.append(sample_gallery(samples, Path(out) / f"{kind}s_{name}.png", f"{kind}s: {name}"))
    return paths
