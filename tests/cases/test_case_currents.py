"""The measured currents in a search case (docs/worlds-currents.md, "In a search case"): the
case's currents file as the forecast in D's frame (sim.particles.case_forecast), the target
displaced from its particle's track by the episode's error, the AUVs' measurements, what a
planner knows (KnownCurrents.carried_mps) and the closed-loop searchers flying it, the
shifted plan (matsmi.policies.planners.shifted_plan) among them.

The world is the hand-written grid case of tests/case_helpers.py (its tracks known exactly) on
the shipped MARACOOS map, planted in the drift cache: no OpenDrift is needed."""

from __future__ import annotations

import numpy as np
import pytest
from case_helpers import DATA, MARACOOS, case_doc, plant

from matsmi.cases.case_file import case_from_dict
from matsmi.cases.scenario import case_world, forecast_settings, world_m
from matsmi.config import load_scenario
from matsmi.errors import ConfigError
from matsmi.ocean.projection import local_m_to_lonlat
from matsmi.policies.plans import shifted_plan_policy
from matsmi.policies.registry import make_policy, planner_names
from matsmi.sim.current_error import KnownCurrents, true_lead_displacement_m
from matsmi.sim.drift import make_drift
from matsmi.sim.futures import PLANNING_EPISODE_OFFSET, FutureSampler
from matsmi.sim.world import World


def _case():
    case = case_from_dict(case_doc(), "case.yaml", DATA)
    plant(case)
    return case


@pytest.fixture(scope="module")
def measured(cache):
    """The grid case with the measured currents: the file's own error maps."""
    return case_world(_case(), progress=False, current_error=True, measure_currents=True).config


@pytest.fixture(scope="module")
def plain(cache):
    return case_world(_case(), progress=False).config


def test_the_case_sets_its_currents_file_as_the_forecast(measured, plain):
    assert measured.drift.field_path == "src/matsmi/data/" + MARACOOS.name  # found anywhere
    assert measured.drift.field_file() == MARACOOS
    assert measured.drift.field_u_var is None and measured.drift.field_angle_var is None
    assert plain.drift.field_path is None  # no forecast without current_error
    assert forecast_settings(_case()) == {
        "field_path": measured.drift.field_path,
        "current_error_lead_s": 7200.0,  # the datum at 12:00, the search from 14:00
    }


def test_case_worlds_share_one_reading_of_their_files(measured):
    """Two worlds of the case (other seeds, other batch sizes) share the tracks, the forecast
    and the error maps, read once per process (matsmi.sim.file_cache)."""
    first, second = World(measured, num_envs=2, seed=0).drift, World(measured, 3, seed=1).drift
    assert first.lead_steps > 0
    assert first.tracks_m is second.tracks_m and first.lead_tracks_m is second.lead_tracks_m
    assert first.forecast_field.u_mps is second.forecast_field.u_mps
    assert not first.tracks_m.flags.writeable


def test_a_roms_forecast_reads_the_surface_u_v_and_the_grid_angle(cache):
    doc = case_doc()
    doc["currents"] = str(DATA / "nordic4km_roms_currents_2016-02.nc")
    case = case_from_dict(doc, "case.yaml", DATA)
    settings = forecast_settings(case)
    assert (settings["field_u_var"], settings["field_v_var"]) == ("u", "v")
    assert settings["field_angle_var"] == "angle"


def test_a_case_of_two_currents_files_is_refused(cache):
    doc = case_doc()
    doc["currents"] = [str(MARACOOS), str(MARACOOS)]
    case = case_from_dict(doc, "case.yaml", DATA)
    with pytest.raises(ConfigError, match="has 2 currents files: current_error reads one"):
        forecast_settings(case)


def test_the_forecast_at_a_grid_node_is_the_files_value_there(measured):
    """A node of the file's grid, taken to lon/lat by the file's plane and into D's frame by
    the case's: the forecast there is the file's value, whatever the two reference points."""
    from matsmi.sim.file_cache import read_field

    drift = make_drift(measured, 1, 0)
    d = measured.drift
    f = read_field(d.field_file(), **d.field_options())  # the file on its own grid
    ref = f.provenance["reference_lonlat_deg"]
    j, i = np.argwhere(f.valid)[len(np.argwhere(f.valid)) // 2]
    lonlat = local_m_to_lonlat(np.array([f.x_m[i], f.y_m[j]]), *ref)
    pos = world_m(lonlat, measured.drift.particles_center_lonlat, measured.env.area_m)
    got = drift.forecast_current(pos[None], np.zeros(1))[0]
    np.testing.assert_allclose(got, [f.u_mps[0, j, i], f.v_mps[0, j, i]], rtol=0, atol=1e-9)


def test_with_no_error_the_target_follows_its_particle_exactly(cache, plain):
    quiet = case_world(
        _case(),
        progress=False,
        current_error=True,
        measure_currents=True,
        current_error_std_mps=0.0,
    ).config
    ids = np.arange(12)
    a = FutureSampler(quiet).sample(3, ids).track_m
    b = FutureSampler(plain).sample(3, ids).track_m
    np.testing.assert_array_equal(a, b)


def test_the_first_step_displaces_the_target_by_the_error_at_its_start(measured, plain):
    """Step 1: the target starts on its track, so the forecast's shear is 0 and it moves by
    its track's step plus step_s times the error a(1) at its start (module docstring); no
    lead, so a(0) is the episode's first draw."""
    measured = measured.replace(current_error_lead_s=0.0)
    ids = np.arange(5)
    drift = make_drift(measured, len(ids), 4)
    start = drift.target_starts(ids, measured.env.area_m)
    drift.reset(np.arange(len(ids)), ids, start)
    a1 = drift.error.advance(drift.error.initial(4, ids), 4, ids, np.ones(len(ids), np.int64))
    moved = drift.step(np.ones(len(ids), np.int64), start, ids)
    track = FutureSampler(plain).sample(4, ids, 1).track_m[:, 1]
    error = drift.error.error_at(a1, start)  # [5, 2]
    np.testing.assert_allclose(moved, track + measured.env.step_s * error, rtol=0, atol=1e-6)
    assert np.abs(moved - track).max() > 1.0  # the error moves it by metres, not nothing


def test_the_truth_leaves_the_forecast_tracks(measured, plain):
    ids = np.arange(50)
    window = FutureSampler(measured.replace(current_error_lead_s=0.0)).sample(7, ids).track_m
    b = FutureSampler(plain).sample(7, ids).track_m
    gap_m = np.hypot(*(window[:, -1] - b[:, -1]).T)
    assert gap_m.mean() > 50.0  # 1.5 h at a 0.1 m/s error: hundreds of metres
    np.testing.assert_array_equal(window[:, 0], b[:, 0])  # no lead: it starts at the start
    led = FutureSampler(measured).sample(7, ids).track_m  # 2 h of error before the start
    lead_m = np.hypot(*(led[:, 0] - b[:, 0]).T)
    assert lead_m.mean() > 50.0


def test_one_lead_step_moves_the_start_by_the_error_of_a0_at_the_lead_track(measured, plain):
    """A lead of one step: a(0) is a(-1) = N(0, I) advanced by a CURRENT_LEAD innovation, the
    start moves by step_s times the error a(0) at the particle's position one step before the
    search start, and the episode's first step runs on from that a(0)."""
    from matsmi.sim import rng

    dt = measured.env.step_s
    one = measured.replace(current_error_lead_s=dt)
    ids = np.arange(4)
    drift = make_drift(one, len(ids), 3)
    start = drift.target_starts(ids, one.env.area_m)
    a0 = drift.error.advance(drift.error.initial(3, ids), 3, ids, 1, rng.CURRENT_LEAD)
    before = drift.lead_tracks_m[drift.particles_of(ids), 0].astype(np.float64)
    track = FutureSampler(plain).sample(3, ids, 1).track_m[:, 0]
    want = track + dt * drift.error.error_at(a0, before)
    np.testing.assert_allclose(start, want, rtol=0, atol=1e-6)
    drift.reset(np.arange(len(ids)), ids, start)
    np.testing.assert_array_equal(drift.coeffs, a0)
    np.testing.assert_allclose(drift.lead_displacement_m, want - track, rtol=0, atol=1e-6)


def test_the_lead_is_a_search_cases_and_read_only_with_current_error(measured, plain):
    with pytest.raises(ConfigError, match=r"only drift=particles \(a search case\) has a time"):
        load_scenario("measured-currents", current_error_lead_s=600.0)
    with pytest.raises(ConfigError, match="only current_error=true reads it"):
        plain.replace(current_error_lead_s=600.0)
    with pytest.raises(
        ConfigError,
        match=r"current_error_lead_s=-1.0 is not allowed: must be a number from 0 to 1e\+09 .seconds.",
    ):
        measured.replace(current_error_lead_s=-1.0)


def test_forecast_plus_carried_moves_a_particle_along_its_own_track(measured, plain):
    """What a planner knows of a case (the forecast and the particles' tracks, no error)
    moves the belief's particle p along planning episode p's track."""
    p = 6
    track = FutureSampler(plain).planning_sample(5, p).track_m
    known = KnownCurrents(measured, 5)
    pos, step_s = track[:, 0][None].copy(), measured.env.step_s
    for k in range(track.shape[1] - 1):
        t = np.array([k * step_s])
        velocity = known.forecast_current(pos, np.full((1, p), t[0])) + known.carried_mps(p, t)
        pos = pos + velocity * step_s
        np.testing.assert_allclose(pos[0], track[:, k + 1], rtol=0, atol=1e-3)


def test_the_auvs_measure_the_true_current_where_they_are(measured):
    world = World(measured.replace(current_noise_mps=1e-9), num_envs=3, seed=2)
    world.reset()
    n = measured.env.num_agents
    world.step(np.tile([1.0, 0.0], (3, n, 1)))
    time_s = np.broadcast_to((world.t * measured.env.step_s)[:, None], (3, n))
    truth = world.drift.current(world.pos_m, time_s)
    forecast = world.drift.forecast_current(world.pos_m, time_s)
    got = world.current_measured_mps
    assert got.shape == (3, n, 2)
    np.testing.assert_allclose(got, truth, rtol=0, atol=1e-6)
    assert np.abs(got - forecast).max() > 0.01  # they measure the truth, not the forecast


def test_drift_particles_refuses_a_forecast_without_current_error_and_the_reverse(plain):
    d = plain.drift
    base = {
        "drift": "particles",
        "target_speed": None,
        "particles_path": d.particles_path,
        "particles_center_lonlat": d.particles_center_lonlat,
        "particles_start_utc": d.particles_start_utc,
    }
    with pytest.raises(ConfigError, match="drift=particles reads a currents file only with"):
        load_scenario("paper", **base, field_path=str(MARACOOS))
    with pytest.raises(ConfigError, match="with drift=particles needs field_path, the case's"):
        load_scenario("paper", **base, current_error=True)
    with pytest.raises(ConfigError, match="or drift=particles with current_error=true"):
        load_scenario("paper", **base, measure_currents=True)


@pytest.mark.parametrize("policy", ["replan", "informed"])
def test_the_closed_loop_searchers_fly_a_case(measured, policy):
    from matsmi.evaluation.evaluate import evaluate

    result = evaluate(policy, measured, episodes=4, seed=7)
    assert len(result.records.found) == 4
    assert bool(result.summary["privileged"]) == (policy == "informed")


def test_the_belief_features_move_by_the_measured_current_in_a_case(measured):
    """observe_belief in a case: the futures start at the prior's starts and move along their
    particles' tracks plus the filter's mean error, so with a forecast that is the truth
    (std 0) they stay on the planning particles' tracks."""
    quiet = measured.replace(current_error_std_mps=0.0, observe_belief=True, belief_samples=16)
    world = World(quiet, num_envs=2, seed=1)
    world.reset()
    n = quiet.env.num_agents
    for _ in range(3):
        world.step(np.zeros((2, n, 2)))
    track = FutureSampler(quiet).planning_sample(1, 16, 3).track_m[:, 3]  # [16, 2]
    got = np.stack([world.belief.x_now[0], world.belief.y_now[0]], axis=1)
    np.testing.assert_allclose(got, track, rtol=0, atol=0.05)


def test_a_forecast_without_error_maps_asks_for_a_std(cache):
    """A ROMS forecast states no error: the world refuses it until the std is given."""
    from matsmi.errors import DataError

    doc = case_doc()
    doc["currents"] = str(DATA / "nordic4km_roms_currents_2016-02.nc")
    case = case_from_dict(doc, "case.yaml", DATA)
    plant(case)
    config = case_world(case, progress=False, current_error=True, measure_currents=True).config
    with pytest.raises(DataError, match=r"no error maps u_err, v_err .* current_error_std_mps"):
        make_drift(config, 1, 0)
    given = make_drift(config.replace(current_error_std_mps=0.1), 1, 0)
    np.testing.assert_array_equal(given.error.std_at(np.zeros(2)), [0.1, 0.1])


def _paths(config, policy_of, steps=8, num_envs=2, seed=7):
    """[steps + 1, B, N, 2] the AUVs' true positions under the policy ``policy_of(world)``."""
    world = World(config, num_envs=num_envs, seed=seed)
    obs = world.reset()
    policy = policy_of(world)
    policy.reset(np.ones(num_envs, dtype=bool))
    out = [world.pos_m.copy()]
    for _ in range(steps):
        obs = world.step(policy.act(obs))[0]
        out.append(world.pos_m.copy())
    return np.stack(out)


def test_with_a_forecast_that_is_the_truth_the_shifted_plan_flies_the_plan(measured):
    """Error std 0: the measurements say the forecast is right, so the plan is not shifted
    and every episode's AUVs fly where the open-loop plan flies them (with exact observed
    positions: the shifted plan steers from them, the open-loop plan flies its commands)."""
    quiet = measured.replace(current_error_std_mps=0.0, position_noise_m=0.0)
    plan = _paths(quiet, lambda w: make_policy("optimized", quiet, w.num_envs, 7))
    shifted = _paths(quiet, lambda w: make_policy("shifted-plan", quiet, w.num_envs, 7))
    np.testing.assert_allclose(shifted, plan, rtol=0, atol=1e-3)


def test_with_an_error_the_shifted_plan_moves_and_its_privileged_variants_read_the_truth(
    measured,
):
    plan = _paths(measured, lambda w: make_policy("optimized", measured, w.num_envs, 7))
    shifted = _paths(measured, lambda w: shifted_plan_policy(measured, w.num_envs, 7))
    lead = _paths(measured, lambda w: shifted_plan_policy(measured, w.num_envs, 7, w))
    assert np.abs(shifted - plan).max() > 10.0  # metres: the plan moved
    assert np.abs(lead - shifted).max() > 10.0  # the true lead is not its estimate
    world = World(measured, num_envs=1, seed=7)
    policies = [shifted_plan_policy(measured, 1, 7, world, informed=i) for i in (False, True)]
    assert [p.name for p in policies] == ["shifted-plan-true-lead", "shifted-plan-informed"]
    assert all(p.privileged for p in policies)
    assert not shifted_plan_policy(measured, 1, 7).privileged
    with pytest.raises(ValueError, match="reads the true current: give the world"):
        shifted_plan_policy(measured, 1, 7, informed=True)


def test_one_lead_steps_weights_give_the_lead_of_a_known_a0(measured):
    """A lead of one step and a belief of one particle: the expected displacement per unit of
    a(0), applied to the episode's a(0), is the displacement its target got before the start
    (step_s times the error a(0) at the particle's position one step before the start)."""
    one = measured.replace(current_error_lead_s=measured.env.step_s)
    weights = KnownCurrents(one, 3).lead_weights(1)  # [M, 2]
    world = World(one, num_envs=1, seed=3)
    world.reset(episode_ids=np.array([PLANNING_EPISODE_OFFSET]))  # the belief's particle 0
    a0 = world.drift.coeffs  # [1, M, 2] the episode's a(0), the truth checked against
    np.testing.assert_allclose(
        np.einsum("mc,bmc->bc", weights, a0), true_lead_displacement_m(world), atol=1e-6
    )
    assert KnownCurrents(one.replace(current_error_lead_s=0.0), 3).lead_weights(1) is None


def test_the_shifted_plan_is_a_planner_of_measured_currents_in_a_case_only(measured):
    assert "shifted-plan" in planner_names(measured)
    assert "shifted-plan" not in planner_names(measured.replace(measure_currents=False))
    paper = load_scenario("measured-currents")
    assert "shifted-plan" not in planner_names(paper) and "replan" in planner_names(paper)
    with pytest.raises(ConfigError, match=r"it needs drift: particles .* use replan"):
        make_policy("shifted-plan", paper, 1, 0)
    plain = measured.replace(measure_currents=False)
    with pytest.raises(ConfigError, match="shifted-plan in the measured-currents world needs"):
        make_policy("shifted-plan", plain, 1, 0)


def test_a_lead_is_the_same_alone_in_a_batch_and_run_ahead(measured):
    """The leads of the episodes after those asked for are run in the same batch and kept
    (ParticleDrift.LEAD_AHEAD): an episode's start is the same whichever way it was made."""
    ids = np.array([3, 9])
    alone = [make_drift(measured, 1, 5).target_starts(ids[i : i + 1], 1.0) for i in range(2)]
    batch = make_drift(measured, 1, 5)
    together = batch.target_starts(np.arange(12), 1.0)[ids]
    ahead = make_drift(measured, 1, 5)
    ahead.target_starts(np.array([0]), 1.0)  # runs 1..64 ahead
    kept = ahead.target_starts(ids, 1.0)
    np.testing.assert_array_equal(np.concatenate(alone), together)
    np.testing.assert_array_equal(kept, together)
