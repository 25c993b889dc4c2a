"""Training the family prior (numpy only) on a ``meshcoder dataset parts`` folder; resumable.

    PYTHONPATH=. python -m inference.reconstruct.family_prior.train --data /work/data/prior22-parts \
        --out /work/data/prior22-train --weights inference/reconstruct/family_prior/weights/family_prior.safetensors

Trains on the dataset's 'train' split and reports top-1 / top-2 accuracy on its 'val' and 'test' splits (the
splits are by a hash of the seed, so no part of them is trained on). The descriptors of each sample's views
(random subsets of 300-4,096 points with a little noise: parts of objects come at every density) are cached
in ``--out`` as they are computed, and the network's parameters and optimiser state are checkpointed there
every CHECKPOINT_EVERY epochs, so an interrupted run goes on where it stopped. The weights are written with
the record (config, data, command, wall time, figures) in their metadata, and the model card beside them.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from inference.reconstruct.family_prior.card import write_card
from inference.reconstruct.family_prior.classifier import FamilyPrior
from inference.reconstruct.family_prior.features import descriptor
from inference.registry import FAMILIES, family_of_generator

CONFIG = {"hidden": [64, 64], "epochs": 200, "batch": 256, "lr": 3e-3, "weight_decay": 1e-3, "train_views": 3,
          "eval_views": 1, "min_points": 300, "max_points": 4096, "noise": 0.003, "seed": 0}
CHECKPOINT_EVERY = 25
FEATURE_CHUNK = 200


def family_label(generator: str, code: str) -> str:
    """The registry family of a synthesized part: its generator's, except that the translation generator's
    solids of revolution (``bezier_rotation``) are the revolution family's."""
    return "revolution" if "bezier_rotation(" in code else family_of_generator(generator).name


def view(points: np.ndarray, rng: np.random.Generator, config: dict) -> np.ndarray:
    """A random subset of ``points`` (log-uniform size) with Gaussian noise relative to the part's size."""
    n = int(np.exp(rng.uniform(np.log(config["min_points"]), np.log(config["max_points"]))))
    subset = points[rng.choice(len(points), min(n, len(points)), replace=False)]
    size = float(np.max(np.ptp(points, axis=0)))
    return subset + rng.normal(scale=config["noise"] * size, size=subset.shape)


def _views(item: tuple[str, str, str, str, np.ndarray, dict]) -> list[tuple[str, str, int, np.ndarray]]:
    """(id, split, label, descriptor) of each view of one sample (a process pool's job)."""
    sample_id, split, generator, code, points, config = item
    views = config["train_views"] if split == "train" else config["eval_views"]
    rng = np.random.default_rng([config["seed"], *sample_id.encode()])
    label = FAMILY_INDEX[family_label(generator, code)]
    return [(sample_id, split, label, descriptor(view(points, rng, config), seed=v)) for v in range(views)]


def _features(data: Path, out: Path, config: dict, workers: int) -> dict[str, np.ndarray]:
    """Descriptors of every sample's views, cached in ``out`` chunk by chunk (resumable), on ``workers``
    processes."""
    from concurrent.futures import ProcessPoolExecutor

    from inference.evaluate.samples import dataset_samples

    cache = out / "features.npz"
    done: dict[str, np.ndarray] = dict(np.load(cache, allow_pickle=False)) if cache.exists() else {}
    have = set(done.get("ids", np.array([], dtype=str)).tolist())
    rows = {k: list(done.get(k, [])) for k in ("ids", "split", "label", "x")}
    split_of = _splits(data)
    items = ((s.id, split_of[s.id], s.group, s.reference_code or "", s.points, config)
             for s in dataset_samples(data, "parts", split="all", skip=frozenset(have)))
    with ProcessPoolExecutor(workers) as processes:
        for i, views in enumerate(processes.map(_views, items, chunksize=8), start=1):
            for sample_id, split, label, x in views:
                rows["ids"].append(sample_id)
                rows["split"].append(split)
                rows["label"].append(label)
                rows["x"].append(x)
            if i % FEATURE_CHUNK == 0:
                _save(cache, rows)
    _save(cache, rows)
    return {k: np.asarray(v) for k, v in rows.items()}


def _splits(data: Path) -> dict[str, str]:
    from inference.synthesis.dataset import read_table

    table = read_table(data, columns=["id", "split"], kind="part").to_pydict()
    return dict(zip(table["id"], table["split"], strict=True))


def _save(cache: Path, rows: dict[str, list]) -> None:
    from shape_api.atomic import atomic_path

    with atomic_path(cache) as tmp, open(tmp, "wb") as f:
        np.savez(f, **{k: np.asarray(v) for k, v in rows.items()})


FAMILY_NAMES = tuple(f.name for f in FAMILIES)
FAMILY_INDEX = {name: i for i, name in enumerate(FAMILY_NAMES)}


def _init(sizes: list[int], rng: np.random.Generator) -> list[np.ndarray]:
    params = []
    for a, b in zip(sizes[:-1], sizes[1:], strict=True):
        params += [rng.normal(scale=np.sqrt(2.0 / a), size=(a, b)), np.zeros(b)]
    return params


def _forward_backward(params: list[np.ndarray], x: np.ndarray, y: np.ndarray, weights: np.ndarray,
                      decay: float) -> tuple[float, list[np.ndarray]]:
    """Weighted cross-entropy of softmax(MLP(x)) and its gradients (ReLU between the layers)."""
    acts = [x]
    for i in range(0, len(params), 2):
        h = acts[-1] @ params[i] + params[i + 1]
        acts.append(np.maximum(h, 0.0) if i + 2 < len(params) else h)
    z = acts[-1] - acts[-1].max(axis=1, keepdims=True)
    p = np.exp(z)
    p /= p.sum(axis=1, keepdims=True)
    w = weights[y] / weights[y].sum()
    loss = float(-(w * np.log(p[np.arange(len(y)), y] + 1e-12)).sum())
    grad = p
    grad[np.arange(len(y)), y] -= 1.0
    grad *= w[:, None]
    grads: list[np.ndarray] = [np.empty(0)] * len(params)
    for i in range(len(params) - 2, -1, -2):
        grads[i] = acts[i // 2].T @ grad + decay * params[i]
        grads[i + 1] = grad.sum(axis=0)
        if i:
            grad = (grad @ params[i].T) * (acts[i // 2] > 0)
    return loss, grads


def _accuracy(prior: FamilyPrior, x: np.ndarray, y: np.ndarray) -> dict:
    if len(y) == 0:
        return {"n": 0}
    p = prior.probabilities_of(x)
    top = np.argsort(-p, axis=1)
    per = {FAMILY_NAMES[c]: round(float(np.mean(top[y == c, 0] == c)), 4) for c in np.unique(y)}
    return {"n": int(len(y)), "top1": round(float(np.mean(top[:, 0] == y)), 4),
            "top2": round(float(np.mean((top[:, :2] == y[:, None]).any(axis=1))), 4), "per_family": per}


def train(data: Path, out: Path, weights: Path, config: dict, command: str, workers: int = 1) -> FamilyPrior:
    out.mkdir(parents=True, exist_ok=True)
    began = time.perf_counter()
    feats = _features(data, out, config, workers)
    x, y, split = feats["x"].astype(float), feats["label"].astype(int), feats["split"]
    train_rows = split == "train"
    mean = x[train_rows].mean(axis=0)
    std = np.maximum(x[train_rows].std(axis=0), 1e-6)
    xs = (x - mean) / std
    counts = np.bincount(y[train_rows], minlength=len(FAMILY_NAMES)).astype(float)
    class_weights = np.where(counts > 0, counts.sum() / np.maximum(counts, 1) / max(np.sum(counts > 0), 1), 0.0)
    rng = np.random.default_rng(config["seed"])
    params = _init([x.shape[1], *config["hidden"], len(FAMILY_NAMES)], rng)
    m = [np.zeros_like(p) for p in params]
    v = [np.zeros_like(p) for p in params]
    epoch, checkpoint = 0, out / "checkpoint.npz"
    if checkpoint.exists():
        saved = np.load(checkpoint)
        epoch = int(saved["epoch"])
        params = [saved[f"p{i}"] for i in range(len(params))]
        m = [saved[f"m{i}"] for i in range(len(params))]
        v = [saved[f"v{i}"] for i in range(len(params))]
        rng = np.random.default_rng([config["seed"], epoch])
        print(f"resumed at epoch {epoch}", flush=True)
    xt, yt = xs[train_rows], y[train_rows]
    step = epoch * int(np.ceil(len(yt) / config["batch"]))
    while epoch < config["epochs"]:
        order = rng.permutation(len(yt))
        losses = []
        for at in range(0, len(order), config["batch"]):
            idx = order[at:at + config["batch"]]
            loss, grads = _forward_backward(params, xt[idx], yt[idx], class_weights, config["weight_decay"])
            losses.append(loss)
            step += 1
            for i, g in enumerate(grads):  # Adam
                m[i] = 0.9 * m[i] + 0.1 * g
                v[i] = 0.999 * v[i] + 0.001 * g * g
                params[i] -= config["lr"] * (m[i] / (1 - 0.9 ** step)) / (np.sqrt(v[i] / (1 - 0.999 ** step)) + 1e-8)
        epoch += 1
        if epoch % CHECKPOINT_EVERY == 0 or epoch == config["epochs"]:
            np.savez(checkpoint, epoch=epoch, **{f"p{i}": p for i, p in enumerate(params)},
                     **{f"m{i}": a for i, a in enumerate(m)}, **{f"v{i}": a for i, a in enumerate(v)})
            print(f"epoch {epoch} loss {np.mean(losses):.4f}", flush=True)
            rng = np.random.default_rng([config["seed"], epoch])
    layers = tuple((params[i], params[i + 1]) for i in range(0, len(params), 2))
    prior = FamilyPrior(FAMILY_NAMES, mean, std, layers)
    figures = {s: _accuracy(prior, x[split == s], y[split == s]) for s in ("train", "val", "test")}
    record = {"config": config, "data": str(data), "samples": int(len(set(feats["ids"].tolist()))),
              "views": int(len(y)), "train_counts": {FAMILY_NAMES[i]: int(c) for i, c in enumerate(counts)},
              "command": command, "wall_s": round(time.perf_counter() - began, 1), "figures": figures,
              "parameters": int(sum(p.size for p in params))}
    prior = FamilyPrior(FAMILY_NAMES, mean, std, layers, record)
    prior.save(weights)
    (out / "record.json").write_text(json.dumps(record, indent=1), encoding="utf-8")
    write_card(weights.parent / "MODEL_CARD.md", record)
    return prior


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, required=True, help="a meshcoder dataset parts folder")
    parser.add_argument("--out", type=Path, required=True, help="working folder: descriptor cache, checkpoint")
    parser.add_argument("--weights", type=Path, required=True, help="the .safetensors file to write")
    parser.add_argument("--epochs", type=int, default=CONFIG["epochs"])
    parser.add_argument("--workers", type=int, default=1, help="processes computing the descriptors")
    args = parser.parse_args(argv)
    config = {**CONFIG, "epochs": args.epochs}
    command = "python -m inference.reconstruct.family_prior.train " + " ".join(argv if argv is not None
                                                                               else sys.argv[1:])
    prior = train(args.data, args.out, args.weights, config, command, args.workers)
    print(json.dumps(prior.record["figures"], indent=1))


if __name__ == "__main__":
    main()
