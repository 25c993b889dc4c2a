"""The evaluation loop: reconstruct each sample, write its program, execute it, score it, append its record.

Samples run on ``workers`` threads, each with its own Blender executor (untrusted mode). Every sample ends
in a record, so a method that raises and a program that fails to execute are counted failures (IoU 0).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import fields
from pathlib import Path

import numpy as np

from inference.evaluate.methods import Method
from inference.evaluate.per_thread import PerThread
from inference.evaluate.results import append_result
from inference.evaluate.samples import Sample, file_name
from inference.reconstruct.fit.plausibility import defect, free_form_names
from inference.scoring import CD_POINTS, VOXELS, score, surface_points
from shape_api.executor.result import merge_parts
from shape_api.program import ProgramStats, program_stats

SIZE_FIGURES = tuple(f.name for f in fields(ProgramStats))

PROGRAMS = "programs"
PREVIEWS = "previews"
PREVIEW_POINTS = 2048


def sample_executor(timeout: float):
    """The executor that runs and scores the programs of one evaluation thread (untrusted: the sandbox)."""
    from shape_api.executor import Executor

    return Executor(timeout=timeout, trusted=False, incremental=False)


def evaluate(samples: Iterable[Sample], method: Method, out_dir: str | Path, workers: int = 1,
             timeout: float = 60.0, cd_points: int = CD_POINTS, voxels: int = VOXELS,
             on_result: Callable[[dict], None] | None = None) -> int:
    """Evaluate every sample into ``out_dir`` (records appended to results.jsonl as they finish, in
    completion order); ``on_result(record)`` after each. Returns the number of samples evaluated."""
    out = Path(out_dir)
    executors = PerThread(lambda: sample_executor(timeout))  # one executor per worker thread
    try:
        with ThreadPoolExecutor(max_workers=workers, thread_name_prefix="evaluate") as threads:
            return record_all(_completed(threads, samples, 2 * workers,
                                         lambda s: run_sample(s, method, executors.get(), out, cd_points, voxels)),
                              out, on_result)
    finally:
        executors.close()


def record_all(rows: Iterable[dict], out: Path, on_result: Callable[[dict], None] | None = None) -> int:
    """Append each record of ``rows`` to ``out``'s results as it arrives, then ``on_result(record)``; the count.
    The one record loop of an evaluation, local or on Ray."""
    done = 0
    for row in rows:
        append_result(out, row)
        done += 1
        if on_result is not None:
            on_result(row)
    return done


def _completed(threads: ThreadPoolExecutor, samples: Iterable[Sample], window: int,
               job: Callable[[Sample], dict]) -> Iterator[dict]:
    """Results of ``job`` over ``samples`` as they complete, with at most ``window`` samples loaded at once."""
    pending: set[Future] = set()
    for sample in samples:
        pending.add(threads.submit(job, sample))
        if len(pending) >= window:
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            yield from (f.result() for f in finished)
    while pending:
        finished, pending = wait(pending, return_when=FIRST_COMPLETED)
        yield from (f.result() for f in finished)


def run_sample(sample: Sample, method: Method, executor, out: Path, cd_points: int = CD_POINTS,
               voxels: int = VOXELS) -> dict:
    """One sample's record: ``id``, its family/category/file, ``iou``, ``cd``, ``fscore`` (at TAU) with its
    ``precision`` and ``recall``, ``normal_consistency``, ``seconds`` (reconstruction plus one execution of the
    program), ``parts``, the program's ``literals``, ``characters`` and ``calls`` with their ``*_ratio`` to the
    sample's reference program (null without one), ``implausible`` (the executed free-form parts whose mesh
    folds or crosses itself, as 'name: why'), ``ok``, ``program`` (relative to ``out``), ``iou_mode``,
    ``error``, and ``scan`` (its settings) for a simulated scan. Failures have ``ok`` false, IoU and F-score 0
    and CD null. Also writes the program and a gallery preview."""
    row = {"id": sample.id, sample.group_key: sample.group, "iou": 0.0, "cd": None, "fscore": 0.0,
           "precision": 0.0, "recall": 0.0, "normal_consistency": None, "seconds": None, "parts": 0,
           "literals": None, "characters": None, "calls": None, **{f"{k}_ratio": None for k in SIZE_FIGURES},
           "implausible": None, "ok": False, "program": None, "iou_mode": None, "error": None,
           **({} if sample.scan is None else {"scan": sample.scan})}
    for folder in (PROGRAMS, PREVIEWS):
        (out / folder).mkdir(parents=True, exist_ok=True)
    prediction = _measure(sample, method, executor, out, row, cd_points, voxels)
    _save_preview(out / PREVIEWS / f"{file_name(sample.id)}.npz", sample.points, prediction)
    return row


def _measure(sample: Sample, method: Method, executor, out: Path, row: dict, cd_points: int,
             voxels: int) -> tuple[np.ndarray, np.ndarray] | None:
    """Fill ``row``; the executed prediction's mesh, or None when there is none."""
    start = time.perf_counter()
    try:
        program = method(sample.points, sample.normals, sample.part_ids)
    except Exception as exc:  # noqa: BLE001 - any failure of the method is this sample's counted failure
        row.update(seconds=time.perf_counter() - start, error=f"reconstruction failed: {type(exc).__name__}: {exc}")
        return None
    relative = f"{PROGRAMS}/{file_name(sample.id)}.py"
    (out / relative).write_text(program.code, encoding="utf-8")
    row.update(program=relative, parts=program.parts, **_sizes(program.code, sample.reference_program))
    result = executor.run(program.code)
    row["seconds"] = time.perf_counter() - start
    if not result.ok:
        row["error"] = f"program failed: {_describe(result.error)}"
        return None
    if not result.parts:
        row["error"] = "program failed: it left no mesh objects in the scene"
        return None
    judged = free_form_names(program.code)
    row["implausible"] = sorted(f"{name}: {why}" for name, part in result.parts.items()
                                if name in judged and (why := defect(part)) is not None)
    prediction = merge_parts(result.parts, sorted(result.parts), canonical=True)
    try:
        measured = score(prediction, _reference(sample, executor), n_points=cd_points, resolution=voxels)
    except (ValueError, RuntimeError) as exc:
        row["error"] = f"scoring failed: {exc}"
        return None
    row.update(measured.as_dict(), ok=True)
    return prediction


def _sizes(code: str, reference: str | None) -> dict:
    """The program's literals, characters and calls, and each size figure's ratio to ``reference``'s."""
    try:
        stats = program_stats(code)
    except (SyntaxError, ValueError):
        return {}  # the executor reports why it does not parse
    out = {"literals": stats.literals, "characters": stats.characters, "calls": stats.calls}
    if reference is not None:
        try:
            ratios = stats.ratios(program_stats(reference))
        except (SyntaxError, ValueError):
            return out
        out.update({f"{k}_ratio": v for k, v in ratios.items()})
    return out


def _reference(sample: Sample, executor) -> tuple[np.ndarray, np.ndarray | None]:
    if sample.reference is not None:
        return sample.reference
    result = executor.run(sample.reference_code)
    if not result.ok or not result.parts:
        raise RuntimeError(f"the ground-truth program of {sample.id} does not run: "
                           f"{_describe(result.error) if result.error else 'no mesh'}")
    return merge_parts(result.parts, sorted(result.parts), canonical=True)


def _describe(error) -> str:
    where = f" at line {error.line}" if error.line else ""
    kind = f"{error.type}: " if getattr(error, "type", None) else ""
    return f"{error.kind} error{where}: {kind}{error.message}"


def _save_preview(path: Path, points: np.ndarray, prediction: tuple[np.ndarray, np.ndarray] | None) -> None:
    """Input points and points on the reconstruction (a few thousand each; none without one) for the gallery."""
    rng = np.random.default_rng(0)
    shown = points[rng.choice(len(points), min(PREVIEW_POINTS, len(points)), replace=False)]
    predicted = np.zeros((0, 3)) if prediction is None else surface_points(prediction, PREVIEW_POINTS)
    np.savez_compressed(path, input=shown.astype(np.float32), reconstruction=predicted.astype(np.float32))
