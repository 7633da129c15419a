"""The ``bisail`` command's shared pieces: the typer apps, the console, JSON output."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console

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
train_app = typer.Typer(no_args_is_help=True, help="Train models (HF Accelerate: CPU, one GPU or several).")
task_app = typer.Typer(no_args_is_help=True, help="The simulated kitchen tasks: scenes, demos, evaluation.")
app.add_typer(robot_app, name="robot")
app.add_typer(datagen_app, name="datagen")
app.add_typer(bench_app, name="bench")
app.add_typer(train_app, name="train")
app.add_typer(prior_app, name="prior")
app.add_typer(task_app, name="task")
console = Console()
RobotArg = Annotated[str, typer.Argument(help="A built-in embodiment (aloha, dual_panda) or a robot YAML/JSON file.")]


def write_json(path: Path, data: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2))
    tmp.replace(path)


JsonOpt = Annotated[Path | None, typer.Option("--json", help="Also write the figures as JSON.")]


def fmt_vec(values: list[float], digits: int = 3) -> str:
    return "(" + ", ".join(f"{v:+.{digits}f}" for v in np.asarray(values).ravel()) + ")"
