"""What a dataset holds: counts, rejection reasons, coverage (its pictures: ``bisail.datagen.plots``)."""

from __future__ import annotations

from typing import Any

import numpy as np

from bisail.datagen.pipeline import GRIPPER_PATTERNS, PAIRINGS
from bisail.datagen.store import MotionStore

_ARM_POS = (slice(0, 3), slice(10, 13))


def dataset_stats(store: MotionStore, max_points: int = 20_000, seed: int = 0) -> tuple[dict[str, Any], dict]:
    """Figures over every completed chunk, and a subsample of positions for plots.

    Returns ``(stats, samples)``; ``samples`` holds ``start (S, 2, 3)``, ``goal (S, 2, 3)`` and the
    end-effector ``path_length (M', 2)`` (m) of every motion read.
    """
    rng = np.random.default_rng(seed)
    done = np.flatnonzero(store.done())
    per_chunk = max(1, max_points // max(len(done), 1))
    starts, goals, lengths, displacement = [], [], [], []
    pairing = np.zeros(len(PAIRINGS), dtype=np.int64)
    gripper = np.zeros(len(GRIPPER_PATTERNS), dtype=np.int64)
    lo, hi = np.full((2, 3), np.inf), np.full((2, 3), -np.inf)
    for i in done:
        rows = store.chunk_rows(int(i))
        motion = np.asarray(store.array("data/motion")[rows])
        start = np.asarray(store.array("data/start_pose")[rows])[:, :, :3, 3]  # (C, 2, 3)
        rel = np.stack([motion[:, :, s] for s in _ARM_POS], axis=2)  # (C, N, 2, 3)
        pos = start[:, None] + rel
        lengths.append(np.linalg.norm(np.diff(pos, axis=1), axis=-1).sum(axis=1))
        displacement.append(np.linalg.norm(rel[:, -1], axis=-1))
        lo, hi = np.minimum(lo, pos.min(axis=(0, 1))), np.maximum(hi, pos.max(axis=(0, 1)))
        pick = rng.choice(len(motion), size=min(per_chunk, len(motion)), replace=False)
        starts.append(start[pick])
        goals.append(pos[pick, -1])
        pairing += np.bincount(np.asarray(store.array("data/pairing")[rows]), minlength=len(PAIRINGS))
        gripper += np.bincount(np.asarray(store.array("data/gripper")[rows]), minlength=len(GRIPPER_PATTERNS))
    summary = store.summary()
    if not len(done):
        return summary, {}
    length, disp = np.concatenate(lengths), np.concatenate(displacement)
    stats = {
        **summary,
        "pairing": dict(zip(PAIRINGS, pairing.tolist(), strict=True)),
        "gripper_patterns": dict(zip(GRIPPER_PATTERNS, gripper.tolist(), strict=True)),
        "coverage": {side: {"min": lo[k].tolist(), "max": hi[k].tolist()} for k, side in enumerate(("left", "right"))},
        "path_length_m": {
            "mean": float(length.mean()),
            "p50": float(np.median(length)),
            "p95": float(np.percentile(length, 95)),
            "max": float(length.max()),
        },
        "goal_distance_m": {
            "mean": float(disp.mean()),
            "p50": float(np.median(disp)),
            "p95": float(np.percentile(disp, 95)),
            "max": float(disp.max()),
        },
    }
    return stats, {"start": np.concatenate(starts), "goal": np.concatenate(goals), "path_length": length}
