"""The MeshCoder network: triplane shape tokens as an input-embedding prefix of a Llama-architecture decoder
(HF ``transformers``, built from the config or loaded from a local base folder, optionally with LoRA via
``peft``), a short text prompt after them, and the loss on the code tokens only; KV-cached decoding (``decoding.py``).
"""

from __future__ import annotations

import torch
from torch import nn
from transformers import LlamaConfig, LlamaForCausalLM

from inference.model.code_tokenizer import CodeTokenizer
from inference.model.config import Config
from inference.model.decoding import Decoded, TokenGrammar, decode_rows
from inference.model.shape_tokenizer import TriplaneTokenizer
from inference.model.steppers import make_stepper

IGNORE = -100


def llama_config(cfg: Config, tok: CodeTokenizer) -> LlamaConfig:
    lm = cfg.lm
    return LlamaConfig(vocab_size=tok.vocab_size, hidden_size=lm.hidden, intermediate_size=lm.intermediate,
                       num_hidden_layers=lm.layers, num_attention_heads=lm.heads, num_key_value_heads=lm.kv_heads,
                       max_position_embeddings=lm.max_positions, tie_word_embeddings=True,
                       bos_token_id=tok.bos_id, eos_token_id=tok.eos_id, pad_token_id=tok.pad_id)


def build_lm(cfg: Config, tok: CodeTokenizer, lm_config: dict | None = None, pretrained: bool = False) -> nn.Module:
    """The decoder: from ``lm_config`` (a saved HF config dict) or the config's sizes; with ``pretrained`` the
    weights of ``cfg.lm.base``; LoRA adapters on top when ``cfg.lm.lora`` is set."""
    if pretrained:
        from transformers import AutoModelForCausalLM

        lm = AutoModelForCausalLM.from_pretrained(cfg.lm.base, local_files_only=True, dtype=torch.float32)
    elif lm_config is not None:
        from transformers import AutoConfig, AutoModelForCausalLM

        saved = dict(lm_config)
        lm = AutoModelForCausalLM.from_config(AutoConfig.for_model(saved.pop("model_type"), **saved))
    else:
        lm = LlamaForCausalLM(llama_config(cfg, tok))
    if cfg.lm.lora is not None:
        from peft import LoraConfig, get_peft_model

        lora = cfg.lm.lora
        lm = get_peft_model(lm, LoraConfig(r=lora.r, lora_alpha=lora.alpha, lora_dropout=lora.dropout,
                                           target_modules=list(lora.targets), task_type="CAUSAL_LM"))
    return lm


class MeshCoder(nn.Module):
    def __init__(self, cfg: Config, tok: CodeTokenizer, lm: nn.Module) -> None:
        super().__init__()
        self.cfg = cfg
        self.lm = lm
        hidden = self.lm_config().hidden_size
        self.shape = TriplaneTokenizer(cfg.shape, hidden)
        self.eos_id, self.pad_id = tok.eos_id, tok.pad_id
        prompt = [tok.bos_id, *tok.encode(cfg.prompt)]
        self.register_buffer("prompt_ids", torch.tensor(prompt, dtype=torch.long), persistent=False)

    def lm_config(self) -> LlamaConfig:
        return self.lm.config

    @property
    def prefix_len(self) -> int:
        return self.cfg.shape.queries + len(self.prompt_ids)

    def embed(self, ids: torch.Tensor) -> torch.Tensor:
        return self.lm.get_input_embeddings()(ids)

    def prefix(self, points: torch.Tensor, normals: torch.Tensor | None) -> torch.Tensor:
        """(B, N, 3) -> (B, prefix_len, hidden): shape tokens, then the prompt's embeddings."""
        shape = self.shape(points, normals)
        prompt = self.embed(self.prompt_ids)[None].expand(shape.shape[0], -1, -1)
        return torch.cat([shape, prompt.to(shape.dtype)], dim=1)

    def forward(self, points: torch.Tensor, normals: torch.Tensor | None, codes: torch.Tensor,
                lengths: torch.Tensor) -> torch.Tensor:
        """Mean next-token loss over the code tokens (each row: its code then eos, right-padded)."""
        b, t = codes.shape
        prefix = self.prefix(points, normals)
        x = torch.cat([prefix, self.embed(codes)], dim=1)
        valid = torch.arange(t, device=codes.device)[None] < lengths[:, None]
        mask = torch.cat([valid.new_ones(b, prefix.shape[1]), valid], dim=1).long()
        labels = torch.cat([codes.new_full((b, prefix.shape[1]), IGNORE), codes.masked_fill(~valid, IGNORE)], 1)
        return self.lm(inputs_embeds=x, attention_mask=mask, labels=labels, use_cache=False).loss

    @torch.inference_mode()
    def decode(self, prefix: torch.Tensor, greedy: torch.Tensor, temperature: float, top_p: float,
               max_tokens: int, generator: torch.Generator | None = None, grammar: TokenGrammar | None = None,
               backend: str = "auto") -> list[Decoded]:
        """Decode each row after ``prefix`` (one row for all, or one per row), at most ``max_tokens`` tokens
        (and the context) each, KV-cached; rows where ``greedy`` is True take the arg-max, the others sample at
        ``temperature`` with nucleus ``top_p``; with ``grammar`` inside the program language
        (:mod:`inference.model.decoding`). ``backend``: see :func:`inference.model.steppers.make_stepper`."""
        limit = max(0, min(max_tokens, self.lm_config().max_position_embeddings - prefix.shape[1]))
        if limit == 0:
            return [Decoded([], False) for _ in range(greedy.shape[0])]
        stepper = make_stepper(self.lm, greedy.shape[0], prefix.shape[1] + limit, backend)
        return decode_rows(stepper, prefix, greedy, temperature, top_p, limit, self.eos_id, self.pad_id, generator,
                           grammar)
