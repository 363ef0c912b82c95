"""Running the ``matsmi`` command line as a user would: in-process by default (typer's
``CliRunner``, with the same turning of bad input into one ``error:`` line as ``main()``), or in
a fresh process (``fresh=True``) where a test needs a process of its own (signals, imports)."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import dataclass

from typer.testing import CliRunner

from matsmi.cli import app, error_line
from matsmi.errors import ConfigError, DataError


@dataclass
class Completed:
    """What a finished ``matsmi`` command left: like ``subprocess.CompletedProcess``."""

    returncode: int
    stdout: str
    stderr: str


def run(*args: str, check: bool = True, fresh: bool = False) -> Completed:
    """``matsmi ARGS``; with ``check``, fail the test on a non-zero exit."""
    if fresh:
        proc = subprocess.run(
            [sys.executable, "-m", "matsmi", *args], capture_output=True, text=True, timeout=900
        )
        done = Completed(proc.returncode, proc.stdout, proc.stderr)
    else:
        result = CliRunner().invoke(app, list(args))
        stderr = result.stderr
        code = result.exit_code
        if isinstance(result.exception, ConfigError | DataError):
            stderr += error_line(result.exception) + "\n"
            code = 2
        elif result.exception is not None and not isinstance(result.exception, SystemExit):
            raise result.exception
        done = Completed(code, result.stdout, stderr)
    if check:
        assert done.returncode == 0, done.stderr
    return done
