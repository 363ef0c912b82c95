"""Running the ``matsmi`` command line in a fresh process, as a user would."""

from __future__ import annotations

import subprocess
import sys


def run(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    """``python -m matsmi ARGS``; with ``check``, fail the test on a non-zero exit."""
    proc = subprocess.run(
        [sys.executable, "-m", "matsmi", *args], capture_output=True, text=True, timeout=900
    )
    if check:
        assert proc.returncode == 0, proc.stderr
    return proc
