"""``bisail adapt`` and ``bisail bench modulation``: online motion modulation (paper Sec. IV-C)."""

from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.markup import escape
from rich.table import Table

from bisail.cli.common import (
    MAX_SEED,
    JsonOpt,
    RobotOpt,
    app,
    bench_app,
    check_robot,
    console,
    progress_bar,
    write_json,
)
from bisail.cli.safety import DurationOpt
from bisail.core.files import check_output
from bisail.core.models import policy_folder, prior_folder

if TYPE_CHECKING:
    from bisail.tasks.base import KitchenTask

TaskOpt = Annotated[str, typer.Option("--task", help="A task name (bisail task list); 'all' for bench modulation.")]
PolicyOpt = Annotated[
    str,
    typer.Option(
        help="The task policy: 'auto' (models/policies/TASK if it exists, with its broad expert where it has one), "
        "'nominal' (that policy without its broad expert), 'none', or a checkpoint."
    ),
]


def _models(task: str, prior: Path, policy: str, robot: str = "aloha"):
    from bisail.core.errors import CheckpointError
    from bisail.diffusion import MotionPrior
    from bisail.diffusion.policy import load_task_policy

    base = MotionPrior.load(prior)
    if base.embodiment != robot:
        raise CheckpointError(f"{prior}: a motion prior for {base.embodiment!r}, the task runs on {robot!r}")
    default = policy in ("auto", "nominal")
    path = policy_folder(task, robot) if default else None if policy == "none" else Path(policy)
    if path is None or (default and not (path / "config.json").is_file()):
        if default:
            console.print(f"[yellow]no task policy for {task} in {path}: composing the prior and the coordination "
                          "energy only; the original motion is the scripted skill[/yellow]")  # fmt: skip
        return base, None
    pol = load_task_policy(path, "nominal" if policy == "nominal" else "all")
    if pol.task != task:
        raise CheckpointError(f"{path}: a policy for {pol.task!r}, not {task!r}")
    return base, pol


def _changes(overrides: list[str]) -> dict[str, Any]:
    """``--set KEY=VALUE`` items as ModulationConfig changes (a VALUE that is JSON is read as JSON)."""
    from bisail.core.errors import ConfigError
    from bisail.modulation import ModulationConfig

    fields = ModulationConfig().to_dict()
    changes = {}
    for item in overrides:
        key, sep, value = item.partition("=")
        if not sep or key not in fields:
            raise ConfigError(f"--set {item!r}: expected KEY=VALUE with KEY one of {', '.join(fields)}")
        try:
            changes[key] = json.loads(value)
        except json.JSONDecodeError:
            changes[key] = value
    return changes


def _config(method: str, overrides: list[str], task: KitchenTask | None = None):
    """``method``'s config with the ``--set`` changes, on ``task``'s own defaults where one is named
    (``session.task_config``), else on the global ones (a run over several tasks: what its JSON records)."""
    from bisail.modulation import ModulationConfig, method_config
    from bisail.session import task_config

    changes = _changes(overrides)
    if task is not None:
        return task_config(task, changes, method)
    return method_config(method, ModulationConfig().with_(**changes))


SetOpt = Annotated[list[str] | None, typer.Option("--set", help="Override a ModulationConfig field: KEY=VALUE.")]


@app.command("adapt")
def adapt_cmd(
    task: TaskOpt = "bowl_shelve",
    variation: Annotated[
        str | None, typer.Option(help="A variation of the task (its scene; its objective without --feedback).")
    ] = None,
    feedback: Annotated[
        str | None, typer.Option(help="What the person says: reason -> modulate -> execute -> reflect.")
    ] = None,
    objective: Annotated[Path | None, typer.Option(help="An Objective JSON file instead of the annotated one.")] = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Scene seed (object poses) and sampler seed.")] = 0,
    method: Annotated[str, typer.Option(help="bmm or a baseline (bisail bench modulation lists them).")] = "bmm",
    backend: Annotated[str, typer.Option(help="Reasoning backend for --feedback: offline or openai.")] = "offline",
    model: Annotated[str | None, typer.Option(help="LLM model (or BISAIL_LLM_MODEL).")] = None,
    base_url: Annotated[str | None, typer.Option(help="LLM endpoint (or BISAIL_LLM_BASE_URL).")] = None,
    retries: Annotated[int, typer.Option(min=0, help="Reflection rounds after the first, with --feedback.")] = 3,
    fallback: Annotated[bool, typer.Option(help="Unusable LLM replies: answer offline (else fail).")] = True,
    prior: Annotated[Path | None, typer.Option(help="The motion prior checkpoint (default: ROBOT's).")] = None,
    policy: PolicyOpt = "auto",
    robot: RobotOpt = "aloha",
    out: Annotated[Path, typer.Option(help="Folder for the video, the plot and report.json.")] = Path("out/adapt"),
    video: Annotated[bool, typer.Option(help="Render original vs adapted (headless MuJoCo).")] = True,
    overrides: SetOpt = None,
    export: Annotated[
        Path | None, typer.Option(help="The kept round's executed motion as a timed joint trajectory (.json, .csv).")
    ] = None,
    duration: DurationOpt = 12.0,
) -> None:
    """Adapt the task's skill: to what a person says (--feedback: reason, modulate, execute, reflect,
    up to --retries more rounds), to a variation's annotated objective, or to an Objective file. Every
    round's motion passes the safety gate before it is executed (else the best passing candidate of
    the final population, else the original; nothing when none passes). Runs on ``bisail.session``."""
    from bisail.cli.reasoning import make_backend, print_reasoning
    from bisail.core.errors import ConfigError, ObjectiveError, TaskError
    from bisail.core.files import read_text
    from bisail.reasoning.objective import Objective
    from bisail.session import SafetyConfig, SafetyGate, Session
    from bisail.session.export import check_export_path
    from bisail.tasks import get_task

    check_output(out, "--out", "folder")
    if export is not None:
        check_output(check_export_path(export), "--export")
    gate = SafetyGate(SafetyConfig(duration=duration))
    # an objective file is read and validated before any model is loaded
    goal = None
    if objective is not None and feedback is None:
        goal = Objective.parse(read_text(objective, "objective file", error=ObjectiveError), source=str(objective))
    t = get_task(task, check_robot(robot))
    var = t.variation(variation)
    scene = t.scene(seed, variation)
    config = _config(method, overrides or [], t)
    base, pol = _models(task, prior or prior_folder(robot), policy, robot)
    if feedback is None and goal is None:  # after the flags and models are checked, as before the session
        if var is None:
            raise TaskError("adapt needs --feedback TEXT, --variation (its annotated objective) or --objective FILE")
        goal = Objective.parse(var.objective, source=f"{task}/{variation} objective")
    llm = make_backend(backend, model, base_url) if feedback is not None else None
    session = Session(t, scene, llm, base, pol, config=config, gate=gate, seed=seed, fallback=fallback)
    title = f"{task} / {variation or 'nominal scene'} (seed {seed}, {method})"
    if feedback is not None:

        def show(r) -> None:
            if r.reasoning is not None:
                print_reasoning(r.reasoning, r.log)
            _print_round(r, title)

        rounds = session.talk(feedback, retries, on_round=show)
        verdict = rounds[-1].reflection
        if verdict is None:
            console.print(f"stopping: nothing passed the safety gate, {retries} retries used")
        elif not verdict.success:
            console.print(f"stopping: {retries} retries used")
        last = Session.best(rounds)  # what is reported, plotted and exported
        if last is not rounds[-1]:
            console.print(f"keeping round {last.index + 1}: the reflection judges it best (the task's outcome, "
                          "then the fewest unmet terms)")  # fmt: skip
    else:
        assert goal is not None
        last = session.pursue(goal)
        _print_round(last, title, reflect=False)

    out.mkdir(parents=True, exist_ok=True)
    history = session.history()
    # the kept round's entry at the top (as before the session), then what the whole run was
    report = {**history["rounds"][last.index], "task": task, "robot": robot, "variation": variation, "seed": seed,
              "method": method, "feedback": feedback, "reasoning": session.rounds[0].steps, "config": config.to_dict(),
              "rounds": history["rounds"], "original": history["original"]}  # fmt: skip
    if last.executed is None:  # nothing executed: the report says why, no plot or video
        write_json(out / "report.json", report)
        console.print(f"wrote {out / 'report.json'}")
        if export is not None:
            raise ConfigError(f"--export {export}: no motion of any round passed the safety gate; nothing written")
        return
    if export is not None:
        console.print(f"wrote {_export(session, last, export, variation, feedback)}")
    from bisail.eval.modulation_plots import plot_population

    plot = plot_population(last.adaptation, scene, out / "population.png",
                           f"{task} / {variation or feedback or objective} — {method}")  # fmt: skip
    write_json(out / "report.json", report)
    console.print(f"wrote {plot} and {out / 'report.json'}")
    if video:
        from bisail.tasks.render import save_video
        from bisail.tasks.video import comparison_video

        panels, obstacles = _video_panels(last), last.objective.obstacles()
        frames, camera = comparison_video(t.robot_for(scene), scene, panels, title, feedback, obstacles)
        path = save_video(frames, out / "original_vs_adapted.mp4")
        console.print(f"wrote {path} (left: original, right: {panels[1].label}; {camera.line()})")


def _video_panels(r) -> list:
    """The original and the executed motion of round ``r`` as video panels, with their outcome lines
    (coordination within bench e2e's CS tolerance)."""
    from bisail.eval.bench_e2e import E2ESetup
    from bisail.tasks.video import Panel

    out, ex = r.outcome, r.execution

    def yes(flag: bool | None) -> str:
        return "-" if flag is None else "yes" if flag else "no"

    pos, rot = out.coordination_error
    coordinated = pos <= E2ESetup.pos_tol and rot <= E2ESetup.rot_tol
    intent = out.intent is not None
    before = [f"intent {yes(out.base_intent)}"] * intent + [f"task {yes(out.base_task_success)}"]
    after = [f"intent {yes(out.intent)}"] * intent + [f"task {yes(out.task_success)}"]
    after.append(f"coordination {yes(coordinated)}")
    label = "adapted" if r.selection.source == "adapted" else f"{r.selection.source} (fallback)"
    return [Panel("original", ex.q[1], ex.grip[1], " · ".join(before)),
            Panel(label, ex.q[0], ex.grip[0], " · ".join(after))]  # fmt: skip


def _print_round(r, title: str, reflect: bool = True) -> None:
    """A round's safety line, its table (reward, IA, TA, CS against the motion it adapts), timings and
    reflection."""
    safe, out = r.selection, r.outcome
    console.print(escape(safe.line()))
    if out is None:
        console.print("stopping: no motion passes the safety gate")
        return
    head = f"{title} — round {r.index + 1}"
    table = Table(title=head if safe.source == "adapted" else f"{head}, executing the {safe.source}")
    for col in ("", "original", "adapted" if safe.source == "adapted" else safe.source):
        table.add_column(col, justify="right" if col else "left")
    table.add_row("reward", f"{out.base_reward:.4f}", f"{out.reward:.4f}")
    if out.intent is not None:
        table.add_row("intent (IA, ground truth)", str(out.base_intent), str(out.intent))
    table.add_row("task (TA)", str(out.base_task_success), str(out.task_success))
    pos_err, rot_err = out.coordination_error
    table.add_row(f"coordination {r.objective.coordination} (CS)", "-", f"{pos_err * 100:.2f} cm / {rot_err:.3f} rad")
    console.print(table)
    if not out.task_success:
        console.print("task predicate: " + escape("; ".join(out.task_reasons)))
    times = " ".join(f"{name} {1000 * v:.0f} ms" for name, v in r.adaptation.timings.items())
    console.print(f"timings: {times}; network calls {r.adaptation.calls}")
    if reflect and r.reflection is not None:
        verdict = r.reflection
        console.print(f"reflection: delta = {int(verdict.success)}"
                      + (f"; unmet: {escape(', '.join(verdict.unmet))}" if verdict.unmet else ""))  # fmt: skip
        for rule in verdict.fired:
            console.print(f"  rule: {escape(rule)}")


def _export(session, r, path: Path, variation: str | None, feedback: str | None) -> Path:
    from bisail.session.export import write_trajectory
    from bisail.session.safety import Limits

    robot = session.task.robot_for(session.scene)
    meta = {"robot": robot.name, "task": session.task.name, "variation": variation,
            "seed": session.seed, "feedback": feedback,
            "source": f"bisail adapt, round {len(session.rounds)}: the {r.selection.source} motion"}  # fmt: skip
    return write_trajectory(path, r.selection.trajectory, Limits.of(robot), r.selection.verdict, meta)


@bench_app.command("modulation")
def bench_modulation_cmd(
    task: TaskOpt = "bowl_shelve",
    quick: Annotated[bool, typer.Option(help="3 trials per objective instead of 20 (minutes here).")] = False,
    trials: Annotated[int | None, typer.Option(min=1, help="Override the trials per objective.")] = None,
    methods: Annotated[str | None, typer.Option(help="Comma-separated rows (default: all).")] = None,
    variations: Annotated[str | None, typer.Option(help="Comma-separated objectives (default: all).")] = None,
    prior: Annotated[Path | None, typer.Option(help="The motion prior checkpoint (default: ROBOT's).")] = None,
    policy: PolicyOpt = "auto",
    robot: RobotOpt = "aloha",
    work: Annotated[Path, typer.Option(help="Per-unit results (resumable).")] = Path("runs/bench-modulation"),
    overrides: SetOpt = None,
    diagnose: Annotated[
        bool, typer.Option(help="Where the first method's adaptations are lost: populations, oracle, hand-made.")
    ] = False,
    json_path: JsonOpt = None,
) -> None:
    """Paper Table III: BMM and its ablations (post-hoc ranking, CEM, MPPI, no MCMC, classifier
    guidance, no prior score) on the task's annotated objectives: IA / TA / CS with spread over trial
    seeds, median latency with its breakdown, and network calls."""
    from bisail.core.errors import ConfigError
    from bisail.eval.bench_modulation import FULL_TRIALS, QUICK_TRIALS, BenchSetup, combine_tasks, run_bench
    from bisail.modulation import METHODS
    from bisail.tasks import TASKS, get_task

    if json_path is not None:
        check_output(json_path, "--json")
    check_output(work, "--work", "folder")
    tasks = tuple(TASKS) if task == "all" else (task,)
    rows = tuple(methods.split(",")) if methods else ("bmm",) if diagnose else tuple(METHODS)
    for m in rows:
        if m not in METHODS:
            raise ConfigError(f"--methods: unknown row {m!r} (expected some of {', '.join(METHODS)})")
    if variations and len(tasks) > 1:
        raise ConfigError("--variations: name one task with --task, not all")
    config = _config("bmm", overrides or [])
    n_trials = trials or (QUICK_TRIALS if quick else FULL_TRIALS)
    setups = []
    for name in tasks:
        t = get_task(name, check_robot(robot))
        names = tuple(variations.split(",")) if variations else tuple(t.variations)
        for v in names:
            t.variation(v)
        base, pol = _models(name, prior or prior_folder(robot), policy, robot)
        setups.append(BenchSetup(t, base, pol, rows, names, n_trials, _config("bmm", overrides or [], t)))
    if diagnose:
        if len(setups) > 1:
            raise ConfigError("--diagnose: name one task with --task")
        _print_diagnosis(setups[0], work / task, json_path)
        return
    results = {}
    for setup in setups:
        name = setup.task.name
        with progress_bar() as bar:
            job = bar.add_task(
                f"{name}: {len(setup.variations)} objectives x {setup.trials} trials x {len(rows)} methods"
            )
            progress = functools.partial(_advance, bar, job)
            results[name] = run_bench(setup, work / name, on_progress=progress)
        _print_table3(results[name], f"Table III on {name}: {len(setup.variations)} objectives x {setup.trials} "
                      "trials (mean ± std over trials)")  # fmt: skip
    if len(results) == 1:
        result = results[task]
    else:
        result = combine_tasks(results, n_trials, config.to_dict())
        average = {m: result["rows"][f"all/{m}"] for m in rows}
        _print_table3({"rows": average}, f"Table III, mean over {len(results)} tasks' objectives ({n_trials} trials)")
    if json_path:
        write_json(json_path, result)
        console.print(f"wrote {json_path}")


def _advance(bar, job, done: int, total: int) -> None:
    bar.update(job, completed=done, total=total)


def _print_table3(result: dict, title: str) -> None:
    from bisail.modulation import METHOD_TITLES

    table = Table(title=title)
    for col in ("method", "IA %", "TA %", "CS %", "all 3 %", "latency ms", "prior", "policy", "energy", "reward",
                "reward grad", "calls"):  # fmt: skip
        table.add_column(col, justify="left" if col == "method" else "right")
    for m, row in result["rows"].items():
        cells = [f"{row[k]:.1f} ± {row[k + '_std']:.1f}" for k in ("IA", "TA", "CS", "ALL")]
        parts = [f"{row.get(p + '_ms', 0.0):.0f}" for p in ("prior", "policy", "energy", "reward", "reward_grad")]
        table.add_row(METHOD_TITLES[m], *cells, f"{row['latency_ms']:.0f}", *parts, f"{row['calls']:.0f}")
    console.print(table)


def _print_diagnosis(setup, work: Path, json_path: Path | None) -> None:
    from collections import Counter

    from bisail.eval.bench_modulation import DIAGNOSIS, run_diagnosis

    name = setup.task.name
    with progress_bar() as bar:
        job = bar.add_task(f"{name}: diagnosing {setup.methods[0]} on {len(setup.variations)} objectives x "
                           f"{setup.trials} trials")  # fmt: skip
        result = run_diagnosis(setup, work, on_progress=lambda k, n: bar.update(job, completed=k, total=n))
    table = Table(title=f"Where {setup.methods[0]} loses on {name} (% of units; populations: % of candidates)")
    table.add_column("objective")
    for key in DIAGNOSIS:
        table.add_column(key.replace("_", " "), justify="right")
    for variation, row in result["rows"].items():
        table.add_row(variation, *(f"{row[k]:.0f}" for k in DIAGNOSIS), style="bold" if variation == "all" else None)
    console.print(table)
    for key, text in DIAGNOSIS.items():
        console.print(f"  {key}: {text}")
    for variation, reasons in result["reasons"].items():
        if reasons:
            top, _ = Counter(r.split(" at state")[0] for r in reasons).most_common(1)[0]
            console.print(f"  {variation}: the chosen motion fails the task {len(reasons)}x, mostly: {escape(top)}")
    if json_path:
        write_json(json_path, result)
        console.print(f"wrote {json_path}")
