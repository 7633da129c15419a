"""A picture of one adaptation: the candidate population, the original and the chosen motion."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from bisail.core.files import write_atomic
from bisail.core.motion import decode_from_start
from bisail.modulation import Adaptation
from bisail.tasks.scene import Scene


def _paths(motion: torch.Tensor, scene: Scene) -> np.ndarray:
    """World paths ``(B, 16, 3)`` of the midpoint between the two end effectors."""
    return decode_from_start(motion, scene.start).pos.mean(dim=2).numpy()


def plot_population(result: Adaptation, scene: Scene, path: str | Path, title: str = "") -> Path:
    """Side (x-z) and top (x-y) views of every candidate's hand midpoint path, coloured by reward, with
    the original (dashed) and the chosen motion (red), the scene's objects and keypoints; and the best
    and mean reward per round. Written atomically as PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    cand, orig, best = (_paths(m, scene) for m in (result.candidates, result.original, result.motion))
    r = result.candidate_rewards.numpy()
    shown = r > -1e5  # not the invalid ones
    lo, hi = np.percentile(r[shown], [5, 100]) if shown.any() else (0.0, 1.0)
    cmap = plt.get_cmap("viridis")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), gridspec_kw={"width_ratios": [1, 1, 0.8]})
    for ax, (i, j, label) in zip(axes[:2], [(0, 2, "z (m)"), (0, 1, "y (m)")], strict=True):
        for obj in scene.objects.values():
            if obj.holder is not None:
                continue
            box = obj.footprint()
            ax.add_patch(Rectangle((box[0, i], box[0, j]), *(box[1, [i, j]] - box[0, [i, j]]), color="0.85", zorder=0))
            ax.text(box[0, i], box[1, j], obj.name, fontsize=7, color="0.4", va="bottom")
        for k in np.argsort(r):
            if shown[k]:
                c = cmap(float(np.clip((r[k] - lo) / max(hi - lo, 1e-9), 0, 1)))
                ax.plot(cand[k, :, i], cand[k, :, j], color=c, lw=0.8, alpha=0.7)
        ax.plot(orig[0, :, i], orig[0, :, j], "k--", lw=1.8, label="original")
        ax.plot(best[0, :, i], best[0, :, j], color="tab:red", lw=2.5, label="adapted")
        for name, p in scene.keypoints.items():
            ax.plot(p[i], p[j], "k.", ms=4)
            ax.annotate(name, (p[i], p[j]), fontsize=6, color="0.3")
        ax.set_xlabel("x (m)")
        ax.set_ylabel(label)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title("side view" if j == 2 else "top view")
    axes[0].legend(fontsize=8, loc="best")
    rounds = np.arange(len(result.history))
    axes[2].plot(rounds, [h["best"] for h in result.history], "o-", label="best")
    axes[2].plot(rounds, [max(h["mean"], lo) for h in result.history], "s--", label="mean (floored)")
    axes[2].set_xlabel("round k")
    axes[2].set_ylabel("reward")
    axes[2].set_title("search")
    axes[2].legend(fontsize=8)
    fig.suptitle(title or "candidate population (colour: reward)")
    fig.tight_layout()
    try:
        return write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=110, format="png"), "--out")
    finally:
        plt.close(fig)
