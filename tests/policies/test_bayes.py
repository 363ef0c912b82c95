"""The Bayesian (particle-belief) search planner: belief updates, zero belief, blindness to the
true target, staying inside D, and the scenarios it must run in."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from matsmi import make_world
from matsmi.config import load_scenario
from matsmi.errors import ConfigError
from matsmi.policies.planners.bayes import Bayes
from matsmi.policies.rollout import run_episodes
from matsmi.sim.futures import PLANNING_EPISODE_OFFSET, FutureSampler

FORCING = Path(__file__).parents[2] / "src" / "matsmi" / "data"  # the shipped current fields

L_M = 20_000.0


def _obs(auv_xy_m: np.ndarray, num_agents: int) -> np.ndarray:
    """Observations [B, N, 2N] whose own-position slots hold ``auv_xy_m`` [B, N, 2]."""
    obs = np.zeros((*auv_xy_m.shape[:2], 2 * num_agents), dtype=np.float32)
    obs[..., 0:2] = auv_xy_m / L_M
    return obs


def _complex(xy: np.ndarray) -> np.ndarray:
    return xy[..., 0] + 1j * xy[..., 1]


def _one_update(planner: Bayes, auv_xy_m: np.ndarray):
    """Run the t=0 act, then the act of step 1; return (positions at step 1, weights before)."""
    n = planner.num_agents
    planner.act(_obs(auv_xy_m, n))  # t = 0: no detection test has happened yet
    here = planner.positions(planner.t)  # [B, P] where the particles are at step 1
    before = planner.weight.copy()
    planner.act(_obs(auv_xy_m, n))
    return here, before


@pytest.mark.parametrize("sonar", ["disk", "sector_scan"])
def test_belief_loses_mass_only_where_the_auvs_searched(sonar):
    config = load_scenario("paper", sonar=sonar)
    planner = Bayes(config, 3, seed=1, num_particles=1500)
    auv = np.array([[[4_000.0, 4_000.0], [16_000, 4_000], [4_000, 16_000], [16_000, 16_000]]] * 3)
    here, before = _one_update(planner, auv)
    after = planner.weight
    np.testing.assert_allclose(after.sum(axis=1), 1.0, rtol=1e-12)
    dist = np.abs(here[:, :, None] - _complex(auv)[:, None, :]).min(axis=2)  # [B, P]
    inside = (here.real > 0) & (here.real < L_M) & (here.imag > 0) & (here.imag < L_M)
    far = (dist > 1_000 + 4 * 20) & inside
    near = dist < 1_000 - 3 * 20
    assert far.sum() > 1000 and near.sum() > 10
    # Far from every AUV the weights keep their ratios: one normalising factor per env.
    for b in range(3):
        ratio = after[b, far[b]] / before[b, far[b]]
        np.testing.assert_allclose(ratio, ratio[0], rtol=1e-9)
        if sonar == "disk":
            assert (after[b, near[b]] == 0).all()
        else:  # the beam sweeps 270 of 360 degrees: a quarter of the mass in range stays
            kept = after[b, near[b]] / before[b, near[b]]
            np.testing.assert_allclose(kept, 0.25 * ratio[0], rtol=1e-5)
    assert (after[~inside] == 0).all()


def test_belief_sums_to_one_after_every_update_of_a_run():
    world = make_world(4, seed=3)
    planner = Bayes(world.config, 4, seed=3, num_particles=600, plan_particles=200)
    obs = world.reset(3)
    for _ in range(120):
        obs, _, term, trunc, _ = world.step(planner.act(obs))
        np.testing.assert_allclose(planner.weight.sum(axis=1), 1.0, rtol=1e-9)
        assert np.isfinite(planner.weight).all() and (planner.weight >= 0).all()
        planner.reset(term | trunc)


def test_all_zero_belief_is_redrawn_without_warnings():
    config = load_scenario("paper")
    planner = Bayes(config, 2, seed=0, num_particles=800)
    auv = np.array([[[9_000.0, 9_000.0], [11_000, 9_000], [9_000, 11_000], [11_000, 11_000]]] * 2)
    obs = _obs(auv, 4)
    for _ in range(5):
        planner.act(obs)
    planner.mass[0] = 0.0  # every particle explained away in env 0
    planner.total[0] = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with np.errstate(all="raise"):
            actions = planner.act(obs)
    assert planner.redraws.tolist() == [1, 0]
    assert np.isfinite(planner.weight).all() and np.isfinite(actions).all()
    np.testing.assert_allclose(planner.weight.sum(axis=1), 1.0)
    # The new belief sits in D, outside the cells just searched around the AUVs.
    now = planner.positions(planner.t - 1)[0][planner.weight[0] > 0]
    assert len(now) > 100
    assert ((now.real >= 0) & (now.real <= L_M) & (now.imag >= 0) & (now.imag <= L_M)).all()
    assert (np.abs(now[:, None] - _complex(auv[0])[None]).min(axis=1) > 500).all()


def _retarget(world, window: int, angle_rad: float, start_m: tuple[float, float]) -> None:
    """Give env 0 of ``world`` another true target (start, drift window and rotation)."""
    world.drift.window[0] = window
    world.drift.cos[0], world.drift.sin[0] = np.cos(angle_rad), np.sin(angle_rad)
    world.drift.origin_m[0] = start_m
    world.target_m[0] = start_m


def test_true_target_does_not_change_the_actions_until_detection():
    worlds = [make_world(1, seed=5), make_world(1, seed=5)]
    planners = [Bayes(w.config, 1, seed=2, num_particles=800) for w in worlds]
    obs = [w.reset(5) for w in worlds]
    _retarget(worlds[0], 10, 0.3, (9_000.0, 10_000.0))
    _retarget(worlds[1], 700, 2.5, (11_000.0, 9_000.0))
    compared = 0
    for _ in range(200):
        actions = [p.act(o) for p, o in zip(planners, obs, strict=True)]
        np.testing.assert_array_equal(actions[0], actions[1])
        compared += 1
        steps = [w.step(a) for w, a in zip(worlds, actions, strict=True)]
        if any(s[2][0] or s[3][0] for s in steps):  # detection or the target left D
            break
        obs = [s[0] for s in steps]
    assert compared >= 15
    assert not np.array_equal(worlds[0].target_m, worlds[1].target_m)


def test_same_seed_same_actions():
    world = make_world(3, seed=0)
    obs = world.reset(0)
    a = Bayes(world.config, 3, seed=7, num_particles=500).act(obs)
    b = Bayes(world.config, 3, seed=7, num_particles=500).act(obs)
    np.testing.assert_array_equal(a, b)


def test_an_episode_is_flown_the_same_in_any_batch():
    """No draw of the planner depends on the batch: episodes 0..5 flown one at a time, three
    and six at a time give the same outcomes, step for step."""
    config = load_scenario("paper", target_speed=2.0)
    outcomes = []
    for num_envs in (1, 3, 6):
        world = make_world(num_envs, seed=11, target_speed=2.0)
        planner = Bayes(config, num_envs, seed=11, num_particles=500, plan_particles=128)
        records = run_episodes(world, planner, 6, seed=11, track=range(6))
        outcomes.append(records)
    for other in outcomes[1:]:
        np.testing.assert_array_equal(other.search_time, outcomes[0].search_time)
        for k in range(6):
            np.testing.assert_array_equal(other.tracks[k].auv_m, outcomes[0].tracks[k].auv_m)


def test_keeps_the_auvs_inside_d_with_finite_bounded_actions():
    world = make_world(8, seed=1)
    planner = Bayes(world.config, 8, seed=1, num_particles=500, plan_particles=200)
    obs = world.reset(1)
    for _ in range(150):
        actions = planner.act(obs)
        assert actions.shape == (8, 4, 2)
        assert np.isfinite(actions).all() and (np.abs(actions) <= 1.0).all()
        obs, _, term, trunc, info = world.step(actions)
        assert not info["wall_bump"].any()
        planner.reset(term | trunc)


@pytest.mark.parametrize("num_envs", [1, 8])
@pytest.mark.parametrize(
    "overrides",
    [{}, {"sonar": "sector_scan"}, {"drift": "synthetic"}],
    ids=["library-disk", "sector-scan", "synthetic"],
)
def test_runs_whole_episodes(num_envs, overrides):
    world = make_world(num_envs, "tiny", seed=0, **overrides)
    planner = Bayes(world.config, num_envs, seed=0, num_particles=300, plan_particles=100)
    records = run_episodes(world, planner, max(2, num_envs), seed=0)
    assert records.found.shape == (max(2, num_envs),)
    assert (records.search_time >= 1).all() and (records.search_time <= 40).all()


def test_field_drift_runs(data_dir):
    path = str(FORCING / "maracoos_hfradar_currents_2022-02-21T1200.nc")
    world = make_world(2, drift="field", field_path=path, max_steps=30, seed=0)
    planner = Bayes(world.config, 2, seed=0, num_particles=300, plan_particles=100)
    obs = world.reset(0)
    for _ in range(30):
        actions = planner.act(obs)
        assert np.isfinite(actions).all()
        obs, _, term, trunc, _ = world.step(actions)
        planner.reset(term | trunc)
    np.testing.assert_allclose(planner.weight.sum(axis=1), 1.0)


@pytest.mark.parametrize("drift", ["library", "synthetic"])
def test_particles_are_the_shared_samplers_futures_never_an_evaluated_episode(drift):
    config = load_scenario("tiny", drift=drift)
    planner = Bayes(config, 2, seed=4, num_particles=50)
    assert planner.particle_ids.min() >= PLANNING_EPISODE_OFFSET
    futures = FutureSampler(config).sample(4, planner.particle_ids)
    expected = futures.track_m[..., 0] + 1j * futures.track_m[..., 1]  # [P, T+1]
    np.testing.assert_allclose(planner.track_m.T, expected, rtol=0, atol=1e-2)


@pytest.mark.parametrize("sonar", ["disk", "sector_scan"])
def test_update_reads_only_the_particles_near_the_auvs_and_misses_none(sonar):
    """The bucketed update equals the miss probability computed against every particle."""
    config = load_scenario("paper", sonar=sonar)
    planner = Bayes(config, 2, seed=2, num_particles=3000)
    rng = np.random.default_rng(0)
    auv = rng.uniform(0, L_M, (2, 4, 2))
    auv[0, 1] = auv[0, 0] + [300.0, 0.0]  # two AUVs close together: a particle near both
    here, before = _one_update(planner, auv)
    expected = before * planner.miss_probability(here, _complex(auv).astype(np.complex64))
    expected *= planner.inside[1]
    expected /= expected.sum(axis=1, keepdims=True)
    assert (expected < before / before.sum(axis=1, keepdims=True) * 0.99).sum() > 50
    np.testing.assert_allclose(planner.weight, expected, rtol=1e-4, atol=1e-12)


def test_bad_arguments_are_refused():
    config = load_scenario("paper")
    with pytest.raises(
        ConfigError, match=r"num_particles=0 is not allowed: must be an integer >= 1"
    ):
        Bayes(config, 1, num_particles=0)
    with pytest.raises(ConfigError, match="bearing_bins=64 must be a multiple of headings"):
        Bayes(config, 1, headings=12, bearing_bins=64)


class _NearOnly:
    """A hand-built likelihood: "a ping that rules out the far half": factor 0 on particles
    farther than ``reach_m`` from every AUV, 1 on the others. Records its arguments."""

    def __init__(self, reach_m: float) -> None:
        self.reach_m = reach_m
        self.calls: list[tuple[np.ndarray, ...]] = []

    def __call__(self, observations, auv_m, particle_m, t):
        self.calls.append((observations.copy(), auv_m.copy(), particle_m.copy(), t.copy()))
        gap = np.linalg.norm(particle_m[:, :, None, :] - auv_m[:, None, :, :], axis=3)
        return (gap.min(axis=2) <= self.reach_m).astype(float)  # [K, P]


class _Ones:
    """A likelihood that ignores the observations: every factor 1."""

    def __init__(self) -> None:
        self.calls = 0

    def __call__(self, observations, auv_m, particle_m, t):
        self.calls += 1
        return np.ones(particle_m.shape[:2])


def test_a_ping_that_rules_out_the_far_half_leaves_only_the_near_particles():
    config = load_scenario("paper")  # disk sonar, 1 km
    ping = _NearOnly(reach_m=5_000.0)
    planner = Bayes(config, 2, seed=1, num_particles=1500, likelihoods=[ping])
    auv = np.array([[[4_000.0, 4_000.0], [6_000, 4_000], [4_000, 6_000], [6_000, 6_000]]] * 2)
    here, before = _one_update(planner, auv)
    after = planner.weight
    # The hook ran once, at step 1 (no step was taken before the t = 0 act), with the
    # observations, the observed positions in metres and the particles where they are now.
    assert len(ping.calls) == 1
    obs, auv_m, particle_m, t = ping.calls[0]
    np.testing.assert_array_equal(obs, _obs(auv, 4))
    np.testing.assert_allclose(auv_m, auv, atol=1e-2)
    assert particle_m.shape == (2, 1500, 2) and t.tolist() == [1, 1]
    np.testing.assert_allclose(particle_m[..., 0] + 1j * particle_m[..., 1], here, atol=1e-9)
    dist = np.abs(here[:, :, None] - _complex(auv)[:, None, :]).min(axis=2)  # [B, P]
    inside = (here.real > 0) & (here.real < L_M) & (here.imag > 0) & (here.imag < L_M)
    far = dist > 5_000.0
    kept = (dist <= 5_000.0) & (dist > 1_000 + 4 * 20) & inside  # outside the sonar's reach
    assert far.sum() > 1000 and kept.sum() > 100
    assert (after[far] == 0).all()
    np.testing.assert_allclose(after.sum(axis=1), 1.0, rtol=1e-12)
    for b in range(2):  # the near ones keep their ratios: one normalising factor
        ratio = after[b, kept[b]] / before[b, kept[b]]
        np.testing.assert_allclose(ratio, ratio[0], rtol=1e-9)
        assert ratio[0] > 1.0 / 0.4  # the far ones held more than 60 % of the mass


def test_a_likelihood_that_rules_out_everything_redraws_the_belief():
    config = load_scenario("paper")
    planner = Bayes(config, 1, seed=1, num_particles=500, likelihoods=[_NearOnly(-1.0)])
    auv = np.array([[[9_000.0, 9_000.0], [11_000, 9_000], [9_000, 11_000], [11_000, 11_000]]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with np.errstate(all="raise"):
            _one_update(planner, auv)
    assert planner.redraws.tolist() == [1]
    np.testing.assert_allclose(planner.weight.sum(axis=1), 1.0)


@pytest.mark.parametrize("sonar", ["disk", "sector_scan"])
def test_a_likelihood_of_all_ones_leaves_every_action_of_every_episode_unchanged(sonar):
    """The closed-loop belief that ignores its measurements flies bayes's plan exactly."""
    worlds = [make_world(6, seed=9, sonar=sonar), make_world(6, seed=9, sonar=sonar)]
    ones = _Ones()
    planners = [
        Bayes(worlds[0].config, 6, seed=9, num_particles=800),
        Bayes(worlds[1].config, 6, seed=9, num_particles=800, likelihoods=[ones]),
    ]
    obs = [w.reset(9) for w in worlds]
    episodes = 0
    for _ in range(250):
        actions = [p.act(o) for p, o in zip(planners, obs, strict=True)]
        np.testing.assert_array_equal(actions[0], actions[1])
        np.testing.assert_array_equal(planners[0].mass, planners[1].mass)
        steps = [w.step(a) for w, a in zip(worlds, actions, strict=True)]
        done = [s[2] | s[3] for s in steps]
        np.testing.assert_array_equal(done[0], done[1])
        for p, d in zip(planners, done, strict=True):
            p.reset(d)
        episodes += int(done[0].sum())
        obs = [s[0] for s in steps]
    assert ones.calls > 200 and episodes >= 12


def test_bad_likelihood_factors_are_refused():
    config = load_scenario("paper")
    auv = np.full((1, 4, 2), 10_000.0)

    def halves(observations, auv_m, particle_m, t):
        return np.ones(particle_m.shape[:2])[:, ::2]

    def above_one(observations, auv_m, particle_m, t):
        return np.full(particle_m.shape[:2], 1.5)

    def nan(observations, auv_m, particle_m, t):
        return np.full(particle_m.shape[:2], np.nan)

    with pytest.raises(ValueError, match=r"returned shape \(1, 50\), expected \(1, 100\)"):
        _one_update(Bayes(config, 1, num_particles=100, likelihoods=[halves]), auv)
    for bad in (above_one, nan):
        planner = Bayes(config, 1, num_particles=100, likelihoods=[bad])
        with pytest.raises(
            ValueError, match=r"a factor outside \[0, 1\]: it must be a probability"
        ):
            _one_update(planner, auv)
    planner = Bayes(config, 1, num_particles=100, likelihoods=[above_one])
    with pytest.raises(ValueError, match="update needs the observations when likelihoods are set"):
        planner.update(_complex(auv).astype(np.complex64), np.ones(1, dtype=bool))


class _Fixed:
    """A likelihood returning given factors [K, P]."""

    def __init__(self, factor: np.ndarray) -> None:
        self.factor = factor

    def __call__(self, observations, auv_m, particle_m, t):
        return self.factor


@settings(max_examples=15, deadline=None)
@given(
    factor=st.lists(
        st.one_of(st.just(0.0), st.just(1.0), st.floats(0.0, 1.0)), min_size=400, max_size=400
    ),
    x_m=st.floats(1_000.0, 19_000.0),
)
def test_evidence_is_bayes_rule_on_top_of_the_negative_information(factor, x_m):
    """Any factors in [0, 1]: the weights become prior x miss x inside D x factor, normalised,
    or, when that is zero everywhere, a fresh belief summing to one.

    Compared per particle before normalising: the positions are float32 (2 mm apart at 20 km)
    and a miss factor falls by 0.4 / noise_m = 0.02 a metre at the sonar's edge, so the
    planner's factors and this test's, computed from the same float32 positions by other
    operations, differ by up to about 1e-4 of the particle's mass. Normalised, that difference
    is divided by the total, which factors near zero everywhere make as small as they like."""
    config = load_scenario("paper")
    factor = np.array(factor).reshape(2, 200)
    planner = Bayes(config, 2, seed=3, num_particles=200, likelihoods=[_Fixed(factor)])
    auv = np.array([[[x_m, 5_000.0], [x_m, 9_000], [x_m, 13_000], [x_m, 17_000]]] * 2)
    planner.act(_obs(auv, 4))  # t = 0: no detection test has happened yet
    here = planner.positions(planner.t)  # [B, P] where the particles are at step 1
    before = planner.mass.copy()  # [B, P] unnormalised
    planner.act(_obs(auv, 4))
    expected = before * planner.miss_probability(here, _complex(auv).astype(np.complex64))
    expected *= planner.inside[1] * factor
    assert np.isfinite(planner.weight).all()
    np.testing.assert_allclose(planner.weight.sum(axis=1), 1.0, rtol=1e-9)
    live = expected.sum(axis=1) > 0
    error = np.abs(planner.mass - expected)[live]
    assert (error <= 1e-4 * before[live]).all(), error.max()
