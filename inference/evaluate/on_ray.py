"""The evaluation loop on a Ray cluster (``meshcoder eval --ray ADDRESS``): one actor per worker, each with its
own warm reconstruction pool and executor, running :func:`inference.evaluate.runner.run_sample` as the local
loop does. Actors send each record back with its program and preview files, which are written here, so the
cluster's machines need not share this file system."""

from __future__ import annotations

import tempfile
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

from inference.evaluate.methods import WarmPools, resolve_method
from inference.evaluate.runner import record_all, run_sample, sample_executor
from inference.evaluate.samples import Sample
from inference.ray_cluster import ActorPool
from inference.scoring import CD_POINTS, VOXELS
from shape_api.atomic import write_bytes


class EvaluationWorker:
    """Evaluates samples one at a time with the method named by (method, level, budget_s, seed, up)."""

    def __init__(self, method: str, level: str, budget_s: float, seed: int, up: str, timeout: float,
                 cd_points: int = CD_POINTS, voxels: int = VOXELS) -> None:
        self.pools = WarmPools()
        self.method = resolve_method(method, level, budget_s, seed, up, self.pools)
        self.executor = sample_executor(timeout)
        self.cd_points, self.voxels = cd_points, voxels

    def run(self, sample: Sample) -> tuple[dict, dict[str, bytes]]:
        """The sample's record and the files it wrote (paths relative to the report folder)."""
        with tempfile.TemporaryDirectory(prefix="meshcoder-eval-") as tmp:
            row = run_sample(sample, self.method, self.executor, Path(tmp), self.cd_points, self.voxels)
            files = {p.relative_to(tmp).as_posix(): p.read_bytes() for p in Path(tmp).rglob("*") if p.is_file()}
        return row, files

    def close(self) -> None:
        self.executor.close()
        self.pools.close()


def evaluate_on_ray(samples: Iterable[Sample], address: str, workers: int, out_dir: str | Path, method: str,
                    level: str, budget_s: float, seed: int = 0, up: str = "y", timeout: float = 60.0,
                    cd_points: int = CD_POINTS, voxels: int = VOXELS,
                    on_result: Callable[[dict], None] | None = None) -> int:
    """:func:`inference.evaluate.evaluate` on ``workers`` Ray actors at ``address`` ('local' starts an instance);
    records are appended as they finish. Returns the number of samples evaluated. Raises RayError when Ray is
    missing or the cluster cannot be reached."""
    out = Path(out_dir)
    pool = ActorPool(address, workers, EvaluationWorker, {
        "method": method, "level": level, "budget_s": budget_s, "seed": seed, "up": up, "timeout": timeout,
        "cd_points": cd_points, "voxels": voxels})
    try:
        return record_all(_written(pool.run_unordered(samples), out), out, on_result)
    finally:
        pool.close()


def _written(replies: Iterable[tuple[int, tuple[dict, dict[str, bytes]]]], out: Path) -> Iterator[dict]:
    """Each actor's record, once the files it sent are written under ``out``."""
    for _, (row, files) in replies:
        for relative, data in files.items():
            (out / relative).parent.mkdir(parents=True, exist_ok=True)
            write_bytes(out / relative, data)
        yield row
