"""Running the ``bisail`` command in a subprocess, as a user would, and checking its errors."""

import os
import subprocess
import sys


def run_cli(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    return subprocess.run(
        [sys.executable, "-m", "bisail.cli", *args], capture_output=True, text=True, env=env, timeout=timeout
    )


def assert_one_line_error(proc: subprocess.CompletedProcess, *needles: str) -> None:
    """Exit code 2, one line on stderr naming the input, no traceback."""
    assert proc.returncode == 2, proc.stderr
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]


def run_main(capsys, *args: str) -> subprocess.CompletedProcess:
    """``bisail ARGS`` in this process (``bisail.cli.main``, the entry point the command runs), its exit
    code and output captured as ``run_cli``'s: for commands whose subject is not the interpreter's start
    (a test saves the 3-5 s of importing torch and the sentence encoder again)."""
    from bisail.cli import main

    capsys.readouterr()
    try:
        main(list(args))
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 1
    out = capsys.readouterr()
    return subprocess.CompletedProcess(["bisail", *args], code, out.out, out.err)
