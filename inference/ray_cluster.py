"""Work on a Ray cluster (``--ray ADDRESS``): connecting, or starting a local instance, and spreading items over
long-lived actors (each keeps its own warm Blender workers).

Ray is optional (``pip install 'meshcoder-studio[ray]'``); without it :func:`connect` raises :class:`RayError`
saying how to install it. ``meshcoder dataset``, ``meshcoder eval`` and ``meshcoder reconstruct`` use it.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any


class RayError(RuntimeError):
    """Ray is not installed, or the cluster cannot be reached; the message says which."""


def connect(address: str, workers: int) -> tuple[Any, bool]:
    """The ``ray`` module, initialised at ``address`` ('local' starts an instance here with ``workers`` CPUs),
    and whether this call started it (then :func:`disconnect` shuts it down)."""
    try:
        import ray
    except ImportError:
        raise RayError("--ray needs the optional 'ray' package (pip install 'meshcoder-studio[ray]')") from None
    if ray.is_initialized():
        return ray, False
    try:
        ray.init(address=address, include_dashboard=False, logging_level="WARNING",
                 **({"num_cpus": workers} if address == "local" else {}))
    except (ConnectionError, ValueError, RuntimeError) as exc:
        raise RayError(f"cannot reach the Ray cluster at {address!r}: {exc}") from exc
    return ray, True


def disconnect(ray: Any, started: bool) -> None:
    if started:
        ray.shutdown()


class ActorPool:
    """``workers`` Ray actors of class ``body`` (built with keyword arguments ``init``), each taking one item at a
    time.

    ``body`` has a ``run(item)`` method and a ``close()`` method; :meth:`close` calls it on every actor.
    """

    def __init__(self, address: str, workers: int, body: type, init: dict[str, Any]) -> None:
        self.ray, self._started = connect(address, workers)
        actor = self.ray.remote(num_cpus=1)(body)
        self.actors = [actor.remote(**init) for _ in range(workers)]

    def run_unordered(self, items: Iterable[Any]) -> Iterator[tuple[int, Any]]:
        """(index, ``run(item)``) for every item, in completion order; at most two items in flight per actor,
        so a long item stream is never loaded at once."""
        idle = list(self.actors) * 2
        pending: dict[Any, tuple[int, Any]] = {}
        for index, item in enumerate(items):
            if not idle:
                yield self._next(pending, idle)
            actor = idle.pop()
            pending[actor.run.remote(item)] = (index, actor)
        while pending:
            yield self._next(pending, idle)

    def _next(self, pending: dict, idle: list) -> tuple[int, Any]:
        (ref,), _ = self.ray.wait(list(pending), num_returns=1)
        index, actor = pending.pop(ref)
        idle.append(actor)
        return index, self.ray.get(ref)

    def close(self) -> None:
        try:
            self.ray.get([a.close.remote() for a in self.actors])
        finally:
            self.actors = []
            disconnect(self.ray, self._started)
