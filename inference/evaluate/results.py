"""The report folder's records: ``results.jsonl`` (one JSON object per sample, appended as each finishes) and
``run.json`` (what was evaluated, so a resumed run cannot mix methods or datasets)."""

from __future__ import annotations

import json
import math
from pathlib import Path

from inference.evaluate.methods import EvaluationError

RESULTS = "results.jsonl"
RUN = "run.json"
# run.json keys that must match for a rerun to resume into the same folder
IDENTITY_KEYS = ("level", "method", "data", "split", "seed", "budget_s", "cd_points", "voxels", "scan")


def read_results(out_dir: str | Path) -> list[dict]:
    """Every complete record in ``results.jsonl`` (none when absent). A last line cut off by an interruption is
    dropped from the file; any other unreadable line is an EvaluationError naming it."""
    path = Path(out_dir) / RESULTS
    if not path.exists():
        return []
    text = path.read_text(encoding="utf-8")
    lines = text.split("\n")
    rows = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError:
            if number == len(lines):  # the last line had no newline: an interrupted write
                path.write_text("\n".join(lines[:-1]) + ("\n" if number > 1 else ""), encoding="utf-8")
                break
            raise EvaluationError(f"{path}: line {number} is not a JSON record; delete the line to resume") from None
    return rows


def append_result(out_dir: str | Path, row: dict) -> None:
    """Append one record (NaN and infinities written as null) and flush it to disk."""
    clean = {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in row.items()}
    with open(Path(out_dir) / RESULTS, "a", encoding="utf-8") as fh:
        fh.write(json.dumps(clean) + "\n")


def start_run(out_dir: str | Path, config: dict) -> dict:
    """Create ``out_dir`` and write ``run.json``; refuse a folder that holds another evaluation's results."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise EvaluationError(f"{out}: cannot create the report folder ({exc.strerror})") from None
    path = out / RUN
    if path.exists():
        old = json.loads(path.read_text(encoding="utf-8"))
        changed = [k for k in IDENTITY_KEYS if old.get(k) != config.get(k)]
        if changed and (out / RESULTS).exists():
            k = changed[0]
            raise EvaluationError(f"{out}: holds results of another evaluation ({k} was {old.get(k)!r}, now "
                                  f"{config.get(k)!r}); use a new report folder")
    path.write_text(json.dumps(config, indent=1) + "\n", encoding="utf-8")
    return config


def read_run(out_dir: str | Path) -> dict:
    path = Path(out_dir) / RUN
    if not path.exists():
        raise EvaluationError(f"{path}: no such file; run an evaluation into this folder first")
    return json.loads(path.read_text(encoding="utf-8"))
