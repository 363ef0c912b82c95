"""MAPPO / IPPO (matsmi.rl.ppo): GAE, bootstrapping, runs, learning."""

from __future__ import annotations

import csv
import sys

import numpy as np
import pytest
import torch
import yaml
from cli_helpers import kill_and_resume
from train_helpers import stop_and_resume
from typer.testing import CliRunner

from matsmi.cli import app
from matsmi.config import load_scenario, make_train_config
from matsmi.errors import ConfigError
from matsmi.rl.maddpg import NonFiniteLoss
from matsmi.rl.ppo import PPO, gae
from matsmi.rl.run_dir import CHECKPOINT_KEYS
from matsmi.rl.train import Trainer, train
from matsmi.sim.observations import ObservationBuilder

TINY_PPO = {
    "algo": "mappo",
    "episodes": 48,
    "num_envs": 8,
    "rollout_steps": 8,
    "minibatches": 2,
    "ppo_epochs": 2,
    "eval_every": 24,
    "eval_episodes": 8,
    "checkpoint_every": 12,
    "hidden": 16,
}


def tiny_cfg(**overrides):
    return make_train_config(**{**TINY_PPO, **overrides})


def _rows(path):
    with path.open() as fh:
        return list(csv.DictReader(fh))


# ------------------------------------------------------------------------------ returns
def test_gae_against_a_hand_computed_case():
    """Env 0 terminates at t=1, env 1 is truncated at t=1; both restart at t=2."""
    g, lam = 0.9, 0.5
    r = torch.tensor([[1.0, 1.0], [2.0, 2.0], [3.0, 3.0]]).unsqueeze(-1)  # [T=3, B=2, N=1]
    v = torch.tensor([[0.5, 0.5], [0.4, 0.4], [0.2, 0.2]]).unsqueeze(-1)
    v_next = torch.tensor([[0.4, 0.4], [9.0, 9.0], [0.7, 0.7]]).unsqueeze(-1)  # 9 = V(final)
    terminated = torch.tensor([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]])
    done = torch.tensor([[0.0, 0.0], [1.0, 1.0], [0.0, 0.0]])
    adv = gae(r, v, v_next, terminated, done, g, lam)[..., 0]
    # t = 2 (the new episodes): a one-step delta, bootstrapped from V(s_3) = 0.7
    d2 = 3.0 + g * 0.7 - 0.2
    # t = 1: env 0 terminated (no bootstrap), env 1 truncated (bootstraps V(final) = 9)
    d1_term, d1_trunc = 2.0 - 0.4, 2.0 + g * 9.0 - 0.4
    # t = 0: chains into t = 1 of the same episode, never into t = 2
    d0 = 1.0 + g * 0.4 - 0.5
    expected = torch.tensor(
        [[d0 + g * lam * d1_term, d0 + g * lam * d1_trunc], [d1_term, d1_trunc], [d2, d2]]
    )
    torch.testing.assert_close(adv, expected)


def test_value_target_bootstraps_through_truncation_only():
    cfg = tiny_cfg(rollout_steps=1, num_envs=3, ppo_gamma=0.9, minibatches=1)
    learner = PPO(cfg, num_agents=2, obs_dim=5, num_envs=3)
    rng = np.random.default_rng(0)
    obs = rng.random((3, 2, 5), dtype=np.float32)
    final = rng.random((3, 2, 5), dtype=np.float32)
    learner.act(obs)
    rewards = np.array([[1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    terminated = np.array([True, False, False])
    truncated = np.array([False, True, False])
    learner.observe(rewards, final, terminated, terminated | truncated)
    _, targets = learner.returns()  # [1, 3, 2]
    with torch.no_grad():
        v_final = learner._values(torch.from_numpy(final))  # [3, 2]
    r = torch.from_numpy(rewards * cfg.reward_scale).float()
    torch.testing.assert_close(targets[0, 0], r[0])  # terminated: the reward alone
    torch.testing.assert_close(targets[0, 1], r[1] + 0.9 * v_final[1])  # truncated: bootstraps
    torch.testing.assert_close(targets[0, 2], r[2] + 0.9 * v_final[2])  # running: bootstraps


# --------------------------------------------------------------------------------- runs
def test_tiny_mappo_and_ippo_train_and_evaluate_through_the_cli(tmp_path):
    runner = CliRunner()
    for algo in ("mappo", "ippo"):
        run = tmp_path / algo
        sets = [f"--train-set={k}={v}" for k, v in TINY_PPO.items() if k != "algo"]
        result = runner.invoke(
            app,
            ["train", "--algo", algo, "--scenario", "tiny", "--run-dir", str(run), *sets],
        )
        assert result.exit_code == 0, result.output
        rows = _rows(run / "metrics.csv")
        # one update per full rollout of num_envs x rollout_steps environment steps
        updates = int(rows[-1]["env_steps"]) // (TINY_PPO["num_envs"] * TINY_PPO["rollout_steps"])
        assert f"trained {algo} for 48 episodes ({updates} learner updates)" in result.output
        assert [int(r["episode"]) for r in rows] == list(range(1, 49))
        assert float(rows[0]["noise_std"]) == pytest.approx(0.5)  # the initial action std
        for name in ("config.yaml", "checkpoint.pt", "policy.pt", "evals.csv"):
            assert (run / name).is_file()
        tb = list((run / "tb").iterdir())
        assert any(p.name.startswith("events.out.tfevents") for p in tb)
        result = runner.invoke(
            app,
            ["evaluate", "--policy", str(run), "--scenario", "tiny", "--episodes", "8"],
        )
        assert result.exit_code == 0, result.output
        assert f"{algo} ({algo})" in result.output


def test_a_ppo_policy_acts_with_its_deterministic_mean(tmp_path):
    from matsmi.rl.policy import load_policy

    run = tmp_path / "run"
    trainer = train(tiny_cfg(episodes=16), load_scenario("tiny"), run, progress=False)
    policy = load_policy(str(run), load_scenario("tiny"))
    obs = trainer.world.reset(5)
    with torch.no_grad():
        mean = trainer.learner.actor.mean(torch.from_numpy(obs).transpose(0, 1))
    np.testing.assert_allclose(policy.act(obs), mean.clamp(-1, 1).transpose(0, 1).numpy())


def test_heading_actions_fly_the_actor_s_heading_at_full_speed(tmp_path):
    from matsmi.rl.policy import load_policy
    from matsmi.rl.ppo import GaussianActor

    actor = GaussianActor(2, 3, 8, 0.5, heading=True)
    x = torch.tensor([[3.0, -4.0], [0.0, 0.0], [0.1, 0.0]])
    np.testing.assert_allclose(actor.to_action(x).numpy(), [[0.6, -0.8], [0.0, 0.0], [1.0, 0.0]])
    plain = GaussianActor(2, 3, 8, 0.5)
    np.testing.assert_allclose(plain.to_action(x).numpy(), [[1.0, -1.0], [0.0, 0.0], [0.1, 0.0]])
    # the learner's samples, the trained policy's means: every action of length 1
    run = tmp_path / "run"
    trainer = train(
        tiny_cfg(episodes=16, heading_actions=True), load_scenario("tiny"), run, progress=False
    )
    obs = trainer.world.reset(5)
    trainer.learner.rollout.t = 0  # a fresh rollout slot for one more act
    sampled = trainer.learner.act(obs)
    np.testing.assert_allclose(np.linalg.norm(sampled, axis=-1), 1.0, rtol=1e-6)
    policy = load_policy(str(run), load_scenario("tiny"))
    acted = policy.act(obs)
    np.testing.assert_allclose(np.linalg.norm(acted, axis=-1), 1.0, rtol=1e-6)
    with torch.no_grad():
        mean = trainer.learner.actor.mean(torch.from_numpy(obs).transpose(0, 1))
    heading = (mean / mean.norm(dim=-1, keepdim=True)).transpose(0, 1).numpy()
    np.testing.assert_allclose(acted, heading, rtol=1e-6)
    assert yaml.safe_load((run / "config.yaml").read_text())["train"]["heading_actions"] is True


def test_maddpg_refuses_heading_actions():
    with pytest.raises(ConfigError, match="MADDPG flies its actor's actions as they are"):
        make_train_config(algo="maddpg", heading_actions=True)


def test_same_seed_same_metrics_twice(tmp_path):
    scen = load_scenario("tiny")
    a = train(tiny_cfg(episodes=24), scen, tmp_path / "a", progress=False)
    b = train(tiny_cfg(episodes=24), scen, tmp_path / "b", progress=False)
    assert a.updates == b.updates > 0
    assert _rows(tmp_path / "a" / "metrics.csv") == _rows(tmp_path / "b" / "metrics.csv")
    for p, q in zip(a.learner.actor.parameters(), b.learner.actor.parameters(), strict=True):
        torch.testing.assert_close(p, q, rtol=0, atol=0)
    train(tiny_cfg(episodes=24, seed=1), scen, tmp_path / "c", progress=False)
    assert _rows(tmp_path / "c" / "metrics.csv") != _rows(tmp_path / "a" / "metrics.csv")


def test_torch_threads_are_part_of_the_run(tmp_path):
    """The run trains with its own thread count, records it, and is reproducible at it."""
    scen = load_scenario("tiny")
    try:
        for name in ("a", "b"):
            train(tiny_cfg(episodes=16, torch_threads=2), scen, tmp_path / name, progress=False)
            assert torch.get_num_threads() == 2
    finally:
        torch.set_num_threads(1)
    saved = yaml.safe_load((tmp_path / "a" / "config.yaml").read_text())
    assert saved["train"]["torch_threads"] == 2
    assert _rows(tmp_path / "a" / "metrics.csv") == _rows(tmp_path / "b" / "metrics.csv")
    with pytest.raises(ConfigError, match="torch_threads=0 is not allowed: must be an integer"):
        tiny_cfg(torch_threads=0)


def test_resume_after_a_kill_continues_exactly(tmp_path, monkeypatch):
    scen = load_scenario("tiny", reward="belief", belief_samples=16)
    full, killed = tmp_path / "full", tmp_path / "killed"
    train(tiny_cfg(), scen, full, progress=False)
    written, trainer = stop_and_resume(tiny_cfg(), scen, killed, monkeypatch, checkpoint=12, past=5)
    assert 12 <= written < 48
    assert trainer.episode == 48
    assert _rows(killed / "metrics.csv") == _rows(full / "metrics.csv")
    assert _rows(killed / "evals.csv") == _rows(full / "evals.csv")


@pytest.mark.slow
def test_resume_after_sigkill_continues_exactly(tmp_path):
    """A real SIGKILL of a ``matsmi train --algo mappo`` process, then ``--resume`` (slow: two
    process starts; the in-process kill above covers the default suite)."""
    values = {**TINY_PPO, "episodes": 240, "eval_every": 80}
    full = tmp_path / "full"
    train(make_train_config(**values), load_scenario("tiny"), full, progress=False)
    killed = tmp_path / "killed"
    sets = [f"--train-set={k}={v}" for k, v in values.items() if k not in ("algo", "episodes")]
    cmd = [sys.executable, "-m", "matsmi", "train", "--algo", "mappo", "--scenario", "tiny"]
    cmd += ["--episodes", "240", "--run-dir", str(killed), *sets]
    kill_and_resume(cmd, killed, episodes=240, rows_before_kill=60)
    assert _rows(killed / "metrics.csv") == _rows(full / "metrics.csv")
    assert _rows(killed / "evals.csv") == _rows(full / "evals.csv")


def test_a_non_finite_loss_stops_cleanly_with_the_last_good_checkpoint_intact(
    tmp_path, monkeypatch
):
    run = tmp_path / "run"
    original = PPO.observe
    calls = {"n": 0}

    def poisoned(self, rewards, *args):
        calls["n"] += 1
        if calls["n"] > 40:  # after the first checkpoints, a reward becomes NaN
            rewards = rewards.copy()
            rewards[0, 0] = np.nan
        original(self, rewards, *args)

    monkeypatch.setattr(PPO, "observe", poisoned)
    sets = [f"--train-set={k}={v}" for k, v in TINY_PPO.items() if k != "algo"]
    args = ["train", "--algo", "mappo", "--scenario", "tiny", "--run-dir", str(run), *sets]
    result = CliRunner().invoke(app, args)
    assert isinstance(result.exception, ConfigError)
    assert "the PPO loss is nan: training stopped; the last good checkpoint in" in str(
        result.exception
    )
    state = torch.load(run / "checkpoint.pt", weights_only=True)
    assert 0 < state["episode"] < 48
    assert all(torch.isfinite(v).all() for v in state["learner"]["actor"].values())
    assert len(_rows(run / "metrics.csv")) >= state["episode"]
    monkeypatch.setattr(PPO, "observe", original)
    result = CliRunner().invoke(app, [*args, "--resume"])  # the checkpoint resumes
    assert result.exit_code == 0, result.output
    assert [int(r["episode"]) for r in _rows(run / "metrics.csv")] == list(range(1, 49))
    with pytest.raises(NonFiniteLoss):
        learner = PPO(tiny_cfg(rollout_steps=1, num_envs=1, minibatches=1), 2, 3, 1)
        learner.act(np.zeros((1, 2, 3), dtype=np.float32))
        learner.observe(
            np.full((1, 2), np.inf), np.zeros((1, 2, 3), np.float32), np.zeros(1), np.zeros(1)
        )
        learner.update()


def test_a_run_made_before_its_keys_existed_still_resumes(tmp_path):
    """Its config.yaml lacks the keys added since: it ran with their defaults, so nothing
    differs."""
    import dataclasses

    import yaml

    from matsmi.rl.train import ResumeError

    scen = load_scenario("tiny")
    cfg = make_train_config(
        algo="maddpg", episodes=8, num_envs=4, eval_every=8, eval_episodes=4, hidden=8
    )
    run = tmp_path / "run"
    train(cfg, scen, run, progress=False)
    doc = yaml.safe_load((run / "config.yaml").read_text())
    for key in ("actor_other_actions", "torch_threads", "device"):
        del doc["train"][key]
    (run / "config.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))
    assert train(cfg, scen, run, resume=True, progress=False).episode == 8
    with pytest.raises(ResumeError, match=r"train\.torch_threads: run has 1, now 2"):
        train(dataclasses.replace(cfg, torch_threads=2), scen, run, resume=True, progress=False)


def test_bad_ppo_values():
    with pytest.raises(ConfigError, match=r"ppo_gamma=1\.0 is not allowed: must be in \[0, 1\)"):
        make_train_config(algo="mappo", ppo_gamma=1.0)
    with pytest.raises(
        ConfigError, match=r"device='cuda' is not allowed: only mappo and ippo run on cuda"
    ):
        make_train_config(algo="maddpg", device="cuda")
    with pytest.raises(ConfigError, match=r"minibatches=0 is not allowed"):
        make_train_config(algo="mappo", minibatches=0)
    if not torch.cuda.is_available():
        with pytest.raises(ConfigError, match=r"device='cuda' is not available"):
            PPO(make_train_config(algo="mappo", device="cuda"), 4, 8, 2)


# ------------------------------------------------------------------------------ learning
def test_a_short_training_on_an_easy_scenario_beats_its_untrained_start(tmp_path):
    """A 6 km square, a slow target, a 1.2 km sonar, AUVs from the corners: standing still
    (the untrained mean action is ~0) finds only targets that start near a corner; a policy
    that moves finds far more. The same fixed evaluation set (200 episodes) scores both."""
    scen = load_scenario("tiny", sonar_range_m=1200.0, target_speed=0.1, max_steps=30)
    cfg = tiny_cfg(
        episodes=600,
        num_envs=64,
        rollout_steps=16,
        minibatches=4,
        ppo_epochs=4,
        hidden=32,
        ppo_lr=1e-3,
        eval_every=600,
        eval_episodes=200,
        checkpoint_every=600,
    )
    untrained = Trainer(cfg, scen, tmp_path / "unused").evaluate()["assr"]
    train(cfg, scen, tmp_path / "run", progress=False)
    trained = float(_rows(tmp_path / "run" / "evals.csv")[-1]["assr"])
    assert trained >= untrained + 0.25, (untrained, trained)  # measured: 0.155 -> 0.73


def test_checkpoints_wait_for_the_rollout_boundary(tmp_path, monkeypatch):
    saved = []
    original = Trainer.save_checkpoint

    def record(self):
        saved.append((self.episode, self.algo.at_boundary()))
        original(self)

    monkeypatch.setattr(Trainer, "save_checkpoint", record)
    train(tiny_cfg(), load_scenario("tiny"), tmp_path / "run", progress=False)
    assert saved[-1][0] == 48
    assert all(boundary for _, boundary in saved[:-1]) and len(saved) > 2
    keys = set(torch.load(tmp_path / "run" / "checkpoint.pt", weights_only=True))
    assert keys >= CHECKPOINT_KEYS | {"learner", "updates"}


def test_mappo_learns_from_what_the_auvs_hear(tmp_path):
    # A world with information before detection: the actor's input holds the beacon's 3N
    # columns (obs_dim 5N), and the trained policy is evaluated in that same world.
    runner = CliRunner()
    run = tmp_path / "mappo-pinger"
    sets = [f"--train-set={k}={v}" for k, v in TINY_PPO.items() if k != "algo"]
    world = [
        "--scenario",
        "tiny",
        "--set",
        "pinger_range_m=2000",
        "--set",
        "pinger_bearing_noise_deg=10",
    ]
    result = runner.invoke(app, ["train", "--algo", "mappo", "--run-dir", str(run), *world, *sets])
    assert result.exit_code == 0, result.output
    policy = torch.load(run / "policy.pt", weights_only=True)
    assert policy["config"]["scenario"]["env"]["pinger_range_m"] == 2000.0
    deaf = ObservationBuilder(load_scenario("tiny", observation="matsmi")).obs_dim
    beacon = load_scenario("tiny", observation="matsmi", pinger_range_m=2000.0)
    hearing = ObservationBuilder(beacon).obs_dim
    assert hearing - deaf == 3 * 4  # heard flags, bearing sines and cosines of 4 AUVs
    inputs = policy["actors"]["net.weights.0"].shape[1]  # [1, inputs, hidden]
    assert inputs == hearing + 4  # the observation and the agent's one-hot index
    result = runner.invoke(app, ["evaluate", "--policy", str(run), *world, "--episodes", "8"])
    assert result.exit_code == 0, result.output
