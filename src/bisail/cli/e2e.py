"""``bisail bench e2e``: paper Table IV in simulation (``bisail.eval.bench_e2e``)."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from bisail.cli.common import JsonOpt, RobotOpt, bench_app, check_robot, console, progress_bar, write_json
from bisail.cli.modulate import PolicyOpt, SetOpt, TaskOpt, _advance, _config, _models
from bisail.core.files import check_output
from bisail.core.models import prior_folder


@bench_app.command("e2e")
def bench_e2e_cmd(
    task: TaskOpt = "bowl_shelve",
    quick: Annotated[bool, typer.Option(help="2 seeds x 1 held-out phrasing per variation (minutes here).")] = False,
    seeds: Annotated[int | None, typer.Option(min=1, help="Override the seeds per phrasing (quick 2, full 5).")] = None,
    phrasings: Annotated[
        int | None, typer.Option(min=1, help="At most this many phrasings per variation (full: all held-out).")
    ] = None,
    methods: Annotated[str | None, typer.Option(help="Comma-separated rows of bisail,dp,idmp,dsrl,lang.")] = None,
    variations: Annotated[str | None, typer.Option(help="Comma-separated variations of one task.")] = None,
    retries: Annotated[int, typer.Option(min=0, max=10, help="Reflection rounds after the first.")] = 2,
    prior: Annotated[Path | None, typer.Option(help="The motion prior checkpoint (default: ROBOT's).")] = None,
    policy: PolicyOpt = "auto",
    robot: RobotOpt = "aloha",
    lang_policy: Annotated[
        str,
        typer.Option(
            help="The lang row's language-conditioned policy: 'auto' (models/lang-policies/TASK; without one the "
            "row is marked not available), or a checkpoint folder (one task)."
        ),
    ] = "auto",
    work: Annotated[Path, typer.Option(help="Per-unit results (resumable).")] = Path("runs/bench-e2e"),
    overrides: SetOpt = None,
    json_path: JsonOpt = None,
    plot: Annotated[Path | None, typer.Option(help="The bar plot PNG (default: beside --json, else none).")] = None,
) -> None:
    """Paper Table IV: task success (intent and task and coordination on the executed motion) per
    variation kind and task for BiSAIL's loop with up to --retries reflection rounds, the unadapted task
    policy (DP), IDMP-style DMPs and DSRL-style noise steering, on held-out feedback phrasings; with
    rounds, latency per round, safety and evaluations; and an end-to-end language-conditioned policy
    (lang), in-distribution and held-out variations apart."""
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
    if lang_policy != "auto" and len(tasks) > 1:
        raise ConfigError("--lang-policy PATH: name one task with --task, not all")
    _config("bmm", overrides or [])  # a bad --set fails here, before any model is loaded
    n_seeds = seeds or (QUICK_SEEDS if quick else FULL_SEEDS)
    limit = phrasings or (QUICK_PHRASINGS if quick else None)
    setups = []
    for name in tasks:
        t = get_task(name, check_robot(robot))
        names = tuple(variations.split(",")) if variations else tuple(t.variations)
        for v in names:
            if t.variation(v) is None:
                raise ConfigError(f"--variations: {name} has no variation {v!r}")
        base, pol = _models(name, prior or prior_folder(robot), policy, robot)
        lang, unavailable = _lang_policy(name, lang_policy, robot) if "lang" in rows else (None, {})
        mine = tuple(m for m in rows if m not in unavailable)
        setups.append(E2ESetup(t, base, pol, mine, tuple(held_out(t, names, limit)), n_seeds,
                               _config("bmm", overrides or [], t), retries,
                               lang=lang, unavailable=unavailable))  # fmt: skip
    results = []
    for setup in setups:
        with progress_bar() as bar:
            job = bar.add_task(f"{setup.task.name}: {len(setup.phrasings)} phrasings x {setup.seeds} seeds x "
                               f"{len(setup.methods)} methods")  # fmt: skip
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


def _lang_policy(task: str, option: str, robot: str = "aloha"):
    """The lang row's policy, or None and why it is not available (``auto`` without a checkpoint, or on
    a robot other than ALOHA, which has no shipped language policy)."""
    from bisail.core.errors import CheckpointError
    from bisail.diffusion.lang_policy import LangPolicy
    from bisail.eval.e2e_lang import LANG_POLICIES

    if option == "auto" and robot != "aloha":
        return None, {"lang": f"no language-conditioned policy for {robot} (pass --lang-policy PATH)"}
    path = LANG_POLICIES / task if option == "auto" else Path(option)
    if option == "auto" and not (path / "config.json").is_file():
        why = f"no language-conditioned policy in {path} (train one: bisail train lang-policy {task})"
        return None, {"lang": why}
    lang = LangPolicy.load(path)
    if lang.task != task:
        raise CheckpointError(f"{path}: a language policy for {lang.task!r}, not {task!r}")
    return lang, {}


def _print_table4(result: dict, methods: tuple[str, ...]) -> None:
    from bisail.eval.bench_e2e import METHOD_TITLES

    rows, tasks = result["rows"], result["tasks"]
    avg = "all" if len(tasks) > 1 else tasks[0]
    unavailable = result.get("unavailable", {})
    na = "n/a"
    for kind in result["kinds"]:
        table = Table(title=f"Table IV, {kind} variations: TSR % (mean ± std over {result['seeds']} seeds)")
        for col in ("method", *tasks, "Avg. TSR"):
            table.add_column(col, justify="left" if col == "method" else "right")
        for m in methods:
            cells = [rows.get(f"{t}/{kind}/{m}") for t in [*tasks, avg]]
            empty = na if m in unavailable else "-"
            table.add_row(METHOD_TITLES[m], *(f"{c['TSR']:.1f} ± {c['TSR_std']:.1f}" if c else empty for c in cells))
        console.print(table)
    table = Table(title="Over every kind and task: TSR and its parts, rounds, latency, safety, evaluations")
    for col in ("method", "TSR %", "IA %", "TA %", "CS %", "rounds", "latency / round ms", "safe %", "evaluations"):
        table.add_column(col, justify="left" if col == "method" else "right")
    for m in methods:
        r = rows.get(f"{avg}/all/{m}")
        if r is None:
            table.add_row(METHOD_TITLES[m], *[na] * 8)
            continue
        parts = [f"{r[k]:.1f}" for k in ("IA", "TA", "CS")]
        table.add_row(METHOD_TITLES[m], f"{r['TSR']:.1f} ± {r['TSR_std']:.1f}", *parts, f"{r['rounds']:.2f}",
                      f"{r['latency_ms']:.0f}", f"{r['safe']:.0f}", f"{r['evaluations']:.0f}")  # fmt: skip
    console.print(table)
    if "lang" in methods and "lang" not in unavailable:
        split = Table(title="Language-conditioned DP: TSR % on variations it was trained on (ID, new phrasings) "
                            "and held-out variations (OOD)")  # fmt: skip
        for col in ("kind", "ID TSR %", "ID IA %", "ID units", "OOD TSR %", "OOD IA %", "OOD units"):
            split.add_column(col, justify="left" if col == "kind" else "right")
        for kind in [*result["kinds"], "all"]:
            r = rows.get(f"{avg}/{kind}/lang")
            if r is None:
                continue
            cell = lambda m, s, r=r: "-" if not r[f"units_{s}"] else f"{r[f'{m}_{s}']:.1f} ± {r[f'{m}_{s}_std']:.1f}"  # noqa: E731
            split.add_row(kind, cell("TSR", "id"), cell("IA", "id"), f"{r['units_id']:.0f}", cell("TSR", "ood"),
                          cell("IA", "ood"), f"{r['units_ood']:.0f}")  # fmt: skip
        console.print(split)
    for m, why in unavailable.items():
        console.print(f"[yellow]{METHOD_TITLES[m]}: not available: {why}[/yellow]")
