"""``Executor``: runs MeshCoder scripts in a persistent, isolated Blender worker and returns their parts."""

from __future__ import annotations

import ast
import math
import os
import secrets
import shutil
import threading
import time
from pathlib import Path

import numpy as np

from shape_api.atomic import atomic_path
from shape_api.executor import sandbox
from shape_api.executor.incremental import Analysis, Baseline, Plan, analyse, next_baseline, plan_update
from shape_api.executor.process import WorkerFailure, WorkerProcess, WorkerStartError
from shape_api.executor.protocol import SCRIPT_FILENAME
from shape_api.executor.reparse import reparse
from shape_api.executor.result import Part, Result, ScriptError
from shape_api.script_limits import MAX_SCRIPT_CHARS, check_size, nesting_as_syntax_error, parse_script

# CPython 3.11 keeps the AST constructor's recursion depth in per-interpreter state: two threads building or
# compiling ASTs at once (an ExecutorPool's) can raise "SystemError: AST constructor recursion depth mismatch"
# (python/cpython#106905). The host-side parse and compile of each run take this lock; the GIL serialises them
# anyway.
_AST_LOCK = threading.Lock()


class Executor:
    """A Blender worker process and the policy around it.

    ``timeout``: seconds a run may take before the worker is killed (kind "timeout"); ``memory_limit_mb``:
    memory a script may allocate on top of Blender's own (kind "memory"); ``trusted``: skip the sandbox;
    ``incremental``: re-run only what an edit changed when the script can be analysed (see incremental.py).
    """

    def __init__(self, timeout: float = 10.0, memory_limit_mb: int = 4096, trusted: bool = False,
                 incremental: bool = True, max_script_chars: int | None = MAX_SCRIPT_CHARS) -> None:
        if not isinstance(timeout, int | float) or not math.isfinite(timeout) or timeout <= 0:
            raise ValueError(f"Executor(): argument 'timeout' must be a positive number of seconds, got {timeout!r}")
        if not isinstance(memory_limit_mb, int) or isinstance(memory_limit_mb, bool) or memory_limit_mb <= 0:
            raise ValueError(f"Executor(): argument 'memory_limit_mb' must be a positive int, got {memory_limit_mb!r}")
        if max_script_chars is not None and (not isinstance(max_script_chars, int) or max_script_chars <= 0):
            raise ValueError(f"Executor(): argument 'max_script_chars' must be a positive int or None, "
                             f"got {max_script_chars!r}")
        self.max_script_chars = max_script_chars
        self.timeout = float(timeout)
        self.memory_limit_mb = memory_limit_mb
        self.trusted = bool(trusted)
        self.incremental = bool(incremental)
        self._worker = WorkerProcess(memory_limit_mb)
        self._lock = threading.Lock()
        self._baseline: Baseline | None = None
        self._saved_generation: int | None = None  # worker generation whose scene holds a successful run
        self._last_parts: dict[str, tuple] = {}  # the arrays of the parts of the worker's last reply
        self._compiled: tuple[str, ast.Module] | None = None  # the last script that parsed and compiled, its tree
        self._parts_generation: int | None = None  # the worker generation they came from
        self._closed = False

    @property
    def worker_pid(self) -> int:
        """Process id of the current worker (it changes when a timeout, memory overrun or crash restarts it)."""
        return self._worker.pid

    def run(self, script: str) -> Result:
        """Execute ``script`` (from a clean scene, or incrementally on top of the previous run)."""
        if not isinstance(script, str):
            raise TypeError(f"Executor.run(): argument 'script' must be a str, got {type(script).__name__}")
        start = time.perf_counter()
        with self._lock:
            self._check_open()
            result = self._run(script)
        result.seconds = time.perf_counter() - start
        return result

    def _parse(self, script: str) -> ast.Module:
        """The script's tree, compiled once to find the errors a parse lets through. After an edit inside one
        statement of the last script that compiled, only that statement is parsed and compiled (``reparse``)."""
        with _AST_LOCK:
            check_size(script, self.max_script_chars)
            edited = reparse(*self._compiled, script, SCRIPT_FILENAME) if self._compiled is not None else None
            if edited is None:
                tree = parse_script(script, SCRIPT_FILENAME, self.max_script_chars)
                part = tree
            else:
                tree, part = edited.tree, ast.Module(body=[edited.tree.body[edited.index]], type_ignores=[])
            with nesting_as_syntax_error():
                compile(part, SCRIPT_FILENAME, "exec", dont_inherit=True)
        self._compiled = (script, tree)
        return tree

    def _run(self, script: str) -> Result:
        try:
            tree = self._parse(script)
            with nesting_as_syntax_error():
                if not self.trusted:
                    sandbox.check_script(tree, script)
                analysis = analyse(tree, script) if self.incremental else None
        except SyntaxError as exc:
            return _failed(ScriptError("syntax", type(exc).__name__, exc.msg, exc.lineno))
        except ValueError as exc:  # e.g. null bytes in the source
            return _failed(ScriptError("syntax", type(exc).__name__, str(exc), None))
        except sandbox.SandboxViolation as exc:
            return _failed(ScriptError("security", "SandboxViolation", exc.message, exc.line))

        plan = None
        if analysis is not None and self._baseline is not None and self._saved_generation == self._worker.generation:
            plan = plan_update(self._baseline, analysis)
        result = self._execute(script, analysis, plan, tree)
        if plan is not None and result.error is not None and result.error.kind == "script":
            # A full run fails at the same statement but leaves a different partial scene: report that one.
            result = self._execute(script, analysis, None)
        elif plan is not None and result.ok and result.mode == "incremental" and self._baseline is None:
            # A re-run statement touched objects its analysis did not predict: the kept lineages may not be
            # independent of it after all, so rebuild everything.
            result = self._execute(script, analysis, None)
        return result

    def _execute(self, script: str, analysis: Analysis | None, plan: Plan | None,
                 tree: ast.Module | None = None) -> Result:
        previous, self._baseline, self._saved_generation = self._baseline, None, None
        request = {"op": "run", "script": script, "trusted": self.trusted,
                   "cpu_budget": self.timeout * (os.cpu_count() or 1) + 5.0}
        if plan is not None:
            request.update(indices=list(plan.indices), teardown=list(plan.teardown))
            if tree is not None and analysis is not None:
                # The statements to run, each with its line: the worker need not parse the whole script again.
                request["statements"] = {i: (tree.body[i].lineno, analysis.statements[i].key) for i in plan.indices}
        try:
            reply = self._worker.request(request, self.timeout)
        except WorkerFailure as failure:
            return _failed(ScriptError(failure.kind, _FAILURE_TYPES[failure.kind], failure.message, failure.line))
        except WorkerStartError as exc:
            return _failed(ScriptError("crash", "WorkerStartError", str(exc), None))
        if "internal_error" in reply:
            self._worker.restart()
            return _failed(ScriptError("crash", "ExecutorError", reply["internal_error"], None))
        try:
            arrays = self._part_arrays(reply["parts"])
        except KeyError as exc:
            self._worker.restart()
            return _failed(ScriptError("crash", "ExecutorError", f"worker referred to part {exc} it never sent", None))

        if reply["full"]:
            plan = None  # the worker had no scene to build on
        error = ScriptError(**reply["error"]) if reply["error"] else None
        if error is not None and error.kind == "memory":
            if error.message == error.type:
                error.message = f"script exceeded the memory limit of {self.memory_limit_mb} MB"
            self._worker.restart()  # an allocation failed somewhere: do not trust that process any further
        elif reply.get("restart"):
            self._worker.restart()  # the script broke Blender's window/scene frame: no baseline, no save_blend
        elif error is None:
            self._saved_generation = self._worker.generation
            if analysis is not None:
                self._baseline = next_baseline(analysis, reply["records"], previous, plan)
        parts = {name: Part(v, f) for name, (v, f) in arrays.items()}
        return Result(ok=error is None, parts=parts, error=error, stdout=reply["stdout"], stderr=reply["stderr"],
                      mode="full" if plan is None else "incremental", statements_run=reply["statements_run"])

    def _part_arrays(self, sent: dict) -> dict[str, tuple]:
        """The reply's parts as arrays: the worker sends a part only when it changed since its last reply (None
        otherwise: one edited part of twenty moves one part's arrays over the pipe, not the whole object). Those
        kept are copied into each result, so no two results share an array."""
        if self._parts_generation != self._worker.generation:  # a new worker: nothing was sent yet
            self._last_parts, self._parts_generation = {}, self._worker.generation
        last = self._last_parts
        self._last_parts = {name: last[name] if arrays is None else arrays for name, arrays in sent.items()}
        return {name: arrays if sent[name] is not None else (arrays[0].copy(), arrays[1].copy())
                for name, arrays in self._last_parts.items()}

    def save_blend(self, path: str | os.PathLike, up: str = "z", program_up: str = "y") -> Path:
        """Write the scene of the last successful run to a .blend file.

        ``up`` is the file's up axis, ``program_up`` the program's (its header's ``# up:``). Where they differ
        (the default: a Y-up program opening upright in Z-up Blender), every top-level object goes under one
        parent empty named ``Z_up`` (``Y_up`` for a Y-up file), turned from the program's up axis onto the
        file's, while the objects keep the script's coordinates; where they agree the scene is saved as the
        script left it.
        """
        from shape_api.export import file_turn

        if up not in ("y", "z"):
            raise ValueError(f"Executor.save_blend(): argument 'up' must be 'y' or 'z', got {up!r}")
        turn = file_turn(program_up, up)  # ValueError naming a program_up that is not an up axis
        turned = None if (turn == np.eye(3)).all() else turn.tolist()  # exact: products of 0/±1 matrices
        target = Path(path).expanduser().resolve()
        if target.suffix.lower() != ".blend":
            raise ValueError(f"Executor.save_blend(): path must end in .blend, got {str(path)!r}")
        if not target.parent.is_dir():
            raise FileNotFoundError(f"Executor.save_blend(): folder {str(target.parent)!r} does not exist")
        with self._lock:
            self._check_open()
            if self._saved_generation != self._worker.generation:
                raise RuntimeError("Executor.save_blend(): there is no successful run to save")
            # Blender saves into the worker's temp folder; the copy to the target is ours, so a refused write
            # (a full disk) is an OSError with its errno, where Blender's own message would be "Error: Success".
            staged = self._worker.temp_dir / f"save-{secrets.token_hex(4)}.blend"
            try:
                reply = self._worker.request({"op": "save_blend", "path": str(staged), "up": up, "turn": turned},
                                             max(self.timeout, 60.0))
                if "internal_error" in reply or not staged.is_file() or staged.stat().st_size == 0:
                    raise RuntimeError(f"Executor.save_blend(): Blender could not save the scene in its temp "
                                       f"folder {str(staged.parent)!r}: {_last_line(reply.get('internal_error'))}")
                with atomic_path(target) as temp:
                    shutil.copyfile(staged, temp)
            except WorkerFailure as failure:
                self._baseline = self._saved_generation = None
                raise RuntimeError(f"Executor.save_blend(): worker failed: {failure.message}") from None
            finally:
                staged.unlink(missing_ok=True)
        return target

    def stats(self) -> dict:
        """Worker bookkeeping: ``datablocks`` (all Blender ID blocks), ``rss`` (bytes) and ``blender`` (its version)."""
        with self._lock:
            self._check_open()
            return self._worker.request({"op": "stats"}, 60.0)

    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError("Executor is closed")

    def close(self) -> None:
        """Stop the worker; a run in flight on another thread is cut short (its Result is a failure)."""
        if not self._lock.acquire(blocking=False):
            self._worker.abort()
            self._lock.acquire()
        try:
            if not self._closed:
                self._closed = True
                self._worker.close()
        finally:
            self._lock.release()

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()


_FAILURE_TYPES = {"timeout": "TimeoutError", "memory": "MemoryError", "crash": "WorkerCrash"}


def _last_line(text: str | None) -> str:
    """The last line of a worker-side traceback (its message), not the whole traceback."""
    lines = (text or "").strip().splitlines()
    return lines[-1] if lines else "the worker wrote nothing"


def _failed(error: ScriptError) -> Result:
    return Result(ok=False, error=error)
