"""The PPO warm start (matsmi.rl.warm_start): the tracking teacher, DAgger, and its run files."""

from __future__ import annotations

import csv

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from matsmi.cli import app
from matsmi.config import load_scenario, make_train_config
from matsmi.errors import ConfigError
from matsmi.planning.optimize import spiral_positions
from matsmi.rl.train import Trainer, train
from matsmi.rl.warm_start import teacher_route, tracking_actions
from matsmi.sim.world import World

WARM = {
    "algo": "mappo",
    "episodes": 32,
    "num_envs": 16,
    "rollout_steps": 8,
    "minibatches": 2,
    "ppo_epochs": 2,
    "eval_every": 32,
    "eval_episodes": 100,
    "checkpoint_every": 32,
    "hidden": 32,
    "warm_start": "spiral",
    "warm_rounds": 3,
    "warm_epochs": 20,
}


def _scenario(**overrides):
    return load_scenario("tiny", observe_step_fraction=True, **overrides)


def _rows(path):
    with path.open() as fh:
        return list(csv.DictReader(fh))


def test_tracking_actions_by_hand():
    route = np.array([[[0.0, 0.0]], [[120.0, -90.0]], [[5000.0, 0.0]]])  # [T + 1 = 3, N = 1, 2]
    pos = np.zeros((3, 1, 2))
    t = np.array([0, 1, 5])  # step 5 is past the route: its last row
    got = tracking_actions(route, pos, t, max_move_m=480.0)
    np.testing.assert_allclose(got[0, 0], [0.25, -0.1875])  # 150 m away: a part step
    np.testing.assert_allclose(got[1, 0], [1.0, 0.0])  # 5 km away: full speed, length 1
    np.testing.assert_allclose(got[2, 0], [1.0, 0.0])


def test_the_tracking_teacher_flies_the_route_exactly():
    """On the route the teacher's action is the plan's own: a world driven by it puts every
    AUV on the spiral at every step (until the episode ends)."""
    scen = _scenario(position_noise_m=0.0, sonar_range_m=100.0)  # long episodes
    route = spiral_positions(scen)
    world = World(scen, num_envs=8, seed=3)
    world.reset(3)
    max_move_m = scen.env.max_speed_mps * scen.env.step_s
    checked = 0
    for t in range(scen.env.max_steps):
        world.step(tracking_actions(route, world.pos_m, world.t, max_move_m))
        live = world.t == t + 1  # environments still in their first episode
        np.testing.assert_allclose(
            world.final_pos_m[live], np.broadcast_to(route[t + 1], (live.sum(), 4, 2)), atol=1e-6
        )
        checked += int(live.sum())
    assert checked > 100  # env-steps compared (measured: 154 of 320)


def test_dagger_learns_the_route_and_the_clone_beats_the_untrained_actor(tmp_path):
    scen = _scenario()
    cfg = make_train_config(**WARM)
    untrained = Trainer(cfg, scen, tmp_path / "unused").evaluate()["assr"]
    train(cfg, scen, tmp_path / "run", progress=False)
    rounds = _rows(tmp_path / "run" / "warm_start.csv")
    assert [int(r["round"]) for r in rounds] == [0, 1, 2]
    assert float(rounds[0]["off_route_m"]) == pytest.approx(0.0, abs=1e-6)  # the teacher drives
    assert float(rounds[-1]["mse"]) < float(rounds[0]["mse"])
    evals = _rows(tmp_path / "run" / "evals.csv")
    assert int(evals[0]["episode"]) == 0  # the cloned actor, before any PPO update
    assert float(evals[0]["assr"]) >= untrained + 0.2, (untrained, evals[0]["assr"])


def test_a_heading_clone_fits_the_headings_and_flies_them_at_full_speed(tmp_path):
    scen = _scenario()
    cfg = make_train_config(**{**WARM, "heading_actions": True, "warm_epochs": 5})
    trainer = Trainer(cfg, scen, tmp_path / "clone")
    rows = trainer.warm_start()
    # the fit is of the headings the world flies: its error is bounded by 4 (two unit vectors)
    assert all(0.0 <= r["mse"] <= 4.0 for r in rows)
    obs = trainer.world.reset(3)
    with torch.no_grad():
        action, _ = trainer.learner.actor(torch.from_numpy(obs).transpose(0, 1))
    np.testing.assert_allclose(action.norm(dim=-1).numpy(), 1.0, rtol=1e-6)


def test_the_critic_learns_alone_after_a_warm_start(tmp_path):
    scen = _scenario()
    cfg = make_train_config(**{**WARM, "warm_epochs": 2, "warm_value_updates": 1000})
    cloned = Trainer(cfg, scen, tmp_path / "clone")
    cloned.warm_start()
    run = train(cfg, scen, tmp_path / "run", progress=False)
    assert run.updates > 0
    for p, q in zip(run.learner.actor.parameters(), cloned.learner.actor.parameters(), strict=True):
        torch.testing.assert_close(p, q, rtol=0, atol=0)
    moved = [
        not torch.equal(p, q)
        for p, q in zip(
            run.learner.critic.parameters(), cloned.learner.critic.parameters(), strict=True
        )
    ]
    assert any(moved)


def test_warm_start_through_the_cli(tmp_path):
    run = tmp_path / "run"
    sets = [f"--train-set={k}={v}" for k, v in WARM.items() if k not in ("algo", "warm_epochs")]
    args = [
        "train", "--algo", "mappo", "--scenario", "tiny", "--run-dir", str(run),
        "--set", "observe_step_fraction=true", "--train-set", "warm_epochs=1", *sets,
    ]  # fmt: skip
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    assert len(_rows(run / "warm_start.csv")) == 3
    files = {name: (run / name).read_bytes() for name in ("evals.csv", "warm_start.csv")}
    assert _rows(run / "evals.csv")[0]["episode"] == "0"  # the cloned actor's evaluation
    result = CliRunner().invoke(app, [*args, "--resume"])  # of a finished run: nothing to do
    assert result.exit_code == 0, result.output
    assert {name: (run / name).read_bytes() for name in files} == files  # episode 0 is kept


def test_bad_warm_starts_are_refused():
    with pytest.raises(ConfigError, match=r"warm_start='bayes' is not allowed: must be one of"):
        make_train_config(algo="mappo", warm_start="bayes")
    with pytest.raises(
        ConfigError,
        match=r"warm_start='spiral' is not a matsmi setting: only mappo and ippo warm-start",
    ):
        make_train_config(algo="matsmi", warm_start="spiral")
    with pytest.raises(ConfigError, match=r"warm_rounds=0 is not allowed"):
        make_train_config(algo="mappo", warm_rounds=0)
    cfg = make_train_config(**WARM)
    with pytest.raises(ConfigError, match=r"needs --set observe_step_fraction=true"):
        Trainer(cfg, load_scenario("tiny"), "unused")
    with pytest.raises(ConfigError, match=r"warm_start='sweep' names no teacher"):
        teacher_route("sweep", _scenario(), 0)


# ------------------------------------------------------------------ the closed-loop teacher

BEACON = {"pinger_range_m": 2000.0, "pinger_bearing_noise_deg": 10.0, "observe_belief": True}


def test_the_closed_loop_teacher_labels_what_replan_does_on_its_own_rollout(tmp_path, monkeypatch):
    """Round 0 drives with the labels: they are replan's own actions, autoresets included."""
    from matsmi.policies.registry import make_policy
    from matsmi.rl.warm_start import PolicyTeacher, make_teacher

    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path))
    scen = _scenario(**BEACON)
    teacher = make_teacher("replan", scen, 0, 6)
    assert isinstance(teacher, PolicyTeacher)
    own = make_policy("replan", scen, 6, 0)
    worlds = [World(scen, num_envs=6, seed=2) for _ in range(2)]
    obs = [w.reset(2) for w in worlds]
    own.reset(np.ones(6, dtype=bool))
    heard = 0
    for _ in range(2 * scen.env.max_steps):  # past max_steps: autoresets on both sides
        label, off_m = teacher.label(worlds[0], obs[0])
        action = own.act(obs[1])
        np.testing.assert_array_equal(label, action)
        assert np.isnan(off_m)
        obs[0] = worlds[0].step(label)[0]
        obs[1], _, terminated, truncated, _ = worlds[1].step(action)
        own.reset(terminated | truncated)
        heard += int(worlds[0].heard.any())
    assert heard > 0  # the teacher had pings to act on


def test_a_replan_warm_start_trains_and_needs_information_before_detection(tmp_path, monkeypatch):
    monkeypatch.setenv("MATSMI_CACHE_DIR", str(tmp_path / "cache"))
    cfg = make_train_config(**{**WARM, "warm_start": "replan", "warm_rounds": 2, "warm_epochs": 2})
    with pytest.raises(ConfigError, match=r"warm_start=replan needs information before detection"):
        Trainer(cfg, _scenario(), "unused")
    train(cfg, _scenario(**BEACON), tmp_path / "run", progress=False)
    rounds = _rows(tmp_path / "run" / "warm_start.csv")
    assert [int(r["round"]) for r in rounds] == [0, 1]
    assert all(r["off_route_m"] == "nan" for r in rounds)  # no route to be off
    assert all(float(r["mse"]) >= 0.0 for r in rounds)
