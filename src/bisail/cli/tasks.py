"""``bisail task ...``: the kitchen tasks."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.table import Table

from bisail.cli.common import (
    MAX_SEED,
    JsonOpt,
    RobotOpt,
    check_robot,
    console,
    demos_path,
    finite,
    progress_bar,
    share_option,
    task_app,
    train_app,
    write_json,
)
from bisail.core.files import check_output
from bisail.core.models import policy_folder, prior_folder

TaskArg = Annotated[str, typer.Argument(help="A task name (see 'bisail task list').")]
VariationOpt = Annotated[str | None, typer.Option(help="A variation of the task (default: nominal).")]


@task_app.command("list")
def task_list() -> None:
    """The tasks, their coordination category and their variations by kind."""
    from bisail.tasks import TASKS, get_task
    from bisail.tasks.variations import KINDS

    table = Table(title="kitchen tasks")
    for col in ("task", "category", "description", *KINDS):
        table.add_column(col)
    for name in TASKS:
        task = get_task(name)
        by_kind = {k: [v for v, var in task.variations.items() if var.kind == k] for k in KINDS}
        table.add_row(name, task.category, task.description, *(", ".join(by_kind[k]) for k in KINDS))
    console.print(table)


@task_app.command("show")
def task_show(
    task: TaskArg,
    variation: VariationOpt = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of the object poses.")] = 0,
    out: Annotated[Path, typer.Option(help="PNG to write.")] = Path("out/scene.png"),
    robot: RobotOpt = "aloha",
) -> None:
    """Render the scene at the skill's start state (front and side views) and list its names."""
    from bisail.embodiment.render import save_png
    from bisail.tasks import get_task
    from bisail.tasks.render import render_states

    check_output(out, "--out")
    t = get_task(task, check_robot(robot))
    scene = t.scene(seed, variation)
    model = t.robot_for(scene)
    views = [render_states(model, scene, scene.start.q, scene.start.grip, view=v)[0] for v in ("front", "side")]
    console.print(f"wrote {save_png(np.concatenate(views, axis=1), out)}")
    info = scene.describe()
    table = Table(title=f"{task} on {robot} ({variation or 'nominal'}, seed {seed})")
    table.add_column("kind")
    table.add_column("names")
    for key in ("objects", "keypoints", "held_points", "regions"):
        table.add_row(key, ", ".join(info[key]))
    console.print(table)


@task_app.command("demo")
def task_demo(
    task: TaskArg,
    variation: VariationOpt = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of the object poses and the demo's noise.")] = 0,
    adapted: Annotated[bool, typer.Option(help="Show the variation's hand-made adaptation instead.")] = False,
    out: Annotated[Path, typer.Option(help="Video to write (.mp4 or .gif).")] = Path("out/demo.mp4"),
    view: Annotated[str, typer.Option(help="front, side or top.")] = "front",
) -> None:
    """Render a scripted demonstration, executed in MuJoCo, as a video (headless)."""
    from bisail.core.errors import TaskError
    from bisail.tasks import get_task
    from bisail.tasks.render import VIEWS, render_states, save_video

    if view not in VIEWS:
        raise TaskError(f"--view {view!r}: expected one of {', '.join(VIEWS)}")
    check_output(out, "--out")
    t = get_task(task)
    scene = t.scene(seed, variation)
    if adapted:
        if variation is None:
            raise TaskError("--adapted needs --variation")
        motion = t.adapted_demo(scene, variation)
    else:
        motion = t.demo(t.scene(seed), np.random.default_rng(seed))  # the nominal skill, in this scene
    ex = t.execute(motion, scene)
    outcome = t.success(ex, scene)
    frames = render_states(t.robot_for(scene), scene, ex.q[0], ex.grip[0], view=view)
    console.print(f"wrote {save_video(frames, out)} ({len(frames)} frames)")
    verdict = "success" if outcome.ok[0] else "failure: " + "; ".join(outcome.reasons[0])
    console.print(f"task predicate: {verdict}")
    if variation is not None:
        from bisail.tasks.predicates import intent_holds

        var = t.variation(variation)
        assert var is not None
        console.print(f"intent of {variation!r}: {bool(intent_holds(var.intent, ex, scene)[0])}")


@task_app.command("eval")
def task_eval(
    task: Annotated[str | None, typer.Argument(help="A task (default: every task).")] = None,
    policy: Annotated[
        str,
        typer.Option(
            help="DP to score beside the scripted skill: 'auto' (models/policies/TASK if present), "
            "'none', or a checkpoint folder (one task)."
        ),
    ] = "auto",
    variation: VariationOpt = None,
    seeds: Annotated[int, typer.Option(min=1, help="Seeds for the nominal success rates.")] = 50,
    variation_seeds: Annotated[int, typer.Option(min=1, help="Seeds per variation.")] = 10,
    robot: RobotOpt = "aloha",
    json_path: JsonOpt = None,
) -> None:
    """Nominal success of the scripted skill and of the task's diffusion policy, and how often the
    unadapted skill meets each variation's intent."""
    from bisail.core.errors import TaskError
    from bisail.diffusion.policy import TaskPolicy
    from bisail.eval.task_eval import evaluate_task, policy_spread, scripted
    from bisail.tasks import TASKS, get_task

    if json_path is not None:
        check_output(json_path, "--json")
    names = [task] if task else list(TASKS)
    tasks = [get_task(n, check_robot(robot)) for n in names]  # unknown names fail here, before any work
    if policy not in ("auto", "none") and len(names) != 1:
        raise TaskError("--policy PATH scores one task's policy: name the task too")
    policies = {
        n: (Path(policy) if policy not in ("auto", "none") else policy_folder(n, robot))
        for n in names
        if policy != "none" and (policy != "auto" or (policy_folder(n, robot) / "config.json").is_file())
    }
    loaded = {n: TaskPolicy.load(path) for n, path in policies.items()}  # a bad checkpoint fails before any work
    skills = {n: _policy_skill(loaded[n], path) for n, path in policies.items()}
    results = {}
    with progress_bar(transient=True) as bar:
        for t in tasks:
            job = bar.add_task(t.name, total=None)
            show = lambda done, total, job=job: bar.update(job, completed=done, total=total)  # noqa: E731
            results[t.name] = evaluate_task(
                t, scripted, seeds, variation_seeds, [variation] if variation else None, show
            )
            if t.name in policies:
                bar.update(job, description=f"{t.name} policy", completed=0)
                dp = evaluate_task(t, skills[t.name], seeds, variation_seeds, [], show)
                results[t.name]["policy_success"] = dp["success"]
                results[t.name]["policy_end_spread_m"] = policy_spread(loaded[t.name], t)
                results[t.name]["policy"] = str(policies[t.name])
    table = Table(title=f"tasks: {seeds} seeds nominal, {variation_seeds} per variation (unadapted = scripted skill)")
    for col in ("task", "scripted", "DP", "DP end spread", "unadapted IA object", "environment", "preference",
                "adapted IA"):  # fmt: skip
        table.add_column(col, justify="left" if col == "task" else "right")
    for name, r in results.items():
        adapted = np.mean([v["adapted_ia"] for v in r["variations"].values()]) if r["variations"] else float("nan")
        pct = lambda key, r=r: f"{100 * r[key]:.0f}%" if key in r else ""  # noqa: E731
        cells = [pct(f"unadapted_ia_{k}") for k in ("object", "environment", "preference")]
        spread = f"{100 * r['policy_end_spread_m']:.1f} cm" if "policy_end_spread_m" in r else "-"
        table.add_row(name, pct("success"), pct("policy_success") or "-", spread, *cells, f"{100 * adapted:.0f}%")
    console.print(table)
    if variation or len(names) == 1:
        detail = Table(title="per variation")
        for col in ("variation", "kind", "unadapted IA", "unadapted TA", "adapted IA"):
            detail.add_column(col)
        for r in results.values():
            for vname, v in r["variations"].items():
                row = [f"{100 * v[k]:.0f}%" for k in ("unadapted_ia", "unadapted_ta", "adapted_ia")]
                detail.add_row(vname, v["kind"], *row)
        console.print(detail)
    if json_path is not None:
        rows = {name: {k: v for k, v in r.items() if k != "variations"} for name, r in results.items()}
        for name, r in results.items():
            rows.update({f"{name}/{vn}": v for vn, v in r["variations"].items()})
        write_json(json_path, {"rows": rows})
        console.print(f"wrote {json_path}")


def _policy_skill(policy, path: Path):
    """A loaded task policy (from ``path``) as a skill: the unadapted motion ``bisail.session`` starts
    from (one seeded DDIM sample from the scene's observation)."""

    def skill(task, scene, seed: int):
        from bisail.core.errors import CheckpointError
        from bisail.session.loop import unadapted_motion

        if policy.task != task.name or policy.embodiment != task.embodiment:
            raise CheckpointError(f"{path}: a policy for {policy.task!r} on {policy.embodiment!r}, not "
                                  f"{task.name!r} on {task.embodiment!r}")  # fmt: skip
        return unadapted_motion(task, scene, policy, seed)

    return skill


def policy_prior(prior: Path, task, out: Path, resume: bool):
    """The prior a task policy shares its normaliser and schedule with, after refusing an ``out`` that
    holds another run (without ``--resume``) and a prior of another embodiment."""
    from bisail.core.errors import CheckpointError
    from bisail.diffusion import MotionPrior

    if out.exists() and not resume and any(out.iterdir()):
        raise CheckpointError(f"{out}: already holds a run; pass --resume to continue it, or choose another --out")
    base = MotionPrior.load(prior)
    if base.embodiment != task.embodiment:
        raise CheckpointError(f"{prior}: a prior for {base.embodiment!r}, the task runs on {task.embodiment!r}")
    return base


def fit_policy(trainer, steps: int, resume: bool, start: str) -> tuple[int, float]:
    """Resume ``trainer`` if asked, print ``start``, train with a progress bar and save; returns the last
    step and validation loss."""
    if resume and not trainer.load_state(missing_ok=True):
        console.print(f"{trainer.out}: no checkpoint saved yet (stopped before the first), starting at step 0")
    console.print(start)
    with progress_bar(fields="loss {task.fields[loss]:.4f}") as bar:
        job = bar.add_task("train", total=steps, completed=trainer.step, loss=float("nan"))
        result = trainer.fit(on_step=lambda step, info: bar.update(job, completed=step, loss=info["loss"]))
    trainer.save()
    return result["step"], trainer.history[-1]["val"] if trainer.history else float("nan")


@train_app.command("policy")
def train_policy_cmd(
    task: TaskArg,
    prior: Annotated[
        Path | None, typer.Option(help="The motion prior whose normaliser and schedule to share (default: ROBOT's).")
    ] = None,
    demos: Annotated[
        Path | None, typer.Option(help="Demo dataset (default data/demos/TASK.zarr; made if missing).")
    ] = None,
    seeds: Annotated[int, typer.Option(min=2, help="Scenes to script demos in, when making the dataset.")] = 150,
    per_seed: Annotated[int, typer.Option(min=1, help="Noisy demos per scene.")] = 4,
    broad: Annotated[
        float, share_option("Share of demos on a random plan within the task (any goal surface, carry height).")
    ] = 0.0,
    shapes: Annotated[
        float, share_option("Share of scenes with random object geometry (a plate, pan, carrot or steak of any size).")
    ] = 0.0,
    out: Annotated[
        Path | None, typer.Option(help="Checkpoint folder (default models/policies/TASK, or .../ROBOT/TASK).")
    ] = None,
    mixture_share: Annotated[
        float | None,
        typer.Option(
            min=0.01,
            max=0.99,
            help="Train the broad expert of a two-expert task policy: OUT is the nominal policy's folder/broad, "
            "and its mixture.json gets this share of the search's chains.",
        ),
    ] = None,
    steps: Annotated[int, typer.Option(min=1, help="Optimizer steps.")] = 12000,
    batch: Annotated[int, typer.Option(min=2, help="Batch size.")] = 256,
    lr: Annotated[float, typer.Option(min=1e-9, callback=finite, help="Peak learning rate.")] = 1e-3,
    width: Annotated[int, typer.Option(min=8, help="Transformer width.")] = 64,
    layers: Annotated[int, typer.Option(min=1, help="Transformer layers.")] = 3,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of initialisation, batches and noise.")] = 0,
    resume: Annotated[
        bool, typer.Option(help="Continue the run in OUT exactly where it stopped (at step 0 if before a checkpoint).")
    ] = False,
    robot: RobotOpt = "aloha",
) -> None:
    """Train a task's diffusion policy p(motion | observation) on its scripted demos, sharing the prior's
    normaliser and noise schedule (so their scores compose)."""
    from bisail.core.errors import CheckpointError, ConfigError
    from bisail.diffusion.configuration_policy import PolicyConfig
    from bisail.diffusion.train import Conditioning, DenoiserTrainer, TrainConfig
    from bisail.tasks import get_task
    from bisail.tasks.demos import generate_demos, load_demos, save_demos, split_rows

    t = get_task(task, check_robot(robot))
    out = check_output(out or policy_folder(task, robot), "--out", "folder")
    if mixture_share is not None and (out.name != "broad" or not (out.parent / "config.json").is_file()):
        raise CheckpointError(f"--out {out}: a broad expert goes in the nominal policy's folder/broad "
                              "(e.g. models/policies/TASK/broad, beside a trained models/policies/TASK)")  # fmt: skip
    demos = demos or demos_path(task, robot)
    if shapes > 0 and not t.shape_changes(np.random.default_rng(0)):
        raise ConfigError(f"--shapes {shapes}: task {task!r} has no object geometry to draw (its shape_changes)")
    if not demos.exists():  # made here
        check_output(demos, "--demos", "folder")
    elif broad > 0 or shapes > 0:
        console.print(f"[yellow]{demos} exists: training on it as it is; --broad and --shapes apply only where "
                      "the dataset is made (pass a new --demos)[/yellow]")  # fmt: skip
    base = policy_prior(prior or prior_folder(robot), t, out, resume)
    if not demos.exists():
        with progress_bar() as bar:
            job = bar.add_task(f"scripting {task} demos", total=seeds)
            made = generate_demos(t, seeds, per_seed, on_progress=lambda k: bar.update(job, completed=k), broad=broad,
                                  shapes=shapes)  # fmt: skip
        save_demos(made, demos, t.observation_names())
        console.print(f"wrote {demos}: {len(made.motion)} of {made.attempts} scripted demos succeeded")
    data = load_demos(demos)
    if data.task != task or data.embodiment != t.embodiment:
        raise CheckpointError(
            f"{demos}: demos of {data.task!r} on {data.embodiment!r}, not {task!r} on {t.embodiment!r}"
        )
    train_rows, val_rows = split_rows(data.seeds)
    net = PolicyConfig(obs_dim=data.obs.shape[1], width=width, layers=layers)
    trainer = DenoiserTrainer(
        data.motion[train_rows], data.motion[val_rows], t.embodiment, out, net,
        TrainConfig.for_policy(steps, batch, lr, seed), schedule=base.schedule, normalizer=base.normalizer,
        conditioning=Conditioning(data.obs[train_rows], data.obs[val_rows], task),
    )  # fmt: skip
    start = f"training the {task} policy on {len(train_rows)} demos ({len(val_rows)} validate)"
    step, val = fit_policy(trainer, steps, resume, start)
    console.print(f"step {step}: {task} policy in {out} (validation diffusion loss {val:.4f})")
    if mixture_share is not None:
        from bisail.diffusion.policy import load_task_policy, write_mixture_spec

        write_mixture_spec(out.parent, out.name, mixture_share)
        load_task_policy(out.parent)  # the pair composes (one normaliser, one schedule) or this fails here
        console.print(f"{out.parent}: a two-expert policy, {mixture_share:.0%} of the search's chains broad")
