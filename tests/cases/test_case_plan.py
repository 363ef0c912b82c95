"""``matsmi case plan`` (cases.plan) and the commands that play a case (``evaluate --case``,
``render --case``).

The pieces are checked by hand on a stub world; the commands on a small case (3 AUVs at 2 m/s,
a 1.5 h search) whose ensemble is hand-written: 400 particles on a 20 x 20 grid about the datum,
all drifting 0.3 m/s east and 0.1 m/s south, placed in the drift cache under the case's key,
where `matsmi case drift` puts it, so no test but the slow one imports OpenDrift. The slow test
drifts a small case with OpenDrift's Leeway and plans it end to end."""

from __future__ import annotations

import json
import math
from datetime import UTC, datetime
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml
from case_helpers import DATA, case_doc, plant
from cli_helpers import run

from matsmi.cases import leeway
from matsmi.cases.case_file import case_from_dict, read_case
from matsmi.cases.plan import (
    OPEN_LOOP,
    check_episodes_held_out,
    check_open_loop,
    containment,
    evaluation_pool_size,
    hour_steps,
    probability_grid,
    summary_line,
)
from matsmi.errors import ConfigError
from matsmi.files import MARKER
from matsmi.ocean.projection import EARTH_RADIUS_M
from matsmi.sim.particles import split_pools

gpxpy = pytest.importorskip("gpxpy")

FILES = {
    "routes.geojson",
    "routes.kml",
    "routes.gpx",
    "vehicle-1.plan",
    "vehicle-2.plan",
    "vehicle-3.plan",
    "pos.json",
    "case.yaml",
}


@pytest.fixture(scope="module")
def case_file(cache, tmp_path_factory) -> Path:
    """The grid case as a case file, its ensemble in the cache."""
    path = tmp_path_factory.mktemp("case") / "grid.yaml"
    path.write_text(yaml.safe_dump(case_doc()))
    plant(read_case(path))
    return path


@pytest.fixture(scope="module")
def planned(case_file, tmp_path_factory) -> tuple[Path, str]:
    """``matsmi case plan`` of the grid case (optimized, 120 held-out particles)."""
    out = tmp_path_factory.mktemp("plan") / "out"
    done = run("case", "plan", str(case_file), "--out", str(out), "--episodes", "120")
    return out, done.stdout


# ------------------------------------------------------------------------------- pieces


def test_hour_steps_are_the_last_step_at_or_before_each_whole_hour():
    assert hour_steps(240.0, 90) == (
        [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
        [0, 15, 30, 45, 60, 75, 90],
    )
    # 320 s steps: hour h is step 11.25 h, so the steps before it; the window ends at 4.4444 h
    assert hour_steps(320.0, 50) == ([0.0, 1.0, 2.0, 3.0, 4.0, 4.4444], [0, 11, 22, 33, 45, 50])
    assert hour_steps(240.0, 10) == ([0.0, 0.6667], [0, 10])


def stub_world(area_m: float = 3000.0) -> SimpleNamespace:
    """A world of 3 x 3 cells of 1 km, lon = x / 1000, lat = 50 + y / 1000, a search area from
    (500, 500) to (2000, 1500)."""

    def to_lonlat(xy):
        xy = np.asarray(xy, dtype=np.float64)
        return np.stack([xy[..., 0] / 1000.0, 50.0 + xy[..., 1] / 1000.0], axis=-1)

    area = np.array([[500.0, 500.0], [2000.0, 500.0], [2000.0, 1500.0], [500.0, 1500.0]])
    return SimpleNamespace(area_m=area_m, to_lonlat=to_lonlat, search_area_m=area)


def test_probability_grid_counts_particles_per_cell_and_drops_those_outside_d():
    start = np.array(
        [[100.0, 100.0], [150.0, 900.0], [2500.0, 1200.0], [1999.0, 2999.0], [-5.0, 10.0]]
    )
    grid = probability_grid(stub_world(), start)
    np.testing.assert_array_equal(grid.lon_edges, [0.0, 1.0, 2.0, 3.0])
    np.testing.assert_array_equal(grid.lat_edges, [50.0, 51.0, 52.0, 53.0])
    expected = np.zeros((3, 3))  # [row = north cell, column = east cell]
    expected[0, 0] = 2 / 5
    expected[1, 2] = 1 / 5
    expected[2, 1] = 1 / 5
    np.testing.assert_allclose(grid.probability, expected)


def test_containment_is_the_share_inside_the_search_area():
    start = np.array([[500.0, 500.0], [1000.0, 1000.0], [2000.0, 1500.0], [2001.0, 1000.0]])
    assert containment(stub_world(), start) == 0.75


@pytest.mark.parametrize("planner", ["bayes", "oracle", "random", "spiral", "all"])
def test_check_open_loop_refuses_what_depends_on_the_target(planner):
    with pytest.raises(ConfigError) as err:
        check_open_loop(planner)
    assert str(err.value) == (
        f"--planner {planner!r} is not allowed: a crew is handed fixed routes, so case plan "
        "takes an open-loop planner (optimized, sweep, expanding-square, sector, "
        "parallel-track) or a plan file (.json); evaluate closed-loop policies with `matsmi "
        "evaluate --case`"
    )


def test_check_open_loop_takes_the_open_loop_planners_and_plan_files(tmp_path):
    for planner in OPEN_LOOP:
        check_open_loop(planner)
    plan = tmp_path / "p.json"
    plan.write_text("{}")
    check_open_loop(str(plan))  # read (and checked) when flown
    with pytest.raises(ConfigError) as err:
        check_open_loop(str(tmp_path / "missing.json"))
    assert str(err.value) == f"--planner {str(tmp_path / 'missing.json')!r}: no such plan file"


def test_the_held_out_particles_are_distinct():
    assert evaluation_pool_size(400) == len(split_pools(400)[0]) == 204
    check_episodes_held_out(204, 400)
    with pytest.raises(ConfigError) as err:
        check_episodes_held_out(205, 400)
    assert str(err.value) == (
        "--episodes 205 is not allowed: the case's 400 particles hold 204 held-out ones (the "
        "evaluation pool, about half of them), and each episode must meet a distinct one: "
        "give at most 204, or drift more particles"
    )


def test_the_summary_line():
    doc = {
        "case": "c",
        "planner": "sector",
        "pos_final": 0.5,
        "pos_final_ci95": [0.4, 0.6],
        "held_out_particles": 100,
        "hours": [0.0, 1.0, 2.0, 2.5],
        "pos": [0.0, 0.2, 0.45, 0.5],
    }
    assert summary_line(doc, Path("o"), ["a", "b"]) == (
        "case c, sector: POS 50.0% (95 % CI 40.0% to 60.0%) on 100 held-out particles by 2.5 h; "
        "by hour: 1 h 20.0%, 2 h 45.0%; wrote o: a, b"
    )


# ---------------------------------------------------------------------- matsmi case plan


def test_case_plan_writes_every_file_and_nothing_beside(planned):
    out, stdout = planned
    assert {p.name for p in out.iterdir()} == FILES | {MARKER}
    assert [p.name for p in out.parent.iterdir()] == ["out"]  # no staging folder left
    assert stdout.startswith("case grid, optimized: POS ")
    assert stdout.rstrip().endswith(
        f"wrote {out}: routes.geojson, routes.kml, routes.gpx, vehicle-1.plan, "
        "vehicle-2.plan, vehicle-3.plan, pos.json, case.yaml"
    )


def test_routes_gpx_reads_back_with_gpxpy(planned, case_file):
    out, _ = planned
    with (out / "routes.gpx").open() as fh:
        gpx = gpxpy.parse(fh)
    assert [r.name for r in gpx.routes] == ["vehicle-1", "vehicle-2", "vehicle-3"]
    # the AUVs launch on an east-west line through the launch point, 100 m apart
    lon0, lat0 = -72.45, 39.3
    dlon = math.degrees(100.0 / (EARTH_RADIUS_M * math.cos(math.radians(39.3))))
    for k, route in enumerate(gpx.routes):
        first = route.points[0]
        assert first.latitude == pytest.approx(lat0, abs=2e-6)
        assert first.longitude == pytest.approx(lon0 + (k - 1) * dlon, abs=2e-5)
    track = gpx.tracks[0].segments[0].points
    assert track[0].time == datetime(2022, 2, 21, 14, tzinfo=UTC)
    assert track[-1].time == datetime(2022, 2, 21, 15, 28, tzinfo=UTC)  # 22 steps of 240 s


def test_pos_json_is_a_probability_over_time(planned):
    out, stdout = planned
    doc = json.loads((out / "pos.json").read_text())
    assert doc["format"] == "matsmi-case-pos/1" and doc["planner"] == "optimized"
    assert doc["hours"] == [0.0, 1.0, 1.4667] and doc["steps"] == [0, 15, 22]
    assert doc["held_out_particles"] == 120 and doc["evaluation_pool"] == 204
    assert doc["drift"] == {"particles": 400, "seed": 0} and doc["seed"] == 0
    pos, pod = doc["pos"], doc["pod"]
    assert all(0.0 <= p <= 1.0 for p in pos + pod + [doc["poc_search_area"]])
    assert pos == sorted(pos) and pos[0] == 0.0 and pos[-1] == doc["pos_final"] > 0.0
    low, high = doc["pos_final_ci95"]
    assert low <= doc["pos_final"] <= high
    assert doc["poc_search_area"] >= 0.95
    assert f"POS {doc['pos_final']:.1%} (95 % CI {low:.1%} to {high:.1%})" in stdout


def test_case_plan_pos_is_evaluate_case_assr(planned, case_file):
    """The POS is the ASSR ``matsmi evaluate --case`` prints for the same seed and episodes."""
    out, _ = planned
    done = run("evaluate", "--case", str(case_file), "--policy", "optimized", "--episodes", "120")
    doc = json.loads((out / "pos.json").read_text())
    assert f"| optimized | native | 120 | {100 * doc['pos_final']:.1f} [" in done.stdout


def test_case_yaml_is_the_resolved_case(planned, case_file):
    out, _ = planned
    written = case_from_dict(yaml.safe_load((out / "case.yaml").read_text()), "case.yaml", DATA)
    assert written.to_dict() == read_case(case_file).to_dict()


def test_case_plan_rewrites_its_own_folder_with_another_planner(planned, case_file, tmp_path):
    out = tmp_path / "again"
    args = ("case", "plan", str(case_file), "--out", str(out), "--episodes", "50")
    run(*args, "--planner", "parallel-track", "--depth-m", "5")
    doc = json.loads((out / "pos.json").read_text())
    assert doc["planner"] == "parallel-track" and doc["held_out_particles"] == 50
    plan = json.loads((out / "vehicle-2.plan").read_text())
    assert {item["Altitude"] for item in plan["mission"]["items"]} == {-5.0}
    run(*args, "--planner", "sector")
    assert json.loads((out / "pos.json").read_text())["planner"] == "sector"
    assert {p.name for p in tmp_path.iterdir()} == {"again"}


def test_case_plan_flies_a_plan_file_as_the_planner_it_came_from(
    planned, cache, case_file, tmp_path
):
    """The optimiser's plan, as the plan cache keeps it (a plan file), gives the same POS."""
    plans = sorted((cache / "plans").glob("*.json"))
    assert len(plans) == 1  # the grid case's optimized plan
    out = tmp_path / "file"
    run(
        "case",
        "plan",
        str(case_file),
        "--out",
        str(out),
        "--episodes",
        "120",
        "--planner",
        str(plans[0]),
    )
    mine = json.loads((out / "pos.json").read_text())
    theirs = json.loads((planned[0] / "pos.json").read_text())
    assert mine["pos"] == theirs["pos"] and mine["pos_final_ci95"] == theirs["pos_final_ci95"]
    assert (out / "vehicle-1.plan").read_text() == (planned[0] / "vehicle-1.plan").read_text()


@pytest.mark.parametrize("planner", ["bayes", "oracle"])
def test_case_plan_refuses_a_closed_loop_planner_before_any_work(case_file, tmp_path, planner):
    out = tmp_path / "out"
    done = run("case", "plan", str(case_file), "--out", str(out), "--planner", planner, check=False)
    assert done.returncode == 2
    assert f"error: --planner {planner!r} is not allowed: a crew is handed fixed routes" in (
        done.stderr
    )
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_case_plan_refuses_a_users_folder_before_drifting(cache, tmp_path):
    """A case whose drift is not cached: refused before the drift would start."""
    doc = case_doc(seed=7)
    path = tmp_path / "other.yaml"
    path.write_text(yaml.safe_dump(doc))
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    done = run("case", "plan", str(path), "--out", str(out), "--episodes", "100", check=False)
    assert done.returncode == 2
    assert (
        f"error: --out {str(out)!r} holds files matsmi did not write (notes.txt); matsmi writes "
        "only into a new or empty folder or one it wrote: choose another --out"
    ) in done.stderr
    assert not leeway.entry_dir(read_case(path)).exists()  # no drift started
    assert [p.name for p in out.iterdir()] == ["notes.txt"]
    done = run(
        "case", "plan", str(path), "--out", str(tmp_path / "x"), "--episodes", "205", check=False
    )
    assert done.returncode == 2 and "error: --episodes 205 is not allowed" in done.stderr
    assert not leeway.entry_dir(read_case(path)).exists()


# ------------------------------------------------------ evaluate / train / render --case


def test_evaluate_case_all_lists_the_iamsar_patterns_and_not_the_spiral(case_file):
    done = run("evaluate", "--case", str(case_file), "--policy", "all", "--episodes", "50")
    rows = [line.split("|")[1].strip() for line in done.stdout.splitlines()[2:]]
    assert {"expanding-square", "sector", "parallel-track", "optimized"} <= set(rows)
    assert "spiral" not in rows and "oracle (privileged)" in rows


def test_evaluate_case_refuses_more_episodes_than_held_out_particles(case_file):
    done = run("evaluate", "--case", str(case_file), "--policy", "sector", check=False)
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        "error: --episodes 1000 is not allowed: the case's 400 particles hold 204 held-out ones "
        "(the evaluation pool, about half of them), and each episode must meet a distinct one: "
        "give at most 204, or drift more particles\n"
    )


def test_evaluate_case_refuses_target_speed(case_file):
    done = run(
        "evaluate",
        "--case",
        str(case_file),
        "--policy",
        "sector",
        "--target-speed",
        "1",
        "--episodes",
        "50",
        check=False,
    )
    assert done.returncode == 2
    assert done.stderr.strip().endswith(
        "error: --case and --target-speed disagree: a case sets its own world (its drift "
        "ensemble, vehicles and window); give one or the other"
    )


def test_train_case_records_the_case_world_and_evaluate_case_scores_the_run(case_file, tmp_path):
    run_dir = tmp_path / "run"
    args = ("--algo", "mappo", "--episodes", "8", "--num-envs", "4", "--run-dir", str(run_dir))
    done = run("train", "--case", str(case_file), *args)
    assert "trained mappo for 8 episodes" in done.stdout
    drift = yaml.safe_load((run_dir / "config.yaml").read_text())["scenario"]["drift"]
    assert drift["drift"] == "particles" and drift["particles_path"].endswith("ensemble.nc")
    done = run("evaluate", "--case", str(case_file), "--policy", str(run_dir), "--episodes", "20")
    assert "| mappo (run) |" in done.stdout


def test_train_case_refuses_a_scenario_beside_it(case_file, tmp_path):
    args = ("--algo", "mappo", "--scenario", "pinger", "--run-dir", str(tmp_path / "run"))
    done = run("train", "--case", str(case_file), *args, check=False)
    assert (done.returncode, done.stdout) == (2, "") and not (tmp_path / "run").exists()
    assert done.stderr.strip().endswith(
        "error: --case and --scenario pinger disagree: a case sets its own world (its drift "
        "ensemble, vehicles and window); give one or the other"
    )


def test_render_case_writes_a_png(case_file, tmp_path):
    out = tmp_path / "x.png"
    run("render", "--case", str(case_file), "--policy", "parallel-track", "--out", str(out))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ------------------------------------------------------------------ a real drift, slow


@pytest.mark.slow
def test_case_plan_of_a_real_leeway_drift(cache, tmp_path):
    """400 PIW-1 particles drifted 3 h by OpenDrift on the MARACOOS map, a 1.5 h search."""
    doc = case_doc(seed=11)
    doc["datum"]["time"] = "2022-02-21T12:00:00Z"
    doc["search"] = {"start": "2022-02-21T13:30:00Z", "hours": 1.5}
    doc["vehicles"]["launch"] = {"lon": -72.5, "lat": 39.38}
    path = tmp_path / "real.yaml"
    path.write_text(yaml.safe_dump(doc))
    out = tmp_path / "out"
    done = run("case", "plan", str(path), "--out", str(out), "--episodes", "200")
    assert {p.name for p in out.iterdir()} == FILES | {MARKER}
    pos = json.loads((out / "pos.json").read_text())
    assert pos["pos"] == sorted(pos["pos"]) and 0.0 < pos["pos_final"] <= 1.0
    with (out / "routes.gpx").open() as fh:
        assert len(gpxpy.parse(fh).routes) == 3
    assert done.stdout.startswith("case grid, optimized: POS ")
