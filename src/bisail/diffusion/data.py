"""Motions for training: read from a dataset store into memory, split by chunk into train / val."""

from __future__ import annotations

from dataclasses import dataclass, field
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
    train_labels: dict[str, torch.Tensor] = field(default_factory=dict)  # per-motion ``data/<key>`` arrays
    val_labels: dict[str, torch.Tensor] = field(default_factory=dict)


def load_motions(
    path: str | Path, val_fraction: float = 0.02, limit: int | None = None, labels: tuple[str, ...] = ()
) -> MotionData:
    """Completed chunks of a dataset written by ``bisail datagen run``; the last chunks are the
    validation split (so it is the same for every run on the same store). ``labels`` names further
    per-motion arrays to read beside the motions (e.g. ``("pairing", "gripper")``)."""
    from bisail.datagen.store import MotionStore  # the dataset format is owned by datagen

    store = MotionStore.open(path)
    done = np.flatnonzero(store.done())
    if len(done) == 0:
        raise DatasetError(f"{path}: no completed chunk to train on")
    n_val = max(1, round(val_fraction * len(done))) if len(done) > 1 else 0
    train_chunks, val_chunks = done[: len(done) - n_val], done[len(done) - n_val :]

    def read(chunks: np.ndarray, cap: int | None, key: str = "motion") -> torch.Tensor:
        parts, total = [], 0
        for i in chunks:
            if cap is not None and total >= cap:
                break
            part = np.asarray(store.array(f"data/{key}")[store.chunk_rows(int(i))])
            parts.append(part)
            total += len(part)
        if not parts:
            return torch.zeros((0, store.config.steps, MOTION_DIM)) if key == "motion" else torch.zeros(0)
        out = torch.from_numpy(np.concatenate(parts))
        return out[:cap] if cap is not None else out

    for key in labels:
        if f"data/{key}" not in store.group:
            raise DatasetError(f"{path}: has no per-motion array 'data/{key}'")
    train, val = read(train_chunks, limit), read(val_chunks, None)
    train_labels = {key: read(train_chunks, limit, key) for key in labels}
    val_labels = {key: read(val_chunks, None, key) for key in labels}
    for name, split in (("train", train), ("validation", val)):
        if not torch.isfinite(split).all():
            raise DatasetError(f"{path}: the {name} motions contain NaN or infinite values")
    if len(val) == 0:
        val, val_labels = train[:256], {key: v[:256] for key, v in train_labels.items()}
    return MotionData(train, val, store.embodiment, train_labels, val_labels)
