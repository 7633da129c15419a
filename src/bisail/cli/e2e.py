"""``bisail bench e2e``: paper Table IV in simulation (``bisail.eval.bench_e2e``)."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from bisail.cli.common import JsonOpt, bench_app, console, progress_bar, write_json
from bisail.cli.modulate import PolicyOpt, PriorOpt, SetOpt, TaskOpt, _advance, _config, _models
from bisail.core.files import check_output


@bench_app.command("e2e")
def bench_e2e_cmd(
    task: TaskOpt = "bowl_shelve",
    quick: Annotated[bool, typer.Option(help="2 seeds x 1 held-out phrasing per variation (minutes here).")] = False,
    seeds: Annotated[int | None, typer.Option(min=1, help="Override the seeds per phrasing (quick 2, full 5).")] = None,
    phrasings: Annotated[
        int | None, typer.Option(min=1, help="At most this many phrasings per variation (full: all held-out).")
    ] = None,
    methods: Annotated[str | None, typer.Option(help="Comma-separated rows of bisail,dp,idmp,dsrl.")] = None,
    variations: Annotated[str | None, typer.Option(help="Comma-separated variations of one task.")] = None,
    retries: Annotated[int, typer.Option(min=0, max=10, help="Reflection rounds after the first.")] = 2,
    prior: PriorOpt = Path("models/aloha-prior"),
    policy: PolicyOpt = "auto",
    work: Annotated[Path, typer.Option(help="Per-unit results (resumable).")] = Path("runs/bench-e2e"),
    overrides: SetOpt = None,
    json_path: JsonOpt = None,
    plot: Annotated[Path | None, typer.Option(help="The bar plot PNG (default: beside --json, else none).")] = None,
) -> None:
    """Paper Table IV: task success (intent and task and coordination on the executed motion) per
    variation kind and task for BiSAIL's loop with up to --retries reflection rounds, the unadapted task
    policy (DP), IDMP-style DMPs and DSRL-style noise steering, on held-out feedback phrasings; with
    rounds, latency per round, safety and evaluations."""
    from bisail.core.errors import ConfigError
    from bisail.eval.bench_e2e import (
        FULL_SEEDS,
        METHODS,
        QUICK_PHRASINGS,
        QUICK_SEEDS,
        E2ESetup,
        combine_tasks,
        run_bench,
    )
    from bisail.eval.bench_e2e import phrasings as held_out  # fmt: skip
    from bisail.tasks import TASKS, get_task

    for path, option in ((json_path, "--json"), (plot, "--plot")):
        if path is not None:
            check_output(path, option)
    check_output(work, "--work", "folder")
    rows = tuple(methods.split(",")) if methods else METHODS
    for m in rows:
        if m not in METHODS:
            raise ConfigError(f"--methods: unknown row {m!r} (expected some of {', '.join(METHODS)})")
    tasks = tuple(TASKS) if task == "all" else (task,)
    if variations and len(tasks) > 1:
        raise ConfigError("--variations: name one task with --task, not all")
    config = _config("bmm", overrides or [])
    n_seeds = seeds or (QUICK_SEEDS if quick else FULL_SEEDS)
    limit = phrasings or (QUICK_PHRASINGS if quick else None)
    setups = []
    for name in tasks:
        t = get_task(name)
        names = tuple(variations.split(",")) if variations else tuple(t.variations)
        for v in names:
            if t.variation(v) is None:
                raise ConfigError(f"--variations: {name} has no variation {v!r}")
        base, pol = _models(name, prior, policy)
        setups.append(E2ESetup(t, base, pol, rows, tuple(held_out(t, names, limit)), n_seeds, config, retries))
    results = []
    for setup in setups:
        with progress_bar() as bar:
            job = bar.add_task(f"{setup.task.name}: {len(setup.phrasings)} phrasings x {setup.seeds} seeds x "
                               f"{len(rows)} methods")  # fmt: skip
            results.append(run_bench(setup, work / setup.task.name, on_progress=functools.partial(_advance, bar, job)))
    result = results[0] if len(results) == 1 else combine_tasks(results)
    _print_table4(result, rows)
    if json_path:
        write_json(json_path, result)
        console.print(f"wrote {json_path}")
    plot = plot or (json_path.with_suffix(".png") if json_path else None)
    if plot:
        from bisail.eval.bench_e2e import METHOD_TITLES
        from bisail.eval.e2e_plots import plot_e2e

        console.print(f"wrote {plot_e2e(result, plot, METHOD_TITLES)}")


def _print_table4(result: dict, methods: tuple[str, ...]) -> None:
    from bisail.eval.bench_e2e import METHOD_TITLES

    rows, tasks = result["rows"], result["tasks"]
    avg = "all" if len(tasks) > 1 else tasks[0]
    for kind in result["kinds"]:
        table = Table(title=f"Table IV, {kind} variations: TSR % (mean ± std over {result['seeds']} seeds)")
        for col in ("method", *tasks, "Avg. TSR"):
            table.add_column(col, justify="left" if col == "method" else "right")
        for m in methods:
            cells = [rows.get(f"{t}/{kind}/{m}") for t in [*tasks, avg]]
            table.add_row(METHOD_TITLES[m], *(f"{c['TSR']:.1f} ± {c['TSR_std']:.1f}" if c else "-" for c in cells))
        console.print(table)
    table = Table(title="Over every kind and task: TSR and its parts, rounds, latency, safety, evaluations")
    for col in ("method", "TSR %", "IA %", "TA %", "CS %", "rounds", "latency / round ms", "safe %", "evaluations"):
        table.add_column(col, justify="left" if col == "method" else "right")
    for m in methods:
        r = rows[f"{avg}/all/{m}"]
        parts = [f"{r[k]:.1f}" for k in ("IA", "TA", "CS")]
        table.add_row(METHOD_TITLES[m], f"{r['TSR']:.1f} ± {r['TSR_std']:.1f}", *parts, f"{r['rounds']:.2f}",
                      f"{r['latency_ms']:.0f}", f"{r['safe']:.0f}", f"{r['evaluations']:.0f}")  # fmt: skip
    console.print(table)
