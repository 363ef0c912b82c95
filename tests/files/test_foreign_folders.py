"""Nothing of the user's is lost: every command that writes a folder refuses one of the user's
(non-empty, not marked as matsmi's) before any work and leaves every byte in it as it was; a
folder matsmi wrote is replaced whole; a usage error is one ``error:`` line.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from cli_helpers import run

from matsmi.files import MARKER

TINY = ("--scenario", "tiny")


def users_folder(root: Path) -> Path:
    """A folder of the user's holding files with the names matsmi's outputs use."""
    folder = root / "mine"
    (folder / "tb").mkdir(parents=True)
    for name in (
        "table.md",
        "results.json",
        "summary.json",
        "index.html",
        "episode0.png",
        "fig3_learning_curves.png",
        "tb/events.out",
        "notes.txt",
    ):
        (folder / name).write_text(f"the user's {name}\n")
    return folder


def snapshot(folder: Path) -> dict[str, bytes | None]:
    return {
        str(p.relative_to(folder)): (p.read_bytes() if p.is_file() else None)
        for p in sorted(folder.rglob("*"))
    }


def a_tiny_evaluation(out: Path) -> Path:
    run("evaluate", "--policy", "spiral", *TINY, "--episodes", "4", "--out", str(out))
    return out


COMMANDS = {
    "evaluate": lambda d: ["evaluate", "--policy", "spiral", *TINY, "--episodes", "2", "--out", d],
    "simulate": lambda d: ["simulate", *TINY, "--episodes", "2", "--out", d],
    "report": lambda d: ["report", "REPORTED", "--out", d],
    "plot": lambda d: ["plot", "RUN", "--out", d],
}


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_a_users_folder_is_refused_and_left_as_it_was(tmp_path, command):
    folder = users_folder(tmp_path)
    before = snapshot(folder)
    args = [str(a) for a in COMMANDS[command](str(folder))]
    args = [str(tmp_path / "eval") if a == "REPORTED" else a for a in args]
    args = [str(tmp_path) if a == "RUN" else a for a in args]
    if command == "report":
        a_tiny_evaluation(tmp_path / "eval")
    done = run(*args, check=False)
    assert done.returncode == 2
    assert (
        done.stderr.strip()
        .splitlines()[-1]
        .startswith(
            f"error: --out {str(folder)!r} holds files matsmi did not write (episode0.png, "
            "fig3_learning_curves.png, index.html, notes.txt, ...); matsmi writes only into a new "
            "or empty folder or one it wrote: choose another --out"
        )
    )
    assert snapshot(folder) == before


def test_an_evaluation_replaces_its_own_folder_whole(tmp_path):
    out = a_tiny_evaluation(tmp_path / "eval")
    marker = json.loads((out / MARKER).read_text())
    assert marker["kind"] == "evaluate"
    assert sorted(marker["files"]) == sorted(
        [
            "table.md",
            "detection_curves.png",
            "detection_curves.json",
            "episodes.csv",
            "results.json",
        ]
    )
    run("evaluate", "--policy", "random", *TINY, "--episodes", "3", "--out", str(out))
    assert json.loads((out / "results.json").read_text())["results"][0]["policy"] == "random"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["eval"]  # nothing left beside it
    (out / "notes.txt").write_text("mine")
    done = run(
        "evaluate", "--policy", "spiral", *TINY, "--episodes", "2", "--out", str(out), check=False
    )
    assert done.returncode == 2
    assert "holds files matsmi did not write (notes.txt) beside its evaluate output" in done.stderr


def test_an_output_of_another_kind_is_refused(tmp_path):
    out = a_tiny_evaluation(tmp_path / "eval")
    done = run("simulate", *TINY, "--episodes", "2", "--out", str(out), check=False)
    assert done.returncode == 2
    assert f"--out {str(out)!r} holds a matsmi evaluate output, not a simulate one" in done.stderr


def test_json_inside_out_is_refused(tmp_path):
    done = run(
        "evaluate",
        "--policy",
        "spiral",
        *TINY,
        "--episodes",
        "2",
        "--out",
        str(tmp_path / "D"),
        "--json",
        str(tmp_path / "D" / "results.json"),
        check=False,
    )
    assert done.returncode == 2
    assert (
        f"error: --json {str(tmp_path / 'D' / 'results.json')!r} lies inside --out "
        f"{str(tmp_path / 'D')!r}, which matsmi writes whole: give --json a path outside it"
    ) in done.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("signum", "status", "line"),
    [(signal.SIGTERM, 143, "error: terminated"), (signal.SIGINT, 130, "error: interrupted")],
)
def test_an_interrupted_evaluation_leaves_the_old_result_whole(tmp_path, signum, status, line):
    """SIGTERM or Ctrl-C while the new result is being computed: the old folder is byte for
    byte as it was, nothing is left beside it, and the command says so in one line."""
    out = a_tiny_evaluation(tmp_path / "eval")
    before = snapshot(out)
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "matsmi",
            "evaluate",
            "--policy",
            "spiral",
            *TINY,
            "--episodes",
            "200000",
            "--out",
            str(out),
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        # A shell's background job ignores SIGINT and its children inherit that (Python then
        # installs no Ctrl-C handler): the command gets the disposition a terminal gives it.
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    # Signalled once the progress bar has counted an episode: inside the episode loop, not in
    # the bar's first print (tqdm's constructor, before the with block that closes it: the
    # error line was then glued to the bar) or the work around it (signalled there, the run
    # twice finished with status 0: the Ctrl-C was lost, most likely to an ignored SIGINT).
    seen = bytearray()
    counted = re.compile(rb"episodes:\s+\d+%\|[^|]*\|\s*[1-9]")
    while not counted.search(seen) and (chunk := proc.stderr.read1(256)):
        seen.extend(chunk)
    assert proc.poll() is None, "the evaluation ended before the signal: " + seen.decode()[-300:]
    proc.send_signal(signum)
    seen.extend(proc.stderr.read())
    proc.wait(timeout=60)
    stderr = seen.decode()
    assert proc.returncode == status, stderr
    assert stderr.strip().splitlines()[-1].startswith(line)
    assert snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["eval"]


def test_usage_errors_are_one_error_line():
    for args, message in (
        (["evaluate", "--bogus"], "error: No such option: --bogus"),
        (
            ["evaluate", "--policy", "spiral", "--episodes", "x"],
            "error: Invalid value for '--episodes'",
        ),
        (["evaluate"], "error: Missing option '--policy'."),
    ):
        done = run(*args, check=False, fresh=True)
        assert done.returncode == 2
        lines = done.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(message), done.stderr
        assert lines[0].endswith("(see 'matsmi evaluate --help')")


def test_a_library_output_that_cannot_be_written_is_refused_before_reading(tmp_path):
    source = Path(__file__).parents[1] / "data" / "barents_drifters_2022.nc"
    (tmp_path / "a-file").write_text("x")
    for output, message in (
        (tmp_path / "a-file" / "lib.npz", "is a file, not a directory"),
        (Path("/proc/lib.npz"), "error: library output '/proc/lib.npz' cannot be written"),
    ):
        done = run("data", "build-library", str(source), "-o", str(output), check=False)
        assert done.returncode == 2 and message in done.stderr
    assert os.listdir(tmp_path) == ["a-file"]


def test_plan_never_replaces_a_file_that_is_not_a_plan(tmp_path):
    mine = tmp_path / "plan.json"
    mine.write_text('{"my": "notes"}')
    done = run("plan", *TINY, "--samples", "50", "--out", str(mine), check=False)
    assert done.returncode == 2
    assert done.stderr.strip() == (
        f"error: --out {str(mine)!r} exists and is not a matsmi search plan: matsmi replaces "
        "only files it wrote; choose another --out or remove it"
    )
    assert mine.read_text() == '{"my": "notes"}'
