"""``bisail bench prior``: paper Table II (architecture variants trained on the same data with the same
budget, mean and std over seeds), the size/quality trade-off, and sampling time against network size.

Speed: one 10-step DDIM sample of 32 motions, median over repeats, for a sweep of sizes (untrained
weights: the time does not depend on them). Quality: the figures of ``bisail.eval.prior_metrics`` on
held-out dataset motions, FID on the shipped motion encoder.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from bisail.core.errors import DatasetError
from bisail.diffusion import BMPConfig, MotionPrior, NoiseSchedule
from bisail.diffusion.networks import build_network
from bisail.eval.prior_metrics import sample_time_ms, score_prior
from bisail.eval.prior_variants import VARIANTS, Budget, Progress, size_variants, table2


@dataclass(frozen=True)
class BenchMode:
    steps: int
    batch: int
    motions: int | None  # training motions (None: all)
    eval_samples: int
    seeds: int
    widths: tuple[int, ...]
    layers: tuple[int, ...]
    repeats: int


QUICK = BenchMode(200, 128, 100_000, 1000, 3, (64, 128), (2, 4), 21)
FULL = BenchMode(20_000, 256, None, 5000, 3, (64, 128, 256), (2, 4, 8), 61)


def size_sweep(widths: tuple[int, ...], layers: tuple[int, ...], repeats: int) -> dict[str, dict[str, float]]:
    """Sampling time of BMP (transformer encoder) at each width x layers, then of every Table II
    architecture at width 64, 2 layers."""
    schedule = NoiseSchedule()
    configs = {f"bmp-{w}x{n}": BMPConfig(width=w, layers=n, heads=4) for w in widths for n in layers}
    for name, variant in VARIANTS.items():
        if variant.network.architecture != "transformer_encoder":
            configs[f"{name}-64x2"] = variant.network
    rows = {}
    for name, cfg in configs.items():
        net = build_network(cfg).eval()
        rows[name] = {
            "parameters": float(sum(p.numel() for p in net.parameters())),
            "sample_32_ms": sample_time_ms(net.eps, schedule, repeats=repeats),
        }
    return rows


def bench_prior(
    data: Path,
    encoder_path: Path,
    mode: BenchMode,
    work: Path,
    checkpoint: Path | None = None,
    variants: bool = True,
    on_progress: Progress | None = None,
) -> dict[str, Any]:
    """``{"rows": Table II (+ dataset, + the checkpoint), "sizes": trade-off, "speed": sweep, ...}``."""
    from bisail.diffusion.data import load_motions
    from bisail.eval.motion_encoder import MotionEncoder

    if (variants or checkpoint is not None) and not data.exists():
        raise DatasetError(
            f"{data}: no such dataset; generate one with "
            f"'bisail datagen run --robot aloha --motions 1000000 --out {data}'"
        )
    torch.manual_seed(0)
    result: dict[str, Any] = {"threads": torch.get_num_threads(), "mode": mode.__dict__}
    result["speed"] = size_sweep(mode.widths, mode.layers, mode.repeats)
    if not variants and checkpoint is None:
        result["rows"] = {}
        return result
    motions = load_motions(data, limit=mode.motions)
    encoder, enc_cfg = MotionEncoder.load(encoder_path)
    if enc_cfg.get("embodiment") != motions.embodiment:
        raise DatasetError(
            f"{encoder_path}: a motion encoder for {enc_cfg.get('embodiment')!r}, the dataset is {motions.embodiment!r}"
        )
    budget = Budget(mode.steps, mode.batch, mode.eval_samples)
    if variants:
        sizes = size_variants(mode.widths, mode.layers)
        result.update(table2(motions, encoder, budget, mode.seeds, sizes, work, on_progress))
    else:
        result["rows"] = {}
    if checkpoint is not None:
        prior = MotionPrior.load(checkpoint)
        row = score_prior(prior, motions.val, encoder, mode.eval_samples, repeats=mode.repeats)
        row["parameters"] = float(sum(p.numel() for p in prior.network.parameters()))
        result["rows"][f"{checkpoint.name} (step {prior.meta.get('step', '?')})"] = row
    result["train_motions"] = len(motions.train)
    return result
