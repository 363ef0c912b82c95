"""``matsmi reproduce``: a small grid end to end (the whole smoke grid, and on a real local Ray
instance, in the slow tests), a rerun that skips finished work, and bad grids
(tests/reproduce/test_reproduce_recovery.py: a kill mid-training, failing trials, a MAPPO grid)."""

from __future__ import annotations

import csv
import dataclasses
import json
import re
import shutil
import signal
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import yaml
from cli_helpers import run
from grid_helpers import grid_file, result_times

from matsmi.errors import ConfigError
from matsmi.evaluation.stats import mean_interval
from matsmi.reproduce.grid import load_grid
from matsmi.reproduce.runner import run_grid
from matsmi.reproduce.trials import trial_specs


@pytest.fixture(scope="module")
def smoke_local(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("smoke") / "local"
    proc = run("reproduce", "--preset", "smoke", "--out", str(out), "--workers", "2")
    assert "14 of 14 trials finished (0 already done, 14 now, 0 failed)" in proc.stdout
    return out


SMALL = {"algos": ["maddpg"], "target_speeds": [1.0], "planners": ["spiral", "bayes"]}
"""The smoke grid cut to one learner, one speed and two planners (with seed 0: what every grid
writes, in a fifth of the smoke grid's time)."""


@pytest.fixture(scope="module")
def small_grid(tmp_path_factory) -> Path:
    return grid_file(tmp_path_factory.mktemp("small"), **SMALL, seeds=[0])


@pytest.fixture(scope="module")
def small_local(small_grid) -> Path:
    out = small_grid.parent / "local"
    proc = run("reproduce", "--preset", str(small_grid), "--out", str(out), "--workers", "2")
    assert "3 of 3 trials finished (0 already done, 3 now, 0 failed)" in proc.stdout
    return out


def test_a_grid_writes_results_table_figures_and_report(small_grid, small_local):
    rows = list(csv.DictReader((small_local / "results.csv").open()))
    trials = Counter(r["trial"] for r in rows)  # learned trials also report their convergence
    assert trials == {"maddpg-1mps-seed0": 9, "spiral-1mps": 8, "bayes-1mps": 8}
    table = (small_local / "table1.md").read_text()
    assert "| MADDPG |" in table and "| spiral |" in table and "| bayes |" in table
    figures = small_local / "figures"
    assert (figures / "learning-1mps" / "fig3_learning_curves.png").is_file()
    assert (figures / "detection-1mps.png").is_file()
    for method in ("maddpg", "spiral", "bayes"):
        assert (figures / f"paths-1mps-{method}.png").is_file()
    assert (small_local / "report" / "index.html").is_file()
    saved = yaml.safe_load((small_local / "grid.yaml").read_text())
    assert saved["grid"] == load_grid(small_grid).to_dict()


@pytest.mark.slow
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


def test_rerun_after_completion_does_no_work(small_grid, small_local):
    before = result_times(small_local)
    drawn = {p: p.stat().st_mtime_ns for p in (small_local / "figures").rglob("*.png")}
    proc = run("reproduce", "--preset", str(small_grid), "--out", str(small_local))
    assert "3 of 3 trials finished (3 already done, 0 now, 0 failed)" in proc.stdout
    assert result_times(small_local) == before
    assert {p: p.stat().st_mtime_ns for p in drawn} == drawn  # the same results: not redrawn


def test_figures_are_redrawn_when_a_result_changes_or_drawing_was_cut_short(
    small_grid, small_local, tmp_path, monkeypatch
):
    """The stamp beside the figures names what they were drawn from; a changed result, or a
    drawing that never wrote its stamp, draws them again."""
    from matsmi.reproduce import report

    drawings = []
    monkeypatch.setattr(report, "write_figures", lambda *args: drawings.append(args) or [])
    out = tmp_path / "copy"
    shutil.copytree(small_local, out)
    grid = load_grid(small_grid)
    stamp = out / "figures" / report.FIGURES_STAMP
    report.write_outputs(grid, out)
    assert drawings == []
    stamp.unlink()
    report.write_outputs(grid, out)
    assert len(drawings) == 1 and stamp.is_file()
    report.write_outputs(grid, out)
    assert len(drawings) == 1
    result = out / "trials" / "spiral-1mps" / "result.json"
    changed = json.loads(result.read_text())
    changed["assr"] = 0.0
    result.write_text(json.dumps(changed))
    report.write_outputs(grid, out)
    assert len(drawings) == 2


@pytest.mark.slow
def test_ray_gives_the_same_numbers_as_local_workers(smoke_local, tmp_path, monkeypatch):
    """A part of the smoke grid (one learned trial, one planner trial) on a real local Ray
    instance gives byte-identical result rows to the local workers' run of the same trials."""
    ray = pytest.importorskip("ray")
    # Ray runs its workers at niceness 15; beside the suite's other pytest worker one then
    # waited a minute for the CPU to import torch (55 s against 4 s at niceness 0, measured)
    monkeypatch.setenv("RAY_worker_niceness", "0")
    part = load_grid(
        grid_file(tmp_path, algos=["maddpg"], target_speeds=[2.0], seeds=[1], planners=["spiral"])
    )
    sigterm = signal.getsignal(signal.SIGTERM)
    ray.init(num_cpus=1, include_dashboard=False, log_to_driver=False)  # one worker: one import
    try:
        report = run_grid(part, tmp_path / "ray", ray_address="local")
    finally:
        ray.shutdown()
        signal.signal(signal.SIGTERM, sigterm)  # ray.init's own handler would outlive this test
    assert report.ok and len(report.finished) == 2
    from matsmi.reproduce.report import write_outputs

    write_outputs(part, tmp_path / "ray", figures=False)
    on_ray = (tmp_path / "ray" / "results.csv").read_text().splitlines()
    trials = {line.split(",")[0] for line in on_ray[1:]}
    assert trials == {"maddpg-2mps-seed1", "spiral-2mps"}
    local = (smoke_local / "results.csv").read_text().splitlines()
    assert on_ray[1:] == [line for line in local[1:] if line.split(",")[0] in trials]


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
            "planners holds 'lawnmower': allowed: random, spiral, sweep, expanding-square, sector, "
            "parallel-track, bayes, optimized",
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
        load_grid(grid_file(tmp_path, **values))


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


def test_unknown_preset_and_a_directory_holding_another_grid(tmp_path, small_local):
    proc = run("reproduce", "--preset", "atlantis", "--out", str(tmp_path), check=False)
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        "error: unknown grid preset 'atlantis'; presets: mappo, paper, smoke (or give a YAML file)"
    )
    other = grid_file(tmp_path, **SMALL, seeds=[1])
    proc = run("reproduce", "--preset", str(other), "--out", str(small_local), check=False)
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


def test_mean_interval_is_clipped_to_the_bounds():
    mean, lo, hi = mean_interval([0.02, 0.9], 0.0, 1.0)  # half-width 5.6: past both bounds
    assert (mean, lo, hi) == (pytest.approx(0.46), 0.0, 1.0)


def test_results_csv_reads_back_what_it_wrote(tmp_path):
    from matsmi.reproduce.report import read_results_csv, results_csv

    summary = {"assr": 0.5, "assr_ci95": [0.4, 0.6], "ast": 210.25, "ast_ci95": [200.0, 220.5],
               "ast_success_only": None, "failures_left_area": 0.125, "max_steps": 400}  # fmt: skip
    trial = {"id": "spiral-1mps", "kind": "planner", "policy": "spiral", "target_speed": 1.0,
             "seed": None, "summary": summary}  # fmt: skip
    (tmp_path / "results.csv").write_text(results_csv([trial]))
    assert read_results_csv(tmp_path / "results.csv") == {
        "spiral-1mps": {k: summary[k] for k in summary if k != "max_steps"}
    }
    assert read_results_csv(tmp_path / "absent.csv") == {}
