"""The ``bisail`` command's shared pieces: the typer apps, the console, JSON output."""

from __future__ import annotations

import math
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


# Seeds go to numpy (any size) and torch (64 bits); a seed plus a round number must stay in range.
MAX_SEED = 2**63 - 1


def finite(value: float | None) -> float | None:
    """Option callback: the option parser takes 'nan' and 'inf' as floats; no option wants them."""
    if value is not None and not math.isfinite(value):
        raise typer.BadParameter(f"{value}: expected a finite number")
    return value


def write_json(path: Path, data: dict) -> None:
    """Strict JSON (no bare NaN), written atomically; ``check_output`` was called before the work."""
    from bisail.core.files import write_json as write

    write(path, data)


JsonOpt = Annotated[Path | None, typer.Option("--json", help="Also write the figures as JSON.")]


def fmt_vec(values: list[float], digits: int = 3) -> str:
    return "(" + ", ".join(f"{v:+.{digits}f}" for v in np.asarray(values).ravel()) + ")"
