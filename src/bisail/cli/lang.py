"""``bisail train lang-policy``: the end-to-end language-conditioned baseline of Table IV."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from bisail.cli.common import MAX_SEED, PRIOR, console, finite, progress_bar, train_app
from bisail.cli.tasks import TaskArg, fit_policy, policy_prior
from bisail.core.files import check_output


@train_app.command("lang-policy")
def train_lang_policy_cmd(
    task: TaskArg,
    prior: Annotated[Path, typer.Option(help="The motion prior whose normaliser and schedule to share.")] = PRIOR,
    demos: Annotated[
        Path | None, typer.Option(help="Language demo dataset (default data/lang-demos/TASK.zarr; made if missing).")
    ] = None,
    seeds: Annotated[
        int, typer.Option(min=2, help="Scenes per variation (and nominal), when making the dataset.")
    ] = 150,
    per_seed: Annotated[int, typer.Option(min=1, help="Noisy demos per scene.")] = 4,
    out: Annotated[Path | None, typer.Option(help="Checkpoint folder (default models/lang-policies/TASK).")] = None,
    steps: Annotated[int, typer.Option(min=1, help="Optimizer steps.")] = 20000,
    batch: Annotated[int, typer.Option(min=2, help="Batch size.")] = 256,
    lr: Annotated[float, typer.Option(min=1e-9, callback=finite, help="Peak learning rate.")] = 1e-3,
    width: Annotated[int, typer.Option(min=8, help="Transformer width.")] = 64,
    layers: Annotated[int, typer.Option(min=1, help="Transformer layers.")] = 3,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Seed of initialisation, batches and noise.")] = 0,
    resume: Annotated[
        bool, typer.Option(help="Continue the run in OUT exactly where it stopped (at step 0 if before a checkpoint).")
    ] = False,
) -> None:
    """Train a task's language-conditioned diffusion policy p(motion | observation, feedback) on its
    nominal demos (no feedback) and the adapted demos of its training variations, each paired with the
    variation's demonstration phrasings (MiniLM sentence embeddings); the held-out variations stay out.
    Shares the prior's normaliser and noise schedule, like the task policy."""
    from bisail.core.errors import CheckpointError
    from bisail.diffusion.configuration_lang_policy import LangPolicyConfig
    from bisail.diffusion.train import Conditioning, DenoiserTrainer, TrainConfig
    from bisail.eval.e2e_lang import LANG_POLICIES, lang_conditions
    from bisail.tasks import get_task
    from bisail.tasks.demos import split_rows
    from bisail.tasks.lang_demos import generate_lang_demos, language_split, load_lang_demos, save_lang_demos

    t = get_task(task)
    out = check_output(out or LANG_POLICIES / task, "--out", "folder")
    demos = demos or Path("data/lang-demos") / f"{task}.zarr"
    if not demos.exists():  # made here
        check_output(demos, "--demos", "folder")
    base = policy_prior(prior, t, out, resume)
    if not demos.exists():
        split = language_split(t)
        console.print(f"{task}: training variations {', '.join(split.train)}; held out {', '.join(split.heldout)}")
        with progress_bar() as bar:
            job = bar.add_task(f"scripting {task} demos", total=seeds * (1 + len(split.train)))
            made = generate_lang_demos(t, seeds, per_seed, split=split,
                                       on_progress=lambda k, n: bar.update(job, completed=k, total=n))  # fmt: skip
        save_lang_demos(made, demos, t.observation_names())
        console.print(f"wrote {demos}: {len(made.motion)} (demo, phrasing) rows from {made.attempts} scripted demos")
    data = load_lang_demos(demos)
    if data.task != task:
        raise CheckpointError(f"{demos}: demos of {data.task!r}, not {task!r}")
    train_rows, val_rows = split_rows(data.seeds)
    net = LangPolicyConfig(obs_dim=data.obs.shape[1], width=width, layers=layers)
    cond = lang_conditions(data)
    trainer = DenoiserTrainer(
        data.motion[train_rows], data.motion[val_rows], t.embodiment, out, net,
        TrainConfig.for_policy(steps, batch, lr, seed), schedule=base.schedule, normalizer=base.normalizer,
        conditioning=Conditioning(cond[train_rows], cond[val_rows], task), meta={"split": data.split.to_dict()},
    )  # fmt: skip
    step, val = fit_policy(trainer, steps, resume,
                           f"training the {task} language policy on {len(train_rows)} rows ({len(val_rows)} "
                           f"validate); held out: {', '.join(data.split.heldout)}")  # fmt: skip
    console.print(f"step {step}: {task} language policy in {out} (validation diffusion loss {val:.4f})")
