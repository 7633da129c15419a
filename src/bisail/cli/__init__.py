"""The ``bisail`` command. Thin: it parses arguments and calls a stage (one module per stage)."""

from __future__ import annotations

import sys

from bisail.cli import modulate, prior, reasoning, robot, tasks  # noqa: F401  (register their commands)
from bisail.cli.common import app
from bisail.core.errors import BisailError


def main() -> None:
    try:
        app()
    except BisailError as exc:
        print(f"bisail: error: {exc}", file=sys.stderr)
        sys.exit(2)
