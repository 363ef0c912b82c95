"""``matsmi reproduce``: the smoke grid end to end, locally and on a real local Ray instance,
reruns that skip finished work, a kill mid-training, failing trials and bad grids."""

from __future__ import annotations

import csv
import dataclasses
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from cli_helpers import run

from matsmi.config import preset_dir
from matsmi.errors import ConfigError
from matsmi.reproduce.grid import load_grid
from matsmi.reproduce.report import mean_interval
from matsmi.reproduce.runner import run_grid
from matsmi.reproduce.trials import trial_specs


def result_times(out: Path) -> dict[str, int]:
    return {p.parent.name: p.stat().st_mtime_ns for p in (out / "trials").glob("*/result.json")}


@pytest.fixture(scope="module")
def smoke_local(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("smoke") / "local"
    proc = run("reproduce", "--preset", "smoke", "--out", str(out), "--workers", "2")
    assert "14 of 14 trials finished (0 already done, 14 now, 0 failed)" in proc.stdout
    return out


def test_smoke_grid_writes_results_table_and_figures(smoke_local):
    grid = load_grid("smoke")
    specs = trial_specs(grid)
    assert len(specs) == 2 * 2 * 2 + 3 * 2  # algos x speeds x seeds + planners x speeds
    rows = list(csv.DictReader((smoke_local / "results.csv").open()))
    assert {r["trial"] for r in rows} == {s["id"] for s in specs}
    assert len(rows) == 8 * 9 + 6 * 8  # learned trials also report their convergence episode
    text = (smoke_local / "results.csv").read_text()
    assert text.startswith("trial,kind,policy,target_speed,seed,metric,value\n")
    assert "seconds" not in text and "/" not in text  # results only: no timings, no paths
    table = (smoke_local / "table1.md").read_text()
    for method in ("MATSMI", "MADDPG", "spiral", "bayes", "optimized"):
        assert f"| {method} |" in table
    assert "## Convergence" in table and "MATSMI - planner" in table
    against_spiral = table.split("## Planners against the paper's spiral")[1]
    assert against_spiral.count("| bayes | ") == 1 and "| spiral | " not in against_spiral
    figures = smoke_local / "figures"
    for tag in ("1mps", "2mps"):
        assert (figures / f"learning-{tag}" / "fig3_learning_curves.png").is_file()
        assert (figures / f"learning-{tag}" / "fig4_matsmi_vs_maddpg.png").is_file()
        assert (figures / f"detection-{tag}.png").is_file()
        for method in ("matsmi", "maddpg", "spiral", "bayes"):
            assert (figures / f"paths-{tag}-{method}.png").is_file()
    saved = yaml.safe_load((smoke_local / "grid.yaml").read_text())
    assert saved["grid"] == grid.to_dict() and "matsmi_version" in saved
    timings = list(csv.DictReader((smoke_local / "timings.csv").open()))
    assert len(timings) == 14 and all(float(t["seconds"]) > 0 for t in timings)


def test_rerun_after_completion_does_no_work(smoke_local):
    before = result_times(smoke_local)
    proc = run("reproduce", "--preset", "smoke", "--out", str(smoke_local))
    assert "14 of 14 trials finished (14 already done, 0 now, 0 failed)" in proc.stdout
    assert result_times(smoke_local) == before


def test_ray_gives_the_same_numbers_as_local_workers(smoke_local, tmp_path):
    """A part of the smoke grid (one learned trial, one planner trial) on a real local Ray
    instance gives byte-identical result rows to the local workers' run of the same trials."""
    ray = pytest.importorskip("ray")
    part = load_grid(
        _grid_file(tmp_path, algos=["maddpg"], target_speeds=[2.0], seeds=[1], planners=["spiral"])
    )
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        report = run_grid(part, tmp_path / "ray", ray_address="local")
    finally:
        ray.shutdown()
    assert report.ok and len(report.finished) == 2
    from matsmi.reproduce.report import write_outputs

    write_outputs(part, tmp_path / "ray", figures=False)
    on_ray = (tmp_path / "ray" / "results.csv").read_text().splitlines()
    trials = {line.split(",")[0] for line in on_ray[1:]}
    assert trials == {"maddpg-2mps-seed1", "spiral-2mps"}
    local = (smoke_local / "results.csv").read_text().splitlines()
    assert on_ray[1:] == [line for line in local[1:] if line.split(",")[0] in trials]


def _grid_file(tmp_path: Path, **values) -> Path:
    base = yaml.safe_load((preset_dir() / "grids" / "smoke.yaml").read_text())
    base.update(values)
    path = tmp_path / "grid.yaml"
    path.write_text(yaml.safe_dump(base))
    return path


def test_rerun_after_a_kill_mid_training_finishes_without_repeating(tmp_path):
    grid_path = _grid_file(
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
    rerun = run("reproduce", "--preset", str(grid_path), "--out", str(out), "--workers", "1")
    assert "3 of 3 trials finished (1 already done, 2 now, 0 failed)" in rerun.stdout
    after = result_times(out)
    assert after["maddpg-1mps-seed0"] == before["maddpg-1mps-seed0"]
    episodes = [int(r["episode"]) for r in csv.DictReader((second / "run" / "metrics.csv").open())]
    assert episodes == list(range(1, 101))  # nothing lost, nothing counted twice


def test_a_failing_trial_is_reported_and_the_others_finish(tmp_path):
    grid_path = _grid_file(
        tmp_path,
        algos=["maddpg"],
        target_speeds=[1.0, -1.0],
        seeds=[0],
        planners=["spiral"],
        train_episodes=20,
    )
    proc = run("reproduce", "--preset", str(grid_path), "--out", str(tmp_path / "o"), check=False)
    assert proc.returncode == 1
    assert (
        "trial maddpg--1mps-seed0 failed: ConfigError: target_speed=-1.0 is not allowed"
        in proc.stderr
    )
    assert "trial spiral--1mps failed: ConfigError: target_speed=-1.0 is not allowed" in proc.stderr
    assert "2 of 4 trials finished (0 already done, 2 now, 2 failed)" in proc.stdout
    rows = list(csv.DictReader((tmp_path / "o" / "results.csv").open()))
    assert {r["trial"] for r in rows} == {"maddpg-1mps-seed0", "spiral-1mps"}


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


@pytest.mark.parametrize(
    ("values", "message"),
    [
        ({"algos": ["ppo"]}, "algos holds 'ppo': allowed: matsmi, maddpg, mappo, ippo"),
        (
            {"algo_set": {"mappo": {"train_set": {"hidden": 128}}}},
            "algo_set names 'mappo', which is not in algos (matsmi, maddpg)",
        ),
        (
            {"algos": ["mappo"], "algo_set": {"mappo": {"train": {}}}},
            "algo_set must map algorithm names to {train_set: {...}, scenario_set: {...}}",
        ),
        (
            {"planners": ["lawnmower"]},
            "planners holds 'lawnmower': allowed: random, spiral, sweep, bayes, optimized",
        ),
        ({"seeds": []}, "seeds is empty: list at least one"),
        ({"train_episodes": 0}, "train_episodes=0 is not allowed: must be an integer >= 1"),
        ({"speed": 2}, "unknown key 'speed'; known keys: algo_set, algos, eval_episodes"),
        (
            {"render_episode": 50},
            "render_episode=50 is not allowed: must be below eval_episodes=50",
        ),
    ],
)
def test_bad_grids_are_refused(tmp_path, values, message):
    with pytest.raises(ConfigError, match=re.escape(message)):
        load_grid(_grid_file(tmp_path, **values))


def test_an_algorithm_recipe_reaches_its_own_trials_only():
    grid = load_grid("mappo")
    assert grid.algos == ("mappo",)
    mixed = dataclasses.replace(grid, algos=("matsmi", "mappo"), seeds=(0,))
    by_id = {s["id"]: s for s in trial_specs(mixed)}
    mappo, matsmi = by_id["mappo-1mps-seed0"], by_id["matsmi-1mps-seed0"]
    assert mappo["train"]["warm_start"] == "optimized" and mappo["train"]["episodes"] == 50000
    assert mappo["train_scenario_set"] == {"reward": "belief", "observe_step_fraction": True}
    assert "warm_start" not in matsmi["train"] and matsmi["train_scenario_set"] == {}
    # every method is scored on the grid's own scenario: the comparison stays paired
    assert {s["scenario_set"] == {} for s in by_id.values()} == {True}


def test_a_tiny_mappo_grid_with_a_warm_start_runs_end_to_end(tmp_path):
    grid = _grid_file(
        tmp_path,
        algos=["mappo"],
        target_speeds=[1.0],
        seeds=[0],
        train_episodes=24,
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
    proc = run("reproduce", "--preset", str(grid), "--out", str(out))
    assert "2 of 2 trials finished" in proc.stdout
    table = (out / "table1.md").read_text()
    assert "| MAPPO |" in table and "MAPPO - planner" in table
    assert (out / "trials" / "mappo-1mps-seed0" / "run" / "warm_start.csv").is_file()


def test_unknown_preset_and_a_directory_holding_another_grid(tmp_path, smoke_local):
    proc = run("reproduce", "--preset", "atlantis", "--out", str(tmp_path), check=False)
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        "error: unknown grid preset 'atlantis'; presets: mappo, paper, smoke (or give a YAML file)"
    )
    other = _grid_file(tmp_path, seeds=[0])
    proc = run("reproduce", "--preset", str(other), "--out", str(smoke_local), check=False)
    assert proc.returncode == 2 and "holds another grid (differs in seeds)" in proc.stderr


def test_mean_interval_by_hand():
    mean, lo, hi = mean_interval([0.5, 0.7])  # t(0.975, 1) = 12.706; sd = 0.1414; se = 0.1
    assert mean == pytest.approx(0.6)
    assert hi - mean == pytest.approx(12.7062 * 0.1, rel=1e-4) and lo == pytest.approx(
        2 * mean - hi
    )
    assert mean_interval([0.3]) == (0.3, 0.3, 0.3)


def test_convergence_counts_full_windows_only():
    from matsmi.evaluation.learning import episodes_to_fraction

    # A lucky first episode, then 0.5 success from episode 11 on: final level 0.5, 95 % = 0.475.
    success = np.array([1] + [0] * 9 + [1, 0] * 45)  # 100 episodes
    # Window 10: the first full window (episodes 1-10) has mean 0.1; the one ending at episode
    # 18 (episodes 9-18) holds 4 successes, 0.4; the one ending at 19 (episodes 10-19) holds
    # 5 (episodes 11, 13, 15, 17, 19), 0.5 >= 0.475. Partial windows (episode 1: 1.0) don't count.
    assert episodes_to_fraction(success, window=10, tail=50) == 19
    assert episodes_to_fraction(np.zeros(50), window=10) is None
    never = np.array([0] * 90 + [1] * 10)  # final level 1.0 over the last 10, reached at 100
    assert episodes_to_fraction(never, window=10, tail=10) == 100
