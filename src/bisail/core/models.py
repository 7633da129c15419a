"""Where the shipped models live, relative to the working directory (as every ``--prior`` /
``--policy`` default is): one convention for the CLI, the benchmarks and the app.

- a robot's motion prior: ``models/<robot>-prior`` (its motion encoder ``models/<robot>-motion-encoder``);
- a task's policy: ``models/policies/<task>`` on ALOHA, ``models/policies/<robot>/<task>`` on another
  robot (a broad expert, where there is one, in ``broad/`` below it).
"""

from __future__ import annotations

from pathlib import Path

MODELS = Path("models")
POLICIES = MODELS / "policies"
ROBOTS = ("aloha", "dual_panda")  # the embodiments the kitchen tasks have layouts (and shipped models) for


def prior_folder(robot: str = "aloha", root: Path = MODELS) -> Path:
    """The folder of ``robot``'s motion prior under ``root``."""
    return root / f"{robot}-prior"


def encoder_folder(robot: str = "aloha", root: Path = MODELS) -> Path:
    """The folder of ``robot``'s motion encoder (Table II's FID features) under ``root``."""
    return root / f"{robot}-motion-encoder"


def policy_folder(task: str, robot: str = "aloha", root: Path = POLICIES) -> Path:
    """The folder of ``task``'s policy on ``robot`` under ``root`` (ALOHA's directly in it)."""
    return root / task if robot == "aloha" else root / robot / task
