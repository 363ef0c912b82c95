"""Belief features (``observe_belief``): a summary of the undetected mass, by hand."""

import math

import numpy as np
import pytest

from matsmi.config import load_scenario
from matsmi.errors import ConfigError, DataError
from matsmi.sim import pinger
from matsmi.sim.belief import LEAVE_STEPS, BeliefMass
from matsmi.sim.world import World


def _still_track(points, steps=LEAVE_STEPS + 5):
    """[K, T+1, 2] futures standing at ``points`` [K, 2]."""
    return np.repeat(np.asarray(points, float)[:, None, :], steps + 1, axis=1)


def test_features_by_hand():
    # four futures in a 1 km square; the one at (900, 900) is detected; the one at (100, 500)
    # drifts out of D through x = 0 within the look-ahead
    track = _still_track([[100.0, 500.0], [300.0, 100.0], [500.0, 300.0], [900.0, 900.0]])
    track[0, LEAVE_STEPS:, 0] = -10.0
    belief = BeliefMass(track, num_envs=1, area_m=1000.0, sonar_range_m=50.0)
    belief.step(np.array([1]), np.array([[[900.0, 900.0]]]))
    got = belief.features(slice(None), np.array([1]), np.array([[[0.0, 0.0], [600.0, 0.0]]]))
    cx, cy = 300.0, 300.0  # centroid of the three alive futures
    sx = np.sqrt(((np.array([100.0, 300.0, 500.0]) - cx) ** 2).mean())
    sy = np.sqrt(((np.array([500.0, 100.0, 300.0]) - cy) ** 2).mean())
    want = np.array(
        [
            [0.3, 0.3, 0.75, 0.25, sx / 1000.0, sy / 1000.0],
            [-0.3, 0.3, 0.75, 0.25, sx / 1000.0, sy / 1000.0],
        ]
    )
    np.testing.assert_allclose(got[0], want, atol=1e-6)


def test_no_alive_future_gives_zero_mass_and_a_finite_summary():
    belief = BeliefMass(_still_track([[10.0, 10.0]]), num_envs=1, area_m=100.0, sonar_range_m=50.0)
    belief.step(np.array([1]), np.array([[[0.0, 0.0]]]))
    got = belief.features(slice(None), np.array([1]), np.zeros((1, 1, 2)))
    assert np.isfinite(got).all()
    np.testing.assert_allclose(got[0, 0, 2:], [0.0, 0.0, 0.0, 0.0])


def test_the_world_observes_belief_features_and_keeps_the_paper_reward():
    plain = World(load_scenario("tiny"), num_envs=8, seed=4)
    seen = World(load_scenario("tiny", observe_belief=True, belief_samples=32), num_envs=8, seed=4)
    assert seen.obs_dim == plain.obs_dim + 6
    assert seen.observations.names()[8:14] == [
        "belief_centroid_dx", "belief_centroid_dy", "belief_alive", "belief_leaving",
        "belief_spread_x", "belief_spread_y",
    ]  # fmt: skip
    a, b = plain.reset(4), seen.reset(4)
    np.testing.assert_array_equal(a, b[..., :8])
    np.testing.assert_array_equal(b[..., 10], 1.0)  # every future alive at the start
    rng = np.random.default_rng(1)
    for _ in range(50):
        act = rng.uniform(-1, 1, (8, 4, 2))
        oa, ra, *_ = plain.step(act)
        ob, rb, *_ = seen.step(act)
        np.testing.assert_array_equal(ra, rb)  # the features do not change the reward
        np.testing.assert_array_equal(oa, ob[..., :8])
        assert (ob[..., 10] <= 1.0).all() and (ob[..., 10] >= 0.0).all()


def test_sectors_by_hand():
    # the alive futures of test_features_by_hand, the one at (300, 100) weighed 1/2; agent 0
    # at the origin sees them at 78.7°, 18.4°, 31.0° (sectors 2, 0, 1), agent 1 at (600, 0)
    # at 135°, 161.6°, 108.4° (sectors 3, 4, 2)
    track = _still_track([[100.0, 500.0], [300.0, 100.0], [500.0, 300.0], [900.0, 900.0]])
    belief = BeliefMass(track, num_envs=1, area_m=1000.0, sonar_range_m=50.0)
    belief.step(np.array([1]), np.array([[[900.0, 900.0]]]))
    belief.weigh(np.array([[1.0, 0.5, 1.0, 1.0]]))
    got = belief.sectors(slice(None), np.array([1]), np.array([[[0.0, 0.0], [600.0, 0.0]]]))
    assert got.shape == (1, 2, 16)
    diagonal_m = math.sqrt(2.0) * 1000.0
    want = np.zeros((2, 16))
    for agent, sectors, offsets in (
        (0, (2, 0, 1), ((100.0, 500.0), (300.0, 100.0), (500.0, 300.0))),
        (1, (3, 4, 2), ((-500.0, 500.0), (-300.0, 100.0), (-100.0, 300.0))),
    ):
        for d, (dx, dy), w in zip(sectors, offsets, (1.0, 0.5, 1.0), strict=True):
            want[agent, d] = w / 2.5
            want[agent, 8 + d] = w / 2.5 * (1.0 - math.hypot(dx, dy) / diagonal_m)
    np.testing.assert_allclose(got[0], want, atol=1e-6)
    belief.step(np.array([2]), np.array([[[100.0, 500.0], [300.0, 100.0], [500.0, 300.0]]]))
    gone = belief.sectors(slice(None), np.array([2]), np.zeros((1, 1, 2)))
    np.testing.assert_array_equal(gone, 0.0)  # no alive future: no share anywhere


def test_the_pinger_world_observes_sectors_that_share_out_its_belief():
    config = PINGER.replace(observe_belief=True, observe_belief_sectors=True, belief_samples=64)
    world = World(config, num_envs=6, seed=3)
    plain = World(config.replace(observe_belief_sectors=False), num_envs=6, seed=3)
    names = world.observations.names()
    share = names.index("sector_share_0deg")
    assert names[share : share + 16] == [f"sector_share_{45 * d}deg" for d in range(8)] + [
        f"sector_near_{45 * d}deg" for d in range(8)
    ]
    assert world.obs_dim == plain.obs_dim + 16
    obs, other = world.reset(3), plain.reset(3)
    rng = np.random.default_rng(2)
    for _ in range(60):
        np.testing.assert_array_equal(np.delete(obs, np.s_[share : share + 16], axis=2), other)
        shares, near = obs[..., share : share + 8], obs[..., share + 8 : share + 16]
        alive = obs[..., names.index("belief_alive")] > 0
        np.testing.assert_allclose(shares.sum(axis=2), np.where(alive, 1.0, 0.0), atol=1e-5)
        assert (near >= 0.0).all() and (near <= shares + 1e-7).all()
        act = rng.uniform(-1, 1, (6, 4, 2))
        obs, other = world.step(act)[0], plain.step(act)[0]


def test_sectors_need_the_belief_features():
    with pytest.raises(
        ConfigError,
        match=r"observe_belief_sectors=True is not allowed: the sectors are of the belief "
        r"features' sample: set observe_belief=true too",
    ):
        load_scenario("pinger", observe_belief_sectors=True)


@pytest.mark.parametrize("choices", [None, [1, 3]])
def test_belief_features_at_autoreset_are_the_new_episode_s(choices):
    extra = {} if choices is None else {"target_speed_choices": choices}
    world = World(load_scenario("tiny", observe_belief=True, **extra), num_envs=6, seed=2)
    world.reset(2)
    rng = np.random.default_rng(0)
    for _ in range(45):  # past max_steps: every environment restarted at least once
        obs, *_ = world.step(rng.uniform(-1, 1, (6, 4, 2)))
        np.testing.assert_allclose(obs, world.observe(), rtol=1e-6)


# ------------------------------------------------------------------ evidence (the pinger)

PINGER = load_scenario("pinger", position_noise_m=0.0)


def test_a_ping_rules_out_the_far_half():
    # two futures within hearing of the AUV at the origin, two 15 km away: a ping heard there
    # leaves the near two, weighted by their hearing probabilities (bearing exactly east)
    e = PINGER.env
    points = [[1000.0, 0.0], [2500.0, 0.0], [15000.0, 0.0], [16000.0, 0.0]]
    belief = BeliefMass(_still_track(points), num_envs=1, area_m=20000.0, sonar_range_m=10.0)
    auv = np.zeros((1, 1, 2))
    futures = belief.positions(np.array([1]))
    np.testing.assert_array_equal(futures[0], points)
    lik = pinger.likelihood(auv, np.array([[True]]), np.array([[0.0]]), futures, e)
    p_near = pinger.hear_probability(np.array([1000.0, 2500.0]), e)
    np.testing.assert_allclose(lik[0], [*p_near, 0.0, 0.0])
    belief.weigh(lik)
    np.testing.assert_allclose(belief.weight[0], [1.0, p_near[1] / p_near[0], 0.0, 0.0])
    got = belief.features(slice(None), np.array([1]), auv)
    cx = (1000.0 * p_near[0] + 2500.0 * p_near[1]) / p_near.sum()
    np.testing.assert_allclose(got[0, 0, :3], [cx / 20000.0, 0.0, 1.0], atol=1e-6)


def test_silence_weighs_down_the_futures_the_auv_would_have_heard():
    e = PINGER.env
    belief = BeliefMass(_still_track([[500.0, 0.0], [9000.0, 0.0]]), 1, 20000.0, 10.0)
    futures = belief.positions(np.array([0]))
    lik = pinger.likelihood(
        np.zeros((1, 1, 2)), np.array([[False]]), np.full((1, 1), np.nan), futures, e
    )
    np.testing.assert_allclose(lik[0], [1.0 - pinger.hear_probability(np.array(500.0), e), 1.0])


def test_a_bearing_rules_out_the_futures_off_it():
    # heard at 1 km, bearing east with the preset's 10 degree noise: the future north of the AUV
    # is 9 standard deviations off it
    e = PINGER.env
    futures = np.array([[[1000.0, 0.0], [0.0, 1000.0]]])
    lik = pinger.likelihood(np.zeros((1, 1, 2)), np.array([[True]]), np.array([[0.0]]), futures, e)
    p = pinger.hear_probability(np.array(1000.0), e)
    sigma = math.radians(e.pinger_bearing_noise_deg)
    np.testing.assert_allclose(lik[0], [p, p * math.exp(-0.5 * (math.pi / 2 / sigma) ** 2)])


def test_evidence_against_every_alive_future_leaves_an_empty_finite_belief():
    belief = BeliefMass(_still_track([[500.0, 0.0], [900.0, 0.0]]), 2, 20000.0, 10.0)
    belief.weigh(np.array([[0.0, 0.0], [0.5, 0.25]]))
    np.testing.assert_allclose(belief.weight, [[0.0, 0.0], [1.0, 0.5]])
    got = belief.features(slice(None), np.array([0, 0]), np.zeros((2, 1, 2)))
    assert np.isfinite(got).all()
    np.testing.assert_allclose(got[0, 0, 2:4], [0.0, 0.0])
    belief.reset(np.array([0]))
    np.testing.assert_array_equal(belief.weight, [[1.0, 1.0], [1.0, 0.5]])


def _roll_pinger(world, steps, seed=0):
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        obs, *_ = world.step(rng.uniform(-1, 1, (world.num_envs, world.num_agents, 2)))
    return obs


def test_the_pinger_world_weighs_its_belief_by_what_the_auvs_heard():
    config = load_scenario("pinger", observe_belief=True, belief_samples=256)
    world = World(config, num_envs=64, seed=3)
    world.reset(0)
    reach = pinger.reach_m(config.env)
    checked = 0
    rng = np.random.default_rng(0)
    for _ in range(120):
        world.step(rng.uniform(-1, 1, (64, 4, 2)))
        futures = world.belief.positions(world.t, world.speed_class)  # [B, K, 2]
        for b, n in zip(*np.nonzero(world.heard), strict=True):
            far = np.hypot(*(futures[b] - world.pos_m[b, n]).T) > reach * (1 + 1e-6)
            assert (world.belief.weight[b, far] == 0.0).all()  # heard: none beyond reach
            checked += 1
    assert checked > 0
    assert (world.belief.weight >= 0.0).all()
    assert np.isin(world.belief.weight.max(axis=1), [0.0, 1.0]).all()  # rescaled to 1
    assert (world.belief.weight < 1.0).any()  # some silence or some ping weighed a future


def test_without_a_beacon_the_weights_stay_one():
    world = World(load_scenario("tiny", observe_belief=True, belief_samples=16), 4, seed=1)
    world.reset(0)
    _roll_pinger(world, 30)
    np.testing.assert_array_equal(world.belief.weight, 1.0)


def test_the_belief_weights_resume_from_the_world_state():
    config = load_scenario("pinger", observe_belief=True, belief_samples=64)
    a, b = World(config, num_envs=8, seed=5), World(config, num_envs=8, seed=5)
    a.reset(0)
    b.reset(0)
    _roll_pinger(a, 60)
    b.load_state_dict(a.state_dict())
    np.testing.assert_array_equal(b.belief.weight, a.belief.weight)
    np.testing.assert_array_equal(_roll_pinger(a, 20, seed=2), _roll_pinger(b, 20, seed=2))
    state = a.state_dict()
    del state["belief"]["weight"]
    with pytest.raises(DataError, match=r"belief state has no 'weight'"):
        b.load_state_dict(state)
