"""``bisail bench safety`` (fault injection into the safety gate) and ``bisail export`` (a checked motion
as a timed joint trajectory)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from bisail.cli.common import (
    MAX_SEED,
    PRIOR,
    JsonOpt,
    app,
    bench_app,
    console,
    finite,
    progress_bar,
    write_json,
)
from bisail.core.files import CACHE_BYTES, check_output
from bisail.core.models import POLICIES

DurationOpt = Annotated[
    float,
    typer.Option(
        min=0.1, max=3600, callback=finite, help="Seconds the 16-step motion takes on the robot (safety gate)."
    ),
]


@bench_app.command("safety")
def bench_safety_cmd(
    tasks: Annotated[str, typer.Option(help="Comma-separated tasks, or 'all'.")] = "all",
    seeds: Annotated[int, typer.Option(min=1, max=100, help="Scene seeds per task.")] = 3,
    duration: DurationOpt = 12.0,
    adapted: Annotated[
        bool,
        typer.Option(help="Instead: the gate on BMM's adapted motions of every annotated objective (seeds 0..N-1)."),
    ] = False,
    prior: Annotated[Path, typer.Option(help="With --adapted: the motion prior checkpoint.")] = PRIOR,
    policies: Annotated[
        Path, typer.Option(help="With --adapted: a folder of task policies (one per task).")
    ] = POLICIES,
    work: Annotated[
        Path | None, typer.Option(help="With --adapted: cache the adaptations here (they do not depend on the gate).")
    ] = None,
    json_path: JsonOpt = None,
) -> None:
    """The safety gate under fault injection: motions built to violate each check (injected, stopped,
    caught by that check) and the safe motions (scripted and adapted skills) it must pass. With
    --adapted: how often BMM's adapted motion passes, and what ``bisail adapt`` executes instead."""
    from bisail.core.errors import ConfigError
    from bisail.eval.bench_safety import FAULTS, run_bench
    from bisail.session import SafetyConfig
    from bisail.tasks import TASKS

    if json_path is not None:
        check_output(json_path, "--json")
    names = tuple(TASKS) if tasks == "all" else tuple(t for t in tasks.split(",") if t)
    for name in names:
        if name not in TASKS:
            raise ConfigError(f"--tasks: unknown task {name!r} (expected some of {', '.join(TASKS)}, or all)")
    if adapted:
        _bench_adapted(names, seeds, duration, prior, policies, work, json_path)
        return
    with progress_bar() as bar:
        job = bar.add_task(f"fault injection: {len(names)} tasks x {seeds} seeds")
        result = run_bench(names, seeds, SafetyConfig(duration=duration),
                           on_progress=lambda k, n: bar.update(job, completed=k, total=n))  # fmt: skip
    table = Table(
        title=f"Safety gate: fault injection over {len(names)} tasks x {seeds} seeds ({duration:g} s motions)"
    )
    for col in ("fault", "caught by", "injected", "stopped", "stopped %", "by its check %"):
        table.add_column(col, justify="left" if col in ("fault", "caught by") else "right")
    for kind, check in FAULTS.items():
        row = result["rows"][kind]
        table.add_row(kind, check, f"{row['injected']:.0f}", f"{row['stopped']:.0f}", f"{row['stopped_pct']:.1f}",
                      f"{row['caught_by_check_pct']:.1f}")  # fmt: skip
    safe = result["rows"]["safe_motions"]
    table.add_row("safe motions", "(must pass)", f"{safe['motions']:.0f}", f"passed {safe['passed']:.0f}",
                  f"passed {safe['passed_pct']:.1f}", "-", style="bold")  # fmt: skip
    console.print(table)
    console.print(f"slowest safe motion needs {safe['worst_min_duration_s']:.1f} s to stay within the rate limits")
    for item in result["missed"]:
        console.print(f"[yellow]not caught by its check: {item['fault']} on {item['task']} seed {item['seed']}: "
                      f"{item['verdict']}[/yellow]")  # fmt: skip
    for item in result["rejected_safe"]:
        console.print(f"[yellow]safe motion rejected: {item['motion']} on {item['task']} seed {item['seed']}: "
                      f"{item['verdict']}[/yellow]")  # fmt: skip
    if json_path is not None:
        write_json(json_path, result)
        console.print(f"wrote {json_path}")


def _bench_adapted(names: tuple[str, ...], seeds: int, duration: float, prior: Path, policies: Path,
                   work: Path | None, json_path: Path | None) -> None:  # fmt: skip
    from bisail.diffusion import MotionPrior
    from bisail.eval.bench_safety import run_adapted
    from bisail.session import SafetyConfig

    if work is not None:
        check_output(work, "--work", "folder")
    base = MotionPrior.load(prior)  # a bad checkpoint fails before any work
    with progress_bar() as bar:
        job = bar.add_task(f"adapted motions: {len(names)} tasks x {seeds} seeds")
        result = run_adapted(names, seeds, base, policies, work, SafetyConfig(duration=duration),
                             on_progress=lambda k, n: bar.update(job, completed=k, total=n))  # fmt: skip
    table = Table(title=f"Safety gate on BMM's adapted motions, annotated objectives, seeds 0..{seeds - 1} "
                        f"({duration:g} s motions)")  # fmt: skip
    # objectives; the adapted motion passes; else executed: a candidate, the original, nothing; the adapted
    # motions failing a rate check, a contact check, the tracking check; the median of their fastest joint's
    # share of its velocity limit
    cols = {"objectives": "obj.", "adapted_passed": "pass", "executed_candidate": "cand.",
            "executed_original": "orig.", "executed_none": "none", "failed_rates": "rates",
            "failed_contact": "contact", "failed_tracking": "track", "median_peak_velocity_pct": "vel. %"}  # fmt: skip
    table.add_column("task")
    for label in cols.values():
        table.add_column(label, justify="right")
    for name, row in result["rows"].items():
        table.add_row(name, *(f"{row[k]:.0f}" for k in cols), style="bold" if name == "all" else None)
    console.print(table)
    for unit in result["units"]:
        if not unit["adapted_ok"]:
            console.print(f"{unit['task']}/{unit['variation']} seed {unit['seed']} -> {unit['source']}: "
                          f"{escape(unit['verdict'])}", highlight=False)  # fmt: skip
    if json_path is not None:
        write_json(json_path, result)
        console.print(f"wrote {json_path}")


@app.command("export")
def export_cmd(
    out: Annotated[Path, typer.Option("--out", help="The trajectory file: .json or .csv (units in its header).")],
    task: Annotated[str, typer.Option(help="A task name (bisail task list).")] = "bowl_shelve",
    variation: Annotated[
        str | None, typer.Option(help="A variation: its scene, and its hand-made adapted skill.")
    ] = None,
    report: Annotated[
        Path | None, typer.Option(help="A bisail adapt report.json: export the motion its kept round executed.")
    ] = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Scene seed (with --report: the report's).")] = 0,
    duration: DurationOpt = 12.0,
) -> None:
    """Check a motion with the safety gate and write it as a timed joint trajectory: the motion a
    ``bisail adapt`` report executed, or the task's scripted skill (a variation's adapted one)."""
    import numpy as np
    import torch

    from bisail.core.errors import ConfigError
    from bisail.core.files import read_data
    from bisail.session import SafetyConfig, SafetyGate
    from bisail.session.export import check_export_path, write_trajectory
    from bisail.session.safety import Limits
    from bisail.tasks import get_task

    check_export_path(out, "--out")
    check_output(out, "--out")
    source = "scripted skill"
    if report is not None:
        doc = read_data(report, "adapt report", fmt="json", max_bytes=CACHE_BYTES)
        try:
            task, variation, seed = str(doc["task"]), doc["variation"], int(doc["seed"])
            # the kept round's entry is the report's top level (reports before it: the last round)
            executed = doc["executed_motion"] if "executed_motion" in doc else doc["rounds"][-1].get("executed_motion")
            if executed is None:
                raise ConfigError(f"--report {report}: its round executed no motion (none passed the safety gate)")
            motion = torch.tensor([executed], dtype=torch.float32)
        except (KeyError, IndexError, TypeError, ValueError) as exc:
            raise ConfigError(f"--report {report}: not a bisail adapt report ({exc})") from None
        source = f"the motion executed by {report}"
    t = get_task(task)
    scene = t.scene(seed, variation)
    if report is None:
        motion = t.adapted_demo(scene, variation) if variation else t.demo(scene, np.random.default_rng(seed), 0.0)
        source = f"{variation}'s adapted skill" if variation else source
    gate = SafetyGate(SafetyConfig(duration=duration))
    verdicts, trajs = gate.check_motions(t, motion, scene)
    console.print(verdicts[0].line())
    robot = t.robot_for(scene)
    meta = {"robot": robot.name, "task": task, "variation": variation, "seed": seed, "source": source}
    path = write_trajectory(out, trajs[0], Limits.of(robot), verdicts[0], meta, option="--out")  # refuses a failing one
    console.print(f"wrote {path}")
