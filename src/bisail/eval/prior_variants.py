"""Paper Table II: the prior's architecture variants and sizes, trained on the same data with the same
budget, several seeds each, scored on held-out dataset motions.

Every run lives in ``work/<row>/seed<k>/`` (the trainer's checkpoint and resumable state, then
``metrics.json`` written atomically), so an interrupted benchmark resumes where it stopped and a
finished run is never trained twice. The work folder is named after the budget, so runs with
different budgets never mix.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from bisail.core.files import CACHE_BYTES, read_data, write_atomic
from bisail.diffusion import BMPConfig, MotionPrior
from bisail.diffusion.data import MotionData
from bisail.diffusion.train import DenoiserTrainer, TrainConfig
from bisail.eval.motion_encoder import MotionEncoder
from bisail.eval.prior_metrics import dataset_row, score_prior

DEFAULT_NET = BMPConfig(width=64, layers=2, heads=4)  # the shipped prior's size (see README)


@dataclass(frozen=True)
class Variant:
    """One Table II row: a network and the weights of the auxiliary losses."""

    network: BMPConfig
    lambda_diversity: float = 1e-3
    lambda_smooth: float = 1e-3


VARIANTS: dict[str, Variant] = {
    "unet1d": Variant(replace(DEFAULT_NET, architecture="unet1d")),
    "decoder-only": Variant(replace(DEFAULT_NET, architecture="transformer_decoder")),
    "encoder-decoder": Variant(replace(DEFAULT_NET, architecture="transformer_encoder_decoder")),
    "bmp-no-aux": Variant(DEFAULT_NET, 0.0, 0.0),
    "bmp": Variant(DEFAULT_NET),
}


def size_variants(widths: tuple[int, ...], layers: tuple[int, ...]) -> dict[str, Variant]:
    return {f"bmp-{w}x{n}": Variant(BMPConfig(width=w, layers=n, heads=4)) for w in widths for n in layers}


@dataclass(frozen=True)
class Budget:
    steps: int
    batch: int
    eval_samples: int

    def tag(self, motions: int) -> str:
        return f"steps{self.steps}-batch{self.batch}-motions{motions}-eval{self.eval_samples}"


def _write_json(path: Path, payload: dict[str, Any]) -> None:
    write_atomic(path, json.dumps(payload, indent=2), "--work")  # a cache read back by this module (NaN kept)


Progress = Callable[[str, int, int], None]  # (run name, step, total steps)


def run_variant(
    name: str,
    variant: Variant,
    seed: int,
    data: MotionData,
    encoder: MotionEncoder,
    budget: Budget,
    work: Path,
    on_progress: Progress | None = None,
) -> dict[str, float]:
    """Train (or resume, or reuse) one run and return its figures."""
    out = work / name / f"seed{seed}"
    done = out / "metrics.json"
    if done.is_file():
        return read_data(done, "cached figures", "json", CACHE_BYTES, allow_nan=True)["figures"]
    cfg = TrainConfig(
        steps=budget.steps,
        batch=budget.batch,
        warmup=max(1, min(500, budget.steps // 10)),
        val_every=budget.steps,
        checkpoint_every=max(1, budget.steps // 4),
        lambda_diversity=variant.lambda_diversity,
        lambda_smooth=variant.lambda_smooth,
        seed=seed,
    )
    trainer = DenoiserTrainer(data.train, data.val, data.embodiment, out, variant.network, cfg)
    if (out / "last").is_dir():
        trainer.load_state()
    run = f"{name} seed {seed}"
    trainer.fit(on_step=None if on_progress is None else lambda step, _: on_progress(run, step, budget.steps))
    trainer.save()
    prior = trainer.prior()
    assert isinstance(prior, MotionPrior)  # a variant is a prior (trained without observations)
    figures = score_prior(prior, data.val, encoder, budget.eval_samples, seed)
    figures["val_diffusion_loss"] = float(trainer.history[-1]["val"]) if trainer.history else float("nan")
    figures["parameters"] = float(sum(p.numel() for p in trainer.ema.parameters()))
    _write_json(done, {"row": name, "seed": seed, "figures": figures})
    return figures


def aggregate(per_seed: list[dict[str, float]]) -> dict[str, float]:
    """Mean of each figure, and ``<figure>_std`` (sample std over seeds; 0 for one seed)."""
    row: dict[str, float] = {"seeds": float(len(per_seed))}
    for key in per_seed[0]:
        values = np.array([r[key] for r in per_seed], dtype=float)
        row[key] = float(values.mean())
        if key != "parameters":
            row[f"{key}_std"] = float(values.std(ddof=1)) if len(values) > 1 else 0.0
    return row


def table2(
    data: MotionData,
    encoder: MotionEncoder,
    budget: Budget,
    seeds: int,
    sizes: dict[str, Variant],
    work: Path,
    on_progress: Progress | None = None,
) -> dict[str, dict[str, dict[str, float]]]:
    """``{"rows": Table II variants + "dataset", "sizes": size trade-off (first seed)}``."""
    work = work / budget.tag(len(data.train))
    rows: dict[str, dict[str, float]] = {"dataset": dataset_row(data, encoder, budget.eval_samples)}
    for name, variant in VARIANTS.items():
        per_seed = [run_variant(name, variant, s, data, encoder, budget, work, on_progress) for s in range(seeds)]
        rows[name] = aggregate(per_seed)
    size_rows = {}
    for name, variant in sizes.items():
        same = variant.network == VARIANTS["bmp"].network and variant == VARIANTS["bmp"]
        run_name = "bmp" if same else name  # the default size is the BMP row: reuse its first seed
        size_rows[name] = aggregate([run_variant(run_name, variant, 0, data, encoder, budget, work, on_progress)])
    return {"rows": rows, "sizes": size_rows}
