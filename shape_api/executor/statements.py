"""The exact source text of each top-level statement, and a bounded memo keyed by it."""

from __future__ import annotations

import ast
import io
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")


def source_lines(source: str) -> list[str]:
    """Lines as Python's parser counts them (only \\n, \\r\\n and \\r end a line), endings kept."""
    return io.StringIO(source, newline="").readlines()


def statement_texts(tree: ast.Module, source: str) -> list[str]:
    """Source text of every statement in ``tree.body`` (col offsets are UTF-8 byte offsets)."""
    lines = [line.encode("utf-8") for line in source_lines(source)]
    texts = []
    for node in tree.body:
        first, last = node.lineno - 1, node.end_lineno - 1
        if first == last:
            chunk = lines[first][node.col_offset:node.end_col_offset]
        else:
            chunk = lines[first][node.col_offset:] + b"".join(lines[first + 1:last]) + lines[last][:node.end_col_offset]
        texts.append(chunk.decode("utf-8"))
    return texts


class TextMemo:
    """Results of a per-statement computation keyed by the statement's text (position-independent results only)."""

    def __init__(self, limit: int = 20000) -> None:
        self._limit = limit
        self._values: dict[str, object] = {}

    def get(self, text: str, compute: Callable[[], T]) -> T:
        try:
            return self._values[text]  # type: ignore[return-value]
        except KeyError:
            pass
        if len(self._values) >= self._limit:
            self._values.clear()
        value = self._values[text] = compute()
        return value
