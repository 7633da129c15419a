"""The ``bisail`` command's shared pieces: the typer apps, the console, the progress bar, JSON output."""

from __future__ import annotations

import math
from pathlib import Path
from types import TracebackType
from typing import Annotated, Any

import numpy as np
import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TaskID, TextColumn, TimeRemainingColumn

from bisail.core.models import ROBOTS, encoder_folder, prior_folder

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
# soft_wrap: a line longer than the terminal is left to the terminal to fold, so a path printed by
# "wrote PATH" stays one string a person (or a script) can copy; tables are still laid out to the width
console = Console(soft_wrap=True)
RobotArg = Annotated[str, typer.Argument(help="A built-in embodiment (aloha, dual_panda) or a robot YAML/JSON file.")]


# Where the shipped models live (bisail.core.models: relative to the working directory, as every --prior /
# --policy default is).
PRIOR = prior_folder("aloha")
ENCODER = encoder_folder("aloha")
RobotOpt = Annotated[str, typer.Option(help="The embodiment the task runs on (aloha, dual_panda).")]


def demos_path(task: str, robot: str = "aloha") -> Path:
    """Where ``train policy`` keeps ``task``'s scripted demos on ``robot`` (made there when missing)."""
    return Path("data/demos") / f"{task}.zarr" if robot == "aloha" else Path("data/demos") / robot / f"{task}.zarr"


def check_robot(robot: str) -> str:
    """``robot`` if kitchen tasks run on it, else a one-line error."""
    from bisail.core.errors import ConfigError

    if robot not in ROBOTS:
        raise ConfigError(f"--robot {robot!r}: expected one of {', '.join(ROBOTS)}")
    return robot


# Seeds go to numpy (any size) and torch (64 bits); a seed plus a round number must stay in range.
MAX_SEED = 2**63 - 1


def finite(value: float | None) -> float | None:
    """Option callback: the option parser takes 'nan' and 'inf' as floats; no option wants them."""
    if value is not None and not math.isfinite(value):
        raise typer.BadParameter(f"{value}: expected a finite number")
    return value


def share_option(help: str) -> Any:
    """A ``typer.Option`` for a share: a finite number in [0, 1]."""
    return typer.Option(min=0, max=1, callback=finite, help=help)


class WorkProgress(Progress):
    """A rich progress bar that appears when the work first reports progress and, if the work fails,
    leaves nothing behind: no bar and no blank line (rich prints one on stopping when the output is
    not a terminal), so the one-line ``bisail: error: ...`` is all a failed command prints."""

    def __enter__(self) -> WorkProgress:
        return self  # started by the first update, not before the work can fail on its input

    def update(self, task_id: TaskID, **kwargs: Any) -> None:
        self.start()  # a no-op once started
        super().update(task_id, **kwargs)

    def advance(self, task_id: TaskID, advance: float = 1) -> None:
        self.start()
        super().advance(task_id, advance)

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        if not self.live.is_started:
            return
        if exc_type is None:
            self.stop()
        else:
            self.live.transient = True  # erased on a terminal, never printed to a file
            self.live.stop()


def progress_bar(label: str = "{task.description}", fields: str | None = None, transient: bool = False) -> WorkProgress:
    """The bar every long command shows: ``label``, the bar, done/total, ``fields`` (a rich format
    of the task's fields, e.g. ``"loss {task.fields[loss]:.4f}"``) and the time left."""
    columns = [TextColumn(f"[bold]{label}"), BarColumn(), MofNCompleteColumn()]
    if fields is not None:
        columns.append(TextColumn(fields))
    return WorkProgress(*columns, TimeRemainingColumn(), console=console, transient=transient)


def write_json(path: Path, data: dict) -> None:
    """Strict JSON (no bare NaN), written atomically; ``check_output`` was called before the work."""
    from bisail.core.files import write_json as write

    write(path, data)


JsonOpt = Annotated[Path | None, typer.Option("--json", help="Also write the figures as JSON.")]


def fmt_vec(values: list[float], digits: int = 3) -> str:
    return "(" + ", ".join(f"{v:+.{digits}f}" for v in np.asarray(values).ravel()) + ")"
