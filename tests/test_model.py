"""The MeshCoder model package at tiny sizes: shapes, tokenizer round trip, training, checkpoints, resume,
generation limits, errors, and the train/generate commands."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml
from safetensors.torch import load_file

from app.cli import main as cli
from inference.model import ConfigError, DataError, ModelError, ModelNotFound, load_model
from inference.model.checkpoint import load_network, save_model_folder
from inference.model.code_tokenizer import CodeTokenizer
from inference.model.config import bundled_names, load_config
from inference.model.data import HEADER, Batches, load_samples
from inference.model.network import MeshCoder, build_lm
from inference.model.shape_tokenizer import TriplaneTokenizer
from inference.model.train import train
from shape_api.api import PURE_FUNCTIONS, RESET_FUNCTION, SCENE_FUNCTIONS

torch.set_num_threads(1)  # 2 shared cores: one thread is several times faster than two contended ones


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    """4 parts of every family (seeds 20-23: train and val), 256 points each."""
    folder = tmp_path_factory.mktemp("parts")
    assert cli(["dataset", "parts", "--family", "all", "-n", "4", "--seed", "20", "--points", "256",
                "-o", str(folder)]) == 0
    return folder


@pytest.fixture(scope="module")
def tok(data) -> CodeTokenizer:
    return CodeTokenizer.train(load_samples([data], "part", "train").codes, 320)


def tiny_config(tmp_path: Path, **train) -> Path:
    raw = yaml.safe_load(load_config_path("tiny").read_text())
    raw["train"].update(train)
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def load_config_path(name: str) -> Path:
    from inference.model.config import BUNDLED

    return BUNDLED / f"{name}.yaml"


def network(tok: CodeTokenizer, seed: int = 0) -> MeshCoder:
    cfg = load_config("tiny")
    torch.manual_seed(seed)
    return MeshCoder(cfg, tok, build_lm(cfg, tok)).eval()


def cloud(n: int = 256, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    normals = rng.normal(size=(n, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return (normals * 0.8).astype(np.float32), normals.astype(np.float32)


def test_bundled_configs_load():
    assert {"tiny", "part-cpu", "paper-part", "paper-object"} <= set(bundled_names())
    for name in bundled_names():
        assert load_config(name).name == name
    paper = load_config("paper-part")
    assert (paper.shape.plane_res, paper.shape.patch, paper.shape.width, paper.shape.queries) == (128, 16, 768, 128)


def test_shapes_through_every_module(tok):
    cfg = load_config("tiny").shape
    enc = TriplaneTokenizer(cfg, out_dim=24)
    points = torch.rand(3, 100, 3) * 2 - 1
    planes = enc.planes(points, None)
    assert planes.shape == (3 * 3, cfg.plane_channels, cfg.plane_res, cfg.plane_res)
    assert enc(points, torch.zeros_like(points)).shape == (3, cfg.queries, 24)
    net = network(tok)
    prefix = net.prefix(points, None)
    assert prefix.shape == (3, net.prefix_len, net.lm_config().hidden_size)
    codes = torch.randint(3, tok.vocab_size, (3, 7))
    loss = net(points, None, codes, torch.tensor([7, 3, 1]))
    assert loss.shape == () and torch.isfinite(loss)
    rows = net.decode(prefix, torch.tensor([True, False, False]), 1.0, 0.9, max_tokens=5)
    assert len(rows) == 3 and all(len(r.ids) <= 5 for r in rows)


def test_mean_scatter_averages_points_per_cell():
    cfg = load_config("tiny").shape
    enc = TriplaneTokenizer(cfg, out_dim=8)
    points = torch.tensor([[[0.01, 0.01, 0.5], [0.02, 0.02, -0.5]]])
    feats = enc.point_mlp(torch.cat([points, torch.zeros_like(points)], -1))
    planes = enc.planes(points, None)  # XY plane: both points share one cell; XZ: two cells
    r = cfg.plane_res // 2
    assert torch.allclose(planes[0, :, r, r], feats[0].mean(0), atol=1e-6)
    assert planes[0].abs().sum(0).nonzero().shape[0] == 1
    assert planes[1].abs().sum(0).nonzero().shape[0] == 2


def api_calls() -> list[str]:
    """Calls of every API function, with every literal kind the programs use."""
    args = ("name='seat_12', location=[0.5, -1.25, 3e-05], rotation=[0.707, 0.707, 0.0, 0.0], "
            "scale=[1.0, 2.0, 0.00123], count=7, closed=True, center='MEDIAN', fill_caps='both', "
            "handle_type=[0, 1, 3, 3], thickness=None, control_points=[[-0.1, 0.2, 0.3], [1e-3, -2.5e+2, 0]], "
            "profile_name=['loop1_3', 'loop2_3'], angle=-0.25 * pi, rotation_rad=radians(45.0)")
    calls = []
    for fn in sorted({*SCENE_FUNCTIONS, *PURE_FUNCTIONS, RESET_FUNCTION}):
        calls.append(f"{fn}()")
        calls.append(f"{fn}({args})")
        calls.append(f"x = {fn}('lamp shade_1', -0.004, 12, \"circle_2\", [[1, 2], [3, 4]], False)")
    return calls


def test_tokenizer_round_trips_every_api_call_and_program(tok, data, tmp_path):
    calls = api_calls()
    assert len(calls) >= 3 * 45
    for text in calls + load_samples([data], "part", "val").codes + [HEADER, "\t  \n\n# é ü 中\n"]:
        assert tok.decode(tok.encode(text)) == text
    digits = [tok.tokenizer.id_to_token(i) for i in tok.encode("location=[0.1234, 567]")]
    assert all(len(t) == 1 for t in digits if any(c.isdigit() for c in t))
    tok.save(tmp_path)
    again = CodeTokenizer.load(tmp_path)
    assert again.encode(calls[1]) == tok.encode(calls[1]) and again.eos_id == tok.eos_id


def test_save_load_gives_identical_outputs(tok, tmp_path):
    net = network(tok, seed=3)
    save_model_folder(tmp_path / "m", net, tok)
    loaded, tok2 = load_network(tmp_path / "m")
    points, normals = cloud()
    p, n = torch.from_numpy(points)[None], torch.from_numpy(normals)[None]
    codes = torch.tensor([tok.encode("create_primitive(name='a_1')") + [tok.eos_id]])
    with torch.no_grad():
        assert torch.equal(net.prefix(p, n), loaded.prefix(p, n))
        assert torch.equal(net(p, n, codes, torch.tensor([codes.shape[1]])),
                           loaded(p, n, codes, torch.tensor([codes.shape[1]])))
    model = load_model(tmp_path / "m")
    assert model.generate(points, normals, n=1, temperature=0.0, max_tokens=12, constrained=False) == \
        load_model(tmp_path / "m").generate(points, normals, n=1, temperature=0.0, max_tokens=12, constrained=False)


def test_tiny_training_lowers_loss_and_validates(data, tmp_path):
    config = tiny_config(tmp_path, steps=40, val_every=20, val_samples=4, val_max_tokens=24)
    run = train(config, [data], tmp_path / "run", progress=False)
    records = [json.loads(line) for line in (run / "metrics.jsonl").read_text().splitlines()]
    losses = [r["loss"] for r in records if "loss" in r]
    assert losses[-1] < losses[0] - 0.5
    assert {"step", "loss", "lr", "samples_per_s", "tokens_per_s"} <= set(records[1])
    vals = [r for r in records if "val_exec_rate" in r]
    assert [r["step"] for r in vals] == [20, 40]
    assert all(0 <= r["val_exec_rate"] <= 1 and r["val_samples"] == 4 for r in vals)
    assert (run / "best" / "model.safetensors").is_file() and (run / "last" / "optimizer.pt").is_file()
    assert json.loads((run / "last" / "state.json").read_text())["step"] == 40


def test_resume_continues_exactly(data, tmp_path):
    config = tiny_config(tmp_path, steps=8, ckpt_every=100)
    whole = train(config, [data], tmp_path / "whole", progress=False)
    train(config, [data], tmp_path / "split", stop_after=3, progress=False)
    with pytest.raises(ModelError, match="already holds a run"):
        train(config, [data], tmp_path / "split", progress=False)
    with pytest.raises(ModelError, match="same --data"):
        train(config, [data, data], tmp_path / "split", resume=True, progress=False)
    split = train(config, [data], tmp_path / "split", resume=True, progress=False)
    a, b = load_file(whole / "last" / "model.safetensors"), load_file(split / "last" / "model.safetensors")
    assert a.keys() == b.keys()
    assert all(torch.equal(a[k], b[k]) for k in a)
    early = load_file(split / "last" / "model.safetensors")
    assert any(not torch.equal(early[k], v) for k, v in load_network(split)[0].state_dict().items()
               if k in early) is False


def test_batches_are_a_function_of_the_step(data, tok):
    samples = load_samples([data], "part", "train")
    aug = load_config("tiny").train.augment
    one, two = Batches(samples, tok, 4, 640, aug, seed=1), Batches(samples, tok, 4, 640, aug, seed=1)
    for step in (5, 0, 5):
        x, y = one.batch(step), two.batch(step)
        assert all(torch.equal(x[k], y[k]) for k in x)
    epoch = [i for s in range(len(one) // 4) for i in one.indices(s)]
    assert len(set(epoch)) == len(epoch)


@pytest.mark.timeout(300)  # only bounds a hang (the clamp below keeps generation finite)
def test_generation_respects_max_tokens_and_never_hangs(tok, tmp_path):
    save_model_folder(tmp_path / "m", network(tok), tok)
    model = load_model(tmp_path / "m")
    points, _ = cloud(50)
    out = model.generate(points, n=3, temperature=1.0, max_tokens=6)
    assert len(out) == 3 and all(o.startswith(HEADER) for o in out)
    widest = max(len(tok.decode([i])) for i in range(tok.vocab_size))  # characters one token can decode to
    assert all(len(o) - len(HEADER) <= 6 * widest for o in out)
    assert len(model.generate(points, n=4, temperature=0.0, max_tokens=3)) == 1
    long = model.generate(points, n=1, temperature=0.0, max_tokens=10 ** 6)  # clamped to the context length
    assert len(long) - len(HEADER) <= widest * model.network.lm_config().max_position_embeddings
    with pytest.raises(ValueError, match="points"):
        model.generate(np.zeros((5, 2)))
    with pytest.raises(ValueError, match="NaN"):
        model.generate(np.full((5, 3), np.nan))


def test_missing_model_raises_model_not_found(tmp_path):
    with pytest.raises(ModelNotFound, match="no-such-model"):
        load_model("no-such-model")
    with pytest.raises(ModelNotFound):
        load_model(tmp_path)
    assert issubclass(ModelNotFound, ModelError) and issubclass(ModelNotFound, LookupError)


def test_bad_config_or_data_is_a_clear_error(data, tmp_path, capsys):
    with pytest.raises(ConfigError, match="nonexistent"):
        load_config("nonexistent")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\ntrain: {stpes: 3}\n")
    with pytest.raises(ConfigError, match=r"bad.yaml.*'train.stpes'"):
        load_config(bad)
    bad.write_text("shape: {plane_res: 30, patch: 4}\n")
    with pytest.raises(ConfigError, match="plane_res"):
        load_config(bad)
    bad.write_text("train: {lr: fast}\n")
    with pytest.raises(ConfigError, match="'train.lr' must be float"):
        load_config(bad)
    with pytest.raises(DataError, match="missing_folder"):
        train("tiny", [tmp_path / "missing_folder"], tmp_path / "r1", progress=False)
    (tmp_path / "empty").mkdir()
    with pytest.raises(DataError, match="empty.*no dataset shards"):
        train("tiny", [tmp_path / "empty"], tmp_path / "r2", progress=False)
    with pytest.raises(DataError, match=re.escape(str(data)) + ".*no dataset shards"):
        load_samples([data], "object", "train")
    assert cli(["train", "nonexistent", "--data", str(data), "--out", str(tmp_path / "r3")]) == 2
    assert "nonexistent" in capsys.readouterr().err
    lora = tmp_path / "lora.yaml"
    lora.write_text("lm: {lora: {r: 4}}\n")
    with pytest.raises(ConfigError, match="--base"):
        train(lora, [data], tmp_path / "r4", progress=False)


def test_train_and_generate_commands(data, tmp_path, capsys):
    config = tiny_config(tmp_path, steps=4)
    run = tmp_path / "run"
    assert cli(["train", str(config), "--data", f"{data},{data}", "--out", str(run)]) == 0
    assert cli(["train", str(config), "--data", f"{data},{data}", "--out", str(run), "--resume", "--steps", "6"]) == 0
    assert json.loads((run / "last" / "state.json").read_text())["step"] == 6
    points, normals = cloud(300)
    np.savez(tmp_path / "cloud.npz", points=points * 5 + 3, normals=normals)
    out = tmp_path / "prog.py"
    # eight tokens make no mesh: the program is executed, found wanting and not written (exit 1)
    assert cli(["generate", str(tmp_path / "cloud.npz"), "--model", str(run), "--max-tokens", "8",
                "-o", str(out)]) == 1
    assert not out.exists()
    err = capsys.readouterr().err
    assert "normalised" in err and "not execute to a mesh" in err and "nothing was written" in err
    assert cli(["generate", str(tmp_path / "cloud.npz"), "--model", str(run), "-n", "2", "--max-tokens", "8"]) == 1
    assert "best of 2" in capsys.readouterr().err
    assert cli(["generate", str(tmp_path / "cloud.npz"), "--model", "no-such-model"]) == 2


def test_torchrun_runs_the_same_command_with_ddp(data, tmp_path):
    import os
    import signal
    import subprocess
    import sys

    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONPATH": str(Path(__file__).parents[1])}
    run = tmp_path / "ddp"
    proc = subprocess.Popen([sys.executable, "-m", "torch.distributed.run", "--nproc_per_node", "2", "-m", "app.cli",
                             "train", "tiny", "--data", str(data), "--out", str(run), "--steps", "3"],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        _, stderr = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:  # a hung rank must not outlive the test
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == 0, stderr[-2000:]
    records = [json.loads(line) for line in (run / "metrics.jsonl").read_text().splitlines()]
    assert records[0]["world"] == 2 and records[-1]["step"] == 3
    assert json.loads((run / "last" / "state.json").read_text())["step"] == 3


def test_bundled_model_generates_a_program(data):
    from inference.model import installed

    if "part-cpu" not in installed():
        pytest.skip("the bundled part-cpu weights are not in this checkout")
    model = load_model("part-cpu")
    assert model.config.name == "part-cpu"
    sample = load_samples([data], "part", "val").subset([0])
    codes = model.generate(sample.points[0].astype(np.float32), None, n=2, temperature=0.7, max_tokens=64)
    assert len(codes) == 2 and all(c.startswith(HEADER) for c in codes)
    for f in model.folder.glob("*.safetensors"):
        assert f.stat().st_size <= 40 * 2 ** 20


def test_base_folder_with_lora(data, tok, tmp_path):
    """A local HF model folder as --base: its weights and tokenizer are used, LoRA adapters train, the run
    reloads without the base."""
    from transformers import LlamaConfig, LlamaForCausalLM, PreTrainedTokenizerFast

    base = tmp_path / "base"
    torch.manual_seed(0)
    LlamaForCausalLM(LlamaConfig(vocab_size=tok.vocab_size, hidden_size=32, intermediate_size=64,
                                 num_hidden_layers=1, num_attention_heads=2, num_key_value_heads=1,
                                 max_position_embeddings=1024, bos_token_id=tok.bos_id, eos_token_id=tok.eos_id,
                                 pad_token_id=tok.pad_id)).save_pretrained(base)
    PreTrainedTokenizerFast(tokenizer_object=tok.tokenizer, bos_token="<bos>", eos_token="<eos>",
                            pad_token="<pad>").save_pretrained(base)
    raw = yaml.safe_load(load_config_path("tiny").read_text())
    raw["lm"]["lora"] = {"r": 4, "alpha": 8, "dropout": 0.0, "targets": ["q_proj", "v_proj"]}
    raw["train"].update(steps=3)
    config = tmp_path / "lora.yaml"
    config.write_text(yaml.safe_dump(raw))
    run = train(config, [data], tmp_path / "run", base=str(base), progress=False)
    start = json.loads((run / "metrics.jsonl").read_text().splitlines()[0])
    assert 0 < start["trainable"] < start["parameters"]
    model = load_model(run)
    assert model.config.lm.lora is not None
    assert len(model.generate(cloud()[0], n=1, temperature=0.0, max_tokens=4)) == 1
