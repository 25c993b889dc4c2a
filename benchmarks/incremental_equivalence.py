"""Hunt for incremental != full results: synthesized programs under chains of random edits.

    python benchmarks/incremental_equivalence.py [--cases 200] [--chain 6] [--seed 0]

Each case draws one program (cycling over the 17 object categories and the part families), runs it, then
applies ``--chain`` random edits (single-number nudges and structural edits: delete, duplicate, move, swap,
rename, insert), running every edited script on an incremental ``Executor`` and on a full one and comparing
part names, vertices (allclose) and triangle sets. A mismatch is blamed on incremental execution only when
the full run and REPRODUCE_RUNS more full runs in a fresh worker all agree (some families are not
reproducible run to run: see docs/executor.md). Prints the counts per edit kind and every blamed mismatch.
"""

from __future__ import annotations

import argparse
import random
import time
from collections import Counter

import numpy as np

from inference.synthesis.codegen import IDENTITY, render_script
from inference.synthesis.pipeline import draft, generators
from shape_api.executor import Executor
from shape_api.executor.edits import STRUCTURAL_EDITS, single_number_edit, structural_edit

REPRODUCE_RUNS = 4


def difference(a, b) -> str | None:
    """Why two results differ, or None (triangles compared as sets: face order may vary)."""
    if a.ok != b.ok:
        return f"ok {a.ok} vs {b.ok} ({a.error} / {b.error})"
    if not a.ok and (a.error.kind, a.error.type, a.error.line) != (b.error.kind, b.error.type, b.error.line):
        return f"errors {a.error} / {b.error}"
    if list(a.parts) != list(b.parts):
        return f"part names {sorted(set(a.parts) ^ set(b.parts))}"
    for name, p in a.parts.items():
        q = b.parts[name]
        if p.vertices.shape != q.vertices.shape or not np.allclose(p.vertices, q.vertices, atol=1e-5):
            return f"part {name!r}: vertices"
        if {tuple(sorted(t)) for t in p.faces.tolist()} != {tuple(sorted(t)) for t in q.faces.tolist()}:
            return f"part {name!r}: triangles"
    return None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=200)
    parser.add_argument("--chain", type=int, default=6)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    names = [("object", c) for c in generators("object")] + [("part", f) for f in generators("part")]
    kinds = ("number", "number", *STRUCTURAL_EDITS)
    runs, modes, blamed, unreproducible = Counter(), Counter(), [], Counter()
    start = time.perf_counter()
    with Executor(timeout=30.0) as incremental, Executor(timeout=30.0, incremental=False) as full:
        for case in range(args.cases):
            kind, name = names[case % len(names)]
            seed = args.seed + case
            d = draft(kind, name, seed)
            source = render_script(d.parts, IDENTITY, d.object_name)
            incremental.run(source)
            rng = random.Random(seed)
            for _ in range(args.chain):
                edit = rng.choice(kinds)
                try:
                    edited = single_number_edit(source, rng) if edit == "number" else structural_edit(source, rng, edit)
                except ValueError:
                    continue
                got, want = incremental.run(edited), full.run(edited)
                runs[edit] += 1
                modes[got.mode] += 1
                why = difference(got, want)
                if why:
                    with Executor(timeout=30.0, incremental=False) as fresh:
                        reruns = [fresh.run(edited) for _ in range(REPRODUCE_RUNS)]
                    if any(difference(want, again) for again in reruns):
                        unreproducible[name] += 1
                    else:
                        blamed.append(f"{kind} {name} seed {seed} after a {edit} edit: {why}")
                if got.ok:
                    source = edited
    seconds = time.perf_counter() - start
    print(f"{args.cases} programs, {sum(runs.values())} edited runs in {seconds:.0f} s: "
          + ", ".join(f"{k} {v}" for k, v in sorted(runs.items())))
    print(f"modes: {dict(modes)}")
    print(f"mismatches blamed on incremental execution: {len(blamed)}")
    for line in blamed:
        print("  " + line)
    print(f"mismatches where full runs disagree among themselves too (not reproducible): {dict(unreproducible)}")


if __name__ == "__main__":
    main()
