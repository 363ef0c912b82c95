"""Optimal search plans: the exact objective, the optimiser, plan files, flying a plan, the CLI.

The objective is checked on hand-built tracks and against the world itself: the POD a plan is
predicted to reach on a sample equals what the world reports when it runs the sample's own
episode ids with the plan flown open-loop."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from matsmi.cli import app
from matsmi.config import load_scenario
from matsmi.errors import ConfigError, DataError
from matsmi.planning.cache import cache_dir, cached_plan, draw_sample, plan_key, plan_scenario
from matsmi.planning.objective import NEVER, evaluate_plan, prepare_sample
from matsmi.planning.optimize import (
    OptimizerSettings,
    _best_predecessor,
    optimize_plan,
    patrol_positions,
    spiral_positions,
)
from matsmi.planning.plan_file import check_plan, load_plan, read_plan, save_plan
from matsmi.planning.routes import SearchPlan, fly_policy_routes, plan_from_positions
from matsmi.policies.planners.spiral import Spiral
from matsmi.policies.plans import PlanPolicy
from matsmi.sim.futures import FutureSampler, TargetFutures
from matsmi.sim.world import World

FORCING = Path(__file__).parents[2] / "src" / "matsmi" / "data"  # the shipped current fields

SMALL = OptimizerSettings(rounds=1, patrol_insets_m=(1500.0,))


def _futures(tracks_m: np.ndarray) -> TargetFutures:
    return TargetFutures(np.arange(len(tracks_m)), np.asarray(tracks_m, dtype=np.float64))


def _parked(config, steps: int) -> np.ndarray:
    """[steps + 1, N, 2] every AUV holding at its start."""
    return np.repeat(np.asarray(config.env.starts(), dtype=np.float64)[None], steps + 1, axis=0)


# ------------------------------------------------------------------ the objective
def test_a_track_crossing_a_route_is_found_at_the_step_it_comes_in_range():
    config = load_scenario("tiny", max_steps=20, position_noise_m=0.0)
    route = _parked(config, 20)
    route[:, 0] = [3000.0, 3000.0]  # AUV 0 waits at the centre from step 0
    t = np.arange(21)[:, None]
    # Comes in along y = 3000 at 200 m a step from x = 1000: 2000 m from the AUV at step 0,
    # exactly 1000 m (in range: inclusive) at step 5.
    crossing = np.concatenate([1000.0 + 200.0 * t, np.full_like(t, 3000.0)], axis=1)
    far = np.concatenate([np.full_like(t, 3000.0), np.full_like(t, 5900.0)], axis=1)
    sample = prepare_sample(config, _futures([crossing, far]), 0)
    outcome = evaluate_plan(sample, route)
    assert outcome.detection_step.tolist() == [5, NEVER]
    assert outcome.search_time.tolist() == [
        5,
        20,
    ]  # a failure counts max_steps (docs/design.md, "The world")
    assert outcome.pod == 0.5 and outcome.expected_search_time == 12.5
    assert outcome.pod_curve()[[4, 5, 20]].tolist() == [0.0, 0.5, 0.5]


def test_a_track_that_leaves_d_before_the_route_reaches_it_is_not_found():
    config = load_scenario("tiny", max_steps=30, position_noise_m=0.0)
    t = np.arange(31)[:, None]
    # Leaves D through x = 0 at step 3 and comes back inside at step 7.
    x = np.where(t < 7, 250.0 - 100.0 * t, 100.0 * (t - 7) + 50.0)
    track = np.concatenate([x, np.full_like(t, 3000.0)], axis=1)
    plan = _parked(config, 30)
    plan[10:, 0] = [500.0, 3000.0]  # AUV 0 sits on the track from step 10: too late
    sample = prepare_sample(config, _futures([track]), 0)
    assert sample.exit_step.tolist() == [3]
    assert evaluate_plan(sample, plan).detection_step.tolist() == [NEVER]
    plan[3:, 0] = [0.0, 3000.0]  # within range at the exit step: detection wins
    assert evaluate_plan(sample, plan).detection_step.tolist() == [3]


@pytest.mark.parametrize("sonar", ["disk", "sector_scan"])
def test_predicted_pod_equals_what_the_world_reports_on_the_samples_episodes(sonar):
    """The exact check of the objective against the simulator, position noise on."""
    config = load_scenario("tiny", sonar=sonar)
    futures = FutureSampler(config).planning_sample(3, 64)
    sample = prepare_sample(config, futures, 3)
    plan = plan_from_positions(spiral_positions(config), 480.0, config.env.area_m)
    outcome = evaluate_plan(sample, plan.positions_m(config.env.max_steps))
    found, search_time = _fly_episodes(config, plan, futures.episode_ids, seed=3)
    np.testing.assert_array_equal(found, outcome.found)
    np.testing.assert_array_equal(search_time, outcome.search_time)
    assert 0 < outcome.pod < 1


def _fly_episodes(config, plan: SearchPlan, ids: np.ndarray, seed: int):
    """(found, search_time) of the first episode of each id, the plan flown open-loop."""
    world = World(config, num_envs=len(ids), seed=seed)
    policy = PlanPolicy(plan, len(ids), config.env.max_steps)
    obs = world.reset(seed, episode_ids=ids)
    policy.reset(np.ones(len(ids), dtype=bool))
    found = np.zeros(len(ids), dtype=bool)
    search_time = np.zeros(len(ids), dtype=np.int64)
    running = np.ones(len(ids), dtype=bool)
    while running.any():
        obs, _, term, trunc, info = world.step(policy.act(obs))
        done = (term | trunc) & running
        found[done] = info["found"][done]
        search_time[done] = info["search_time"][done]
        running &= ~done
        policy.reset(term | trunc)
    return found, search_time


# ------------------------------------------------------------------ flying a plan
def test_a_plan_and_the_closed_loop_policy_flying_the_same_routes_give_identical_episodes():
    """Open loop equals closed loop: before a detection the observations carry nothing about
    the target, so a policy that reacts to them flies the same episodes as the plan."""
    config = load_scenario("tiny", position_noise_m=0.0, max_steps=60)
    plan = plan_from_positions(
        fly_policy_routes(Spiral(config, 1), config, 60), 480.0, config.env.area_m
    )
    runs = []
    for policy in (Spiral(config, 16), PlanPolicy(plan, 16, 60)):
        world = World(config, num_envs=16, seed=4)
        obs = world.reset(4)
        policy.reset(np.ones(16, dtype=bool))
        steps = []
        for _ in range(80):
            obs, reward, term, trunc, info = world.step(policy.act(obs))
            steps.append((world.final_pos_m.copy(), info["found"], info["search_time"], reward))
            policy.reset(term | trunc)
        runs.append(steps)
    for (pos_a, *rest_a), (pos_b, *rest_b) in zip(*runs, strict=True):
        np.testing.assert_allclose(pos_a, pos_b, rtol=0, atol=1e-6)  # waypoints round at 1e-9
        for x, y in zip(rest_a, rest_b, strict=True):
            np.testing.assert_array_equal(x, y)


def test_the_plan_is_flown_exactly_whatever_the_position_noise():
    config = load_scenario("tiny", position_noise_m=50.0)
    plan = plan_from_positions(patrol_positions(config, 1500.0), 480.0, config.env.area_m)
    world = World(config, num_envs=3, seed=0)
    policy = PlanPolicy(plan, 3, config.env.max_steps)
    obs = world.reset(0, episode_ids=np.array([10, 11, 12]))
    policy.reset(np.ones(3, dtype=bool))
    expected = plan.positions_m(config.env.max_steps)
    first = np.ones(3, dtype=bool)  # still in the first episode
    for t in range(1, 8):
        obs, _, term, trunc, _ = world.step(policy.act(obs))
        np.testing.assert_array_equal(
            world.final_pos_m[first], np.broadcast_to(expected[t], (3, 4, 2))[first]
        )
        first &= ~(term | trunc)
        policy.reset(term | trunc)
    with pytest.raises(ValueError, match="built for 3 environments, got observations of 2"):
        policy.act(obs[:2])


def test_routes_are_timed_waypoints_and_a_too_fast_leg_is_refused():
    config = load_scenario("tiny")
    positions = patrol_positions(config, 1500.0)
    plan = plan_from_positions(positions, 480.0, config.env.area_m)
    assert all(len(w) < 20 for w in plan.waypoints)  # straight legs are one waypoint each
    np.testing.assert_allclose(plan.positions_m(config.env.max_steps), positions, atol=1e-6)
    plan.check(config)
    fast = SearchPlan(plan.starts_m, (np.array([[1, 2000.0, 0.0]]), *plan.waypoints[1:]), 480, 6e3)
    with pytest.raises(DataError, match=r"route 0: the leg to waypoint 0 needs 2000.0 m a step"):
        fast.check(config)


# ------------------------------------------------------------------ the optimiser
def test_the_optimiser_never_returns_a_plan_worse_than_its_start_on_its_sample():
    config = load_scenario("tiny", target_speed=2.0)
    sample = draw_sample(config, 1, 0, 300)
    result = optimize_plan(config, sample, SMALL)
    spiral = evaluate_plan(sample, spiral_positions(config))
    assert result.outcome.score() >= result.start_outcome.score() >= spiral.score()
    again = evaluate_plan(sample, result.plan.positions_m(config.env.max_steps))
    assert again.score() == result.outcome.score()
    result.plan.check(config)  # inside D, within the speed, apart


def test_ascents_on_threads_give_the_plan_and_history_of_one_thread():
    """The two ascents run side by side; the result, and the record of every step in order,
    are those of running them one after the other."""
    config = load_scenario("tiny", target_speed=2.0)
    sample = draw_sample(config, 1, 0, 300)
    patrol = OptimizerSettings(rounds=1, patrol_insets_m=(500.0,))  # better than the spiral here
    one = optimize_plan(config, sample, patrol, threads=1)
    two = optimize_plan(config, sample, patrol, threads=2)
    np.testing.assert_array_equal(
        one.plan.positions_m(config.env.max_steps), two.plan.positions_m(config.env.max_steps)
    )
    assert one.history == two.history and one.start_name == two.start_name
    starts = [r["start"] for r in two.history if "round" in r]
    assert set(starts) == {"patrol 500 m", "spiral"}
    assert starts == sorted(starts, key=starts.index)  # each ascent's records together


def test_a_failing_ascent_stops_planning_on_every_thread():
    config = load_scenario("tiny", target_speed=2.0)
    sample = draw_sample(config, 1, 0, 300)
    seen = []

    def on_step(record):
        seen.append(record)
        raise KeyboardInterrupt  # what Ctrl-C raises in the thread that reports

    patrol = OptimizerSettings(rounds=1, patrol_insets_m=(500.0,))  # two ascents run
    with pytest.raises(KeyboardInterrupt):
        optimize_plan(config, sample, patrol, on_step=on_step, threads=2)
    assert len(seen) <= patrol.ascents  # each ascent stopped at its first route or before
    with pytest.raises(ConfigError, match=r"threads=0 is not allowed: must be an integer >= 1"):
        optimize_plan(config, sample, SMALL, threads=0)


@pytest.mark.parametrize("turn", [1, 2])
def test_the_dp_picks_the_best_predecessor_heading_and_the_first_of_equals(turn):
    """The DP's running maximum equals argmax over the stack of shifted, penalised values,
    ties (to the first shift) and -inf (forbidden nodes) included."""
    rng = np.random.default_rng(turn)
    value = rng.integers(0, 4, (8, 50)).astype(np.float32)  # few levels: many ties
    value[rng.random(value.shape) < 0.2] = -np.inf
    shifts = np.arange(-turn, turn + 1)
    cost = (np.abs(shifts) * 0.5).astype(np.float32)
    best, pick = _best_predecessor(value, shifts, cost)
    came = (np.arange(8)[None, :] + shifts[:, None]) % 8  # [D, M]
    options = value[came] - cost[:, None, None]  # [D, M, width]
    np.testing.assert_array_equal(pick, np.argmax(options, axis=0))
    np.testing.assert_array_equal(best, options.max(axis=0))
    # by hand: heading 0 from heading 7 (shift -1), heading 0 itself, or heading 1 (shift +1)
    one = np.full((8, 1), -np.inf, dtype=np.float32)
    one[7, 0], one[0, 0], one[1, 0] = 3.0, 2.5, 3.0
    best, pick = _best_predecessor(one, np.arange(-1, 2), np.float32([0.5, 0.0, 0.5]))
    assert (best[0, 0], pick[0, 0]) == (2.5, 0)  # 3 - 0.5 twice and 2.5: the first wins


def test_planning_refuses_what_it_cannot_fly():
    with pytest.raises(ConfigError, match=r"auv_in_current=true is not allowed for search plans"):
        plan_scenario(load_scenario("tiny", auv_in_current=True), samples=10, settings=SMALL)
    with pytest.raises(ConfigError, match=r"rounds=0 is not allowed: must be an integer >= 1"):
        OptimizerSettings(rounds=0)
    with pytest.raises(ConfigError, match=r"rounds=True is not allowed: must be an integer >= 1"):
        OptimizerSettings(rounds=True)
    with pytest.raises(ConfigError, match=r"turn_penalty=nan is not allowed: must be a finite"):
        OptimizerSettings(turn_penalty=float("nan"))
    with pytest.raises(ConfigError, match=r"min_speed_fraction=1.5 is not allowed: in \(0, 1\]"):
        OptimizerSettings(min_speed_fraction=1.5)
    with pytest.raises(ConfigError, match=r"samples=0 is not allowed: must be an integer >= 1"):
        plan_scenario(load_scenario("tiny"), samples=0, settings=SMALL)


# ------------------------------------------------------------------ plan files
@pytest.fixture(scope="module")
def tiny_plan(tmp_path_factory):
    config = load_scenario("tiny")
    plan_file = plan_scenario(config, samples=200, seed=0, settings=SMALL)
    path = save_plan(plan_file, tmp_path_factory.mktemp("plan") / "tiny.json")
    return config, plan_file, path


def test_a_plan_file_round_trips(tiny_plan):
    config, made, path = tiny_plan
    back, differences = load_plan(path, config)
    assert differences == []
    assert back.samples == 200 and back.seed == 0 and back.scenario == config.to_dict()
    for a, b in zip(made.plan.waypoints, back.plan.waypoints, strict=True):
        np.testing.assert_array_equal(a, b)
    steps = config.env.max_steps
    np.testing.assert_array_equal(made.plan.positions_m(steps), back.plan.positions_m(steps))
    doc = json.loads(path.read_text())
    assert len(doc["predicted"]["pod_curve"]) == steps + 1
    assert doc["predicted"]["pod"] == pytest.approx(doc["predicted"]["pod_curve"][-1], abs=1e-6)
    assert doc["predicted"]["on"] == "validation sample"
    assert doc["predicted"]["first_episode_id"] == (1 << 40) + 200  # after the optimisation
    assert doc["geojson"] is None  # library drift is placed at random: no lon/lat


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda text: text[: len(text) // 2], r"is corrupt: not valid JSON"),
        (lambda text: text.replace('"routes":', '"roads":'), r"is corrupt: it has no 'routes'"),
        (lambda text: text.replace('"seed": 0', '"seed": 7'), r"corrupt: its checksum does not"),
        (lambda text: "[]", r"is not a matsmi search plan"),
    ],
    ids=["truncated", "missing-key", "edited", "not-a-plan"],
)
def test_a_corrupt_plan_file_is_refused(tiny_plan, tmp_path, edit, message):
    _, _, path = tiny_plan
    bad = tmp_path / "bad.json"
    text = path.read_text()
    bad.write_text(edit(text))
    assert bad.read_text() != text
    with pytest.raises(DataError, match=message):
        read_plan(bad)


def test_a_plan_for_another_scenario_or_agent_count_is_refused(tiny_plan):
    _, made, _ = tiny_plan
    with pytest.raises(DataError, match=r"made for another scenario \('tiny'\): area_m=6000.0"):
        check_plan(made, load_scenario("paper"))
    three = load_scenario("tiny", num_agents=3, start_positions_m=[[0, 0], [6000, 0], [0, 6000]])
    with pytest.raises(DataError, match=r"made for num_agents=4, this scenario has num_agents=3"):
        check_plan(made, three)
    with pytest.raises(DataError, match=r"made for another scenario \('tiny'\): max_steps=40"):
        check_plan(made, load_scenario("tiny", max_steps=50))
    # Another drift is flown (how robustness is measured), and said so.
    assert check_plan(made, load_scenario("tiny", drift="synthetic")) == [
        "drift: 'library' -> 'synthetic'"
    ]
    # an edited scenario section that is not a mapping is bad input, refused in one line
    for name, value, kind in (("drift", None, "NoneType"), ("env", [1], "list")):
        edited = dataclasses.replace(made, scenario={**made.scenario, name: value})
        with pytest.raises(DataError, match=rf"its scenario's '{name}' is {kind}, not a mapping"):
            check_plan(edited, load_scenario("tiny"))
    assert check_plan(made, load_scenario("tiny", position_noise_m=0.0)) == []


def test_a_plan_for_a_geographic_current_field_carries_lon_lat_routes(data_dir):
    path = str(FORCING / "maracoos_hfradar_currents_2022-02-21T1200.nc")
    config = load_scenario("tiny", drift="field", field_path=path)
    plan_file = plan_scenario(config, samples=50, settings=SMALL)
    lines = plan_file.geojson["features"]
    assert [f["geometry"]["type"] for f in lines] == ["LineString"] * 4
    lonlat = np.array([c for f in lines for c in f["geometry"]["coordinates"]])
    assert (lonlat[:, 0] > -80).all() and (lonlat[:, 0] < -65).all()  # the Mid-Atlantic Bight
    assert (lonlat[:, 1] > 35).all() and (lonlat[:, 1] < 45).all()
    span_m = np.ptp(lonlat, axis=0) * [111e3 * np.cos(np.radians(lonlat[0, 1])), 111e3]
    assert (span_m < 6500).all() and (span_m > 2000).all()  # the tiny 6 km square


# ------------------------------------------------------------------ the cache and the CLI
def test_the_cache_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "a"))
    assert cache_dir() == tmp_path / "a"
    monkeypatch.delenv("MATSMI_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache_dir() == tmp_path / "xdg" / "matsmi"


def test_one_plan_serves_every_observation_and_reward_of_a_scenario():
    """The cache key leaves out what cannot change the plan, and keeps what can."""
    settings = OptimizerSettings()
    base = plan_key(load_scenario("tiny"), 100, 0, settings)
    for variant in (
        {"observation": "matsmi", "observe_step_fraction": True},
        {"position_noise_m": 0.0},
        {"reward": "belief"},
    ):
        assert plan_key(load_scenario("tiny", **variant), 100, 0, settings) == base, variant
    assert plan_key(load_scenario("tiny", target_speed=2.0), 100, 0, settings) != base
    assert plan_key(load_scenario("tiny", sonar_range_m=900.0), 100, 0, settings) != base


def test_cli_plan_then_fly_the_file(tmp_path):
    runner = CliRunner()
    out = tmp_path / "p.json"
    args = ["--scenario", "tiny", "--samples", "200", "--rounds", "1"]
    result = runner.invoke(app, ["plan", *args, "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "predicted on 200 validation futures: POD" in result.output
    result = runner.invoke(
        app, ["evaluate", "--policy", str(out), "--scenario", "tiny", "--episodes", "20"]
    )
    assert result.exit_code == 0, result.output
    assert "| plan p.json |" in result.output
    result = runner.invoke(
        app, ["evaluate", "--policy", str(out), "--scenario", "paper", "--episodes", "20"]
    )
    assert isinstance(result.exception, DataError)
    assert "made for another scenario ('tiny'): area_m=6000.0 in the plan, 20000.0 here" in str(
        result.exception
    )
    result = runner.invoke(app, ["plan", *args, "--out", str(tmp_path / "p.txt")])
    assert isinstance(result.exception, ConfigError)
    assert "the plan file must end in .json" in str(result.exception)


def test_cli_optimized_plans_once_then_reads_the_cache(monkeypatch, tmp_path):
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    import matsmi.planning.optimize as optimize

    monkeypatch.setattr(optimize, "OptimizerSettings", lambda: SMALL)  # a small budget
    runner = CliRunner()
    args = ["evaluate", "--policy", "optimized", "--scenario", "tiny", "--episodes", "10"]
    first = runner.invoke(app, args)
    assert first.exit_code == 0, first.output
    files = list((tmp_path / "cache" / "plans").glob("*.json"))
    assert len(files) == 1
    made = files[0].stat().st_mtime_ns
    import matsmi.planning.cache as cache

    def no_planning(*args, **kwargs):
        raise AssertionError("planned again instead of reading the cache")

    monkeypatch.setattr(cache, "plan_scenario", no_planning)
    second = runner.invoke(app, args)
    assert second.exit_code == 0, second.output
    assert files[0].stat().st_mtime_ns == made
    table = [line for line in first.output.splitlines() if line.startswith("| optimized |")]
    assert table and table == [
        line for line in second.output.splitlines() if line.startswith("| optimized |")
    ]
    plan, path, hit = cached_plan(load_scenario("tiny"), settings=SMALL)
    assert hit and path == files[0] and plan.samples == 20_000
