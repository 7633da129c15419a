"""``bisail train prior|encoder``, ``bisail prior ...`` and ``bisail bench prior``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import numpy as np
import typer
from rich.table import Table

from bisail.cli.common import (
    ENCODER,
    MAX_SEED,
    PRIOR,
    JsonOpt,
    bench_app,
    console,
    finite,
    prior_app,
    progress_bar,
    train_app,
    write_json,
)
from bisail.core.errors import CheckpointError, ConfigError
from bisail.core.files import check_output, write_atomic


@bench_app.command("prior")
def bench_prior_cmd(
    data: Annotated[Path, typer.Option(help="Dataset: training data and held-out motions.")] = Path("data/aloha.zarr"),
    encoder: Annotated[Path, typer.Option(help="Motion encoder for FID.")] = ENCODER,
    checkpoint: Annotated[Path | None, typer.Option(help="Also score this prior.")] = PRIOR,
    quick: Annotated[bool, typer.Option(help="200 steps, 100k motions, 2 sizes x 2 depths (minutes here).")] = False,
    variants: Annotated[bool, typer.Option(help="Train the Table II rows and the size trade-off.")] = True,
    steps: Annotated[int | None, typer.Option(min=1, help="Override the mode's training steps.")] = None,
    batch: Annotated[int | None, typer.Option(min=2, help="Override the mode's batch size.")] = None,
    seeds: Annotated[int | None, typer.Option(min=1, help="Override the seeds per row (3).")] = None,
    motions: Annotated[int | None, typer.Option(min=1, help="Override the training motions.")] = None,
    work: Annotated[Path, typer.Option(help="Runs (resumable; one folder per budget).")] = Path("runs/bench-prior"),
    json_path: JsonOpt = None,
) -> None:
    """Paper Table II: 1D U-Net, decoder-only, encoder-decoder, BMP without auxiliary losses and BMP,
    trained with the same data and budget over seeds (FID, diversity, coverage, smoothness, time), the
    size/quality trade-off, and sampling time against size."""
    from dataclasses import replace

    from bisail.eval.bench_prior import FULL, QUICK, bench_prior

    if json_path is not None:
        check_output(json_path, "--json")
    check_output(work, "--work", "folder")
    mode = QUICK if quick else FULL
    overrides: dict[str, Any] = {"steps": steps, "batch": batch, "seeds": seeds, "motions": motions}
    mode = replace(mode, **{k: v for k, v in overrides.items() if v is not None})
    if checkpoint is not None and not checkpoint.exists():
        checkpoint = None
    with progress_bar(transient=True) as bar:
        task = bar.add_task("timing", total=None)

        def show(run: str, step: int, total: int) -> None:
            bar.update(task, description=run, completed=step, total=total)

        result = bench_prior(data, encoder, mode, work, checkpoint, variants, show)
    budget = f"{mode.steps} steps x batch {mode.batch}, {result.get('train_motions', 0)} motions"
    quality = ["fid", "diversity_ratio", "coverage", "smoothness", "val_diffusion_loss", "sample_32_ms", "parameters"]
    headers = {
        "fid": "FID",
        "diversity_ratio": "div/data",
        "coverage": "cover",
        "smoothness": "smooth",
        "val_diffusion_loss": "val loss",
        "sample_32_ms": "ms/32",
        "parameters": "params",
    }

    def cell(row: dict, m: str) -> str:
        if m not in row:
            return ""
        if m == "parameters":
            return f"{row[m]:.0f}"
        std = row.get(f"{m}_std")
        return f"{row[m]:.4g} ± {std:.2g}" if std is not None and row.get("seeds", 1) > 1 else f"{row[m]:.4g}"

    def show_rows(title: str, rows: dict) -> None:
        if not rows:
            return
        table = Table(title=title)
        table.add_column("row")
        for m in quality:
            table.add_column(headers[m], justify="right")
        for name, row in rows.items():
            table.add_row(name, *(cell(row, m) for m in quality))
        console.print(table)

    seeds_note = f"mean ± std over {mode.seeds} seeds" if mode.seeds > 1 else "one seed"
    show_rows(f"Table II: motion prior variants ({budget}; {seeds_note}; FID on {mode.eval_samples})", result["rows"])
    show_rows(f"size / quality trade-off (BMP, {budget}, first seed)", result.get("sizes", {}))
    table = Table(title=f"sampling time, one 10-step DDIM sample of 32 motions ({result['threads']} threads)")
    for col in ("network", "params", "ms (median)"):
        table.add_column(col, justify="left" if col == "network" else "right")
    for name, row in result["speed"].items():
        table.add_row(name, f"{row['parameters']:.0f}", f"{row['sample_32_ms']:.1f}")
    console.print(table)
    if json_path is not None:
        write_json(json_path, result)
        console.print(f"wrote {json_path}")


@prior_app.command("sample")
def prior_sample_cmd(
    checkpoint: Annotated[Path, typer.Option(help="A prior trained by 'train prior'.")] = PRIOR,
    n: Annotated[int, typer.Option("--n", min=1, max=100_000, help="Motions to sample.")] = 32,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of the initial noise.")] = 0,
    out: Annotated[Path | None, typer.Option(help="Also write the motions (N, 16, 20) as .npy.")] = None,
) -> None:
    """Sample motions from a prior (10-step DDIM) and summarise them."""
    import time

    import torch

    from bisail.diffusion import MotionPrior

    if out is not None:
        check_output(out, "--out")
    prior = MotionPrior.load(checkpoint)
    start = time.perf_counter()
    motion = prior.sample(n, generator=torch.Generator().manual_seed(seed)).motion
    elapsed = time.perf_counter() - start
    end = motion[:, -1].reshape(n, 2, 10)[..., :3]
    table = Table(title=f"{n} motions from {checkpoint} ({prior.embodiment}, step {prior.meta.get('step', '?')})")
    table.add_column("figure")
    table.add_column("left", justify="right")
    table.add_column("right", justify="right")
    dist = end.norm(dim=-1)
    table.add_row("end displacement mean (m)", f"{dist[:, 0].mean():.3f}", f"{dist[:, 1].mean():.3f}")
    table.add_row("end displacement max (m)", f"{dist[:, 0].max():.3f}", f"{dist[:, 1].max():.3f}")
    grip = motion.reshape(n, 16, 2, 10)[..., 9]
    table.add_row("gripper mean", f"{grip[..., 0].mean():.2f}", f"{grip[..., 1].mean():.2f}")
    console.print(table)
    console.print(f"sampled in {1e3 * elapsed:.1f} ms; all finite: {bool(torch.isfinite(motion).all())}")
    if out is not None:
        array = motion.numpy()

        def save(tmp: Path) -> None:
            with tmp.open("wb") as handle:  # a handle: np.save given a name would append '.npy' to it
                np.save(handle, array)

        console.print(f"wrote {write_atomic(out, save, '--out')}")


@prior_app.command("plot")
def prior_plot_cmd(
    checkpoint: Annotated[Path, typer.Option(help="A prior trained by 'train prior'.")] = PRIOR,
    data: Annotated[Path, typer.Option(help="Its dataset (held-out motions, start poses).")] = Path("data/aloha.zarr"),
    out: Annotated[Path, typer.Option(help="PNG to write.")] = Path("docs/aloha-prior.png"),
    n: Annotated[int, typer.Option("--n", min=10, help="Motions per side of the PCA.")] = 2000,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of the initial noise.")] = 0,
) -> None:
    """PCA of generated against held-out dataset motions, and a grid of sampled end-effector paths."""
    import torch

    from bisail.diffusion import MotionPrior
    from bisail.diffusion.data import load_motions
    from bisail.eval.prior_plots import plot_prior

    check_output(out, "--out")
    prior = MotionPrior.load(checkpoint)
    motions = load_motions(data, limit=1, labels=("start_pose",))
    samples = prior.sample(n, generator=torch.Generator().manual_seed(seed)).motion
    title = f"{checkpoint} ({prior.embodiment}, step {prior.meta.get('step', '?')}) against {data}"
    console.print(f"wrote {plot_prior(samples, motions.val[:n], motions.val_labels['start_pose'], title, out)}")


@train_app.command("prior")
def train_prior_cmd(
    data: Annotated[Path, typer.Option("--data", help="A dataset from 'datagen run'.")] = Path("data/aloha.zarr"),
    out: Annotated[Path, typer.Option("--out", help="Checkpoint folder.")] = PRIOR,
    steps: Annotated[int, typer.Option(min=1, help="Optimizer steps.")] = 100_000,
    batch: Annotated[int, typer.Option(min=2, help="Batch size.")] = 256,
    lr: Annotated[
        float,
        typer.Option(min=1e-9, callback=finite, help="Peak learning rate (AdamW, cosine with warm-up)."),
    ] = 1e-4,
    width: Annotated[int, typer.Option(min=8, help="Transformer width.")] = 64,
    layers: Annotated[int, typer.Option(min=1, help="Transformer layers.")] = 2,
    heads: Annotated[int, typer.Option(min=1, help="Attention heads.")] = 4,
    lambda_diversity: Annotated[
        float, typer.Option(min=0, callback=finite, help="Weight of L_diversity (paper Eq. 15).")
    ] = 1e-3,
    lambda_smooth: Annotated[float, typer.Option(min=0, callback=finite, help="Weight of L_smooth.")] = 1e-3,
    checkpoint_every: Annotated[int, typer.Option(min=1, help="Steps between checkpoints.")] = 2000,
    val_every: Annotated[int, typer.Option(min=1, help="Steps between validations.")] = 1000,
    limit: Annotated[int | None, typer.Option(min=1, help="Train on at most this many motions.")] = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of initialisation, batches and noise.")] = 0,
    resume: Annotated[
        bool, typer.Option(help="Continue the run in OUT exactly where it stopped (at step 0 if before a checkpoint).")
    ] = False,
    init: Annotated[
        Path | None,
        typer.Option(
            help="Fine-tune this prior: start from its weights, keep its network, schedule and normaliser (so the "
            "task policies trained with it still compose with the result); motions outside its normaliser's "
            "range are left out."
        ),
    ] = None,
) -> None:
    """Train the Bimanual Motion Prior (L_diff + lambda1 L_diversity + lambda2 L_smooth) with EMA weights."""
    from bisail.diffusion import BMPConfig, MotionPrior
    from bisail.diffusion.data import load_motions
    from bisail.diffusion.train import DenoiserTrainer, TrainConfig

    check_output(out, "--out", "folder")
    if out.exists() and not resume and any(out.iterdir()):
        raise CheckpointError(f"{out}: already holds a run; pass --resume to continue it, or choose another --out")
    motions = load_motions(data, limit=limit)
    net = BMPConfig(width=width, layers=layers, heads=heads)
    start, init_meta = None, {}
    train, val = motions.train, motions.val
    if init is not None:
        init_meta = {"init": str(init.resolve())}
        start = MotionPrior.load(init)
        if start.embodiment != motions.embodiment:
            raise ConfigError(f"--init {init}: a prior of {start.embodiment}, the data are {motions.embodiment}'s")
        net = start.config
        train, val = (m[start.normalizer.covers(m)] for m in (motions.train, motions.val))
        console.print(
            f"fine-tuning {init} (its network, schedule and normaliser): {len(motions.train) - len(train)} of "
            f"{len(motions.train)} training motions outside its range left out"
        )
        if len(train) < 2 or len(val) < 1:
            raise ConfigError(
                f"--init {init}: {len(train)} training and {len(val)} validation motions of {data} within its "
                "normaliser's range; expected at least 2 and 1"
            )
    cfg = TrainConfig(
        steps=steps,
        batch=batch,
        lr=lr,
        lambda_diversity=lambda_diversity,
        lambda_smooth=lambda_smooth,
        checkpoint_every=checkpoint_every,
        val_every=val_every,
        seed=seed,
    )
    trainer = DenoiserTrainer(
        train,
        val,
        motions.embodiment,
        out,
        net,
        cfg,
        schedule=None if start is None else start.schedule,
        normalizer=None if start is None else start.normalizer,
        init=None if start is None else start.network.state_dict(),
        meta=init_meta or None,
    )
    if resume and not trainer.load_state(missing_ok=True):
        console.print(f"{out}: no checkpoint saved yet (stopped before the first), starting at step 0")
    console.print(
        f"training on {len(train)} motions of {motions.embodiment} "
        f"({sum(p.numel() for p in trainer.ema.parameters())} parameters) on {trainer.accelerator.device}"
    )
    fields = "loss {task.fields[loss]:.4f} diff {task.fields[diff]:.4f} val {task.fields[val]:.4f}"
    with progress_bar("step", fields) as bar:
        task = bar.add_task("train", total=steps, completed=trainer.step, loss=0.0, diff=0.0, val=float("nan"))
        last_val = [float("nan")]

        def show(step: int, info: dict) -> None:
            last_val[0] = info.get("val", last_val[0])
            bar.update(task, completed=step, loss=info["loss"], diff=info["diff"], val=last_val[0])

        result = trainer.fit(on_step=show)
    trainer.save()
    console.print(f"step {result['step']}: EMA prior in {out} (validation diffusion loss {last_val[0]:.4f})")


@train_app.command("encoder")
def train_encoder_cmd(
    data: Annotated[Path, typer.Option("--data", help="A dataset from 'datagen run'.")] = Path("data/aloha.zarr"),
    out: Annotated[Path, typer.Option("--out", help="Checkpoint folder.")] = ENCODER,
    steps: Annotated[int, typer.Option(min=1, help="Optimizer steps.")] = 3000,
    batch: Annotated[int, typer.Option(min=2, help="Batch size.")] = 512,
    limit: Annotated[int | None, typer.Option(min=1, help="Train on at most this many motions.")] = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of initialisation and batches.")] = 0,
) -> None:
    """Train the motion encoder whose features the prior's FID is computed on (recognises each motion's
    arm pairing and gripper pattern and regresses its end displacements)."""
    from bisail.diffusion.data import load_motions
    from bisail.eval.motion_encoder import EncoderTrainConfig, MotionEncoderConfig, train_encoder

    check_output(out, "--out", "folder")
    motions = load_motions(data, limit=limit, labels=("pairing", "gripper"))
    cfg = EncoderTrainConfig(steps=steps, batch=batch, seed=seed)
    with progress_bar("step", "loss {task.fields[loss]:.4f}") as bar:
        task = bar.add_task("train", total=steps, loss=float("nan"))
        encoder, figures = train_encoder(
            motions.train,
            motions.train_labels,
            motions.val,
            motions.val_labels,
            MotionEncoderConfig(),
            cfg,
            on_step=lambda step, loss: bar.update(task, completed=step, loss=loss),
        )
    meta = {"train": {"steps": steps, "batch": batch, "seed": seed, "motions": len(motions.train)}, **figures}
    encoder.save(out, motions.embodiment, meta)
    table = Table(title=f"motion encoder on {len(motions.val)} held-out motions")
    table.add_column("figure")
    table.add_column("value", justify="right")
    for key, value in figures.items():
        table.add_row(key, f"{value:.4f}")
    console.print(table)
    console.print(f"wrote {out}")
