"""The ``bisail`` command. Thin: it parses arguments and calls a stage."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from bisail.core.errors import BisailError, CheckpointError

app = typer.Typer(
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
    help="Correct a dual-arm robot's learned skill by talking to it.",
)
robot_app = typer.Typer(no_args_is_help=True, help="Inspect and render dual-arm embodiments.")
datagen_app = typer.Typer(no_args_is_help=True, help="Generate the motion-prior dataset from a robot description.")
bench_app = typer.Typer(no_args_is_help=True, help="Benchmarks: print a table, optionally write --json.")
prior_app = typer.Typer(no_args_is_help=True, help="Use a trained motion prior.")
train_app = typer.Typer(no_args_is_help=True, help="Train the motion prior (HF Accelerate: CPU, one GPU or several).")
app.add_typer(robot_app, name="robot")
app.add_typer(datagen_app, name="datagen")
app.add_typer(bench_app, name="bench")
app.add_typer(train_app, name="train")
app.add_typer(prior_app, name="prior")
console = Console()

RobotArg = Annotated[str, typer.Argument(help="A built-in embodiment (aloha, dual_panda) or a robot YAML/JSON file.")]


def _write_json(path: Path, data: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2))
    tmp.replace(path)


@robot_app.command("info")
def robot_info(
    robot: RobotArg,
    samples: Annotated[int, typer.Option(help="Random configurations for the workspace estimate.")] = 5000,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the figures as JSON.")] = None,
) -> None:
    """DoF, joint limits, end-effector frames, base poses and an estimated workspace."""
    from bisail.embodiment import DualArm
    from bisail.embodiment.describe import describe

    info = describe(DualArm.load(robot), samples=samples)
    console.print(f"[bold]{info['name']}[/bold]  ({info['source']})")
    title = f"{info['name']}: {info['total_dof']} arm joints, bases {info['bases_distance_m']:.3f} m apart"
    summary = Table(title=title)
    summary.add_column("")
    for arm in info["arms"]:
        summary.add_column(arm["side"])
    rows = [
        ("DoF", lambda a: str(a["dof"])),
        ("base xyz (m)", lambda a: _vec(a["base_pos"])),
        ("base rpy (deg)", lambda a: _vec(a["base_rpy_deg"], 1)),
        ("end effector", lambda a: a["ee_frame"]),
        ("gripper", lambda a: a["gripper"]),
        ("home EE xyz (m)", lambda a: _vec(a["home_ee_pos"])),
        ("manipulability at home", lambda a: f"{a['home_manipulability']:.4f}"),
        (f"workspace min (m, {info['workspace_samples']} samples)", lambda a: _vec(a["workspace_min"], 2)),
        ("workspace max (m)", lambda a: _vec(a["workspace_max"], 2)),
    ]
    for label, cell in rows:
        summary.add_row(label, *(cell(arm) for arm in info["arms"]))
    console.print(summary)
    joints = Table(title="joints")
    for col in ("arm", "joint", "lower (rad)", "upper (rad)", "home (rad)"):
        joints.add_column(col)
    for arm in info["arms"]:
        for j in arm["joints"]:
            joints.add_row(arm["side"], j["name"], f"{j['lower']:+.3f}", f"{j['upper']:+.3f}", f"{j['home']:+.3f}")
    console.print(joints)
    console.print("collision pairs excluded by default: " + ", ".join("–".join(p) for p in info["excluded_pairs"]))
    if json_path is not None:
        _write_json(json_path, info)
        console.print(f"wrote {json_path}")


@robot_app.command("render")
def robot_render(
    robot: RobotArg,
    out: Annotated[Path, typer.Option("--out", help="PNG file to write.")] = Path("robot.png"),
    width: Annotated[int, typer.Option(min=16, max=4096)] = 960,
    height: Annotated[int, typer.Option(min=16, max=4096)] = 720,
    azimuth: Annotated[float, typer.Option(help="Camera azimuth (deg).")] = 200.0,
    elevation: Annotated[float, typer.Option(help="Camera elevation (deg).")] = -28.0,
) -> None:
    """Render the robot at its home pose to a PNG (offscreen)."""
    from bisail.embodiment import DualArm
    from bisail.embodiment.render import render, save_png

    image = render(DualArm.load(robot), width=width, height=height, azimuth=azimuth, elevation=elevation)
    console.print(f"wrote {save_png(image, out)} ({width}x{height})")


JsonOpt = Annotated[Path | None, typer.Option("--json", help="Also write the figures as JSON.")]


@datagen_app.command("map")
def datagen_map(
    robot: Annotated[str, typer.Option("--robot", help="Embodiment name or robot description file.")] = "aloha",
    out: Annotated[Path, typer.Option("--out", help="Where to write the map (.npz).")] = Path("data/dexterity.npz"),
    plot: Annotated[Path | None, typer.Option("--plot", help="Also plot the map to this PNG.")] = None,
    voxel: Annotated[float, typer.Option(help="Voxel size (m).")] = 0.05,
    directions: Annotated[int, typer.Option(help="Fibonacci approach directions per voxel.")] = 16,
    rolls: Annotated[int, typer.Option(help="Roll angles per direction.")] = 3,
) -> None:
    """Compute (or, if OUT exists, read) the dexterity map; optionally plot it."""
    from rich.progress import Progress

    from bisail.datagen import DexterityConfig, DexterityMap, build_dexterity_map
    from bisail.datagen.stats import plot_dexterity
    from bisail.embodiment import DualArm

    if out.is_file():
        dex = DexterityMap.load(out)
        console.print(f"read {out}")
    else:
        arm = DualArm.load(robot)
        cfg = DexterityConfig(voxel=voxel, directions=directions, rolls=rolls)
        with Progress(console=console) as bar:
            tasks = {side: bar.add_task(f"{side} arm IK", total=None) for side in ("left", "right")}
            dex = build_dexterity_map(
                arm, cfg, lambda side, done, total: bar.update(tasks[side], completed=done, total=total)
            )
        console.print(f"wrote {dex.save(out)}")
    table = Table(title=f"dexterity map of {dex.embodiment}")
    for col in ("arm", "voxels", "reachable", "mean ratio", "max ω", "mean ω"):
        table.add_column(col)
    for side, a in zip(("left", "right"), dex.arms, strict=True):
        reach = a.ratio > 0
        table.add_row(
            side,
            str(len(reach)),
            str(int(reach.sum())),
            f"{a.ratio[reach].mean():.3f}",
            f"{a.max_omega.max():.4f}",
            f"{a.mean_omega[reach].mean():.4f}",
        )
    console.print(table)
    if plot is not None:
        console.print(f"wrote {plot_dexterity(dex, plot)}")


@datagen_app.command("run")
def datagen_run(
    robot: Annotated[str, typer.Option("--robot", help="Embodiment name or robot description file.")] = "aloha",
    motions: Annotated[int, typer.Option("--motions", help="Valid motions to generate.")] = 1_000_000,
    out: Annotated[Path, typer.Option("--out", help="The dataset (a zarr directory).")] = Path("data/aloha.zarr"),
    workers: Annotated[int, typer.Option(help="Worker processes (local) or Ray CPUs.")] = 2,
    executor: Annotated[str, typer.Option(help="local (process pool) or ray.")] = "local",
    resume: Annotated[bool, typer.Option(help="Finish an interrupted run at OUT.")] = False,
    ray_address: Annotated[str | None, typer.Option(help="Ray cluster address (default: a local instance).")] = None,
    dexterity: Annotated[Path | None, typer.Option("--map", help="A dexterity map from 'datagen map'.")] = None,
    seed: Annotated[int, typer.Option(help="Seed of the whole dataset.")] = 0,
    chunk_size: Annotated[int, typer.Option(help="Motions per chunk (unit of work and of resume).")] = 1000,
    voxel: Annotated[float, typer.Option(help="Dexterity map voxel size (m).")] = 0.05,
) -> None:
    """Generate the motion-prior dataset: dexterity map, initial and goal poses, quintics, filter."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from bisail.datagen import DatagenConfig, DexterityConfig, run_datagen

    cfg = DatagenConfig(seed=seed, chunk_size=chunk_size, dexterity=DexterityConfig(voxel=voxel))
    columns = (
        TextColumn("[bold]valid motions"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("rejected {task.fields[rejected]:.1%}  {task.fields[rate]:.0f} motions/s"),
        TimeRemainingColumn(),
    )
    with Progress(*columns, console=console) as bar:
        task = bar.add_task("datagen", total=motions, rejected=0.0, rate=0.0)
        summary = run_datagen(
            robot,
            out,
            motions,
            cfg,
            workers=workers,
            executor=executor,
            resume=resume,
            ray_address=ray_address,
            map_path=dexterity,
            log=console.print,
            on_progress=lambda p: bar.update(task, completed=p.valid, rejected=p.rejection_rate, rate=p.rate),
        )
    console.print(
        f"{summary['valid_written']} motions in {out} ({summary['new_motions']} new, "
        f"{summary['valid_per_s']:.0f} valid motions/s, rejection rate {summary['rejection_rate']:.1%})"
    )


@datagen_app.command("stats")
def datagen_stats(
    dataset: Annotated[Path, typer.Argument(help="A dataset written by 'datagen run'.")],
    plot: Annotated[Path | None, typer.Option("--plot", help="PNG of starts, goals and motion lengths.")] = None,
    json_path: JsonOpt = None,
) -> None:
    """Counts, rejection reasons, coverage and motion lengths of a dataset."""
    from bisail.datagen.stats import dataset_stats, plot_dataset
    from bisail.datagen.store import MotionStore

    store = MotionStore.open(dataset)
    stats, samples = dataset_stats(store)
    table = Table(title=f"{dataset}: {stats['embodiment']}")
    table.add_column("figure")
    table.add_column("value")
    table.add_row("motions written / planned", f"{stats['valid_written']} / {stats['n_motions']}")
    table.add_row("chunks done", f"{stats['chunks_done']} / {stats['chunks']}")
    table.add_row("candidates drawn", str(stats["attempts"]))
    table.add_row("rejection rate", f"{stats['rejection_rate']:.1%}")
    for reason, count in stats["rejections"].items():
        share = count / stats["attempts"] if stats["attempts"] else 0.0
        table.add_row(f"  rejected: {reason}", f"{count} ({share:.1%})")
    for key in ("pairing", "gripper_patterns"):
        for name, count in stats.get(key, {}).items():
            table.add_row(f"{key.replace('_', ' ')}: {name}", str(count))
    for side, box in stats.get("coverage", {}).items():
        table.add_row(f"{side} coverage min (m)", _vec(box["min"], 2))
        table.add_row(f"{side} coverage max (m)", _vec(box["max"], 2))
    for key in ("path_length_m", "goal_distance_m"):
        if key in stats:
            fig = stats[key]
            table.add_row(
                key.replace("_m", " (m)").replace("_", " "),
                f"mean {fig['mean']:.3f}  p50 {fig['p50']:.3f}  p95 {fig['p95']:.3f}  max {fig['max']:.3f}",
            )
    console.print(table)
    if plot is not None and samples:
        title = f"{dataset.name}: {stats['embodiment']}, {stats['valid_written']} motions"
        console.print(f"wrote {plot_dataset(samples, title, plot)}")
    if json_path is not None:
        _write_json(json_path, stats)
        console.print(f"wrote {json_path}")


@bench_app.command("datagen")
def bench_datagen_cmd(
    robot: Annotated[str, typer.Option("--robot")] = "aloha",
    motions: Annotated[int, typer.Option("--motions")] = 20_000,
    workers: Annotated[int, typer.Option(help="Workers of the measured run (1 worker is the baseline).")] = 2,
    repeats: Annotated[int, typer.Option(help="Runs per setting; the median is reported.")] = 1,
    dexterity: Annotated[Path | None, typer.Option("--map", help="Reuse a dexterity map.")] = None,
    json_path: JsonOpt = None,
) -> None:
    """Valid motions/s, per-stage time split and rejection rate of data generation."""
    from bisail.eval.bench_datagen import bench_datagen

    result = bench_datagen(robot, motions, workers, repeats, dexterity, log=console.print)
    rows = result["rows"]
    table = Table(title=f"datagen on {robot}: {motions} motions, median of {repeats}")
    table.add_column("figure")
    for name in rows:
        table.add_column(name, justify="right")
    for metric in next(iter(rows.values())):
        percent = metric.startswith("share_") or metric == "rejection_rate"
        label = f"time in {metric[6:]} (%)" if metric.startswith("share_") else metric.replace("_", " ")
        label += " (%)" if metric == "rejection_rate" else ""
        table.add_row(label, *(f"{100 * r[metric]:.1f}" if percent else f"{r[metric]:.1f}" for r in rows.values()))
    console.print(table)
    if json_path is not None:
        _write_json(json_path, result)
        console.print(f"wrote {json_path}")


@bench_app.command("prior")
def bench_prior_cmd(
    checkpoint: Annotated[Path | None, typer.Option(help="A trained prior to time and score.")] = None,
    data: Annotated[Path | None, typer.Option(help="Its dataset: held-out motions for the quality figures.")] = None,
    quick: Annotated[bool, typer.Option(help="Fewer sizes and repeats (about a minute here).")] = False,
    json_path: JsonOpt = None,
) -> None:
    """Sampling time (one 10-step sample of 32 motions, median) against network size, and a prior's
    diversity, smoothness and coverage relative to its dataset."""
    from bisail.eval.bench_prior import bench_prior

    result = bench_prior(checkpoint, data, quick)
    rows = result["rows"]
    order = ["parameters", "sample_32_ms", "diversity_ratio", "coverage", "smoothness", "dataset_smoothness", "finite"]
    metrics = [m for m in order if any(m in r for r in rows.values())]
    table = Table(title=f"motion prior: one 10-step DDIM sample of 32 motions, {result['threads']} threads")
    table.add_column("network")
    headers = {
        "parameters": "params",
        "sample_32_ms": "ms",
        "diversity_ratio": "div/data",
        "coverage": "cover",
        "smoothness": "smooth",
        "dataset_smoothness": "data smooth",
        "finite": "finite",
    }
    for m in metrics:
        table.add_column(headers[m], justify="right")
    for name, row in rows.items():
        table.add_row(
            name, *((f"{row[m]:.0f}" if m == "parameters" else f"{row[m]:.4g}") if m in row else "" for m in metrics)
        )
    console.print(table)
    if json_path is not None:
        _write_json(json_path, result)
        console.print(f"wrote {json_path}")


@prior_app.command("sample")
def prior_sample_cmd(
    checkpoint: Annotated[Path, typer.Option(help="A prior trained by 'train prior'.")] = Path("models/aloha-prior"),
    n: Annotated[int, typer.Option("--n", min=1, max=100_000, help="Motions to sample.")] = 32,
    seed: Annotated[int, typer.Option(help="Seed of the initial noise.")] = 0,
    out: Annotated[Path | None, typer.Option(help="Also write the motions (N, 16, 20) as .npy.")] = None,
) -> None:
    """Sample motions from a prior (10-step DDIM) and summarise them."""
    import time

    import numpy as np
    import torch

    from bisail.diffusion import MotionPrior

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
        out.parent.mkdir(parents=True, exist_ok=True)
        np.save(out, motion.numpy())
        console.print(f"wrote {out}")


@train_app.command("prior")
def train_prior_cmd(
    data: Annotated[Path, typer.Option("--data", help="A dataset from 'datagen run'.")] = Path("data/aloha.zarr"),
    out: Annotated[Path, typer.Option("--out", help="Checkpoint folder.")] = Path("models/aloha-prior"),
    steps: Annotated[int, typer.Option(help="Optimizer steps.")] = 100_000,
    batch: Annotated[int, typer.Option(help="Batch size.")] = 256,
    lr: Annotated[float, typer.Option(help="Peak learning rate (AdamW, cosine with warm-up).")] = 1e-4,
    width: Annotated[int, typer.Option(help="Transformer width.")] = 64,
    layers: Annotated[int, typer.Option(help="Transformer layers.")] = 2,
    heads: Annotated[int, typer.Option(help="Attention heads.")] = 4,
    lambda_diversity: Annotated[float, typer.Option(help="Weight of L_diversity (paper Eq. 15).")] = 1e-3,
    lambda_smooth: Annotated[float, typer.Option(help="Weight of L_smooth.")] = 1e-3,
    checkpoint_every: Annotated[int, typer.Option(min=1, help="Steps between checkpoints.")] = 2000,
    val_every: Annotated[int, typer.Option(min=1, help="Steps between validations.")] = 1000,
    limit: Annotated[int | None, typer.Option(help="Train on at most this many motions.")] = None,
    seed: Annotated[int, typer.Option(help="Seed of initialisation, batches and noise.")] = 0,
    resume: Annotated[bool, typer.Option(help="Continue the run in OUT exactly where it stopped.")] = False,
) -> None:
    """Train the Bimanual Motion Prior (L_diff + lambda1 L_diversity + lambda2 L_smooth) with EMA weights."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from bisail.diffusion import BMPConfig
    from bisail.diffusion.data import load_motions
    from bisail.diffusion.train import PriorTrainer, TrainConfig

    if out.exists() and not out.is_dir():
        raise CheckpointError(f"{out}: exists and is not a folder; choose another --out")
    if out.exists() and not resume and any(out.iterdir()):
        raise CheckpointError(f"{out}: already holds a run; pass --resume to continue it, or choose another --out")
    motions = load_motions(data, limit=limit)
    net = BMPConfig(width=width, layers=layers, heads=heads)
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
    trainer = PriorTrainer(motions.train, motions.val, motions.embodiment, out, net, cfg)
    if resume:
        trainer.load_state()
    console.print(
        f"training on {len(motions.train)} motions of {motions.embodiment} "
        f"({sum(p.numel() for p in trainer.ema.parameters())} parameters) on {trainer.accelerator.device}"
    )
    columns = (
        TextColumn("[bold]step"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("loss {task.fields[loss]:.4f} diff {task.fields[diff]:.4f} val {task.fields[val]:.4f}"),
        TimeRemainingColumn(),
    )
    with Progress(*columns, console=console) as bar:
        task = bar.add_task("train", total=steps, completed=trainer.step, loss=0.0, diff=0.0, val=float("nan"))
        last_val = [float("nan")]

        def show(step: int, info: dict) -> None:
            last_val[0] = info.get("val", last_val[0])
            bar.update(task, completed=step, loss=info["loss"], diff=info["diff"], val=last_val[0])

        result = trainer.fit(on_step=show)
    trainer.save()
    console.print(f"step {result['step']}: EMA prior in {out} (validation diffusion loss {last_val[0]:.4f})")


def _vec(values: list[float], digits: int = 3) -> str:
    return "(" + ", ".join(f"{v:+.{digits}f}" for v in np.asarray(values).ravel()) + ")"


def main() -> None:
    try:
        app()
    except BisailError as exc:
        print(f"bisail: error: {exc}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
