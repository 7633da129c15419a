"""Plots of the motion-prior dataset and the dexterity map (matplotlib, headless); the figures come
from ``bisail.datagen.stats`` and the map."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bisail.core.files import write_atomic
from bisail.datagen.dexterity import DexterityMap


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
