"""matsmi.memory: a run's memory estimated from its settings, refused before anything is allocated.
No test allocates big memory: the huge settings are refused up front,
and the estimates are compared with tracemalloc's peak on small worlds only."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from matsmi import memory
from matsmi.config import load_scenario, make_train_config
from matsmi.errors import ConfigError, DataError
from matsmi.memory import (
    MAX_RUN_BYTES,
    available_bytes,
    check_evaluation_memory,
    check_training_memory,
    check_world_memory,
    world_parts,
)
from matsmi.sim.world import World

TINY = load_scenario("tiny")
PAPER = load_scenario("paper", drift="synthetic")


def test_available_memory_is_the_smaller_of_the_machine_and_the_cap(tmp_path, monkeypatch):
    meminfo = tmp_path / "meminfo"
    meminfo.write_text("MemTotal: 8000000 kB\nMemAvailable:    2000000 kB\n")
    monkeypatch.setattr(memory, "MEMINFO", meminfo)
    assert available_bytes() == (2000000 * 1024.0, "available on this machine (MemAvailable)")
    meminfo.write_text(f"MemAvailable: {10 * MAX_RUN_BYTES // 1024} kB\n")
    assert available_bytes()[0] == MAX_RUN_BYTES
    monkeypatch.setattr(memory, "MEMINFO", tmp_path / "absent")
    assert available_bytes()[0] == MAX_RUN_BYTES


def test_a_small_world_is_accepted():
    assert 0 < check_world_memory(TINY, 16) < 50e6


def test_a_fine_map_in_many_environments_is_refused_naming_the_setting():
    with pytest.raises(
        ConfigError,
        match=r"a world of 1000 environments would need about .* GiB of memory, more than the "
        r".* its exploration map alone needs .*; lower num_envs, or the map's size "
        r"\(a larger cell_m\)",
    ):
        World(TINY.replace(cell_m=2.0), 1000)


def test_a_huge_belief_sample_is_refused():
    config = PAPER.replace(reward="belief", belief_samples=2**20)
    with pytest.raises(ConfigError, match=r"belief sample alone needs .*; lower belief_samples"):
        World(config, 256)


def test_a_huge_planning_sample_is_refused_before_its_array_is_made():
    from matsmi.planning.cache import draw_sample

    with pytest.raises(
        ConfigError,
        match=r"a sample of 100000000 target futures would need about 61\.1 GiB .* lower the "
        r"sample size \(plan --samples\)",
    ):
        draw_sample(TINY, 0, 0, 10**8)


def test_a_huge_replay_buffer_is_refused():
    train = make_train_config(algo="matsmi", buffer_size=10**8)
    with pytest.raises(ConfigError, match=r"replay buffer alone needs .*; lower buffer_size"):
        check_training_memory(train, TINY)
    check_training_memory(make_train_config(algo="matsmi"), TINY)  # the defaults fit


def test_a_huge_ppo_rollout_is_refused():
    train = make_train_config(algo="mappo", rollout_steps=100_000, num_envs=100_000)
    with pytest.raises(
        ConfigError, match=r"PPO rollout alone needs .* TiB; lower rollout_steps or num_envs"
    ):
        check_training_memory(train, TINY)
    check_training_memory(make_train_config(algo="mappo"), TINY)


def test_an_evaluation_of_many_episodes_counts_their_records():
    check_evaluation_memory(TINY, 16, 1000)
    with pytest.raises(ConfigError, match=r"episode records alone needs"):
        check_evaluation_memory(TINY, 16, 10**12)


def _peak_bytes(config, num_envs: int) -> int:
    tracemalloc.start()
    try:
        world = World(config, num_envs)
        world.reset()
        actions = np.random.default_rng(0).uniform(-1, 1, (num_envs, config.env.num_agents, 2))
        for _ in range(3):
            world.step(actions)
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


@pytest.mark.parametrize(
    ("overrides", "num_envs"),
    [
        ({"cell_m": 100.0}, 8),
        ({"cell_m": 20.0, "area_m": 4000.0}, 16),
        ({"cell_m": 100.0, "features": "sectors", "observation": "matsmi"}, 8),
        ({"reward": "belief", "belief_samples": 2048}, 16),
    ],
)
def test_the_estimate_is_within_a_factor_two_of_the_peak(overrides, num_envs):
    config = PAPER.replace(**overrides)
    estimate = sum(size for size, _ in world_parts(config, num_envs).values())
    peak = _peak_bytes(config, num_envs)
    assert peak / 2 <= estimate <= 2 * peak, (estimate, peak)


def test_a_netcdf_declaring_huge_dimensions_is_refused_before_reading(tmp_path):
    netCDF4 = pytest.importorskip("netCDF4")
    from matsmi.ocean.library import build_library

    path = tmp_path / "huge.nc"
    with netCDF4.Dataset(path, "w") as ds:
        ds.featureType = "trajectory"
        ds.createDimension("trajectory", 100_000)
        ds.createDimension("obs", 100_000)
        names = ds.createVariable("drifter_names", str, ("trajectory",))
        names.cf_role = "trajectory_id"
        for name, attrs in (
            ("lon", {"standard_name": "longitude", "units": "degree_east"}),
            ("lat", {"standard_name": "latitude", "units": "degree_north"}),
            ("time", {"standard_name": "time", "units": "seconds since 2022-01-01"}),
        ):
            var = ds.createVariable(
                name,
                "f8",
                ("trajectory", "obs"),
                zlib=True,
                chunksizes=(100, 100),
                fill_value=np.nan,
            )  # no chunk written: the file stays a few kB
            var.setncatts(attrs)
    assert path.stat().st_size < 100_000
    with pytest.raises(
        DataError,
        match=r"huge\.nc: reading it would need about .* GiB of memory, .* its lon, lat, time "
        r"\(trajectory=100000, obs=100000\) alone needs .*; lower the sizes the file declares",
    ):
        build_library(path, tmp_path / "lib.npz")


@pytest.mark.parametrize(
    "overrides",
    [
        {},
        {"observation": "matsmi", "observe_belief": True, "observe_start": True},
        {"observe_belief": True, "observe_belief_sectors": True, "pinger_range_m": 3000.0},
        {"observe_step_fraction": True, "observe_target_speed": True, "num_agents": 2},
        {"cell_m": 333.0, "sonar_range_m": 1234.0},
        {"pinger_range_m": 3000.0, "observe_start": True, "num_agents": 3},
    ],
)
def test_the_sizes_written_out_here_are_the_simulators(overrides):
    from matsmi.sim import exploration
    from matsmi.sim.observations import ObservationBuilder

    config = PAPER.replace(**overrides)
    assert memory.obs_dim(config) == ObservationBuilder(config).obs_dim
    e, m = config.env, config.map
    assert memory.grid_cells(e.area_m, m.cell_m) == exploration.grid_cells(e.area_m, m.cell_m)
    reach = exploration.sonar_reach(e.sonar_range_m, m.cell_m)
    assert memory.sonar_reach(e.sonar_range_m, m.cell_m) == reach
