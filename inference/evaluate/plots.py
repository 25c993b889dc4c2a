"""The report's PNG plots, drawn headless (matplotlib Agg): IoU and CD per group, the CD histogram, time per
sample and a gallery of the worst samples (input points beside points on the reconstruction)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from inference.evaluate.summary import Summary, worst

GALLERY_COLUMNS = 2  # samples per gallery row (each takes two panels)


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_groups(path: Path, groups: dict[str, Summary], what: str) -> Path:
    """Horizontal bars: mean IoU % and mean CD ×10⁻² per family/category/file."""
    plt = _pyplot()
    names = list(groups)
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 0.8 + 0.35 * len(names)), sharey=True)
    y = np.arange(len(names))
    left.barh(y, [100 * g.iou for g in groups.values()], color="#4c72b0")
    left.set_xlim(0, 100)
    left.set_xlabel("voxel IoU % (failures as 0)")
    right.barh(y, [100 * g.cd if g.cd is not None else 0.0 for g in groups.values()], color="#dd8452")
    right.set_xlabel("L2 Chamfer distance ×10⁻² (executed programs)")
    left.set_yticks(y, names)
    left.invert_yaxis()
    fig.suptitle(f"per {what}")
    return _save(plt, fig, path)


def plot_cd_histogram(path: Path, rows: list[dict]) -> Path:
    cds = np.array([r["cd"] for r in rows if r.get("ok") and r.get("cd") is not None and r["cd"] > 0])
    return _histogram(path, cds, "L2 Chamfer distance (shapes in [-1,1]³ by the ground truth's box)", "#dd8452",
                      log=True)


def plot_time(path: Path, rows: list[dict]) -> Path:
    seconds = np.array([r["seconds"] for r in rows if r.get("seconds") is not None])
    return _histogram(path, seconds, "seconds per sample (reconstruction + one execution)", "#55a868", log=False)


def _histogram(path: Path, values: np.ndarray, xlabel: str, color: str, log: bool) -> Path:
    """30 bins (log-spaced when ``log``), with the median and p95 marked."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    if len(values):
        bins = np.logspace(np.log10(values.min()) - 0.05, np.log10(values.max()) + 0.05, 30) if log else 30
        ax.hist(values, bins=bins, color=color)
        if log:
            ax.set_xscale("log")
        for value, label, style in ((np.median(values), "median", "--"), (np.percentile(values, 95), "p95", ":")):
            ax.axvline(value, color="k", linestyle=style, label=f"{label} {value:.3g}")
        ax.legend()
    ax.set_xlabel(xlabel)
    ax.set_ylabel("samples")
    return _save(plt, fig, path)


def _save(plt, fig, path: Path, dpi: int = 100) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def plot_gallery(path: Path, rows: list[dict], previews: Path, key: str, n: int = 8, by: str = "iou") -> Path:
    """The ``n`` worst samples by ``by`` (see :func:`worst`), each as two 3D scatter panels: input points |
    reconstruction."""
    from inference.evaluate.samples import file_name

    plt = _pyplot()
    chosen = worst(rows, n, by=by)
    nrows = max(1, -(-len(chosen) // GALLERY_COLUMNS))
    fig = plt.figure(figsize=(4.2 * 2 * GALLERY_COLUMNS, 3.6 * nrows))
    for i, row in enumerate(chosen):
        preview = previews / f"{file_name(row['id'])}.npz"
        clouds = dict(np.load(preview)) if preview.exists() else {"input": np.zeros((0, 3)),
                                                                   "reconstruction": np.zeros((0, 3))}
        both = np.concatenate([clouds["input"], clouds["reconstruction"]])
        low, high = (both.min(axis=0), both.max(axis=0)) if len(both) else (-np.ones(3), np.ones(3))
        centre, half = (low + high) / 2, max(float(np.max(high - low)) / 2, 1e-9)
        for j, (name, color) in enumerate((("input", "#4c72b0"), ("reconstruction", "#dd8452"))):
            ax = fig.add_subplot(nrows, 2 * GALLERY_COLUMNS, 2 * i + j + 1, projection="3d")
            pts = clouds[name]
            if len(pts):  # shapes are Y up: draw Y on the vertical axis
                ax.scatter(pts[:, 0], pts[:, 2], pts[:, 1], s=0.6, c=color, depthshade=False)
            else:
                ax.text2D(0.5, 0.5, "no reconstruction", ha="center", transform=ax.transAxes)
            for axis, k in ((ax.set_xlim, 0), (ax.set_ylim, 2), (ax.set_zlim, 1)):
                axis(centre[k] - half, centre[k] + half)
            ax.set_box_aspect((1, 1, 1))
            ax.set_axis_off()
            if j == 0:
                ax.set_title(f"{row['id']} ({row[key]})", fontsize=8)
            else:
                figure = (f"IoU {100 * (row.get('iou') or 0):.1f} %, F {100 * (row.get('fscore') or 0):.1f} %, "
                          f"CD {row['cd']:.2e}" if row.get("ok")
                          else "failed: " + (row.get("error") or "")[:60])
                ax.set_title(figure, fontsize=8)
    return _save(plt, fig, path, dpi=90)
