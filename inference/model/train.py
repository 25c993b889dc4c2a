"""The training loop: AdamW with linear warm-up and cosine decay, gradient clipping, bf16 autocast on GPU,
deterministic batches, checkpoints with optimizer and RNG state (``--resume`` continues exactly),
``metrics.jsonl``, validation by decoding + executing (``RUN/best/`` keeps the lowest CD), and DDP when
launched by ``torchrun`` / ``accelerate launch`` (WORLD_SIZE > 1): every rank runs the same command.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from inference.model import checkpoint as ckpt
from inference.model.code_tokenizer import CodeTokenizer
from inference.model.config import Config, load_config
from inference.model.data import HEADER, Batches, Samples, load_samples
from inference.model.errors import ConfigError, ModelError
from inference.model.folders import find_model
from inference.model.network import MeshCoder, build_lm
from inference.model.scoring import score_program


def lr_at(step: int, t) -> float:
    """Linear warm-up to ``t.lr``, cosine decay to ``t.lr * t.min_lr_ratio`` at ``t.steps``, then flat."""
    if step < t.warmup_steps:
        return t.lr * (step + 1) / t.warmup_steps
    progress = min(1.0, (step - t.warmup_steps) / max(1, t.steps - t.warmup_steps))
    return t.lr * (t.min_lr_ratio + (1 - t.min_lr_ratio) * 0.5 * (1 + math.cos(math.pi * progress)))


def _distributed() -> tuple[int, int, torch.device]:
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank, local = int(os.environ.get("RANK", "0")), int(os.environ.get("LOCAL_RANK", "0"))
    cuda = torch.cuda.is_available()
    device = torch.device(f"cuda:{local}" if cuda else "cpu")
    if world > 1 and not torch.distributed.is_initialized():
        if cuda:
            torch.cuda.set_device(device)
        torch.distributed.init_process_group("nccl" if cuda else "gloo")
    return rank, world, device


def _tokenizer(cfg: Config, train: Samples, init: Path | None) -> CodeTokenizer:
    if init is not None:
        return ckpt.read_meta(init)[2]
    if cfg.lm.base:
        return CodeTokenizer.from_pretrained(cfg.lm.base)
    return CodeTokenizer.train(train.codes, cfg.lm.vocab_size)


def validation_set(samples: Samples, n: int) -> Samples:
    """``n`` validation samples, round-robin over families/categories in id order (the same every pass)."""
    by_name: dict[str, list[int]] = {}
    for i in sorted(range(len(samples)), key=lambda i: samples.ids[i]):
        by_name.setdefault(samples.names[i], []).append(i)
    order = [group[k] for k in range(max(map(len, by_name.values()))) for group in by_name.values()
             if k < len(group)]
    return samples.subset(order[:n])


def generate_greedy(net: MeshCoder, tok: CodeTokenizer, points: np.ndarray, normals: np.ndarray | None,
                    max_tokens: int, chunk: int = 16) -> list[str]:
    """Greedy programs for (B, N, 3) clouds, ``chunk`` clouds per decoding batch."""
    device = next(net.parameters()).device
    out = []
    for start in range(0, len(points), chunk):
        p = torch.as_tensor(points[start:start + chunk], dtype=torch.float32, device=device)
        n = None if normals is None else torch.as_tensor(normals[start:start + chunk], dtype=torch.float32,
                                                         device=device)
        prefix = net.prefix(p, n)
        greedy = torch.ones(len(p), dtype=torch.bool, device=device)
        out += [HEADER + tok.decode(row.ids) for row in net.decode(prefix, greedy, 0.0, 1.0, max_tokens)]
    return out


def validate(net: MeshCoder, tok: CodeTokenizer, val: Samples, max_tokens: int, executor) -> dict:
    start = time.perf_counter()
    net.eval()
    codes = generate_greedy(net, tok, val.points.astype(np.float32), val.normals.astype(np.float32), max_tokens)
    net.train()
    scores = [score_program(executor, c, val.points[i].astype(np.float64)) for i, c in enumerate(codes)]
    ok = [s for s in scores if s.ok]
    return {"val_exec_rate": len(ok) / len(scores),
            "val_cd": float(np.mean([s.cd for s in ok])) if ok else None,
            "val_iou": float(np.mean([s.iou for s in scores])),
            "val_score": float(np.mean([s.cd for s in scores])),  # failures count as FAILED_CD
            "val_samples": len(scores), "val_seconds": round(time.perf_counter() - start, 2)}


def train(config: str | Path, data: Sequence[str | Path], out: str | Path, steps: int | None = None,
          resume: bool = False, init: str | Path | None = None, base: str | None = None,
          stop_after: int | None = None, progress: bool = True) -> Path:
    """Train (or ``resume``) the run in ``out``; ``stop_after`` ends this call at that step (tests, time
    slicing) while the schedule still spans ``train.steps``. Returns the run folder."""
    out = Path(out)
    rank, world, device = _distributed()
    if resume:
        cfg, lm_config, tok = ckpt.read_meta(find_model(out / "last"))
        state, saved = ckpt.load_checkpoint(out)
        if state.get("data", [str(d) for d in data]) != [str(d) for d in data]:
            raise ModelError(f"{out}: resume with the same --data as the run ({','.join(state['data'])}); "
                             "other data would change every later batch")
    else:
        if (out / "last").exists():
            raise ModelError(f"{out}: already holds a run (resume it with --resume, or choose another --out)")
        cfg, lm_config, saved = load_config(config), None, None
        state = {"step": 0, "best": None, "seconds": 0.0, "data": [str(d) for d in data]}
        if base:
            cfg.lm.base = base
    if steps is not None:
        cfg.train.steps = steps
    if cfg.lm.lora is not None and not cfg.lm.base:
        raise ConfigError(f"config {cfg.name!r}: 'lm.lora' fine-tunes a pretrained decoder; give --base PATH "
                          "(a local HF model folder) or remove 'lm.lora' to train from scratch")
    t = cfg.train
    train_samples = load_samples(data, cfg.kind, "train")
    val = validation_set(load_samples(data, cfg.kind, "val"), t.val_samples) if t.val_every else None
    init_folder = find_model(init) if init else None
    if not resume:
        tok = _tokenizer(cfg, train_samples, init_folder)
        if init_folder is not None:
            lm_config = ckpt.read_meta(init_folder)[1]
    torch.manual_seed(t.seed)
    net = MeshCoder(cfg, tok, build_lm(cfg, tok, lm_config, pretrained=bool(cfg.lm.base) and lm_config is None))
    source = out / "last" if resume else init_folder
    if source is not None:
        missing, unexpected = ckpt.load_weights(net, str(source / ckpt.WEIGHTS), strict=False)
        if missing or unexpected:
            raise ModelError(f"{source}: its weights do not fit config {cfg.name!r} (missing {missing[:3]}, "
                             f"unexpected {unexpected[:3]})")
    net.to(device).train()
    batches = Batches(train_samples, tok, t.batch_size, t.max_code_tokens, t.augment, t.seed, rank, world)
    params = [p for p in net.parameters() if p.requires_grad]
    groups = [{"params": [p for p in params if p.dim() >= 2], "weight_decay": t.weight_decay},
              {"params": [p for p in params if p.dim() < 2], "weight_decay": 0.0}]
    optimizer = torch.optim.AdamW(groups, lr=t.lr, betas=tuple(t.betas))
    if saved is not None:
        optimizer.load_state_dict(saved["optimizer"])
        ckpt.set_rng_state(saved["rng"])
    model = net
    if world > 1:
        model = torch.nn.parallel.DistributedDataParallel(net, device_ids=[device.index] if device.index is not None
                                                          else None)
    main = rank == 0
    if main:
        out.mkdir(parents=True, exist_ok=True)
        _log(out, {"event": "start", "step": state["step"], "config": cfg.name, "train_samples": len(batches),
                   "skipped_too_long": batches.skipped, "val_samples": len(val) if val else 0, "world": world,
                   "parameters": sum(p.numel() for p in net.parameters()),
                   "trainable": sum(p.numel() for p in params), "data": [str(d) for d in data]})
    executor = None
    step, end = state["step"], min(t.steps, stop_after) if stop_after else t.steps
    bar = tqdm(total=t.steps, initial=step, desc=cfg.name, unit="step", file=sys.stderr,
               disable=not (progress and main), dynamic_ncols=True)
    window = {"loss": 0.0, "n": 0, "tokens": 0, "start": time.perf_counter()}
    autocast = torch.autocast("cuda", dtype=torch.bfloat16) if device.type == "cuda" else torch.autocast(
        "cpu", enabled=False)
    try:
        while step < end:
            for group in optimizer.param_groups:
                group["lr"] = lr_at(step, t)
            batch = {k: v.to(device) for k, v in batches.batch(step).items()}
            with autocast:
                loss = model(batch["points"], batch["normals"], batch["codes"], batch["lengths"])
            loss.backward()
            grad_norm = torch.nn.utils.clip_grad_norm_(params, t.grad_clip)
            optimizer.step()
            optimizer.zero_grad(set_to_none=True)
            step += 1
            window["loss"] += float(loss.detach())
            window["n"] += 1
            window["tokens"] += int(batch["lengths"].sum()) + net.prefix_len * len(batch["lengths"])
            bar.update(1)
            if not main:
                continue
            if step % t.log_every == 0 or step == end:
                seconds = time.perf_counter() - window["start"]
                record = {"step": step, "loss": window["loss"] / window["n"], "lr": lr_at(step - 1, t),
                          "grad_norm": float(grad_norm), "samples_per_s": window["n"] * t.batch_size * world / seconds,
                          "tokens_per_s": window["tokens"] * world / seconds}
                state["seconds"] += seconds
                _log(out, record)
                bar.set_postfix(loss=f"{record['loss']:.3f}", sps=f"{record['samples_per_s']:.1f}")
                window = {"loss": 0.0, "n": 0, "tokens": 0, "start": time.perf_counter()}
            if val is not None and (step % t.val_every == 0 or step == t.steps):
                if executor is None:
                    from shape_api.executor import Executor

                    executor = Executor(timeout=10.0)
                record = {"step": step, **validate(net, tok, val, t.val_max_tokens, executor)}
                _log(out, record)
                if state["best"] is None or record["val_score"] < state["best"]["val_score"]:
                    state["best"] = record
                    ckpt.save_model_folder(out / "best", net, tok, {"score.json": json.dumps(record, indent=1)})
            if step % t.ckpt_every == 0 or step == end:
                ckpt.save_checkpoint(out, net, tok, optimizer, {**state, "step": step})
        if world > 1:
            # Ranks leave together: rank 0 validates and saves alone at the end, and a gloo group torn down
            # while a peer is still working can hang the rank that tore it down.
            torch.distributed.barrier()
    finally:
        bar.close()
        if executor is not None:
            executor.close()
        if world > 1:
            torch.distributed.destroy_process_group()
    return out


def _log(run: Path, record: dict) -> None:
    record = {"time": round(time.time(), 3), **record}
    with (run / "metrics.jsonl").open("a") as handle:
        handle.write(json.dumps(record) + "\n")
