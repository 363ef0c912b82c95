"""The measured-currents world: the forecast error model, the filter over its coefficients, the
AUVs' current measurements and their observation columns, and the config that switches them
on (src/matsmi/sim/current_error.py; docs/worlds-currents.md)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from hypothesis import given, settings
from hypothesis import strategies as st
from world_helpers import StillDrift

from matsmi import make_world
from matsmi.config import EnvConfig, load_scenario
from matsmi.errors import ConfigError, DataError
from matsmi.memory import obs_dim
from matsmi.sim import rng
from matsmi.sim.current_error import (
    CurrentErrorFilter,
    CurrentErrorModel,
    file_error_std_mps,
    wave_vectors,
)
from matsmi.sim.futures import FutureSampler
from matsmi.sim.world import World

FORCING = Path(__file__).parents[2] / "src" / "matsmi" / "data"
MARACOOS = FORCING / "maracoos_hfradar_currents_2022-02-21T1200.nc"
FIELD = {"drift": "field", "field_path": str(MARACOOS), "target_speed": 1.0}


def _model(std_mps=(0.1, 0.2), num_waves=4, length_m=15_000.0, tau_s=21_600.0):
    """A constant-std error model on a one-cell grid, in D's frame (offset 0)."""
    std = np.asarray(std_mps, float).reshape(2, 1, 1)
    return CurrentErrorModel(
        std_mps=std,
        x_m=np.zeros(1),
        y_m=np.zeros(1),
        offset_m=np.zeros(2),
        length_m=length_m,
        tau_s=tau_s,
        step_s=120.0,
        num_waves=num_waves,
    )


class _ForecastOnly:
    """What the filter reads of a drift: an error model and a forecast (here 0.3 m/s east)."""

    def __init__(self, model):
        self.error = model

    def forecast_current(self, pos_m, time_s):
        out = np.zeros(pos_m.shape)
        out[..., 0] = 0.3
        return out


# ----------------------------------------------------------------------------- the model


def test_wave_vectors_are_one_fixed_draw_of_n_0_i_over_l2():
    z = rng.normal(0, np.zeros(1, dtype=np.int64), rng.WAVES, 0, 6).reshape(3, 2)
    np.testing.assert_array_equal(wave_vectors(3, 2_000.0), z / 2_000.0)
    a, b = _model(num_waves=3), _model(num_waves=3, std_mps=(1.0, 1.0))
    np.testing.assert_array_equal(a.waves_per_m, b.waves_per_m)  # the same for every model


def test_features_are_a_cosine_and_a_sine_per_wave_over_sqrt_k():
    model = _model(num_waves=2)
    w = model.waves_per_m
    x = np.array([1_000.0, -2_500.0])
    phase = w @ x
    expected = np.concatenate([np.cos(phase), np.sin(phase)]) / math.sqrt(2)
    phi = model.features(x)
    assert phi.dtype == np.float32  # float32 trigonometry (see CurrentErrorModel.features)
    np.testing.assert_allclose(phi, expected, rtol=0, atol=3e-7)


@settings(max_examples=50, deadline=None)
@given(
    x=st.floats(-1e6, 1e6),
    y=st.floats(-1e6, 1e6),
    waves=st.integers(1, 64),
)
def test_features_have_unit_length_so_the_error_std_is_the_map_exactly(x, y, waves):
    phi = _model(num_waves=waves).features(np.array([x, y]))
    assert phi.shape == (2 * waves,)
    assert abs(phi.astype(np.float64) @ phi - 1.0) < 1e-6  # float32's rounding


def test_feature_correlation_tends_to_the_gaussian_covariance():
    length = 10_000.0
    model = _model(num_waves=4096, length_m=length)
    origin = model.features(np.zeros(2))
    for distance, expected in ((0.0, 1.0), (length, math.exp(-0.5)), (2 * length, math.exp(-2))):
        corr = origin @ model.features(np.array([distance, 0.0]))
        assert abs(corr - expected) < 0.03, (distance, corr, expected)


def test_error_at_a_point_along_its_own_features_is_the_std_times_the_gain():
    model = _model(std_mps=(0.1, 0.2))
    x = np.array([[3_000.0, 4_000.0]])  # [1, 2]
    phi = model.features(x)[0]  # [M]
    coeffs = np.stack([2.0 * phi, -0.5 * phi], axis=-1)[None]  # [1, M, 2]
    np.testing.assert_allclose(model.error_at(coeffs, x), [[0.1 * 2.0, 0.2 * -0.5]], rtol=1e-6)


def test_error_at_broadcasts_per_environment_and_per_particle():
    model = _model()
    m = model.num_features
    coeffs = rng.normal(1, np.arange(3), rng.CURRENT, 0, 2 * m).reshape(3, m, 2)  # [B, M, 2]
    pos = rng.uniform(1, np.arange(3), rng.EPISODE, 0, 10).reshape(3, 5, 2) * 20_000  # [B, P, 2]
    per_env = model.error_at(coeffs[:, None], pos)  # [B, P, 2]
    assert per_env.shape == (3, 5, 2)
    np.testing.assert_allclose(per_env[1, 2], model.error_at(coeffs[1], pos[1, 2]), rtol=1e-12)
    particles = np.broadcast_to(coeffs[:, None], (3, 5, m, 2))  # [B, P, M, 2]
    np.testing.assert_allclose(model.error_at(particles, pos), per_env, rtol=1e-12)
    shared = model.error_at(coeffs[:1].repeat(5, axis=0), pos)  # [P, M, 2] at [B, P, 2]
    np.testing.assert_allclose(shared[2], model.error_at(coeffs[0][None], pos[2]), rtol=1e-12)


def test_std_map_is_bilinear_on_the_field_grid():
    std = np.array([[[0.0, 1.0], [2.0, 3.0]], [[4.0, 4.0], [4.0, 4.0]]])  # [2, Y=2, X=2]
    model = CurrentErrorModel(
        std_mps=std,
        x_m=np.array([0.0, 100.0]),
        y_m=np.array([0.0, 10.0]),
        offset_m=np.array([-50.0, 0.0]),  # D's x = 100 is the field's x = 50
        length_m=1_000.0,
        tau_s=3_600.0,
        step_s=120.0,
        num_waves=1,
    )
    # field (50, 5): east = 0.25 * (0 + 1 + 2 + 3) = 1.5; north 4 everywhere
    np.testing.assert_allclose(model.std_at(np.array([100.0, 5.0])), [1.5, 4.0])
    np.testing.assert_allclose(model.std_at(np.array([-1e6, 1e6])), [2.0, 4.0])  # clamped


def test_coefficients_are_an_ar1_of_the_current_stream():
    model = _model(tau_s=3_600.0)
    m = model.num_features
    ids = np.array([5, 9])
    a0 = model.initial(7, ids)
    np.testing.assert_array_equal(
        a0, rng.normal(7, ids, rng.CURRENT, 0, 2 * m, np.float32).reshape(2, m, 2)
    )
    a1 = model.advance(a0, 7, ids, np.array([1, 1]))
    rho = math.exp(-120.0 / 3_600.0)
    xi = rng.normal(7, ids, rng.CURRENT, 1, 2 * m, np.float32).reshape(2, m, 2)
    np.testing.assert_allclose(a1, rho * a0 + math.sqrt(1 - rho**2) * xi, rtol=1e-12)
    assert model.rho == pytest.approx(0.9672161004820059)


def test_coefficients_stay_standard_normal_over_an_episode():
    model = _model(tau_s=600.0)
    ids = np.arange(4_000)
    a = model.initial(0, ids)
    for t in range(1, 31):
        a = model.advance(a, 0, ids, np.full(len(ids), t))
    assert abs(a.mean()) < 0.02
    assert abs(a.var() - 1.0) < 0.03


# ----------------------------------------------------------------------- the file's maps


def test_maracoos_error_maps_are_sqrt_of_normalised_error_times_signal_variance():
    world = make_world(1, current_error=True, **FIELD)
    field = world.drift.field
    std = file_error_std_mps(MARACOOS, field)  # [2, Y, X], native m/s
    assert std.shape == (2, *field.u_mps.shape[1:])
    with xr.open_dataset(MARACOOS) as ds:
        u_err = ds["u_err"].values[0, 0]  # [lat, lon], both ascending in this file
        v_err = ds["v_err"].values[0, 0]
    i, j = np.argwhere(np.isfinite(u_err))[100]
    # 420 cm2 s-2 (the file's parameter6) = 0.042 m2 s-2
    np.testing.assert_allclose(std[0, i, j], math.sqrt(u_err[i, j] * 0.042), rtol=1e-6)
    np.testing.assert_allclose(std[1, i, j], math.sqrt(v_err[i, j] * 0.042), rtol=1e-6)
    i, j = np.argwhere(~np.isfinite(u_err))[0]
    assert std[0, i, j] == pytest.approx(0.2049390153)  # no radar: the whole signal, sqrt(0.042)


def test_the_world_scales_the_error_like_the_field():
    world = make_world(1, current_error=True, **FIELD)
    drift = world.drift
    native = file_error_std_mps(MARACOOS, drift.field)
    np.testing.assert_allclose(drift.error.std_mps, drift.scale * native, rtol=1e-12)
    constant = make_world(1, current_error=True, current_error_std_mps=0.09, **FIELD).drift
    np.testing.assert_allclose(constant.error.std_at(np.zeros(2)), [0.09 * drift.scale] * 2)


def test_the_preset_finds_its_shipped_field_from_any_folder(tmp_path, monkeypatch):
    """The preset names the field as it lies in the repository (src/matsmi/data/...): from
    another folder that is still matsmi's own file, and the recorded string is unchanged; a
    user's relative path stays relative to the working folder."""
    monkeypatch.chdir(tmp_path)
    config = load_scenario("measured-currents")
    assert config.drift.field_path == "src/matsmi/data/" + MARACOOS.name
    assert config.drift.field_file() == MARACOOS.resolve()
    assert make_world(1, "measured-currents").drift.error is not None
    mine = load_scenario("measured-currents", field_path="data/mine.nc")
    assert mine.drift.field_file() == Path("data/mine.nc")
    with pytest.raises(DataError, match=r"current field 'mine.nc': no such file \(data/mine.nc\)"):
        make_world(1, drift="field", field_path="data/mine.nc")


def test_a_file_without_error_maps_is_refused_naming_the_setting(tmp_path):
    with xr.open_dataset(MARACOOS) as ds:
        ds.drop_vars(["u_err", "v_err"]).to_netcdf(tmp_path / "bare.nc")
    with pytest.raises(DataError, match=r"no error maps u_err, v_err.*current_error_std_mps"):
        make_world(1, drift="field", field_path=str(tmp_path / "bare.nc"), current_error=True)
    world = make_world(
        1,
        drift="field",
        field_path=str(tmp_path / "bare.nc"),
        current_error=True,
        current_error_std_mps=0.1,
    )
    assert world.drift.error is not None


def test_normalised_maps_without_a_signal_variance_are_refused(tmp_path):
    with xr.open_dataset(MARACOOS) as ds:
        ds["processing_parameters"].attrs = {}
        ds.to_netcdf(tmp_path / "nosignal.nc")
    with pytest.raises(DataError, match=r"states no signal variance.*current_error_std_mps"):
        make_world(1, drift="field", field_path=str(tmp_path / "nosignal.nc"), current_error=True)


def test_error_maps_in_other_units_are_refused(tmp_path):
    with xr.open_dataset(MARACOOS) as ds:
        ds["u_err"].attrs["units"] = "m s-1"
        ds.to_netcdf(tmp_path / "units.nc")
    with pytest.raises(DataError, match=r"'u_err' has units 'm s-1'.*current_error_std_mps"):
        make_world(1, drift="field", field_path=str(tmp_path / "units.nc"), current_error=True)


# ------------------------------------------------------------------------- the filter


def _filter(model, num_envs=1, noise_mps=0.01):
    return CurrentErrorFilter(_ForecastOnly(model), num_envs, noise_mps)


def test_a_measurement_with_tiny_noise_pins_the_coefficient_along_its_features():
    model = _model(std_mps=(0.1, 0.2), num_waves=8)
    filt = _filter(model, noise_mps=1e-6)
    x = np.array([[[2_000.0, 7_000.0]]])  # [B=1, N=1, 2]
    measured = np.array([[[0.3 + 0.05, -0.08]]])  # forecast (0.3, 0) + error (0.05, -0.08)
    filt.update(x, measured, np.zeros(1))
    phi = model.features(x[0, 0]).astype(np.float64)
    # the posterior mean's error at x is the measured error; its variance there ~ noise^2
    np.testing.assert_allclose(0.1 * phi @ filt.mean[0, :, 0], 0.05, atol=1e-9)
    np.testing.assert_allclose(0.2 * phi @ filt.mean[0, :, 1], -0.08, atol=1e-9)
    assert phi @ filt.cov[0, 0] @ phi < 1e-8
    # minimum-norm: the mean lies along phi (the prior is isotropic)
    np.testing.assert_allclose(filt.mean[0, :, 0], phi * 0.5, atol=1e-9)
    # directions orthogonal to phi keep the prior's unit variance
    other = np.linalg.svd(phi[None])[2][1:]  # [M-1, M], orthonormal, orthogonal to phi
    np.testing.assert_allclose(other @ filt.cov[0, 0] @ other.T, np.eye(len(other)), atol=1e-9)


def test_a_measurement_rules_out_a_current_far_from_it():
    model = _model(std_mps=(0.1, 0.1), num_waves=8)
    filt = _filter(model, noise_mps=0.01)
    x = np.array([[[0.0, 0.0]]])
    filt.update(x, np.array([[[0.3 + 0.1, 0.0]]]), np.zeros(1))
    mean, std = filt.error_mean_std(x)  # [1, 1, 2]
    # hand: prior var 0.01, noise var 1e-4 -> posterior mean 0.1 * 0.01 / 0.0101, std 0.00995
    assert mean[0, 0, 0] == pytest.approx(0.1 * 0.01 / 0.0101)
    assert std[0, 0, 0] == pytest.approx(math.sqrt(0.01 * 1e-4 / 0.0101))
    # an error of -0.1 (a current of 0.2 east) is 20 posterior stds away: ruled out
    z_far = (-0.1 - mean[0, 0, 0]) / std[0, 0, 0]
    z_near = (0.1 - mean[0, 0, 0]) / std[0, 0, 0]
    ratio = math.exp(-0.5 * (z_far**2 - z_near**2))
    assert ratio < 1e-80
    # before the measurement the same two hypotheses were equally likely
    prior = _filter(model)
    prior_mean, prior_std = prior.error_mean_std(x)
    assert prior_mean[0, 0, 0] == 0.0 and prior_std[0, 0, 0] == pytest.approx(0.1)


def test_the_filter_fed_the_true_noise_free_field_recovers_it():
    model = _model(std_mps=(0.1, 0.2), num_waves=6)  # M = 12 coefficients per component
    truth = rng.normal(3, np.array([0]), rng.CURRENT, 0, 24).reshape(1, 12, 2)
    filt = _filter(model, noise_mps=1e-7)
    pts = rng.uniform(3, np.array([0]), rng.EPISODE, 0, 80).reshape(1, 40, 2) * 30_000.0
    measured = 0.3 * np.array([1.0, 0.0]) + model.error_at(truth[:, None], pts)  # [1, 40, 2]
    for k in range(0, 40, 4):  # ten updates of four AUVs
        filt.update(pts[:, k : k + 4], measured[:, k : k + 4], np.zeros(1))
    np.testing.assert_allclose(filt.mean, truth, atol=1e-4)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), agents=st.integers(1, 6), noise=st.floats(1e-4, 1.0))
def test_posterior_variance_never_increases_on_update(seed, agents, noise):
    model = _model(num_waves=5)
    filt = _filter(model, num_envs=2, noise_mps=noise)
    for t in range(3):
        before = filt.cov.copy()
        pts = rng.uniform(seed, np.arange(2), rng.EPISODE, t, 2 * agents).reshape(2, agents, 2)
        values = rng.normal(seed, np.arange(2), rng.NOISE, t, 2 * agents).reshape(2, agents, 2)
        filt.update(pts * 20_000.0, values, np.zeros(2))
        shrink = np.linalg.eigvalsh(before - filt.cov)  # [B, 2, M]: before - after is PSD
        assert shrink.min() > -1e-9
        filt.predict()


def test_predict_is_the_ar1_step():
    model = _model(tau_s=1_200.0)
    filt = _filter(model)
    filt.mean[:] = 2.0
    filt.cov[:] = 0.5 * np.eye(model.num_features)
    filt.predict()
    rho = math.exp(-0.1)
    np.testing.assert_allclose(filt.mean, 2.0 * rho)
    np.testing.assert_allclose(filt.cov[0, 0], (0.5 * rho**2 + 1 - rho**2) * np.eye(8))
    filt.reset(np.array([0]))
    np.testing.assert_array_equal(filt.mean, 0.0)
    np.testing.assert_array_equal(filt.cov[0, 1], np.eye(8))


def test_posterior_samples_are_mean_plus_cholesky_times_the_draws():
    model = _model(num_waves=2)
    filt = _filter(model)
    z = rng.normal(0, np.array([0]), rng.NOISE, 0, 3 * 4 * 2).reshape(1, 3, 4, 2)
    np.testing.assert_allclose(filt.sample_coeffs(z), z, atol=1e-10)  # the prior: N(0, I)
    filt.update(np.zeros((1, 1, 2)), np.array([[[0.4, 0.1]]]), np.zeros(1))
    drawn = filt.sample_coeffs(z)
    chol = np.linalg.cholesky(filt.cov[0, 1] + 1e-12 * np.eye(4))
    np.testing.assert_allclose(drawn[0, 2, :, 1], filt.mean[0, :, 1] + chol @ z[0, 2, :, 1])


def test_the_filter_refuses_what_it_cannot_filter():
    with pytest.raises(ValueError, match="needs a noise std > 0"):
        _filter(_model(), noise_mps=0.0)
    world = make_world(1, **FIELD)
    with pytest.raises(ValueError, match="no current_error model"):
        CurrentErrorFilter(world.drift, 1, 0.01)


# -------------------------------------------------------------------------- the drift


def test_the_target_drifts_with_forecast_plus_error():
    world = make_world(2, seed=4, current_error=True, **FIELD)
    world.reset()
    drift = world.drift
    start = world.target_m.copy()
    a1 = drift.error.advance(drift.coeffs, 4, world.episode_id, np.array([1, 1]))
    world.step(np.zeros((2, 4, 2)))
    np.testing.assert_array_equal(drift.coeffs, a1)

    def truth(pos, time_s):  # the midpoint rule, by hand, with a(1)
        return drift.forecast_current(pos, time_s) + drift.error.error_at(a1, pos)

    half = start + 60.0 * truth(start, np.zeros(2))
    expected = start + 120.0 * truth(half, np.full(2, 60.0))
    np.testing.assert_allclose(world.target_m, expected, rtol=1e-12)
    forecast_only = start + 120.0 * drift.forecast_current(
        start + 60.0 * drift.forecast_current(start, np.zeros(2)), np.full(2, 60.0)
    )
    assert np.abs(world.target_m - forecast_only).max() > 1.0  # the error moved it


def test_futures_carry_the_error_of_the_same_episode():
    config = load_scenario("paper", current_error=True, **FIELD)
    world = World(config, 3, seed=11)
    world.reset(episode_ids=np.array([7, 2, 40]))
    track = [world.target_m.copy()]
    for _ in range(20):
        world.step(np.zeros((3, 4, 2)))
        track.append(world.final_target_m.copy())
    futures = FutureSampler(config, chunk=2).sample(11, np.array([7, 2, 40]), num_steps=20)
    np.testing.assert_allclose(futures.track_m, np.stack(track, axis=1), rtol=1e-12, atol=1e-9)


def test_episodes_are_reproducible_by_seed_and_episode_whatever_the_batch():
    one = make_world(1, seed=5, current_error=True, measure_currents=True, **FIELD)
    many = make_world(4, seed=5, current_error=True, measure_currents=True, **FIELD)
    one.reset(episode_ids=np.array([3]))
    many.reset(episode_ids=np.array([0, 1, 3, 2]))
    for _ in range(5):
        obs_one, *_ = one.step(np.zeros((1, 4, 2)))
        obs_many, *_ = many.step(np.zeros((4, 4, 2)))
    np.testing.assert_array_equal(one.drift.coeffs[0], many.drift.coeffs[2])
    np.testing.assert_allclose(one.target_m[0], many.target_m[2], rtol=1e-12)
    np.testing.assert_allclose(obs_one[0], obs_many[2], rtol=1e-6)
    other_seed = make_world(1, seed=6, current_error=True, **FIELD)
    other_seed.reset(episode_ids=np.array([3]))
    np.testing.assert_array_equal(other_seed.drift.coeffs, one.drift.error.initial(6, [3]))
    assert not np.allclose(other_seed.drift.coeffs, one.drift.error.initial(5, [3]))


def test_measuring_changes_no_trajectory_and_no_other_observation():
    base = make_world(3, seed=2, current_error=True, **FIELD)
    measured = make_world(3, seed=2, current_error=True, measure_currents=True, **FIELD)
    obs_a, obs_b = base.reset(), measured.reset()
    actions = rng.uniform(0, np.arange(3), rng.EPISODE, 9, 8).reshape(3, 4, 2) * 2 - 1
    for _ in range(30):
        np.testing.assert_array_equal(obs_b[..., :8], obs_a)
        obs_a, *_ = base.step(actions)
        obs_b, *_ = measured.step(actions)
        np.testing.assert_array_equal(measured.pos_m, base.pos_m)
        np.testing.assert_array_equal(measured.target_m, base.target_m)


# --------------------------------------------------------------- measurements in the world


def _measuring_world(num_envs=2, seed=0, **overrides):
    config = load_scenario("measured-currents", **{"field_path": str(MARACOOS), **overrides})
    world = World(config, num_envs, seed)
    return world, world.reset()


def test_the_preset_is_the_papers_world_on_the_maracoos_field_with_error_and_measurement():
    config = load_scenario("measured-currents")
    e, d = config.env, config.drift
    assert (e.num_agents, e.area_m, e.step_s, e.max_speed_mps, e.sonar_range_m) == (
        4,
        20_000.0,
        120.0,
        4.0,
        1_000.0,
    )
    assert (d.drift, d.target_speed, d.current_error, e.measure_currents) == (
        "field",
        1.0,
        True,
        True,
    )
    assert Path(d.field_path).name == MARACOOS.name


def test_a_measurement_is_the_true_current_at_the_true_position_plus_scaled_noise():
    world, _ = _measuring_world(2, seed=3)
    drift = world.drift
    assert world.current_noise_mps == pytest.approx(0.01 * drift.scale)

    def expected(t):
        truth = drift.forecast_current(world.pos_m, np.full((2, 4), t * 120.0))
        truth = truth + drift.error.error_at(drift.coeffs[:, None], world.pos_m)
        noise = rng.normal(3, world.episode_id, rng.MEASURE, t, 8).reshape(2, 4, 2)
        return truth + world.current_noise_mps * noise

    np.testing.assert_allclose(world.current_measured_mps, expected(0), rtol=1e-12)
    actions = np.full((2, 4, 2), 0.5)
    for t in (1, 2, 3):
        world.step(actions)
        np.testing.assert_allclose(world.current_measured_mps, expected(t), rtol=1e-12)


def test_observation_columns_have_the_documented_order_shape_and_units():
    world, obs = _measuring_world(3, seed=1)
    names = world.observations.names()
    first = names.index("current_east_self")
    assert names[first:] == [
        "current_east_self",
        "current_north_self",
        "current_east_other1",
        "current_north_other1",
        "current_east_other2",
        "current_north_other2",
        "current_east_other3",
        "current_north_other3",
    ]
    assert first == 8 and obs.shape == (3, 4, 16) and obs.dtype == np.float32
    low, high = world.observations.bounds()
    np.testing.assert_array_equal(low[8:], -1.0)
    np.testing.assert_array_equal(high[8:], 1.0)

    def check(obs):
        unit = np.clip(world.current_measured_mps / 4.0, -1.0, 1.0)  # / max_speed_mps
        for i, order in enumerate(([0, 1, 2, 3], [1, 0, 2, 3], [2, 0, 1, 3], [3, 0, 1, 2])):
            want = unit[:, order].reshape(3, 8).astype(np.float32)
            np.testing.assert_array_equal(obs[:, i, 8:], want)

    check(obs)
    for _ in range(3):
        obs, *_ = world.step(np.zeros((3, 4, 2)))
        check(obs)


def test_autoreset_observes_the_new_episodes_first_measurement():
    world, _ = _measuring_world(2, seed=0, max_steps=3)
    for _ in range(3):
        obs, _, _, truncated, info = world.step(np.zeros((2, 4, 2)))
    assert truncated.all() and (world.t == 0).all()
    fresh, _ = _measuring_world(2, seed=0, max_steps=3)
    fresh.start_episodes(np.arange(2), world.episode_id)
    np.testing.assert_allclose(world.current_measured_mps, fresh.current_measured_mps, rtol=1e-12)
    np.testing.assert_array_equal(obs[..., 8:], fresh.observe()[..., 8:])
    assert not np.array_equal(info["final_obs"][..., 8:], obs[..., 8:])


def test_state_dict_round_trip_continues_the_same_measurements():
    world, _ = _measuring_world(2, seed=8)
    for _ in range(5):
        world.step(np.full((2, 4, 2), 0.3))
    state = world.state_dict()
    assert state["current_measured_mps"].shape == (2, 4, 2)
    assert state["drift"]["coeffs"].shape == (2, 64, 2)
    copy, _ = _measuring_world(2, seed=0)
    copy.load_state_dict(state)
    for _ in range(20):  # across a noise block (16 steps)
        a, *_ = world.step(np.full((2, 4, 2), -0.2))
        b, *_ = copy.step(np.full((2, 4, 2), -0.2))
        np.testing.assert_array_equal(a, b)


def test_the_filter_tracks_the_world_from_its_own_measurements():
    world, _ = _measuring_world(4, seed=2)
    filt = CurrentErrorFilter.for_world(world)
    filt.update(world.pos_m, world.current_measured_mps, world.t * 120.0)
    prior_rms = math.sqrt(
        (world.drift.error.error_at(world.drift.coeffs, world.target_m) ** 2).mean()
    )
    rng_actions = rng.uniform(0, np.arange(4), rng.EPISODE, 7, 8).reshape(4, 4, 2) * 2 - 1
    for _ in range(60):
        world.step(rng_actions)
        filt.predict()
        filt.update(world.pos_m, world.current_measured_mps, world.t * 120.0)
    # at the AUVs themselves the posterior mean error is close to the truth's
    mean, std = filt.error_mean_std(world.pos_m)
    truth = world.drift.error.error_at(world.drift.coeffs[:, None], world.pos_m)
    assert np.sqrt(((mean - truth) ** 2).mean()) < 0.25 * prior_rms
    assert (std < world.drift.error.std_at(world.pos_m)).all()
    cov = filt.cov  # updated in place without a symmetrising pass: still symmetric, PSD
    assert np.abs(cov - np.swapaxes(cov, -1, -2)).max() < 1e-12
    assert np.linalg.eigvalsh(cov).min() > 0.0


def test_memory_obs_dim_counts_the_current_columns():
    config = load_scenario("measured-currents")
    assert obs_dim(config) == 16
    world, obs = _measuring_world(1)
    assert obs.shape[-1] == obs_dim(config) == world.obs_dim


# ----------------------------------------------------------------------------- config


def test_defaults_leave_every_scenario_dict_as_before():
    for name in ("paper", "synthetic", "tiny", "varying"):
        d = load_scenario(name).to_dict()
        for key in ("measure_currents", "current_noise_mps"):
            assert key not in d["env"]
        assert not [k for k in d["drift"] if k.startswith("current_error")]
    d = load_scenario("measured-currents").to_dict()
    assert d["env"]["measure_currents"] is True and "current_noise_mps" not in d["env"]
    assert d["drift"]["current_error"] is True
    assert not [k for k in d["drift"] if k.startswith("current_error_")]
    d = load_scenario("measured-currents", current_error_tau_s=3_600.0).to_dict()
    assert d["drift"]["current_error_tau_s"] == 3_600.0
    assert EnvConfig().current_noise_mps == 0.01


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"current_error": True}, r"current_error=True is not allowed: needs drift=field"),
        ({"measure_currents": True}, r"measure_currents=True is not allowed: needs drift=field"),
        ({"current_error": "yes", **FIELD}, r"current_error='yes' is not allowed: true/false"),
        (
            {"current_error_length_m": 5_000.0, **FIELD},
            r"current_error_length_m=5000.0 is not allowed: only current_error=true reads it",
        ),
        (
            {"current_error_std_mps": 0.1, **FIELD},
            r"current_error_std_mps=0.1 is not allowed: only current_error=true reads it",
        ),
        (
            {"current_noise_mps": 0.02, **FIELD},
            r"current_noise_mps=0.02 is not allowed: only measure_currents=true reads it",
        ),
        (
            {"current_error": True, "current_error_waves": 0, **FIELD},
            r"current_error_waves=0 is not allowed: must be an integer from 1 to 4096",
        ),
        (
            {"current_error": True, "current_error_length_m": 0.0, **FIELD},
            r"current_error_length_m=0.0 is not allowed: must be a number from 0.001",
        ),
        (
            {"current_error": True, "current_error_tau_s": -1.0, **FIELD},
            r"current_error_tau_s=-1.0 is not allowed: must be a number from 0.001",
        ),
        (
            {"current_error": True, "current_error_std_mps": -0.1, **FIELD},
            r"current_error_std_mps=-0.1 is not allowed: must be a number from 0 to 100",
        ),
        (
            {"measure_currents": True, "current_noise_mps": -0.01, **FIELD},
            r"current_noise_mps=-0.01 is not allowed: must be a number from 0 to 100",
        ),
        ({"measure_currents": 1, **FIELD}, r"measure_currents=1 is not allowed: true/false"),
    ],
)
def test_config_refusals_name_the_key(overrides, message):
    with pytest.raises(ConfigError, match=message):
        load_scenario("paper", **overrides)


def test_a_world_refuses_to_measure_a_drift_without_a_current_field():
    config = load_scenario("paper", measure_currents=True, **FIELD)
    with pytest.raises(ConfigError, match=r"measure_currents=true needs a drift with a current"):
        World(config, 1, drift=StillDrift())


def test_options_off_the_field_world_is_the_one_before():
    """Bit for bit: the ``field_current_16`` digest of tests/sim/test_world_regression.py,
    recorded before this world existed, still holds; here what it cannot see."""
    world = make_world(2, **FIELD)
    obs = world.reset()
    assert obs.shape == (2, 4, 8) and world.current_measured_mps is None
    assert world.drift.error is None and world.drift.state_dict() == {}
    assert "current_measured_mps" not in world.state_dict()
    pos = np.array([[1_000.0, 2_000.0], [15_000.0, 3_000.0]])
    np.testing.assert_array_equal(
        world.drift.velocity(pos, np.zeros(2)), world.drift.forecast_current(pos, np.zeros(2))
    )


def test_float32_normal_draws_are_the_float64_ones_to_float32_precision():
    ids = np.arange(50)
    z64 = rng.normal(3, ids, rng.CURRENT, 4, 9)
    z32 = rng.normal(3, ids, rng.CURRENT, 4, 9, np.float32)
    assert z64.dtype == np.float64 and z32.dtype == np.float32 and z32.shape == (50, 9)
    np.testing.assert_allclose(z32, z64, rtol=0, atol=5e-6)


def test_the_posterior_current_is_the_forecast_plus_the_posterior_error():
    model = _model(std_mps=(0.1, 0.1), num_waves=3)
    filt = _filter(model, num_envs=2)
    filt.mean[1] = 1.0
    pts = np.array([[[0.0, 0.0], [5_000.0, 1_000.0]]] * 2)  # [B=2, P=2, 2]
    mean, std = filt.current_mean_std(pts, np.zeros(2))
    np.testing.assert_allclose(mean[0], [[0.3, 0.0], [0.3, 0.0]])  # the prior: the forecast
    np.testing.assert_allclose(std, 0.1, rtol=1e-6)
    err = model.error_at(np.ones((6, 2)), pts[1])
    np.testing.assert_allclose(mean[1], np.array([0.3, 0.0]) + err, rtol=1e-6)


def test_auvs_in_the_current_are_carried_by_the_truth():
    world = make_world(
        2, seed=1, current_error=True, auv_in_current=True, position_noise_m=0.0, **FIELD
    )
    world.reset()
    before = world.pos_m.copy()
    world.step(np.zeros((2, 4, 2)))
    drift = world.drift  # a(1), the step's error, drawn at the step's start
    time = np.full((2, 4), 60.0)  # mid-step
    truth = drift.forecast_current(before, time) + drift.error.field_error(drift.coeffs, before)
    expected = np.clip(before + 120.0 * truth, 0.0, 20_000.0)
    np.testing.assert_allclose(world.pos_m, expected, rtol=1e-12)


def test_error_maps_are_matched_to_the_fields_own_cells_only():
    from dataclasses import replace

    from matsmi.ocean.fields import CurrentField, read_current_field

    field = read_current_field(MARACOOS)
    regridded = replace(field, provenance={**field.provenance, "grid": {"method": "griddata"}})
    with pytest.raises(DataError, match=r"was regridded.*current_error_std_mps"):
        file_error_std_mps(MARACOOS, regridded)
    narrow = CurrentField(
        field.x_m[:-1],
        field.y_m,
        field.time_s,
        field.u_mps[..., :-1],
        field.v_mps[..., :-1],
        field.valid[:, :-1],
        field.provenance,
    )
    with pytest.raises(DataError, match=r"'u_err' has \(187, 196\) cells, the field \(187, 195\)"):
        file_error_std_mps(MARACOOS, narrow)
    components = {**field.provenance["components"]}
    components["u"] = {**components["u"], "coordinates": ["lon_rho", "lat_rho"]}
    elsewhere = replace(field, provenance={**field.provenance, "components": components})
    with pytest.raises(DataError, match=r"not on the field's regular lon_rho/lat_rho grid"):
        file_error_std_mps(MARACOOS, elsewhere)


def test_the_worlds_memory_counts_the_error_model():
    plain = make_world(4, **FIELD)
    world = make_world(4, current_error=True, measure_currents=True, **FIELD)
    extra = world.memory_bytes() - plain.memory_bytes()
    m = world.drift.error.num_features
    assert extra >= world.drift.error.std_mps.nbytes + world.drift.coeffs.nbytes
    assert world.drift.coeffs.nbytes == 4 * m * 2 * 8


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 2**40), steps=st.integers(1, 30), noise=st.floats(0.0, 0.5))
def test_observations_stay_in_their_bounds_and_hold_the_measurements(seed, steps, noise):
    world, obs = _measuring_world(2, seed=seed, max_steps=10, current_noise_mps=noise)
    low, high = world.observations.bounds()
    actions = rng.uniform(seed, np.arange(2), rng.EPISODE, 9, 8).reshape(2, 4, 2) * 2 - 1
    for _ in range(steps):
        assert ((obs >= low) & (obs <= high)).all()
        own = np.clip(world.current_measured_mps / 4.0, -1.0, 1.0).astype(np.float32)
        np.testing.assert_array_equal(obs[:, :, 8:10], own)
        obs, *_ = world.step(actions)


def test_known_currents_are_the_forecast_and_noise_the_world_uses():
    from matsmi.sim.current_error import KnownCurrents

    config = load_scenario("measured-currents")
    known = KnownCurrents(config)
    world = World(config, num_envs=2, seed=0)
    assert known.noise_mps == world.current_noise_mps
    pos = np.array([[[5000.0, 5000.0], [15000.0, 2000.0]]] * 2)  # [2, 2, 2]
    time = np.zeros((2, 2))
    np.testing.assert_array_equal(
        known.forecast_current(pos, time), world.drift.forecast_current(pos, time)
    )
    with pytest.raises(ValueError, match="no current_error model: nothing to know"):
        KnownCurrents(config.replace(current_error=False, measure_currents=False))
