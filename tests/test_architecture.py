"""The module graph (no import cycles in the four packages; the layers are lint-imports' job) and module sizes."""

from __future__ import annotations

from pathlib import Path

import grimp

PACKAGES = ("shape_api", "inference", "app", "viewer")


def _cycles(graph: grimp.ImportGraph) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    for root in sorted(graph.modules):
        if root in index:
            continue
        work = [(root, iter(sorted(graph.find_modules_directly_imported_by(root))))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in graph.modules:
                    continue
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.find_modules_directly_imported_by(child)))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def test_no_import_cycles():
    graph = grimp.build_graph(*PACKAGES)
    assert _cycles(graph) == []


def test_the_cycle_finder_finds_a_cycle():
    graph = grimp.ImportGraph()
    for name in ("p", "p.a", "p.b", "p.c"):
        graph.add_module(name)
    graph.add_import(importer="p.a", imported="p.b")
    graph.add_import(importer="p.b", imported="p.a")
    graph.add_import(importer="p.c", imported="p.a")
    assert _cycles(graph) == [["p.a", "p.b"]]


# A module past MAX_LINES is usually several ideas in one file. Each allowed file says why it is still one and
# where it may grow to; a file shrinking under the limit leaves the list (the test says so).
MAX_LINES = 500
OVERSIZE: dict[str, tuple[int, str]] = {
    "shape_api/transform/rules.py": (680, "one table of per-function transform rules, one entry per API function, with "
                                      "the round-profile sweep and revolve rewrites of the one-frame write-back"),
    "tests/test_spec_conformance.py": (1050, "one test per clause of the API specification, in its order"),
    "tests/test_studio_window.py": (820, "the studio window's end-to-end tests share one module-scoped window"),
}
ROOT = Path(__file__).resolve().parent.parent


def _python_files() -> list[Path]:
    folders = [*PACKAGES, "tests", "benchmarks", "scripts"]
    return sorted(p for folder in folders if (ROOT / folder).is_dir() for p in (ROOT / folder).rglob("*.py"))


def test_modules_stay_small():
    sizes = {p.relative_to(ROOT).as_posix(): len(p.read_text(encoding="utf-8").splitlines()) for p in _python_files()}
    assert sizes, "no Python files found"
    too_long = {name: n for name, n in sizes.items() if n > OVERSIZE.get(name, (MAX_LINES,))[0]}
    assert not too_long, f"modules over {MAX_LINES} lines (split them, or allow them with a reason): {too_long}"
    back_under = sorted(name for name in OVERSIZE if sizes.get(name, 0) <= MAX_LINES)
    assert not back_under, f"no longer oversize (or gone): drop them from OVERSIZE: {back_under}"
