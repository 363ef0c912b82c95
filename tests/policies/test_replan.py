"""The closed-loop searcher of the pinger world: the plan made to hear the beacon until it is
heard, a belief that hearing and sonar misses update, and a receding-horizon choice never worse
than the plan on its own sample."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from world_helpers import assert_same_actions

from matsmi.config import load_scenario
from matsmi.errors import ConfigError
from matsmi.planning.routes import SearchPlan
from matsmi.policies.planners.replan import PingEvidence, Replan, choose, swept
from matsmi.policies.plans import PlanPolicy, listening_config, optimized_policy, plan_actions
from matsmi.policies.registry import make_policy, planner_names
from matsmi.sim import pinger
from matsmi.sim.futures import FutureSampler


def tiny_pinger(**overrides):
    beacon = {"pinger_range_m": 2000.0, "pinger_bearing_noise_deg": 10.0, **overrides}
    return load_scenario("tiny", **beacon)


def corner_plan(config) -> SearchPlan:
    """Each AUV flies from its corner to the centre of D and back (a plan with turns)."""
    e = config.env
    starts = np.asarray(e.starts(), dtype=np.float64)  # [N, 2]
    centre = np.full(2, e.area_m / 2)
    move = e.max_speed_mps * e.step_s
    routes = []
    for start in starts:
        steps = int(np.ceil(np.linalg.norm(centre - start) / move)) + 1
        routes.append(np.array([[steps, *centre], [2 * steps, *start]]))
    return SearchPlan(starts, tuple(routes), move, e.area_m)


def replan_for(config, num_envs: int) -> Replan:
    track_m = FutureSampler(config).planning_sample(0, 200).track_m
    plan, steps = corner_plan(config), config.env.max_steps
    actions, plan_m = plan_actions(plan, steps), plan.positions_m(steps + Replan.HORIZON_STEPS + 1)
    return Replan(config, actions, plan_m, track_m, num_envs, num_particles=200)


def test_replan_flies_the_plan_exactly_while_nothing_is_heard():
    # A beacon heard within metres only: the sonar finds the target first in every episode,
    # so replan must give the plan's own commands at every step of every episode.
    config = tiny_pinger(pinger_range_m=1.0)
    policies = [PlanPolicy(corner_plan(config), 16, config.env.max_steps), replan_for(config, 16)]

    def nothing_heard(worlds):
        assert not worlds[1].heard.any()

    assert_same_actions(config, policies, 16, 3, 3 * config.env.max_steps, nothing_heard)


def test_replan_starts_from_the_plan_made_to_hear_the_beacon():
    """Its open-loop start is the optimiser's plan for a disk of the hearing range, the plan of
    heard-is-found; the sonar it then searches with stays the world's."""
    config = tiny_pinger()
    listening = listening_config(config)
    assert (listening.env.sonar_range_m, config.env.sonar_range_m) == (2000.0, 1000.0)
    assert listening.replace(sonar_range_m=1000.0) == config
    policy = make_policy("replan", config, 4, 0)
    plan = optimized_policy(listening, 1, 0).plan
    np.testing.assert_array_equal(policy.actions, plan_actions(plan, config.env.max_steps))
    assert policy.range_m == 1000.0
    sonar_plan = optimized_policy(config, 1, 0).plan
    assert not np.array_equal(policy.actions, plan_actions(sonar_plan, config.env.max_steps))


def test_a_ping_rules_out_the_far_half_and_a_bearing_the_wrong_side():
    config = tiny_pinger()
    evidence = PingEvidence(config)
    auv = np.zeros((1, 4, 2))
    auv[0, 1:] = 1e6  # the other three far away: they hear nothing anywhere near
    heard = np.array([[True, False, False, False]])
    east, west, far = [1000.0, 0.0], [-1000.0, 0.0], [9000.0, 0.0]
    particles = np.array([[east, west, far]])
    lik = evidence.likelihood(auv, heard, np.array([[0.0, np.nan, np.nan, np.nan]]), particles)
    near = float(pinger.hear_probability(np.array(1000.0), config.env))
    sigma = pinger.bearing_noise_rad(config.env)
    assert lik[0, 0] == pytest.approx(near)  # heard due east, the bearing exact
    assert lik[0, 1] == pytest.approx(near * np.exp(-0.5 * (np.pi / sigma) ** 2))  # behind
    assert lik[0, 2] == 0.0  # beyond the beacon's reach: ruled out
    silent = evidence.likelihood(
        auv, np.zeros((1, 4), dtype=bool), np.full((1, 4), np.nan), particles
    )
    np.testing.assert_allclose(silent[0], [1.0 - near, 1.0 - near, 1.0])


def test_seeded_beliefs_lie_within_reach_of_the_auv_that_heard():
    """Seeded within the beacon's reach of the AUV that heard; a bearing thins the belief at
    once, and its resample-move spreads each survivor's copies by at most ``jitter_m``."""
    config = tiny_pinger()
    policy = replan_for(config, 2)
    own = np.array([[[1000.0, 1000.0], [5000.0, 1000.0], [1000.0, 5000.0], [5000.0, 5000.0]]] * 2)
    heard = np.array([[True, False, False, False], [False, False, False, True]])
    bearing = np.where(heard, np.pi / 4, np.nan)  # toward D's centre
    bearing[1, 3] = -3 * np.pi / 4
    policy._seed(np.arange(2), own, heard, bearing)
    now = policy.particles_m(np.arange(2), policy.steps[:2])  # [2, P, 2]
    reach = pinger.reach_m(config.env)
    alive = policy.weight > 0
    for env, hearer in ((0, own[0, 0]), (1, own[1, 3])):
        dist = np.hypot(*(now[env, alive[env]] - hearer).T)
        assert alive[env].any() and dist.max() <= reach + policy.jitter_m + 1e-6
    assert policy.closed.all()


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_the_choice_never_sweeps_fewer_particles_than_the_plan(seed):
    rng = np.random.default_rng(seed)
    k, n, c, h, q = 3, 4, 5, 6, 40
    tracks = rng.uniform(0, 6000, size=(k, n, c, h, 2))
    future = rng.uniform(0, 6000, size=(k, q, h, 2))
    choice, chosen, plan = choose(tracks, future, 1000.0)
    flown = tracks[np.arange(k)[:, None], np.arange(n)[None], choice]  # [K, N, h, 2]
    np.testing.assert_array_equal(swept(flown, future, 1000.0), chosen)
    np.testing.assert_array_equal(swept(tracks[:, :, -1], future, 1000.0), plan)
    assert (chosen >= plan).all()


def test_replan_needs_a_beacon_and_flies_only_where_one_is_heard():
    with pytest.raises(ConfigError, match="replan needs information before detection"):
        make_policy("replan", load_scenario("tiny"), 4, 0)
    assert "replan" not in planner_names(load_scenario("paper"))
    assert "replan" in planner_names(load_scenario("pinger"))


def test_systematic_resampling_picks_in_proportion_and_never_a_zero_weight():
    from matsmi.policies.planners.replan import systematic

    weight = np.array([[0.0, 1.0, 0.0, 3.0], [1.0, 1.0, 1.0, 1.0]])
    pick = systematic(weight, 8)
    assert np.bincount(pick[0], minlength=4).tolist() == [0, 2, 0, 6]
    assert np.bincount(pick[1], minlength=4).tolist() == [2, 2, 2, 2]


def test_a_thinned_belief_is_resampled_and_spread_about_its_survivors():
    config = tiny_pinger()
    policy = replan_for(config, 1)
    env = np.arange(1)
    policy.weight[0] = 0.0
    policy.weight[0, 7] = 2.0  # one survivor
    policy.closed[0] = True
    before = policy.particles_m(env, policy.steps[:1])[0, 7].copy()
    policy._rejuvenate(env, np.array([2.0]))
    now = policy.particles_m(env, policy.steps[:1])[0]  # [P, 2]
    assert (policy.shape[0] == policy.shape[0, 0]).all()  # every copy keeps the survivor's future
    assert np.hypot(*(now - before).T).max() <= policy.jitter_m + 1e-3
    assert policy.weight[0].sum() == pytest.approx(2.0)
