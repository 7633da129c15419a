"""``bisail app``: the interactive web app (``bisail.app``) — talk to the robot in a browser."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated

import typer

from bisail.cli.common import MAX_SEED, RobotOpt, app, check_robot, console
from bisail.cli.modulate import SetOpt, _changes
from bisail.cli.reasoning import BackendOpt, BaseUrlOpt, ModelOpt, make_backend
from bisail.core.models import POLICIES


@app.command("app")
def app_cmd(
    task: Annotated[str, typer.Option(help="The task a new tab opens on (bisail task list).")] = "bowl_shelve",
    variation: Annotated[str | None, typer.Option(help="Its variation (default: the nominal scene).")] = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Scene seed (object poses) and sampler seed.")] = 0,
    backend: BackendOpt = "offline",
    model: ModelOpt = None,
    base_url: BaseUrlOpt = None,
    robot: RobotOpt = "aloha",
    host: Annotated[str, typer.Option(help="Address to listen on (0.0.0.0: every interface).")] = "127.0.0.1",
    port: Annotated[int, typer.Option(min=1, max=65535, help="Port (the next free one if taken).")] = 8080,
    prior: Annotated[
        Path | None,
        typer.Option(help="ROBOT's motion prior (default: models/ROBOT-prior; a robot a tab picks: its own)."),
    ] = None,
    policies: Annotated[
        Path, typer.Option(help="Folder of task policies (<folder>/<task>; another robot's <folder>/<robot>/<task>).")
    ] = POLICIES,
    overrides: SetOpt = None,
) -> None:
    """Start the web app and print its URL: the scene in 3D (task, variation, seed and robot pickers), a
    feedback box, each round's reasoning, candidates, safety verdict and outcome, playback before and
    after, Accept / Undo / Try again, and downloads. Every browser tab is its own session. Ctrl-C stops it."""
    from bisail.app import AppSettings, serve

    settings = AppSettings(task=task, variation=variation, seed=seed, robot=check_robot(robot), host=host, port=port,
                           prior=prior, policies=policies, changes=_changes(overrides or []))  # fmt: skip
    running = serve(settings, make_backend(backend, model, base_url))
    console.print(f"bisail app: open {running.url} (Ctrl-C stops it)")
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        console.print("bisail app: stopped")
    finally:
        running.stop()
