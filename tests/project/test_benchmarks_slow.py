"""Every script in benchmarks/, and ``matsmi bench``, runs to its table on small settings (slow:
./scripts/test-slow).

The scripts are what docs/benchmarks.md is measured with; nothing else runs them, so a change
elsewhere could break one unseen (``bench_planners.py`` once stopped at a planner that refuses
a fixed-speed scenario). The numbers themselves are not checked: timings are never asserted.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).parents[2] / "benchmarks"

RUNS = {
    "bench_planners.py": (
        ["--scenario", "tiny", "--episodes", "8"],
        ["| random |", "| spiral |", "| sweep |", "| bayes |", "| optimized |"],
    ),
    "bench_plan.py": (
        ["--scenario", "tiny"],
        ["| planning one scenario, defaults, wall-clock |", "| plan / spiral, per step |"],
    ),
    "bench_torchrl.py": (
        ["--num-envs", "16", "--steps", "20", "--repeats", "1"],
        ["| coords |", "| matsmi obs, 20x20 map |"],
    ),
    "bench_learner.py": (
        ["--batch", "64", "--updates", "3", "--threads", "1"],
        ["| stacked agents (matsmi) |"],
    ),
    "bench_ppo.py": (["--rollouts", "1", "--repeats", "1"], ["| MAPPO |", "| MADDPG loop"]),
    "bench_ppo.py --ceiling": (["--ceiling", "--rollouts", "1"], ["| MAPPO |", "| MAPPO, the"]),
}
COMMANDS = {  # how each run in RUNS is started, by its name before " --"
    name.split()[0]: [sys.executable, str(BENCHMARKS / name.split()[0])] for name in RUNS
}
COMMANDS["matsmi bench"] = [sys.executable, "-m", "matsmi", "bench"]
RUNS["matsmi bench"] = (["--quick"], ["batched world, coords, 1024 envs"])


@pytest.mark.slow
@pytest.mark.parametrize("script", sorted(RUNS))
def test_the_benchmark_script_writes_its_table(script, tmp_path):
    args, rows = RUNS[script]
    markdown = tmp_path / "benchmarks.md"
    proc = subprocess.run(
        [*COMMANDS[script.split(" --")[0]], *args, "--markdown", str(markdown)],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    text = markdown.read_text()
    assert text.startswith("\n### ") and "Command: `" in text
    for row in rows:
        assert row in text, (row, text)


@pytest.mark.slow
def test_the_exploration_benchmark_runs():
    proc = subprocess.run(
        [sys.executable, str(BENCHMARKS / "bench_exploration.py"), "--num-envs", "16"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.strip()


@pytest.mark.slow
def test_the_measured_currents_benchmark_runs():
    proc = subprocess.run(
        [
            sys.executable,
            str(BENCHMARKS / "bench_currents.py"),
            *("--episodes", "8", "--num-envs", "4", "--steps", "5"),
        ],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=BENCHMARKS.parent,  # the preset's field path is relative to the repository root
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "filter predict + update" in proc.stdout


@pytest.mark.slow
def test_the_case_mode_of_the_measured_currents_benchmark_runs():
    """The case's drift by OpenDrift and its plan, then the timings."""
    args = ("--case", "piw-new-jersey", "--case-episodes", "4", "--case-envs", "2")
    proc = subprocess.run(
        [sys.executable, str(BENCHMARKS / "bench_currents.py"), *args],
        capture_output=True, text=True, timeout=900, cwd=BENCHMARKS.parent,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "leads run 64 ahead" in proc.stdout and "built in" in proc.stdout
