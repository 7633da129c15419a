"""Motions for training: read from a dataset store into memory, split by chunk into train / val."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from bisail.core.errors import DatasetError
from bisail.core.motion import MOTION_DIM


@dataclass
class MotionData:
    """``train (M, N, 20)`` and ``val (M', N, 20)`` float32 tensors (relative Motion layout) and the
    embodiment they come from."""

    train: torch.Tensor
    val: torch.Tensor
    embodiment: str


def load_motions(path: str | Path, val_fraction: float = 0.02, limit: int | None = None) -> MotionData:
    """Completed chunks of a dataset written by ``bisail datagen run``; the last chunks are the
    validation split (so it is the same for every run on the same store)."""
    from bisail.datagen.store import MotionStore  # the dataset format is owned by datagen

    store = MotionStore.open(path)
    done = np.flatnonzero(store.done())
    if len(done) == 0:
        raise DatasetError(f"{path}: no completed chunk to train on")
    n_val = max(1, round(val_fraction * len(done))) if len(done) > 1 else 0
    parts = []
    for i in done:
        parts.append(np.asarray(store.array("data/motion")[store.chunk_rows(int(i))]))
        if limit is not None and sum(len(p) for p in parts) >= limit + (n_val * store.chunk_size):
            break
    motions = torch.from_numpy(np.concatenate(parts))
    if motions.ndim != 3 or motions.shape[-1] != MOTION_DIM or not torch.isfinite(motions).all():
        raise DatasetError(f"{path}: data/motion must be finite (M, N, {MOTION_DIM})")
    n_val_rows = n_val * store.chunk_size if n_val else 0
    val, train = motions[len(motions) - n_val_rows :], motions[: len(motions) - n_val_rows]
    if limit is not None:
        train = train[:limit]
    return MotionData(train, val if len(val) else train[:256], store.embodiment)
