"""Parent-side handle on one worker process: start, request with deadline and memory watch, kill, restart."""

from __future__ import annotations

import fcntl
import os
import pickle
import re
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import weakref
from pathlib import Path

from shape_api.executor import limits, reaper
from shape_api.executor.protocol import SCRIPT_FILENAME, ChannelClosed, ChannelTimeout, recv, send

STARTUP_TIMEOUT = 120.0
_PROJECT_ROOT = Path(__file__).resolve().parents[2]
_FAULT_LINE = re.compile(r'File "' + re.escape(SCRIPT_FILENAME) + r'", line (\d+)')
_MEMORY_HINTS = ("MemoryError", "out of memory", "Cannot allocate memory", "std::bad_alloc", "malloc")


class WorkerStartError(RuntimeError):
    """The worker process could not start (Blender failed to import, or it died on the way)."""


class WorkerFailure(Exception):
    """The worker did not answer: ``kind`` is "timeout", "memory" or "crash"; it has been restarted."""

    def __init__(self, kind: str, message: str, line: int | None = None) -> None:
        super().__init__(message)
        self.kind, self.message, self.line = kind, message, line


class WorkerProcess:
    """One ``shape_api.executor.worker`` child; ``generation`` counts (re)starts."""

    def __init__(self, memory_limit_mb: int) -> None:
        self.memory_limit_mb = memory_limit_mb
        self.generation = 0
        self._proc: subprocess.Popen | None = None
        self._temp_dir: str | None = None
        self._ready: dict | None = None
        self._aborted = False
        # The worker's stderr: an unnamed file (nothing to leave behind), appended to so truncation works.
        self._log = tempfile.TemporaryFile(prefix="meshcoder-worker-", suffix=".log")
        fcntl.fcntl(self._log.fileno(), fcntl.F_SETFL, fcntl.fcntl(self._log.fileno(), fcntl.F_GETFL) | os.O_APPEND)
        self._finalizer = weakref.finalize(self, _cleanup, None, None, self._log)
        self._spawn()

    @property
    def pid(self) -> int:
        self.ensure_ready()
        return self._proc.pid  # type: ignore[union-attr]

    def _spawn(self) -> None:
        """Start a worker in its own session and process group, with a private temp folder (Blender's and the
        script's temporary files) that its reaper or ``_stop`` removes. The worker creates the folder itself once
        its reaper runs, so a worker killed while it boots (its parent stopped) leaves no folder behind."""
        if self._aborted:
            raise WorkerStartError("executor worker not started: the executor is closing")
        temp_dir = os.path.join(tempfile.gettempdir(), f"meshcoder-worker-{secrets.token_hex(8)}")
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(_PROJECT_ROOT), env.get("PYTHONPATH")]))
        env["PYTHONUNBUFFERED"] = "1"
        env.update(TMPDIR=temp_dir, TEMP=temp_dir, TMP=temp_dir, **{reaper.TEMP_DIR_ENV: temp_dir})
        if threading.current_thread() is threading.main_thread():  # PR_SET_PDEATHSIG follows the spawning thread
            env[reaper.DEATH_SIGNAL_ENV] = str(os.getpid())
        try:
            self._proc = subprocess.Popen(
                [sys.executable, "-m", "shape_api.executor.worker", str(self.memory_limit_mb)],
                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self._log, env=env, close_fds=True,
                start_new_session=True)
        except OSError as exc:
            shutil.rmtree(temp_dir, ignore_errors=True)
            self._proc = None
            raise WorkerStartError(f"executor worker could not start: {sys.executable}: "
                                   f"{exc.strerror or exc}") from None
        self._temp_dir = temp_dir
        self._ready = None
        self.generation += 1
        self._finalizer.detach()
        self._finalizer = weakref.finalize(self, _cleanup, self._proc, temp_dir, self._log)

    def ensure_ready(self) -> dict:
        """Wait for the worker's start-up handshake (Blender imported, limits set)."""
        if self._ready is not None:
            return self._ready
        if self._proc is None:  # a start that failed earlier: try again
            self._spawn()
        assert self._proc is not None and self._proc.stdout is not None
        try:
            message = recv(self._proc.stdout.fileno(), time.monotonic() + STARTUP_TIMEOUT)
        except (ChannelClosed, ChannelTimeout) as exc:
            self._kill()
            raise WorkerStartError(
                f"executor worker failed to start ({exc}); its log ends:\n{self.log_tail()}") from None
        if not isinstance(message, dict) or message.get("op") != "ready":
            self._kill()
            raise WorkerStartError(f"executor worker sent {message!r} instead of its start-up handshake")
        self._ready = message
        return message

    def request(self, message: dict, timeout: float | None) -> dict:
        """Send one request and wait for its reply; on timeout, memory overrun or death raise WorkerFailure."""
        ready = self.ensure_ready()
        assert self._proc is not None and self._proc.stdin is not None and self._proc.stdout is not None
        os.ftruncate(self._log.fileno(), 0)
        rss_limit = ready["rss"] + self.memory_limit_mb * limits.MB
        vm_limit = ready["vm"] + self.memory_limit_mb * limits.MB
        peak = {"vm": 0}

        def watch() -> None:
            status = limits.proc_status(self._proc.pid)
            peak["vm"] = max(peak["vm"], status.get("VmSize", 0))
            if status.get("VmRSS", 0) > rss_limit:
                raise MemoryError

        deadline = None if timeout is None else time.monotonic() + timeout
        try:
            send(self._proc.stdin.fileno(), message)
            return recv(self._proc.stdout.fileno(), deadline, watch)
        except ChannelTimeout:
            line = self._dump_line()
            self.restart()
            raise WorkerFailure("timeout", f"script ran longer than the time limit of {timeout:g} s", line) from None
        except MemoryError:
            self.restart()
            raise WorkerFailure("memory", f"script used more than the memory limit of {self.memory_limit_mb} MB",
                                None) from None
        except (ChannelClosed, BrokenPipeError):
            failure = self._death(peak["vm"] >= 0.9 * vm_limit)
            self.restart()
            raise failure from None
        except (pickle.UnpicklingError, ValueError, TypeError, EOFError, AttributeError) as exc:
            self.restart()  # something in the worker wrote to the reply pipe: the stream cannot be trusted now
            raise WorkerFailure("crash", f"worker sent a malformed reply ({exc})") from None
        except BaseException:  # interrupted (Ctrl-C, a signal turned into an exception): the reply is lost
            self._kill()
            raise

    def _dump_line(self) -> int | None:
        """Ask the stuck worker (faulthandler on SIGUSR1) where it is, then read the script line from its log."""
        try:
            os.kill(self._proc.pid, signal.SIGUSR1)
        except ProcessLookupError:
            return None
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            match = _FAULT_LINE.search(self.log_tail())
            if match:
                return int(match.group(1))
            time.sleep(0.02)
        return None

    def _death(self, near_memory_limit: bool) -> WorkerFailure:
        code = self._proc.wait()
        tail = self.log_tail()
        match = _FAULT_LINE.search(tail)
        line = int(match.group(1)) if match else None
        if code < 0 and -code == signal.SIGXCPU:
            return WorkerFailure("timeout", "script exceeded its CPU-time limit (RLIMIT_CPU)", line)
        if near_memory_limit or any(hint in tail for hint in _MEMORY_HINTS):
            return WorkerFailure("memory", f"worker ran out of memory (limit {self.memory_limit_mb} MB)", line)
        how = f"signal {signal.Signals(-code).name}" if code < 0 else f"exit status {code}"
        fatal = re.search(r"Fatal Python error: (.+)", tail)
        detail = fatal.group(1).strip() if fatal else (tail.strip().splitlines()[-1] if tail.strip() else "no output")
        return WorkerFailure("crash", f"worker process died with {how} ({detail}){self._keep_log()}", line)

    def _keep_log(self) -> str:
        """Keep the log of a crashed run as a named file and say where (the only log that outlives a worker)."""
        try:
            fd, name = tempfile.mkstemp(prefix=f"meshcoder-worker-{self._proc.pid}-", suffix=".log")
            with os.fdopen(fd, "wb") as kept:
                kept.write(self.log_tail(1 << 20).encode("utf-8"))
        except OSError:
            return ""
        return f"; its log: {name}"

    def log_tail(self, size: int = 8192) -> str:
        try:
            end = os.fstat(self._log.fileno()).st_size
            return os.pread(self._log.fileno(), size, max(0, end - size)).decode("utf-8", "replace")
        except (OSError, ValueError):
            return ""

    @property
    def temp_dir(self) -> Path:
        """The worker's private temp folder (it exists once the worker is ready)."""
        self.ensure_ready()
        return Path(self._temp_dir)  # type: ignore[arg-type]

    def restart(self) -> None:
        self._kill()
        if not self._aborted:
            self._spawn()

    def abort(self) -> None:
        """Kill the worker now, from any thread, and start no other: a request in flight on another thread
        ends at once with a WorkerFailure (or WorkerStartError while booting) instead of running to its limit."""
        self._aborted = True
        proc = self._proc
        if proc is not None:
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass

    def _kill(self) -> None:
        if self._proc is not None:
            _stop(self._proc, self._temp_dir)
        self._proc = self._ready = self._temp_dir = None

    def close(self) -> None:
        if self._proc is not None and self._proc.poll() is None and self._ready is not None:
            try:
                send(self._proc.stdin.fileno(), {"op": "exit"})
                self._proc.wait(timeout=5)
            except (OSError, subprocess.TimeoutExpired):
                pass
        self._finalizer()


def _stop(proc: subprocess.Popen, temp_dir: str | None) -> None:
    """Kill the worker's whole process group (the worker and whatever its script started), reap it and remove its
    temp folder."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)  # the worker leads its group (start_new_session)
    except (ProcessLookupError, PermissionError):
        pass
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        pass
    for stream in (proc.stdin, proc.stdout):
        if stream is not None:
            try:
                stream.close()
            except OSError:
                pass
    if temp_dir is not None:
        shutil.rmtree(temp_dir, ignore_errors=True)


def _cleanup(proc: subprocess.Popen | None, temp_dir: str | None, log) -> None:
    if proc is not None:
        _stop(proc, temp_dir)
    log.close()
