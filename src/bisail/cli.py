"""The ``bisail`` command. Thin: it parses arguments and calls a stage."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from bisail.core.errors import BisailError

app = typer.Typer(
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
    help="Correct a dual-arm robot's learned skill by talking to it.",
)
robot_app = typer.Typer(no_args_is_help=True, help="Inspect and render dual-arm embodiments.")
app.add_typer(robot_app, name="robot")
console = Console()

RobotArg = Annotated[str, typer.Argument(help="A built-in embodiment (aloha, dual_panda) or a robot YAML/JSON file.")]


def _write_json(path: Path, data: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2))
    tmp.replace(path)


@robot_app.command("info")
def robot_info(
    robot: RobotArg,
    samples: Annotated[int, typer.Option(help="Random configurations for the workspace estimate.")] = 5000,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the figures as JSON.")] = None,
) -> None:
    """DoF, joint limits, end-effector frames, base poses and an estimated workspace."""
    from bisail.embodiment import DualArm
    from bisail.embodiment.describe import describe

    info = describe(DualArm.load(robot), samples=samples)
    console.print(f"[bold]{info['name']}[/bold]  ({info['source']})")
    title = f"{info['name']}: {info['total_dof']} arm joints, bases {info['bases_distance_m']:.3f} m apart"
    summary = Table(title=title)
    summary.add_column("")
    for arm in info["arms"]:
        summary.add_column(arm["side"])
    rows = [
        ("DoF", lambda a: str(a["dof"])),
        ("base xyz (m)", lambda a: _vec(a["base_pos"])),
        ("base rpy (deg)", lambda a: _vec(a["base_rpy_deg"], 1)),
        ("end effector", lambda a: a["ee_frame"]),
        ("gripper", lambda a: a["gripper"]),
        ("home EE xyz (m)", lambda a: _vec(a["home_ee_pos"])),
        ("manipulability at home", lambda a: f"{a['home_manipulability']:.4f}"),
        (f"workspace min (m, {info['workspace_samples']} samples)", lambda a: _vec(a["workspace_min"], 2)),
        ("workspace max (m)", lambda a: _vec(a["workspace_max"], 2)),
    ]
    for label, cell in rows:
        summary.add_row(label, *(cell(arm) for arm in info["arms"]))
    console.print(summary)
    joints = Table(title="joints")
    for col in ("arm", "joint", "lower (rad)", "upper (rad)", "home (rad)"):
        joints.add_column(col)
    for arm in info["arms"]:
        for j in arm["joints"]:
            joints.add_row(arm["side"], j["name"], f"{j['lower']:+.3f}", f"{j['upper']:+.3f}", f"{j['home']:+.3f}")
    console.print(joints)
    console.print("collision pairs excluded by default: " + ", ".join("–".join(p) for p in info["excluded_pairs"]))
    if json_path is not None:
        _write_json(json_path, info)
        console.print(f"wrote {json_path}")


@robot_app.command("render")
def robot_render(
    robot: RobotArg,
    out: Annotated[Path, typer.Option("--out", help="PNG file to write.")] = Path("robot.png"),
    width: Annotated[int, typer.Option(min=16, max=4096)] = 960,
    height: Annotated[int, typer.Option(min=16, max=4096)] = 720,
    azimuth: Annotated[float, typer.Option(help="Camera azimuth (deg).")] = 200.0,
    elevation: Annotated[float, typer.Option(help="Camera elevation (deg).")] = -28.0,
) -> None:
    """Render the robot at its home pose to a PNG (offscreen)."""
    from bisail.embodiment import DualArm
    from bisail.embodiment.render import render, save_png

    image = render(DualArm.load(robot), width=width, height=height, azimuth=azimuth, elevation=elevation)
    console.print(f"wrote {save_png(image, out)} ({width}x{height})")


def _vec(values: list[float], digits: int = 3) -> str:
    return "(" + ", ".join(f"{v:+.{digits}f}" for v in np.asarray(values).ravel()) + ")"


def main() -> None:
    try:
        app()
    except BisailError as exc:
        print(f"bisail: error: {exc}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
