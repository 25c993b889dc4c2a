"""The family prior's model card, written from its training record."""

from __future__ import annotations

import json
from pathlib import Path

from shape_api.atomic import atomic_path


def _accuracy_rows(figures: dict) -> list[str]:
    rows = ["| split | views | top-1 | top-2 |", "|---|---|---|---|"]
    for split, f in figures.items():
        if f.get("n"):
            rows.append(f"| {split} | {f['n']} | {100 * f['top1']:.1f} % | {100 * f['top2']:.1f} % |")
    families = sorted({k for f in figures.values() for k in f.get("per_family", {})})
    rows += ["", "Top-1 per family:", "", "| split | " + " | ".join(families) + " |",
             "|---|" + "---|" * len(families)]
    for split, f in figures.items():
        per = f.get("per_family", {})
        if per:
            rows.append(f"| {split} | " + " | ".join(f"{100 * per[k]:.0f}" if k in per else "" for k in families)
                        + " |")
    return rows


def write_card(path: str | Path, record: dict) -> Path:
    lines = [
        "# Family prior: model card",
        "",
        "A small MLP (numpy inference, `inference.reconstruct.family_prior.classifier`) from a part's rotation-,",
        "scale- and density-invariant shape descriptor (`features.py`) to the probability of each program family",
        "of `inference.registry.FAMILIES`. The part search (`fit/search.py`) proposes the likeliest families",
        "first and stops when the execution confirms them (docs/reconstruct.md, \"The family prior\").",
        "",
        f"- Parameters: {record['parameters']:,} (float32 in `family_prior.safetensors`).",
        f"- Data: `{record['data']}`, {record['samples']} synthesized parts, {record['views']} views, made by",
        *(f"  `{c}`" for c in record.get("data_commands", ["`meshcoder dataset parts --family all`"])),
        "  Trained on the 'train' split only; 'val' and 'test' are the dataset's held-out splits (by a hash of",
        "  the seed). The evaluation set (`/work/data/eval/parts`, seeds 0-39) is not in it.",
        f"- Training views per family: {json.dumps(record['train_counts'])}.",
        f"- Config: `{json.dumps(record['config'])}`.",
        f"- Command: `{record['command']}`",
        f"- Wall time: {record['wall_s']} s on the shared 2-core machine (descriptors included).",
        "",
        "## Figures (synthesized parts, one random-density view per held-out part)",
        "",
        *_accuracy_rows(record["figures"]),
        "",
        "## Limits",
        "",
        "Trained on whole synthesized parts only: parts cut from an object (faces missing where parts meet) and",
        "scans are farther from its data; the search therefore only orders and stops early on its word when",
        "the executed candidate is near the sampling floor, and asks every family otherwise.",
    ]
    if record.get("notes"):
        lines += ["", "## Notes", "", *(f"- {n}" for n in record["notes"])]
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path
