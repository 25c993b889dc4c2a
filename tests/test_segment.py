"""Learned part segmentation: network shapes, clustering, scores, a tiny training run, the weights file and the
shipped segmenter on freshly synthesized objects."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from safetensors import safe_open
from safetensors.torch import load_file, save_file

from inference.reconstruct.decompose.segmenter import SegmenterError, load_segmenter, segmenter
from inference.reconstruct.decompose.segmenter.data import label_of, load_objects
from inference.reconstruct.decompose.segmenter.evaluate import evaluate
from inference.reconstruct.decompose.segmenter.instances import ClusterParams, cluster
from inference.reconstruct.decompose.segmenter.network import NetConfig, SegNet
from inference.reconstruct.decompose.segmenter.scores import instance_match
from inference.reconstruct.decompose.segmenter.train import Encoded, RunConfig, loss_of, make_batch, train
from inference.synthesis import dataset
from inference.synthesis.pipeline import executor_runner, local_synth, synthesize

# Fresh seeds (outside the training blocks). The shipped weights give a mean matched part IoU of 0.61 on these
# four (0.65, 0.96, 0.39, 0.44; MODEL_CARD.md); the bar sits below that.
FRESH = [("chair", 7_000_001), ("dining_table", 7_000_002), ("bookcase", 7_000_003), ("mug", 7_000_004)]
FRESH_MIN_PART_IOU = 0.5


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory, executor):
    out = tmp_path_factory.mktemp("objects")
    shards = dataset.plan("object", ["chair", "bowl", "door"], 3, seed=11)
    dataset.generate("object", shards, out, local_synth(executor_runner(executor)), 512)
    objects = load_objects([out], ["train", "val", "test"])
    labels, categories = objects.label_vocabulary(), sorted(set(objects.categories))
    return Encoded(objects, labels, categories), labels, categories


def tiny_segmenter(labels=("a", "b", "c"), categories=("x", "y")) -> segmenter.Segmenter:
    torch.manual_seed(0)
    net = SegNet(NetConfig(len(labels), len(categories), width=8, grids=(4, 2)))
    return segmenter.Segmenter(net, list(labels), list(categories), ClusterParams(radius=0.05), n_points=300)


def test_network_output_shapes():
    net = SegNet(NetConfig(n_labels=5, n_categories=3, width=8, grids=(4, 2)))
    sem, off, cat = net(torch.rand(2, 50, 3) - 0.5, torch.randn(2, 50, 3))
    assert sem.shape == (2, 50, 5) and off.shape == (2, 50, 3) and cat.shape == (2, 3)
    # points outside [-0.5, 0.5]^3 fall into the border cells instead of failing
    assert torch.isfinite(net(torch.full((1, 7, 3), 3.0), torch.zeros(1, 7, 3))[0]).all()


def test_label_of_strips_the_part_number():
    assert label_of("drawer front_3") == "drawer front" and label_of("leg_12") == "leg"
    assert label_of("seat") == "seat"


def test_cluster_separates_same_label_parts_by_their_centres_and_orders_them():
    rng = np.random.default_rng(0)
    low = rng.normal([0.3, -0.4, 0], 0.03, (60, 3))
    high = rng.normal([0.3, 0.4, 0], 0.03, (60, 3))
    other = rng.normal([-0.3, -0.4, 0], 0.03, (40, 3))
    points = np.concatenate([high, low, other])
    centres = np.concatenate([np.repeat([[0.3, 0.4, 0]], 60, 0), np.repeat([[0.3, -0.4, 0]], 60, 0),
                              np.repeat([[-0.3, -0.4, 0]], 40, 0)])
    probabilities = np.eye(2)[[0] * 120 + [1] * 40]
    ids, labels = cluster(points, centres - points, probabilities, ClusterParams(radius=0.03))
    assert len(labels) == 3
    # part order: lowest first, ties by X: the label-1 blob (x=-0.3), then the low label-0 blob, then the high one
    assert labels.tolist() == [1, 0, 0]
    assert (ids[:60] == 2).all() and (ids[60:120] == 1).all() and (ids[120:] == 0).all()
    # clustering all labels together finds the same parts; each part takes its most probable label
    noisy = probabilities.copy()
    noisy[:5] = [0.4, 0.6]
    joint, joint_labels = cluster(points, centres - points, noisy, ClusterParams(radius=0.03, per_label=False))
    assert np.array_equal(joint, ids) and joint_labels.tolist() == [1, 0, 0]
    # region growing over the surface: the same parts again
    grown, _ = cluster(points, centres - points, probabilities, ClusterParams(radius=0.03, adjacency=0.05))
    assert np.array_equal(grown, ids)


def test_instance_match_scores():
    truth = np.array([0] * 50 + [1] * 50)
    assert instance_match(truth[::-1].copy(), truth) == pytest.approx(1.0)
    assert instance_match(np.zeros(100, np.int64), truth) == pytest.approx(0.25)  # IoU 0.5 for one, 0 the other


def test_tiny_training_run_lowers_the_loss_and_resumes(tiny_data, tmp_path):
    data, labels, categories = tiny_data
    run = RunConfig(steps=60, minutes=10, batch=4, points=256, width=16, lr=3e-3, seed=0)
    torch.manual_seed(0)
    fresh = SegNet(NetConfig(len(labels), len(categories), width=16))
    probe = make_batch(data, np.random.default_rng(123), 6, 256)
    before = loss_of(fresh, probe)[1]["loss"]
    net, record = train(data, labels, categories, run, tmp_path, log=lambda _: None)
    after = loss_of(net, probe)[1]["loss"]
    assert record["steps"] == 60 and (tmp_path / "checkpoint.pt").exists()
    assert after < 0.7 * before, (before, after)
    messages: list[str] = []
    _, again = train(data, labels, categories, RunConfig(**{**vars(run), "steps": 70}), tmp_path, log=messages.append)
    assert again["steps"] == 70 and messages[0].startswith("resumed at step 60")


def test_save_then_load_gives_identical_outputs(tmp_path):
    seg = tiny_segmenter()
    rng = np.random.default_rng(1)
    points, normals = rng.uniform(-0.5, 0.5, (500, 3)), rng.normal(size=(500, 3))
    path = seg.save(tmp_path / "w.safetensors")
    again = load_segmenter(path)
    a, b = seg.infer(points, normals), again.infer(points, normals)
    assert np.array_equal(a.probabilities, b.probabilities) and np.array_equal(a.offsets, b.offsets)
    pa, pb = seg.predict(points, normals), again.predict(points, normals)
    assert np.array_equal(pa.part_ids, pb.part_ids) and pa.labels == pb.labels and pa.category == pb.category
    assert pa.part_ids.shape == (500,) and pa.confidence.shape == (500,)
    assert pa.part_ids.max() == len(pa.labels) - 1 and set(pa.labels) <= {"a", "b", "c"}
    assert again.params == seg.params and again.n_points == 300


def test_bad_weights_and_bad_input_name_the_problem(tmp_path, monkeypatch):
    junk = tmp_path / "junk.safetensors"
    junk.write_bytes(b"not a safetensors file at all")
    with pytest.raises(SegmenterError, match="junk.safetensors: not a readable safetensors file"):
        load_segmenter(junk)
    with pytest.raises(SegmenterError, match="missing.safetensors: no such segmenter weights file"):
        load_segmenter(tmp_path / "missing.safetensors")
    other = tmp_path / "other.safetensors"
    save_file({"x": torch.zeros(2)}, str(other), metadata={"format": "something-else"})
    with pytest.raises(SegmenterError, match="other.safetensors: not segmenter weights"):
        load_segmenter(other)
    good = tiny_segmenter().save(tmp_path / "good.safetensors")
    state = {k: v for k, v in load_file(str(good)).items() if not k.startswith("point_head")}
    with safe_open(str(good), framework="pt") as fh:
        meta = fh.metadata()
    save_file(state, str(tmp_path / "cut.safetensors"), metadata=meta)
    with pytest.raises(SegmenterError, match="cut.safetensors: weights do not fit"):
        load_segmenter(tmp_path / "cut.safetensors")
    monkeypatch.setattr(segmenter, "DEFAULT_WEIGHTS", tmp_path / "none.safetensors")
    assert load_segmenter() is None
    seg = tiny_segmenter()
    with pytest.raises(SegmenterError, match="NaN"):
        seg.predict(np.full((10, 3), np.nan))
    with pytest.raises(SegmenterError, match=r"\(N, 3\)"):
        seg.predict(np.zeros((10, 2)))
    with pytest.raises(SegmenterError, match="4 normals for 10 points"):
        seg.predict(np.random.default_rng(0).random((10, 3)), np.ones((4, 3)))


def test_shipped_segmenter_splits_fresh_objects_into_their_parts(executor):
    seg = load_segmenter()
    assert seg is not None, f"no weights shipped at {segmenter.DEFAULT_WEIGHTS}"
    samples = synthesize("object", FRESH, executor_runner(executor), n_points=4096)
    scores, right = [], 0
    for sample in samples:
        out = seg.predict(sample.points, sample.normals)
        assert out.part_ids.shape == (4096,) and len(out.labels) == out.part_ids.max() + 1
        scores.append(instance_match(out.part_ids, sample.part_ids))
        right += out.category == sample.name
        without = seg.predict(sample.points)  # normals are optional
        assert without.part_ids.shape == (4096,)
    assert np.mean(scores) >= FRESH_MIN_PART_IOU, scores
    assert right >= len(FRESH) - 1


def test_held_out_figures_come_per_category_as_well(tiny_data):
    data, labels, categories = tiny_data
    seg = tiny_segmenter(tuple(labels), tuple(categories))
    figures = evaluate(seg, data.objects, per_category=True)
    per = figures["per_category"]
    assert set(per) == set(data.objects.categories)
    assert sum(row["objects"] for row in per.values()) == figures["objects"] == len(data.objects)
    assert all(0.0 <= row["mean_part_iou"] <= 1.0 and 0.0 <= row["category_accuracy"] <= 1.0 for row in per.values())
    assert "per_category" not in evaluate(seg, data.objects)
