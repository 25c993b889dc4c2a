"""The dataset job on a Ray cluster: one actor per worker, each keeping a warm Blender executor.

Ray is optional (``pip install 'meshcoder-studio[ray]'``); without it :class:`RaySynth` raises a
``DatasetError`` saying so. :class:`SynthesisWorker` is the actor body and works without Ray too.
"""

from __future__ import annotations

from collections.abc import Sequence

from inference.ray_cluster import RayError, connect, disconnect
from inference.synthesis.dataset import DatasetError
from inference.synthesis.pipeline import executor_runner, synthesize


class SynthesisWorker:
    """Synthesises batches of jobs on its own long-lived ``Executor``."""

    def __init__(self, **executor_kwargs: object) -> None:
        from shape_api.executor import Executor

        executor_kwargs.setdefault("incremental", False)
        self.executor = Executor(**executor_kwargs)
        self.runner = executor_runner(self.executor)

    def run(self, kind: str, jobs: Sequence[tuple[str, int]], n_points: int) -> list:
        return synthesize(kind, [tuple(j) for j in jobs], self.runner, n_points)

    def close(self) -> None:
        self.executor.close()


class RaySynth:
    """A ``Synth`` spreading each batch over ``workers`` Ray actors; ``close()`` stops them (and Ray if started)."""

    def __init__(self, address: str, workers: int, **executor_kwargs: object) -> None:
        try:
            self.ray, self._started = connect(address, workers)
        except RayError as exc:
            raise DatasetError(f"dataset: {exc}") from exc
        actor = self.ray.remote(num_cpus=1)(SynthesisWorker)
        self.actors = [actor.remote(**executor_kwargs) for _ in range(workers)]

    def __call__(self, kind: str, jobs: Sequence[tuple[str, int]], n_points: int) -> list:
        k = len(self.actors)
        chunks = [list(jobs[i::k]) for i in range(k)]
        refs = [a.run.remote(kind, c, n_points) for a, c in zip(self.actors, chunks, strict=True) if c]
        parts = self.ray.get(refs)
        out: list = [None] * len(jobs)
        for i, res in enumerate(parts):
            out[i::k] = res
        return out

    def close(self) -> None:
        for a in self.actors:
            self.ray.get(a.close.remote())
        self.actors = []
        disconnect(self.ray, self._started)

