"""Code tokenizer: a byte-level BPE trained on the synthesized programs (digits split into single tokens), or a
pretrained base's own tokenizer; either way a ``tokenizers.Tokenizer`` saved as ``tokenizer.json``.

Byte-level pre-tokenisation and decoding make ``decode(encode(text)) == text`` for every string.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from tokenizers import Tokenizer, decoders, models, pre_tokenizers, trainers

from inference.model.errors import ModelError

SPECIAL = {"pad": "<pad>", "bos": "<bos>", "eos": "<eos>"}
FILE = "tokenizer.json"


class CodeTokenizer:
    """A ``tokenizers.Tokenizer`` plus the strings of its pad / bos / eos tokens."""

    def __init__(self, tokenizer: Tokenizer, special: dict[str, str] | None = None) -> None:
        self.tokenizer = tokenizer
        self.special = dict(special or SPECIAL)
        ids = {k: tokenizer.token_to_id(v) for k, v in self.special.items()}
        missing = [v for k, v in self.special.items() if ids[k] is None]
        if missing:
            raise ModelError(f"tokenizer has no token {missing[0]!r}")
        self.pad_id, self.bos_id, self.eos_id = ids["pad"], ids["bos"], ids["eos"]
        self._pieces: list[str] | None = None

    @property
    def vocab_size(self) -> int:
        return self.tokenizer.get_vocab_size()

    @classmethod
    def train(cls, texts: Iterable[str], vocab_size: int) -> CodeTokenizer:
        tok = Tokenizer(models.BPE())
        tok.pre_tokenizer = pre_tokenizers.Sequence([pre_tokenizers.Digits(individual_digits=True),
                                                     pre_tokenizers.ByteLevel(add_prefix_space=False)])
        tok.decoder = decoders.ByteLevel()
        trainer = trainers.BpeTrainer(vocab_size=vocab_size, special_tokens=list(SPECIAL.values()),
                                      initial_alphabet=pre_tokenizers.ByteLevel.alphabet(), show_progress=False)
        tok.train_from_iterator(texts, trainer=trainer)
        return cls(tok)

    @classmethod
    def from_pretrained(cls, folder: str | Path) -> CodeTokenizer:
        """The tokenizer of a local HF model folder; its eos doubles as pad when it has no pad token."""
        from transformers import AutoTokenizer

        hf = AutoTokenizer.from_pretrained(str(folder), local_files_only=True)
        if hf.eos_token is None:
            raise ModelError(f"{folder}: the base model's tokenizer has no eos token")
        special = {"pad": hf.pad_token or hf.eos_token, "bos": hf.bos_token or hf.eos_token, "eos": hf.eos_token}
        return cls(hf.backend_tokenizer, special)

    @classmethod
    def load(cls, folder: str | Path, special: dict[str, str] | None = None) -> CodeTokenizer:
        path = Path(folder) / FILE
        if not path.is_file():
            raise ModelError(f"{path}: no tokenizer file")
        return cls(Tokenizer.from_file(str(path)), special)

    def save(self, folder: str | Path) -> None:
        self.tokenizer.save(str(Path(folder) / FILE))

    def encode(self, text: str) -> list[int]:
        return self.tokenizer.encode(text, add_special_tokens=False).ids

    def encode_batch(self, texts: list[str]) -> list[list[int]]:
        return [e.ids for e in self.tokenizer.encode_batch(texts, add_special_tokens=False)]

    def decode(self, ids: Iterable[int]) -> str:
        return self.tokenizer.decode(list(ids), skip_special_tokens=True)

    def pieces(self) -> list[str]:
        """Each token's text on its own (special tokens: empty), decoded once per tokenizer."""
        if self._pieces is None:
            self._pieces = self.tokenizer.decode_batch([[i] for i in range(self.vocab_size)],
                                                       skip_special_tokens=True)
        return self._pieces
