"""The decoding loop: greedy / nucleus rows in one batch over a :mod:`stepper <inference.model.steppers>`, stopping
at the end-of-program token or the token limit, optionally kept inside the program language
(:mod:`inference.model.grammar`).

Constrained decoding takes, at every step, each row's choice (arg-max or sample) when the grammar accepts it,
else the next-best token the grammar accepts (greedy rows: by logit; sampled rows: drawn again from the
distribution without the rejected tokens). End-of-program is accepted only after a finished line. A row that
reaches the token limit, or finds no acceptable token, is cut back to its last finished line: every constrained
program is in the language; ``complete`` says whether it also ended on its own.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from inference.model.code_tokenizer import CodeTokenizer
from inference.model.grammar import LineState


@dataclass
class Decoded:
    ids: list[int]  # without eos
    complete: bool  # ended with eos (constrained: after a finished line)


class TokenGrammar:
    """The program grammar over a tokenizer's tokens (each token's text is decoded once)."""

    def __init__(self, tokenizer: CodeTokenizer) -> None:
        self.eos_id = tokenizer.eos_id
        self.pieces = tokenizer.pieces()

    def accept(self, state: LineState, token: int) -> LineState | None:
        """The state after ``token``, or None when the grammar rejects it there."""
        if token == self.eos_id:
            return state if state.at_line_start and state.lines else None
        piece = self.pieces[token]
        if not piece:
            return None
        new = state.copy()
        return new if new.feed(piece) else None


def nucleus(logits: torch.Tensor, temperature: float, top_p: float) -> torch.Tensor:
    """Probabilities at ``temperature`` restricted to the smallest top set reaching ``top_p`` (>= 1 token)."""
    probs = torch.softmax(logits / temperature, dim=-1)
    if top_p < 1.0:
        sorted_p, order = probs.sort(dim=-1, descending=True)
        keep = sorted_p.cumsum(-1) - sorted_p < top_p
        probs = torch.zeros_like(probs).scatter_(-1, order, sorted_p * keep)
    return probs


def _candidates(logits: torch.Tensor, greedy: bool, temperature: float, top_p: float, rejected: int,
                generator: torch.Generator | None):
    """Tokens to try after ``rejected``, best first: by logit (greedy), or drawn without replacement from
    the nucleus and then by logit (sampled)."""
    if not greedy:
        probs = nucleus(logits, temperature, top_p)
        probs[rejected] = 0
        count = int((probs > 0).sum())
        if count:
            yield from torch.multinomial(probs, count, replacement=False, generator=generator).tolist()
    yield from logits.argsort(descending=True).tolist()


def decode_rows(stepper, prefix: torch.Tensor, greedy: torch.Tensor, temperature: float, top_p: float,
                limit: int, eos_id: int, pad_id: int, generator: torch.Generator | None = None,
                grammar: TokenGrammar | None = None) -> list[Decoded]:
    """Decode ``len(greedy)`` rows after ``prefix`` (one row for all, or one per row), at most ``limit``
    tokens each; rows where ``greedy`` is True take the arg-max, the others sample at ``temperature`` with
    nucleus ``top_p``."""
    rows = greedy.shape[0]
    flags = greedy.tolist()
    sampling = temperature > 0 and not all(flags)
    logits = stepper.prefill(prefix).expand(rows, -1)
    ids: list[list[int]] = [[] for _ in range(rows)]
    complete, done = [False] * rows, [False] * rows
    states = [LineState() for _ in range(rows)] if grammar is not None else []
    finished_len = [0] * rows  # tokens up to the last finished line (grammar only)
    for step in range(limit):
        nxt = logits.argmax(-1)
        if sampling:
            drawn = torch.multinomial(nucleus(logits, temperature, top_p), 1, generator=generator).squeeze(-1)
            nxt = torch.where(greedy, nxt, drawn)
        for r, token in enumerate(nxt.tolist()):
            if done[r]:
                continue
            if grammar is not None:
                state = grammar.accept(states[r], token)
                if state is None:
                    token, state = next(((t, s) for t in _candidates(logits[r], flags[r] or not sampling,
                                                                       temperature, top_p, token, generator)
                                          if (s := grammar.accept(states[r], t)) is not None), (None, None))
                if state is None:  # nothing fits here: keep the finished lines
                    ids[r], done[r] = ids[r][:finished_len[r]], True
                    continue
                states[r] = state
                if state.at_line_start and token != eos_id:
                    finished_len[r] = len(ids[r]) + 1
            if token == eos_id:
                complete[r] = done[r] = True
            else:
                ids[r].append(token)
        if all(done) or step == limit - 1:
            break
        feed = [pad_id if done[r] else ids[r][-1] for r in range(rows)]
        logits = stepper.step(torch.tensor(feed, dtype=torch.long, device=prefix.device))
    if grammar is not None:
        ids = [row if complete[r] else row[:finished_len[r]] for r, row in enumerate(ids)]
    return [Decoded(row, complete[r]) for r, row in enumerate(ids)]
