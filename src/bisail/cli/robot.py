"""``bisail robot ...``, ``bisail datagen ...`` and ``bisail bench datagen``."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from bisail.cli.common import (
    MAX_SEED,
    JsonOpt,
    RobotArg,
    bench_app,
    console,
    datagen_app,
    finite,
    fmt_vec,
    progress_bar,
    robot_app,
    share_option,
    write_json,
)
from bisail.core.files import check_output


@robot_app.command("info")
def robot_info(
    robot: RobotArg,
    samples: Annotated[int, typer.Option(min=1, help="Random configurations for the workspace estimate.")] = 5000,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the figures as JSON.")] = None,
) -> None:
    """DoF, joint limits, end-effector frames, base poses and an estimated workspace."""
    from bisail.embodiment import DualArm
    from bisail.embodiment.describe import describe

    if json_path is not None:
        check_output(json_path, "--json")
    info = describe(DualArm.load(robot), samples=samples)
    console.print(f"[bold]{info['name']}[/bold]  ({info['source']})")
    title = f"{info['name']}: {info['total_dof']} arm joints, bases {info['bases_distance_m']:.3f} m apart"
    summary = Table(title=title)
    summary.add_column("")
    for arm in info["arms"]:
        summary.add_column(arm["side"])
    rows = [
        ("DoF", lambda a: str(a["dof"])),
        ("base xyz (m)", lambda a: fmt_vec(a["base_pos"])),
        ("base rpy (deg)", lambda a: fmt_vec(a["base_rpy_deg"], 1)),
        ("end effector", lambda a: a["ee_frame"]),
        ("gripper", lambda a: a["gripper"]),
        ("home EE xyz (m)", lambda a: fmt_vec(a["home_ee_pos"])),
        ("manipulability at home", lambda a: f"{a['home_manipulability']:.4f}"),
        (f"workspace min (m, {info['workspace_samples']} samples)", lambda a: fmt_vec(a["workspace_min"], 2)),
        ("workspace max (m)", lambda a: fmt_vec(a["workspace_max"], 2)),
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
        write_json(json_path, info)
        console.print(f"wrote {json_path}")


@robot_app.command("render")
def robot_render(
    robot: RobotArg,
    out: Annotated[Path, typer.Option("--out", help="PNG file to write.")] = Path("robot.png"),
    width: Annotated[int, typer.Option(min=16, max=4096)] = 960,
    height: Annotated[int, typer.Option(min=16, max=4096)] = 720,
    azimuth: Annotated[float, typer.Option(callback=finite, help="Camera azimuth (deg).")] = 200.0,
    elevation: Annotated[float, typer.Option(min=-90, max=90, callback=finite, help="Camera elevation (deg).")] = -28.0,
) -> None:
    """Render the robot at its home pose to a PNG (offscreen)."""
    from bisail.embodiment import DualArm
    from bisail.embodiment.render import render, save_png

    check_output(out, "--out")
    image = render(DualArm.load(robot), width=width, height=height, azimuth=azimuth, elevation=elevation)
    console.print(f"wrote {save_png(image, out)} ({width}x{height})")


@datagen_app.command("map")
def datagen_map(
    robot: Annotated[str, typer.Option("--robot", help="Embodiment name or robot description file.")] = "aloha",
    out: Annotated[Path, typer.Option("--out", help="Where to write the map (.npz).")] = Path("data/dexterity.npz"),
    plot: Annotated[Path | None, typer.Option("--plot", help="Also plot the map to this PNG.")] = None,
    voxel: Annotated[float, typer.Option(min=0.001, callback=finite, help="Voxel size (m).")] = 0.05,
    directions: Annotated[int, typer.Option(min=1, help="Fibonacci approach directions per voxel.")] = 16,
    rolls: Annotated[int, typer.Option(min=1, help="Roll angles per direction.")] = 3,
) -> None:
    """Compute (or, if OUT exists, read) the dexterity map; optionally plot it."""
    from bisail.datagen import DexterityConfig, DexterityMap, build_dexterity_map
    from bisail.datagen.plots import plot_dexterity
    from bisail.embodiment import DualArm

    if not out.is_file():  # an existing map is only read
        check_output(out, "--out")
    if plot is not None:
        check_output(plot, "--plot")
    if out.is_file():
        dex = DexterityMap.load(out)
        console.print(f"read {out}")
    else:
        arm = DualArm.load(robot)
        cfg = DexterityConfig(voxel=voxel, directions=directions, rolls=rolls)
        with progress_bar() as bar:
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


def _band(text: str, flag: str) -> tuple[float, float]:
    """``MIN,MAX`` as two finite positive floats, or a ``UsageError`` that names ``flag``."""
    try:
        low, high = (float(part) for part in text.split(","))
    except ValueError:
        raise typer.BadParameter(f"'{text}': expected MIN,MAX in metres, as 0.02,0.15", param_hint=flag) from None
    if not (math.isfinite(low) and math.isfinite(high) and 0 < low <= high):
        raise typer.BadParameter(f"'{text}': expected 0 < MIN <= MAX, both finite", param_hint=flag)
    return low, high


@datagen_app.command("run")
def datagen_run(
    robot: Annotated[str, typer.Option("--robot", help="Embodiment name or robot description file.")] = "aloha",
    motions: Annotated[int, typer.Option("--motions", min=1, help="Valid motions to generate.")] = 1_000_000,
    out: Annotated[Path, typer.Option("--out", help="The dataset (a zarr directory).")] = Path("data/aloha.zarr"),
    workers: Annotated[int, typer.Option(min=1, help="Worker processes (local) or Ray CPUs.")] = 2,
    executor: Annotated[str, typer.Option(help="local (process pool) or ray.")] = "local",
    resume: Annotated[bool, typer.Option(help="Finish an interrupted run at OUT.")] = False,
    ray_address: Annotated[str | None, typer.Option(help="Ray cluster address (default: a local instance).")] = None,
    dexterity: Annotated[Path | None, typer.Option("--map", help="A dexterity map from 'datagen map'.")] = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of the whole dataset.")] = 0,
    chunk_size: Annotated[int, typer.Option(min=1, help="Motions per chunk (unit of work and of resume).")] = 1000,
    voxel: Annotated[float, typer.Option(min=0.001, callback=finite, help="Dexterity map voxel size (m).")] = 0.05,
    radius_max: Annotated[
        float, typer.Option(min=0.001, callback=finite, help="Largest goal distance from the start (m).")
    ] = 0.30,
    via_fraction: Annotated[
        float,
        share_option(
            "Share of motions through via poses (quintics at rest at each; one via: reaching up to twice as far)."
        ),
    ] = 0.0,
    vias: Annotated[
        int,
        typer.Option(
            min=1,
            max=5,
            help="Most via poses of a via motion (each passes through 1..VIAS, at rest at each); with "
            "--via-fraction.",
        ),
    ] = 1,
    via_radius: Annotated[
        str | None,
        typer.Option(
            help="MIN,MAX: the length of each step of a via motion (m), as '0.02,0.15' (default: the goal "
            "radii); with --via-fraction.",
        ),
    ] = None,
) -> None:
    """Generate the motion-prior dataset: dexterity map, initial and goal poses, quintics, filter."""
    from bisail.datagen import DatagenConfig, DexterityConfig, run_datagen

    check_output(out, "--out", "folder")
    cfg = DatagenConfig(
        seed=seed,
        chunk_size=chunk_size,
        radius_max=radius_max,
        via_fraction=via_fraction,
        vias=vias,
        via_radius=None if via_radius is None else _band(via_radius, "--via-radius"),
        dexterity=DexterityConfig(voxel=voxel),
    ).validate()
    fields = "rejected {task.fields[rejected]:.1%}  {task.fields[rate]:.0f} motions/s"
    with progress_bar("valid motions", fields) as bar:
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
    from bisail.datagen.plots import plot_dataset
    from bisail.datagen.stats import dataset_stats
    from bisail.datagen.store import MotionStore

    for path, option in ((plot, "--plot"), (json_path, "--json")):
        if path is not None:
            check_output(path, option)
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
        table.add_row(f"{side} coverage min (m)", fmt_vec(box["min"], 2))
        table.add_row(f"{side} coverage max (m)", fmt_vec(box["max"], 2))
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
        write_json(json_path, stats)
        console.print(f"wrote {json_path}")


@bench_app.command("datagen")
def bench_datagen_cmd(
    robot: Annotated[str, typer.Option("--robot")] = "aloha",
    motions: Annotated[int, typer.Option("--motions")] = 20_000,
    workers: Annotated[int, typer.Option(min=1, help="Workers of the measured run (1 worker is the baseline).")] = 2,
    repeats: Annotated[int, typer.Option(min=1, help="Runs per setting; the median is reported.")] = 1,
    dexterity: Annotated[Path | None, typer.Option("--map", help="Reuse a dexterity map.")] = None,
    json_path: JsonOpt = None,
) -> None:
    """Valid motions/s, per-stage time split and rejection rate of data generation."""
    from bisail.eval.bench_datagen import bench_datagen

    if json_path is not None:
        check_output(json_path, "--json")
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
        write_json(json_path, result)
        console.print(f"wrote {json_path}")
