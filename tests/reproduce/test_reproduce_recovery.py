"""``matsmi reproduce`` when things go wrong: a kill mid-training (slow), trials that fail, Ray
asked for where it is not installed; and a MAPPO grid with a warm start end to end."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time

import pytest
from cli_helpers import run
from grid_helpers import grid_file, result_times

from matsmi.reproduce.grid import load_grid
from matsmi.reproduce.runner import run_grid


@pytest.mark.slow
def test_rerun_after_a_kill_mid_training_finishes_without_repeating(tmp_path):
    """SIGKILL of the whole grid mid-training, then a rerun: the finished trial is kept, the
    killed one resumes with nothing lost or counted twice (slow, about 40 s: its parts run in
    the default suite, a stopped grid resumed in test_reproduce_processes.py's SIGTERM test,
    a SIGKILLed training resumed exactly in tests/rl/test_rl.py, finished trials kept in
    test_reproduce.py and test_reproduce_processes.py)."""
    grid_path = grid_file(
        tmp_path,
        algos=["maddpg"],
        target_speeds=[1.0],
        seeds=[0, 1],
        planners=["spiral"],
        train_episodes=100,
    )
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "matsmi", "reproduce", "--preset", str(grid_path)]
    cmd += ["--out", str(out), "--workers", "1"]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    first, second = out / "trials" / "maddpg-1mps-seed0", out / "trials" / "maddpg-1mps-seed1"
    deadline = time.monotonic() + 300
    while not ((first / "result.json").is_file() and (second / "run" / "checkpoint.pt").is_file()):
        assert proc.poll() is None and time.monotonic() < deadline, "the grid ended before the kill"
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (second / "result.json").is_file()
    killed_at = sum(1 for _ in (second / "run" / "metrics.csv").open()) - 1
    assert 0 < killed_at < 100
    before = result_times(out)
    rerun = run_grid(load_grid(grid_path), out, workers=1)  # in-process: no figures to draw
    assert (rerun.done, rerun.skipped, len(rerun.finished), rerun.failed) == (3, 1, 2, {})
    after = result_times(out)
    assert after["maddpg-1mps-seed0"] == before["maddpg-1mps-seed0"]
    episodes = [int(r["episode"]) for r in csv.DictReader((second / "run" / "metrics.csv").open())]
    assert episodes == list(range(1, 101))  # nothing lost, nothing counted twice


def test_a_failing_trial_is_reported_and_the_others_finish(tmp_path, no_figures):
    grid_path = grid_file(
        tmp_path,
        algos=["maddpg"],
        target_speeds=[1.0, -1.0],
        seeds=[0],
        planners=["spiral"],
        train_episodes=20,
    )
    out = str(tmp_path / "o")
    proc = run("reproduce", "--preset", str(grid_path), "--out", out, "--workers", "1", check=False)
    assert proc.returncode == 1
    assert (
        "trial maddpg--1mps-seed0 failed: ConfigError: target_speed=-1.0 is not allowed"
        in proc.stderr
    )
    assert "trial spiral--1mps failed: ConfigError: target_speed=-1.0 is not allowed" in proc.stderr
    assert "2 of 4 trials finished (0 already done, 2 now, 2 failed)" in proc.stdout
    rows = list(csv.DictReader((tmp_path / "o" / "results.csv").open()))
    assert {r["trial"] for r in rows} == {"maddpg-1mps-seed0", "spiral-1mps"}
    assert no_figures == [tmp_path / "o"]  # the finished trials' figures are drawn


def test_ray_address_without_ray_is_refused(tmp_path):
    code = (
        "import sys; sys.modules['ray'] = None\n"
        "from matsmi.cli import main\n"
        f"sys.argv = ['matsmi', 'reproduce', '--preset', 'smoke', '--out', {str(tmp_path / 'o')!r},"
        " '--ray-address', 'local']\n"
        "main()\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        "error: --ray-address needs Ray, which is not installed: pip install 'matsmi[ray]'"
    )


def test_a_tiny_mappo_grid_with_a_warm_start_runs_end_to_end(tmp_path, no_figures):
    grid = grid_file(
        tmp_path,
        algos=["mappo"],
        target_speeds=[1.0],
        seeds=[0],
        train_episodes=24,
        # the smoke grid's shared keys; its replay and noise keys are MADDPG's, refused here
        train_set={"num_envs": 8, "eval_every": 30, "eval_episodes": 8, "checkpoint_every": 20},
        planners=["spiral"],
        eval_episodes=20,
        algo_set={
            "mappo": {
                "train_set": {
                    "warm_start": "spiral",
                    "warm_epochs": 1,
                    "rollout_steps": 8,
                    "minibatches": 2,
                    "hidden": 16,
                },
                "scenario_set": {"observe_step_fraction": True},
            }
        },
    )
    out = tmp_path / "out"
    proc = run("reproduce", "--preset", str(grid), "--out", str(out), "--workers", "1")
    assert "2 of 2 trials finished" in proc.stdout
    table = (out / "table1.md").read_text()
    assert "| MAPPO |" in table and "MAPPO - planner" in table
    assert (out / "trials" / "mappo-1mps-seed0" / "run" / "warm_start.csv").is_file()
