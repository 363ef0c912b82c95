"""The measured-currents world's belief sample: the prior's starts carried by the filter's
posterior mean current (src/matsmi/sim/current_belief.py; docs/worlds-currents.md)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from matsmi.config import load_scenario
from matsmi.errors import DataError
from matsmi.memory import world_parts
from matsmi.sim import rng
from matsmi.sim.belief import BeliefMass
from matsmi.sim.current_belief import CurrentBelief
from matsmi.sim.current_error import CurrentErrorFilter
from matsmi.sim.futures import FutureSampler
from matsmi.sim.world import World

MARACOOS = (
    Path(__file__).parents[2]
    / "src"
    / "matsmi"
    / "data"
    / "maracoos_hfradar_currents_2022-02-21T1200.nc"
)
K = 32


def _world(num_envs=4, seed=3, **overrides):
    config = load_scenario(
        "measured-currents",
        field_path=str(MARACOOS),
        observe_belief=True,
        belief_samples=K,
        **overrides,
    )
    world = World(config, num_envs, seed)
    return world, world.reset()


def _actions(num_envs, step):
    """Fixed pseudo-random commands, the same for every run of the test."""
    u = rng.uniform(0, np.arange(num_envs), rng.EPISODE, step, 8)
    return (2.0 * u - 1.0).reshape(num_envs, 4, 2)


def _positions(world):
    return np.stack([world.belief.x_now, world.belief.y_now], axis=2).astype(np.float64)


def test_the_measured_currents_world_moves_its_belief_and_the_others_do_not():
    world, _ = _world()
    assert isinstance(world.belief, CurrentBelief)
    pinger = World(load_scenario("pinger", observe_belief=True, belief_samples=K), 2, 3)
    assert type(pinger.belief) is BeliefMass
    # at the start every environment's futures stand at the prior's planning starts
    starts = FutureSampler(world.config).planning_sample(3, K, 1).track_m[:, 0]  # [K, 2]
    np.testing.assert_allclose(_positions(world), np.broadcast_to(starts, (4, K, 2)), atol=1e-3)


def test_a_step_moves_each_future_by_the_posterior_mean_current_plus_leeway():
    world, _ = _world()
    belief = world.belief
    before = _positions(world)  # [B, K, 2]
    mean = belief.filter.mean.copy()  # [B, M, 2]: the filter after the start's measurements
    world.step(_actions(4, 0))
    model = world.drift.error
    time_s = np.zeros(before.shape[:2])
    velocity = (
        world.drift.forecast_current(before, time_s)
        + model.error_at(mean[:, None], before)
        + world.drift.leeway_mps
    )
    np.testing.assert_allclose(_positions(world), before + 120.0 * velocity, atol=0.05)


def test_the_belief_is_a_function_of_the_measurements_alone():
    # a filter of its own, fed the measurements the observation shows, moves the same futures
    world, obs = _world(num_envs=3, seed=5)
    own = CurrentErrorFilter.for_world(world)
    names = world.observations.names()
    columns = [names.index(f"current_{c}_self") for c in ("east", "north")]
    scale = world.config.env.max_speed_mps

    def measured(o):
        return o[..., columns] * scale  # [B, N, 2]: unclipped here, currents below 2 m/s

    own.update(world.pos_m, measured(obs), np.zeros(3))
    expected = _positions(world)
    for step in range(12):
        velocity = own.current_mean(expected, np.full(3, step * 120.0)) + world.drift.leeway_mps
        expected = expected + 120.0 * velocity
        obs, *_ = world.step(_actions(3, step))
        own.predict()
        own.update(world.pos_m, measured(obs), world.t * 120.0)
    np.testing.assert_allclose(_positions(world), expected, atol=0.5)


def test_the_measured_current_is_closer_to_the_truth_than_the_forecast():
    world, _ = _world(num_envs=64, seed=1)
    for step in range(20):
        world.step(_actions(64, step))
    where = world.target_m[:, None, :]  # [B, 1, 2]
    time_s = world.t * 120.0
    truth = world.drift.current(where, np.broadcast_to(time_s[:, None], (64, 1)))
    forecast = world.drift.forecast_current(where, np.broadcast_to(time_s[:, None], (64, 1)))
    posterior = world.belief.filter.current_mean(where, time_s)

    def rms(x):
        return float(np.sqrt((x**2).sum(axis=-1).mean()))

    assert rms(posterior - truth) < 0.5 * rms(forecast - truth)


def test_a_new_episode_starts_from_the_prior_starts_and_the_prior_filter():
    world, _ = _world(num_envs=2, max_steps=6)
    starts = _positions(world).copy()
    for step in range(6):  # the sixth step truncates both episodes and starts new ones
        world.step(_actions(2, step))
    assert (world.t == 0).all()
    np.testing.assert_array_equal(_positions(world), starts)
    np.testing.assert_array_equal(world.belief.vx_mps, 0.0)
    fresh = CurrentErrorFilter.for_world(world)
    fresh.update(world.pos_m, world.current_measured_mps, np.zeros(2))
    np.testing.assert_allclose(world.belief.filter.mean, fresh.mean, atol=1e-9)
    np.testing.assert_allclose(world.belief.filter.cov, fresh.cov, atol=1e-9)
    assert (world.belief.alive).all()


def test_the_sonar_and_d_take_futures_out_and_the_features_say_so():
    world, _ = _world(num_envs=8, seed=2)
    for step in range(30):
        obs, *_ = world.step(_actions(8, step))
    names = world.observations.names()
    alive = obs[:, 0, names.index("belief_alive")]
    running = world.t > 0
    np.testing.assert_allclose(alive[running], world.belief.alive[running].mean(axis=1), atol=1e-6)
    assert world.belief.alive.sum() < 8 * K  # the AUVs swept some futures


def test_the_world_state_round_trip_continues_the_same_belief():
    world, _ = _world(num_envs=2, seed=8)
    for step in range(4):
        world.step(_actions(2, step))
    copy, _ = _world(num_envs=2, seed=0)
    copy.load_state_dict(world.state_dict())
    for step in range(4, 10):
        a, *_ = world.step(_actions(2, step))
        b, *_ = copy.step(_actions(2, step))
        np.testing.assert_array_equal(a, b)


def test_a_belief_state_without_the_moving_futures_is_refused():
    world, _ = _world(num_envs=2)
    state = world.belief.state_dict()
    del state["x_now"]
    with pytest.raises(DataError, match="belief state has no 'x_now' \\(not a measured-currents"):
        world.belief.load_state_dict(state)
    state = world.belief.state_dict()
    state["filter_cov"] = state["filter_cov"][:1]
    with pytest.raises(DataError, match=r"belief filter_cov of shape \(1, 2, 64, 64\), this world"):
        world.belief.load_state_dict(state)


def test_the_memory_estimate_counts_the_filter():
    config = load_scenario("measured-currents", observe_belief=True)
    size, _ = world_parts(config, 1024)["belief sample"]
    assert size >= 2 * 1024 * 2 * 64 * 64 * 8  # the covariances and the update's copy
