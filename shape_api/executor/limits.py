"""Resource limits: set inside the worker (RLIMIT_AS, RLIMIT_CPU, no core files) and read from outside (/proc)."""

from __future__ import annotations

import math
import os
import resource
from pathlib import Path

MB = 1024 * 1024


def disable_core_dumps() -> None:
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def limit_address_space(total_bytes: int) -> None:
    """Cap this process's virtual memory for good (soft and hard): allocations beyond it fail."""
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        total_bytes = min(total_bytes, hard)
    resource.setrlimit(resource.RLIMIT_AS, (total_bytes, total_bytes))


def cpu_seconds_used() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def set_cpu_budget(seconds: float) -> None:
    """Let this process use ``seconds`` more CPU time before the kernel sends SIGXCPU (which kills it)."""
    _, hard = resource.getrlimit(resource.RLIMIT_CPU)
    soft = math.ceil(cpu_seconds_used() + seconds)
    if hard != resource.RLIM_INFINITY:
        soft = min(soft, hard)
    resource.setrlimit(resource.RLIMIT_CPU, (soft, hard))


def clear_cpu_budget() -> None:
    _, hard = resource.getrlimit(resource.RLIMIT_CPU)
    resource.setrlimit(resource.RLIMIT_CPU, (hard, hard))


def proc_status(pid: int) -> dict[str, int]:
    """The ``Vm*`` / ``Rss*`` fields of /proc/PID/status in bytes ({} when the process is gone)."""
    try:
        text = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return {}
    fields: dict[str, int] = {}
    for line in text.splitlines():
        key, _, value = line.partition(":")
        if key.startswith(("Vm", "Rss")) and value.strip().endswith("kB"):
            fields[key] = int(value.split()[0]) * 1024
    return fields


def rss_bytes(pid: int | None = None) -> int:
    return proc_status(os.getpid() if pid is None else pid).get("VmRSS", 0)
