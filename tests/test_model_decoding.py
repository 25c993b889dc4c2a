"""Decoding of the MeshCoder model at tiny sizes: the fast stepper decodes exactly what the HF forward does, the
program grammar accepts every training program and rejects what cannot run, and constrained decoding never
returns a program outside it (token limits respected)."""

from __future__ import annotations

import ast

import numpy as np
import pytest
import torch

from app.cli import main as cli
from inference.model import load_model
from inference.model.checkpoint import save_model_folder
from inference.model.code_tokenizer import CodeTokenizer
from inference.model.config import load_config
from inference.model.data import HEADER, body, load_samples
from inference.model.decoding import TokenGrammar, decode_rows
from inference.model.grammar import FUNCTIONS, LineState
from inference.model.network import MeshCoder, build_lm
from inference.model.steppers import HFStepper, LayerStepper, make_stepper


def check_body(text: str) -> str | None:
    """None when ``text`` (a program without its header) is in the decoder's language, else why not."""
    state = LineState()
    if not state.feed(text):
        return state.error
    if not state.at_line_start:
        return "the body ends inside a line"
    return None if state.lines else "the body has no lines"

torch.set_num_threads(1)

BOX = "create_primitive(name='box_1', primitive_type='cube', location=[0.1, -0.25, 3e-05])\n"


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    folder = tmp_path_factory.mktemp("parts")
    assert cli(["dataset", "parts", "--family", "all", "-n", "4", "--seed", "20", "--points", "256",
                "-o", str(folder)]) == 0
    return folder


@pytest.fixture(scope="module")
def codes(data) -> list[str]:
    return [c for split in ("train", "val") for c in load_samples([data], "part", split).codes]  # seeds 20-23


@pytest.fixture(scope="module")
def tok(codes) -> CodeTokenizer:
    return CodeTokenizer.train(codes, 320)


def network(tok: CodeTokenizer, seed: int = 0) -> MeshCoder:
    cfg = load_config("tiny")
    torch.manual_seed(seed)
    return MeshCoder(cfg, tok, build_lm(cfg, tok)).eval()


def prefix_of(net: MeshCoder, rows: int = 1, seed: int = 0) -> torch.Tensor:
    points = torch.from_numpy(np.random.default_rng(seed).uniform(-0.8, 0.8, (rows, 200, 3)).astype(np.float32))
    with torch.inference_mode():
        return net.prefix(points, None)


def test_grammar_accepts_every_training_program(codes):
    assert len(codes) >= 24 and {c.split("(")[0] for c in map(body, codes)} <= set(FUNCTIONS)
    for code in codes:
        assert check_body(body(code)) is None, code


@pytest.mark.parametrize("text, why", [
    ("create_primitiv(name='a')\n", "not a shape-API function"),
    ("delete_all()\n", "no program line"),  # the header's call, not the model's
    ("create_primitive(name='a', sides=3)\n", "no program line"),  # no such parameter
    ("create_primitive(name='a', name='b')\n", "name='a', n\": no program line"),  # twice: stops at its n
    ("create_curve(control_points=[[0, 1, 2]])\n", "missing argument 'name'"),
    ("create_curve(name='a')\nfill_grid(name='b')\n", "no program line"),  # no object 'b' yet
    ("create_primitive(name='a', scale=[1, 2])\n", "no program line"),  # a vector of 3
    ("create_primitive(name='a', scale=[1, 2, 3, 4])\n", "no program line"),
    ("create_primitive(name='a', primitive_type='cubes')\n", "no program line"),  # one of PRIMITIVES
    ("create_primitive(name='a', rotation_mode=[0, 1])\n", "no program line"),
    ("create_primitive(name='a', rotation_mode=[])\n", "no program line"),
    ("create_primitive(name='a', rotation=[1, 0, 0])\n", "no program line"),  # QUATERNION (the default): 4
    ("create_primitive(name='a', rotation=[1, 0, 0, 0], rotation_mode='XYZ')\n", "needs 3 rotation numbers"),
    ("create_curve(name='a', control_points=[[0, 0, 0], [1, 1, 1]], handle_type=[0, 0, 0])\n", "do not fit 2"),
    ("create_curve(name='a', control_points=[[0, 0, 0], [1, 1, 1]], handle_type=[0, 0, 0, 0, 0])\n", "no program"),
    ("create_curve(name='a', control_points=[[0, 0, 0], [1, 1, 1]], handle_type=[4, 0, 0, 0])\n", "no program"),
    ("create_curve(name='a', closed=Tru)\n", "no program line"),
    ("create_curve(name='a', control_points=[[0, 1]]\n", "ends before its call"),
    ("create_curve(name='a', resolution=01)\n", "no program line"),
    ("create_curve(name='a', resolution=1e)\n", "no program line"),
    ("create_curve(name='a')x\n", "no program line"),
    ("\n", "ends before its call"),
    ("create_curve(name='a')", "ends inside a line"),
    ("", "no lines"),
])
def test_grammar_rejects_what_cannot_run(text, why):
    assert why in check_body(text)


def test_grammar_follows_the_objects_lines_create():
    assert check_body("create_curve(name='a')\nfill_grid(name='a')\n") is None
    assert check_body("create_curve(name='a', profile_name=None)\n") is None  # None is its default
    assert "'fil'" in check_body("fill_grid(name='a')\n")  # needs an object: no first line starts so
    assert "no program line" in check_body("create_curve(name='a')\nfill_grid(name=None)\n")
    for ok in ("create_primitive(name='a', rotation_mode='XYZ', rotation=[1, 0, 0])\n",
               "create_curve(name='a', control_points=[[0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 3, 3]], "
               "handle_type=[3, 0, 0, 3])\n",  # 2 knots, each with a FREE handle: 4 points
               "create_curve(name='a', control_points=[[0, 0, 0], [1, 1, 1]], handle_type=[])\n"):
        assert check_body(ok) is None, ok


def test_layer_stepper_decodes_the_same_tokens_as_hf(tok):
    net = network(tok, seed=1)
    assert isinstance(make_stepper(net.lm, 1, 8), LayerStepper)
    assert isinstance(make_stepper(net.lm, 1, 8, "hf"), HFStepper)
    with pytest.raises(ValueError, match="backend"):
        make_stepper(net.lm, 1, 8, "fast")
    for seed in range(3):
        prefix = prefix_of(net, seed=seed)
        greedy = torch.tensor([True])
        fast = net.decode(prefix, greedy, 0.0, 1.0, 40, backend="layers")[0]
        plain = net.decode(prefix, greedy, 0.0, 1.0, 40, backend="hf")[0]
        with torch.inference_mode():
            reference = net.lm.generate(inputs_embeds=prefix, max_new_tokens=40, do_sample=False,
                                        eos_token_id=tok.eos_id, pad_token_id=tok.pad_id)[0].tolist()
        reference = reference[:reference.index(tok.eos_id)] if tok.eos_id in reference else reference
        assert fast.ids == plain.ids == reference and len(fast.ids) <= 40
    with torch.inference_mode():  # the logits themselves, over a prefix and ten steps, for 3 rows at once
        prefix = prefix_of(net, rows=3, seed=5)
        a, b = LayerStepper(net.lm, 3, prefix.shape[1] + 10), HFStepper(net.lm, 3, prefix.shape[1] + 10)
        assert torch.allclose(a.prefill(prefix), b.prefill(prefix), atol=1e-5)
        for t in range(10):
            tokens = torch.tensor([3 + t, 40 + t, 7])
            assert torch.allclose(a.step(tokens), b.step(tokens), atol=1e-5)


def test_lora_models_decode_through_the_hf_forward(tok):
    from peft import LoraConfig, get_peft_model

    lm = get_peft_model(build_lm(load_config("tiny"), tok), LoraConfig(r=2, target_modules=["q_proj"],
                                                                       task_type="CAUSAL_LM"))
    assert isinstance(make_stepper(lm, 1, 8), HFStepper)
    with pytest.raises(ValueError, match="plain Llama"):
        make_stepper(lm, 1, 8, "layers")


def test_one_prefix_for_all_rows_equals_one_per_row(tok):
    net = network(tok, seed=2)
    one = prefix_of(net, seed=9)
    shared = net.decode(one, torch.tensor([True, True]), 0.0, 1.0, 30)
    each = net.decode(one.expand(2, -1, -1).contiguous(), torch.tensor([True, True]), 0.0, 1.0, 30)
    assert [d.ids for d in shared] == [d.ids for d in each] and shared[0].ids == shared[1].ids


class ScriptedStepper:
    """Logits that rank the tokens of a script first at each step (the rest in a fixed order): drives the
    decoding loop token by token, as a language model that wants to write exactly this text."""

    def __init__(self, script: list[int], vocab: int, rows: int = 1) -> None:
        self.script, self.rows, self.step_no = script, rows, 0
        self.base = torch.linspace(0, 1, vocab).flip(0)

    def _logits(self) -> torch.Tensor:
        logits = self.base.clone()
        if self.step_no < len(self.script):
            logits[self.script[self.step_no]] = 10.0
        self.step_no += 1
        return logits.expand(self.rows, -1)

    def prefill(self, prefix: torch.Tensor) -> torch.Tensor:
        return self._logits()

    def step(self, tokens: torch.Tensor) -> torch.Tensor:
        return self._logits()


def run_script(tok: CodeTokenizer, text: str, limit: int = 200, eos: bool = True):
    script = tok.encode(text) + ([tok.eos_id] if eos else [])
    stepper = ScriptedStepper(script, tok.vocab_size)
    return decode_rows(stepper, torch.zeros(1, 1, 1), torch.tensor([True]), 0.0, 1.0, limit, tok.eos_id, tok.pad_id,
                       grammar=TokenGrammar(tok))[0]


def test_constrained_decoding_follows_a_valid_program_exactly(tok):
    out = run_script(tok, BOX + "fill_grid(name='box_1')\n")
    assert out.complete and tok.decode(out.ids) == BOX + "fill_grid(name='box_1')\n"
    plain = decode_rows(ScriptedStepper(tok.encode("x(") + [tok.eos_id], tok.vocab_size), torch.zeros(1, 1, 1),
                        torch.tensor([True]), 0.0, 1.0, 50, tok.eos_id, tok.pad_id)[0]
    assert plain.complete and tok.decode(plain.ids) == "x("  # without the grammar: the script as it is


@pytest.mark.parametrize("text", [
    BOX + "fill_grid(name='box_2')\n",  # an object that does not exist
    BOX + "create_curv(name='c')\n",  # an unknown function
    BOX + "create_primitive(name='b', location=[0.1, 0.2]\n",  # the line ends inside the call
    BOX + "create_prim",  # end of program inside a line
    "fill_grid(name='panel_1', colour=3)\n",  # an unknown parameter (and no panel)
])
def test_constrained_decoding_repairs_or_cuts_what_would_fail(tok, text):
    out = run_script(tok, text)
    decoded = tok.decode(out.ids)
    assert check_body(decoded) is None or (decoded == "" and not out.complete)
    if text.startswith(BOX):
        assert decoded.startswith(BOX)  # the valid first line is kept as it was
    if out.complete:
        ast.parse(HEADER + decoded)


def test_constrained_decoding_respects_the_token_limit(tok):
    text = BOX * 4
    limit = len(tok.encode(BOX)) * 2 + 3  # ends inside the third line
    out = run_script(tok, text, limit=limit, eos=False)
    assert not out.complete and len(out.ids) <= limit and tok.decode(out.ids) == BOX * 2
    assert run_script(tok, BOX, limit=5).ids == []  # not even one line fits: nothing


def test_constrained_sampling_of_a_random_model_stays_in_the_language(tok):
    net = network(tok, seed=4)
    grammar = TokenGrammar(tok)
    prefix = prefix_of(net, seed=1)
    gen = torch.Generator().manual_seed(0)
    rows = net.decode(prefix, torch.tensor([True] + [False] * 5), 1.0, 0.95, 150, gen, grammar)
    assert len(rows) == 6
    for row in rows:
        text = tok.decode(row.ids)
        assert len(row.ids) <= 150
        assert check_body(text) is None or (text == "" and not row.complete)
        state = LineState()
        assert state.feed(text) and state.at_line_start


def test_generate_is_constrained_by_default(tok, tmp_path):
    save_model_folder(tmp_path / "m", network(tok, seed=5), tok)
    model = load_model(tmp_path / "m")
    points = np.random.default_rng(0).uniform(-0.8, 0.8, (300, 3)).astype(np.float32)
    for code in model.generate(points, n=3, temperature=1.0, max_tokens=120):
        assert code.startswith(HEADER)
        assert body(code) == "" or check_body(body(code)) is None
    plain = model.generate(points, n=1, temperature=0.0, max_tokens=120, constrained=False)[0]
    assert len(tok.encode(body(plain))) <= 120


@pytest.mark.worker
def test_best_of_fails_unparsable_candidates_without_running_them():
    from inference.model.scoring import best_of
    from shape_api.executor import Executor

    good, bad = HEADER + BOX, HEADER + "create_primitive(name='a'\n"
    points = np.random.default_rng(0).uniform(-0.5, 0.5, (500, 3)) + [0.1, -0.25, 0.0]
    with Executor(timeout=60) as executor:
        best, scores = best_of(executor, [bad, good, good], points)
    assert best == 1 and scores[1].ok and scores[1] is scores[2]  # the repeat ran once
    assert not scores[0].ok and scores[0].error.startswith("SyntaxError")
