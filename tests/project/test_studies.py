"""Smoke test of studies/: every study script runs end to end on the tiny scenario with a few
episodes (the scripts make docs/results/; nothing else runs them), and the regenerate command
records a study's files, finds them again bit for bit and reports a changed file."""

from __future__ import annotations

import hashlib
import json
import math
import re
import runpy
import sys
from pathlib import Path

import numpy as np
import pytest

from matsmi.bench import heading_anchor
from matsmi.config import load_scenario

ROOT = Path(__file__).resolve().parents[2]
FIELD = ROOT / "src" / "matsmi" / "data" / "maracoos_hfradar_currents_2022-02-21T1200.nc"


@pytest.fixture(autouse=True)
def _studies_importable(monkeypatch, tmp_path):
    monkeypatch.syspath_prepend(str(ROOT))  # `python -m studies.X` runs from the repository root
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "plan-cache"))


def study(monkeypatch, capsys, name: str, *args: str) -> str:
    """``python -m studies.NAME ARGS`` in this process; its stdout. A copy of the module an
    earlier test imported is set aside first: ``-m`` runs the module's code afresh, as
    ``__main__``, and runpy warns when the module is also imported under its own name."""
    monkeypatch.setattr(sys, "argv", [name, *args])
    monkeypatch.delitem(sys.modules, f"studies.{name}", raising=False)
    runpy.run_module(f"studies.{name}", run_name="__main__")
    return capsys.readouterr().out


def matsmi(*args: str) -> None:
    from typer.testing import CliRunner

    from matsmi.cli import app

    result = CliRunner().invoke(app, list(args))
    assert result.exit_code == 0, result.output


def test_plan_and_learned_results(tmp_path, monkeypatch, capsys):
    plan = tmp_path / "plan.json"
    matsmi("plan", "--scenario", "tiny", "--samples", "64", "--rounds", "1", "--out", str(plan))
    tiny = ("--scenario", "tiny", "--episodes", "8", "--seed", "0")
    for policy, out in (("spiral", "spiral"), ("random", "random"), (str(plan), "plan")):
        matsmi("evaluate", "--policy", policy, *tiny, "--out", str(tmp_path / out))
    spiral, random, planned = (tmp_path / n for n in ("spiral", "random", "plan"))
    out = study(monkeypatch, capsys, "plan_results", "paired", f"{spiral}+{random}+{planned}")
    assert "| random |" in out and "| plan plan.json |" in out
    out = study(monkeypatch, capsys, "plan_results", "transfer", str(spiral), str(planned))
    assert out.startswith("spiral: spiral ")
    figures = tmp_path / "figures"
    study(
        monkeypatch,
        capsys,
        "plan_results",
        "figures",
        str(plan),
        "--evals",
        str(spiral),
        "--out",
        str(figures),
    )
    assert (figures / "plan_routes.png").stat().st_size > 0
    assert (figures / "plan_pod_curves.png").stat().st_size > 0
    out = study(
        monkeypatch,
        capsys,
        "learned_results",
        str(spiral),
        str(random),
        str(planned),
        "--against",
        "spiral",
    )
    assert "| mean over 2 seeds [95% t] |" in out


def test_spiral_studies(tmp_path, monkeypatch, capsys):
    out = tmp_path / "bayes.json"
    study(
        monkeypatch,
        capsys,
        "bayes_vs_spiral",
        "--scenario",
        "tiny",
        "--episodes",
        "4",
        "--speeds",
        "1",
        "--out",
        str(out),
    )
    report = json.loads(out.read_text())
    assert set(report["1"]) == {"spiral", "bayes", "random"}
    out = tmp_path / "calibration.json"
    study(
        monkeypatch,
        capsys,
        "calibrate_spiral",
        "--scenario",
        "tiny",
        "--episodes",
        "2",
        "--out",
        str(out),
    )
    results = json.loads(out.read_text())["results"]
    assert len(results) == 12 and all(len(r["by_speed"]) == 3 for r in results.values())


def test_tracks_saturation_and_learning_curves(tmp_path, monkeypatch, capsys):
    tracks = tmp_path / "advected.csv"
    study(
        monkeypatch,
        capsys,
        "advected_tracks",
        str(FIELD),
        "--out",
        str(tracks),
        "--tracks",
        "2",
        "--steps",
        "5",
    )
    assert tracks.read_text().splitlines()[0] == "track_id,time_s,x_m,y_m"
    assert len(tracks.read_text().splitlines()) == 1 + 2 * 6
    out = study(
        monkeypatch, capsys, "actor_saturation", "maddpg-pretrained", "--envs", "4", "--steps", "3"
    )
    assert "actions at +-1" in out
    run = tmp_path / "run"
    matsmi(
        "train",
        "--algo",
        "maddpg",
        "--scenario",
        "tiny",
        "--episodes",
        "12",
        "--num-envs",
        "4",
        "--run-dir",
        str(run),
    )
    png = tmp_path / "curves.png"
    study(monkeypatch, capsys, "learning_curves", str(run), "--window", "4", "--out", str(png))
    assert png.stat().st_size > 0


def test_regenerate_records_checks_and_refuses(tmp_path, monkeypatch, capsys):
    from studies import regenerate

    tiny = regenerate.Study(
        "docs/results/tiny.md",
        "a smoke study",
        (
            regenerate.Step(
                "matsmi evaluate --policy spiral --scenario tiny --episodes 8 --seed 0 "
                "--out docs/results/tiny-spiral",
                ("docs/results/tiny-spiral",),
            ),
            regenerate.Step(  # stands for a training run: cheap, but rerun only with --train
                "matsmi evaluate --policy random --scenario tiny --episodes 4 --seed 0 "
                "--out docs/results/trained",
                ("docs/results/trained",),
                "a training run",
            ),
        ),
    )
    monkeypatch.setitem(regenerate.STUDIES, "tiny", tiny)
    manifest_path, results = tmp_path / "manifest.yaml", tmp_path / "results"
    produced = regenerate.run_study(
        "tiny", tmp_path / "scratch", tmp_path / "cache", log=lambda _: None
    )
    assert set(produced) == {0}  # the training step is not rerun
    regenerate.update(
        "tiny", produced, regenerate.read_manifest(manifest_path), manifest_path, results
    )
    manifest = regenerate.read_manifest(manifest_path)
    steps = manifest["studies"]["tiny"]["steps"]
    assert "regenerated" not in steps[0] and steps[1]["regenerated"] is False  # rerun, not
    assert steps[0]["under"] == "tiny-spiral"  # the folder under docs/results/ of its files
    assert "episodes.csv" in steps[0]["files"]
    assert "matsmi-output.json" not in steps[0]["files"]  # carries a time
    assert "docs/results/tiny-spiral/table.md" in regenerate.recorded_files(steps[0])
    digest, size, kept = steps[0]["files"]["table.md"].split()
    table = results / "tiny-spiral" / "table.md"
    assert digest == hashlib.sha256(table.read_bytes()).hexdigest()[:16]
    assert int(size) == table.stat().st_size and kept in ("git", "remade")
    assert (results / "tiny-spiral" / "table.md").is_file()
    # What --check does after a rerun (tests/evaluation/test_evaluation.py and the digests check that a rerun
    # is bit for bit; here, once, to keep the smoke test short): the recorded files match ...
    assert regenerate.check("tiny", produced, manifest, log=lambda _: None)
    again = {0: dict(produced[0])}
    (again[0]["docs/results/tiny-spiral/table.md"]).write_text("changed\n")  # ... a changed one not
    lines: list[str] = []
    assert not regenerate.check("tiny", again, manifest, log=lines.append)
    assert any("tiny-spiral/table.md" in line and "MISMATCH" in line for line in lines)
    assert regenerate.main(["--list"]) == 0
    trained = regenerate.run_study(
        "tiny", tmp_path / "scratch", tmp_path / "cache", log=lambda _: None, train=True
    )
    assert set(trained) == {0, 1}  # --train: the training step too
    assert "docs/results/trained/table.md" in trained[1]
    regenerate.update("tiny", trained, manifest, manifest_path, results)
    made = regenerate.read_manifest(manifest_path)["studies"]["tiny"]
    assert made["regenerated_at"]["command"] == "python -m studies.regenerate tiny --update --train"
    assert not any("regenerated" in step for step in made["steps"])  # every step rerun


def test_results_pages_link_to_what_exists():
    """Every relative link and image of the results pages names a file git keeps (or the
    manifest lists), and every #anchor a heading of that page."""
    pages = [
        *sorted((ROOT / "docs").glob("*.md")),
        *sorted((ROOT / "docs" / "results").glob("*.md")),
    ]
    from studies import regenerate

    listed_files = {
        name
        for study in regenerate.read_manifest()["studies"].values()
        for step in study["steps"]
        for name in regenerate.recorded_files(step)
    }
    for page in pages:
        for target in re.findall(r"\]\(([^)\s]+)\)", page.read_text()):
            if re.match(r"[a-z]+:", target):
                continue
            path, _, anchor = target.partition("#")
            file = (page.parent / path).resolve() if path else page
            assert file.exists(), f"{page.name}: {target} does not exist"
            if not file.is_dir() and file.suffix != ".md":
                name = file.relative_to(ROOT).as_posix()
                assert file.suffix in {".png", ".yaml", ".csv", ".json"}, target
                listed = name in listed_files
                assert listed or "manifest" in name or file.suffix == ".csv", name
            if anchor:
                headings = re.findall(r"^#+ (.*)$", file.read_text(), flags=re.M)
                assert anchor in {heading_anchor(h) for h in headings}, f"{page.name}: {target}"


def test_case_results(tmp_path, monkeypatch, capsys):
    """The search-case page's numbers and figure, on the hand-written grid case."""
    import yaml
    from case_helpers import case_doc, plant

    from matsmi.cases.case_file import read_case

    case_file = tmp_path / "grid.yaml"
    case_file.write_text(yaml.safe_dump(case_doc()))
    plant(read_case(case_file))
    out = tmp_path / "grid"
    matsmi(
        "evaluate",
        "--case",
        str(case_file),
        "--policy",
        "all",
        "--episodes",
        "40",
        "--out",
        str(out),
    )
    printed = study(monkeypatch, capsys, "case_results", str(case_file), str(out))
    summary = json.loads((tmp_path / "grid-summary.json").read_text())
    assert summary["best_pattern"] in ("expanding-square", "sector", "parallel-track")
    # 1.5 h of 240 s steps is 22 steps, 1.4667 h: hour 1 (step 15), then the end
    assert summary["hours"] == [1.0, 1.4667]
    assert len(summary["optimized_minus_best_pattern_by_hour"]) == 2
    for row in summary["policies"].values():
        assert row["pos_by_hour"] == sorted(row["pos_by_hour"]) and 0 <= row["pos"] <= 1
    assert 0 < summary["coverage_bound"]["pos"] <= 1
    assert summary["cloud_change"]["neighbour_separation_km"] >= 0
    assert "The cloud during the search: its principal standard deviations grow from" in printed
    assert f"| optimized - {summary['best_pattern']} |" in printed
    assert (tmp_path / "grid.png").stat().st_size > 10_000


def test_cloud_change_by_hand():
    """Two particles 1 km apart, one drifting 1 km east onto the other's start's east: each is
    the other's neighbour, their displacements differ by 1 km, so each is 0.5 km from their
    mean; the spread along the pair (sample std, ddof 1) goes from 0.707 km to 0. A cloud that
    moves as one keeps its spread and separates nothing."""
    from studies.case_results import cloud_change

    tracks = np.array([[[0.0, 0.0], [1000.0, 0.0]], [[1000.0, 0.0], [1000.0, 0.0]]])  # [K, T+1, 2]
    change = cloud_change(tracks)
    assert change["neighbour_separation_km"] == pytest.approx(0.5)
    assert change["std_start_km"] == pytest.approx([math.sqrt(0.5), 0.0], abs=1e-12)
    assert change["std_end_km"] == pytest.approx([0.0, 0.0], abs=1e-12)
    start = np.random.default_rng(0).normal(size=(300, 2)) * 1000.0
    rigid = cloud_change(np.stack([start, start + np.array([3000.0, -2000.0])], axis=1))
    assert rigid["neighbour_separation_km"] == pytest.approx(0.0, abs=1e-9)
    assert rigid["std_end_km"] == pytest.approx(rigid["std_start_km"])


def test_information_headroom(tmp_path, monkeypatch, capsys):
    from studies import information

    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    config = load_scenario("tiny", pinger_range_m=2000.0, pinger_bearing_noise_deg=10.0)
    rows = information.run_world("pinger", config, 8, 0, information.ROWS["pinger"])
    assert list(rows) == ["optimized", "replan", "heard-then-oracle", "heard-is-found", "oracle"]
    assert rows["oracle"]["privileged"] and rows["heard-then-oracle"]["privileged"]
    assert not rows["replan"]["privileged"]
    assert rows["optimized"]["minus_optimized"]["mean"] == 0.0
    report = {"worlds": {"pinger": {"1 m/s": rows}}}
    table = information.markdown(report)
    assert "| heard-then-oracle (privileged) |" in table and "| replan |" in table


def _grid_case(tmp_path, monkeypatch) -> Path:
    """The hand-written grid case (tests/case_helpers.py) as a case file, its ensemble planted
    in a drift cache of the test's own."""
    import yaml
    from case_helpers import case_doc, plant

    from matsmi.cases.case_file import read_case

    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    case_file = tmp_path / "grid.yaml"
    case_file.write_text(yaml.safe_dump(case_doc()))
    plant(read_case(case_file))
    return case_file


def test_information_in_a_search_case(tmp_path, monkeypatch, capsys):
    """``--cases`` plays the pinger's rows in a case's own world with the preset's beacon."""
    case_file, out = _grid_case(tmp_path, monkeypatch), tmp_path / "cases.json"
    study(
        monkeypatch, capsys, "information", "--cases", str(case_file), "--episodes", "6",
        "--seed", "0", "--out", str(out),
    )  # fmt: skip
    report = json.loads(out.read_text())
    rows = report["worlds"]["pinger in the search cases"][str(case_file)]
    assert list(rows) == ["optimized", "replan", "heard-then-oracle", "heard-is-found", "oracle"]
    from studies import information

    config = information.case_with_beacon(str(case_file))
    assert config.drift.drift == "particles" and config.env.pinger_range_m == 3000.0
    assert config.env.pinger_bearing_noise_deg == 10.0


@pytest.mark.slow  # two plans of the grid case
def test_information_measured_currents_in_a_search_case(tmp_path, monkeypatch, capsys):
    """``--case-world measured-currents`` plays the measured currents in a case, with the
    shifted plans beside ``replan`` and ``informed``."""
    case_file, out = _grid_case(tmp_path, monkeypatch), tmp_path / "cases.json"
    study(
        monkeypatch, capsys, "information", "--cases", str(case_file), "--case-world",
        "measured-currents", "--episodes", "4", "--seed", "0", "--out", str(out),
    )  # fmt: skip
    report = json.loads(out.read_text())
    columns = report["worlds"]["measured currents in the search cases"]
    assert list(columns) == [str(case_file), f"{case_file}, error from the search start"]
    rows = columns[str(case_file)]
    assert list(rows) == [
        "optimized", "replan", "shifted-plan", "shifted-plan-true-lead", "informed",
        "shifted-plan-informed", "oracle",
    ]  # fmt: skip
    privileged = [label for label, row in rows.items() if row["privileged"]]
    assert privileged == [
        "shifted-plan-true-lead", "informed", "shifted-plan-informed", "oracle",
    ]  # fmt: skip
    from studies import information

    config = information.case_with_currents(str(case_file))
    assert config.drift.current_error and config.env.measure_currents
    assert config.drift.field_path.endswith("maracoos_hfradar_currents_2022-02-21T1200.nc")


def test_clone_diagnostic(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    beacon = ("--set", "pinger_range_m=2000", "--set", "pinger_bearing_noise_deg=10")
    small = ("--envs", "4", "--steps", "5", "--epochs", "1", "--target-speed", "1")
    out = study(monkeypatch, capsys, "clone_diagnostic", "--scenario", "tiny", *beacon, *small)
    lines = out.splitlines()
    assert lines[0].startswith("tiny at 1 m/s, 4 episodes x 5 steps: replan off the plan on ")
    fit = r"held-out MSE \d+\.\d{3}; mean \|action\| fitted \d+\.\d{2}, replan's \d+\.\d{2}$"
    assert re.fullmatch("observation: " + fit, lines[1])
    assert re.fullmatch("observation \\+ heading values: " + fit, lines[2])
    assert re.fullmatch(
        r"observation, one of 12 headings \(cross entropy\): the teacher's heading picked on "
        r"\d+\.\d % of held-out agent-steps \(mean probability of the pick \d\.\d{2}\); "
        r"held-out MSE of the picked heading \d+\.\d{3}",
        lines[3],
    )


def test_full_speed(monkeypatch, capsys):
    args = ("maddpg-pretrained", "--scenario", "paper", "--target-speed", "1", "--episodes", "4")
    out = study(monkeypatch, capsys, "full_speed", *args)
    number = r"[+-]?\d+\.\d"
    assert re.fullmatch(
        rf"maddpg-pretrained: as trained {number} %, at full speed {number} % "
        rf"\({number} \[{number}, {number}\] points, paired\)\n",
        out,
    )
