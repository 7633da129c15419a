"""Running data generation: the dexterity map, then chunks on a local process pool or on Ray.

Workers only compute; the driver process alone writes the store, in whatever order chunks finish,
so the dataset is the same for any number of workers and either executor.
"""

from __future__ import annotations

import os
import shutil
import time
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from bisail.core.errors import ConfigError, DatasetError, MissingDependencyError
from bisail.datagen.config import DatagenConfig
from bisail.datagen.dexterity import ArmDexterity, DexterityMap, build_arm_dexterity, build_dexterity_map
from bisail.datagen.pipeline import REASONS, STAGES, ChunkGenerator, ChunkResult
from bisail.datagen.store import MotionStore, is_empty_shell
from bisail.embodiment import DualArm

# Per worker process: the generator built once from (robot, map path, config).
_WORKER: dict[str, Any] = {}


@dataclass
class Progress:
    """What a progress display needs after each written chunk."""

    valid: int = 0
    attempts: int = 0
    target: int = 0
    elapsed: float = 0.0
    timings: dict[str, float] = field(default_factory=lambda: dict.fromkeys(STAGES, 0.0))
    rejections: dict[str, int] = field(default_factory=lambda: dict.fromkeys(REASONS, 0))

    @property
    def rejection_rate(self) -> float:
        return 1 - self.valid / self.attempts if self.attempts else 0.0

    @property
    def rate(self) -> float:
        return self.valid / self.elapsed if self.elapsed > 0 else 0.0


def _generator(robot: str, map_path: str, cfg: dict) -> ChunkGenerator:
    key = (robot, map_path, repr(sorted(cfg.items())))
    if _WORKER.get("key") != key:
        _WORKER["key"] = key
        _WORKER["gen"] = ChunkGenerator(DualArm.load(robot), DexterityMap.load(map_path), DatagenConfig.from_dict(cfg))
    return _WORKER["gen"]


def chunk_task(robot: str, map_path: str, cfg: dict, index: int, size: int) -> ChunkResult:
    """The unit of work, the same for every executor: one chunk of ``size`` valid motions."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    return _generator(robot, map_path, cfg).generate(index, size)


def _map_task(robot: str, cfg: dict, side: int) -> ArmDexterity:
    return build_arm_dexterity(DualArm.load(robot), side, DatagenConfig.from_dict(cfg).dexterity, None)


def ensure_dexterity_map(
    target: Path,
    robot: DualArm,
    robot_arg: str,
    cfg: DatagenConfig,
    workers: int,
    map_path: Path | None,
    log: Callable[[str], None],
) -> Path:
    """The dexterity map at ``target``: already there (resume), copied from ``map_path``, or computed
    (one arm per process when ``workers >= 2``)."""
    if target.is_file():
        return target
    if map_path is not None:
        dex = DexterityMap.load(map_path)
        if dex.embodiment != robot.name:
            raise ConfigError(f"{map_path}: dexterity map of '{dex.embodiment}', expected '{robot.name}'")
        if dex.config != cfg.dexterity:
            raise ConfigError(f"{map_path}: computed with other dexterity settings than this run's ({dex.config})")
    else:
        log(f"computing the dexterity map of {robot.name} (voxel {cfg.dexterity.voxel} m)")
        t0 = time.perf_counter()
        if workers >= 2:
            with ProcessPoolExecutor(2, mp_context=get_context("spawn")) as pool:  # one arm per process
                arms = tuple(pool.map(_map_task, [robot_arg] * 2, [cfg.to_dict()] * 2, [0, 1]))
            dex = DexterityMap(robot.name, cfg.dexterity, arms)  # type: ignore[arg-type]
        else:
            dex = build_dexterity_map(robot, cfg.dexterity)
        log(f"dexterity map done in {time.perf_counter() - t0:.0f} s")
    dex.save(target)
    return target


def _local(robot: str, map_path: str, cfg: dict, todo: list[tuple[int, int]], workers: int) -> Iterator[ChunkResult]:
    if workers <= 1:
        for index, size in todo:
            yield chunk_task(robot, map_path, cfg, index, size)
        return
    with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as pool:
        pending: set[Future[ChunkResult]] = set()
        queue = list(todo)
        while queue or pending:
            while queue and len(pending) < 2 * workers:  # bounded: results are held in memory until written
                index, size = queue.pop(0)
                pending.add(pool.submit(chunk_task, robot, map_path, cfg, index, size))
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                yield future.result()


def _ray(
    robot: str, map_path: str, cfg: dict, todo: list[tuple[int, int]], workers: int, address: str | None
) -> Iterator[ChunkResult]:
    try:
        import ray
    except ImportError:
        raise MissingDependencyError("--executor ray needs Ray: pip install 'bisail[ray]'") from None
    started = not ray.is_initialized()
    if started:
        ray.init(
            address=address,
            num_cpus=None if address else workers,
            include_dashboard=False,
            log_to_driver=False,
            ignore_reinit_error=True,
        )
    try:
        remote = ray.remote(chunk_task)
        queue = list(todo)
        pending: list[Any] = []  # ray object references
        limit = 2 * max(workers, 1)
        while queue or pending:
            while queue and len(pending) < limit:
                index, size = queue.pop(0)
                pending.append(remote.remote(robot, map_path, cfg, index, size))
            ready, pending = ray.wait(pending, num_returns=1)
            for ref in ready:
                yield ray.get(ref)
    finally:
        if started:
            ray.shutdown()


def run_datagen(
    robot_arg: str,
    out: str | Path,
    n_motions: int,
    cfg: DatagenConfig | None = None,
    workers: int = 1,
    executor: str = "local",
    resume: bool = False,
    ray_address: str | None = None,
    map_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
    log: Callable[[str], None] = lambda _: None,
    fail_after: int | None = None,
) -> dict[str, Any]:
    """Generate (or finish) a dataset of ``n_motions`` valid motions at ``out``; returns its summary.

    ``fail_after`` (tests only) raises after that many chunks were written, leaving the next chunk's
    data written but not marked done, as a kill in the middle of a write would.
    """
    cfg = (cfg or DatagenConfig()).validate()
    if n_motions < 1:
        raise ConfigError(f"--motions {n_motions}: expected at least 1")
    if not 0 <= cfg.seed < 2**63:
        raise ConfigError(f"--seed {cfg.seed}: expected 0 <= seed < 2**63")
    if workers < 1:
        raise ConfigError(f"--workers {workers}: expected at least 1")
    if executor not in ("local", "ray"):
        raise ConfigError(f"--executor {executor}: expected 'local' or 'ray'")
    robot = DualArm.load(robot_arg)
    out = Path(out)
    if resume and is_empty_shell(out):  # an older bisail killed while creating it: nothing written yet
        log(f"{out}: an empty dataset left by a killed run; creating it again")
        shutil.rmtree(out)
        resume = False
    if resume:
        if not out.exists():
            raise DatasetError(f"{out}: nothing to resume (no dataset there)")
        store = MotionStore.resume(out, robot.name, cfg, n_motions)
    else:
        store = MotionStore.create(out, robot.name, str(robot_arg), cfg, n_motions, robot.nq)
    dex_path = ensure_dexterity_map(store.dexterity_path, robot, robot_arg, cfg, workers, map_path, log)
    done = store.done()
    todo = [(int(i), store.chunk_rows(int(i)).stop - store.chunk_rows(int(i)).start) for i in np.flatnonzero(~done)]
    before = store.summary()  # a resumed run counts what is already written
    progress = Progress(valid=before["valid_written"], attempts=before["attempts"], target=n_motions)
    already = progress.valid
    t0 = time.perf_counter()
    results = (
        _local(str(robot_arg), str(dex_path), cfg.to_dict(), todo, workers)
        if executor == "local"
        else _ray(str(robot_arg), str(dex_path), cfg.to_dict(), todo, workers, ray_address)
    )
    written = 0
    for result in results:
        if fail_after is not None and written >= fail_after:
            store.write_chunk(result, mark_done=False)
            raise RuntimeError(f"injected failure after {written} chunks")
        store.write_chunk(result)
        written += 1
        progress.valid += len(result.motion)
        progress.attempts += result.attempts
        for stage, seconds in result.timings.items():
            progress.timings[stage] += seconds
        for reason, count in zip(REASONS, result.rejections, strict=True):
            progress.rejections[reason] += int(count)
        progress.elapsed = time.perf_counter() - t0
        if on_progress is not None:
            on_progress(progress)
    summary = store.summary()
    elapsed = time.perf_counter() - t0
    summary.update(
        {
            "elapsed_s": elapsed,
            "new_motions": progress.valid - already,
            "valid_per_s": (progress.valid - already) / elapsed if elapsed > 0 else 0.0,
            "stage_seconds": progress.timings,
            "workers": workers,
            "executor": executor,
        }
    )
    return summary
