"""Where the benchmarks find the read-only reference folder (../shared next to the repository) and the dev set."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CANDIDATES = (ROOT.parent / "shared", Path("/work/shared"))


def reference_examples() -> Path | None:
    """The reference programs' folder (``reference/meshcoder_examples``), None when absent."""
    for root in CANDIDATES:
        folder = root / "reference" / "meshcoder_examples"
        if folder.is_dir():
            return folder
    return None


def devset_and_shared(data: Path) -> tuple[list, Path | None]:
    """The dev set's manifest entries (exiting with the manifest's error when it cannot be read) and the shared
    folder its reference objects are read from (None when absent)."""
    from inference.devset import DevsetError, read_manifest

    examples = reference_examples()
    try:
        entries = read_manifest(data)
    except DevsetError as exc:
        sys.exit(str(exc))
    return entries, examples.parents[1] if examples is not None else None
