"""Dataset statistics: a markdown report with matplotlib plots (samples per family/category, parts per object,
part labels and numeric literals per family/category, code length in characters and tokens, bounding boxes).

Tokens are counted with Python's own ``tokenize`` module (every token except layout-only NEWLINE / NL /
INDENT / DEDENT / ENDMARKER): no BPE vocabulary ships offline with the project's packages, and a code tokenizer
gives a stable, reproducible length measure. Numbers count as one token each, as do names and operators.
"""

from __future__ import annotations

import io
import tokenize
from collections import Counter
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

from inference.synthesis.dataset import DatasetError, shard_ids
from shape_api.atomic import atomic_path, write_text
from shape_api.program import name_stem, program_stats

LAYOUT = {tokenize.NEWLINE, tokenize.NL, tokenize.INDENT, tokenize.DEDENT, tokenize.ENDMARKER}


def count_tokens(code: str) -> int:
    """Python tokens in ``code``, layout tokens excluded (see the module docstring)."""
    try:
        return sum(1 for t in tokenize.generate_tokens(io.StringIO(code).readline) if t.type not in LAYOUT)
    except (tokenize.TokenError, SyntaxError, IndentationError) as exc:
        raise ValueError(f"count_tokens(): code does not tokenize: {exc}") from None


def collect(folder: str | Path) -> dict:
    """Per-sample figures of every shard in ``folder``: name, kind, parts, part labels, numeric literals, chars,
    tokens, bbox extent/centre."""
    folder = Path(folder)
    paths = sorted(folder.glob("*.parquet"))
    if not paths:
        raise DatasetError(f"{folder}: no dataset shards (*.parquet) found")
    rows: dict[str, list] = {k: [] for k in ("kind", "name", "split", "parts", "labels", "literals", "chars",
                                             "tokens")}
    extents, centres = [], []
    for path in paths:
        shard_ids(path)
        names = pq.read_schema(path).names
        name_col = "family" if "family" in names else "category"
        table = pq.read_table(path, columns=["kind", name_col, "split", "code", "part_names", "points"])
        codes = table.column("code").to_pylist()
        rows["kind"] += table.column("kind").to_pylist()
        rows["name"] += table.column(name_col).to_pylist()
        rows["split"] += table.column("split").to_pylist()
        part_names = table.column("part_names").to_pylist()
        rows["parts"] += [len(p) for p in part_names]
        rows["labels"] += [tuple(sorted({name_stem(n) for n in p})) for p in part_names]
        rows["literals"] += [program_stats(c).literals for c in codes]
        rows["chars"] += [len(c) for c in codes]
        rows["tokens"] += [count_tokens(c) for c in codes]
        for chunk in table.column("points").chunks:
            flat = chunk.flatten().flatten().to_numpy(zero_copy_only=False).reshape(-1, 3)
            starts = (chunk.offsets.to_numpy()[:-1]).astype(np.int64)
            lo, hi = np.minimum.reduceat(flat, starts), np.maximum.reduceat(flat, starts)
            extents.append(hi - lo)
            centres.append((hi + lo) / 2)
    out = {k: np.array(v) for k, v in rows.items() if k != "labels"}
    out["labels"] = np.empty(len(rows["labels"]), dtype=object)  # one tuple per sample (a 1-D object array)
    for i, labels in enumerate(rows["labels"]):
        out["labels"][i] = labels
    out["extent"] = np.concatenate(extents)
    out["centre"] = np.concatenate(centres)
    return out


def _plots(data: dict, out: Path) -> list[tuple[str, str]]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figures = []

    def save(fig, name: str, caption: str) -> None:
        fig.tight_layout()
        with atomic_path(out / name) as temp:
            fig.savefig(temp, dpi=90, format="png")
        plt.close(fig)
        figures.append((caption, name))

    counts = Counter(zip(data["kind"], data["name"], strict=True))
    labels = [f"{n}" for _, n in sorted(counts)]
    fig, ax = plt.subplots(figsize=(max(5, 0.45 * len(labels) + 2), 3.5))
    ax.bar(range(len(labels)), [counts[k] for k in sorted(counts)], color="#5b7fbf")
    ax.set_xticks(range(len(labels)), labels, rotation=60, ha="right", fontsize=8)
    ax.set_ylabel("samples")
    save(fig, "samples_per_name.png", "Samples per family / category")
    objects = data["kind"] == "object"
    if objects.any():
        fig, ax = plt.subplots(figsize=(5, 3.2))
        parts = data["parts"][objects]
        ax.hist(parts, bins=np.arange(parts.min(), parts.max() + 2) - 0.5, color="#5b7fbf")
        ax.set_xlabel("parts per object")
        ax.set_ylabel("objects")
        save(fig, "parts_per_object.png", "Parts per object")
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.2))
    for ax, key, label in ((axes[0], "chars", "code length (characters)"), (axes[1], "tokens", "code length (tokens)")):
        for kind in sorted(set(data["kind"])):
            ax.hist(data[key][data["kind"] == kind], bins=30, alpha=0.7, label=f"{kind}s")
        ax.set_xlabel(label)
        ax.legend()
    save(fig, "code_length.png", "Code length in characters and in Python tokens")
    fig, ax = plt.subplots(figsize=(5, 3.2))
    for axis, name in enumerate("xyz"):
        ax.hist(data["extent"][:, axis], bins=30, alpha=0.6, label=f"{name} extent")
    ax.set_xlabel("bounding-box extent")
    ax.legend()
    save(fig, "bbox_extent.png", "Bounding-box extents per axis (point clouds)")
    return figures


def _labels(per_sample: np.ndarray, shown: int = 12) -> str:
    """The distinct part labels of some samples, most frequent first (at most ``shown``, then a count)."""
    counts = Counter(label for labels in per_sample for label in labels)
    names = [name for name, _ in counts.most_common()]
    more = f" (+{len(names) - shown})" if len(names) > shown else ""
    return f"{len(names)}: " + ", ".join(names[:shown]) + more


def _summary(values: np.ndarray) -> str:
    return f"{values.min():.3g} / {np.median(values):.3g} / {values.mean():.3g} / {values.max():.3g}"


def write_report(folder: str | Path, out: str | Path | None = None) -> Path:
    """Write ``report.md`` and its PNG plots into ``out`` (default ``folder/stats``); returns the report path."""
    folder = Path(folder)
    out = Path(out) if out is not None else folder / "stats"
    out.mkdir(parents=True, exist_ok=True)
    data = collect(folder)
    figures = _plots(data, out)
    lines = [f"# Dataset report: {folder.name}", "", f"{len(data['name'])} samples.", "",
             "| kind | family / category | samples | train | val | test | parts (mean) | literals (mean) | "
             "tokens (median) | part labels |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for kind, name in sorted(set(zip(data["kind"], data["name"], strict=True))):
        sel = (data["kind"] == kind) & (data["name"] == name)
        splits = Counter(data["split"][sel])
        lines.append(f"| {kind} | {name} | {sel.sum()} | {splits['train']} | {splits['val']} | {splits['test']} | "
                     f"{data['parts'][sel].mean():.1f} | {data['literals'][sel].mean():.1f} | "
                     f"{np.median(data['tokens'][sel]):.0f} | {_labels(data['labels'][sel])} |")
    longest = data["extent"].max(axis=1)
    lines += ["", "min / median / mean / max:", "",
              f"- code length, characters: {_summary(data['chars'])}",
              f"- code length, tokens (Python `tokenize`, layout tokens excluded): {_summary(data['tokens'])}",
              f"- longest bounding-box side: {_summary(longest)}",
              f"- largest |bounding-box centre| coordinate: {_summary(np.abs(data['centre']).max(axis=1))}", ""]
    for caption, name in figures:
        lines += [f"![{caption}]({name})", ""]
    report = out / "report.md"
    write_text(report, "\n".join(lines))
    return report
