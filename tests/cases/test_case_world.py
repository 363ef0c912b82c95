"""The world of a search case: the ensemble reader (ocean.ensemble), the particle drift
(sim.particles), its config keys, and the case's frame, D and vehicles (cases.scenario).

Every test reads a hand-written OpenDrift-like trajectory NetCDF (lon, lat, status on
(trajectory, time)), so the tracks are known exactly. The case's ensemble is placed in the drift
cache under the case's key, where `matsmi case drift` would put it: the world is built without
OpenDrift (its real drift is tested in test_case_drift.py and, end to end, in
test_case_plan.py)."""

from __future__ import annotations

import math
from datetime import UTC, datetime

import numpy as np
import pytest
import xarray as xr
from case_helpers import (
    DATA,
    DATUM,
    LAT0,
    U_MPS,
    V_MPS,
    K,
    case_doc,
    plant,
    times_from,
    write_nc,
)

from matsmi.cases.case_file import case_from_dict
from matsmi.cases.plan import containment, start_positions
from matsmi.cases.scenario import (
    D_MARGIN_M,
    LAUNCH_SPACING_M,
    STEP_M,
    case_world,
    launch_positions_m,
    step_s,
)
from matsmi.config import load_scenario
from matsmi.errors import ConfigError, DataError
from matsmi.ocean.ensemble import hold_last_fix, lonlat_at_steps, read_ensemble
from matsmi.ocean.projection import EARTH_RADIUS_M
from matsmi.sim.futures import PLANNING_EPISODE_OFFSET, FutureSampler
from matsmi.sim.particles import ParticleDrift, split_pools
from matsmi.sim.world import World


@pytest.fixture(scope="module")
def cw(cache):
    """The grid case's world."""
    case = case_from_dict(case_doc(), "case.yaml", DATA)
    plant(case)
    return case_world(case, progress=False)


# ------------------------------------------------------------------------ ocean.ensemble


def test_hold_last_fix_keeps_nan_before_seeding_and_holds_after_deactivation():
    nan = np.nan
    values = np.array([[nan, 1.0, 2.0, nan, nan], [0.0, nan, 3.0, 4.0, nan]])
    held = hold_last_fix(values)
    np.testing.assert_array_equal(held, [[nan, 1, 2, 2, 2], [0, 0, 3, 4, 4]])
    carried = hold_last_fix(values, np.array([True, False]))  # row 0 carries on at +1 a step
    np.testing.assert_array_equal(carried, [[nan, 1, 2, 3, 4], [0, 0, 3, 4, 4]])


def test_lonlat_at_steps_interpolates_linearly_between_output_times(tmp_path):
    nan = np.nan
    lon = [[0.0, 1.0, 3.0], [10.0, 12.0, nan]]  # particle 1 strands after 12:30
    lat = [[50.0, 50.5, 51.5], [40.0, 40.0, nan]]
    status = [[0, 0, 0], [0, 1, 1]]
    nc = write_nc(tmp_path / "e.nc", lon, lat, times_from(DATUM, 1800.0, 3), status)
    e = read_ensemble(nc)
    assert e.status_counts() == {"active": 1, "stranded": 1, "missing_data": 0}
    start = datetime(2022, 2, 21, 12, 15, tzinfo=UTC)
    out = lonlat_at_steps(e, start=start, step_s=900.0, num_steps=3)  # 12:15 .. 13:00
    assert out.shape == (2, 4, 2)
    np.testing.assert_allclose(out[0], [[0.5, 50.25], [1.0, 50.5], [2.0, 51.0], [3.0, 51.5]])
    np.testing.assert_allclose(out[1], [[11.0, 40.0], [12.0, 40.0], [12.0, 40.0], [12.0, 40.0]])


def test_a_particle_that_left_the_forcing_carries_on_at_its_last_velocity(tmp_path):
    nan = np.nan
    nc = write_nc(
        tmp_path / "e.nc",
        [[0.0, 0.2, nan, nan]],
        [[50.0, 50.1, nan, nan]],
        times_from(DATUM, 1800.0, 4),
        [[0, 2, 2, 2]],
    )
    out = lonlat_at_steps(read_ensemble(nc), start=DATUM, step_s=1800.0, num_steps=3)
    np.testing.assert_allclose(out[0], [[0.0, 50.0], [0.2, 50.1], [0.4, 50.2], [0.6, 50.3]])


def test_lonlat_at_steps_refuses_a_window_outside_the_times_and_unseeded_particles(tmp_path):
    nc = write_nc(
        tmp_path / "e.nc", [[0.0, 1.0, 2.0]], [[50.0, 50.0, 50.0]], times_from(DATUM, 1800.0, 3)
    )
    e = read_ensemble(nc)
    with pytest.raises(DataError) as err:
        lonlat_at_steps(e, start=DATUM, step_s=1800.0, num_steps=3)
    assert str(err.value) == (
        "e.nc: the ensemble covers 2022-02-21T12:00:00Z to 2022-02-21T13:00:00Z, the search "
        "runs 2022-02-21T12:00:00Z to 2022-02-21T13:30:00Z: drift the case again "
        "(`matsmi case drift`)"
    )
    late = write_nc(
        tmp_path / "late.nc",
        [[0.0, 1.0, 2.0], [np.nan, np.nan, 5.0]],
        [[50.0, 50.0, 50.0], [np.nan, np.nan, 40.0]],
        times_from(DATUM, 1800.0, 3),
    )
    with pytest.raises(DataError) as err:
        lonlat_at_steps(read_ensemble(late), start=DATUM, step_s=1800.0, num_steps=2)
    assert str(err.value) == (
        "late.nc: 1 particles are not seeded at the search start 2022-02-21T12:00:00Z; the "
        "search must start after the loss window"
    )


def test_read_ensemble_refuses_a_file_that_is_not_an_ensemble(tmp_path):
    path = tmp_path / "grid.nc"
    xr.Dataset({"u": (("y", "x"), np.zeros((2, 2)))}).to_netcdf(path)
    with pytest.raises(DataError) as err:
        read_ensemble(path)
    assert str(err.value) == (
        "grid.nc: not an OpenDrift drift ensemble (looked for lon and lat on dims "
        "(trajectory, time) and a time axis; missing: lon, lat, time)"
    )
    one = write_nc(tmp_path / "one.nc", [[0.0]], [[50.0]], times_from(DATUM, 1800.0, 1))
    with pytest.raises(DataError) as err:
        read_ensemble(one)
    assert str(err.value) == "one.nc: the ensemble needs two or more increasing output times"


# ------------------------------------------------------------------------ sim.particles


def test_each_episodes_target_follows_its_particle_at_every_step(cw):
    world = World(cw.config, num_envs=7, seed=4)
    world.reset()
    drift = world.drift
    assert isinstance(drift, ParticleDrift)
    tracks = drift.tracks_m  # [K, T+1, 2]
    ids = world.episode_id.copy()
    np.testing.assert_array_equal(world.target_m, tracks[drift.particles_of(ids), 0])
    np.testing.assert_array_equal(world.target_start_m, drift.target_starts(ids, world.area_m))
    still = np.zeros((7, world.num_agents, 2))
    for _ in range(world.max_steps + 3):  # past the first episodes' end: autoreset included
        ids, t = world.episode_id.copy(), world.t.copy()
        world.step(still)
        expected = tracks[drift.particles_of(ids), t + 1]
        np.testing.assert_allclose(world.final_target_m, expected, rtol=0, atol=1e-3)


def test_the_tracks_are_the_hand_computed_drift(cw):
    """Every particle moves (U_MPS, V_MPS) in its own longitude's metres (lat 39.4): in D's
    frame, whose east metres are taken at the centre's latitude, (U_MPS cos lat_c / cos 39.4,
    V_MPS)."""
    tracks = ParticleDrift(cw.config, 1, 0).tracks_m.astype(np.float64)
    start = tracks[:, :1]
    t_s = cw.config.env.step_s * np.arange(cw.config.env.max_steps + 1)
    u_mps = U_MPS * math.cos(math.radians(cw.center_lonlat[1])) / math.cos(math.radians(LAT0))
    expected = start + np.stack([u_mps * t_s, V_MPS * t_s], axis=1)[None]
    np.testing.assert_allclose(tracks, expected, atol=0.05)  # float32 tracks, metres


def test_evaluation_and_planning_pools_are_disjoint_and_orders_depend_on_the_seed(cw):
    drift = ParticleDrift(cw.config, 1, 0)
    evaluation_pool, planning_pool = split_pools(K)
    assert sorted([*evaluation_pool, *planning_pool]) == list(range(K))
    assert 150 < len(evaluation_pool) < 250  # about half, drawn
    pool = len(evaluation_pool)
    evaluation = drift.particles_of(np.arange(pool))
    planning = drift.particles_of(PLANNING_EPISODE_OFFSET + np.arange(len(planning_pool)))
    assert sorted(evaluation) == list(evaluation_pool)  # P distinct particles
    assert sorted(planning) == list(planning_pool)
    np.testing.assert_array_equal(drift.particles_of(np.arange(pool, 2 * pool)), evaluation)
    other = ParticleDrift(cw.config, 1, 1, tracks=drift.tracks_m)
    again = other.particles_of(np.arange(pool))
    assert sorted(again) == sorted(evaluation) and list(again) != list(evaluation)


def test_the_planning_futures_are_the_planning_pools_tracks(cw):
    drift = ParticleDrift(cw.config, 1, 2)
    futures = FutureSampler(cw.config).planning_sample(2, 30)
    particles = drift.particles_of(futures.episode_ids)
    assert set(particles) <= set(split_pools(K)[1]) and len(set(particles)) == 30
    np.testing.assert_allclose(futures.track_m, drift.tracks_m[particles], atol=1e-3)


def test_a_training_run_in_a_case_meets_only_planning_particles(cw, tmp_path):
    from matsmi.config import make_train_config
    from matsmi.rl.train import Trainer

    cfg = make_train_config(algo="mappo", num_envs=4, episodes=40, rollout_steps=8)
    trainer = Trainer(cfg, cw.config, tmp_path / "run")
    planning = set(split_pools(K)[1].tolist())
    met = set(trainer.world.drift.particle.tolist())
    while trainer.episode < 24:  # every environment through several episodes
        trainer.step(lambda row: None)
        met |= set(trainer.world.drift.particle.tolist())
    assert len(met) >= 24 and met <= planning


def test_auv_in_current_is_refused_with_particles(cw):
    with pytest.raises(ConfigError) as err:
        World(cw.config.replace(auv_in_current=True), num_envs=1)
    assert str(err.value) == (
        "auv_in_current=true is not allowed with drift=particles: a particle track gives the "
        "target's path, not the current at the AUVs; leave it false"
    )


# ------------------------------------------------------------------------------- config


def test_drift_particles_needs_its_three_keys_and_no_target_speed(cw):
    with pytest.raises(ConfigError) as err:
        load_scenario("paper", drift="particles", target_speed=None)
    assert str(err.value) == (
        "particles_path=None is not allowed: drift=particles needs particles_path, "
        "particles_center_lonlat and particles_start_utc (`matsmi evaluate --case` sets them "
        "from a case file)"
    )
    d = cw.config.drift
    keys = {
        "drift": "particles",
        "particles_path": d.particles_path,
        "particles_center_lonlat": list(d.particles_center_lonlat),
        "particles_start_utc": d.particles_start_utc,
    }
    with pytest.raises(ConfigError) as err:
        load_scenario("paper", **keys, target_speed=1.0)
    assert str(err.value) == (
        "target_speed=1.0 is not allowed: drift=particles drifts at the ensemble's own speed: "
        "set target_speed=null"
    )
    with pytest.raises(ConfigError) as err:
        load_scenario("paper", particles_start_utc=d.particles_start_utc)
    assert str(err.value) == (
        "particles_start_utc='2022-02-21T14:00:00Z' is not allowed: only drift=particles reads "
        "particles_start_utc (drift=library; leave it out)"
    )


# ------------------------------------------------------------------------ cases.scenario


def test_d_holds_the_launch_and_the_particles_with_its_margin(cw):
    """D's rule (cases.scenario): the box of the launch and the 0.5-99.5 % quantiles of every
    particle position over the window, grown by D_MARGIN_M + the sonar range on each side,
    its longer side rounded up to whole kilometres, centred on the box."""
    side = cw.area_m
    tracks = ParticleDrift(cw.config, 1, 0).tracks_m.reshape(-1, 2).astype(np.float64)
    launch = cw.to_world_m(np.array(cw.case.vehicles.launch_lonlat))
    low = np.minimum(np.quantile(tracks, 0.005, axis=0), launch)
    high = np.maximum(np.quantile(tracks, 0.995, axis=0), launch)
    margin = D_MARGIN_M + cw.config.env.sonar_range_m
    assert margin == 3000.0
    # the launch is 11 km south of the datum: D's north-south extent is launch to the cloud
    assert low[1] == pytest.approx(launch[1]) and high[1] - low[1] > high[0] - low[0]
    assert side == 1000.0 * math.ceil((high[1] - low[1] + 2 * margin) / 1000.0) == 20_000.0
    np.testing.assert_allclose((low + high) / 2.0, [side / 2.0, side / 2.0], atol=1.0)
    assert np.all(tracks > 0) and np.all(tracks < side)


def test_the_auvs_start_on_an_east_west_line_through_the_launch(cw):
    launch = cw.to_world_m(np.array(cw.case.vehicles.launch_lonlat))
    starts = np.asarray(cw.config.env.starts())
    np.testing.assert_allclose(
        starts,
        launch + np.array([[-LAUNCH_SPACING_M, 0.0], [0.0, 0.0], [LAUNCH_SPACING_M, 0.0]]),
        atol=1e-6,
    )
    np.testing.assert_array_equal(
        launch_positions_m(np.array([10.0, 20.0]), 2), [[-40.0, 20.0], [60.0, 20.0]]
    )


def test_the_step_is_step_m_at_full_speed_and_the_window_fills_whole_steps(cw):
    assert STEP_M == 480.0 and step_s(2.0) == 240.0 and step_s(4.0) == 120.0
    e = cw.config.env
    assert e.step_s == 240.0 and e.max_speed_mps == 2.0 and e.sonar_range_m == 1000.0
    assert e.max_steps == 22  # 1.5 h = 22.5 steps of 240 s, rounded to even
    assert e.num_agents == 3 and cw.config.name == "case-grid"
    assert cw.config.drift.particles_start_utc == "2022-02-21T14:00:00Z"


def test_to_lonlat_and_to_world_m_are_inverse(cw):
    xy = np.array([[0.0, 0.0], [cw.area_m, cw.area_m], [1234.5, 6789.0]])
    np.testing.assert_allclose(cw.to_world_m(cw.to_lonlat(xy)), xy, atol=1e-6)
    center = cw.to_lonlat(np.array([cw.area_m / 2, cw.area_m / 2]))
    np.testing.assert_allclose(center, cw.center_lonlat, atol=1e-12)
    # a kilometre north is 1000 / R radians of latitude
    north = cw.to_lonlat(np.array([cw.area_m / 2, cw.area_m / 2 + 1000.0]))
    assert north[1] - center[1] == pytest.approx(math.degrees(1000.0 / EARTH_RADIUS_M))


def test_the_search_area_holds_95_percent_of_the_particles_at_the_start(cw):
    start = start_positions(cw)
    assert start.shape == (K, 2)
    assert containment(cw, start) >= 0.95
    ring = cw.search_area_m
    assert ring.shape == (4, 2)
    side = ring.max(axis=0) - ring.min(axis=0)
    assert side[0] == pytest.approx(side[1])  # a square
    np.testing.assert_allclose(ring.mean(axis=0), start.mean(axis=0), atol=1e-6)
