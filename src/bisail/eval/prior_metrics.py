"""The motion prior's dataset-level figures (docs: README, "Motion prior metrics").

- FID: Fréchet distance between Gaussians fitted to motion-encoder features of generated and of
  held-out dataset motions (``bisail.eval.motion_encoder``).
- Diversity ratio: mean pairwise distance between generated position trajectories over the same for
  dataset motions (1 = as diverse as the data).
- Coverage: share of the 2 cm voxels reached by dataset end displacements that samples reach too,
  per arm, averaged.
- Smoothness: mean squared second difference of decoded positions over time (m^2 per step^2).
- Time: median wall time of one 10-step DDIM sample of 32 motions.
"""

from __future__ import annotations

import time

import numpy as np
import torch

from bisail.core.motion import arms
from bisail.diffusion import MotionPrior, NoiseSchedule
from bisail.diffusion.data import MotionData
from bisail.eval.motion_encoder import MotionEncoder, fid_features, frechet_distance


def sample_time_ms(
    eps_fn, schedule: NoiseSchedule, n: int = 32, repeats: int = 21, horizon: int = 16, dim: int = 20
) -> float:
    """Median wall time (ms) of one DDIM sample of ``n`` motions."""
    x = torch.randn(n, horizon, dim, generator=torch.Generator().manual_seed(0))
    times = []
    with torch.inference_mode():
        for k in range(repeats + 5):
            start = time.perf_counter()
            schedule.sample(eps_fn, x)
            if k >= 5:  # warm-up
                times.append(time.perf_counter() - start)
    return 1e3 * float(np.median(times))


def _positions(motion: torch.Tensor) -> torch.Tensor:
    """Relative end-effector positions ``(B, N, 2, 3)`` of motions ``(B, N, 20)``."""
    return arms(motion)[..., 0:3]


def mean_pairwise_distance(motion: torch.Tensor) -> float:
    """Mean Euclidean distance between the flattened position trajectories of distinct motions."""
    flat = _positions(motion).reshape(len(motion), -1).double()
    d = torch.cdist(flat, flat)
    n = len(flat)
    return float(d.sum() / (n * (n - 1)))


def smoothness(motion: torch.Tensor) -> float:
    """Mean squared second difference of positions over time (m^2 per step^2)."""
    p = _positions(motion).double()
    return float(((p[:, 2:] - 2 * p[:, 1:-1] + p[:, :-2]) ** 2).sum(-1).mean())


def coverage(samples: torch.Tensor, reference: torch.Tensor, voxel: float = 0.02) -> float:
    """Share of the 2 cm voxels holding the reference's final displacements that samples reach too,
    per arm (3D), averaged over the two arms."""

    def cells(m: torch.Tensor, side: int) -> set[tuple[int, ...]]:
        end = _positions(m)[:, -1, side].numpy()
        return {tuple(c) for c in np.floor(end / voxel).astype(int)}

    shares = []
    for side in range(2):
        ref = cells(reference, side)
        shares.append(len(ref & cells(samples, side)) / max(len(ref), 1))
    return float(np.mean(shares))


def score_prior(
    prior: MotionPrior, reference: torch.Tensor, encoder: MotionEncoder, n: int, seed: int = 0, repeats: int = 21
) -> dict[str, float]:
    """FID, diversity ratio, coverage, smoothness and sampling time of ``prior`` against ``n``
    reference motions ``(n, N, D)``."""
    gen = torch.Generator().manual_seed(10_000 + seed)
    samples = torch.cat([prior.sample(min(500, n - k), generator=gen).motion for k in range(0, n, 500)]).float()
    ref = reference[:n].float()
    figures = {"sample_32_ms": sample_time_ms(prior.eps, prior.schedule, repeats=repeats)}
    if not torch.isfinite(samples).all():
        return {
            **figures,
            "fid": float("nan"),
            "diversity_ratio": float("nan"),
            "coverage": 0.0,
            "smoothness": float("nan"),
        }
    return {
        **figures,
        "fid": frechet_distance(fid_features(encoder, samples), fid_features(encoder, ref)),
        "diversity_ratio": mean_pairwise_distance(samples) / mean_pairwise_distance(ref),
        "coverage": coverage(samples, ref),
        "smoothness": smoothness(samples),
    }


def dataset_row(data: MotionData, encoder: MotionEncoder, n: int) -> dict[str, float]:
    """The floor: one held-out half scored against the other (``2 n`` validation motions needed)."""
    if len(data.val) < 2 * n:
        n = len(data.val) // 2
    a, b = data.val[:n].float(), data.val[n : 2 * n].float()
    return {
        "fid": frechet_distance(fid_features(encoder, b), fid_features(encoder, a)),
        "diversity_ratio": mean_pairwise_distance(b) / mean_pairwise_distance(a),
        "coverage": coverage(b, a),
        "smoothness": smoothness(b),
    }
