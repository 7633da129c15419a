"""Pictures of a motion prior: PCA of generated against dataset motions, and sampled end-effector
paths in 3D."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from bisail.core.motion import arms


def pca_project(reference: np.ndarray, *others: np.ndarray, k: int = 2) -> tuple[list[np.ndarray], np.ndarray]:
    """Fit a ``k``-component PCA on ``reference (M, F)`` (standardised by its own mean and std, floored
    at ``0.01``: the first step of every motion is the identity, std 0) and project it and ``others``;
    returns the projections and the explained-variance ratios ``(k,)``."""
    mean, std = reference.mean(0), np.maximum(reference.std(0), 0.01)
    z = (reference - mean) / std
    _, s, vt = np.linalg.svd(z, full_matrices=False)
    ratio = s[:k] ** 2 / (s**2).sum()
    return [((x - mean) / std) @ vt[:k].T for x in (reference, *others)], ratio


def plot_prior(
    samples: torch.Tensor, reference: torch.Tensor, starts: torch.Tensor, title: str, path: str | Path
) -> Path:
    """A PNG: PCA of ``samples`` and ``reference`` motions ``(M, N, 20)``, and a 3x3 grid of sampled
    paths, each placed at a dataset start pose ``starts (S, 2, 4, 4)`` (world frame, metres)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = min(len(samples), len(reference))
    flat = [m[:n].reshape(n, -1).double().numpy() for m in (reference, samples)]
    (ref_2d, gen_2d), ratio = pca_project(flat[0], flat[1])
    fig = plt.figure(figsize=(17, 7.5))
    grid = fig.add_gridspec(3, 6)
    ax = fig.add_subplot(grid[:, :3])
    ax.scatter(ref_2d[:, 0], ref_2d[:, 1], s=3, alpha=0.35, color="tab:gray", label=f"dataset (held out, {n})")
    ax.scatter(gen_2d[:, 0], gen_2d[:, 1], s=3, alpha=0.35, color="tab:orange", label=f"prior samples ({n})")
    ax.set_xlabel(f"PC 1 ({100 * ratio[0]:.0f}% of variance)")
    ax.set_ylabel(f"PC 2 ({100 * ratio[1]:.0f}%)")
    ax.set_title("PCA of whole motions (16 x 20, fitted on the dataset)")
    ax.legend(markerscale=5)
    pos = arms(samples.double())[..., 0:3].numpy()  # (M, N, 2, 3) displacements from the start
    base = starts.double().numpy()[..., :3, 3]  # (S, 2, 3)
    for k in range(9):
        ax3 = fig.add_subplot(grid[k // 3, 3 + k % 3], projection="3d")
        for side, colour in ((0, "tab:blue"), (1, "tab:red")):
            path3 = base[k % len(base), side] + pos[k, :, side]
            ax3.plot(*path3.T, color=colour, lw=1.5)
            ax3.scatter(*path3[0], color=colour, s=12, marker="o")
            ax3.scatter(*path3[-1], color=colour, s=18, marker="^")
        both = base[k % len(base)][:, None] + pos[k].transpose(1, 0, 2)  # (2, N, 3)
        centre, half = both.reshape(-1, 3).mean(0), np.ptp(both.reshape(-1, 3), axis=0).max() / 2 + 0.02
        ax3.set(xlim=(centre[0] - half, centre[0] + half), ylim=(centre[1] - half, centre[1] + half))
        ax3.set_zlim(centre[2] - half, centre[2] + half)
        ax3.set_title(f"sample {k}", fontsize=8)
        ax3.tick_params(labelsize=6)
    fig.text(0.75, 0.02, "end-effector paths (m): left arm blue, right red; o start, ^ end", ha="center")
    fig.suptitle(title)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
