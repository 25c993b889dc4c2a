"""Re-parsing only the edited statement gives the same tree as parsing the whole script, or declines."""

from __future__ import annotations

import ast
import random

import pytest

from app.demo import DEMO_SCRIPT
from shape_api.executor.reparse import reparse
from tests.test_incremental import SYNTHETIC

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning", "ignore::SyntaxWarning")

UNICODE = "create_text(name='größe', text='Maß → 1.5', size=[0.2, 0.1])\nif True:\n    x = [1,\n  2]\nprint('é', x)\n"
SCRIPTS = [DEMO_SCRIPT.read_text(encoding="utf-8"), SYNTHETIC, SYNTHETIC.replace("\n", "\r\n"), UNICODE]
CHARS = "0123456789.-,()[]'\" =#:\\xq_\t"


def _dump(tree: ast.Module) -> str:
    return ast.dump(tree, include_attributes=True)


def _edit(script: str, rng: random.Random) -> str:
    """A random edit of one to three characters anywhere (newlines are never added or removed)."""
    at = rng.randrange(len(script))
    cut = rng.randint(0, 2)
    while "\n" in script[at:at + cut]:
        cut -= 1
    return script[:at] + "".join(rng.choice(CHARS) for _ in range(rng.randint(0, 2))) + script[at + cut:]


@pytest.mark.parametrize("script", SCRIPTS, ids=["demo", "synthetic", "crlf", "unicode-and-blocks"])
def test_random_edits_give_the_whole_parse_or_decline(script):
    old_tree = ast.parse(script)
    rng = random.Random(11)
    used = 0
    for _ in range(600):
        new = _edit(script, rng)
        found = reparse(script, old_tree, new, "<script>")
        try:
            whole = ast.parse(new)
        except SyntaxError:
            assert found is None  # an edit the whole script cannot parse never gets a tree
            continue
        if found is not None:
            used += 1
            assert _dump(found.tree) == _dump(whole)
            assert [i for i, (a, b) in enumerate(zip(found.tree.body, old_tree.body, strict=True))
                    if _dump(ast.Module([a], [])) != _dump(ast.Module([b], []))] in ([], [found.index])
    assert used > 60  # most edits inside a statement are taken


def test_a_number_edit_parses_one_statement():
    script = SYNTHETIC
    new = script.replace("scale=[0.2, 0.2, 1.0]", "scale=[0.25, 0.2, 1.0]")
    found = reparse(script, ast.parse(script), new, "<script>")
    assert found is not None and found.index == 3
    assert _dump(found.tree) == _dump(ast.parse(new))


@pytest.mark.parametrize("old, new", [
    ("a(1)\nb(2)\n", "a(1)\nb(2)\nc(3)\n"),  # a line more
    ("a(1); b(2)\nc(3)\n", "a(1); b(5)\nc(3)\n"),  # a line shared by two statements
    ("a(1)\n\nb(2)\n", "a(1)\nc(3)\nb(2)\n"),  # a statement where a blank line was
    ("a(1)\nb(2)\n", "a(1)\nb(2; c(3)\n"),  # the statement alone no longer parses
    ("a(1)\nb(2)\n", "a(1)\nb(2); c(3)\n"),  # two statements now
    ("global x\nx = 1\n", "global x\nx = 2\n"),  # module-level global: statements tied together
    ("a(1)\nb(2)\n", "a(1)\nglobal b\n"),
    ("from __future__ import annotations\na(1)\n", "from __future__ import annotations\na(2)\n"),
])
def test_declines_edits_that_are_not_inside_one_statement(old, new):
    assert reparse(old, ast.parse(old), new, "<script>") is None
