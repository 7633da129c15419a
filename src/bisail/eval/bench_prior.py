"""``bisail bench prior``: sampling time against network size, and dataset-level figures of a prior.

Speed: one 10-step DDIM sample of 32 motions, median over repeats, for a sweep of transformer sizes
(untrained weights: the time does not depend on them) and for the checkpoint under test. Quality
(when a checkpoint and a dataset are given): diversity and smoothness of samples relative to held-out
dataset motions, and coverage of the dataset's end displacements.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.motion import arms
from bisail.diffusion import BMPConfig, MotionPrior, NoiseSchedule
from bisail.diffusion.configuration_bmp import ARCHITECTURES
from bisail.diffusion.networks import build_network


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


def size_sweep(widths: tuple[int, ...], layers: tuple[int, ...], repeats: int) -> dict[str, dict[str, float]]:
    """BMP (transformer encoder) at each width x layers, then every Table II architecture at width 64,
    2 layers."""
    schedule = NoiseSchedule()
    configs = {f"bmp-{w}x{n}": BMPConfig(width=w, layers=n, heads=4) for w in widths for n in layers}
    short = {"transformer_decoder": "decoder", "transformer_encoder_decoder": "enc-dec", "unet1d": "unet1d"}
    for arch in ARCHITECTURES[1:]:
        configs[f"{short[arch]}-64x2"] = BMPConfig(architecture=arch, width=64, layers=2, heads=4)
    rows = {}
    for name, cfg in configs.items():
        net = build_network(cfg).eval()
        rows[name] = {
            "parameters": float(sum(p.numel() for p in net.parameters())),
            "sample_32_ms": sample_time_ms(net.eps, schedule, repeats=repeats),
        }
    return rows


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


def prior_quality(prior: MotionPrior, reference: torch.Tensor, n: int = 1000, seed: int = 0) -> dict[str, float]:
    gen = torch.Generator().manual_seed(seed)
    samples = torch.cat([prior.sample(min(250, n - k), generator=gen).motion for k in range(0, n, 250)]).float()
    ref = reference[:n].float()
    return {
        "diversity_ratio": mean_pairwise_distance(samples) / mean_pairwise_distance(ref),
        "smoothness": smoothness(samples),
        "dataset_smoothness": smoothness(ref),
        "coverage": coverage(samples, ref),
        "finite": float(torch.isfinite(samples).all()),
    }


def bench_prior(checkpoint: Path | None, data: Path | None, quick: bool) -> dict[str, Any]:
    torch.manual_seed(0)
    repeats = 21 if quick else 61
    rows = size_sweep((64, 128) if quick else (64, 128, 256), (2, 4) if quick else (2, 4, 8), repeats)
    result: dict[str, Any] = {"rows": rows, "threads": torch.get_num_threads()}
    if checkpoint is not None:
        prior = MotionPrior.load(checkpoint)
        row = {
            "parameters": float(sum(p.numel() for p in prior.network.parameters())),
            "sample_32_ms": sample_time_ms(prior.eps, prior.schedule, repeats=repeats),
        }
        if data is not None:
            from bisail.diffusion.data import load_motions

            row.update(prior_quality(prior, load_motions(data).val, n=500 if quick else 2000))
        rows[checkpoint.name] = row
    return result
