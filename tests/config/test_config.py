"""Configuration: presets, overrides, and every refused value with its message."""

from __future__ import annotations

import re
from dataclasses import fields

import pytest

from matsmi import make_env, make_world
from matsmi.config import (
    ALGOS,
    PPO_ALGOS,
    TRAIN_ALGOS,
    MaddpgConfig,
    PpoConfig,
    RunConfig,
    load_scenario,
    make_train_config,
    own_train_values,
    parse_override,
    train_config_class,
    value_text,
)
from matsmi.errors import ConfigError


def test_paper_preset_matches_the_paper():
    c = load_scenario("paper")
    assert c.name == "paper"
    assert c.env.area_m == 20_000 and c.env.num_agents == 4 and c.env.step_s == 120
    assert c.env.max_speed_mps == 4 and c.env.sonar_range_m == 1_000
    assert c.env.starts() == ((0, 0), (20_000, 0), (0, 20_000), (20_000, 20_000))
    assert c.map.map_memory_steps == 50 and c.map.visual_cells == 10
    assert c.drift.drift == "library" and c.drift.target_speed == 1.0


def test_overrides_by_name_and_by_section():
    c = load_scenario("paper", target_speed=3.0, sonar="sector_scan", **{"map.cell_m": 500})
    assert c.drift.target_speed == 3.0
    assert c.env.sonar == "sector_scan"
    assert c.map.cell_m == 500.0
    assert isinstance(c.map.cell_m, float)


def test_round_trip_through_dict():
    c = load_scenario("tiny")
    again = load_scenario(
        "paper",
        **{
            f"{s}.{k}": v
            for s in ("env", "drift", "map", "reward")
            for k, v in c.to_dict()[s].items()
        },
    )
    assert again.to_dict()["env"] == c.to_dict()["env"]


def test_yaml_file_scenario(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("env:\n  max_steps: 123\ndrift:\n  target_speed: 2\n")
    c = load_scenario(path)
    assert c.env.max_steps == 123 and c.drift.target_speed == 2.0 and c.name == "mine"
    path.write_text("env:\n  max_steps: 321\ndrift:\n  target_speed: 2\n")  # same size, edited
    assert load_scenario(path).env.max_steps == 321  # read afresh, not the parse kept before
    assert load_scenario(path, max_steps=5).env.max_steps == 5
    assert load_scenario(path).env.max_steps == 321  # an override leaves the kept parse alone


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"target_speed": -1.0}, r"target_speed=-1\.0 is not allowed: must be a speed in m/s, > 0"),
        ({"max_speed_mps": -4.0}, r"max_speed_mps=-4\.0 .*> 0"),
        ({"max_steps": 0}, r"max_steps=0 is not allowed: must be an integer >= 1"),
        ({"max_steps": 2.5}, r"max_steps=2\.5 .*integer"),
        ({"num_agents": 0}, r"num_agents=0 .*integer >= 1"),
        ({"num_agents": 5}, r"num_agents=5 .*at most 4 with the default corner starts"),
        ({"sonar": "laser"}, r"sonar='laser' .*one of disk, sector_scan"),
        ({"drift": "wind"}, r"drift='wind' .*one of library, field, synthetic"),
        ({"observation": "pixels"}, r"observation='pixels' .*one of coords, matsmi"),
        ({"position_noise_m": -1.0}, r"position_noise_m=-1\.0 .*from 0 to 1e\+07 \(metres\)"),
        ({"beam_width_deg": 400.0}, r"beam_width_deg=400\.0 .*\(0, 360\]"),
        ({"cell_m": 0.0}, r"cell_m=0\.0 .*from 0\.001 to 1e\+07"),
        ({"cell_m": 50_000.0}, r"cell_m=50000\.0 .*must not exceed area_m=20000"),
        ({"features": "blur"}, r"features='blur' .*one of rays, sectors"),
        ({"drift": "field"}, r"field_path=None .*drift=field needs field_path"),
        ({"drift": "synthetic", "target_speed": None}, r"drift=synthetic needs a target_speed"),
        (
            {"start_positions_m": [[0, 0], [100, 0]]},
            r"start_positions_m=.* needs at least num_agents=4 positions, got 2",
        ),
        (
            {"start_positions_m": [[0, 0], [100, 0], [0, 100], [25_000, 0]]},
            r"start_positions_m\[3\]=\(25000\.0, 0\.0\) .*inside D = \[0, 20000\]\^2",
        ),
        (
            {"start_positions_m": [[0, 0], [10, 0], [0, 100], [100, 100]]},
            r"starts 0 and 1 are 10 m apart, closer than min_separation_m=50",
        ),
        ({"bogus": 1}, r"unknown config key 'bogus'; known keys: "),
        ({"env.target_speed": 1.0}, r"unknown config key 'env\.target_speed'"),
        ({"shared_reward": "yes"}, r"shared_reward='yes' .*true/false"),
    ],
)
def test_bad_values_are_refused_with_a_clear_message(overrides, message):
    with pytest.raises(ConfigError, match=message):
        load_scenario("paper", **overrides)


def test_make_world_and_make_env_take_every_field():
    with pytest.raises(ConfigError, match="max_steps=0"):
        make_world(2, max_steps=0)
    with pytest.raises(ConfigError, match="unknown config key 'nope'"):
        make_env(nope=3)
    world = make_world(2, target_speed=3.0, sonar="sector_scan", max_steps=7)
    assert world.config.drift.target_speed == 3.0 and world.max_steps == 7


def test_unknown_preset_and_missing_file():
    with pytest.raises(ConfigError, match=r"unknown scenario preset 'atlantis'; presets: .*paper"):
        load_scenario("atlantis")
    with pytest.raises(ConfigError, match=r"scenario file 'nowhere\.yaml' does not exist"):
        load_scenario("nowhere.yaml")


def test_bad_yaml_and_bad_override_text(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("env: [1, 2\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_scenario(path)
    with pytest.raises(ConfigError, match=r"override 'sonar' must look like key=value"):
        parse_override("sonar")
    assert parse_override("start_positions_m=[[1, 2]]") == ("start_positions_m", [[1, 2]])


def test_num_envs_refused():
    with pytest.raises(ValueError, match=r"num_envs=0 is not allowed: must be an integer >= 1"):
        make_world(0)


# ---------------------------------------------------------------- training configs
MADDPG_KEYS = sorted({f.name for f in fields(MaddpgConfig)} - {f.name for f in fields(RunConfig)})
PPO_KEYS = sorted({f.name for f in fields(PpoConfig)} - {f.name for f in fields(RunConfig)})


@pytest.mark.parametrize(
    ("algo", "key", "value", "instead"),
    [
        ("mappo", "gamma", 0.99, "PPO's discount is ppo_gamma"),
        ("ippo", "actor_lr", 0.01, "PPO's learning rate (actor and critic) is ppo_lr"),
        (
            "mappo",
            "noise_start",
            0.3,
            "PPO explores by its Gaussian actor, whose first std is init_action_std",
        ),
        ("matsmi", "ppo_gamma", 0.9, "MADDPG's discount is gamma"),
        ("maddpg", "ppo_lr", 0.01, "MADDPG's learning rates are actor_lr and critic_lr"),
        (
            "matsmi",
            "warm_start",
            "spiral",
            "only mappo and ippo warm-start; MADDPG learners start from scratch",
        ),
    ],
)
def test_a_key_of_another_algorithm_is_refused_with_the_key_this_one_uses(
    algo, key, value, instead
):
    article = "an" if algo == "ippo" else "a"
    expected = f"training key {key}={value_text(value)} is not {article} {algo} setting: {instead}"
    with pytest.raises(ConfigError, match=f"^{re.escape(expected)}$"):
        make_train_config(algo=algo, **{key: value})


@pytest.mark.parametrize(
    ("algo", "key"),
    [(a, k) for a in PPO_ALGOS for k in MADDPG_KEYS] + [(a, k) for a in ALGOS for k in PPO_KEYS],
)
def test_every_key_of_the_other_algorithm_is_refused(algo, key):
    with pytest.raises(ConfigError, match=rf"training key {key}=.* is not an? {algo} setting: \w"):
        make_train_config(algo=algo, **{key: getattr(train_config_class(algo), key, 1)})


def test_each_algorithm_gets_its_own_config_with_every_shared_key():
    shared = {f.name: f.default for f in fields(RunConfig) if f.name != "algo"}
    for algo in TRAIN_ALGOS:
        cfg = make_train_config(algo=algo, **shared)
        assert type(cfg) is (PpoConfig if algo in PPO_ALGOS else MaddpgConfig)
        assert cfg.algo == algo
    assert type(make_train_config()) is MaddpgConfig  # algo defaults to matsmi
    assert not hasattr(make_train_config(algo="mappo"), "gamma")
    assert not hasattr(make_train_config(algo="maddpg"), "ppo_gamma")
    assert make_train_config(algo="mappo", warm_start="spiral").warm_starts()
    assert not make_train_config(algo="matsmi").warm_starts()


def test_an_unknown_training_key_or_algorithm_is_refused():
    with pytest.raises(ConfigError, match=r"unknown training key 'gama'; known keys: actor_lr,"):
        make_train_config(algo="mappo", gama=0.9)
    with pytest.raises(ConfigError, match=r"algo='dqn' is not allowed: must be one of matsmi,"):
        make_train_config(algo="dqn", gamma=0.9)
    with pytest.raises(ConfigError, match=r"algo='mappo' is not allowed: must be one of matsmi"):
        MaddpgConfig(algo="mappo")


def test_a_saved_run_keeps_only_its_algorithms_keys():
    every = {k: 1 for k in MADDPG_KEYS + PPO_KEYS}
    assert set(own_train_values({"algo": "mappo", **every})) == {"algo", *PPO_KEYS}
    assert set(own_train_values({**every, "nonsense": 1})) == {*MADDPG_KEYS, "nonsense"}
