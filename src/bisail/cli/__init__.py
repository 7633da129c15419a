"""The ``bisail`` command. Thin: it parses arguments and calls a stage (one module per stage)."""

from __future__ import annotations

import sys
from collections.abc import Sequence

import typer

from bisail.cli import (  # noqa: F401  (register their commands)
    e2e,
    lang,
    modulate,
    prior,
    reasoning,
    robot,
    safety,
    tasks,
    webapp,
)
from bisail.cli.common import app
from bisail.core.errors import BisailError

# The option parser's exceptions, from the click that typer runs on (typer >= 0.20 vendors its own).
_click = sys.modules[typer.BadParameter.__module__]


def main(argv: Sequence[str] | None = None) -> None:
    """Run the command line ``argv`` (default ``sys.argv[1:]``); every error a user can act on,
    the option parser's included, is one line ``bisail: error: ...`` and exit code 2."""
    try:
        code = app(args=argv, prog_name="bisail", standalone_mode=False)
    except _click.NoArgsIsHelpError as exc:
        text = exc.ctx.get_help()  # typer prints its rich help itself and returns ""
        if text:
            typer.echo(text)
        sys.exit(2)
    except _click.UsageError as exc:
        where = exc.ctx.command_path.removeprefix("bisail").strip() if exc.ctx is not None else ""
        _fail(f"{where}: {exc.format_message()}" if where else exc.format_message())
    except _click.ClickException as exc:
        _fail(exc.format_message())
    except typer.Abort:
        print("bisail: aborted", file=sys.stderr)
        sys.exit(130)
    except BisailError as exc:
        _fail(str(exc))
    sys.exit(code if isinstance(code, int) else 0)


def _fail(message: str) -> None:
    print("bisail: error: " + " ".join(message.split()), file=sys.stderr)
    sys.exit(2)
