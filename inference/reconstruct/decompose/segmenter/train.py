"""Train the segmenter on object datasets in a bounded, resumable CPU run, then tune and score it held out.

    python -m inference.reconstruct.decompose.segmenter.train --data DIR [DIR ...] --out RUN_DIR
        [--weights OUT.safetensors] [--minutes 40] [--steps N] [--batch 16] [--points 1024] [--width 64]
        [--lr 3e-3] [--seed 0] [--any-rotation 0.25] [--partial 0.3]

The run stops at ``--steps`` or after ``--minutes`` of training, whichever comes first; the learning rate
follows a cosine over that budget. ``RUN_DIR/checkpoint.pt`` is written every ``--checkpoint-minutes`` and at
the end; rerunning the same command resumes from it. At the end the clustering is chosen on the val
split, the test split is scored, and the weights (with the figures in their metadata) and ``metrics.json`` are
written.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from inference.reconstruct.decompose.segmenter.data import Objects, load_objects, part_centres
from inference.reconstruct.decompose.segmenter.evaluate import evaluate, tune_clustering
from inference.reconstruct.decompose.segmenter.frame import augment
from inference.reconstruct.decompose.segmenter.instances import ClusterParams
from inference.reconstruct.decompose.segmenter.network import NetConfig, SegNet
from inference.reconstruct.decompose.segmenter.segmenter import Segmenter
from inference.reconstruct.decompose.segmenter.views import partial_view

OFFSET_WEIGHT = 5.0
CATEGORY_WEIGHT = 0.5
NO_NORMALS = 0.1  # share of training clouds shown without normals (predict accepts normals=None)
WARMUP = 30


@dataclass
class Batch:
    points: torch.Tensor
    normals: torch.Tensor
    labels: torch.Tensor
    offsets: torch.Tensor
    categories: torch.Tensor


class Encoded:
    """Objects with labels and categories as vocabulary indices (-1 for a label outside the vocabulary)."""

    def __init__(self, objects: Objects, labels: Sequence[str], categories: Sequence[str]) -> None:
        lab = {name: i for i, name in enumerate(labels)}
        cat = {name: i for i, name in enumerate(categories)}
        self.objects = objects
        self.point_labels = [np.asarray([lab.get(x, -1) for x in names])[ids]
                             for names, ids in zip(objects.part_labels, objects.part_ids, strict=True)]
        self.categories = np.asarray([cat.get(c, -1) for c in objects.categories])
        self.centres = [part_centres(p, ids, len(names)) for p, ids, names in
                        zip(objects.points, objects.part_ids, objects.part_labels, strict=True)]


def make_batch(data: Encoded, rng: np.random.Generator, size: int, n_points: int, any_rotation: float = 0.25,
               partial: float = 0.3) -> Batch:
    """``size`` random objects, each a random subset of n (one n per batch, n_points/2..n_points) points,
    a share ``partial`` seen from one to three viewpoints only (as a scan), turned about the up axis (a share
    ``any_rotation`` by a uniform rotation of SO(3) instead), stretched and jittered."""
    n = int(rng.integers(n_points // 2, n_points + 1))
    obj = data.objects
    cols: list[list[np.ndarray]] = [[], [], [], []]
    which = rng.choice(len(obj), size, replace=len(obj) < size)
    for k in which:
        pool = np.arange(len(obj.points[k]))
        if rng.random() < partial:
            pool = partial_view(obj.points[k], rng, int(rng.integers(1, 4)))
        sel = rng.choice(pool, n, replace=len(pool) < n)
        pts, nrm, cts = augment(obj.points[k][sel], obj.normals[k][sel], data.centres[k], rng,
                                any_rotation=rng.random() < any_rotation)
        if rng.random() < NO_NORMALS:
            nrm = np.zeros_like(nrm)
        ids = obj.part_ids[k][sel]
        for col, v in zip(cols, (pts, nrm, data.point_labels[k][sel], cts[ids] - pts), strict=True):
            col.append(v)
    p, nr, lab, off = (torch.from_numpy(np.stack(c)) for c in cols)
    return Batch(p.float(), nr.float(), lab.long(), off.float(), torch.from_numpy(data.categories[which]).long())


def loss_of(net: SegNet, batch: Batch) -> tuple[torch.Tensor, dict]:
    sem, off, cat = net(batch.points, batch.normals)
    l_sem = F.cross_entropy(sem.reshape(-1, sem.shape[-1]), batch.labels.reshape(-1), ignore_index=-1)
    l_off = (off - batch.offsets).abs().sum(-1).mean()
    l_cat = F.cross_entropy(cat, batch.categories, ignore_index=-1)
    total = l_sem + OFFSET_WEIGHT * l_off + CATEGORY_WEIGHT * l_cat
    parts = {"loss": total, "semantic": l_sem, "offset": l_off, "category": l_cat}
    return total, {k: v.item() for k, v in parts.items()}


@dataclass
class RunConfig:
    steps: int = 100_000
    minutes: float = 40.0
    batch: int = 16
    points: int = 1024
    width: int = 64
    lr: float = 3e-3
    seed: int = 0
    checkpoint_minutes: float = 3.0
    any_rotation: float = 0.25  # share of clouds turned by a uniform rotation of SO(3), not only about up
    partial: float = 0.3  # share of clouds shown as a partial view (the points one to three viewpoints see)


def _save_checkpoint(path: Path, net: SegNet, opt: torch.optim.Optimizer, state: dict) -> None:
    tmp = path.with_name(path.name + ".tmp")
    torch.save({"model": net.state_dict(), "optimizer": opt.state_dict(), **state}, tmp)
    os.replace(tmp, path)


def train(data: Encoded, labels: list[str], categories: list[str], run: RunConfig, out: str | Path,
          log=print) -> tuple[SegNet, dict]:
    """Train (resuming from ``out/checkpoint.pt`` when present); returns the network and the run's record."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    ckpt = out / "checkpoint.pt"
    torch.manual_seed(run.seed)
    net = SegNet(NetConfig(len(labels), len(categories), width=run.width))
    opt = torch.optim.AdamW(net.parameters(), lr=run.lr, weight_decay=1e-4)
    rng = np.random.default_rng(run.seed)
    state: dict = {"step": 0, "elapsed": 0.0, "history": [], "running": {}}
    if ckpt.exists():
        saved = torch.load(ckpt, weights_only=False)
        if saved.get("labels") != labels or saved.get("categories") != categories or saved.get("width") != run.width:
            raise ValueError(f"{ckpt}: checkpoint from another vocabulary or width; use a new --out folder")
        net.load_state_dict(saved["model"])
        opt.load_state_dict(saved["optimizer"])
        rng.bit_generator.state = saved["rng"]
        state = {"running": saved.get("running", {}), **{k: saved[k] for k in ("step", "elapsed", "history")}}
        log(f"resumed at step {state['step']} ({state['elapsed'] / 60:.1f} min)")
    budget = run.minutes * 60
    start, last_save = time.monotonic() - state["elapsed"], time.monotonic()
    net.train()

    def progress() -> float:
        return max(state["step"] / run.steps, (time.monotonic() - start) / budget)

    def snapshot() -> None:
        state["elapsed"] = time.monotonic() - start
        _save_checkpoint(ckpt, net, opt, {**state, "rng": rng.bit_generator.state, "labels": labels,
                                          "categories": categories, "width": run.width})

    while progress() < 1:
        frac = progress()
        lr = run.lr * min(1.0, (state["step"] + 1) / WARMUP) * 0.5 * (1 + math.cos(math.pi * frac))
        for group in opt.param_groups:
            group["lr"] = lr
        loss, parts = loss_of(net, make_batch(data, rng, run.batch, run.points, run.any_rotation, run.partial))
        opt.zero_grad()
        loss.backward()
        opt.step()
        state["step"] += 1
        state["running"] = {k: 0.9 * state["running"].get(k, v) + 0.1 * v for k, v in parts.items()}
        if state["step"] % 25 == 0:
            entry = {"step": state["step"], "minutes": round((time.monotonic() - start) / 60, 2),
                     **{k: round(v, 4) for k, v in state["running"].items()}}
            state["history"].append(entry)
            log(json.dumps(entry))
        if time.monotonic() - last_save > run.checkpoint_minutes * 60:
            snapshot()
            last_save = time.monotonic()
    snapshot()
    net.eval()
    return net, {"steps": state["step"], "train_minutes": round(state["elapsed"] / 60, 2),
                 "final_loss": {k: round(v, 4) for k, v in state["running"].items()}}


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m inference.reconstruct.decompose.segmenter.train", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", nargs="+", required=True, help="object dataset folders (generator >= 1.1)")
    ap.add_argument("--out", required=True, help="run folder: checkpoint.pt, train.log, metrics.json")
    ap.add_argument("--weights", help="where to write the final weights (default RUN_DIR/segmenter.safetensors)")
    defaults = RunConfig()
    for name in RunConfig.__dataclass_fields__:
        value = getattr(defaults, name)
        ap.add_argument("--" + name.replace("_", "-"), type=type(value), default=value)
    ap.add_argument("--eval-objects", type=int, default=400, help="at most this many val / test objects scored")
    ap.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    run = RunConfig(**{k: getattr(args, k) for k in RunConfig.__dataclass_fields__})
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    logfile = (out / "train.log").open("a")

    def log(msg: str) -> None:
        print(msg, flush=True)
        logfile.write(msg + "\n")
        logfile.flush()

    wall = time.monotonic()
    objects = load_objects(args.data, ["train"])
    labels, categories = objects.label_vocabulary(), sorted(set(objects.categories))
    log(f"{len(objects)} training objects, {len(labels)} labels, {len(categories)} categories")
    net, record = train(Encoded(objects, labels, categories), labels, categories, run, out, log)
    seg = Segmenter(net, labels, categories, ClusterParams())
    seg.params, tried = tune_clustering(seg, load_objects(args.data, ["val"]).sample(args.eval_objects, 1))
    log(f"clustering {json.dumps(seg.params.to_dict())} chosen on val: {json.dumps(tried)}")
    test = evaluate(seg, load_objects(args.data, ["test"]).sample(args.eval_objects, 2), per_category=True)
    log(f"test: {json.dumps(test)}")
    seg.info = {"run": vars(args), "train_objects": len(objects), **record, "val_clusterings": tried,
                "test": test, "wall_minutes": round((time.monotonic() - wall) / 60, 2)}
    path = seg.save(args.weights or out / "segmenter.safetensors")
    (out / "metrics.json").write_text(json.dumps(seg.info, indent=1) + "\n")
    log(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
