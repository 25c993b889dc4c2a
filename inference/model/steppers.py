"""One decoding step of the language model for a batch of rows: feed one token per row, get the next-token
logits; the KV cache stays inside the stepper.

- :class:`LayerStepper` computes a plain HF Llama's layers itself from its weights (fused q/k/v and gate/up
  matrices, a preallocated cache, a precomputed rotary table): the HF forward's arithmetic in about half the
  operations, without its per-call work (mask building, cache objects, output records).
- :class:`HFStepper` calls the HF model's forward with its cache: any causal LM (LoRA-wrapped, other
  architectures), and the reference the fast one is tested against.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


def _plain_llama(lm: nn.Module) -> bool:
    """An HF ``LlamaForCausalLM`` whose projections are plain ``nn.Linear`` (no LoRA wrapper) with SiLU MLPs."""
    from transformers import LlamaForCausalLM

    if not isinstance(lm, LlamaForCausalLM) or lm.config.hidden_act != "silu":
        return False
    layer = lm.model.layers[0]
    linears = [layer.self_attn.q_proj, layer.self_attn.k_proj, layer.self_attn.v_proj, layer.self_attn.o_proj,
               layer.mlp.gate_proj, layer.mlp.up_proj, layer.mlp.down_proj]
    return all(type(m) is nn.Linear for m in linears)


class _Layer:
    """One decoder layer's weights, fused: q/k/v as one matrix, gate/up as one."""

    def __init__(self, layer: nn.Module) -> None:
        attn, mlp = layer.self_attn, layer.mlp
        self.norm1, self.norm2 = layer.input_layernorm.weight, layer.post_attention_layernorm.weight
        self.eps = layer.input_layernorm.variance_epsilon
        self.qkv = torch.cat([attn.q_proj.weight, attn.k_proj.weight, attn.v_proj.weight])
        biases = [attn.q_proj.bias, attn.k_proj.bias, attn.v_proj.bias]
        self.qkv_bias = None if biases[0] is None else torch.cat(biases)
        self.o, self.o_bias = attn.o_proj.weight, attn.o_proj.bias
        self.gate_up = torch.cat([mlp.gate_proj.weight, mlp.up_proj.weight])
        self.down = mlp.down_proj.weight


class LayerStepper:
    """A plain HF Llama run layer by layer with fused weights, a preallocated KV cache and a precomputed
    rotary table (the rotation also covers the value heads, as the identity, so one write stores k and v)."""

    def __init__(self, lm: nn.Module, rows: int, capacity: int) -> None:
        cfg = lm.config
        self.heads, self.kv = cfg.num_attention_heads, cfg.num_key_value_heads
        self.head_dim = getattr(cfg, "head_dim", None) or cfg.hidden_size // cfg.num_attention_heads
        self.layers = [_Layer(layer) for layer in lm.model.layers]
        self.norm, self.eps = lm.model.norm.weight, lm.model.norm.variance_epsilon
        self.embed, self.head = lm.model.embed_tokens.weight, lm.lm_head.weight
        w = self.head
        self.cache = [torch.zeros(rows, 2 * self.kv, capacity, self.head_dim, dtype=w.dtype, device=w.device)
                      for _ in self.layers]
        cos, sin = lm.model.rotary_emb(w[:1, None], torch.arange(cfg.max_position_embeddings, device=w.device)[None])
        half = self.head_dim // 2
        sin = torch.cat([-sin[..., :half], sin[..., half:]], -1)  # rotate_half(x) * sin == roll(x) * this
        rotated, identity = self.heads + self.kv, self.kv  # q and k heads rotate; v heads pass through
        self.cos = torch.cat([cos[0, :, None].expand(-1, rotated, -1),
                              torch.ones_like(cos[0, :, None]).expand(-1, identity, -1)], 1)
        self.sin = torch.cat([sin[0, :, None].expand(-1, rotated, -1),
                              torch.zeros_like(sin[0, :, None]).expand(-1, identity, -1)], 1)
        self.start = 0

    def _run(self, x: torch.Tensor) -> torch.Tensor:
        """(B, T, hidden) at positions start..start+T-1 -> (B, vocab) logits after the last."""
        b, t, hidden = x.shape
        start, end = self.start, self.start + t
        cos, sin = self.cos[start:end].transpose(0, 1), self.sin[start:end].transpose(0, 1)  # (heads, T, dim)
        h, kv, d = self.heads, self.kv, self.head_dim
        x = x.reshape(b * t, hidden)
        for layer, cache in zip(self.layers, self.cache, strict=True):
            y = F.rms_norm(x, (hidden,), layer.norm1, layer.eps)
            qkv = F.linear(y, layer.qkv, layer.qkv_bias).view(b, t, h + 2 * kv, d).transpose(1, 2)
            qkv = qkv * cos + qkv.roll(d // 2, -1) * sin
            cache[:, :, start:end] = qkv[:, h:]
            keys, values = (qkv[:, h:h + kv], qkv[:, h + kv:]) if start == 0 else \
                (cache[:, :kv, :end], cache[:, kv:, :end])
            att = F.scaled_dot_product_attention(qkv[:, :h], keys, values, is_causal=t > 1, enable_gqa=kv != h)
            att = att.transpose(1, 2).reshape(b * t, h * d)
            x = x + F.linear(att, layer.o, layer.o_bias)
            gate, up = F.linear(F.rms_norm(x, (hidden,), layer.norm2, layer.eps), layer.gate_up).chunk(2, -1)
            x = x + F.linear(F.silu(gate) * up, layer.down)
        self.start = end
        last = x.view(b, t, hidden)[:, -1]
        return F.linear(F.rms_norm(last, (hidden,), self.norm, self.eps), self.head).float()

    def prefill(self, prefix: torch.Tensor) -> torch.Tensor:
        """(B, P, hidden) embeddings (B: 1 for all rows, or one per row) -> (B, vocab) logits after them."""
        self.start = 0
        return self._run(prefix)

    def step(self, tokens: torch.Tensor) -> torch.Tensor:
        """(rows,) tokens at the next position -> (rows, vocab)."""
        return self._run(F.embedding(tokens, self.embed)[:, None])


class HFStepper:
    def __init__(self, lm: nn.Module, rows: int, capacity: int) -> None:
        self.lm, self.rows, self.cache = lm, rows, None

    def prefill(self, prefix: torch.Tensor) -> torch.Tensor:
        out = self.lm(inputs_embeds=prefix.expand(self.rows, -1, -1), use_cache=True, logits_to_keep=1)
        self.cache = out.cache
        return out.logits[:, -1].float()

    def step(self, tokens: torch.Tensor) -> torch.Tensor:
        out = self.lm(input_ids=tokens[:, None], cache=self.cache, use_cache=True)
        self.cache = out.cache
        return out.logits[:, -1].float()


BACKENDS = ("auto", "layers", "hf")


def make_stepper(lm: nn.Module, rows: int, capacity: int, backend: str = "auto") -> LayerStepper | HFStepper:
    """``backend``: "layers" (:class:`LayerStepper`), "hf" (:class:`HFStepper`) or "auto" (layers when it fits)."""
    if backend not in BACKENDS:
        raise ValueError(f"decoding backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    plain = _plain_llama(lm)
    if backend == "layers" and not plain:
        raise ValueError("the 'layers' decoding backend runs plain Llama decoders only (no LoRA, other models: 'hf')")
    if plain and backend != "hf":
        return LayerStepper(lm, rows, capacity)
    return HFStepper(lm, rows, capacity)
