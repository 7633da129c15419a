"""What a dataset holds: counts, rejection reasons, coverage, and pictures of it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from bisail.core.files import write_atomic
from bisail.datagen.dexterity import DexterityMap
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


def plot_dataset(samples: dict, title: str, path: str | Path) -> Path:
    """A PNG: start and goal positions seen from above and from the side, and motion lengths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(16, 5))
    colours = {"left": "tab:blue", "right": "tab:red"}
    for k, side in enumerate(("left", "right")):
        start, goal = samples["start"][:, k], samples["goal"][:, k]
        for ax, (a, b) in zip(axes[:2], ((0, 1), (0, 2)), strict=True):
            ax.scatter(goal[:, a], goal[:, b], s=1, alpha=0.15, color=colours[side], label=f"{side} goals")
            ax.scatter(
                start[:, a],
                start[:, b],
                s=4,
                alpha=0.6,
                color="k" if k == 0 else "tab:gray",
                marker="x",
                label=f"{side} starts",
            )
    for ax, (xl, yl, name) in zip(
        axes[:2], (("x (m)", "y (m)", "top view"), ("x (m)", "z (m)", "side view")), strict=True
    ):
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.set_title(name)
        ax.set_aspect("equal", adjustable="datalim")
    axes[0].legend(markerscale=6, loc="best", fontsize=8)
    lengths = samples["path_length"]
    axes[2].hist(lengths[:, 0], bins=60, alpha=0.6, color=colours["left"], label="left")
    axes[2].hist(lengths[:, 1], bins=60, alpha=0.6, color=colours["right"], label="right")
    axes[2].set_xlabel("end-effector path length (m)")
    axes[2].set_ylabel("motions")
    axes[2].set_title("motion lengths")
    axes[2].legend()
    fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_dexterity(dex: DexterityMap, path: str | Path) -> Path:
    """A PNG: reachable voxels of each arm in 3D coloured by max omega, and a top view of the
    reachability ratio (max over height)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(14, 10))
    vmax = max(float(a.max_omega.max()) for a in dex.arms) or 1.0
    for k, (side, arm) in enumerate(zip(("left", "right"), dex.arms, strict=True)):
        centers, reach = arm.centers, arm.ratio > 0
        ax = fig.add_subplot(2, 2, k + 1, projection="3d")
        sc = ax.scatter(*centers[reach].T, c=arm.max_omega[reach], s=4, cmap="viridis", vmin=0, vmax=vmax)
        ax.set_title(f"{side} arm: {reach.sum()} reachable voxels of {len(reach)}")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
        fig.colorbar(sc, ax=ax, shrink=0.6, label="max ω = sqrt(det(J Jᵀ))")
        ax2 = fig.add_subplot(2, 2, k + 3)
        top = arm.ratio.reshape(arm.shape).max(axis=2).T
        extent = (
            arm.origin[0] - arm.voxel / 2,
            arm.origin[0] + (arm.shape[0] - 0.5) * arm.voxel,
            arm.origin[1] - arm.voxel / 2,
            arm.origin[1] + (arm.shape[1] - 0.5) * arm.voxel,
        )
        im = ax2.imshow(top, origin="lower", extent=extent, cmap="magma", vmin=0, vmax=1)
        ax2.set_title(f"{side} arm: reachability ratio (max over z)")
        ax2.set_xlabel("x (m)")
        ax2.set_ylabel("y (m)")
        fig.colorbar(im, ax=ax2, shrink=0.8)
    fig.suptitle(
        f"dexterity map of {dex.embodiment} (voxel {dex.config.voxel} m, {len(dex.arms[0].orientations)} orientations)"
    )
    fig.tight_layout()
    return _save(fig, path)


def _save(fig: Any, path: str | Path) -> Path:
    import matplotlib.pyplot as plt

    try:
        return write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=110, format="png"), "--plot")
    finally:
        plt.close(fig)
