"""``bisail train lang-policy``: the end-to-end language-conditioned baseline of Table IV."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from bisail.cli.common import MAX_SEED, console, finite, progress_bar, train_app
from bisail.cli.tasks import TaskArg
from bisail.core.files import check_output


@train_app.command("lang-policy")
def train_lang_policy_cmd(
    task: TaskArg,
    prior: Annotated[Path, typer.Option(help="The motion prior whose normaliser and schedule to share.")] = Path(
        "models/aloha-prior"
    ),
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
    from bisail.diffusion import MotionPrior
    from bisail.diffusion.configuration_lang_policy import LangPolicyConfig
    from bisail.diffusion.train import PriorTrainer, TrainConfig
    from bisail.eval.e2e_lang import LANG_POLICIES, lang_conditions
    from bisail.tasks import get_task
    from bisail.tasks.lang_demos import generate_lang_demos, language_split, load_lang_demos, save_lang_demos

    t = get_task(task)
    out = check_output(out or LANG_POLICIES / task, "--out", "folder")
    demos = demos or Path("data/lang-demos") / f"{task}.zarr"
    if not demos.exists():  # made here
        check_output(demos, "--demos", "folder")
    if out.exists() and not resume and any(out.iterdir()):
        raise CheckpointError(f"{out}: already holds a run; pass --resume to continue it, or choose another --out")
    base = MotionPrior.load(prior)
    if base.embodiment != t.embodiment:
        raise CheckpointError(f"{prior}: a prior for {base.embodiment!r}, the task runs on {t.embodiment!r}")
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
    cut = np.quantile(data.seeds, 0.9)  # the last tenth of the scenes validates
    train_rows, val_rows = np.flatnonzero(data.seeds <= cut), np.flatnonzero(data.seeds > cut)
    val_rows = val_rows if len(val_rows) else train_rows[:64]
    cfg = TrainConfig(steps=steps, batch=batch, lr=lr, warmup=max(1, min(500, steps // 10)),
                      lambda_diversity=0.0, lambda_smooth=0.0, val_every=max(1, steps // 10),
                      checkpoint_every=max(1, steps // 4), seed=seed)  # fmt: skip
    net = LangPolicyConfig(obs_dim=data.obs.shape[1], width=width, layers=layers)
    cond = lang_conditions(data)
    trainer = PriorTrainer(
        data.motion[train_rows], data.motion[val_rows], t.embodiment, out, net, cfg, base.schedule,
        base.normalizer, (cond[train_rows], cond[val_rows]), task, {"split": data.split.to_dict()},
    )  # fmt: skip
    if resume and not trainer.load_state(missing_ok=True):
        console.print(f"{out}: no checkpoint saved yet (stopped before the first), starting at step 0")
    console.print(f"training the {task} language policy on {len(train_rows)} rows ({len(val_rows)} validate); "
                  f"held out: {', '.join(data.split.heldout)}")  # fmt: skip
    with progress_bar(fields="loss {task.fields[loss]:.4f}") as bar:
        job = bar.add_task("train", total=steps, completed=trainer.step, loss=float("nan"))
        result = trainer.fit(on_step=lambda step, info: bar.update(job, completed=step, loss=info["loss"]))
    trainer.save()
    val = trainer.history[-1]["val"] if trainer.history else float("nan")
    console.print(f"step {result['step']}: {task} language policy in {out} (validation diffusion loss {val:.4f})")
