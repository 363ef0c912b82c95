"""Running the ``matsmi`` command line as a user would: in-process by default (typer's
``CliRunner``, with the same turning of bad input into one ``error:`` line as ``main()``), or in
a fresh process (``fresh=True``) where a test needs a process of its own (signals, imports)."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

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


def _metrics_rows(path: Path) -> list[dict]:
    if not path.exists():
        return []
    with path.open() as fh:
        return list(csv.DictReader(fh))


def kill_and_resume(cmd: list[str], run_dir: Path, episodes: int, rows_before_kill: int) -> None:
    """Start a training command (``python -m matsmi train ...``) in a process of its own,
    SIGKILL it once it has a checkpoint and ``rows_before_kill`` episodes in metrics.csv, then
    rerun it with ``--resume`` to the end, in this process (the kill needs a process; the
    resume is the same code either way)."""
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline:  # wait for a checkpoint and some episodes past it
        rows = _metrics_rows(run_dir / "metrics.csv")
        if (run_dir / "checkpoint.pt").exists() and len(rows) >= rows_before_kill:
            break
        time.sleep(0.02)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    killed_at = len(_metrics_rows(run_dir / "metrics.csv"))
    assert killed_at < episodes, "the run finished before it could be killed"
    assert cmd[1:3] == ["-m", "matsmi"], cmd
    run(*cmd[3:], "--resume")
