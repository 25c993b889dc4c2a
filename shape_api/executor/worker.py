"""The worker process: holds Blender, runs scripts on request and answers over the protocol pipes.

Started by ``WorkerProcess`` as ``python -m shape_api.executor.worker MEMORY_LIMIT_MB``; requests arrive on
stdin, replies leave on the original stdout, and everything else the process prints goes to stderr (a log).
"""

from __future__ import annotations

import ast
import builtins
import contextlib
import faulthandler
import io
import os
import signal
import sys
import traceback
from collections.abc import Mapping, Sequence

from shape_api.executor import limits, reaper
from shape_api.executor.protocol import SCRIPT_FILENAME, ChannelClosed, recv, send
from shape_api.executor.sandbox import ModuleSnapshot, SandboxViolation, restricted_builtins

UP_EMPTY = "{}_up"  # the parent empty turning a .blend to its up axis; delete it (keep transforms) to undo


def main(argv: Sequence[str]) -> int:
    memory_limit_mb = int(argv[0]) if argv else 4096
    reaper.die_with_parent()
    reaper.start(0)  # before Blender: the script's processes die with this one, and this one with its parent
    os.mkdir(os.environ[reaper.TEMP_DIR_ENV], 0o700)  # only now: from here on the reaper removes it
    request_fd, reply_fd = os.dup(0), os.dup(1)
    os.dup2(os.open(os.devnull, os.O_RDONLY), 0)
    os.dup2(2, 1)  # Blender's own prints must not reach the reply pipe
    faulthandler.enable(all_threads=False)
    faulthandler.register(signal.SIGUSR1, all_threads=True)  # any thread may take the signal
    limits.disable_core_dumps()

    runner = WorkerSession()
    status = limits.proc_status(os.getpid())
    limits.limit_address_space(status["VmSize"] + memory_limit_mb * limits.MB)
    send(reply_fd, {"op": "ready", "pid": os.getpid(), "rss": status["VmRSS"], "vm": status["VmSize"]})
    while True:
        try:
            message = recv(request_fd)
        except ChannelClosed:
            return 0
        if message.get("op") == "exit":
            return 0
        send(reply_fd, runner.handle(message))


class WorkerSession:
    """Executes scripts (fully or a chosen subset of statements) against the one persistent scene."""

    def __init__(self) -> None:
        import bpy  # noqa: F401  (first: it makes bmesh and mathutils importable)

        import shape_api.bpy_lib as bpy_lib
        from shape_api.executor import op_guard
        from shape_api.executor.scene_state import SceneState

        sys.modules["bpy_lib"] = bpy_lib
        op_guard.install()
        self._untrusted = op_guard.untrusted
        self.state = SceneState()
        self._warm_up()
        self.namespace: dict | None = None
        self._sent: dict[str, tuple] = {}  # the parts of the last reply (the scene state's cached arrays)

    def _warm_up(self) -> None:
        # The first depsgraph evaluation starts Blender's thread pool; do it before the memory limit is measured.
        import bpy

        obj = bpy.data.objects.new("warm_up", bpy.data.meshes.new("warm_up"))
        bpy.context.scene.collection.objects.link(obj)
        self.state.parts()
        self.state.reset()

    def handle(self, message: dict) -> dict:
        op = message.get("op")
        try:
            if op == "run":
                return self.run(message)
            if op == "save_blend":
                return self.save_blend(message["path"], message.get("up", "z"), message.get("turn"))
            if op == "stats":
                return self.stats()
        except Exception as exc:  # a worker-side failure, not the script's: report it instead of dying
            return {"op": op, "internal_error": "".join(traceback.format_exception(exc))}
        return {"op": op, "internal_error": f"unknown request {op!r}"}

    def run(self, message: dict) -> dict:
        """``script``, run whole; or, with ``indices`` (and a scene to build on), only those top-level statements
        after deleting the ``teardown`` lineages. ``statements`` ({index: (line, text)}, the statements to run)
        spares parsing the whole script again for them."""
        script: str = message["script"]
        indices: list[int] | None = message.get("indices")
        out, err = io.StringIO(), io.StringIO()
        records: dict[int, tuple[list[str], list[str]]] = {}
        error = None
        full = indices is None or self.namespace is None
        trusted = message.get("trusted", False)
        modules = ModuleSnapshot()
        limits.set_cpu_budget(message.get("cpu_budget", 60.0))
        try:
            if full or "statements" not in message:
                body = ast.parse(script, SCRIPT_FILENAME).body
                nodes = dict(enumerate(body))
            else:
                body, nodes = [], {i: _statement(line, text) for i, (line, text) in message["statements"].items()}
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), self._untrusted(not trusted):
                if full:
                    self.state.reset()
                    self.namespace = _namespace(trusted)
                    indices = list(range(len(body)))
                else:
                    self.state.teardown(message.get("teardown", ()))
                self._execute(body, nodes, indices, records)
        except BaseException as exc:  # noqa: B036 - SystemExit and friends from the script are script errors too
            error = describe(exc)
        finally:
            limits.clear_cpu_budget()
            modules.restore()
        parts = {}
        if error is None or error["kind"] == "script":
            try:
                parts = self.state.parts()
            except Exception as exc:
                error = error or describe(exc)
        if error is not None:
            self.namespace = None
        # A part whose arrays went out with the last reply is sent as None: the executor still holds them.
        sent, self._sent = self._sent, parts
        parts = {name: None if sent.get(name) is arrays else arrays for name, arrays in parts.items()}
        return {"op": "run", "parts": parts, "error": error, "stdout": out.getvalue(), "stderr": err.getvalue(),
                "records": records, "statements_run": len(records), "full": full, "restart": not self.state.intact()}

    def _execute(self, body: list[ast.stmt], nodes: Mapping[int, ast.stmt], indices: Sequence[int],
                 records: dict) -> None:
        if any(isinstance(s, ast.ImportFrom) and s.module == "__future__" for s in body):
            exec(compile(ast.Module(body=body, type_ignores=[]), SCRIPT_FILENAME, "exec", dont_inherit=True),
                 self.namespace)
            return
        for index in indices:
            before = self.state.object_names()
            code = compile(ast.Module(body=[nodes[index]], type_ignores=[]), SCRIPT_FILENAME, "exec",
                           dont_inherit=True)
            try:
                exec(code, self.namespace)
            finally:
                after = self.state.object_names()
                records[index] = (sorted(after - before), sorted(before - after))
                self.state.forget(after ^ before)

    def save_blend(self, path: str, up: str = "z", turn: list | None = None) -> dict:
        """Save a copy of the scene; with ``turn`` (a 3×3 rotation from the program's frame to the file's) it is
        saved under a parent empty with that rotation, which is removed again afterwards so the live scene stays
        as the script left it."""
        import bpy
        from mathutils import Matrix

        empty = roots = None
        if turn is not None:
            roots = [obj for obj in bpy.context.scene.objects if obj.parent is None]
            empty = bpy.data.objects.new(UP_EMPTY.format(up.upper()), None)
            bpy.context.scene.collection.objects.link(empty)
            empty.rotation_euler = Matrix(turn).to_euler("XYZ")
            for obj in roots:
                obj.parent = empty  # parent inverse stays identity: children keep the script's coordinates
        try:
            bpy.context.view_layer.update()
            bpy.ops.wm.save_as_mainfile(filepath=path, copy=True, check_existing=False)
        finally:
            if empty is not None:
                for obj in roots:
                    obj.parent = None
                bpy.data.objects.remove(empty)
                bpy.context.view_layer.update()
        return {"op": "save_blend", "path": path}

    def stats(self) -> dict:
        import bpy

        blocks = sum(len(getattr(bpy.data, a)) for a in dir(bpy.data)
                     if isinstance(getattr(bpy.data, a, None), bpy.types.bpy_prop_collection))
        return {"op": "stats", "datablocks": blocks, "rss": limits.rss_bytes(), "blender": bpy.app.version_string}


def _statement(line: int, text: str) -> ast.stmt:
    """The one top-level statement ``text``, which starts on ``line`` of the script (tracebacks name that line)."""
    tree = ast.parse(text, SCRIPT_FILENAME)
    if len(tree.body) != 1:
        raise ValueError(f"line {line}: expected one statement, got {len(tree.body)}")
    return ast.increment_lineno(tree, line - 1).body[0]


def _namespace(trusted: bool) -> dict:
    return {"__name__": "__main__", "__builtins__": builtins if trusted else restricted_builtins()}


def script_line(tb) -> int | None:
    """The line of the innermost traceback frame that belongs to the user's script."""
    line = None
    for frame, lineno in traceback.walk_tb(tb):
        if frame.f_code.co_filename == SCRIPT_FILENAME:
            line = lineno
    return line


def describe(exc: BaseException) -> dict:
    line = script_line(exc.__traceback__)
    if isinstance(exc, SandboxViolation):
        kind, line = "security", exc.line or line
    elif isinstance(exc, MemoryError):
        kind = "memory"
    elif isinstance(exc, SyntaxError) and exc.filename == SCRIPT_FILENAME:
        kind, line = "syntax", exc.lineno
    else:
        kind = "script"
    if isinstance(exc, SandboxViolation):
        message = exc.message
    elif isinstance(exc, KeyError) and len(exc.args) == 1 and isinstance(exc.args[0], str):
        message = exc.args[0]  # str(KeyError) would wrap the text in quotes
    else:
        message = str(exc)
    return {"kind": kind, "type": type(exc).__name__, "message": message or type(exc).__name__, "line": line}


if __name__ == "__main__":
    exit_code = main(sys.argv[1:])
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(exit_code)  # skip bpy's interpreter teardown: in bpy 4.5 it can hang forever once torch is loaded
