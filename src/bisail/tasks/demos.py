"""The demonstration dataset a task policy trains on: scripted demos that succeed when executed.

A store of kind ``bisail.demos`` (``bisail.core.store``): ``data/motion (M, 16, 20)`` (relative Motion
layout), ``data/obs (M, O)`` (the task's observation of the demo's scene) and ``data/seed (M,)``;
attributes name the task, the embodiment and the observation's fields. Written under a temporary
name and renamed, so a half-written dataset is never read as whole.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.errors import DatasetError, TaskError
from bisail.core.motion import HORIZON, MOTION_DIM
from bisail.core.store import ArraySpec, Schema, open_store, read_array, write_store
from bisail.tasks.base import KitchenTask
from bisail.tasks.scene import Scene

DEMO_ARRAYS = (
    ArraySpec("data/motion", "f", (HORIZON, MOTION_DIM)),
    ArraySpec("data/obs", "f", (None,)),
    ArraySpec("data/seed", "i"),
)
DEMO_ATTRS = ("task", "embodiment", "obs_names")
SCHEMA = Schema("bisail.demos", "demo dataset written by 'bisail train policy'", 1, DEMO_ARRAYS, DEMO_ATTRS)


@dataclass
class Demos:
    motion: torch.Tensor  # (M, 16, 20)
    obs: torch.Tensor  # (M, O)
    seeds: np.ndarray  # (M,)
    task: str
    embodiment: str
    attempts: int


def generate_demos(
    task: KitchenTask,
    seeds: int,
    per_seed: int = 4,
    first_seed: int = 0,
    on_progress: Callable[[int], None] | None = None,
    broad: float = 0.0,
    shapes: float = 0.0,
) -> Demos:
    """``per_seed`` noisy scripted demos in each of ``seeds`` scenes; keeps those the task predicate
    accepts after execution. A share ``broad`` of them follows a random plan within what the task
    means (``KitchenTask.broad_plan``) instead of the nominal one; a share ``shapes`` of the scenes has
    random object geometry (``KitchenTask.shape_changes``; a scene whose start that geometry makes
    unreachable or colliding falls back to the nominal objects). Either at 0 gives the same demos as
    without it: each draws from its own generator."""
    motions, obs, kept_seeds, attempts = [], [], [], 0
    for k, seed in enumerate(range(first_seed, first_seed + seeds)):
        scene = shaped_scene(task, seed, shapes)
        rng = np.random.default_rng(10_000 + seed)
        plans = [task.broad_plan(scene, rng) if rng.random() < broad else {} for _ in range(per_seed)]
        batch = torch.cat([task.demo(scene, rng, plan=plan) for plan in plans])
        ok = task.success(task.execute(batch, scene), scene).ok
        attempts += per_seed
        motions.append(batch[ok])
        obs.append(np.repeat(task.observation(scene)[None], int(ok.sum()), axis=0))
        kept_seeds.append(np.full(int(ok.sum()), seed))
        if on_progress:
            on_progress(k + 1)
    motion = torch.cat(motions)
    if len(motion) == 0:
        raise DatasetError(f"task {task.name!r}: no scripted demo succeeded in {seeds} seeds")
    return Demos(
        motion,
        torch.as_tensor(np.concatenate(obs)).float(),
        np.concatenate(kept_seeds),
        task.name,
        task.embodiment,
        attempts,
    )


def shaped_scene(task: KitchenTask, seed: int, share: float) -> Scene:
    """The demo scene of ``seed``: with probability ``share`` (its own generator, seeded by ``seed``) its
    objects reshaped by ``task.shape_changes``, else (or where the reshaped start is not reachable) the
    nominal one."""
    rng = np.random.default_rng(20_000 + seed)
    if share > 0 and rng.random() < share and (shapes := task.shape_changes(rng)):
        try:
            return task.scene(seed, shapes=shapes)
        except TaskError:
            pass
    return task.scene(seed)


def split_rows(seeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Training and validation rows of a demo set by its ``seeds (M,)``: the scenes of the last tenth of
    the seeds validate (a scene's demos never on both sides)."""
    cut = np.quantile(seeds, 0.9)
    train_rows, val_rows = np.flatnonzero(seeds <= cut), np.flatnonzero(seeds > cut)
    return train_rows, val_rows if len(val_rows) else train_rows[:64]


def save_demos(demos: Demos, path: str | Path, obs_names: list[str]) -> Path:
    arrays = {"motion": demos.motion.numpy(), "obs": demos.obs.numpy(), "seed": demos.seeds.astype(np.int64)}
    arrays = {f"data/{name}": data for name, data in arrays.items()}
    return write_store(path, SCHEMA, arrays, {"task": demos.task, "embodiment": demos.embodiment,
                                              "obs_names": obs_names, "attempts": demos.attempts})  # fmt: skip


def load_demos(path: str | Path) -> Demos:
    group = open_store(path, SCHEMA)
    attrs: dict[str, Any] = dict(group.attrs)
    try:
        attempts = int(attrs.get("attempts", 0))
    except (TypeError, ValueError):
        raise DatasetError(f"{path}: its 'attempts' attribute is {attrs.get('attempts')!r}, expected a count") from None
    return Demos(
        torch.as_tensor(read_array(group, "data/motion")),
        torch.as_tensor(read_array(group, "data/obs")),
        read_array(group, "data/seed"),
        str(attrs["task"]),
        str(attrs["embodiment"]),
        attempts,
    )
